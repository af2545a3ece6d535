#include "experiments/baselines/ompl_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <ompl/base/ScopedState.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "experiments/baselines/strm_planner.hpp"
#include "experiments/trial.hpp"

namespace strm::experiments::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace {

/// The benchmark's log in OMPL's format, its version line completed.
std::string benchmarkLog(ot::Benchmark& benchmark) {
  std::ostringstream text;
  if (!benchmark.saveResultsToStream(text))
    throw std::runtime_error("strm baseline: ompl::tools::Benchmark recorded no data");
  // Debian's libompl 1.5.2 defines OMPL_VERSION as "", so its first line reads "OMPL version ";
  // it is completed from the version numbers (ompl_benchmark_statistics.py and Planner Arena read
  // the version from that line).
  std::string body = text.str();
  const std::string bare = "OMPL version \n";
  if (body.rfind(bare, 0) == 0)
    body.replace(0, bare.size(),
                 "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                     std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) +
                     "\n");
  return body;
}

/// Runs, solved runs, valid runs and the best valid cost of each planner.
std::vector<OmplBenchmarkPlanner> plannerSummaries(const ot::Benchmark& benchmark) {
  std::vector<OmplBenchmarkPlanner> out;
  for (const ot::Benchmark::PlannerExperiment& p : benchmark.getRecordedExperimentData().planners) {
    OmplBenchmarkPlanner s;
    s.name = p.name;
    s.runs = static_cast<int>(p.runs.size());
    s.progress_properties = p.progressPropertyNames;
    for (const ot::Benchmark::RunProgressData& run : p.runsProgressData)
      s.progress_samples += static_cast<int>(run.size());
    for (const ot::Benchmark::RunProperties& run : p.runs) {
      const auto solved = run.find("solved BOOLEAN");
      if (solved != run.end() && solved->second == "1") ++s.solved;
      const auto cost = run.find("best valid cost REAL");
      if (cost == run.end()) continue;
      const double c = std::strtod(cost->second.c_str(), nullptr);
      if (std::isfinite(c)) ++s.valid;
      s.best_valid_cost = std::min(s.best_valid_cost, c);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::vector<OmplBenchmarkPlanner> runOmplBenchmark(std::ostream& log,
                                                   const std::vector<std::string>& planners,
                                                   const BaselineQuery& query,
                                                   const BaselineSettings& settings,
                                                   const StrmPlannerConfig& strm,
                                                   const OmplBenchmarkSettings& bench) {
  for (const std::string& name : planners) validatePlanner(name);
  if (bench.runs < 1) throw core::InputError("strm baseline: the benchmark needs at least one run");
  if (strm.scenario == nullptr) throw core::InputError("strm baseline: no scenario for strm");
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const TimedProblem problem = makeTimedProblem(query, settings);
  const int dim = query.env->dim();

  og::SimpleSetup ss(problem.si);
  ob::ScopedState<> s0(problem.si);
  fromTimedPoint(problem.start, s0.get());
  ss.setStartState(s0);
  ss.setGoal(problem.goal_region);
  const ob::ProblemDefinitionPtr pdef = ss.getProblemDefinition();
  const auto learned = std::make_shared<LearnedCostObjective>(problem.si, problem.cost);

  std::vector<std::pair<ob::PlannerPtr, ob::OptimizationObjectivePtr>> entries;
  const auto strm_planner =
      std::make_shared<StrmPlanner>(problem.si, *strm.scenario, *query.model, strm.variant,
                                    strm.settings, strm.seed, strm.registry);
  entries.emplace_back(strm_planner, learned);
  for (const std::string& name : planners)
    entries.emplace_back(makeOmplPlanner(name, problem.si), plannerObjective(name, problem));
  // OMPL 1.5's planners read the problem's objective in setup() and keep it, and the benchmark
  // sets up only the planners that are not set up yet: so each planner is set up here on the
  // benchmark's problem definition holding its own objective, and the problem then keeps the
  // learned cost for the runs, the solutions' order and the log's set-up text.
  for (const auto& [planner, objective] : entries) {
    pdef->setOptimizationObjective(objective);
    planner->setProblemDefinition(pdef);
    planner->setup();
  }
  ss.setOptimizationObjective(learned);
  ss.setPlanner(strm_planner);  // else SimpleSetup::setup() allocates a default planner

  ot::Benchmark benchmark(ss, bench.experiment);
  benchmark.addExperimentParameter("scenario_seed", "INTEGER", std::to_string(strm.seed));
  benchmark.addExperimentParameter("task_states", "INTEGER",
                                   std::to_string(problem.cost->states()));
  benchmark.addExperimentParameter("goal_radius", "REAL", csvNumber(problem.goal_radius));
  benchmark.addExperimentParameter("time_weight", "REAL", csvNumber(problem.time_weight));
  for (const auto& entry : entries) benchmark.addPlanner(entry.first);
  benchmark.setPostRunEvent([&](const ob::PlannerPtr&, ot::Benchmark::RunProperties& run) {
    double best = std::numeric_limits<double>::infinity();
    int rejected = 0;
    for (const ob::PlannerSolution& sol : pdef->getSolutions()) {
      const auto* geo = dynamic_cast<const og::PathGeometric*>(sol.path_.get());
      if (sol.approximate_ || geo == nullptr) continue;
      const PathCheck check =
          checkPath(*problem.cost, timedPath(*geo, dim), problem.start, problem.goal,
                    problem.goal_radius, problem.time_weight, settings.goal_tolerance);
      if (check.valid)
        best = std::min(best, check.cost);
      else
        ++rejected;
    }
    if (ss.haveExactSolutionPath())
      run["solution cost REAL"] =
          csvNumber(problem.cost->pathCost(timedPath(ss.getSolutionPath(), dim)));
    run["best valid cost REAL"] = csvNumber(best);
    run["rejected paths INTEGER"] = std::to_string(rejected);
  });

  ot::Benchmark::Request request(settings.budget_s, bench.max_memory_mb, bench.runs,
                                 bench.progress_interval_s, /*displayProgress=*/false,
                                 /*saveConsoleOutput=*/false, /*simplify=*/false);
  benchmark.benchmark(request);
  // Cleared now: OMPL 1.5's LazyPRM leaves its states allocated when destroyed without clear().
  for (const auto& entry : entries) entry.first->clear();
  log << benchmarkLog(benchmark);
  return plannerSummaries(benchmark);
}

}  // namespace strm::experiments::baselines
