#include "experiments/baselines/strm_planner.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "experiments/trial.hpp"

namespace strm::experiments::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// The configuration dimension of a makeTimeSpace space for `env` with `states` task states;
/// throws ompl::Exception naming what does not match.
int checkTimeSpace(const ob::SpaceInformationPtr& si, const core::Environment& env, int states) {
  const auto* space = dynamic_cast<const ob::CompoundStateSpace*>(si->getStateSpace().get());
  if (space == nullptr || space->getSubspaceCount() != 2)
    throw ompl::Exception("StrmPlanner", "the space is not makeTimeSpace's (configuration x time)");
  const auto* q = dynamic_cast<const ob::RealVectorStateSpace*>(space->getSubspace(0).get());
  const auto* t = dynamic_cast<const ob::RealVectorStateSpace*>(space->getSubspace(1).get());
  if (q == nullptr || t == nullptr || t->getDimension() != 1)
    throw ompl::Exception("StrmPlanner", "the space is not makeTimeSpace's (configuration x time)");
  if (static_cast<int>(q->getDimension()) != env.dim())
    throw ompl::Exception("StrmPlanner", "configuration dimension " +
                                             std::to_string(q->getDimension()) +
                                             " != the scenario's " + std::to_string(env.dim()));
  if (t->getBounds().low[0] != 0.0 || t->getBounds().high[0] != static_cast<double>(states - 1))
    throw ompl::Exception("StrmPlanner",
                          "task time must span [0, S-1] = [0, " + std::to_string(states - 1) + "]");
  return env.dim();
}

}  // namespace

StrmPlanner::StrmPlanner(const ob::SpaceInformationPtr& si, const core::Scenario& scenario,
                         const core::TaskModel& model, variants::VariantSpec variant,
                         variants::PlannerSettings settings, long seed,
                         const variants::Registry* registry)
    : ob::Planner(si, "strm"),
      scenario_(&scenario),
      model_(&model),
      variant_(std::move(variant)),
      settings_(std::move(settings)),
      seed_(seed),
      registry_(registry),
      dim_(checkTimeSpace(si, scenario.environment(), model.states())),
      best_cost_(std::numeric_limits<double>::infinity()),
      progress_best_cost_(std::numeric_limits<double>::infinity()) {
  specs_.recognizedGoal = ob::GOAL_ANY;
  specs_.optimizingPaths = true;
  specs_.directed = true;  // plans run forward in task time
  specs_.approximateSolutions = false;
  specs_.canReportIntermediateSolutions = true;
  // The settings a benchmark log lists as the planner's "common properties".
  params_.declareParam<int>(
      "initial_samples", [this](int n) { settings_.initial_samples = n; },
      [this] { return settings_.initial_samples; });
  params_.declareParam<int>(
      "samples_per_cycle", [this](int n) { settings_.samples_per_cycle = n; },
      [this] { return settings_.samples_per_cycle; });
  params_.declareParam<double>(
      "connection_radius", [this](double r) { settings_.connection_radius = r; },
      [this] { return settings_.connection_radius; });
  params_.declareParam<int>(
      "quadrature_points", [this](int n) { settings_.quadrature_points = n; },
      [this] { return settings_.quadrature_points; });
  params_.declareParam<long>(
      "seed", [this](long s) { setSeed(s); }, [this] { return seed_; });
  addPlannerProgressProperty("best cost REAL",
                             [this] { return csvNumber(progress_best_cost_.load()); });
  addPlannerProgressProperty("cycles INTEGER",
                             [this] { return std::to_string(progress_cycles_.load()); });
}

StrmPlanner::~StrmPlanner() = default;

void StrmPlanner::setSeed(long seed) {
  seed_ = seed;
  clear();
}

void StrmPlanner::clear() {
  ob::Planner::clear();
  session_.reset();
  plans_.clear();
  best_ = -1;
  best_path_.reset();
  other_goals_ = 0;
  best_cost_ = ob::Cost(std::numeric_limits<double>::infinity());
  progress_best_cost_ = std::numeric_limits<double>::infinity();
  progress_cycles_ = 0;
}

