// The powder-transfer task: demonstrations, seeded scenarios, the scripted bowl move and the
// success checker on hand-made traces.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "environments/baxter/baxter.hpp"
#include "environments/baxter/capsule_geometry.hpp"

namespace strm::environments::baxter {
namespace {

// A scene where neither the roll nor the lamp is in the way of demonstrated motion, so that a
// demonstration replayed as a trace is a known success.
Params clearParams() {
  Params p;
  p.lamp_bottom = 10.0;
  p.roll_height = 0.001;
  p.roll_radius = 0.001;
  return p;
}

core::ExecutedTrace traceOf(const core::Demonstration& d, const Eigen::Vector3d& bowl, int states) {
  core::ExecutedTrace t;
  for (int f = 0; f < d.frames(); ++f) {
    t.time.push_back(0.1 * f);
    t.q.push_back(d.configurations.col(f));
    t.step.push_back(f * (states - 1) / (d.frames() - 1));
    t.landmarks.push_back(core::Landmarks(bowl));
  }
  t.states = states;
  t.reached_end = true;
  return t;
}

TEST(BaxterDemonstrations, ElevenDemonstrationsEachScoopCarryLevelAndDumpOverTheBowl) {
  const Params p;
  const core::DemoSet set = makeDemonstrations(p, 1);
  ASSERT_EQ(set.demos.size(), 11u);
  EXPECT_EQ(set.robot, "baxter");
  EXPECT_EQ(set.features.dim(), 10);
  set.validate("demos", 24);
  const Scene fixed(p, Layout{});
  const Arm& arm = fixed.arm();
  for (const core::Demonstration& d : set.demos) {
    const Eigen::Vector2d bowl = d.landmarks.col(0).head<2>();
    EXPECT_NEAR(d.landmarks(2, 0), p.table_top + p.bowl_height, 1e-12);
    EXPECT_GE(bowl.x(), p.bowl_x_min);
    EXPECT_LE(bowl.x(), p.bowl_x_max);
    EXPECT_GE(bowl.y(), p.bowl_y_min);
    EXPECT_LE(bowl.y(), p.bowl_y_max);
    int last_in = -1, dump = -1;
    double carry_tilt = 0;
    for (int f = 0; f < d.frames(); ++f) {
      const Joints q = d.configurations.col(f);
      ASSERT_TRUE(Arm::withinLimits(q));
      const Eigen::Isometry3d tip = arm.tip(q);
      EXPECT_LT((tip.translation() - d.points.col(f)).norm(), 1e-12);
      // Not in collision with the fixed scene's table, bucket and body.
      const auto c = fixed.firstContact(q);
      if (c) {
        EXPECT_EQ(c->object, "lamp_shade") << "frame " << f << " " << c->link;
      }
      if (dump < 0 && tipInsideBucket(p, tip.translation())) last_in = f;
      if (last_in >= 0 && dump < 0 && spoonTilt(tip) >= p.dump_tilt_deg * kDeg) dump = f;
      if (last_in >= 0 && dump < 0 && !tipInsideBucket(p, tip.translation()) &&
          horizontalDistance(tip.translation(), bowl) > 0.1)
        carry_tilt = std::max(carry_tilt, spoonTilt(tip));
    }
    ASSERT_GE(last_in, 0) << "never inside the bucket";
    ASSERT_GT(dump, last_in) << "never dumped";
    EXPECT_LT(carry_tilt, 5 * kDeg) << "the spoon is level while carrying";
    EXPECT_LT(horizontalDistance(d.points.col(dump), bowl), p.bowl_radius / 2);
  }
}

TEST(BaxterDemonstrations, AreDeterministicForASeedAndVaryBetweenSeeds) {
  Params p;
  p.demonstrations = 3;
  const core::DemoSet a = makeDemonstrations(p, 5), b = makeDemonstrations(p, 5),
                      c = makeDemonstrations(p, 6);
  ASSERT_EQ(a.demos.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.demos[i].configurations, b.demos[i].configurations);
    EXPECT_EQ(a.demos[i].landmarks, b.demos[i].landmarks);
  }
  EXPECT_NE(a.demos[0].landmarks, c.demos[0].landmarks);
  // The demonstrations differ in timing too.
  EXPECT_NE(a.demos[0].frames(), a.demos[1].frames());
}

TEST(BaxterDemonstrations, TheRecommendedSettingsLearnAModel) {
  const core::DemoSet set = makeDemonstrations(Params{}, 2);
  const core::TaskModel m = core::learnTaskModel(set, learnSettings());
  EXPECT_EQ(m.states(), learnSettings().states);
  EXPECT_EQ(m.featureDim(), 10);
}

TEST(BaxterScenario, IsDeterministicForASeedWithAValidStart) {
  const Params p;
  for (long seed : defaultSeeds(p)) {
    const BaxterScenario a(p, seed), b(p, seed);
    EXPECT_EQ(a.bowlBefore(), b.bowlBefore());
    EXPECT_EQ(a.bowlAfter(), b.bowlAfter());
    EXPECT_EQ(a.rollXY(), b.rollXY());
    EXPECT_EQ(a.start(), b.start());
    EXPECT_TRUE(a.environment().isStateValid(a.start())) << "seed " << seed;
    EXPECT_GE((a.rollXY() - a.bowlBefore()).norm(), p.bowl_radius + p.roll_radius);
    EXPECT_GE((a.rollXY() - a.bowlAfter()).norm(), p.bowl_radius + p.roll_radius);
    EXPECT_GE((a.bowlAfter() - a.bowlBefore()).norm(), p.bowl_min_move);
    EXPECT_FALSE(a.landmarksMoved());
    EXPECT_EQ(a.family(), "baxter");
  }
  EXPECT_EQ(defaultSeeds(p).size(), 10u);
  EXPECT_NE(BaxterScenario(p, 0).bowlBefore(), BaxterScenario(p, 1).bowlBefore());
}

TEST(BaxterScenario, RejectsARollInTheSweepOfTheDemonstratedDump) {
  const Params p;
  const Eigen::Vector2d bowl(0.685, -0.035);
  const double lean = p.demo_dump_lean_deg * kDeg;
  const double apart = p.bowl_radius + p.roll_radius + p.roll_clearance + 0.005;
  // The tip stays over the bowl while the shaft tips towards the lean direction d, so the hand
  // swings out to -d: the roll just beside the bowl on that side is in the way, on the other not.
  const Eigen::Vector2d d(std::cos(lean), std::sin(lean));
  EXPECT_FALSE(dumpFeasible(Scene(p, Layout{true, Eigen::Vector2d(bowl - apart * d)}), bowl));
  EXPECT_TRUE(dumpFeasible(Scene(p, Layout{true, Eigen::Vector2d(bowl + apart * d)}), bowl));
  EXPECT_TRUE(dumpFeasible(Scene(p, Layout{}), bowl));
}

TEST(BaxterScenario, TheBowlMovesOnceWhenTheLevelSpoonIsOverItBeforeTheDump) {
  const Params p = clearParams();
  BaxterScenario s(p, 3);
  const core::Demonstration d = demonstrateAt(p, s.bowlBefore(), 3);
  const int states = 24;
  int moved_at = -1, dump = -1;
  for (int f = 0; f < d.frames(); ++f) {
    const Eigen::Isometry3d tip = s.scene().arm().tip(Joints(d.configurations.col(f)));
    if (dump < 0 && f > 10 && spoonTilt(tip) >= p.dump_tilt_deg * kDeg) dump = f;
    s.advance(d.configurations.col(f), f * (states - 1) / (d.frames() - 1), states, 0.1 * f);
    if (moved_at < 0 && s.landmarksMoved()) moved_at = f;
  }
  ASSERT_GE(moved_at, 0);
  EXPECT_LT(moved_at, dump);
  EXPECT_NEAR(s.moveTime(), 0.1 * moved_at, 1e-12);
  EXPECT_LT((s.landmarks().col(0).head<2>() - s.bowlAfter()).norm(), 1e-12);
}

TEST(BaxterChecker, AcceptsADemonstrationReplayedWithTheBowlInPlace) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  const core::Demonstration d = demonstrateAt(p, s.bowlBefore(), 1);
  const core::Verdict v = s.judge(traceOf(d, bowlLandmark(p, s.bowlBefore()), 24));
  EXPECT_TRUE(v.success) << v.reason;
}

