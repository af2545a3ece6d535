// Baxter kinematics against the URDF test vectors of docs/baxter.md.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "environments/baxter/kinematics.hpp"

namespace strm::environments::baxter {
namespace {

Joints joints(std::initializer_list<double> v) {
  Joints q;
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

void expectPose(const Eigen::Isometry3d& pose, const Eigen::Vector3d& p,
                const Eigen::Vector4d& xyzw) {
  EXPECT_NEAR(pose.translation().x(), p.x(), 1e-4);
  EXPECT_NEAR(pose.translation().y(), p.y(), 1e-4);
  EXPECT_NEAR(pose.translation().z(), p.z(), 1e-4);
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector4d got(q.x(), q.y(), q.z(), q.w());
  const double sign = got.dot(xyzw) < 0 ? -1.0 : 1.0;  // q and -q are the same rotation
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(sign * got[i], xyzw[i], 1e-4) << "component " << i;
}

TEST(BaxterKinematics, LeftHandMatchesEveryUrdfTestVector) {
  const Arm arm(Side::kLeft);
  expectPose(arm.hand(Joints::Zero()), {0.79746, 0.99246, 0.32098},
             {-0.27060, 0.65328, 0.27060, 0.65328});
  expectPose(arm.hand(joints({-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50})),
             {0.57123, 0.18079, 0.27115}, {0.14077, 0.98965, 0.01165, 0.02550});
  expectPose(arm.hand(joints({-1.0, -2.07, 3.0, 2.55, 0, 0.01, 0})), {-0.12538, 0.35744, 0.08642},
             {-0.98442, 0.16704, 0.03695, 0.04058});
}

TEST(BaxterKinematics, FrameOriginsAtZeroMatchTheReference) {
  const ArmFrames f = Arm(Side::kLeft).forward(Joints::Zero());
  EXPECT_LT((f.joint[1].translation() - Eigen::Vector3d(0.1128, 0.3078, 0.4000)).norm(), 1e-4);
  EXPECT_LT((f.joint[3].translation() - Eigen::Vector3d(0.37050, 0.56550, 0.33098)).norm(), 1e-4);
  EXPECT_LT((f.joint[5].translation() - Eigen::Vector3d(0.63516, 0.83017, 0.32098)).norm(), 1e-4);
}

TEST(BaxterKinematics, RightArmMirrorsTheLeftMount) {
  const Eigen::Vector3d p = Arm(Side::kRight).hand(Joints::Zero()).translation();
  EXPECT_LT((p - Eigen::Vector3d(0.79746, -0.99246, 0.32098)).norm(), 1e-4);
}

TEST(BaxterKinematics, DenavitHartenbergFormAgreesWithTheUrdfChain) {
  // docs/baxter.md's standard DH rows (theta, d, a, alpha) after the DH base.
  const double pi = M_PI;
  const Joints q = joints({0.3, -0.7, 0.4, 1.2, -0.5, 0.8, 1.1});
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.064027, 0.259027, 0.129626);
  t.linear() = Eigen::AngleAxisd(pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double rows[7][4] = {{q[0], 0.27035, 0.069, -pi / 2}, {q[1] + pi / 2, 0, 0, pi / 2},
                             {q[2], 0.36442, 0.069, -pi / 2}, {q[3], 0, 0, pi / 2},
                             {q[4], 0.37429, 0.010, -pi / 2}, {q[5], 0, 0, pi / 2},
                             {q[6], 0.229525, 0, 0}};
  for (const auto& r : rows) {
    Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
    a.linear() = Eigen::AngleAxisd(r[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    a.translation() = Eigen::Vector3d(r[2] * std::cos(r[0]), r[2] * std::sin(r[0]), r[1]);
    Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
    b.linear() = Eigen::AngleAxisd(r[3], Eigen::Vector3d::UnitX()).toRotationMatrix();
    t = t * a * b;
  }
  const Eigen::Isometry3d hand = Arm(Side::kLeft).hand(q);
  EXPECT_LT((t.translation() - hand.translation()).norm(), 1e-5);
  EXPECT_LT((t.linear() - hand.linear()).norm(), 1e-5);
}

TEST(BaxterKinematics, SpoonTipIsTheHandMovedAlongItsZ) {
  const Arm arm(Side::kLeft, 0.15);
  const Joints q = joints({0.1, -0.4, -0.2, 1.3, 0.2, 0.9, -0.3});
  const ArmFrames f = arm.forward(q);
  EXPECT_LT((f.tip.translation() - f.hand.translation() - 0.15 * f.hand.linear().col(2)).norm(),
            1e-12);
  EXPECT_LT((f.tip.linear() - f.hand.linear()).norm(), 1e-12);
}

TEST(BaxterKinematics, TipJacobianMatchesFiniteDifferences) {
  const Arm arm(Side::kLeft, 0.15);
  const Joints q = joints({-0.3, -0.6, 0.5, 1.4, -0.7, 1.0, 0.4});
  const auto j = arm.tipJacobian(q);
  const double h = 1e-6;
  for (int i = 0; i < kJoints; ++i) {
    Joints qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d tp = arm.tip(qp), tm = arm.tip(qm);
    const Eigen::Vector3d dp = (tp.translation() - tm.translation()) / (2 * h);
    const Eigen::AngleAxisd aa(tp.linear() * tm.linear().transpose());
    const Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * h);
    EXPECT_LT((dp - j.block<3, 1>(0, i)).norm(), 1e-6) << "joint " << i;
    EXPECT_LT((w - j.block<3, 1>(3, i)).norm(), 1e-6) << "joint " << i;
  }
}

TEST(BaxterKinematics, CapsulesFollowTheirLinkFrames) {
  const Arm arm(Side::kLeft, 0.15, 0.012);
  const ArmFrames f = arm.forward(Joints::Zero());
  const auto caps = arm.capsules(f);
  // The wrist capsule is centred on the w2 frame's origin, 0.165 long along its z.
  EXPECT_LT(((caps[8].a + caps[8].b) / 2 - f.joint[6].translation()).norm(), 1e-12);
  EXPECT_NEAR((caps[8].b - caps[8].a).norm(), 0.165, 1e-12);
  // The spoon capsule starts at the hand and its far cap ends exactly at the tip.
  EXPECT_LT((caps[10].a - f.hand.translation()).norm(), 1e-12);
  EXPECT_NEAR((caps[10].b - f.tip.translation()).norm(), 0.012, 1e-12);
}

TEST(BaxterKinematics, CapsulesAtQEqualTheCapsulesOfTheFullForwardPass) {
  for (const Side side : {Side::kLeft, Side::kRight}) {
    const Arm arm(side, 0.15, 0.012);
    core::Rng rng(11);
    for (int n = 0; n < 200; ++n) {
      Joints q;
      for (int i = 0; i < kJoints; ++i)
        q[i] = std::uniform_real_distribution<double>(Arm::lower()[i], Arm::upper()[i])(rng);
      const auto want = arm.capsules(arm.forward(q));
      const auto got = arm.capsulesAt(q);
      for (int c = 0; c < kCapsules; ++c) {
        EXPECT_LT((got[c].a - want[c].a).norm(), 1e-14) << arm.capsuleSpecs()[c].name;
        EXPECT_LT((got[c].b - want[c].b).norm(), 1e-14) << arm.capsuleSpecs()[c].name;
        EXPECT_EQ(got[c].radius, want[c].radius);
      }
    }
  }
}

TEST(BaxterKinematics, TipPositionIsTheFullForwardPassTipBitForBit) {
  // Both collision backends take the task features through tipPosition, the Jacobian and the
  // demonstrator through forward(): a single differing bit would make costs differ.
  std::size_t compared = 0;
  for (const Side side : {Side::kLeft, Side::kRight})
    for (const double spoon : {0.0, 0.15, 0.31}) {
      const Arm arm(side, spoon, 0.012);
      core::Rng rng(29);
      for (int n = 0; n < 20000; ++n) {
        Joints q;
        for (int i = 0; i < kJoints; ++i) {
          // Inside the limits, and (one in four) far outside them, where sin and cos reduce.
          const double lo = Arm::lower()[i], hi = Arm::upper()[i];
          q[i] = n % 4 == 3 ? std::uniform_real_distribution<double>(-40.0, 40.0)(rng)
                            : std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        if (n == 0) q.setZero();
        const Eigen::Vector3d want = arm.tip(q).translation(), got = arm.tipPosition(q);
        for (int k = 0; k < 3; ++k) ASSERT_EQ(got[k], want[k]) << "q = " << q.transpose();
        ++compared;
      }
    }
  EXPECT_EQ(compared, 120000u);
  // A non-finite angle gives forward()'s answer (NaN), not a tip that ignores it.
  const Arm arm(Side::kLeft, 0.15, 0.012);
  Joints q = Joints::Zero();
  q[6] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(arm.tipPosition(q).array().isNaN().all());
  EXPECT_TRUE(arm.tip(q).translation().array().isNaN().all());
}

TEST(BaxterKinematics, IkReachesTheReferenceScoopAndBowlPointsFromANeutralSeed) {
  const Arm arm(Side::kLeft, 0.15);
  const Joints neutral = joints({0.0, -0.55, 0.0, 1.3, 0.0, 0.8, 0.0});
  Eigen::Matrix3d down;  // tool z straight down
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.65, 0.45, -0.08), Eigen::Vector3d(0.70, 0.05, 0.05)}) {
    const IkResult r = arm.solve(IkTarget{p, down, true}, neutral);
    ASSERT_TRUE(r.converged) << "target " << p.transpose() << " error " << r.position_error;
    EXPECT_TRUE(Arm::withinLimits(r.q));
    const Eigen::Isometry3d tip = arm.tip(r.q);
    EXPECT_LT((tip.translation() - p).norm(), 1e-4);
    EXPECT_LT(angleBetween(tip.linear().col(2), -Eigen::Vector3d::UnitZ()), 1e-3);
  }
}

TEST(BaxterKinematics, IkWithFullOrientationMatchesAKnownPose) {
  const Arm arm(Side::kLeft, 0.15);
  const Joints truth = joints({-0.2, -0.5, -0.6, 1.5, 0.7, 0.9, -0.4});
  const Eigen::Isometry3d goal = arm.tip(truth);
  const IkResult r = arm.solve(IkTarget{goal.translation(), goal.linear(), false},
                               joints({0.0, -0.55, 0.0, 1.3, 0.0, 0.8, 0.0}));
  ASSERT_TRUE(r.converged);
  const Eigen::Isometry3d got = arm.tip(r.q);
  EXPECT_LT((got.translation() - goal.translation()).norm(), 1e-4);
  EXPECT_LT(Eigen::AngleAxisd(got.linear() * goal.linear().transpose()).angle(), 1e-3);
}

TEST(BaxterKinematics, IkKeepsEveryIterateWithinTheJointLimits) {
  const Arm arm(Side::kLeft, 0.15);
  // Unreachable (2 m away): the answer is the best effort, still inside the limits.
  const IkResult r =
      arm.solve(IkTarget{{2.5, 0.0, 0.0}, Eigen::Matrix3d::Identity(), true}, Joints::Zero());
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(Arm::withinLimits(r.q));
}

}  // namespace
}  // namespace strm::environments::baxter
