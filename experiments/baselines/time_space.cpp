#include "experiments/baselines/time_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace strm::experiments::baselines {

namespace ob = ompl::base;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TimedCost::TimedCost(const core::Environment& env, const core::TaskModel& model,
                     core::Landmarks landmarks, int quadrature_points)
    : env_(&env),
      model_(&model),
      landmarks_(std::move(landmarks)),
      rule_(core::QuadratureRule::gaussLegendre(quadrature_points)) {
  const core::FeatureSpec& f = model.features();
  if (f.config_dim != env.dim() || f.point_dim != env.pointDim())
    throw core::InputError(
        "baseline: the task model's config_dim/point_dim do not match the "
        "environment");
  (void)f.offset(landmarks_);  // throws InputError on a landmark the features need but lack
  const int S = model.states();
  crossing_bound_prefix_.assign(S, 0.0);
  for (int k = 1; k < S; ++k)
    crossing_bound_prefix_[k] = crossing_bound_prefix_[k - 1] +
                                std::max(0.0, 0.5 * model.logDet(k) - model.kMin()) +
                                model.advanceCost(k - 1);
}

int TimedCost::step(double tau) const {
  if (!(tau > 0.0)) return 0;
  return static_cast<int>(std::min<double>(std::floor(tau), states() - 1));
}

double TimedCost::stateCost(const core::Vec& q, double tau) const {
  return core::referenceStateCost(*model_, *env_, q, landmarks_, step(tau));
}

double TimedCost::motionCost(const TimedPoint& a, const TimedPoint& b) const {
  if (b.tau < a.tau) return kInf;
  const int sa = step(a.tau), sb = step(b.tau);
  const double dt = b.tau - a.tau;
  const core::Vec dq = b.q - a.q;
  const auto at = [&](double u) -> core::Vec { return a.q + u * dq; };
  double cost = 0.0;
  double u0 = 0.0;
  for (int s = sa; s <= sb; ++s) {
    // The piece at step s ends where tau reaches s + 1 (or at the motion's end).
    const double u1 = s < sb ? std::clamp((s + 1 - a.tau) / dt, 0.0, 1.0) : 1.0;
    const core::Vec q0 = at(u0), q1 = at(u1);
    if ((q1 - q0).norm() > 0.0)
      cost += core::referenceSpatialCost(*model_, *env_, q0, q1, landmarks_, s, rule_);
    if (s < sb) cost += core::referenceTemporalCost(*model_, *env_, q1, landmarks_, s);
    u0 = u1;
  }
  return cost;
}

double TimedCost::pathCost(const std::vector<TimedPoint>& path) const {
  double c = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) c += motionCost(path[i - 1], path[i]);
  return c;
}

double TimedCost::crossingLowerBound(double ta, double tb) const {
  const int lo = step(std::min(ta, tb)), hi = step(std::max(ta, tb));
  return crossing_bound_prefix_[hi] - crossing_bound_prefix_[lo];
}

bool TimedCost::chordClear(const core::Vec& qa, const core::Vec& qb) const {
  if (!model_->hasLandmarkClearance()) return true;
  // As CostedRoadmap::violatesClearance: the chord between the endpoints' task points (exact
  // where p is affine in q, an approximation for an arm).
  const core::Vec pa = env_->taskPoint(qa), pb = env_->taskPoint(qb);
  const core::Vec ab = pb - pa;
  const double len2 = ab.squaredNorm();
  for (int l = 0; l < landmarks_.cols(); ++l) {
    const double r = model_->landmarkClearance(l);
    if (r <= 0.0) continue;
    const core::Vec c = landmarks_.col(l);
    const double u = len2 > 0.0 ? std::clamp((c - pa).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((pa + u * ab - c).squaredNorm() < r * r) return false;
  }
  return true;
}

bool TimedCost::isStateValid(const core::Vec& q) const {
  return env_->isStateValid(q) && chordClear(q, q);
}

bool TimedCost::isMotionValid(const TimedPoint& a, const TimedPoint& b) const {
  if (b.tau < a.tau) return false;
  if (a.tau < 0.0 || b.tau > states() - 1) return false;
  return env_->isMotionValid(a.q, b.q) && chordClear(a.q, b.q);
}

// ---- OMPL

TimedPoint toTimedPoint(const ob::State* state, int dim) {
  const auto* c = state->as<ob::CompoundState>();
  const auto* q = c->as<ob::RealVectorStateSpace::StateType>(0);
  const auto* t = c->as<ob::RealVectorStateSpace::StateType>(1);
  TimedPoint p;
  p.q = Eigen::Map<const core::Vec>(q->values, dim);
  p.tau = t->values[0];
  return p;
}

void fromTimedPoint(const TimedPoint& p, ob::State* state) {
  auto* c = state->as<ob::CompoundState>();
  auto* q = c->as<ob::RealVectorStateSpace::StateType>(0);
  for (int i = 0; i < p.q.size(); ++i) q->values[i] = p.q[i];
  c->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = p.tau;
}

namespace {
class TimedValidityChecker : public ob::StateValidityChecker {
 public:
  TimedValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const TimedCost> cost)
      : ob::StateValidityChecker(si), cost_(std::move(cost)) {}
  bool isValid(const ob::State* s) const override {
    if (!si_->satisfiesBounds(s)) return false;
    return cost_->isStateValid(toTimedPoint(s, cost_->environment().dim()).q);
  }

 private:
  std::shared_ptr<const TimedCost> cost_;
};
}  // namespace

