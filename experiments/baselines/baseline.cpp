#include "experiments/baselines/baseline.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <string_view>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "core/replanning_planner.hpp"
#include "experiments/csv.hpp"
#include "experiments/trial.hpp"
#include "variants/registry.hpp"

namespace strm::experiments::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> kNames = {"prmstar", "lazyprmstar", "bitstar", "rrtstar",
                                                  "trrt"};
  return kNames;
}

void validatePlanner(const std::string& name) {
  const auto& names = plannerNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw core::InputError("strm baseline: unknown planner '" + name + "' (known: " + known + ")");
}

double goalRadius(const BaselineSettings& settings, const core::Environment& env) {
  return settings.goal_radius > 0.0 ? settings.goal_radius
                                    : 1e-3 * (env.upperBounds() - env.lowerBounds()).norm();
}

double defaultTimeWeight(const core::TaskModel& model) { return 1.0 / model.spatialWeight(0); }

PathCheck checkPath(const TimedCost& cost, const std::vector<TimedPoint>& path,
                    const TimedPoint& start, const TimedPoint& goal, double goal_radius,
                    double time_weight, double tolerance) {
  PathCheck out;
  const auto dist = [&](const TimedPoint& a, const TimedPoint& b) {
    return (a.q - b.q).norm() + time_weight * std::abs(a.tau - b.tau);
  };
  const auto goal_dist = [&](const TimedPoint& a) {
    return std::max(0.0, (a.q - goal.q).norm() - goal_radius) +
           time_weight * std::abs(a.tau - goal.tau);
  };
  if (path.size() < 2) {
    out.reason = "fewer than two states";
    return out;
  }
  if (dist(path.front(), start) > 1e-12) {
    out.reason = "does not start at the start state";
    return out;
  }
  if (goal_dist(path.back()) > tolerance) {
    out.reason = "does not end at the goal";
    return out;
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].tau < path[i - 1].tau) {
      out.reason = "time decreases at motion " + std::to_string(i) + " (tau " +
                   std::to_string(path[i - 1].tau) + " -> " + std::to_string(path[i].tau) + ")";
      return out;
    }
    if (!cost.isMotionValid(path[i - 1], path[i])) {
      out.reason = "motion " + std::to_string(i) + " is invalid in the environment";
      return out;
    }
  }
  out.valid = true;
  out.cost = cost.pathCost(path);
  return out;
}

namespace {

/// The cost of the path if every motion were taken forward in time (an undirected roadmap's view
/// of it): equal to pathCost for a valid path.
double symmetricPathCost(const TimedCost& cost, const std::vector<TimedPoint>& path) {
  double c = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    c += path[i].tau >= path[i - 1].tau ? cost.motionCost(path[i - 1], path[i])
                                        : cost.motionCost(path[i], path[i - 1]);
  return c;
}

}  // namespace

std::vector<TimedPoint> timedPath(const og::PathGeometric& path, int dim) {
  std::vector<TimedPoint> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    out.push_back(toTimedPoint(path.getState(static_cast<unsigned int>(i)), dim));
  return out;
}

namespace {

/// OMPL 1.5's T-RRT declares no progress property, so ompl::tools::Benchmark would record no cost
/// against time for it. This one adds "best cost REAL": the lowest cost, under the problem's
/// objective, of the exact solutions so far (the problem definition hands out a copy of its
/// solutions under its own lock, so the benchmark's progress thread may read them while T-RRT
/// plans); inf before the first.
class TRRTWithProgress : public og::TRRT {
 public:
  explicit TRRTWithProgress(const ob::SpaceInformationPtr& si) : og::TRRT(si) {
    addPlannerProgressProperty("best cost REAL", [this] { return bestCost(); });
  }

 private:
  std::string bestCost() const {
    double best = std::numeric_limits<double>::infinity();
    if (pdef_ && pdef_->hasOptimizationObjective()) {
      const ob::OptimizationObjectivePtr& objective = pdef_->getOptimizationObjective();
      for (const ob::PlannerSolution& sol : pdef_->getSolutions())
        if (!sol.approximate_ && sol.path_)
          best = std::min(best, sol.path_->cost(objective).value());
    }
    return csvNumber(best);
  }
};

}  // namespace

ob::PlannerPtr makeOmplPlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "prmstar") return std::make_shared<og::PRMstar>(si);
  if (name == "lazyprmstar") return std::make_shared<og::LazyPRMstar>(si);
  if (name == "bitstar") return std::make_shared<og::BITstar>(si);
  if (name == "rrtstar") return std::make_shared<og::RRTstar>(si);
  if (name == "trrt") return std::make_shared<TRRTWithProgress>(si);
  validatePlanner(name);
  return nullptr;
}

