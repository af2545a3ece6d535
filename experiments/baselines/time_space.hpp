#pragma once
// The time-augmented planning problem the OMPL baselines solve (docs/design.md §10): states (q,
// tau) with q a configuration and tau in [0, S-1] continuous task time, motions straight segments
// in (q, tau) along which tau never decreases, and the learned cost of strm's product graph (paper
// §IV-B, core/edge_cost.hpp) extended to continuous time.
//
// Continuous-time cost. The HMM step of task time tau is s(tau) = min(floor(tau), S-1). A motion
// (q_a, t_a) -> (q_b, t_b), t_b >= t_a, is split at every integer k with s(t_a) < k <= s(t_b)
// (where tau reaches k; k <= S-1). It costs
//   - for every piece at constant step s whose configuration-space length L is > 0:
//       w_s * L * integral_0^1 c_s(phi(q(u))) du  - log a_ss     (strm's spatial edge at step s)
//   - for every crossing into step k, at the configuration q_k where tau = k:
//       c_k(phi(q_k)) - log a_{k-1,k}                           (strm's temporal edge)
// and +infinity when t_b < t_a (time may not run backwards). A piece with L = 0 (waiting) costs
// nothing. So a path whose time advances only by motions (q, s) -> (q, s+1) at integer s, with
// every other motion at constant integer tau, costs exactly what strm's Cartesian product graph
// charges for it. Like strm's graph, the "- log a_ss" term is charged once per motion piece, not
// per unit length: splitting a straight motion into two adds one stay cost.
#include <memory>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/util/RandomNumbers.h>

#include "core/edge_cost.hpp"
#include "core/environment.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"

namespace strm::experiments::baselines {

/// One point of a time-augmented path.
struct TimedPoint {
  core::Vec q;       ///< configuration
  double tau = 0.0;  ///< continuous task time, 0 .. S-1
};

/// The learned cost and the validity rules in the time-augmented space, independent of OMPL.
/// Const and thread-safe (the environment's const methods must be).
class TimedCost {
 public:
  /// `env`, `model` must outlive this. `landmarks` (k x L) as sensed at planning time;
  /// `quadrature_points` Gauss–Legendre nodes per piece (strm's RoadmapSettings). Throws
  /// InputError when the landmarks do not fit the model's features.
  TimedCost(const core::Environment& env, const core::TaskModel& model, core::Landmarks landmarks,
            int quadrature_points);

  int states() const { return model_->states(); }
  const core::Environment& environment() const { return *env_; }
  const core::TaskModel& model() const { return *model_; }

  /// s(tau) = min(floor(tau), S-1), and 0 for tau < 0.
  int step(double tau) const;
  /// c_{s(tau)}(phi(q)) >= 0.
  double stateCost(const core::Vec& q, double tau) const;
  /// The motion cost defined in the file comment; +inf when b.tau < a.tau.
  double motionCost(const TimedPoint& a, const TimedPoint& b) const;
  /// Sum of motionCost over consecutive points (0 for fewer than two points).
  double pathCost(const std::vector<TimedPoint>& path) const;
  /// An admissible lower bound on motionCost between the two times (in either order): the sum,
  /// over the integer steps k crossed, of min_q c_k + (- log a_{k-1,k}) (the Cartesian view's
  /// stepLowerBound).
  double crossingLowerBound(double ta, double tb) const;

  /// q valid in the environment and outside every learned landmark keep-out radius.
  bool isStateValid(const core::Vec& q) const;
  /// b.tau >= a.tau, the environment's straight motion is valid, and the task-point chord stays
  /// outside every keep-out radius (as strm's roadmap checks its edges).
  bool isMotionValid(const TimedPoint& a, const TimedPoint& b) const;

 private:
  bool chordClear(const core::Vec& qa, const core::Vec& qb) const;

