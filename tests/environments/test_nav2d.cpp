// Tests of environments/nav2d: Box2D validity against exact geometry, the success checker on
// hand-made traces, the demonstrator, the scenario generator and learning from the demonstrations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "tests/support/sanitized.hpp"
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

// The analytic backend against Box2D on the worlds of seeded scenarios: uniform points and
// segments, and points and segment ends placed 1e-7 to 1e-2 m (log-uniform) inside or outside an
// obstacle's boundary. They must agree wherever the exact clearance is at least kBand.
TEST(Nav2dWorld, TaskPointToWritesTaskPointsValuesOnBothBackends) {
  const Nav2dScenario sc(Params{}, 0);
  core::Rng rng(3);
  std::uniform_real_distribution<double> u(0.0, sc.params().width);
  for (const core::Environment* env :
       {&sc.planningEnvironment(core::CollisionBackend::kReference),
        &sc.planningEnvironment(core::CollisionBackend::kAnalytic)}) {
    for (int n = 0; n < 100; ++n) {
      const Vec q = v2(u(rng), u(rng));
      const Vec want = env->taskPoint(q);
      double got[3] = {0.0, 0.0, -1.0};
      env->taskPointTo(q, got);
      ASSERT_EQ(got[0], want[0]);
      ASSERT_EQ(got[1], want[1]);
      ASSERT_EQ(got[2], -1.0) << "wrote past pointDim()";
    }
  }
}

TEST(Nav2dAnalyticWorld, IsConservativeAgainstBox2dAndAgreesOutsideItsMargin) {
  // Box2D decides in float (within ~kBand of a boundary it may err either way); the analytic
  // world keeps AnalyticWorld::kMargin from every disc, so whatever it accepts Box2D accepts, and
  // they differ only within kMargin + kBand of a boundary.
  const double band = AnalyticWorld::kMargin + kBand;
  long states = 0, motions = 0, near = 0, differ = 0;
  for (const long seed : {0L, 1L, 2L}) {
    const Nav2dScenario sc(Params{}, seed);
    const World& box2d = sc.world();
    const auto& analytic = dynamic_cast<const AnalyticWorld&>(
        sc.planningEnvironment(core::CollisionBackend::kAnalytic));
    EXPECT_EQ(&sc.planningEnvironment(core::CollisionBackend::kReference),
              &sc.planningEnvironment());
    core::Rng rng(static_cast<std::uint64_t>(seed) + 40);
    const double w = sc.params().width;
    std::uniform_real_distribution<double> u(-0.2, w + 0.2), angle(0.0, 2 * kPi), exp(-7.0, -2.0);
    auto nearBoundary = [&] {
      const Circle& c = box2d.obstacles()[rng() % box2d.obstacles().size()];
      const double th = angle(rng), dr = std::pow(10.0, exp(rng)) * (rng() % 2 ? 1.0 : -1.0);
      return Vec2(c.centre + (c.radius + dr) * Vec2(std::cos(th), std::sin(th)));
    };
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p = i % 2 ? Vec2(u(rng), u(rng)) : nearBoundary();
      const Vec q = v2(p.x(), p.y());
      ++states;
      near += i % 2 == 0;
      const bool a = analytic.isStateValid(q), b = box2d.isStateValid(q);
      EXPECT_TRUE(!a || b) << "analytic accepts (" << p.x() << ", " << p.y() << "), Box2D not";
      if (a == b) continue;
      ++differ;
      EXPECT_LT(std::abs(analytic.clearance(q)), band) << "at (" << p.x() << ", " << p.y() << ")";
    }
    std::uniform_real_distribution<double> step(-1.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
      const Vec2 a = i % 2 ? Vec2(u(rng), u(rng)) : nearBoundary();
      const Vec2 b = i % 4 == 0 ? nearBoundary() : Vec2(a + Vec2(step(rng), step(rng)));
      const Vec qa = v2(a.x(), a.y()), qb = v2(b.x(), b.y());
      ++motions;
      const bool va = analytic.isMotionValid(qa, qb), vb = box2d.isMotionValid(qa, qb);
      EXPECT_TRUE(!va || vb) << "analytic accepts (" << a.x() << ", " << a.y() << ") -> (" << b.x()
                             << ", " << b.y() << "), Box2D not";
      if (va == vb) continue;
      ++differ;
      const double m =
          std::min({std::abs(analytic.segmentClearance(qa, qb)), std::abs(analytic.clearance(qa)),
                    std::abs(analytic.clearance(qb))});
      EXPECT_LT(m, band) << "segment (" << a.x() << ", " << a.y() << ") -> (" << b.x() << ", "
                         << b.y() << ")";
    }
  }
  std::printf(
      "%ld states (%ld near a boundary), %ld motions: %ld decided differently, all within "
      "%.1e m\n",
      states, near, motions, differ, band);
  EXPECT_GT(differ, 0) << "the near-boundary draws reach the margin";
}

