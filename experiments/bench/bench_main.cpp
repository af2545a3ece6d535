// strm_bench's main: Google Benchmark's own (flags, reporters, --benchmark_out), plus strm's build
// facts in the report's "context" (the JSON that results/bench/ commits), so that a results file
// names the commit, compiler and flags it measured.
#include <benchmark/benchmark.h>

#include <string>

#include "experiments/build_info.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const strm::experiments::BuildInfo& b = strm::experiments::buildInfo();
  benchmark::AddCustomContext("strm_git_sha", std::string(b.git_sha));
  benchmark::AddCustomContext("strm_build_type", std::string(b.build_type));
  benchmark::AddCustomContext("strm_compiler", std::string(b.compiler));
  benchmark::AddCustomContext("strm_cxx_flags", std::string(b.cxx_flags));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
