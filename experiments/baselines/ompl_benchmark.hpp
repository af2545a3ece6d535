#pragma once
// The baselines through OMPL's own benchmarking (docs/design.md §10): strm (StrmPlanner) and the
// OMPL planners of baseline.hpp run in ompl::tools::Benchmark on one query, and the experiment is
// written in OMPL's benchmark log format (Benchmark::saveResultsToStream, the format
// ompl_benchmark_statistics.py and Planner Arena read; OMPL's doc/markdown/benchmark.md).
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "experiments/baselines/baseline.hpp"
#include "variants/registry.hpp"
#include "variants/variant.hpp"

namespace strm::experiments::baselines {

/// How the benchmark runs (ompl::tools::Benchmark::Request).
struct OmplBenchmarkSettings {
  std::string experiment = "strm";    ///< the log's experiment name; one token, no whitespace
  unsigned int runs = 3;              ///< runs per planner (Request::runCount), >= 1
  double max_memory_mb = 4096.0;      ///< Request::maxMem, MB
  double progress_interval_s = 0.05;  ///< Request::timeBetweenUpdates: progress sampling, s
};

/// strm's side of the benchmark: what StrmPlanner is built from.
struct StrmPlannerConfig {
  const core::Scenario* scenario = nullptr;  ///< must outlive the call
  variants::VariantSpec variant;
  variants::PlannerSettings settings;
  long seed = 1;  ///< the test case's seed (seeds strm's generator as a trial does)
  /// The policies the variant's names refer to; nullptr: variants::registry(), strm's own.
  const variants::Registry* registry = nullptr;
};

/// One planner's runs as the log holds them.
struct OmplBenchmarkPlanner {
  std::string name;  ///< as in the log: "geometric_" + Planner::getName()
  int runs = 0;
  int solved = 0;  ///< runs with "solved BOOLEAN" = 1 (an exact solution)
  /// Runs whose "best valid cost REAL" is finite (a solution that passed checkPath).
  int valid = 0;
  /// Lowest "best valid cost REAL" over the runs; inf if none.
  double best_valid_cost = std::numeric_limits<double>::infinity();
  /// Progress samples over all runs (the log's progress lines: what ompl_benchmark_statistics
  /// puts in its progress table), and the planner's progress properties ("best cost REAL", ...).
  int progress_samples = 0;
  std::vector<std::string> progress_properties;
};

/// Runs strm's planner and then each of `planners` (plannerNames()) `bench.runs` times for
/// settings.budget_s each (Request::maxTime) through ompl::tools::Benchmark on `query`, and writes
/// the log to `log`. Every planner plans on the objective runOmplBaseline gives it
/// (plannerObjective; strm and the tree planners on LearnedCostObjective), set before the
/// benchmark sets the planners up; the problem's objective during the runs, and in the log's
/// set-up text, is LearnedCostObjective. Paths are not simplified (Request::simplify = false:
/// the log describes the planners' own paths), the console output is not saved to a file.
/// Experiment properties: "scenario_seed INTEGER", "task_states INTEGER", "goal_radius REAL",
/// "time_weight REAL". A post-run event adds to every run "solution cost REAL" (TimedCost::pathCost
/// of the reported solution; inf when it runs back in time; only when there is a solution, like
/// OMPL's other solution properties), "best valid cost REAL" (the lowest learned cost of any exact
/// solution of the run that passes checkPath; inf if none) and "rejected paths INTEGER". strm's
/// runs carry StrmPlanner's properties too. The log is OMPL's text, except that an empty version
/// on its first line (Debian's libompl 1.5.2 defines OMPL_VERSION as "") is completed from
/// OMPL_MAJOR/MINOR/PATCH_VERSION. Throws InputError on a bad query (makeTimedProblem).
std::vector<OmplBenchmarkPlanner> runOmplBenchmark(std::ostream& log,
                                                   const std::vector<std::string>& planners,
                                                   const BaselineQuery& query,
                                                   const BaselineSettings& settings,
                                                   const StrmPlannerConfig& strm,
                                                   const OmplBenchmarkSettings& bench);

}  // namespace strm::experiments::baselines
