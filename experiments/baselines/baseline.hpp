#pragma once
// OMPL 1.5 baselines on strm's learned cost (docs/design.md §10): PRM*, LazyPRM*, BIT*, RRT* and
// T-RRT plan the initial query of a trial in the time-augmented space of time_space.hpp, and strm's
// own planner plans the same query; both are sampled as cost reached against wall time.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "core/environment.hpp"
#include "core/replanning_planner.hpp"
#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "experiments/baselines/time_space.hpp"
#include "experiments/families.hpp"
#include "variants/registry.hpp"
#include "variants/variant.hpp"

namespace strm::experiments::baselines {

/// The OMPL planners by name: prmstar, lazyprmstar, bitstar, rrtstar, trrt.
const std::vector<std::string>& plannerNames();
/// InputError naming the planner and the known names unless `name` is one of them.
void validatePlanner(const std::string& name);

/// How an OMPL baseline is run.
struct BaselineSettings {
  double budget_s = 10.0;        ///< wall-clock planning time per run, s; > 0
  double time_weight = 0.0;      ///< distance weight of |d tau|; 0: 1 / w_0 (one step's length)
  double goal_tolerance = 1e-6;  ///< goal reached within this distance of the goal region
  /// Radius of the goal ball around q_goal at step S-1, configuration units; 0: 1e-3 x the
  /// diagonal of the configuration bounds (TimedGoalRegion).
  double goal_radius = 0.0;
  double min_slice_s = 0.005;  ///< the planner is polled after slices of 10% of the elapsed
  double max_slice_s = 0.25;   ///< time, clamped to [min_slice_s, max_slice_s]
};

/// The query: from (start, tau = 0) to (goal, tau = S-1), landmarks fixed.
struct BaselineQuery {
  const core::Environment* env = nullptr;
  const core::TaskModel* model = nullptr;
  core::Landmarks landmarks;
  core::Vec start, goal;
  int quadrature_points = 5;  ///< as strm's roadmap (PlannerSettings::quadrature_points)
};

/// The state of a run after one polling slice.
struct CostSample {
  double time_s = 0.0;  ///< cumulative wall time inside Planner::solve, s
  /// Learned cost (TimedCost::pathCost) of the best path so far that passed checkPath; inf if none.
  double best_cost = std::numeric_limits<double>::infinity();
  bool solved = false;  ///< best_cost is finite
  /// Lowest learned cost of any exact solution returned so far, valid or not, with every motion
  /// costed forward in time (what an undirected roadmap believes it costs); inf if none.
  double symmetric_cost = std::numeric_limits<double>::infinity();
  int rejected_paths = 0;  ///< exact solutions so far that failed checkPath
};

/// One OMPL planner on one query.
struct BaselineRun {
  std::string planner;
  std::vector<CostSample> samples;    ///< one per slice, time increasing
  std::vector<TimedPoint> best_path;  ///< the path of samples.back().best_cost; empty if none
  std::string first_rejection;        ///< why the first rejected path failed (empty if none)
  std::string error;                  ///< what OMPL threw, if it did (the run stops there)
};

/// An independent check of a returned path.
struct PathCheck {
  bool valid = false;
  std::string reason;                                     ///< empty when valid
  double cost = std::numeric_limits<double>::infinity();  ///< TimedCost::pathCost when valid
};
/// Valid: starts at `start`, ends within `tolerance` of the goal region (max(0, |q - goal.q| -
/// goal_radius) + time_weight |tau - goal.tau|), every motion passes TimedCost::isMotionValid (so
/// tau never decreases).
PathCheck checkPath(const TimedCost& cost, const std::vector<TimedPoint>& path,
                    const TimedPoint& start, const TimedPoint& goal, double goal_radius,
                    double time_weight, double tolerance);
/// The (q, tau) points of an OMPL path in makeTimeSpace's space (configuration dimension `dim`).
std::vector<TimedPoint> timedPath(const ompl::geometric::PathGeometric& path, int dim);

/// settings.goal_radius, or its default for the environment.
double goalRadius(const BaselineSettings& settings, const core::Environment& env);

/// The default time weight of a model: 1 / w_0, the configuration length of one state's motion.
double defaultTimeWeight(const core::TaskModel& model);

/// The OMPL side of a query: the time-augmented space, start, goal region and learned cost, as
/// runOmplBaseline and the benchmark (ompl_benchmark.hpp) give them to every planner.
struct TimedProblem {
  std::shared_ptr<const TimedCost> cost;         ///< on query.env, query.landmarks
  double time_weight = 0.0;                      ///< the distance weight of |d tau| in use
  double goal_radius = 0.0;                      ///< goalRadius(settings, *query.env)
  TimedPoint start, goal;                        ///< (query.start, 0) and (query.goal, S-1)
  ompl::base::SpaceInformationPtr si;            ///< makeTimeSpace(cost, time_weight)
  std::shared_ptr<TimedGoalRegion> goal_region;  ///< its threshold settings.goal_tolerance
};
/// Builds the problem of `query`; InputError when the budget is not a positive number of seconds
/// or the start or goal configuration is invalid.
TimedProblem makeTimedProblem(const BaselineQuery& query, const BaselineSettings& settings);
/// A new OMPL planner by name (validatePlanner) on `si`, OMPL's default parameters. T-RRT, which
/// declares no progress property in OMPL 1.5, gets "best cost REAL" (the problem objective's cost
/// of its best exact solution so far), as the other planners have their own.
ompl::base::PlannerPtr makeOmplPlanner(const std::string& name,
                                       const ompl::base::SpaceInformationPtr& si);
/// The objective `planner` plans on (see runOmplBaseline): LearnedMechanicalWorkObjective for
/// trrt, LearnedCostObjective with BackwardMotion::forward_cost for the undirected roadmaps
/// (prmstar, lazyprmstar), LearnedCostObjective with BackwardMotion::infinite otherwise.
ompl::base::OptimizationObjectivePtr plannerObjective(const std::string& planner,
                                                      const TimedProblem& problem);

/// Runs `planner` (validatePlanner) for settings.budget_s and samples its best cost. The tree
/// planners (RRT*, BIT*) see motions backwards in time as +inf, the undirected roadmaps (PRM*,
/// LazyPRM*) weigh every edge by its forward-in-time cost (BackwardMotion), T-RRT plans on
/// LearnedMechanicalWorkObjective and stops at its first exact solution. OMPL's random
/// generator is global in 1.5 (ompl::RNG::setSeed, once per process) and PRM* grows its roadmap
/// in a second thread, so runs are not repeatable bit for bit. Throws InputError on a bad query
/// (invalid start or goal).
BaselineRun runOmplBaseline(const std::string& planner, const BaselineQuery& query,
                            const BaselineSettings& settings);

/// One plan of strm's planner on the initial query.
struct StrmPlan {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();            ///< as strm's search reports it
  double objective_cost = std::numeric_limits<double>::infinity();  ///< TimedCost on its path
  double time_s = 0.0;        ///< cumulative wall time: initialize + every replan up to this one, s
  double initialize_s = 0.0;  ///< wall time of the initial roadmap (untimed set-up in a trial)
  double search_s = 0.0;      ///< wall time of this replanning cycle (expand + search)
  std::size_t roadmap_vertices = 0;
  std::vector<TimedPoint> path;  ///< (q, step) of its plan
};

/// strm's planner on the initial query, one step at a time: the roadmap build (initialize) and
/// then replanning cycles from the start configuration at step 0 with the scenario's starting
/// landmarks, as a trial's first cycle makes them (the trial's generator for the seed, so the
/// first plan is the trial's first plan). runStrmPlans and StrmPlanner (strm_planner.hpp) drive
/// it. `scenario` and `model` must outlive it.
class StrmSession {
 public:
  /// `start` = the scenario's start configuration unless given; the variant's names refer to
  /// `registry`'s policies (nullptr: variants::registry(), strm's own).
  StrmSession(const core::Scenario& scenario, const core::TaskModel& model,
              const variants::VariantSpec& variant, const variants::PlannerSettings& settings,
              long seed, const core::Vec* start = nullptr,
              const variants::Registry* registry = nullptr);
  ~StrmSession();
  StrmSession(const StrmSession&) = delete;
  StrmSession& operator=(const StrmSession&) = delete;

