// The powder-transfer task: demonstrations, seeded scenarios, the scripted bowl move and the
// success checker on hand-made traces.
#include <gtest/gtest.h>

#include <cmath>

#include "environments/baxter/baxter.hpp"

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

}  // namespace
}  // namespace strm::environments::baxter
