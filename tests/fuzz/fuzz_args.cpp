// libFuzzer target: the command-line parser with the trial flags of `strm run` (experiments/cli).
// The input is argv, one argument per line. Parsing, resolving every parameter flag and reading
// the integer flags must succeed or raise InputError.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "experiments/cli/trial_flags.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"
#include "variants/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words = {"run"};
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n' || c == '\0') {  // a NUL would end the C string argv hands on
      words.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  words.push_back(cur);
  std::vector<char*> argv;
  for (std::string& w : words) {
    if (w == "--help" || w == "-h") return 0;  // prints help; not what is fuzzed
    argv.push_back(w.data());
  }
  try {
    strm::cli::Args args("run", "", "");
    strm::cli::addTrialFlags(args);
    args.flag("json", "").option("trace", "FILE", "");
    if (!args.parse(static_cast<int>(argv.size()), argv.data())) return 0;
    const strm::experiments::Family& fam = strm::experiments::family(args.str("scenario"));
    strm::experiments::TrialSettings s{fam.planner, fam.learn, fam.executor, fam.scenario_settings};
    strm::cli::applyParamFlags(args, s, false);
    strm::experiments::checkParams(s, "flags");
    (void)args.integer("seed", 0, strm::experiments::kMaxSeed);
    (void)args.integer("demo-seed", 0, strm::experiments::kMaxSeed);
    strm::variants::VariantSpec v = strm::variants::namedVariant(args.str("variant"));
    for (const auto& axis : strm::variants::registry().axes())
      if (args.given(axis.name)) v.*axis.member = args.str(axis.name);
    strm::variants::validate(v, "fuzz");
  } catch (const strm::core::InputError&) {
  }
  return 0;
}