TEST(Nav2dScenarios, TheReferencePlanningWorldKeepsTheMarginSoEveryPartOfItsMotionsIsValid) {
  // Seed 9001: a motion whose closest point lies 1.6e-8 m inside a disc (in double precision),
  // which Box2D accepts, and a point of it 6.9e-8 m outside the disc, which Box2D finds inside (a
  // hand-over point of a real-clock `full` trial on that motion). So Box2D accepts a motion and
  // rejects a part of it. The planning world, each disc grown by kMargin, refuses the motion.
  {
    const Nav2dScenario sc(Params{}, 9001);
    const Vec a = v2(8.0979375014961068, 6.8696906744159536);
    const Vec b = v2(8.0729069939777567, 7.0545362683718347);
    const Vec on = v2(8.0909179881225093, 6.9215284614792187);
    const auto& exact = dynamic_cast<const AnalyticWorld&>(
        sc.planningEnvironment(core::CollisionBackend::kAnalytic));
    EXPECT_LT(std::abs(exact.segmentClearance(a, b)), 1e-7);
    EXPECT_GT(exact.clearance(on), 0.0);
    EXPECT_LT(exact.clearance(on), 1e-7);
    EXPECT_TRUE(sc.world().isMotionValid(a, b));
    EXPECT_FALSE(sc.world().isStateValid(on));
    EXPECT_FALSE(sc.world().isMotionValid(a, on));
    EXPECT_FALSE(sc.planningEnvironment().isMotionValid(a, b));
  }
  // Motions the planning world accepts, drawn to pass near a disc (their closest point 1e-7 to
  // 1e-2 m outside its grown boundary, log-uniform): every part of each, cut at points rounded
  // anew as the executor's hand-over points and trace samples are, is valid in the true world.
  long accepted = 0, parts = 0;
  for (const long seed : {0L, 1L, 2L}) {
    const Nav2dScenario sc(Params{}, seed);
    const World& truth = sc.world();
    const core::Environment& planning = sc.planningEnvironment();
    EXPECT_NE(&planning, &sc.environment());
    core::Rng rng(static_cast<std::uint64_t>(seed) + 90);
    std::uniform_real_distribution<double> angle(0.0, 2 * kPi), exp(-7.0, -2.0), len(0.05, 1.0),
        u(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
      const Circle& c = truth.obstacles()[rng() % truth.obstacles().size()];
      const double th = angle(rng);
      const Vec2 n(std::cos(th), std::sin(th)), t(-n.y(), n.x());
      const Vec2 p = c.centre + (c.radius + AnalyticWorld::kMargin + std::pow(10.0, exp(rng))) * n;
      const Vec2 pa = p - len(rng) * t, pb = p + len(rng) * t;
      const Vec qa = v2(pa.x(), pa.y()), qb = v2(pb.x(), pb.y());
      if (!planning.isMotionValid(qa, qb)) continue;
      ++accepted;
      for (int k = 0; k < 4; ++k) {
        double u0 = u(rng), u1 = u(rng);
        if (u0 > u1) std::swap(u0, u1);
        const Vec from = qa + u0 * (qb - qa), to = qa + u1 * (qb - qa);
        ++parts;
        ASSERT_TRUE(truth.isMotionValid(from, to))
            << "seed " << seed << ": (" << pa.x() << ", " << pa.y() << ") -> (" << pb.x() << ", "
            << pb.y() << ") accepted, its part from u = " << u0 << " to " << u1 << " not";
      }
    }
  }
  EXPECT_GT(accepted, 20000);  // most draws miss every other disc too
  EXPECT_EQ(parts, 4 * accepted);
}

TEST(Nav2dAnalyticWorld, HasTheWorldsBoundsSettingsAndSizeChecks) {
  const Nav2dScenario sc(Params{}, 3);
  const core::Environment& a = sc.planningEnvironment(core::CollisionBackend::kAnalytic);
  const World& w = sc.world();
  EXPECT_EQ(a.lowerBounds(), w.lowerBounds());
  EXPECT_EQ(a.upperBounds(), w.upperBounds());
  EXPECT_EQ(a.motionResolution(), w.motionResolution());
  EXPECT_EQ(a.travelTime(v2(1, 1), v2(4, 5)), w.travelTime(v2(1, 1), v2(4, 5)));
  EXPECT_EQ(a.taskPoint(v2(2, 3)), v2(2, 3));
  EXPECT_FALSE(a.isStateValid(v2(-0.01, 5)));
  EXPECT_FALSE(a.isMotionValid(v2(1, 1), v2(10.01, 5)));
  EXPECT_THROW(a.isStateValid(Vec::Zero(3)), std::invalid_argument);
  // Just inside an obstacle, inside its margin (Box2D accepts, the analytic world not), and
  // just outside the margin (both accept).
  const Circle& c = w.obstacles().front();
  const auto at = [&](double d) { return v2(c.centre.x() + c.radius + d, c.centre.y()); };
  EXPECT_FALSE(a.isStateValid(at(-1e-6)));
  EXPECT_FALSE(a.isStateValid(at(0.5 * AnalyticWorld::kMargin)));
  EXPECT_TRUE(w.isStateValid(at(0.5 * AnalyticWorld::kMargin)));
  EXPECT_TRUE(a.isStateValid(at(1.5 * AnalyticWorld::kMargin)));
  EXPECT_TRUE(w.isStateValid(at(1.5 * AnalyticWorld::kMargin)));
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

// ---------------------------------------------------------------------------------------------
// The success checker on hand-made traces. Beacon (5, 5), goal (8.5, 8.5), start (1, 1); the loop
// has radius 1 and starts and ends at -45 deg, where its counter-clockwise tangent points at the
// goal.

Params obstacleFree() {
  Params p;
  p.obstacles = 0;
  return p;
}

struct TraceBuilder {
  std::vector<Vec2> q, beacon;
  Vec2 goal{8.5, 8.5};
  // Appends a straight motion to `to` in steps of at most 0.05 m with the current beacon.
  void lineTo(const Vec2& to, const Vec2& b) {
    const Vec2 from = q.back();
    const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / 0.05)));
    for (int i = 1; i <= n; ++i) {
      q.push_back(from + (to - from) * (static_cast<double>(i) / n));
      beacon.push_back(b);
    }
  }
  // Appends an arc of radius r about b from angle a0 to a1 (rad; a1 < a0 goes clockwise).
  void arc(const Vec2& b, double r, double a0, double a1) {
    const int n = static_cast<int>(std::ceil(std::abs(a1 - a0) * r / 0.05));
    for (int i = 1; i <= n; ++i) {
      const double a = a0 + (a1 - a0) * (static_cast<double>(i) / n);
      q.push_back(b + r * Vec2(std::cos(a), std::sin(a)));
      beacon.push_back(b);
    }
  }
  core::ExecutedTrace trace(bool reached_end = true) const {
    core::ExecutedTrace t;
    t.states = 40;
    t.reached_end = reached_end;
    for (std::size_t i = 0; i < q.size(); ++i) {
      t.time.push_back(0.05 * static_cast<double>(i));
      t.q.push_back(v2(q[i].x(), q[i].y()));
      t.step.push_back(static_cast<int>(39 * i / std::max<std::size_t>(1, q.size() - 1)));
      core::Landmarks a(2, 2);
      a << beacon[i].x(), goal.x(), beacon[i].y(), goal.y();
      t.landmarks.push_back(a);
    }
    return t;
  }
};

