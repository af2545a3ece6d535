// The Baxter collision scene: known colliding and free configurations, motions (thread safety:
// test_environment_threads.cpp).
#include <gtest/gtest.h>

#include <vector>

#include "environments/baxter/scenario.hpp"
#include "environments/baxter/scene.hpp"

namespace strm::environments::baxter {
namespace {

Eigen::Matrix3d down() {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  return r;
}

// Upper arm level and rolled so the elbow stays low and out of the lamp shade's way.
Joints neutral() { return (Joints() << -0.5, 0.0, -1.6, 1.45, 1.6, 1.6, 0.0).finished(); }

// The tool pointing straight down with its tip at p, solved from the neutral seed.
Joints toolDownAt(const Arm& arm, const Eigen::Vector3d& p) {
  const IkResult r = arm.solve(IkTarget{p, down(), true}, neutral());
  EXPECT_TRUE(r.converged) << "IK failed for " << p.transpose();
  return r.q;
}

std::string contactOf(const Scene& s, const Joints& q) {
  const auto c = s.firstContact(q);
  return c ? c->link + " with " + c->object : "free";
}

TEST(BaxterScene, TheSpoonFitsInsideTheOpenBucketButNotThroughItsWall) {
  const Scene scene(Params{}, Layout{});
  const Joints inside = toolDownAt(scene.arm(), {0.65, 0.45, -0.08});
  EXPECT_EQ(contactOf(scene, inside), "free");
  EXPECT_TRUE(scene.isStateValid(inside));
  const Joints wall = toolDownAt(scene.arm(), {0.65 + 0.095, 0.45, -0.08});
  EXPECT_EQ(contactOf(scene, wall).rfind("spoon with bucket_wall_", 0), 0u)
      << contactOf(scene, wall);
}

TEST(BaxterScene, AnArmReachingThroughTheTableCollidesWithIt) {
  const Scene scene(Params{}, Layout{});
  const Joints q = toolDownAt(scene.arm(), {0.68, 0.10, -0.19});
  EXPECT_NE(contactOf(scene, q).find("with table"), std::string::npos) << contactOf(scene, q);
  EXPECT_FALSE(scene.isStateValid(q));
}

TEST(BaxterScene, TheRollBlocksTheSpoonOnlyWhenItIsPresent) {
  const Eigen::Vector3d p(0.72, 0.05, 0.0);
  const Scene without(Params{}, Layout{});
  const Joints q = toolDownAt(without.arm(), p);
  EXPECT_EQ(contactOf(without, q), "free");
  const Scene with(Params{}, Layout{true, {0.72, 0.05}});
  EXPECT_EQ(contactOf(with, q), "spoon with roll");
  // Next to the roll (0.15 m away) the same pose is free again.
  const Scene beside(Params{}, Layout{true, {0.72, 0.20}});
  EXPECT_EQ(contactOf(beside, q), "free");
}

TEST(BaxterScene, TheMarginPadsTheRollButNotTheTable) {
  Params padded;
  padded.collision_margin = 0.01;
  const Params exact;
  const Eigen::Vector2d roll(0.72, 0.05);
  const Scene true_scene(exact, Layout{true, roll});
  const Scene planning(padded, Layout{true, roll});
  // Tool down, tip 1 cm above the table, stepped away from the roll's axis 1 mm at a time: the
  // padded scene frees the pose 1 cm (the margin, to within a step) after the true one does.
  const double z = exact.table_top + exact.spoon_radius + 0.01;
  double free_true = -1, free_padded = -1;
  for (double dy = 0.0; dy < 0.3 && free_padded < 0; dy += 0.001) {
    const Joints q = toolDownAt(true_scene.arm(), Eigen::Vector3d(0.72, 0.05 + dy, z));
    if (free_true < 0 && contactOf(true_scene, q) == "free") free_true = dy;
    if (contactOf(planning, q) == "free") free_padded = dy;
  }
  ASSERT_GT(free_true, 0.0);
  ASSERT_GT(free_padded, 0.0);
  EXPECT_NEAR(free_padded - free_true, 0.01, 0.0025);
  // Away from the roll, 1 cm above the table is free in both: the table is not padded.
  const Scene no_roll(padded, Layout{});
  EXPECT_EQ(contactOf(no_roll, toolDownAt(no_roll.arm(), Eigen::Vector3d(0.72, 0.05, z))), "free");
  Params bad;
  bad.collision_margin = -0.01;
  EXPECT_THROW(Scene(bad, Layout{}), core::InputError);
}

TEST(BaxterScene, TheScenarioPlansInThePaddedSceneAndJudgesInTheTrueOne) {
  const BaxterScenario sc(Params{}, 0);
  EXPECT_NE(&sc.planningEnvironment(), &sc.environment());
  EXPECT_TRUE(sc.planningEnvironment().isStateValid(sc.start()));
  EXPECT_TRUE(sc.environment().isStateValid(sc.start()));
}

TEST(BaxterScene, TheToolInsideTheTorsoCollidesWithTheBody) {
  const Scene scene(Params{}, Layout{});
  Eigen::Matrix3d back;  // tool pointing towards -x, into the torso
  back << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  const IkResult r = scene.arm().solve(IkTarget{{0.12, 0.15, 0.15}, back, true}, neutral());
  // The tip 0.12 m in front of the base at 0.15 m height, pointing back: the spoon is the link
  // inside the body, and the lower torso the part it is in.
  const std::string c = contactOf(scene, r.q);
  EXPECT_EQ(c, "spoon with torso_lower")
      << " tip " << scene.arm().tip(r.q).translation().transpose();
}

TEST(BaxterScene, TheLampShadeBlocksARaisedForearm) {
  const Scene scene(Params{}, Layout{});
  // Tool down with the tip 0.30 m above the table under the shade's centre: the forearm goes up
  // into the shade.
  const Joints q = toolDownAt(scene.arm(), {0.70, 0.25, 0.15});
  EXPECT_NE(contactOf(scene, q).find("lamp_shade"), std::string::npos) << contactOf(scene, q);
}

TEST(BaxterScene, StatesOutsideTheJointLimitsOrOfTheWrongSizeAreInvalid) {
  const Scene scene(Params{}, Layout{});
  core::Vec q = toolDownAt(scene.arm(), {0.65, 0.45, 0.05});
  ASSERT_TRUE(scene.isStateValid(q));
  q[3] = 2.7;  // e1 above its 2.618 limit
  EXPECT_FALSE(scene.isStateValid(q));
  EXPECT_FALSE(scene.isStateValid(core::Vec::Zero(6)));
  q[3] = std::nan("");
  EXPECT_FALSE(scene.isStateValid(q));
}

TEST(BaxterScene, SelfCollisionIsFoundAndCanBeSwitchedOff) {
  Params p;
  const Scene with(p, Layout{});
  p.self_collision = false;
  const Scene without(p, Layout{});
  core::Rng rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int self = 0;
  for (int k = 0; k < 4000; ++k) {
    Joints q;
    for (int i = 0; i < kJoints; ++i)
      q[i] = Arm::lower()[i] + u(rng) * (Arm::upper()[i] - Arm::lower()[i]);
    const auto c = with.firstContact(q);
    if (!c) continue;
    const std::string& o = c->object;
    const bool is_link = o == "upper_shoulder" || o == "lower_shoulder" || o == "upper_elbow" ||
                         o == "upper_elbow_visual" || o == "lower_forearm" || o == "wrist" ||
                         o == "hand" || o == "spoon";
    if (!is_link) continue;
    ++self;
    const auto c2 = without.firstContact(q);
    if (c2) {
      EXPECT_NE(c2->object, o);
    }
  }
  EXPECT_GT(self, 0);
}

TEST(BaxterScene, MotionChecksFindAnObstacleBetweenTwoFreeEnds) {
  const Scene scene(Params{}, Layout{true, {0.72, 0.05}});
  const Arm& arm = scene.arm();
  // Both ends free, tool down at the same height on either side of the roll.
  const core::Vec a = toolDownAt(arm, {0.72, -0.08, 0.0});
  const core::Vec b = toolDownAt(arm, {0.72, 0.18, 0.0});
  ASSERT_TRUE(scene.isStateValid(a)) << contactOf(scene, a);
  ASSERT_TRUE(scene.isStateValid(b)) << contactOf(scene, b);
  EXPECT_FALSE(scene.isMotionValid(a, b));
  EXPECT_FALSE(scene.isMotionValid(b, a));
  // A short hop next to the roll is fine.
  const core::Vec c = toolDownAt(arm, {0.72, -0.12, 0.0});
  ASSERT_TRUE(scene.isStateValid(c));
  EXPECT_TRUE(scene.isMotionValid(a, c));
  EXPECT_TRUE(scene.isMotionValid(a, a));
}

TEST(BaxterScene, TravelTimeIsTheLargestJointMotionAtThePlanningSpeed) {
  const Scene scene(Params{}, Layout{});
  core::Vec a = core::Vec::Zero(7), b = core::Vec::Zero(7);
  b[1] = -0.5;
  b[4] = 0.8;
  EXPECT_DOUBLE_EQ(scene.travelTime(a, b), 0.8);
}

TEST(BaxterScene, TheBowlIsCheckedForArmLinksButNotForTheSpoon) {
  const Scene scene(Params{}, Layout{});
  const Eigen::Vector2d bowl(0.70, 0.05);
  // The spoon tip dipped below the bowl's rim (rim at z = -0.095): allowed.
  const Joints dip = toolDownAt(scene.arm(), {0.70, 0.05, -0.12});
  EXPECT_FALSE(scene.bowlContact(dip, bowl).has_value());
  // The hand pushed down into the bowl: a contact.
  const Joints deep = toolDownAt(scene.arm(), {0.70, 0.05, -0.25});
  const auto c = scene.bowlContact(deep, bowl);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->object, "bowl");
  // And the bowl is not part of the planning world.
  EXPECT_EQ(contactOf(scene, dip), "free");
}

}  // namespace
}  // namespace strm::environments::baxter
