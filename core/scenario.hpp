#pragma once
// A test case as the closed-loop simulator sees it (docs/design.md §7): the true world, the start,
// the scripted landmark motion and the success checker. Environments implement it per family; a
// scenario is a pure function of (seed, parameters) and one object serves one trial.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/environment.hpp"
#include "core/types.hpp"

namespace strm::core {

/// The executed motion of a trial, sampled densely enough for a checker (the executor records a
/// sample at least every `Scenario::traceResolution()` of configuration-space distance).
struct ExecutedTrace {
  std::vector<double> time;          ///< simulated seconds
  std::vector<Vec> q;                ///< configuration at each sample
  std::vector<int> step;             ///< task progress s at each sample (0 .. S-1)
  std::vector<Landmarks> landmarks;  ///< true landmark positions at each sample
  int states = 0;                    ///< S of the task model
  bool reached_end = false;          ///< the plan's last point was reached at step S-1
};

/// A checker's judgement: success, or the first reason it failed (a short kebab-case word such as
/// "collision", "entered-beacon", "no-loop", "missed-goal", then details after ": ").
struct Verdict {
  bool success = false;
  std::string reason;  ///< empty on success
  /// Least clearance (m) between the robot and a moving obstacle over the trace (+inf: none);
  /// a measurement beside the judgement, filled in by the executor (trials.csv's
  /// moving_clearance_m).
  double moving_clearance = std::numeric_limits<double>::infinity();
};

/// Which collision checker a planning environment uses: the reference (FCL, Box2D: the general
/// libraries the paper's setting assumes) or a family's closed-form kernel over the same world
/// (command-line names "reference" and "analytic").
enum class CollisionBackend { kReference, kAnalytic };

class Scenario {
 public:
  virtual ~Scenario() = default;

  /// Family name ("nav2d", "baxter") and seed the case was generated from.
  virtual std::string family() const = 0;
  virtual long seed() const = 0;

  /// The true world: robot, bounds and static obstacles; the executor and the checker use it.
  virtual const Environment& environment() const = 0;
  /// The world the planner validates against: the true one, or one with a safety margin around
  /// the obstacles where motions are checked at discrete samples (a sampled check can step over a
  /// graze that the executor's check of a sub-segment then finds). The 'checked' collision
  /// variant plans in it; 'ignored' wraps it and skips obstacles.
  virtual const Environment& planningEnvironment() const { return environment(); }
  /// planningEnvironment() checked by `backend`: the same world, margins and motion sampling.
  /// kReference is planningEnvironment(); a family without an analytic kernel throws InputError.
  virtual const Environment& planningEnvironment(CollisionBackend backend) const {
    if (backend == CollisionBackend::kReference) return planningEnvironment();
    throw InputError(family() + ": no analytic collision backend");
  }
  /// Start configuration (valid in environment() and planningEnvironment()).
  virtual Vec start() const = 0;

  /// Landmark positions now (what the sensor reports), k x L.
  virtual Landmarks landmarks() const = 0;
  /// Told after every executed step where the robot is (q, task step s of `states`, simulated
  /// time); the scenario moves its landmarks when its scripted trigger fires (e.g. nav2d: the
  /// beacon jumps when s reaches a quarter of the task).
  virtual void advance(const Vec& q, int step, int states, double time) = 0;
  /// True once the scripted landmark move has happened (a moving landmark: once it began to move).
  virtual bool landmarksMoved() const = 0;
  /// The true landmarks at simulated time t >= the last advance(), as the motion stands: a
  /// motion that has not begun is taken not to begin (the oracle predictor's view of the future;
  /// docs/design.md §17). The default: landmarks(), for scenarios whose landmarks stay put.
  virtual Landmarks landmarksAt(double t) const {
    static_cast<void>(t);
    return landmarks();
  }
  /// The box landmark l moves in (its coordinates; a coordinate that never changes has lo = hi),
  /// or nothing for a landmark that stays put or moves without bounds: what a robot may know of
  /// its world, used by `kalman_walls` (docs/design.md §17). The default: nothing.
  virtual std::optional<Box> landmarkRegion(int l) const {
    static_cast<void>(l);
    return std::nullopt;
  }
  /// Largest gap of simulated time between trace samples the checker needs while something in
  /// the world moves (+inf: the world moves only when the robot does, so traceResolution()
  /// suffices).
  virtual double traceInterval() const { return std::numeric_limits<double>::infinity(); }

  /// Moving obstacles (docs/design.md §18): how many there are (0, the default: none).
  virtual int movingObstacleCount() const { return 0; }
  /// Their true balls at simulated time t (a pure function of the seed and t; count() ==
  /// movingObstacleCount()).
  virtual Balls movingObstaclesAt(double t) const {
    static_cast<void>(t);
    return {};
  }
  /// Least clearance (m) between the robot moving straight from qa at time ta to qb at tb and
  /// every moving obstacle over that interval, negative on contact (+inf without any). The
  /// executor ends a trial at a contact; the checker reports it as "collision-moving".
  virtual double movingClearance(const Vec& qa, double ta, const Vec& qb, double tb) const {
    static_cast<void>(qa), static_cast<void>(ta), static_cast<void>(qb), static_cast<void>(tb);
    return std::numeric_limits<double>::infinity();
  }

  /// Judges a whole executed trial.
  virtual Verdict judge(const ExecutedTrace& trace) const = 0;
  /// Largest configuration-space gap between trace samples the checker needs.
  virtual double traceResolution() const = 0;
};

}  // namespace strm::core
