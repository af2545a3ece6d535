#pragma once
// strm's planner as an OMPL planner (docs/design.md §10): it answers the initial query of a trial
// in the time-augmented space of time_space.hpp, so strm can stand next to OMPL's planners in
// ompl::tools::Benchmark (ompl_benchmark.hpp) and in any code written against
// ompl::base::Planner.
#include <atomic>
#include <memory>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "experiments/baselines/baseline.hpp"
#include "variants/registry.hpp"
#include "variants/variant.hpp"

namespace strm::experiments::baselines {

/// strm's closed-loop planner (Bowen & Alterovitz, IROS 2014, §IV) on the initial query: from
/// (q0, tau = 0) with the scenario's starting landmarks to the last task step S-1.
///
/// The space information must be the time-augmented space of `makeTimeSpace` for the scenario's
/// environment and the model (configuration dimension d, tau in [0, S-1]); the constructor throws
/// ompl::Exception otherwise. The problem definition's single start state must lie at tau = 0.
///
/// solve(ptc): the first call builds strm's roadmap (initialize: N0 samples biased around the
/// learned guiding path) and searches it, exactly as runStrmPlans does for the seed (the trial's
/// generator, so the first plan is the trial's first plan). That initial plan is not
/// interruptible: the roadmap build and first search run to completion even past `ptc` (the
/// benchmark's time shows it). Then further replanning cycles (K samples around the guiding path,
/// search again) run while `ptc` allows; a later solve() call continues them, clear() starts
/// over. strm chooses its own final configuration (the best final vertex): a plan becomes a
/// solution only if its last state satisfies the problem's goal, so the goal should be a region
/// around strm's own q* (TimedGoalRegion, as in the baselines). Every plan that improves the best
/// cost is added to the problem definition as an exact og::PathGeometric of (q, step) states,
/// costed by the problem's optimization objective (the learned cost when it is
/// LearnedCostObjective; LearnedCostObjective on the session's TimedCost when the problem has
/// none), and reported to an intermediate-solution callback if one is set.
///
/// Progress properties (sampled by ompl::tools::Benchmark): "best cost REAL", "cycles INTEGER".
/// getPlannerData: the best plan's states and motions, and the properties "strm cost REAL" (the
/// cost strm's search reports for the best plan), "initial cost REAL" and "initial plan time REAL"
/// (the first plan: its reported cost; roadmap build + first search, s), "roadmap build time
/// REAL", "roadmap vertices INTEGER", "cycles INTEGER" and "plans to other goals INTEGER".
class StrmPlanner : public ompl::base::Planner {
 public:
  /// `scenario` and `model` must outlive the planner; `seed` is the test case's seed (it seeds
  /// strm's generator as a trial does). Named "strm".
  StrmPlanner(const ompl::base::SpaceInformationPtr& si, const core::Scenario& scenario,
              const core::TaskModel& model, variants::VariantSpec variant,
              variants::PlannerSettings settings, long seed,
              const variants::Registry* registry = nullptr);
  ~StrmPlanner() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Every plan strm made since the last clear(), in order (what strm reported each cycle).
  const std::vector<StrmPlan>& plans() const { return plans_; }
  /// The index in plans() of the best plan that satisfies the goal; -1 if none.
  int bestPlan() const { return best_; }

  long seed() const { return seed_; }
  void setSeed(long seed);

 private:
  /// Records `plan`; adds it as a solution when it reaches the goal and beats the best so far.
  void record(StrmPlan plan);
  ompl::base::OptimizationObjectivePtr objective() const;

  const core::Scenario* scenario_;
  const core::TaskModel* model_;
  variants::VariantSpec variant_;
  variants::PlannerSettings settings_;
  long seed_;
  const variants::Registry* registry_;  ///< nullptr: variants::registry()
  int dim_;
  std::unique_ptr<StrmSession> session_;
  std::vector<StrmPlan> plans_;
  int best_ = -1;
  std::shared_ptr<ompl::geometric::PathGeometric> best_path_;  ///< plans_[best_] as OMPL states
  int other_goals_ = 0;
  ompl::base::Cost best_cost_;
  // Read by the benchmark's progress thread while solve() runs.
  std::atomic<double> progress_best_cost_;
  std::atomic<int> progress_cycles_{0};
};

}  // namespace strm::experiments::baselines