TimedProblem makeTimedProblem(const BaselineQuery& query, const BaselineSettings& settings) {
  if (!(settings.budget_s > 0.0) || !std::isfinite(settings.budget_s))
    throw core::InputError("strm baseline: the time budget must be a positive number of seconds");
  TimedProblem p;
  p.cost = std::make_shared<const TimedCost>(*query.env, *query.model, query.landmarks,
                                             query.quadrature_points);
  p.time_weight =
      settings.time_weight > 0.0 ? settings.time_weight : defaultTimeWeight(*query.model);
  p.start = TimedPoint{query.start, 0.0};
  p.goal = TimedPoint{query.goal, static_cast<double>(p.cost->states() - 1)};
  if (!p.cost->isStateValid(p.start.q))
    throw core::InputError("strm baseline: the start configuration is invalid");
  if (!p.cost->isStateValid(p.goal.q))
    throw core::InputError("strm baseline: the goal configuration is invalid");
  p.si = makeTimeSpace(p.cost, p.time_weight);
  p.goal_radius = goalRadius(settings, *query.env);
  p.goal_region = std::make_shared<TimedGoalRegion>(p.si, query.goal, p.cost->states(),
                                                    p.goal_radius, p.time_weight);
  p.goal_region->setThreshold(settings.goal_tolerance);
  return p;
}

ob::OptimizationObjectivePtr plannerObjective(const std::string& planner,
                                              const TimedProblem& problem) {
  if (planner == "trrt")
    return std::make_shared<LearnedMechanicalWorkObjective>(problem.si, problem.cost);
  return std::make_shared<LearnedCostObjective>(problem.si, problem.cost,
                                                planner == "prmstar" || planner == "lazyprmstar"
                                                    ? BackwardMotion::forward_cost
                                                    : BackwardMotion::infinite);
}

BaselineRun runOmplBaseline(const std::string& planner_name, const BaselineQuery& query,
                            const BaselineSettings& settings) {
  validatePlanner(planner_name);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const TimedProblem problem = makeTimedProblem(query, settings);
  const int dim = query.env->dim();
  const TimedCost& cost = *problem.cost;
  const ob::SpaceInformationPtr& si = problem.si;
  const TimedPoint& start = problem.start;
  const TimedPoint& goal = problem.goal;
  const double weight = problem.time_weight;
  const double radius = problem.goal_radius;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s0(si);
  fromTimedPoint(start, s0.get());
  pdef->addStartState(s0);
  pdef->setGoal(problem.goal_region);
  pdef->setOptimizationObjective(plannerObjective(planner_name, problem));

  BaselineRun run;
  run.planner = planner_name;
  const ob::PlannerPtr planner = makeOmplPlanner(planner_name, si);
  std::set<const ob::Path*> seen;
  CostSample state;
  double elapsed = 0.0;
  try {
    planner->setProblemDefinition(pdef);
    planner->setup();
    while (elapsed < settings.budget_s) {
      const double slice =
          std::min(settings.budget_s - elapsed,
                   std::clamp(0.1 * elapsed, settings.min_slice_s, settings.max_slice_s));
      const auto t0 = std::chrono::steady_clock::now();
      planner->solve(ob::timedPlannerTerminationCondition(slice));
      elapsed += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const ob::PlannerSolution& sol : pdef->getSolutions()) {
        if (!seen.insert(sol.path_.get()).second) continue;
        const auto* geo = dynamic_cast<const og::PathGeometric*>(sol.path_.get());
        if (geo == nullptr) continue;
        const std::vector<TimedPoint> path = timedPath(*geo, dim);
        const PathCheck check =
            checkPath(cost, path, start, goal, radius, weight, settings.goal_tolerance);
        if (sol.approximate_ && !check.valid) continue;  // an unfinished tree, not a claim
        if (!sol.approximate_)
          state.symmetric_cost = std::min(state.symmetric_cost, symmetricPathCost(cost, path));
        if (!check.valid) {
          ++state.rejected_paths;
          if (run.first_rejection.empty()) run.first_rejection = check.reason;
          continue;
        }
        if (check.cost < state.best_cost) {
          state.best_cost = check.cost;
          run.best_path = path;
        }
      }
      state.time_s = elapsed;
      state.solved = std::isfinite(state.best_cost);
      run.samples.push_back(state);
      // T-RRT is not anytime: solve() returns at its first solution and further calls only add
      // more of the same, so the run ends there.
      if (planner_name == "trrt" && pdef->hasExactSolution()) break;
    }
  } catch (const ompl::Exception& e) {
    run.error = e.what();
  }
  // Free the planner's states now: OMPL 1.5's LazyPRM leaves them allocated when it is destroyed
  // without clear() (LeakSanitizer: ~40 kB of cloned states per run).
  planner->clear();
  return run;
}

