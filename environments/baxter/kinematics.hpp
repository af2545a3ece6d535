#pragma once
// Baxter arm kinematics from the public URDF (baxter_common 1.2.0, see docs/baxter.md):
// forward kinematics of every link frame, the hand and a spoon tip, the spoon-tip Jacobian, the
// capsule collision model of the links, and damped-least-squares inverse kinematics.
//
// Frames are in Baxter's `base` frame (x forward, y to the robot's left, z up), metres and radians.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/types.hpp"

namespace strm::environments::baxter {

/// Number of arm joints (s0, s1, e0, e1, w0, w1, w2).
inline constexpr int kJoints = 7;
/// Number of collision capsules: the ten URDF link cylinders plus the spoon shaft.
inline constexpr int kCapsules = 11;

using Joints = Eigen::Matrix<double, kJoints, 1>;

/// Which arm the chain is mounted as; the right arm mirrors the mount (y -> -y, yaw -> -yaw).
enum class Side { kLeft, kRight };

/// Every frame of one FK evaluation. `joint[i]` is the frame after joint i (its z axis is joint i's
/// axis, its origin on it): s0 = upper shoulder, s1 = lower shoulder, e0 = upper elbow,
/// e1 = lower elbow, w0 = upper forearm, w1 = lower forearm, w2 = wrist.
struct ArmFrames {
  Eigen::Isometry3d mount;                       ///< arm mount on the torso (fixed)
  std::array<Eigen::Isometry3d, kJoints> joint;  ///< frame after each joint
  Eigen::Isometry3d hand;                        ///< left_hand / right_hand
  Eigen::Isometry3d tip;                         ///< spoon tip: hand translated along hand z
};

/// One capsule of the collision model: a segment with a radius, in the base frame.
struct Capsule {
  Eigen::Vector3d a, b;  ///< segment end points (m)
  double radius = 0.0;   ///< m
};

/// Static description of a capsule: which frame it is fixed to and where along that frame's z.
struct CapsuleSpec {
  const char* name;  ///< link name, used in collision reports ("upper_shoulder", ...)
  double radius;     ///< m
  double length;     ///< length of the cylindrical part (m), along the frame's z axis
  double center;     ///< centre offset along the carrying frame's z (m)
};

/// Target of the inverse kinematics: the spoon tip's position and orientation.
struct IkTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< tip position in base (m)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< tip orientation in base
  /// When true only the tool axis (tip z) is constrained, the rotation about it is free (5 DOF).
  bool free_yaw = false;
};

/// Settings of damped-least-squares IK.
struct IkSettings {
  int max_iterations = 300;          ///< iteration cap per attempt
  double damping = 0.05;             ///< lambda of (J J^T + lambda^2 I)^-1, dimensionless (m, rad)
  double max_step = 0.15;            ///< rad, cap on the joint step norm per iteration
  double orientation_weight = 0.3;   ///< m per rad: weight of the orientation error rows
  double position_tolerance = 1e-4;  ///< m, convergence threshold of the tip position error
  double angle_tolerance = 1e-3;     ///< rad, convergence threshold of the orientation error
};

/// Result of an IK solve.
struct IkResult {
  Joints q = Joints::Zero();    ///< best configuration found (always within the joint limits)
  bool converged = false;       ///< both tolerances met
  double position_error = 0.0;  ///< m
  double angle_error = 0.0;     ///< rad
  int iterations = 0;
};

/// The kinematic chain of one Baxter arm with a spoon of a given length held along the hand's z.
/// Immutable after construction; every method is const and thread-safe.
class Arm {
 public:
  /// `spoon_length` (m, >= 0) is the tip offset along hand z; `spoon_radius` (m, > 0) the
  /// spoon shaft's collision radius.
  explicit Arm(Side side = Side::kLeft, double spoon_length = 0.15, double spoon_radius = 0.012);

  Side side() const { return side_; }
  double spoonLength() const { return spoon_length_; }

  /// Joint limits (rad) from the URDF.
  static const Joints& lower();
  static const Joints& upper();
  /// URDF maximum joint velocities (rad/s).
  static const Joints& maxVelocity();
  /// Joint names "s0" .. "w2".
  static const std::array<const char*, kJoints>& jointNames();
  /// True when every q_i is finite and within [lower_i, upper_i].
  static bool withinLimits(const Joints& q);
  /// q clamped into the limits.
  static Joints clamp(const Joints& q);

  /// Forward kinematics of every frame.
  ArmFrames forward(const Joints& q) const;
  /// Hand pose only.
  Eigen::Isometry3d hand(const Joints& q) const { return forward(q).hand; }
  /// Spoon-tip pose only (orientation = hand orientation).
  Eigen::Isometry3d tip(const Joints& q) const { return forward(q).tip; }
  /// Spoon-tip position: tip(q).translation() bit for bit, by the same products without the
  /// frames it does not need, and without w2's rotation when the tip lies on w2's axis (the task
  /// features' hot path: an FK at every quadrature node of every roadmap edge).
  Eigen::Vector3d tipPosition(const Joints& q) const;

  /// Geometric Jacobian of the spoon tip (6 x 7): rows 0-2 linear velocity (m/rad), rows 3-5
  /// angular velocity (rad/rad), both in the base frame.
  Eigen::Matrix<double, 6, kJoints> tipJacobian(const Joints& q) const;

  /// The capsule specs, in the order of capsules(): 0 upper_shoulder, 1 lower_shoulder,
  /// 2 upper_elbow, 3 upper_elbow_visual, 4 lower_elbow, 5 upper_forearm, 6 upper_forearm_visual,
  /// 7 lower_forearm, 8 wrist, 9 hand, 10 spoon.
  const std::array<CapsuleSpec, kCapsules>& capsuleSpecs() const { return specs_; }
  /// Pose of each capsule's centre (capsule axis = local z), from a FK evaluation.
  std::array<Eigen::Isometry3d, kCapsules> capsulePoses(const ArmFrames& frames) const;
  /// Capsules as segments in base.
  std::array<Capsule, kCapsules> capsules(const ArmFrames& frames) const;
  /// The same capsules straight from q, by one FK pass that forms only what the capsules need
  /// (no isometry products; w2 is skipped, since every capsule past it is symmetric about its
  /// axis). Equal to capsules(forward(q)) up to rounding; the hot path of CapsuleScene.
  std::array<Capsule, kCapsules> capsulesAt(const Joints& q) const;

  /// Damped-least-squares IK for the spoon tip from `seed`; joint limits are respected by
  /// clamping after every step. Deterministic.
  IkResult solve(const IkTarget& target, const Joints& seed, const IkSettings& settings = {}) const;

 private:
  Side side_;
  double spoon_length_;
  Eigen::Isometry3d mount_;
  std::array<Eigen::Isometry3d, kJoints> origin_;  ///< parent -> joint frame, before Rz(q)
  Eigen::Isometry3d hand_offset_, tip_offset_;
  Eigen::Isometry3d elbow_visual_, forearm_visual_;  ///< fixed second parts (docs/baxter.md)
  std::array<CapsuleSpec, kCapsules> specs_;
  /// The hand and tip offsets keep the tip on w2's axis (z): w2's angle then moves the tip only
  /// through products with exact zeros (tipPosition skips it).
  bool tip_on_w2_axis_ = false;
};

/// Rotation of a URDF origin: roll, pitch, yaw about the fixed X, Y, Z axes (R = Rz Ry Rx).
Eigen::Matrix3d rpy(double roll, double pitch, double yaw);

/// Angle (rad, 0..pi) between two unit vectors.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace strm::environments::baxter
