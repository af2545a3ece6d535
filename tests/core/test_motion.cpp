// Moving objects (core/motion.hpp): paths stay in their region, keep their speed, repeat for a
// seed, and the mean task-point speed of demonstrations with a known answer.
#include "core/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/demonstration.hpp"

namespace strm::core {
namespace {

Vec v2(double x, double y) { return (Vec(2) << x, y).finished(); }

// Path length of p over [0, t_end] at steps of dt (a polyline through the samples).
double pathLength(const MovingPoint& p, double t_end, double dt) {
  double length = 0.0;
  Vec prev = p.at(0.0);
  for (double t = dt; t <= t_end + 1e-12; t += dt) {
    const Vec x = p.at(t);
    length += (x - prev).norm();
    prev = x;
  }
  return length;
}

TEST(MovingPoint, EveryKindStaysInItsRegion) {
  for (MotionKind kind :
       {MotionKind::kConstantVelocity, MotionKind::kRandomWalk, MotionKind::kSinusoid}) {
    const MovingPoint p(kind, v2(3.5, 3.5), v2(5.5, 5.5), v2(4.0, 5.0), 0.7, 11);
    for (double t = 0.0; t < 60.0; t += 0.01) {
      const Vec x = p.at(t);
      ASSERT_GE(x[0], 3.5) << motionName(kind) << " t=" << t;
      ASSERT_LE(x[0], 5.5) << motionName(kind) << " t=" << t;
      ASSERT_GE(x[1], 3.5) << motionName(kind) << " t=" << t;
      ASSERT_LE(x[1], 5.5) << motionName(kind) << " t=" << t;
    }
  }
}

TEST(MovingPoint, ConstantVelocityAndRandomWalkMoveAtTheirSpeed) {
  // Reflection keeps the speed, so the polyline through fine samples is speed x time long (less
  // only where a sample interval holds a bounce or a turn: a few of the 6000 intervals).
  for (MotionKind kind : {MotionKind::kConstantVelocity, MotionKind::kRandomWalk}) {
    const MovingPoint p(kind, v2(0.0, 0.0), v2(2.0, 1.0), v2(0.5, 0.5), 0.4, 3);
    EXPECT_NEAR(pathLength(p, 30.0, 0.005), 0.4 * 30.0, 0.01) << motionName(kind);
  }
}

TEST(MovingPoint, ASinusoidHasTheMeanSpeedAndAmplitudeOfItsDefinition) {
  // Amplitude a quarter of the smaller side (0.25 m); over whole periods the mean speed is the set
  // one. The period is 2 pi / w with w = pi v / (2 A): 4 A / v = 2.5 s at v = 0.4.
  const MovingPoint p(MotionKind::kSinusoid, v2(0.0, 0.0), v2(2.0, 1.0), v2(1.0, 0.5), 0.4, 5);
  EXPECT_NEAR(pathLength(p, 10.0, 0.001), 0.4 * 10.0, 1e-3);
  double farthest = 0.0;
  for (double t = 0.0; t < 2.5; t += 0.001)
    farthest = std::max(farthest, (p.at(t) - p.at(0)).norm());
  EXPECT_NEAR(farthest, 0.25, 1e-6);
  EXPECT_NEAR((p.at(2.5) - p.at(0.0)).norm(), 0.0, 1e-9);  // a whole period later
}

TEST(MovingPoint, AReflectionFoldsTheStraightPathBackAtTheWall) {
  // Start at x = 1.9 heading with some component along x: past the wall at 2 the folded path
  // equals 2 - (unfolded - 2). Compared against the straight line drawn from the same heading.
  const MovingPoint p(MotionKind::kConstantVelocity, v2(0.0, 0.0), v2(2.0, 2.0), v2(1.0, 1.0), 1.0,
                      21);
  const Vec heading = p.at(1e-3) - p.at(0.0);
  const Vec unit = heading / heading.norm();
  for (double t : {0.3, 0.9, 1.7, 4.2}) {
    Vec expect = v2(1.0, 1.0) + t * unit;
    for (int i = 0; i < 2; ++i) {
      double y = std::fmod(expect[i], 4.0);
      if (y < 0) y += 4.0;
      expect[i] = y <= 2.0 ? y : 4.0 - y;
    }
    EXPECT_NEAR((p.at(t) - expect).norm(), 0.0, 1e-9) << "t=" << t;
  }
}

TEST(MovingPoint, IsAPureFunctionOfItsSeedAndJumpDoesNotMove) {
  const MovingPoint a(MotionKind::kRandomWalk, v2(0, 0), v2(2, 2), v2(1, 1), 0.5, 9);
  const MovingPoint b(MotionKind::kRandomWalk, v2(0, 0), v2(2, 2), v2(1, 1), 0.5, 9);
  const MovingPoint c(MotionKind::kRandomWalk, v2(0, 0), v2(2, 2), v2(1, 1), 0.5, 10);
  // Asked in different orders, the same seed gives the same path.
  const Vec late = b.at(17.3);
  for (double t = 0.0; t < 20.0; t += 0.7) EXPECT_EQ(a.at(t), b.at(t));
  EXPECT_EQ(a.at(17.3), late);
  EXPECT_NE(a.at(5.0), c.at(5.0));
  const MovingPoint still(MotionKind::kJump, v2(0, 0), v2(2, 2), v2(1, 1), 0.5, 9);
  EXPECT_EQ(still.at(10.0), v2(1, 1));
}

TEST(MovingPoint, RefusesANegativeSpeedAndAStartOutsideTheRegion) {
  EXPECT_THROW(MovingPoint(MotionKind::kSinusoid, v2(0, 0), v2(1, 1), v2(0.5, 0.5), -1.0, 1),
               InputError);
  EXPECT_THROW(MovingPoint(MotionKind::kSinusoid, v2(0, 0), v2(1, 1), v2(1.5, 0.5), 1.0, 1),
               InputError);
  EXPECT_THROW(MovingPoint(MotionKind::kSinusoid, v2(0, 0), Vec::Ones(3), v2(0.5, 0.5), 1.0, 1),
               InputError);
}

TEST(MeanTaskPointSpeed, OfStraightLinesAtKnownSpeeds) {
  // Two demonstrations along x at 0.5 m/s and 1.5 m/s (dt 0.1 s): the mean is 1 m/s.
  DemoSet set;
  set.dt = 0.1;
  for (double speed : {0.5, 1.5}) {
    Demonstration d;
    d.points = Mat::Zero(2, 11);
    for (int t = 0; t < 11; ++t) d.points(0, t) = speed * 0.1 * t;
    d.configurations = d.points;
    set.demos.push_back(d);
  }
  EXPECT_NEAR(meanTaskPointSpeed(set), 1.0, 1e-12);
  set.dt = 0.0;
  EXPECT_THROW(meanTaskPointSpeed(set), InputError);
}

}  // namespace
}  // namespace strm::core
