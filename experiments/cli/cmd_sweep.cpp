// strm sweep, strm reproduce, strm variants: the experiment runner.
#include <cstdio>
#include <filesystem>

#include "core/json_io.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"
#include "experiments/spec.hpp"
#include "experiments/sweep.hpp"
#include "variants/registry.hpp"

namespace strm::cli {

int cmdSweep(int argc, char** argv) {
  Args args("sweep", "SPEC.json [--output DIR] [--max-trials N] [--dry-run]",
            "Runs an experiment spec (format: experiments/spec.hpp, README 'Experiment specs'):\n"
            "every variant x n0 x seed, one trial after another, into a run folder with\n"
            "trials.csv, cycles.csv, summary.md and meta.json (schema: results/README.md).\n"
            "Run again on the same folder, it resumes: finished trials are kept and skipped.\n\n"
            "A spec's \"params\" object takes (all optional; defaults are the family's):\n" +
                experiments::paramsHelp());
  args.positional("SPEC.json", "the experiment spec", 1, 1)
      .option("output", "DIR", "run folder (default: the spec's output field)")
      .option("max-trials", "N", "stop after N new trials (the rest run on the next call)")
      .flag("dry-run", "print the resolved spec and the number of trials, run nothing")
      .flag("quiet", "no progress bar");
  if (!args.parse(argc, argv)) return 0;
  const experiments::Spec spec = experiments::loadSpec(args.positionals()[0]);
  if (args.isSet("dry-run")) {
    const std::size_t n0s = spec.n0_sweep.empty() ? 1 : spec.n0_sweep.size();
    std::printf("%s\n%zu trials\n", spec.source_json.c_str(),
                spec.variants.size() * n0s * spec.seeds.size());
    return 0;
  }
  experiments::SweepOptions opt;
  opt.progress = !args.isSet("quiet");
  if (args.given("output")) opt.output = args.str("output");
  if (args.given("max-trials"))
    opt.max_trials = static_cast<int>(args.integer("max-trials", 1, 1000000000));
  const experiments::SweepReport rep = experiments::runSweep(spec, opt);
  std::printf("%s", core::json_io::readFile(rep.folder + "/summary.md").c_str());
  std::printf("\n%d trials run, %d resumed; run folder: %s\n", rep.trials_run, rep.trials_skipped,
              rep.folder.c_str());
  return 0;
}

int cmdVariants(int argc, char** argv) {
  Args args("variants", "",
            "Lists the named variants, the choices on every axis, and the families.");
  if (!args.parse(argc, argv)) return 0;
  std::printf("named variants (search, sampling, view, loop, collision):\n");
  for (const auto& v : variants::namedVariants())
    std::printf("  %-22s %s, %s, %s, %s, %s\n  %-22s   %s\n", v.spec.name.c_str(),
                v.spec.search.c_str(), v.spec.sampling.c_str(), v.spec.view.c_str(),
                v.spec.loop.c_str(), v.spec.collision.c_str(), "", v.description.c_str());
  const auto list = [](const char* axis, const std::vector<std::string>& names) {
    std::printf("%-10s", axis);
    for (const auto& n : names) std::printf(" %s", n.c_str());
    std::printf("\n");
  };
  std::printf("\naxes:\n");
  list("search", variants::searchPolicies());
  list("sampling", variants::samplingPolicies());
  list("view", variants::productViews());
  list("loop", variants::loopPolicies());
  list("collision", variants::collisionPolicies());
  std::printf("\nscenario families:\n");
  for (const auto& f : experiments::families())
    std::printf("  %-8s %s (%zu default seeds)\n", f.name.c_str(), f.description.c_str(),
                f.default_seeds.size());
  return 0;
}

int cmdReproduce(int argc, char** argv) {
  Args args("reproduce", "[--full] [--output DIR]",
            "The main job: reproduces the paper's 2D navigation experiment (§V-A) and Fig. 9's\n"
            "table, each printed with the paper's figures beside ours. The default is a quick\n"
            "profile (experiments/specs/quick-*.json); --full runs the paper's trial counts\n"
            "(experiments/specs/nav2d.json and fig9.json).");
  args.flag("full", "the paper's complete trial counts (much longer)")
      .option("output", "DIR", "parent folder of the run folders", "results/runs")
      .option("specs", "DIR", "folder holding the specs",
              std::string(STRM_SOURCE_DIR) + "/experiments/specs");
  if (!args.parse(argc, argv)) return 0;
  const std::string dir = args.str("specs");
  const std::vector<std::string> names =
      args.isSet("full") ? std::vector<std::string>{"nav2d", "fig9"}
                         : std::vector<std::string>{"quick-nav2d", "quick-fig9"};
  // Every spec is read and validated before the first trial runs.
  std::vector<std::pair<std::string, experiments::Spec>> specs;
  for (const std::string& name : names) {
    const std::string path = dir + "/" + name + ".json";
    specs.emplace_back(path, experiments::loadSpec(path));
  }
  std::vector<std::string> summaries;
  for (const auto& [path, spec] : specs) {
    experiments::SweepOptions opt;
    opt.output = args.str("output") + "/" + spec.name;
    std::fprintf(stderr, "reproduce: %s (%s) -> %s\n", spec.name.c_str(), path.c_str(),
                 opt.output.c_str());
    const experiments::SweepReport rep = experiments::runSweep(spec, opt);
    summaries.push_back(core::json_io::readFile(rep.folder + "/summary.md"));
  }
  for (const std::string& s : summaries) std::printf("%s\n", s.c_str());
  return 0;
}

}  // namespace strm::cli