const Vec2 kBeacon{5.0, 5.0};
constexpr double kLoopStart = -kPi / 4.0;

Vec2 onLoop(const Vec2& b, double a) { return b + Vec2(std::cos(a), std::sin(a)); }

TraceBuilder approach() {
  TraceBuilder t;
  t.q.push_back({1.0, 1.0});
  t.beacon.push_back(kBeacon);
  t.lineTo(onLoop(kBeacon, kLoopStart), kBeacon);
  return t;
}

TEST(Nav2dChecker, ACounterClockwiseLoopThatEndsAtTheGoalSucceeds) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  t.arc(kBeacon, 1.0, kLoopStart, kLoopStart + 2.0 * kPi);
  t.lineTo(t.goal, kBeacon);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_TRUE(v.success) << v.reason;
  EXPECT_EQ(v.reason, "");
  double rise = 0.0;
  EXPECT_NEAR(windingAngle(t.q, t.beacon, &rise), 3.0 * kPi, 0.05);
  EXPECT_NEAR(rise, 3.0 * kPi, 0.05);
}

TEST(Nav2dChecker, AClockwiseLoopFailsWithNoLoop) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  t.arc(kBeacon, 1.0, kLoopStart, kLoopStart - 2.0 * kPi);
  t.lineTo(t.goal, kBeacon);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason.rfind("no-loop: ", 0), 0u) << v.reason;
}

TEST(Nav2dChecker, GoingPastTheBeaconWithoutALoopFailsWithNoLoop) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  t.lineTo(t.goal, kBeacon);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("no-loop: ", 0), 0u) << v.reason;
}

TEST(Nav2dChecker, AClockwiseDetourThenACounterClockwiseLoopStillCountsTheLoop) {
  // The net turn is only about pi, but a full counter-clockwise turn happened within the trace.
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t;
  t.q.push_back({1.0, 1.0});
  t.beacon.push_back(kBeacon);
  t.lineTo(onLoop(kBeacon, 5.0 * kPi / 4.0), kBeacon);
  t.arc(kBeacon, 1.0, 5.0 * kPi / 4.0, kPi / 4.0);  // clockwise over the top to the north-east
  t.arc(kBeacon, 1.0, kPi / 4.0, kPi / 4.0 + 2.0 * kPi + 0.3);
  t.lineTo(t.goal, kBeacon);
  double rise = 0.0;
  const double total = windingAngle(t.q, t.beacon, &rise);
  EXPECT_NEAR(total, kPi, 0.3);
  EXPECT_GE(rise, 2.0 * kPi);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_TRUE(v.success) << v.reason;
}

TEST(Nav2dChecker, ALoopAroundAMovingBeaconSucceeds) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  // A quarter of the way round the loop, the beacon jumps 1 m sideways of the robot; the robot
  // moves across to the same angle about the new beacon and completes the loop about it.
  const double at_jump = kLoopStart + kPi / 2.0;
  t.arc(kBeacon, 1.0, kLoopStart, at_jump);
  const Vec2 moved = kBeacon + Vec2(std::cos(at_jump + kPi / 2.0), std::sin(at_jump + kPi / 2.0));
  t.lineTo(onLoop(moved, at_jump), moved);
  t.arc(moved, 1.0, at_jump, kLoopStart + 2.0 * kPi);
  t.lineTo(t.goal, moved);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_TRUE(v.success) << v.reason;
}