TEST(BaxterChecker, ReportsNotFinishedWhenTheEndWasNotReached) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  core::ExecutedTrace t =
      traceOf(demonstrateAt(p, s.bowlBefore(), 1), bowlLandmark(p, s.bowlBefore()), 24);
  t.reached_end = false;
  EXPECT_EQ(s.judge(t).reason.rfind("not-finished", 0), 0u) << s.judge(t).reason;
}

TEST(BaxterChecker, ReportsMissedBowlWhenTheBowlMovedAndTheRobotDumpedWhereItWas) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  const Eigen::Vector2d bowl = s.bowlBefore();
  // The true bowl 0.12 m away from where the demonstration dumps: near, but not under the tip.
  const Eigen::Vector2d near = bowl + Eigen::Vector2d(0.0, bowl.y() > 0.08 ? -0.12 : 0.12);
  const core::Verdict v = s.judge(traceOf(demonstrateAt(p, bowl, 1), bowlLandmark(p, near), 24));
  EXPECT_EQ(v.reason.rfind("missed-bowl", 0), 0u) << v.reason;
}

TEST(BaxterChecker, ReportsSpilledWhenTheSpoonTipsFarFromTheBowl) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  const Eigen::Vector2d bowl = s.bowlBefore();
  const Eigen::Vector2d far = bowl + Eigen::Vector2d(0.0, bowl.y() > 0.08 ? -0.30 : 0.30);
  const core::Verdict v = s.judge(traceOf(demonstrateAt(p, bowl, 1), bowlLandmark(p, far), 24));
  EXPECT_EQ(v.reason.rfind("spilled", 0), 0u) << v.reason;
}