namespace {
using Clock = std::chrono::steady_clock;
const variants::Registry& orDefault(const variants::Registry* registry) {
  return registry != nullptr ? *registry : variants::registry();
}

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

StrmSession::StrmSession(const core::Scenario& scenario, const core::TaskModel& model,
                         const variants::VariantSpec& variant,
                         const variants::PlannerSettings& settings, long seed,
                         const core::Vec* start, const variants::Registry* registry)
    : settings_(settings),
      planner_(orDefault(registry).makePlanner(
          variant, model,
          scenario.planningEnvironment(orDefault(registry).collisionBackend(variant)), settings_)),
      // The trial's generator (experiments/trial.cpp), so the first plan is the trial's first plan.
      rng_(static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull + 0x5EEDull),
      start_(start != nullptr ? *start : scenario.start()),
      landmarks_(scenario.landmarks()),
      cost_(std::make_shared<const TimedCost>(scenario.environment(), model, landmarks_,
                                              settings.quadrature_points)) {}

StrmSession::~StrmSession() = default;

double StrmSession::initialize() {
  const auto t0 = Clock::now();
  planner_->initialize(start_, landmarks_, rng_);
  initialize_s_ = secondsSince(t0);
  elapsed_s_ += initialize_s_;
  return initialize_s_;
}

StrmPlan StrmSession::cycle() {
  const auto t0 = Clock::now();
  core::CycleStats stats;
  const core::Plan plan = planner_->replan(start_, 0, landmarks_, rng_, stats);
  StrmPlan p;
  p.search_s = secondsSince(t0);
  elapsed_s_ += p.search_s;
  p.time_s = elapsed_s_;
  p.initialize_s = initialize_s_;
  p.roadmap_vertices = static_cast<std::size_t>(stats.roadmap_vertices);
  p.found = plan.found;
  p.cost = plan.cost;
  for (std::size_t i = 0; i < plan.q.size(); ++i)
    p.path.push_back(TimedPoint{plan.q[i], static_cast<double>(plan.step[i])});
  if (plan.found) p.objective_cost = cost_->pathCost(p.path);
  return p;
}

std::vector<StrmPlan> runStrmPlans(const core::Scenario& scenario, const core::TaskModel& model,
                                   const variants::VariantSpec& variant,
                                   const variants::PlannerSettings& settings, long seed,
                                   double budget_s, const variants::Registry& registry) {
  StrmSession session(scenario, model, variant, settings, seed, nullptr, &registry);
  session.initialize();
  std::vector<StrmPlan> out;
  do {
    out.push_back(session.cycle());
  } while (session.elapsed_s() < budget_s);
  return out;
}

StrmPlan runStrmInitialPlan(const core::Scenario& scenario, const core::TaskModel& model,
                            const variants::VariantSpec& variant,
                            const variants::PlannerSettings& settings, long seed) {
  return runStrmPlans(scenario, model, variant, settings, seed, 0.0).front();
}

std::string baselineHeader() {
  return csvHeader(std::array<std::string_view, 8>{"planner", "scenario", "seed", "time_s",
                                                   "best_cost", "solved", "symmetric_cost",
                                                   "rejected_paths"});
}

std::string baselineRows(const BaselineRun& run, const std::string& scenario, long seed) {
  std::string out;
  for (const CostSample& s : run.samples)
    out += CsvRow()
               .text(run.planner)
               .text(scenario)
               .integer(seed)
               .number(s.time_s)
               .number(s.best_cost)
               .flag(s.solved)
               .number(s.symmetric_cost)
               .integer(s.rejected_paths)
               .line();
  return out;
}

int firstFoundPlan(const std::vector<StrmPlan>& plans) {
  for (std::size_t i = 0; i < plans.size(); ++i)
    if (plans[i].found && !plans[i].path.empty()) return static_cast<int>(i);
  return -1;
}

std::string strmRows(const std::vector<StrmPlan>& plans, const std::string& scenario, long seed,
                     double goal_radius) {
  std::string out;
  if (plans.empty()) return out;
  const int first = firstFoundPlan(plans);
  const bool have_goal = first >= 0;
  const core::Vec goal =
      have_goal ? plans[static_cast<std::size_t>(first)].path.back().q : core::Vec();
  double best = std::numeric_limits<double>::infinity();
  for (const StrmPlan& p : plans) {
    if (p.found && have_goal && (p.path.back().q - goal).norm() <= goal_radius)
      best = std::min(best, p.objective_cost);
    out += CsvRow()
               .text("strm")
               .text(scenario)
               .integer(seed)
               .number(p.time_s)
               .number(best)
               .flag(std::isfinite(best))
               .number(p.cost)
               .integer(0)
               .line();
  }
  return out;
}

}  // namespace strm::experiments::baselines