ob::OptimizationObjectivePtr StrmPlanner::objective() const {
  if (pdef_->hasOptimizationObjective()) return pdef_->getOptimizationObjective();
  return std::make_shared<LearnedCostObjective>(si_, session_->sharedCost());
}

ob::PlannerStatus StrmPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (!session_) {
    const ob::State* start = pis_.nextStart();
    if (start == nullptr || pis_.nextStart() != nullptr) {
      OMPL_ERROR("%s: needs exactly one start state", getName().c_str());
      return ob::PlannerStatus::INVALID_START;
    }
    const TimedPoint s = toTimedPoint(start, dim_);
    if (s.tau != 0.0) {
      OMPL_ERROR("%s: the start must lie at task time 0 (tau = %g)", getName().c_str(), s.tau);
      return ob::PlannerStatus::INVALID_START;
    }
    session_ = std::make_unique<StrmSession>(*scenario_, *model_, variant_, settings_, seed_, &s.q,
                                             registry_);
    session_->initialize();
    record(session_->cycle());  // the initial plan, whatever the time
  }
  while (!ptc) record(session_->cycle());
  return best_ >= 0 ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
}

void StrmPlanner::record(StrmPlan plan) {
  plans_.push_back(std::move(plan));
  progress_cycles_ = static_cast<int>(plans_.size());
  const StrmPlan& p = plans_.back();
  if (!p.found || p.path.size() < 2) return;
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (const TimedPoint& x : p.path) {
    ob::State* st = si_->allocState();
    fromTimedPoint(x, st);
    path->append(st);
    si_->freeState(st);  // append copies it
  }
  if (!pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1))) {
    ++other_goals_;  // strm re-chose its final vertex: another query's answer
    return;
  }
  const ob::OptimizationObjectivePtr opt = objective();
  const ob::Cost c = path->cost(opt);
  if (best_ >= 0 && !opt->isCostBetterThan(c, best_cost_)) return;
  best_ = static_cast<int>(plans_.size()) - 1;
  best_path_ = path;
  best_cost_ = c;
  progress_best_cost_ = c.value();
  ob::PlannerSolution solution(path);
  solution.setPlannerName(getName());
  solution.setOptimized(opt, c, opt->isSatisfied(c));
  pdef_->addSolutionPath(solution);
  if (const auto& report = pdef_->getIntermediateSolutionCallback()) {
    std::vector<const ob::State*> states(path->getStates().begin(), path->getStates().end());
    report(this, states, c);
  }
}

void StrmPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (plans_.empty()) return;
  const StrmPlan& first = plans_.front();
  data.properties["initial cost REAL"] = csvNumber(first.cost);
  data.properties["initial plan time REAL"] = csvNumber(first.time_s);
  data.properties["roadmap build time REAL"] = csvNumber(first.initialize_s);
  data.properties["roadmap vertices INTEGER"] = std::to_string(plans_.back().roadmap_vertices);
  data.properties["cycles INTEGER"] = std::to_string(plans_.size());
  data.properties["plans to other goals INTEGER"] = std::to_string(other_goals_);
  if (best_ < 0) return;
  const StrmPlan& best = plans_[static_cast<std::size_t>(best_)];
  data.properties["strm cost REAL"] = csvNumber(best.cost);
  // PlannerData keeps pointers to the states, not copies: they are best_path_'s, which lives
  // until the next improvement or clear().
  unsigned int previous = 0;
  const std::size_t n = best_path_->getStateCount();
  for (std::size_t i = 0; i < n; ++i) {
    const ob::PlannerDataVertex v(best_path_->getState(static_cast<unsigned int>(i)));
    const unsigned int index = i == 0       ? data.addStartVertex(v)
                               : i + 1 == n ? data.addGoalVertex(v)
                                            : data.addVertex(v);
    if (i > 0) data.addEdge(previous, index);
    previous = index;
  }
}

}  // namespace strm::experiments::baselines