  const core::Environment* env_;
  const core::TaskModel* model_;
  core::Landmarks landmarks_;
  core::QuadratureRule rule_;
  std::vector<double> crossing_bound_prefix_;  ///< [k] = sum_{j=1..k} lower bound of entering j
};

// ---- The OMPL side: a compound space (configuration x time), its checkers and objectives.

/// (q, tau) of an OMPL state of the space made by makeTimeSpace.
TimedPoint toTimedPoint(const ompl::base::State* state, int dim);
/// Writes (q, tau) into an OMPL state of that space.
void fromTimedPoint(const TimedPoint& p, ompl::base::State* state);

/// RealVectorStateSpace(d) with the environment's bounds (weight 1) compounded with a
/// RealVectorStateSpace(1) for tau in [0, S-1] (weight `time_weight`: the distance is
/// |q_a - q_b| + time_weight |tau_a - tau_b|); its validity checker and the time-monotone motion
/// validator below are installed and the space information is set up.
ompl::base::SpaceInformationPtr makeTimeSpace(std::shared_ptr<const TimedCost> cost,
                                              double time_weight);

/// Motions valid only forward in time (TimedCost::isMotionValid); no intermediate states checked
/// by OMPL's discretisation (the environment checks the segment itself).
class TimeMonotoneMotionValidator : public ompl::base::MotionValidator {
 public:
  TimeMonotoneMotionValidator(const ompl::base::SpaceInformationPtr& si,
                              std::shared_ptr<const TimedCost> cost);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// On failure reports s1 as the last valid state (fraction 0): the motion is checked as a whole.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  std::shared_ptr<const TimedCost> cost_;
  int dim_;
};

/// What the objective charges for a motion backwards in time.
enum class BackwardMotion {
  infinite,  ///< +inf: the motion does not exist (tree planners: RRT*, BIT*)
  /// the cost of the same segment taken forward in time, the only direction in which it can be
  /// valid: an undirected roadmap (PRM*, LazyPRM*) stores one weight per edge and would otherwise
  /// store +inf for every edge it happened to insert from the later end
  forward_cost,
};

/// The goal: the final step near a goal configuration, {(q, S-1) : |q - q_goal| <= radius}.
/// distanceGoal = max(0, |q - q_goal| - radius) + time_weight |tau - (S-1)|; sampling draws q
/// uniformly in the ball (valid samples only are used by the planners) at tau = S-1, and offers
/// planners `max_samples` goal states (BIT* in OMPL 1.5 pulls goal states until none are left,
/// so the count must be finite). A region rather than one state because OMPL 1.5's PRM connects a
/// new milestone only by motions *from* its older neighbours: a goal state inserted at the start,
/// at the latest time S-1, would never gain an edge, whereas every later goal sample can be reached
/// from older milestones.
class TimedGoalRegion : public ompl::base::GoalSampleableRegion {
 public:
  TimedGoalRegion(const ompl::base::SpaceInformationPtr& si, core::Vec q_goal, int states,
                  double radius, double time_weight, unsigned int max_samples = 100);
  double distanceGoal(const ompl::base::State* st) const override;
  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override;

 private:
  core::Vec q_goal_;
  double tau_goal_, radius_, time_weight_;
  unsigned int max_samples_;
  mutable ompl::RNG rng_;  ///< OMPL's sampleGoal is const; one planner thread samples goals
};

/// The learned cost as an OMPL objective: motionCost = TimedCost::motionCost (asymmetric),
/// stateCost = c_{s(tau)}(q), heuristics from crossingLowerBound, and a cost-to-go heuristic to
/// the final step. Its cost threshold is -1, so no path is ever "good enough" and anytime planners
/// use their whole budget.
class LearnedCostObjective : public ompl::base::OptimizationObjective {
 public:
  LearnedCostObjective(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const TimedCost> cost,
                       BackwardMotion backward = BackwardMotion::infinite);
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
  bool isSymmetric() const override { return backward_ == BackwardMotion::forward_cost; }

 private:
  std::shared_ptr<const TimedCost> cost_;
  int dim_;
  BackwardMotion backward_;
};

/// T-RRT's objective: OMPL's mechanical work (motion cost = positive increase of the state cost
/// plus path_length_weight x distance, MechanicalWorkOptimizationObjective) over the learned state
/// cost c_{s(tau)}(q). T-RRT's transition test needs this form; its paths are still scored with
/// the learned objective.
class LearnedMechanicalWorkObjective : public ompl::base::MechanicalWorkOptimizationObjective {
 public:
  LearnedMechanicalWorkObjective(const ompl::base::SpaceInformationPtr& si,
                                 std::shared_ptr<const TimedCost> cost,
                                 double path_length_weight = 0.00001);
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;

 private:
  std::shared_ptr<const TimedCost> cost_;
  int dim_;
};

}  // namespace strm::experiments::baselines