TEST(Nav2dChecker, LoopingOnlyAroundTheOldBeaconPositionFailsWithNoLoop) {
  // After the jump the robot finishes its circle about where the beacon used to be; the beacon
  // has moved so far that this circle no longer goes around it.
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  const double at_jump = kLoopStart + kPi / 2.0;  // robot at the north-east of the old beacon
  t.arc(kBeacon, 1.0, kLoopStart, at_jump);
  const Vec2 moved = kBeacon + 2.2 * Vec2(std::cos(at_jump + kPi), std::sin(at_jump + kPi));
  t.beacon.back() = moved;  // the jump happens at this sample
  const std::size_t before = t.q.size();
  t.arc(kBeacon, 1.0, at_jump, kLoopStart + 2.0 * kPi);
  for (std::size_t i = before; i < t.beacon.size(); ++i) t.beacon[i] = moved;
  t.lineTo(t.goal, moved);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("no-loop: ", 0), 0u) << v.reason;
}

TEST(Nav2dChecker, APathThroughTheBeaconFailsWithEnteredBeacon) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t;
  t.q.push_back({1.0, 1.0});
  t.beacon.push_back(kBeacon);
  t.lineTo(t.goal, kBeacon);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("entered-beacon: ", 0), 0u) << v.reason;
}

TEST(Nav2dChecker, ASegmentCuttingTheBeaconBetweenSamplesFailsWithEnteredBeacon) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t;
  t.q = {{4.0, 4.0}, {6.0, 6.2}, t.goal};  // no sample inside the disc, the first segment is
  t.beacon = {kBeacon, kBeacon, kBeacon};
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("entered-beacon: ", 0), 0u) << v.reason;
}

TEST(Nav2dChecker, ABeaconThatJumpsOntoTheRobotFailsWithEnteredBeacon) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  t.arc(kBeacon, 1.0, kLoopStart, kLoopStart + 0.5);
  t.beacon.back() = t.q.back() + Vec2(0.1, 0.0);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("entered-beacon: ", 0), 0u) << v.reason;
}

TEST(Nav2dChecker, APathThroughAnObstacleFailsWithCollision) {
  const Nav2dScenario scenario(Params{}, 3);
  const Circle& c = scenario.world().obstacles().front();
  TraceBuilder t;
  t.q = {Vec2(1.0, 1.0), c.centre, Vec2(1.0, 1.0)};
  t.beacon = {kBeacon, kBeacon, kBeacon};
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("collision: ", 0), 0u) << v.reason;
  // Two samples either side of an obstacle: only the segment between them collides.
  const Vec2 a = c.centre + Vec2(c.radius + 0.02, 0.0), b = c.centre - Vec2(c.radius + 0.02, 0.0);
  t.q = {a, b};
  t.beacon = {kBeacon, kBeacon};
  if (scenario.world().isStateValid(v2(a.x(), a.y())) &&
      scenario.world().isStateValid(v2(b.x(), b.y()))) {
    const core::Verdict w = scenario.judge(t.trace());
    EXPECT_EQ(w.reason.rfind("collision: ", 0), 0u) << w.reason;
  }
}

TEST(Nav2dChecker, LeavingTheWorldFailsWithCollision) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t;
  t.q = {{1.0, 1.0}, {-0.5, 1.0}, {1.0, 1.0}};
  t.beacon = {kBeacon, kBeacon, kBeacon};
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("collision: ", 0), 0u) << v.reason;
  EXPECT_NE(v.reason.find("leaves the world"), std::string::npos) << v.reason;
}

TEST(Nav2dChecker, EndingFarFromTheGoalFailsWithMissedGoal) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  t.arc(kBeacon, 1.0, kLoopStart, kLoopStart + 2.0 * kPi);
  t.lineTo({7.5, 8.5}, kBeacon);
  const core::Verdict v = scenario.judge(t.trace());
  EXPECT_EQ(v.reason.rfind("missed-goal: ", 0), 0u) << v.reason;
  // Within the tolerance it passes.
  t.lineTo(t.goal + Vec2(-0.4, 0.0), kBeacon);
  EXPECT_TRUE(scenario.judge(t.trace()).success);
}

