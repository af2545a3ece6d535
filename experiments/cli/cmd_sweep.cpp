// strm sweep, merge, status, reproduce, variants: the experiment runner.
#include <csignal>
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

namespace {

/// The shipped specs: the source tree's, or, for an installed strm whose tree is gone,
/// PREFIX/share/strm/specs beside PREFIX/bin/strm (cmake/install.cmake).
std::string defaultSpecsDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path source = fs::path(STRM_SOURCE_DIR) / "experiments" / "specs";
  if (fs::is_directory(source, ec)) return source.string();
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path installed = exe.parent_path().parent_path() / "share" / "strm" / "specs";
  return !ec && fs::is_directory(installed, ec) ? installed.string() : source.string();
}

}  // namespace

int cmdSweep(int argc, char** argv, const variants::Registry&) {
  Args args(
      "sweep", "SPEC.json [--output DIR] [--shard I/N] [--jobs J] [--max-trials N] [--dry-run]",
      "Runs an experiment spec (format: experiments/spec.hpp, docs/specs.md):\n"
      "every variant x n0 x slowdown x seed into a run folder with trials.csv, cycles.csv,\n"
      "summary.md and meta.json (schema: results/README.md). Run again on the same folder, it "
      "resumes:\n"
      "finished trials are kept and skipped; a folder of another spec or build is refused.\n"
      "SIGINT/SIGTERM stop it after the trial in progress (a second signal drops that trial);\n"
      "the exit code is then 128 + the signal.\n\n"
      "A spec's \"params\" object takes (all optional; defaults are the family's):\n" +
          experiments::paramsHelp());
  args.positional("SPEC.json", "the experiment spec", 1, 1)
      .option("output", "DIR", "run folder (default: the spec's output field)")
      .option("shard", "I/N",
              "run only the trials whose index in the expanded grid is I mod N (0 <= I < N); "
              "`strm merge` joins the shard folders")
      .option("jobs", "J",
              "J worker processes on this machine; a real- or scaled-clock sweep allows at most "
              "cores / threads per trial",
              "1")
      .option("max-trials", "N", "stop after N new trials (the rest run on the next call)")
      .flag("dry-run", "print the resolved spec and the number of trials, run nothing")
      .flag("quiet", "no progress lines");
  if (!args.parse(argc, argv)) return 0;
  experiments::SweepOptions opt;
  opt.progress = !args.isSet("quiet");
  opt.handle_signals = true;
  if (args.given("output")) opt.output = args.str("output");
  if (args.given("shard")) opt.shard = experiments::parseShard(args.str("shard"));
  opt.jobs = static_cast<int>(args.integer("jobs", 1, 1024));
  if (args.given("max-trials"))
    opt.max_trials = static_cast<int>(args.integer("max-trials", 0, 1000000000));
  const experiments::Spec spec = experiments::loadSpec(args.positionals()[0]);
  if (args.isSet("dry-run")) {
    std::size_t n = 0;
    for (const auto& t : experiments::expandGrid(spec)) n += opt.shard.holds(t.index);
    std::printf("%s\n%zu trials\n", spec.source_json.c_str(), n);
    return 0;
  }
  const experiments::SweepReport rep = experiments::runSweep(spec, opt);
  if (rep.stopped_by != 0) {
    std::fprintf(stderr,
                 "strm sweep: stopped by %s: %d trials run now, %d of %d done; run the same "
                 "command again to resume\n",
                 rep.stopped_by == SIGINT ? "SIGINT" : "SIGTERM", rep.trials_run,
                 rep.trials_run + rep.trials_skipped, rep.trials_total);
    return 128 + rep.stopped_by;
  }
  if (opt.progress) std::printf("%s", core::json_io::readFile(rep.folder + "/summary.md").c_str());
  std::printf("%s%d trials run, %d resumed; run folder: %s\n", opt.progress ? "\n" : "",
              rep.trials_run, rep.trials_skipped, rep.folder.c_str());
  return 0;
}

