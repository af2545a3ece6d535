// ctest-labels: threads
// Tests of environments/nav2d: Box2D validity against exact geometry, the success checker on
// hand-made traces, the demonstrator, the scenario generator and learning from the demonstrations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "tests/support/temp_dir.hpp"

namespace strm::environments::nav2d {
namespace {

using core::Vec;
constexpr double kPi = std::numbers::pi;

Vec v2(double x, double y) {
  Vec q(2);
  q << x, y;
  return q;
}

// Exact reference geometry in double precision.
double pointSegmentDistance(const Vec2& c, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).norm();
}

// Signed distance of the closest obstacle boundary to a point (negative inside), and to a segment.
double pointMargin(const std::vector<Circle>& obs, const Vec2& p) {
  double m = 1e9;
  for (const Circle& c : obs) m = std::min(m, (p - c.centre).norm() - c.radius);
  return m;
}
double segmentMargin(const std::vector<Circle>& obs, const Vec2& a, const Vec2& b) {
  double m = 1e9;
  for (const Circle& c : obs) m = std::min(m, pointSegmentDistance(c.centre, a, b) - c.radius);
  return m;
}

std::vector<Circle> randomCircles(core::Rng& rng, int n, double width) {
  std::uniform_real_distribution<double> pos(0.0, width), rad(0.2, 0.8);
  std::vector<Circle> obs;
  for (int i = 0; i < n; ++i) obs.push_back({{pos(rng), pos(rng)}, rad(rng)});
  return obs;
}

// Box2D works in float: points this close to a boundary may be classified either way.
constexpr double kBand = 1e-4;

TEST(Nav2dWorld, StateValidityMatchesAnExactCircleTestOnRandomPoints) {
  core::Rng rng(11);
  const Params params;
  const std::vector<Circle> obs = randomCircles(rng, 32, params.width);
  const World world(params, obs);
  std::uniform_real_distribution<double> u(-0.5, params.width + 0.5);
  int compared = 0, inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p(u(rng), u(rng));
    const double m = pointMargin(obs, p);
    if (std::abs(m) < kBand) continue;
    const bool in_bounds =
        p.x() >= 0.0 && p.x() <= params.width && p.y() >= 0.0 && p.y() <= params.width;
    const bool expected = in_bounds && m > 0.0;
    ASSERT_EQ(world.isStateValid(v2(p.x(), p.y())), expected)
        << "at (" << p.x() << ", " << p.y() << "), margin " << m;
    ASSERT_EQ(world.inObstacle(v2(p.x(), p.y())), m < 0.0);
    ++compared;
    inside += m < 0.0;
  }
  EXPECT_GT(compared, 19000);
  EXPECT_GT(inside, 1000);  // the test exercised both answers
}

TEST(Nav2dWorld, MotionValidityMatchesAnExactSegmentTestOnRandomSegments) {
  core::Rng rng(12);
  const Params params;
  const std::vector<Circle> obs = randomCircles(rng, 32, params.width);
  const World world(params, obs);
  std::uniform_real_distribution<double> u(0.0, params.width), step(-1.5, 1.5);
  int compared = 0, valid = 0, start_inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 a(u(rng), u(rng));
    const Vec2 b = (a + Vec2(step(rng), step(rng))).cwiseMax(0.0).cwiseMin(params.width);
    const double m = segmentMargin(obs, a, b);
    if (std::abs(m) < kBand || std::abs(pointMargin(obs, a)) < kBand ||
        std::abs(pointMargin(obs, b)) < kBand)
      continue;
    ASSERT_EQ(world.isMotionValid(v2(a.x(), a.y()), v2(b.x(), b.y())), m > 0.0)
        << "segment (" << a.x() << ", " << a.y() << ") -> (" << b.x() << ", " << b.y()
        << "), margin " << m;
    ++compared;
    valid += m > 0.0;
    start_inside += pointMargin(obs, a) < 0.0;
  }
  EXPECT_GT(compared, 19000);
  EXPECT_GT(valid, 2000);
  EXPECT_LT(valid, compared - 2000);
  EXPECT_GT(start_inside, 500);  // segments starting inside an obstacle were among them
}