TEST(Nav2dChecker, ATraceThatDidNotReachThePlansEndFailsWithNotFinished) {
  const Nav2dScenario scenario(obstacleFree(), 1);
  TraceBuilder t = approach();
  t.arc(kBeacon, 1.0, kLoopStart, kLoopStart + 2.0 * kPi);
  t.lineTo(t.goal, kBeacon);
  EXPECT_EQ(scenario.judge(t.trace(false)).reason.rfind("not-finished: ", 0), 0u);
  EXPECT_EQ(scenario.judge(core::ExecutedTrace{}).reason.rfind("not-finished: ", 0), 0u);
  core::ExecutedTrace broken = t.trace();
  broken.time.pop_back();
  EXPECT_THROW(scenario.judge(broken), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The demonstrator.

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

std::vector<Vec2> columns(const core::Mat& m) {
  std::vector<Vec2> v;
  for (int t = 0; t < m.cols(); ++t) v.emplace_back(m(0, t), m(1, t));
  return v;
}

TEST(Nav2dDemonstrations, SevenDemonstrationsEachLoopCounterClockwiseOnceFromTheFixedStart) {
  const Params params;
  const core::DemoSet set = makeDemonstrations(params, 5);
  ASSERT_EQ(set.demos.size(), 7u);
  EXPECT_NO_THROW(set.validate("nav2d demos", learnSettings().states));
  EXPECT_EQ(set.robot, "nav2d");
  EXPECT_DOUBLE_EQ(set.dt, params.demo_dt);
  EXPECT_EQ(set.features.landmarks, (std::vector<int>{0, 1}));
  EXPECT_TRUE(set.features.use_config);
  const World world(params);
  std::vector<int> lengths;
  for (const core::Demonstration& d : set.demos) {
    const Vec2 beacon = d.landmarks.col(0), goal = d.landmarks.col(1);
    EXPECT_TRUE(params.beacon_region.contains(beacon));
    EXPECT_TRUE(params.goal_region.contains(goal));
    EXPECT_EQ(d.points, d.configurations);
    const std::vector<Vec2> q = columns(d.configurations);
    EXPECT_EQ(q.front(), params.start);
    EXPECT_EQ(q.back(), goal);
    double closest = 1e9, fastest = 0.0;
    for (std::size_t t = 0; t < q.size(); ++t) {
      EXPECT_TRUE(world.isStateValid(v2(q[t].x(), q[t].y())));
      closest = std::min(closest, (q[t] - beacon).norm());
      if (t > 0) fastest = std::max(fastest, (q[t] - q[t - 1]).norm() / set.dt);
    }
    EXPECT_GT(closest, params.beacon_radius * 1.2);  // out of the disc with margin
    EXPECT_LE(fastest, params.max_speed);
    double rise = 0.0;
    const double total = windingAngle(q, std::vector<Vec2>(q.size(), beacon), &rise);
    EXPECT_GT(total, 2.0 * kPi);  // one loop plus going past the beacon ...
    EXPECT_LT(total, 4.0 * kPi);  // ... but not two loops
    EXPECT_GE(rise, 2.0 * kPi);
    // The path crosses itself where the loop closes.
    bool crosses = false;
    for (std::size_t i = 0; i + 1 < q.size() && !crosses; ++i)
      for (std::size_t j = i + 2; j + 1 < q.size() && !crosses; ++j)
        crosses = segmentsCross(q[i], q[i + 1], q[j], q[j + 1]);
    EXPECT_TRUE(crosses);
    lengths.push_back(d.frames());
  }
  // Timing varies between demonstrations.
  EXPECT_GT(*std::max_element(lengths.begin(), lengths.end()),
            *std::min_element(lengths.begin(), lengths.end()) + 10);
}

TEST(Nav2dDemonstrations, DemonstrationsAreAPureFunctionOfTheSeed) {
  const core::DemoSet a = makeDemonstrations(Params{}, 9), b = makeDemonstrations(Params{}, 9);
  const core::DemoSet c = makeDemonstrations(Params{}, 10);
  ASSERT_EQ(a.demos.size(), b.demos.size());
  for (std::size_t i = 0; i < a.demos.size(); ++i) {
    EXPECT_EQ(a.demos[i].configurations, b.demos[i].configurations);
    EXPECT_EQ(a.demos[i].landmarks, b.demos[i].landmarks);
  }
  EXPECT_NE(a.demos[0].landmarks, c.demos[0].landmarks);
}

TEST(Nav2dDemonstrations, SavedDemonstrationsLoadBackUnchanged) {
  const core::DemoSet set = makeDemonstrations(Params{}, 2);
  const strm::testing::TempDir dir;
  const std::string path = dir.file("nav2d_demos.json");
  core::saveDemoSet(set, path);
  const core::DemoSet back = core::loadDemoSet(path);
  EXPECT_EQ(back.robot, "nav2d");
  EXPECT_DOUBLE_EQ(back.dt, set.dt);
  EXPECT_EQ(back.features.landmarks, set.features.landmarks);
  EXPECT_EQ(back.landmark_names, set.landmark_names);
  ASSERT_EQ(back.demos.size(), set.demos.size());
  for (std::size_t i = 0; i < set.demos.size(); ++i) {
    EXPECT_TRUE(back.demos[i].configurations.isApprox(set.demos[i].configurations, 1e-12));
    EXPECT_TRUE(back.demos[i].points.isApprox(set.demos[i].points, 1e-12));
    EXPECT_TRUE(back.demos[i].landmarks.isApprox(set.demos[i].landmarks, 1e-12));
  }
}

TEST(Nav2dDemonstrations, ALearnedModelEndsAtTheGoalAndStartsAtTheStart) {
  const Params params;
  const core::DemoSet set = makeDemonstrations(params, 4);
  core::LearnReport report;
  const core::TaskModel model = core::learnTaskModel(set, learnSettings(), &report);
  ASSERT_EQ(model.states(), learnSettings().states);
  Vec2 mean_goal = Vec2::Zero();
  for (const core::Demonstration& d : set.demos) mean_goal += d.landmarks.col(1);
  mean_goal /= static_cast<double>(set.demos.size());
  const Vec& last = model.mean(model.states() - 1);
  EXPECT_LT((Vec2(last[0], last[1]) - mean_goal).norm(), 0.3);
  EXPECT_LT(Vec2(last[4], last[5]).norm(), 0.2);  // position relative to the goal ~ 0
  const Vec& first = model.mean(0);
  EXPECT_LT((Vec2(first[0], first[1]) - params.start).norm(), 0.3);
}

// ---------------------------------------------------------------------------------------------
// Test cases.

TEST(Nav2dScenarios, ACaseIsAPureFunctionOfItsSeed) {
  const Nav2dScenario a(Params{}, 7), b(Params{}, 7), c(Params{}, 8);
  ASSERT_EQ(a.world().obstacles().size(), b.world().obstacles().size());
  for (std::size_t i = 0; i < a.world().obstacles().size(); ++i) {
    EXPECT_EQ(a.world().obstacles()[i].centre, b.world().obstacles()[i].centre);
    EXPECT_EQ(a.world().obstacles()[i].radius, b.world().obstacles()[i].radius);
  }
  EXPECT_EQ(a.landmarks(), b.landmarks());
  EXPECT_EQ(a.beaconAfter(), b.beaconAfter());
  EXPECT_NE(a.landmarks(), c.landmarks());
  EXPECT_NE(a.world().obstacles()[0].centre, c.world().obstacles()[0].centre);
  EXPECT_EQ(a.family(), "nav2d");
  EXPECT_EQ(a.seed(), 7);
}

TEST(Nav2dScenarios, FifteenClearLoopCasesHave32ObstaclesAndKeepStartGoalAndBeaconClear) {
  Params p;
  p.placement = Placement::clear_loop;
  const double jump = p.jump_fraction * p.width;
  for (long seed = 1; seed <= 15; ++seed) {
    const std::unique_ptr<core::Scenario> base = makeScenario(p, seed);
    const auto& s = dynamic_cast<const Nav2dScenario&>(*base);
    const Description d = s.describe();
    ASSERT_EQ(d.obstacles.size(), 32u) << "seed " << seed;
    EXPECT_TRUE(p.beacon_region.contains(d.beacon_before));
    EXPECT_TRUE(p.goal_region.contains(d.goal));
    EXPECT_TRUE(s.environment().isStateValid(s.start()));
    EXPECT_TRUE(s.environment().isStateValid(v2(d.goal.x(), d.goal.y())));
    for (const Circle& c : d.obstacles) {
      EXPECT_GE(c.radius, p.obstacle_radius_min);
      EXPECT_LE(c.radius, p.obstacle_radius_max);
      EXPECT_GE((c.centre - p.start).norm() - c.radius, p.start_clearance);
      EXPECT_GE((c.centre - d.goal).norm() - c.radius, p.start_clearance);
      EXPECT_GE((c.centre - d.beacon_before).norm() - c.radius,
                jump + p.beacon_radius + p.beacon_clearance);
    }
    const core::Landmarks a = s.landmarks();
    EXPECT_EQ(Vec2(a.col(0)), d.beacon_before);
    EXPECT_EQ(Vec2(a.col(1)), d.goal);
    EXPECT_FALSE(s.landmarksMoved());
  }
}

TEST(Nav2dScenarios, TheBeaconJumpsTenPercentOfTheWidthOnceAtAQuarterOfTheTask) {
  const Params p;
  for (long seed = 1; seed <= 15; ++seed) {
    Nav2dScenario s(p, seed);
    const Vec2 before = s.beaconBefore();
    const Vec start = s.start();
    s.advance(start, 0, 40, 0.0);
    s.advance(start, 9, 40, 5.0);
    EXPECT_FALSE(s.landmarksMoved());
    EXPECT_EQ(Vec2(s.landmarks().col(0)), before);
    const Vec robot = v2(before.x(), before.y() - 1.0);
    s.advance(robot, 10, 40, 6.0);  // 10 >= 40 / 4
    ASSERT_TRUE(s.landmarksMoved());
    const Vec2 after = s.landmarks().col(0);
    EXPECT_NEAR((after - before).norm(), 0.1 * p.width, 1e-12);
    EXPECT_EQ(s.beaconAfter(), after);
    EXPECT_EQ(s.jumpStep(), 10);
    EXPECT_DOUBLE_EQ(s.jumpTime(), 6.0);
    EXPECT_GT((Vec2(robot[0], robot[1]) - after).norm(), p.beacon_radius);
    for (const Circle& c : s.world().obstacles())
      EXPECT_GE((c.centre - after).norm() - c.radius, p.beacon_radius + p.beacon_clearance);
    EXPECT_EQ(Vec2(s.landmarks().col(1)), s.goal());  // the goal stays
    // Only once.
    s.advance(robot, 20, 40, 12.0);
    s.advance(robot, 39, 40, 20.0);
    EXPECT_EQ(Vec2(s.landmarks().col(0)), after);
    EXPECT_EQ(s.jumpStep(), 10);
  }
  // With S = 41 a quarter is 10.25: step 10 is not enough. A malformed configuration is an error.
  EXPECT_THROW(Nav2dScenario(p, 1).advance(Vec(3), 30, 40, 1.0), std::invalid_argument);
  Nav2dScenario s(p, 1);
  s.advance(s.start(), 10, 41, 1.0);
  EXPECT_FALSE(s.landmarksMoved());
  s.advance(s.start(), 11, 41, 2.0);
  EXPECT_TRUE(s.landmarksMoved());
}

TEST(Nav2dScenarios, TheJumpAvoidsLandingOnTheRobot) {
  const Params p;
  for (long seed = 1; seed <= 15; ++seed) {
    Nav2dScenario s(p, seed);
    const Vec2 nominal = s.beaconAfter();
    // The robot stands where the beacon would have gone.
    s.advance(v2(nominal.x(), nominal.y()), 20, 40, 1.0);
    const Vec2 after = s.landmarks().col(0);
    EXPECT_NEAR((after - s.beaconBefore()).norm(), 0.1 * p.width, 1e-12);
    EXPECT_GT((after - nominal).norm(), p.beacon_radius + p.robot_jump_margin) << "seed " << seed;
  }
}

TEST(Nav2dScenarios, PaperPlacementKeepsOffStartGoalAndBeaconDiscOnly) {
  const Params p;  // paper placement
  const double zone = p.jump_fraction * p.width + p.beacon_radius + p.beacon_clearance;
  int seeds_with_an_obstacle_on_the_loop = 0;
  for (long seed : {1L, 2L, 3L, 4L, 5L, 6L, 7L, 8L, 9L, 10L, 100000L, 100001L, 100002L}) {
    const Nav2dScenario s(p, seed);
    const Description d = s.describe();
    ASSERT_EQ(d.obstacles.size(), 32u) << "seed " << seed;
    bool inside_old_zone = false;
    for (const Circle& c : d.obstacles) {
      EXPECT_GE((c.centre - p.start).norm() - c.radius, p.start_clearance) << "seed " << seed;
      EXPECT_GE((c.centre - d.goal).norm() - c.radius, p.start_clearance) << "seed " << seed;
      EXPECT_GE((c.centre - d.beacon_before).norm() - c.radius, p.beacon_radius) << "seed " << seed;
      inside_old_zone = inside_old_zone || (c.centre - d.beacon_before).norm() - c.radius < zone;
    }
    seeds_with_an_obstacle_on_the_loop += inside_old_zone;
    // A corridor around the beacon and on to the goal, before and after the jump.
    EXPECT_TRUE(hasLoopCorridor(p, d.obstacles, d.beacon_before, d.goal)) << "seed " << seed;
    EXPECT_TRUE(hasLoopCorridor(p, d.obstacles, d.beacon_after, d.goal)) << "seed " << seed;
    // The jump stays admissible: its disc is clear of obstacles by the clearance.
    for (const Circle& c : d.obstacles)
      EXPECT_GE((c.centre - d.beacon_after).norm() - c.radius, p.beacon_radius + p.beacon_clearance)
          << "seed " << seed;
    EXPECT_NEAR((d.beacon_after - d.beacon_before).norm(), p.jump_fraction * p.width, 1e-12);
    // Deterministic per seed.
    const Description again = Nav2dScenario(p, seed).describe();
    ASSERT_EQ(again.obstacles.size(), d.obstacles.size());
    for (std::size_t i = 0; i < d.obstacles.size(); ++i) {
      EXPECT_EQ(again.obstacles[i].centre, d.obstacles[i].centre);
      EXPECT_EQ(again.obstacles[i].radius, d.obstacles[i].radius);
    }
    EXPECT_EQ(again.beacon_after, d.beacon_after);
  }
  // Most cases put an obstacle where the clear-loop placement would not.
  EXPECT_GE(seeds_with_an_obstacle_on_the_loop, 10);
}

TEST(Nav2dScenarios, PaperPlacementLeavesALoopCorridorWhereverTheRobotMakesTheBeaconJump) {
  // advance() may pass over the nominal direction when the robot is in its way; the direction it
  // takes instead must leave a loop corridor too. Robots on two rings around the beacon, 12
  // bearings each. (Before the constructor checked every candidate, this held by luck: no seed
  // in 1-300 broke it with the robot 1 m away.)
  const Params p;
  int off_nominal = 0;
  for (long seed = 1; seed <= strm::testing::unlessSanitized(10, 3); ++seed) {
    for (int bearing = 0; bearing < 12; ++bearing) {
      for (double d : {0.8, 1.2}) {
        Nav2dScenario s(p, seed);
        const Description before = s.describe();
        const double a = bearing * std::numbers::pi / 6.0;
        const Vec2 robot = before.beacon_before + d * Vec2(std::cos(a), std::sin(a));
        s.advance(v2(robot.x(), robot.y()), 20, 40, 1.0);
        const Vec2 after = s.landmarks().col(0);
        off_nominal += (after - before.beacon_after).norm() > 1e-12;
        EXPECT_TRUE(hasLoopCorridor(p, before.obstacles, after, before.goal))
            << "seed " << seed << ", robot at bearing " << bearing * 30 << " deg, " << d << " m";
      }
    }
  }
  EXPECT_GT(off_nominal, 0);  // the robot did make some jumps leave the nominal direction
}

TEST(Nav2dScenarios, TheLoopCorridorTestRejectsAWalledBeaconAndAWalledGoal) {
  const Params p;
  const Vec2 beacon(4.5, 4.5), goal(8.5, 8.5);
  EXPECT_TRUE(hasLoopCorridor(p, {}, beacon, goal));
  // A closed ring of discs around the beacon: the robot cannot reach the beacon, but a loop
  // around the whole ring still goes once around the beacon.
  std::vector<Circle> ring;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * kPi * k / 24;
    ring.push_back({beacon + 1.2 * Vec2(std::cos(a), std::sin(a)), 0.3});
  }
  EXPECT_TRUE(hasLoopCorridor(p, ring, beacon, goal));
  // Joined to the bottom edge by a wall, it leaves no loop.
  std::vector<Circle> anchored = ring;
  for (double y = 0.0; y <= 3.3; y += 0.3) anchored.push_back({{4.5, y}, 0.2});
  EXPECT_FALSE(hasLoopCorridor(p, anchored, beacon, goal));
  // A wall from the beacon disc to the bottom edge: the robot reaches both sides of the beacon
  // and the goal, but cannot go around it.
  std::vector<Circle> wall;
  for (double y = 0.0; y <= 4.0; y += 0.3) wall.push_back({{4.5, y}, 0.2});
  EXPECT_FALSE(hasLoopCorridor(p, wall, beacon, goal));
  // The same wall with a gap wider than the corridor: a loop exists again.
  std::vector<Circle> gap;
  for (const Circle& c : wall)
    if (c.centre.y() < 1.5 || c.centre.y() > 2.5) gap.push_back(c);
  EXPECT_TRUE(hasLoopCorridor(p, gap, beacon, goal));
  // A box around the goal.
  std::vector<Circle> box;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * kPi * k / 16;
    box.push_back({goal + 0.7 * Vec2(std::cos(a), std::sin(a)), 0.2});
  }
  EXPECT_FALSE(hasLoopCorridor(p, box, beacon, goal));
}