TEST(BaxterChecker, ReportsNoScoopForATraceThatNeverEntersTheBucket) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  core::ExecutedTrace t;
  for (int i = 0; i < 5; ++i) {
    t.q.push_back(s.start());
    t.time.push_back(i);
    t.step.push_back(i);
    t.landmarks.push_back(s.landmarks());
  }
  t.states = 5;
  t.reached_end = true;
  EXPECT_EQ(s.judge(t).reason.rfind("no-scoop", 0), 0u) << s.judge(t).reason;
}

TEST(BaxterChecker, ReportsNoDumpWhenTheSpoonIsNeverTipped) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  const core::Demonstration d = demonstrateAt(p, s.bowlBefore(), 1);
  core::ExecutedTrace t = traceOf(d, bowlLandmark(p, s.bowlBefore()), 24);
  // Cut the trace where the tilting starts.
  std::size_t cut = t.q.size();
  bool was_in = false;
  for (std::size_t i = 0; i < t.q.size(); ++i) {
    const Eigen::Isometry3d tip = s.scene().arm().tip(Joints(t.q[i]));
    was_in = was_in || tipInsideBucket(p, tip.translation());
    if (was_in && !tipInsideBucket(p, tip.translation()) && spoonTilt(tip) > 10 * kDeg) {
      cut = i;
      break;
    }
  }
  t.q.resize(cut);
  t.landmarks.resize(cut);
  EXPECT_EQ(s.judge(t).reason.rfind("no-dump", 0), 0u) << s.judge(t).reason;
}

TEST(BaxterChecker, ReportsTheLinkTheObjectAndTheSampleOfACollision) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  const IkResult r = s.scene().arm().solve(
      IkTarget{{0.68, 0.10, -0.19}, toolRotation(0.0, 0.0), true}, taskSeed());
  core::ExecutedTrace t;
  t.q = {s.start(), s.start(), r.q};
  t.landmarks.assign(3, s.landmarks());
  t.time = {0, 1, 2};
  t.step = {0, 0, 0};
  t.states = 24;
  const core::Verdict v = s.judge(t);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason.rfind("collision: link ", 0), 0u) << v.reason;
  EXPECT_NE(v.reason.find("at sample 2"), std::string::npos) << v.reason;
}

TEST(BaxterChecker, ChecksTheArmAgainstTheBowlWhereverTheBowlIs) {
  const Params p = clearParams();
  const BaxterScenario s(p, 4);
  // The spoon held horizontally just above the table, and a bowl placed under the hand.
  const IkResult r = s.scene().arm().solve(
      IkTarget{{0.90, 0.05, -0.08}, toolRotation(90 * kDeg, 0.0), true}, taskSeed());
  ASSERT_TRUE(r.converged);
  ASSERT_FALSE(s.scene().firstContact(r.q).has_value()) << s.scene().firstContact(r.q)->object;
  const Eigen::Vector2d hand = s.scene().arm().hand(r.q).translation().head<2>();
  core::ExecutedTrace t;
  t.q = {r.q};
  t.landmarks = {core::Landmarks(bowlLandmark(p, hand))};
  t.time = {0};
  t.step = {0};
  t.states = 24;
  const core::Verdict v = s.judge(t);
  EXPECT_NE(v.reason.find("with bowl at sample 0"), std::string::npos) << v.reason;
  // With the bowl elsewhere the same pose is not a collision.
  t.landmarks = {core::Landmarks(bowlLandmark(p, hand + Eigen::Vector2d(0.0, 0.3)))};
  EXPECT_EQ(s.judge(t).reason.rfind("collision", 0), std::string::npos) << s.judge(t).reason;
}