ob::SpaceInformationPtr makeTimeSpace(std::shared_ptr<const TimedCost> cost, double time_weight) {
  const core::Environment& env = cost->environment();
  const int d = env.dim();
  auto config = std::make_shared<ob::RealVectorStateSpace>(d);
  ob::RealVectorBounds qb(d);
  for (int i = 0; i < d; ++i) {
    qb.setLow(i, env.lowerBounds()[i]);
    qb.setHigh(i, env.upperBounds()[i]);
  }
  config->setBounds(qb);
  auto time = std::make_shared<ob::RealVectorStateSpace>(1);
  time->setBounds(0.0, static_cast<double>(cost->states() - 1));
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(config, 1.0);
  space->addSubspace(time, time_weight);
  space->lock();
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<TimedValidityChecker>(si, cost));
  si->setMotionValidator(std::make_shared<TimeMonotoneMotionValidator>(si, cost));
  si->setup();
  return si;
}

TimeMonotoneMotionValidator::TimeMonotoneMotionValidator(const ob::SpaceInformationPtr& si,
                                                         std::shared_ptr<const TimedCost> cost)
    : ob::MotionValidator(si), cost_(std::move(cost)), dim_(cost_->environment().dim()) {}

bool TimeMonotoneMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  // OMPL's valid_/invalid_ counters are not atomic; they are left alone.
  return cost_->isMotionValid(toTimedPoint(s1, dim_), toTimedPoint(s2, dim_));
}

bool TimeMonotoneMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                              std::pair<ob::State*, double>& last_valid) const {
  if (checkMotion(s1, s2)) return true;
  if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
  last_valid.second = 0.0;
  return false;
}

TimedGoalRegion::TimedGoalRegion(const ob::SpaceInformationPtr& si, core::Vec q_goal, int states,
                                 double radius, double time_weight, unsigned int max_samples)
    : ob::GoalSampleableRegion(si),
      q_goal_(std::move(q_goal)),
      tau_goal_(static_cast<double>(states - 1)),
      radius_(radius),
      time_weight_(time_weight),
      max_samples_(max_samples) {}

double TimedGoalRegion::distanceGoal(const ob::State* st) const {
  const TimedPoint p = toTimedPoint(st, static_cast<int>(q_goal_.size()));
  return std::max(0.0, (p.q - q_goal_).norm() - radius_) +
         time_weight_ * std::abs(p.tau - tau_goal_);
}

void TimedGoalRegion::sampleGoal(ob::State* st) const {
  std::vector<double> offset(q_goal_.size());
  rng_.uniformInBall(radius_, offset);
  TimedPoint p{q_goal_, tau_goal_};
  for (std::size_t i = 0; i < offset.size(); ++i) p.q[static_cast<int>(i)] += offset[i];
  fromTimedPoint(p, st);
}

unsigned int TimedGoalRegion::maxSampleCount() const { return max_samples_; }

LearnedCostObjective::LearnedCostObjective(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const TimedCost> cost,
                                           BackwardMotion backward)
    : ob::OptimizationObjective(si),
      cost_(std::move(cost)),
      dim_(cost_->environment().dim()),
      backward_(backward) {
  description_ = "strm learned cost (time-augmented)";
  setCostThreshold(ob::Cost(-1.0));
  const int last = cost_->states() - 1;
  const std::shared_ptr<const TimedCost> c = cost_;
  const int dim = dim_;
  setCostToGoHeuristic([c, dim, last](const ob::State* s, const ob::Goal*) {
    return ob::Cost(c->crossingLowerBound(toTimedPoint(s, dim).tau, last));
  });
}

ob::Cost LearnedCostObjective::stateCost(const ob::State* s) const {
  const TimedPoint p = toTimedPoint(s, dim_);
  return ob::Cost(cost_->stateCost(p.q, p.tau));
}

ob::Cost LearnedCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const TimedPoint a = toTimedPoint(s1, dim_), b = toTimedPoint(s2, dim_);
  if (b.tau < a.tau && backward_ == BackwardMotion::forward_cost)
    return ob::Cost(cost_->motionCost(b, a));
  return ob::Cost(cost_->motionCost(a, b));
}

ob::Cost LearnedCostObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  const auto* t1 = s1->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1);
  const auto* t2 = s2->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1);
  return ob::Cost(cost_->crossingLowerBound(t1->values[0], t2->values[0]));
}

LearnedMechanicalWorkObjective::LearnedMechanicalWorkObjective(
    const ob::SpaceInformationPtr& si, std::shared_ptr<const TimedCost> cost,
    double path_length_weight)
    : ob::MechanicalWorkOptimizationObjective(si, path_length_weight),
      cost_(std::move(cost)),
      dim_(cost_->environment().dim()) {
  description_ = "mechanical work over strm's learned state cost";
}

ob::Cost LearnedMechanicalWorkObjective::stateCost(const ob::State* s) const {
  const TimedPoint p = toTimedPoint(s, dim_);
  return ob::Cost(cost_->stateCost(p.q, p.tau));
}

}  // namespace strm::experiments::baselines