TEST(Nav2dHomotopy, PathsOnTheSameSideOfAnObstacleAreInOneClass) {
  const std::vector<Circle> obs = {{{5.0, 5.0}, 0.5}, {{5.0, 8.0}, 0.5}};
  // From (2, 5) to (8, 5): below the first obstacle, twice with different shapes.
  const std::vector<Vec2> low = {{2, 5}, {3, 3.5}, {7, 3.5}, {8, 5}};
  const std::vector<Vec2> lower = {{2, 5}, {4, 2}, {6, 1.5}, {7.5, 4}, {8, 5}};
  EXPECT_TRUE(homotopyDifference(low, lower, obs).empty());
  EXPECT_TRUE(homotopyDifference(low, low, obs).empty());
  // Above the first obstacle but below the second: differs about obstacle 0 only.
  const std::vector<Vec2> high = {{2, 5}, {3, 6.5}, {7, 6.5}, {8, 5}};
  EXPECT_EQ(homotopyDifference(low, high, obs), std::vector<int>{0});
  EXPECT_EQ(homotopyDifference(high, low, obs), std::vector<int>{0});
  // Above both: differs about both.
  const std::vector<Vec2> top = {{2, 5}, {2, 9.5}, {8, 9.5}, {8, 5}};
  EXPECT_EQ(homotopyDifference(low, top, obs), (std::vector<int>{0, 1}));
  // An extra loop around obstacle 1 changes the class too.
  const std::vector<Vec2> loop = {{2, 5}, {3, 6.5}, {5, 6.8}, {6, 8}, {5, 9.2},
                                  {4, 8}, {5, 6.8}, {7, 6.5}, {8, 5}};
  EXPECT_EQ(homotopyDifference(high, loop, obs), std::vector<int>{1});
  // Ends that differ slightly are joined by a segment.
  const std::vector<Vec2> low_end = {{2, 5}, {3, 3.5}, {7, 3.5}, {8.2, 5.1}};
  EXPECT_TRUE(homotopyDifference(low, low_end, obs).empty());
  // Degenerate paths.
  EXPECT_TRUE(homotopyDifference({}, {}, obs).empty());
}

