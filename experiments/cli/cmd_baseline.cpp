// strm baseline: OMPL planners and strm's planner on the same initial query and learned cost,
// cost reached against wall time (docs/design.md §10; experiments/baselines/).
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "experiments/baselines/baseline.hpp"
#include "experiments/baselines/ompl_benchmark.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/csv.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"

namespace strm::cli {

namespace {

void declareBaselineOptions(Args& args, const variants::Registry& registry) {
  addTrialFlags(args, registry);
  args.option("seeds", "LIST",
              "comma-separated test-case seeds (default: --seed if given, else 1,2,3)")
      .option("planners", "LIST", "OMPL planners: prmstar,lazyprmstar,bitstar,rrtstar,trrt",
              "prmstar,lazyprmstar,bitstar,rrtstar,trrt")
      .option("budget", "S", "planning wall time per OMPL planner and seed, s", "10")
      .option("strm-budget", "S",
              "wall time for strm: its initial plan, then further cycles from the start with the "
              "same landmarks until S (default: --budget; 0: the initial plan only)")
      .option("max-slice", "S", "longest polling slice, s (slices are 10% of the elapsed time)",
              "0.25")
      .option("time-weight", "W", "distance weight of |d tau| (default: 1 / w_0 of the model)")
      .option("goal-radius", "R",
              "goal ball around q* at step S-1 (default: 1e-3 x the bounds' diagonal)")
      .option("ompl-seed", "N", "OMPL's global random seed (ompl::RNG::setSeed)", "1")
      .option("out", "FILE", "write the CSV here (default: only the summary is printed)")
      .flag("append", "append rows to --out without a header (combine scenarios in one file)")
      .option("ompl-log", "FILE",
              "also benchmark strm and --planners through ompl::tools::Benchmark and write OMPL's "
              "benchmark log here; with several seeds FILE must contain {seed} (one log each)")
      .option("ompl-runs", "N", "runs per planner in the --ompl-log benchmark (1..10000)", "3");
}

/// What the command line asks for beyond the trial flags, every value checked before any work.
struct BaselineRequest {
  std::vector<std::string> planners;
  experiments::baselines::BaselineSettings settings;
  double strm_budget = 0.0;
  std::vector<long> seeds;
  long long ompl_seed = 1;
  bool ompl_log = false;
  unsigned int ompl_runs = 3;
};

/// --ompl-log FILE, or FILE with {seed} replaced: one OMPL log per seed.
std::string omplLogPath(const Args& args, long seed) {
  std::string path = args.str("ompl-log");
  for (std::size_t at; (at = path.find("{seed}")) != std::string::npos;)
    path.replace(at, 6, std::to_string(seed));
  return path;
}

experiments::baselines::BaselineSettings readSettings(const Args& args, double& strm_budget) {
  experiments::baselines::BaselineSettings settings;
  settings.budget_s = args.number("budget");
  if (!(settings.budget_s > 0.0) || settings.budget_s > 86400.0)
    throw core::InputError("--budget must be in (0, 86400] seconds");
  strm_budget = args.given("strm-budget") ? args.number("strm-budget") : settings.budget_s;
  if (!(strm_budget >= 0.0) || strm_budget > 86400.0)
    throw core::InputError("--strm-budget must be in [0, 86400] seconds");
  settings.max_slice_s = args.number("max-slice");
  if (!(settings.max_slice_s >= settings.min_slice_s))
    throw core::InputError("--max-slice must be at least 0.005 s");
  if (args.given("goal-radius")) {
    settings.goal_radius = args.number("goal-radius");
    if (!(settings.goal_radius > 0.0)) throw core::InputError("--goal-radius must be positive");
  }
  if (args.given("time-weight")) {
    settings.time_weight = args.number("time-weight");
    if (!(settings.time_weight > 0.0)) throw core::InputError("--time-weight must be positive");
  }
  return settings;
}

std::vector<long> readSeeds(const Args& args) {
  std::vector<long> seeds;
  if (args.given("seeds")) {
    for (const std::string& item : splitList(args.str("seeds")))
      seeds.push_back(static_cast<long>(parseInteger(item, "--seeds", 0, experiments::kMaxSeed)));
    if (seeds.empty()) throw core::InputError("--seeds is empty");
  } else if (args.given("seed")) {
    seeds.push_back(static_cast<long>(args.integer("seed", 0, experiments::kMaxSeed)));
  } else {
    seeds = {1, 2, 3};
  }
  return seeds;
}

/// Each seed's --ompl-log is writable and is not --out.
void checkOmplLogs(const Args& args, const std::vector<long>& seeds) {
  if (seeds.size() > 1 && args.str("ompl-log").find("{seed}") == std::string::npos)
    throw core::InputError("--ompl-log " + args.str("ompl-log") +
                           ": with several seeds the name must contain {seed}");
  for (long seed : seeds) {
    try {
      checkWritable(omplLogPath(args, seed));
    } catch (const core::InputError& e) {
      throw core::InputError(std::string("--ompl-log ") + e.what());
    }
    if (args.given("out") && omplLogPath(args, seed) == args.str("out"))
      throw core::InputError("--ompl-log and --out name the same file");
  }
}

BaselineRequest readBaselineRequest(const Args& args) {
  (void)experiments::family(args.str("scenario"));
  BaselineRequest r;
  for (const std::string& p : splitList(args.str("planners")))
    if (!p.empty()) r.planners.push_back(p);
  if (r.planners.empty()) throw core::InputError("--planners is empty");
  for (const std::string& p : r.planners) experiments::baselines::validatePlanner(p);
  r.settings = readSettings(args, r.strm_budget);
  r.seeds = readSeeds(args);
  if (args.isSet("append") && !args.given("out")) throw core::InputError("--append needs --out");
  r.ompl_seed = args.integer("ompl-seed", 1, 0xFFFFFFFFLL);
  if (args.given("out")) checkWritable(args.str("out"));
  r.ompl_log = args.given("ompl-log");
  r.ompl_runs = static_cast<unsigned int>(args.integer("ompl-runs", 1, 10000));
  if (args.given("ompl-runs") && !r.ompl_log)
    throw core::InputError("--ompl-runs needs --ompl-log");
  if (r.ompl_log) checkOmplLogs(args, r.seeds);
  return r;
}

/// strm's plans on the seed's initial query: prints its summary row, appends its CSV rows. The
/// row's first_s and first_cost are those of the first plan found (after as many cycles as it
/// took, each adding samples as a trial's cycles do), and the note says after how many cycles.
std::vector<experiments::baselines::StrmPlan> runStrm(const experiments::TrialSetup& s,
                                                      const core::Scenario& sc,
                                                      const BaselineRequest& req, long seed,
                                                      const variants::Registry& registry,
                                                      std::optional<experiments::CsvFile>& csv) {
  const std::string& scenario = s.family->name;
  std::vector<experiments::baselines::StrmPlan> plans = experiments::baselines::runStrmPlans(
      sc, *s.model, s.variant, s.planner, seed, req.strm_budget, registry);
  const int first = experiments::baselines::firstFoundPlan(plans);
  const double radius = experiments::baselines::goalRadius(req.settings, sc.environment());
  const std::string spent =
      std::to_string(plans.size()) + " cycles in " + std::to_string(plans.back().time_s) + " s";
  if (first < 0) {
    std::printf("%-12s %-7s %4ld %12s %12s %12s %8d  no plan in %s\n", "strm", scenario.c_str(),
                seed, "-", "inf", "inf", 0, spent.c_str());
  } else {
    const experiments::baselines::StrmPlan& plan = plans[static_cast<std::size_t>(first)];
    double strm_best = plan.objective_cost;
    int to_goal = 0;
    for (const auto& p : plans)
      if (p.found && (p.path.back().q - plan.path.back().q).norm() <= radius) {
        ++to_goal;
        strm_best = std::min(strm_best, p.objective_cost);
      }
    const std::string note = "first plan at cycle " + std::to_string(first + 1) + "; roadmap " +
                             std::to_string(plan.roadmap_vertices) + " vertices; strm's own cost " +
                             std::to_string(plan.cost) + "; " + std::to_string(to_goal) +
                             " plans to q* in " + spent;
    std::printf("%-12s %-7s %4ld %12.3f %12.4f %12.4f %8d  %s\n", "strm", scenario.c_str(), seed,
                plan.time_s, plan.objective_cost, strm_best, 0, note.c_str());
  }
  std::fflush(stdout);
  if (csv) csv->append(experiments::baselines::strmRows(plans, scenario, seed, radius));
  return plans;
}

/// Each OMPL planner on `query` for the budget: prints its summary row, appends its CSV rows.
void runOmpl(const BaselineRequest& req, const experiments::baselines::BaselineQuery& query,
             const std::string& scenario, long seed, std::optional<experiments::CsvFile>& csv) {
  for (const std::string& name : req.planners) {
    const experiments::baselines::BaselineRun run =
        experiments::baselines::runOmplBaseline(name, query, req.settings);
    double first_s = NAN, first_cost = NAN;
    for (const auto& smp : run.samples)
      if (smp.solved) {
        first_s = smp.time_s;
        first_cost = smp.best_cost;
        break;
      }
    const double best = run.samples.empty() ? INFINITY : run.samples.back().best_cost;
    const int rejected = run.samples.empty() ? 0 : run.samples.back().rejected_paths;
    std::string note = run.error.empty() ? "" : "OMPL error: " + run.error;
    if (!run.first_rejection.empty()) note += (note.empty() ? "" : "; ") + run.first_rejection;
    std::printf("%-12s %-7s %4ld %12.3f %12.4f %12.4f %8d  %s\n", name.c_str(), scenario.c_str(),
                seed, first_s, first_cost, best, rejected, note.c_str());
    std::fflush(stdout);
    if (csv) csv->append(experiments::baselines::baselineRows(run, scenario, seed));
  }
}

/// --ompl-log: strm and the OMPL planners through ompl::tools::Benchmark on `query`.
void writeOmplLog(const Args& args, const BaselineRequest& req, const experiments::TrialSetup& s,
                  const core::Scenario& sc, const experiments::baselines::BaselineQuery& query,
                  long seed, const variants::Registry& registry) {
  const std::string& scenario = s.family->name;
  experiments::baselines::StrmPlannerConfig strm;
  strm.scenario = &sc;
  strm.variant = s.variant;
  strm.settings = s.planner;
  strm.seed = seed;
  strm.registry = &registry;
  experiments::baselines::OmplBenchmarkSettings bench;
  bench.experiment = "strm_baseline_" + scenario + "_seed" + std::to_string(seed);
  bench.runs = req.ompl_runs;
  std::ostringstream log;
  const std::vector<experiments::baselines::OmplBenchmarkPlanner> summary =
      experiments::baselines::runOmplBenchmark(log, req.planners, query, req.settings, strm, bench);
  const std::string path = omplLogPath(args, seed);
  experiments::writeFileDurably(path, log.str());
  std::printf("OMPL benchmark log %s (%s, seed %ld): %u runs of %.3g s per planner\n", path.c_str(),
              scenario.c_str(), seed, req.ompl_runs, req.settings.budget_s);
  for (const auto& p : summary) {
    std::string properties;
    for (const std::string& name : p.progress_properties)
      if (name != "time REAL") properties.append(properties.empty() ? "" : ", ").append(name);
    std::printf(
        "  %-22s runs %3d  solved %3d  valid %3d  best valid cost %12.4f  progress %4d samples "
        "(%s)\n",
        p.name.c_str(), p.runs, p.solved, p.valid, p.best_valid_cost, p.progress_samples,
        properties.empty() ? "none" : properties.c_str());
  }
  std::fflush(stdout);
}

}  // namespace

int cmdBaseline(int argc, char** argv, const variants::Registry& registry) {
  Args args(
      "baseline",
      "[--scenario nav2d|baxter] [--seeds 1,2,3] [--planners LIST] [--budget S] "
      "[--out FILE [--append]] [--ompl-log FILE [--ompl-runs N]] [trial options]",
      "Plans the initial query of a trial (start at task step 0, landmarks where they start)\n"
      "with strm's planner (roadmap build + first search, as `strm run` does, then further\n"
      "cycles from the start until --strm-budget, as a trial's cycles, until a plan comes if the\n"
      "first search finds none) and with OMPL\n"
      "1.5 planners in the time-augmented space (configuration x task time tau in [0, S-1],\n"
      "tau never decreasing) on the same learned cost (experiments/baselines/time_space.hpp).\n"
      "The OMPL goal is step S-1 within --goal-radius of q*, the last configuration of strm's\n"
      "plan. Each OMPL planner runs for --budget seconds per seed and is polled in slices;\n"
      "every poll is a CSV row\n"
      "  planner,scenario,seed,time_s,best_cost,solved,symmetric_cost,rejected_paths\n"
      "(strm: one row per plan). Paths are checked independently (start, goal, every motion\n"
      "valid and forward in time); a path that fails counts in rejected_paths, never in\n"
      "best_cost. results/baselines/README.md documents the columns.\n"
      "With --ompl-log, strm's planner (as an ompl::base::Planner) and the --planners then run\n"
      "--ompl-runs times each for --budget seconds through ompl::tools::Benchmark on the same\n"
      "query, and the experiment is written in OMPL's benchmark log format (what\n"
      "ompl_benchmark_statistics.py and Planner Arena read), the learned cost as the objective.\n"
      "--seeds overrides --seed; without either, seeds 1,2,3. A seed is skipped (no OMPL goal)\n"
      "only when strm found no plan within --strm-budget; the last line counts the skipped seeds.");
  declareBaselineOptions(args, registry);
  if (!args.parse(argc, argv)) return 0;
  const BaselineRequest req = readBaselineRequest(args);
  // The trial flags and the model are checked (and learned) before --out is opened, so a bad flag
  // leaves no file behind.
  PreparedTrial prep;
  prepareTrial(args, prep, registry);
  std::optional<experiments::CsvFile> csv;
  if (args.given("out"))
    csv.emplace(args.str("out"), experiments::baselines::baselineHeader(), args.isSet("append"));
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(req.ompl_seed));