// --- moving obstacles (docs/design.md §18) ---

Params withHands(int count, double speed) {
  Params p;
  p.moving_obstacles = count;
  p.obstacle_speed = speed;
  return p;
}

TEST(BaxterMovingObstacles, AreAPureFunctionOfTheSeedAndLeaveTheStaticCaseAlone) {
  const Params still;
  const Params p = withHands(2, 0.05);
  for (long seed : {0L, 3L, 7L}) {
    const BaxterScenario a(p, seed), b(p, seed), plain(still, seed);
    EXPECT_EQ(a.bowlBefore(), plain.bowlBefore());
    EXPECT_EQ(a.bowlAfter(), plain.bowlAfter());
    EXPECT_EQ(a.rollXY(), plain.rollXY());
    EXPECT_EQ(a.start(), plain.start());
    EXPECT_EQ(plain.movingObstacleCount(), 0);
    ASSERT_EQ(a.movingObstacleCount(), 2);
    for (double t : {0.0, 0.7, 3.0, 12.5, 40.0}) {
      const core::Balls x = a.movingObstaclesAt(t), y = b.movingObstaclesAt(t);
      ASSERT_EQ(x.count(), 2);
      EXPECT_EQ(x.centres, y.centres) << "seed " << seed << " t " << t;
      EXPECT_EQ(x.radii, y.radii);
      for (int j = 0; j < 2; ++j) {
        // Crossing: along x inside the region, at a fixed y and z.
        EXPECT_GE(x.centres(0, j), p.obstacle_x_min);
        EXPECT_LE(x.centres(0, j), p.obstacle_x_max);
        EXPECT_EQ(x.centres(1, j), a.movingObstaclesAt(0.0).centres(1, j));
        EXPECT_EQ(x.centres(2, j), a.movingObstaclesAt(0.0).centres(2, j));
        EXPECT_GE(x.centres(2, j), p.obstacle_z_min);
        EXPECT_LE(x.centres(2, j), p.obstacle_z_max);
      }
    }
    // It moves at the set speed (between the turns at the region's ends).
    const double moved =
        (a.movingObstaclesAt(0.2).centres.col(0) - a.movingObstaclesAt(0.0).centres.col(0)).norm();
    EXPECT_LE(moved, 0.2 * p.obstacle_speed + 1e-12);
  }
  EXPECT_NE(BaxterScenario(p, 0).movingObstaclesAt(0.0).centres,
            BaxterScenario(p, 1).movingObstaclesAt(0.0).centres);
  // The checker samples the trace often enough for the hand: a quarter of its radius.
  EXPECT_NEAR(BaxterScenario(p, 0).traceInterval(), 0.25 * p.moving_radius / p.obstacle_speed,
              1e-12);
  EXPECT_TRUE(std::isinf(BaxterScenario(still, 0).traceInterval()));
}

TEST(BaxterMovingObstacles, KeepClearOfTheStartAndTheToolDownPosesOverBothBowls) {
  const Params p = withHands(2, 0.1);
  for (long seed : defaultSeeds(p)) {
    const BaxterScenario s(p, seed);
    std::vector<core::Vec> keep = {s.start()};
    for (const Eigen::Vector2d& bowl : {s.bowlBefore(), s.bowlAfter()}) {
      const auto q = bowlPose(s.scene(), bowl);
      ASSERT_TRUE(q.has_value()) << "seed " << seed;
      keep.emplace_back(*q);
    }
    // Over a whole crossing and back, wherever the hands are.
    for (double t = 0.0; t < 12.0; t += 0.05)
      for (const core::Vec& q : keep)
        ASSERT_GE(s.movingClearance(q, t, q, t), p.obstacle_clearance - 1e-12)
            << "seed " << seed << " t " << t;
  }
}