TEST(Nav2dWorld, SegmentCasesThatRayCastsAloneWouldGetWrong) {
  const Params params;
  const World world(params, {{{5.0, 5.0}, 1.0}});
  // Starts inside and leaves: Box2D's ray cast ignores the shape containing the origin.
  EXPECT_FALSE(world.isMotionValid(v2(5.0, 5.0), v2(8.0, 5.0)));
  // Entirely inside.
  EXPECT_FALSE(world.isMotionValid(v2(4.8, 5.0), v2(5.2, 5.1)));
  // Ends inside.
  EXPECT_FALSE(world.isMotionValid(v2(2.0, 5.0), v2(4.5, 5.0)));
  // Both ends outside, crossing through the middle.
  EXPECT_FALSE(world.isMotionValid(v2(2.0, 5.0), v2(8.0, 5.0)));
  // Grazing: passes 1 mm inside the boundary; tangent 1 mm outside.
  EXPECT_FALSE(world.isMotionValid(v2(2.0, 5.999), v2(8.0, 5.999)));
  EXPECT_TRUE(world.isMotionValid(v2(2.0, 6.001), v2(8.0, 6.001)));
  // Reversed directions give the same answers.
  EXPECT_FALSE(world.isMotionValid(v2(8.0, 5.0), v2(5.0, 5.0)));
  EXPECT_FALSE(world.isMotionValid(v2(8.0, 5.999), v2(2.0, 5.999)));
  // Stops just short of the disc.
  EXPECT_TRUE(world.isMotionValid(v2(2.0, 5.0), v2(3.99, 5.0)));
  // Zero-length motions are judged as states.
  EXPECT_TRUE(world.isMotionValid(v2(1.0, 1.0), v2(1.0, 1.0)));
  EXPECT_FALSE(world.isMotionValid(v2(5.0, 5.0), v2(5.0, 5.0)));
  // Out of the square.
  EXPECT_FALSE(world.isMotionValid(v2(1.0, 1.0), v2(-0.1, 1.0)));
  EXPECT_FALSE(world.isStateValid(v2(params.width + 1e-9, 1.0)));
  EXPECT_TRUE(world.isStateValid(v2(params.width, 0.0)));
}

TEST(Nav2dWorld, ObstacleFreeWorldAcceptsEverythingInTheSquare) {
  const Params params;
  const World world(params);
  EXPECT_TRUE(world.isMotionValid(v2(0.0, 0.0), v2(params.width, params.width)));
  EXPECT_EQ(world.dim(), 2);
  EXPECT_EQ(world.pointDim(), 2);
  EXPECT_EQ(world.taskPoint(v2(3.0, 4.0)), v2(3.0, 4.0));
  EXPECT_DOUBLE_EQ(world.travelTime(v2(0.0, 0.0), v2(3.0, 4.0)), 5.0 / params.max_speed);
  EXPECT_EQ(world.lowerBounds(), v2(0.0, 0.0));
  EXPECT_EQ(world.upperBounds(), v2(params.width, params.width));
}

TEST(Nav2dWorld, CopiesAnswerLikeTheOriginal) {
  core::Rng rng(13);
  const Params params;
  const World world(params, randomCircles(rng, 32, params.width));
  World copy = world;
  World moved(params);
  moved = World(world);
  std::uniform_real_distribution<double> u(0.0, params.width);
  for (int i = 0; i < 2000; ++i) {
    const Vec a = v2(u(rng), u(rng)), b = v2(u(rng), u(rng));
    ASSERT_EQ(copy.isStateValid(a), world.isStateValid(a));
    ASSERT_EQ(moved.isMotionValid(a, b), world.isMotionValid(a, b));
  }
}

TEST(Nav2dWorld, ConcurrentQueriesFromTwoThreadsAgreeWithSerialOnes) {
  core::Rng rng(14);
  const Params params;
  const World world(params, randomCircles(rng, 32, params.width));
  std::uniform_real_distribution<double> u(0.0, params.width);
  std::vector<Vec> pts;
  for (int i = 0; i < 4000; ++i) pts.push_back(v2(u(rng), u(rng)));
  std::vector<char> serial(pts.size());
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    serial[i] = world.isStateValid(pts[i]) + 2 * world.isMotionValid(pts[i], pts[i + 1]);
  std::vector<char> r1(pts.size()), r2(pts.size());
  auto work = [&](std::vector<char>& out) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      out[i] = world.isStateValid(pts[i]) + 2 * world.isMotionValid(pts[i], pts[i + 1]);
  };
  std::thread t1(work, std::ref(r1)), t2(work, std::ref(r2));
  t1.join();
  t2.join();
  EXPECT_EQ(r1, serial);
  EXPECT_EQ(r2, serial);
}

TEST(Nav2dWorld, RejectsBadParamsAndObstaclesWithAMessage) {
  Params p;
  p.width = -1.0;
  EXPECT_THROW(World{p}, core::InputError);
  EXPECT_THROW(World(Params{}, {{{1.0, 1.0}, 0.0}}), core::InputError);
  Params q;
  q.goal_region = {{9.0, 9.0}, {11.0, 11.0}};
  try {
    validate(q);
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal_region"), std::string::npos);
  }
}

}  // namespace
}  // namespace strm::environments::nav2d
