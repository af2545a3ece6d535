#pragma once
// How the objects of a moving world move (docs/design.md §17): a landmark (nav2d's beacon,
// Baxter's bowl) or a moving obstacle follows a path that is a pure function of a seed and of
// the time since its motion began, kept inside an axis-aligned region. Scenarios own the truth;
// what the robot learns of it goes through core/sensing.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace strm::core {

/// How an object moves once its motion has begun (the spec's `landmark_motion`).
enum class MotionKind {
  kJump,              ///< "jump": the task's own scripted one-off move (the paper's experiments)
  kConstantVelocity,  ///< "constant-velocity": a straight line at the set speed
  kRandomWalk,        ///< "random-walk": the set speed, the heading turned at random every
                      ///< MovingPoint::kTurnInterval
  kSinusoid,          ///< "sinusoid": back and forth along a seeded direction, with the set mean
                      ///< speed and an amplitude of a quarter of the region's smallest side
  kCrossing,          ///< "crossing": to and fro along the region's longest side at the set
                      ///< speed, first in a seeded sense (a thin region across a corridor: an
                      ///< obstacle that keeps crossing it)
};

/// "jump" | "constant-velocity" | "random-walk" | "sinusoid" | "crossing".
const char* motionName(MotionKind kind);
/// The names above in MotionKind's order (spec choices).
std::vector<std::string> motionNames();

/// x folded into the box [lo, hi] coordinate by coordinate, as a ball bounces off its walls: the
/// point an unbounded path reaches, reflected (a coordinate whose span is 0 is lo's).
Vec reflectIntoBox(Vec x, const Vec& lo, const Vec& hi);

/// A point moving inside the box [lo, hi] from `start` (inside the box) at time 0. The path
/// (straight, a random walk of straight pieces, or a sine) is first laid out unbounded and then
/// reflected into the box coordinate by coordinate, as a ball bounces off the walls: the speed is
/// the path's at every instant and the point never leaves the box. kJump does not move (its
/// scenario scripts the jump). A pure function of its arguments; const calls may extend a lazily
/// drawn random walk, so one object serves one thread.
class MovingPoint {
 public:
  /// Seconds between the random walk's heading changes.
  static constexpr double kTurnInterval = 0.5;
  /// Standard deviation of the random walk's heading change per turn, rad (in the plane; in
  /// higher dimensions each coordinate of the unit heading is perturbed by this much).
  static constexpr double kTurnSigma = 0.6;

  MovingPoint() = default;
  /// `speed` >= 0 in the box's units per second. Throws InputError if the sizes differ, lo > hi
  /// somewhere, start is outside the box or speed is negative or not finite.
  MovingPoint(MotionKind kind, Vec lo, Vec hi, Vec start, double speed, std::uint64_t seed);

  /// Position `tau` seconds after the motion began (tau <= 0: the start).
  Vec at(double tau) const;
  MotionKind kind() const { return kind_; }
  double speed() const { return speed_; }

 private:
  Vec unbounded(double tau) const;

  MotionKind kind_ = MotionKind::kJump;
  Vec lo_, hi_, start_, direction_;
  double speed_ = 0.0, amplitude_ = 0.0, omega_ = 0.0;
  // Random walk: corner k is the unbounded position at k * kTurnInterval, heading k the unit
  // direction taken from it; drawn in order on demand from one seeded generator.
  mutable std::vector<Vec> corners_, headings_;
  mutable Rng rng_;
  // One distribution for the whole walk: a fresh one per call would drop the normal pair it
  // keeps, and the path would depend on the order in which it is asked.
  mutable std::normal_distribution<double> turn_{0.0, kTurnSigma};
};

}  // namespace strm::core