// The moving bowl's region (for kalman_walls): the bowl's landmark at the region's corners, at
// one height; none for the scripted move.
TEST(BaxterScenario, AMovingBowlsRegionIsItsPatchOfTheTableAtTheBowlsHeight) {
  Params p;
  EXPECT_FALSE(BaxterScenario(p, 0).landmarkRegion(0));
  p.landmark_motion = core::MotionKind::kConstantVelocity;
  p.landmark_speed = 0.1;
  const BaxterScenario s(p, 0);
  const std::optional<core::Box> box = s.landmarkRegion(0);
  ASSERT_TRUE(box);
  ASSERT_EQ(box->lo.size(), 3);
  EXPECT_DOUBLE_EQ(box->lo.x(), p.bowl_x_min);
  EXPECT_DOUBLE_EQ(box->hi.y(), p.bowl_y_max);
  EXPECT_DOUBLE_EQ(box->lo.z(), box->hi.z());
  EXPECT_DOUBLE_EQ(box->lo.z(), s.landmarks()(2, 0));  // the bowl's own height
  const core::Vec bowl = s.landmarks().col(0);
  EXPECT_TRUE((bowl.array() >= box->lo.array()).all() && (bowl.array() <= box->hi.array()).all());
}

TEST(BaxterMovingObstacles, BadSettingsAreInputErrors) {
  Params p = withHands(1, 0.1);
  p.obstacle_motion = core::MotionKind::kConstantVelocity;
  EXPECT_THROW(BaxterScenario(p, 0), core::InputError);
  p = withHands(1, -1.0);
  EXPECT_THROW(BaxterScenario(p, 0), core::InputError);
  p = withHands(1, 0.1);
  p.moving_radius = 0.0;
  EXPECT_THROW(BaxterScenario(p, 0), core::InputError);
  p = withHands(1, 0.1);
  p.obstacle_y_min = p.obstacle_y_max + 0.1;
  EXPECT_THROW(BaxterScenario(p, 0), core::InputError);
  // A region whose every line passes through the start: no draw is clear of it.
  p = withHands(1, 0.1);
  const Eigen::Vector3d tip = BaxterScenario(Params{}, 0)
                                  .scene()
                                  .arm()
                                  .tipPosition(Joints(BaxterScenario(Params{}, 0).start()));
  p.obstacle_x_min = tip.x() - 0.01;
  p.obstacle_x_max = tip.x() + 0.01;
  p.obstacle_y_min = p.obstacle_y_max = tip.y();
  p.obstacle_z_min = p.obstacle_z_max = tip.z();
  EXPECT_THROW(BaxterScenario(p, 0), core::InputError);
}

// Least clearance of the arm at q from point c (capsules minus their radii).
double armPointClearance(const Arm& arm, const Joints& q, const Eigen::Vector3d& c) {
  double least = std::numeric_limits<double>::infinity();
  for (const Capsule& cap : arm.capsulesAt(q))
    least =
        std::min(least, std::sqrt(geometry::pointSegmentDistance2(c, cap.a, cap.b)) - cap.radius);
  return least;
}

TEST(BaxterChecker, ReportsCollisionMovingForAHandOnTheArmsPathAndNotForOneFarAway) {
  const Params clear = clearParams();
  const BaxterScenario plain(clear, 4);
  const core::Demonstration d = demonstrateAt(clear, plain.bowlBefore(), 1);
  const core::ExecutedTrace t = traceOf(d, bowlLandmark(clear, plain.bowlBefore()), 24);
  ASSERT_TRUE(plain.judge(t).success) << plain.judge(t).reason;
  // The spoon tip's place on the carry farthest from the arm at the start and over the bowls.
  std::vector<Joints> keep = {Joints(plain.start())};
  for (const Eigen::Vector2d& bowl : {plain.bowlBefore(), plain.bowlAfter()})
    keep.push_back(*bowlPose(plain.scene(), bowl));
  const Arm& arm = plain.scene().arm();
  double best = -1.0;
  int frame = -1;
  for (int f = 0; f < d.frames(); ++f) {
    const Joints q(d.configurations.col(f));
    const Eigen::Vector3d tip = arm.tipPosition(q);
    double least = std::numeric_limits<double>::infinity();
    for (const Joints& k : keep) least = std::min(least, armPointClearance(arm, k, tip));
    if (least > best) best = least, frame = f;
  }
  ASSERT_GT(best, clear.moving_radius + clear.obstacle_clearance);
  const Eigen::Vector3d on_path = arm.tipPosition(Joints(d.configurations.col(frame)));
  // A hand standing there (speed 0, a region 1 mm long about the point).
  Params p = clear;
  p.moving_obstacles = 1;
  p.obstacle_x_min = on_path.x() - 5e-4;
  p.obstacle_x_max = on_path.x() + 5e-4;
  p.obstacle_y_min = p.obstacle_y_max = on_path.y();
  p.obstacle_z_min = p.obstacle_z_max = on_path.z();
  const BaxterScenario blocked(p, 4);
  const core::Verdict v = blocked.judge(t);
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.reason.rfind("collision-moving", 0), 0u) << v.reason;
  // One far from the arm all along (beyond the table's far edge, moving): no contact.
  p.obstacle_x_min = 1.3;
  p.obstacle_x_max = 1.45;
  p.obstacle_y_min = p.obstacle_y_max = -0.4;
  p.obstacle_z_min = p.obstacle_z_max = 0.6;
  p.obstacle_speed = 0.05;
  const BaxterScenario far(p, 4);
  const core::Verdict w = far.judge(t);
  EXPECT_TRUE(w.success) << w.reason;
}