  const experiments::TrialSetup& s = prep.setup;
  std::printf("%-12s %-7s %4s %12s %12s %12s %8s  %s\n", "planner", "scenario", "seed", "first_s",
              "first_cost", "best_cost", "rejected", "note");
  std::vector<long> skipped;
  for (long seed : req.seeds) {
    const std::unique_ptr<core::Scenario> sc = s.family->scenario(seed, s.scenario);
    const std::vector<experiments::baselines::StrmPlan> plans =
        runStrm(s, *sc, req, seed, registry, csv);
    const int first = experiments::baselines::firstFoundPlan(plans);
    if (first < 0) {
      std::printf(
          "  (no strm plan in its whole budget: the OMPL goal q* is undefined; seed %ld "
          "skipped)\n",
          seed);
      skipped.push_back(seed);
      continue;
    }
    experiments::baselines::BaselineQuery query;
    query.env = &sc->planningEnvironment();  // what strm's planner validates against
    query.model = s.model;
    query.landmarks = sc->landmarks();
    query.start = sc->start();
    query.goal = plans[static_cast<std::size_t>(first)].path.back().q;
    query.quadrature_points = s.planner.quadrature_points;
    runOmpl(req, query, s.family->name, seed, csv);
    if (req.ompl_log) writeOmplLog(args, req, s, *sc, query, seed, registry);
  }
  // Skipping the seeds where strm is slowest would bias any ratio in strm's favour: say how many.
  std::string list;
  for (long seed : skipped) {
    list.append(list.empty() ? " (no strm plan within --strm-budget: " : ",");
    list.append(std::to_string(seed));
  }
  if (!list.empty()) list.append(")");
  std::printf("seeds: %zu, skipped %zu%s\n", req.seeds.size(), skipped.size(), list.c_str());
  return 0;
}

}  // namespace strm::cli