int cmdMerge(int argc, char** argv, const variants::Registry&) {
  Args args("merge", "OUT DIR...",
            "Merges the run folders of a sharded sweep (strm sweep --shard I/N) into OUT, which\n"
            "then holds what one whole sweep would have written (trials.csv and cycles.csv in\n"
            "grid order, meta.json, summary.md). Refuses folders of another spec or build (the\n"
            "fingerprint in meta.json), folders still being written, and names every trial that\n"
            "appears twice or is missing.");
  args.positional("OUT DIR...", "the merged run folder (new), then the shard folders", 2, -1);
  if (!args.parse(argc, argv)) return 0;
  const auto& p = args.positionals();
  const std::vector<std::string> dirs(p.begin() + 1, p.end());
  const experiments::MergeReport rep = experiments::mergeRuns(p[0], dirs);
  std::printf("merged %d trials from %d folders into %s\n", rep.trials, rep.shards, p[0].c_str());
  return 0;
}

int cmdStatus(int argc, char** argv, const variants::Registry&) {
  Args args("status", "DIR...",
            "Progress of run folders (a whole sweep or the shards of one): per folder its shard,\n"
            "the trials finished (and of those, failed: success 0), the trials remaining, and\n"
            "whether a sweep holds the folder now; then the totals.");
  args.positional("DIR...", "run folders", 1, -1);
  if (!args.parse(argc, argv)) return 0;
  std::printf("%s", experiments::runStatus(args.positionals()).c_str());
  return 0;
}

int cmdVariants(int argc, char** argv, const variants::Registry& registry) {
  Args args("variants", "[--markdown]",
            "Lists the named variants, the policies on every axis with what they do, and the\n"
            "families. --markdown prints the README's table of axes instead (tests check they\n"
            "match).");
  args.flag("markdown", "print the README's Markdown table of the axes");
  if (!args.parse(argc, argv)) return 0;
  if (args.isSet("markdown")) {
    std::fputs(variants::axesMarkdown(registry).c_str(), stdout);
    return 0;
  }
  std::fputs(variants::variantsText(registry).c_str(), stdout);
  std::printf("\nscenario families:\n");
  for (const auto& f : experiments::families())
    std::printf("  %-8s %s (%zu default seeds)\n", f.name.c_str(), f.description.c_str(),
                f.default_seeds.size());
  return 0;
}

int cmdReproduce(int argc, char** argv, const variants::Registry&) {
  Args args("reproduce", "[--full] [--output DIR]",
            "The main job: reproduces the paper's 2D navigation experiment (§V-A) and Fig. 9's\n"
            "table, each printed with the paper's figures beside ours (success with 95% Wilson\n"
            "intervals). Every spec runs on report seeds (100000 on, docs/design.md §12). The "
            "default is\n"
            "a quick profile (experiments/specs/quick-*.json: 15 nav2d cases, 3 per Fig. 9 row);\n"
            "--full runs the report's counts: 50 nav2d cases under the paper's obstacle\n"
            "placement (nav2d.json) and the same 50 with ours, fast (nav2d-fast.json), 20 under\n"
            "the clear-loop placement (nav2d-clear-loop.json), and 30 per Fig. 9 row and fast\n"
            "(fig9.json).");
  args.flag("full", "the report's trial counts (much longer)")
      .option("output", "DIR", "parent folder of the run folders", "results/runs")
      .option("specs", "DIR", "folder holding the specs", defaultSpecsDir());
  if (!args.parse(argc, argv)) return 0;
  const std::string dir = args.str("specs");
  const std::vector<std::string> names =
      args.isSet("full")
          ? std::vector<std::string>{"nav2d", "nav2d-fast", "nav2d-clear-loop", "fig9"}
          : std::vector<std::string>{"quick-nav2d", "quick-fig9"};
  // Every spec is read and validated before the first trial runs.
  std::vector<std::pair<std::string, experiments::Spec>> specs;
  for (const std::string& name : names) {
    const std::string path = dir + "/" + name + ".json";
    specs.emplace_back(path, experiments::loadSpec(path));
    if (specs.back().second.seed_set != "report")
      throw core::InputError(path +
                             ": reproduce runs report seeds only (seed_set \"report\", "
                             "docs/design.md §12); this spec's seeds are " +
                             specs.back().second.seed_set);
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