TEST(BaxterPlanningScenes, SeeABallAtTheArmBothBackendsAlikeAndTheSweptCoverHoldsTheArm) {
  const BaxterScenario s(Params{}, 2);
  const core::Environment& fcl = s.planningEnvironment(core::CollisionBackend::kReference);
  const core::Environment& caps = s.planningEnvironment(core::CollisionBackend::kAnalytic);
  const Arm& arm = s.scene().arm();
  core::Rng rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int blocked = 0, clear = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const core::Vec a = s.start();
    const core::Vec b = a + 0.4 * core::Vec::NullaryExpr(kJoints, [&] { return unit(rng); });
    // A ball near the hand somewhere along the motion, or well away from it.
    const double u = 0.5 * (unit(rng) + 1.0);
    const Eigen::Vector3d hand = arm.hand(Joints(a + u * (b - a))).translation();
    const Eigen::Vector3d c =
        hand + (trial % 2 == 0 ? 0.03 : 0.6) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    const double r = 0.05;
    const bool fcl_clear = fcl.motionClearOfBall(a, b, core::Vec(c), r);
    const bool caps_clear = caps.motionClearOfBall(a, b, core::Vec(c), r);
    // FCL's and the closed form's tests differ only within their tolerances; the ball here is
    // either well inside the reach of the arm or not.
    const double least = [&] {
      double m = std::numeric_limits<double>::infinity();
      forMotionSamples(a, b, s.params().motion_resolution,
                       [&](const Joints& q) { m = std::min(m, armPointClearance(arm, q, c) - r); });
      return m;
    }();
    if (std::abs(least) > 1e-6) {
      EXPECT_EQ(fcl_clear, least > 0.0) << trial;
      EXPECT_EQ(caps_clear, least > 0.0) << trial;
    }
    (caps_clear ? clear : blocked)++;
    // Every capsule at every sample lies in the cover, and the cover in the box.
    std::vector<double> cover;
    ASSERT_TRUE(caps.sweptCover(a, b, cover));
    double lo[3], hi[3];
    ASSERT_TRUE(fcl.sweptBox(a, b, lo, hi));
    for (std::size_t k = 0; k < cover.size(); k += 6)
      for (int i = 0; i < 3; ++i) {
        EXPECT_GE(cover[k + i], lo[i]);
        EXPECT_LE(cover[k + 3 + i], hi[i]);
      }
    forMotionSamples(a, b, s.params().motion_resolution, [&](const Joints& q) {
      for (const Capsule& cap : arm.capsulesAt(q)) {
        bool inside = false;
        for (std::size_t k = 0; k < cover.size() && !inside; k += 6) {
          bool all = true;
          for (int i = 0; i < 3; ++i)
            all = all && cover[k + i] <= std::min(cap.a[i], cap.b[i]) - cap.radius &&
                  std::max(cap.a[i], cap.b[i]) + cap.radius <= cover[k + 3 + i];
          inside = all;
        }
        EXPECT_TRUE(inside);
      }
    });
  }
  EXPECT_GT(blocked, 10);
  EXPECT_GT(clear, 10);
}

}  // namespace
}  // namespace strm::environments::baxter