  /// Builds the initial roadmap (N0 samples); returns its wall time, s. Call once, first.
  double initialize();
  /// One replanning cycle from the start (expand + search): the plan, its TimedCost, and
  /// time_s = the cumulative wall time of initialize and every cycle so far.
  StrmPlan cycle();
  /// The learned cost on the scenario's environment and starting landmarks.
  const TimedCost& cost() const { return *cost_; }
  std::shared_ptr<const TimedCost> sharedCost() const { return cost_; }
  double elapsed_s() const { return elapsed_s_; }

 private:
  variants::PlannerSettings settings_;  ///< kept: the planner may refer to it
  std::unique_ptr<core::ReplanningPlanner> planner_;
  core::Rng rng_;
  core::Vec start_;
  core::Landmarks landmarks_;
  std::shared_ptr<const TimedCost> cost_;
  double initialize_s_ = 0.0;
  double elapsed_s_ = 0.0;
};

/// strm's planner on the initial query: the roadmap build (initialize) and first replanning cycle
/// of a trial, exactly as runTrial does them for the seed (the same generator), then further
/// cycles from the same state with the same landmarks (each adds K samples around the guiding
/// path and searches again) until `budget_s` of cumulative wall time is spent, whether or not the
/// first cycles found a plan. The first element is the initial plan (found or not); there is
/// always one. The variant's names refer to `registry`'s policies.
std::vector<StrmPlan> runStrmPlans(const core::Scenario& scenario, const core::TaskModel& model,
                                   const variants::VariantSpec& variant,
                                   const variants::PlannerSettings& settings, long seed,
                                   double budget_s,
                                   const variants::Registry& registry = variants::registry());
/// The initial plan only (runStrmPlans with no budget for further cycles).
StrmPlan runStrmInitialPlan(const core::Scenario& scenario, const core::TaskModel& model,
                            const variants::VariantSpec& variant,
                            const variants::PlannerSettings& settings, long seed);

// ---- CSV (results/baselines/README.md documents the columns)

/// "planner,scenario,seed,time_s,best_cost,solved,symmetric_cost,rejected_paths"
std::string baselineHeader();
/// One row per sample of an OMPL run (each ending in a newline).
std::string baselineRows(const BaselineRun& run, const std::string& scenario, long seed);
/// The index in `plans` of the first plan that found a path (the baselines' q* is its last
/// configuration); -1 when none did. A hard case may need many cycles, each adding samples, before
/// its first plan, as in a trial.
int firstFoundPlan(const std::vector<StrmPlan>& plans);

/// strm's rows, one per plan: time_s = StrmPlan::time_s; best_cost = the lowest objective_cost so
/// far among the plans that end within `goal_radius` of the first found plan's last configuration
/// (the OMPL planners' goal; strm re-chooses its best final vertex every cycle, and a plan to
/// another one answers another query), inf before the first found plan; symmetric_cost = the cost
/// strm's search reports for this plan.
std::string strmRows(const std::vector<StrmPlan>& plans, const std::string& scenario, long seed,
                     double goal_radius);

}  // namespace strm::experiments::baselines