TEST(Nav2dScenarios, TheDemonstratedPathsOfAnyCaseSucceedWithoutObstaclesOrMotion) {
  // A demonstration replayed as a trace in its own (obstacle-free, static) world passes the
  // checker.
  Params p = obstacleFree();
  const core::DemoSet set = makeDemonstrations(p, 3);
  const Nav2dScenario scenario(p, 1);
  for (const core::Demonstration& d : set.demos) {
    core::ExecutedTrace t;
    t.states = 40;
    t.reached_end = true;
    for (int i = 0; i < d.frames(); ++i) {
      t.time.push_back(i * set.dt);
      t.q.push_back(d.configurations.col(i));
      t.step.push_back(39 * i / (d.frames() - 1));
      t.landmarks.push_back(d.landmarks);
    }
    const core::Verdict v = scenario.judge(t);
    EXPECT_TRUE(v.success) << v.reason;
  }
}

// The region a moving beacon stays in is what the scenario reports for kalman_walls: the truth
// never leaves it over 30 s at twice the demonstrations' speed; the goal and a jumping beacon
// report none.
TEST(Nav2dScenario, AMovingBeaconsRegionHoldsItsTruthAndNothingElseHasOne) {
  Params p = obstacleFree();
  EXPECT_FALSE(Nav2dScenario(p, 4).landmarkRegion(0));
  p.landmark_motion = core::MotionKind::kConstantVelocity;
  p.landmark_speed = 2.0;
  Nav2dScenario s(p, 4);
  const std::optional<core::Box> box = s.landmarkRegion(0);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->lo, p.beacon_region.lo);
  EXPECT_EQ(box->hi, p.beacon_region.hi);
  EXPECT_FALSE(s.landmarkRegion(1));
  s.advance(s.start(), 40, 40, 1.0);  // past the trigger: the beacon starts moving at t = 1 s
  ASSERT_TRUE(s.landmarksMoved());
  bool left_start = false;
  for (double t = 1.0; t < 31.0; t += 0.05) {
    const core::Vec b = s.landmarksAt(t).col(0);
    ASSERT_TRUE((b.array() >= box->lo.array()).all() && (b.array() <= box->hi.array()).all())
        << "t " << t;
    left_start = left_start || (b - s.landmarksAt(1.0).col(0)).norm() > 0.5;
  }
  EXPECT_TRUE(left_start);
}

}  // namespace
}  // namespace strm::environments::nav2d
