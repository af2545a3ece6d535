#include "environments/baxter/kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace strm::environments::baxter {

namespace {

constexpr double kH = 1.57079632679;  // the URDF's pi/2

Eigen::Isometry3d origin(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = rpy(roll, pitch, yaw);
  return t;
}

Eigen::Isometry3d alongZ(double offset) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation().z() = offset;
  return t;
}

// sin and cos of every joint angle, to within an ulp or two for |q_i| <= 4 rad (the limits'
// range; std::sin and std::cos beyond it), much faster than those: q = k pi/2 + r with
// |r| <= pi/4 (k in -3..3; for |k| <= 2, k * kHalfPiHi and the subtraction are exact), then Taylor
// series of degree 15 and 16, whose truncation error (pi/4)^17 / 17! < 5e-17 is below half an ulp
// of the result. The angles are independent, so one loop over all of them lets their polynomials
// overlap (two to an SSE2 register), where a call per joint in the FK chain would run them one
// after another.
void jointSinCos(const Joints& q, Joints& sin_q, Joints& cos_q) {
  constexpr double kHalfPiHi = 1.57079632679489655800e+00;  // nearest double to pi/2
  constexpr double kHalfPiLo = 6.12323399573676603587e-17;  // pi/2 - kHalfPiHi
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: +kRound -kRound rounds to nearest
  // Eight lanes (the eighth is padding) in local arrays: no aliasing, an even trip count.
  constexpr int kLanes = 8;
  static_assert(kJoints < kLanes);
  alignas(16) double x[kLanes] = {}, s[kLanes], c[kLanes];
  for (int i = 0; i < kJoints; ++i) x[i] = std::abs(q[i]) <= 4.0 ? q[i] : 0.0;  // else: below
  for (int i = 0; i < kLanes; ++i) {
    const double k = (x[i] * 0.63661977236758134308 + kRound) - kRound;
    const double r = (x[i] - k * kHalfPiHi) - k * kHalfPiLo, r2 = r * r;
    // 1/n! for the odd (sin) and even (cos) terms.
    const double sr =
        r + r * r2 *
                (-1.0 / 6 +
                 r2 * (1.0 / 120 +
                       r2 * (-1.0 / 5040 +
                             r2 * (1.0 / 362880 +
                                   r2 * (-1.0 / 39916800 +
                                         r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
    const double cr =
        1.0 +
        r2 * (-0.5 +
              r2 * (1.0 / 24 +
                    r2 * (-1.0 / 720 +
                          r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
                                                    r2 * (1.0 / 479001600 +
                                                          r2 * (-1.0 / 87178291200 +
                                                                r2 * (1.0 / 20922789888000))))))));
    // Quadrant k mod 4: (sin, cos) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr).
    const int quadrant = static_cast<int>(k) & 3;
    const double sv = (quadrant & 1) != 0 ? cr : sr, cv = (quadrant & 1) != 0 ? sr : cr;
    s[i] = (quadrant & 2) != 0 ? -sv : sv;
    c[i] = ((quadrant + 1) & 2) != 0 ? -cv : cv;
  }
  for (int i = 0; i < kJoints; ++i) {
    if (std::abs(q[i]) <= 4.0) {
      sin_q[i] = s[i], cos_q[i] = c[i];
    } else {
      sin_q[i] = std::sin(q[i]), cos_q[i] = std::cos(q[i]);
    }
  }
}

// Right-multiplies a frame's rotation r by Rz(q), given sin q and cos q.
template <class Rotation>
[[gnu::always_inline]] inline void rotateZ(Rotation&& r, double s, double c) {
  const Eigen::Vector3d x = r.col(0), y = r.col(1);
  r.col(0) = c * x + s * y;
  r.col(1) = -s * x + c * y;
}

}  // namespace

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of |a x b| and a.b is accurate at every angle, unlike acos near 0 and pi.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Arm::Arm(Side side, double spoon_length, double spoon_radius)
    : side_(side), spoon_length_(spoon_length) {
  if (!(spoon_length >= 0.0) || !(spoon_radius > 0.0))
    throw core::InputError("baxter: spoon length must be >= 0 and spoon radius > 0");
  const double sign = side == Side::kLeft ? 1.0 : -1.0;
  mount_ = origin(0.024645, sign * 0.219645, 0.118588, 0, 0, sign * 0.7854);
  origin_ = {origin(0.055695, 0, 0.011038, 0, 0, 0),  // s0
             origin(0.069, 0, 0.27035, -kH, 0, 0),    // s1
             origin(0.102, 0, 0, kH, 0, kH),          // e0
             origin(0.069, 0, 0.26242, -kH, -kH, 0),  // e1
             origin(0.10359, 0, 0, kH, 0, kH),        // w0
             origin(0.01, 0, 0.2707, -kH, -kH, 0),    // w1
             origin(0.115975, 0, 0, kH, 0, kH)};      // w2
  hand_offset_ = origin(0, 0, 0.11355, 0, 0, 0);
  tip_offset_ = alongZ(spoon_length);
  elbow_visual_ = origin(0.107, 0, 0, kH, 0, kH);
  forearm_visual_ = origin(0.088, 0, 0, kH, 0, kH);
  // The spoon shaft runs from the hand to the tip: a capsule whose far cap ends at the tip.
  const double shaft = std::max(0.0, spoon_length - spoon_radius);
  specs_ = {CapsuleSpec{"upper_shoulder", 0.06, 0.2722, 0.1361},
            CapsuleSpec{"lower_shoulder", 0.06, 0.12, 0.0},
            CapsuleSpec{"upper_elbow", 0.06, 0.107, -0.0535},
            CapsuleSpec{"upper_elbow_visual", 0.06, 0.273, 0.1365},
            CapsuleSpec{"lower_elbow", 0.06, 0.10, 0.0},
            CapsuleSpec{"upper_forearm", 0.06, 0.088, -0.044},
            CapsuleSpec{"upper_forearm_visual", 0.06, 0.272, 0.136},
            CapsuleSpec{"lower_forearm", 0.06, 0.10, 0.0},
            CapsuleSpec{"wrist", 0.06, 0.165, 0.0},
            CapsuleSpec{"hand", 0.04, 0.0464, -0.0232},
            CapsuleSpec{"spoon", spoon_radius, shaft, 0.5 * shaft}};
  tip_on_w2_axis_ = hand_offset_.linear().col(2) == Eigen::Vector3d::UnitZ() &&
                    hand_offset_.translation().head<2>().isZero(0.0) &&
                    tip_offset_.translation().head<2>().isZero(0.0);
}

const Joints& Arm::lower() {
  static const Joints l =
      (Joints() << -1.70167993878, -2.147, -3.05417993878, -0.05, -3.059, -1.57079632679, -3.059)
          .finished();
  return l;
}

const Joints& Arm::upper() {
  static const Joints u =
      (Joints() << 1.70167993878, 1.047, 3.05417993878, 2.618, 3.059, 2.094, 3.059).finished();
  return u;
}

const Joints& Arm::maxVelocity() {
  static const Joints v = (Joints() << 1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0).finished();
  return v;
}

const std::array<const char*, kJoints>& Arm::jointNames() {
  static const std::array<const char*, kJoints> names = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
  return names;
}

bool Arm::withinLimits(const Joints& q) {
  for (int i = 0; i < kJoints; ++i)
    if (!std::isfinite(q[i]) || q[i] < lower()[i] || q[i] > upper()[i]) return false;
  return true;
}

Joints Arm::clamp(const Joints& q) { return q.cwiseMax(lower()).cwiseMin(upper()); }

ArmFrames Arm::forward(const Joints& q) const {
  ArmFrames f;
  f.mount = mount_;
  Joints sin_q, cos_q;
  jointSinCos(q, sin_q, cos_q);
  Eigen::Isometry3d t = mount_;
  for (int i = 0; i < kJoints; ++i) {
    t = t * origin_[i];
    rotateZ(t.linear(), sin_q[i], cos_q[i]);
    f.joint[i] = t;
  }
  f.hand = t * hand_offset_;
  f.tip = f.hand * tip_offset_;
  return f;
}

Eigen::Vector3d Arm::tipPosition(const Joints& q) const {
  // forward()'s products in its order (R, p: the running frame's rotation and origin, as in an
  // isometry product), so that every bit agrees, without the frames' storage.
  Joints sin_q, cos_q;
  jointSinCos(q, sin_q, cos_q);
  Eigen::Matrix3d r = mount_.linear();
  Eigen::Vector3d p = mount_.translation();
  for (int i = 0; i < kJoints; ++i) {
    p = r * origin_[i].translation() + p;
    r = r * origin_[i].linear();
    // Rz(q_w2) changes columns 0 and 1 of the frame. With the tip on the frame's z axis they
    // enter the tip only multiplied by exact zeros, which give the same sum (for a finite angle).
    if (i + 1 < kJoints || !tip_on_w2_axis_ || !std::isfinite(q[i])) rotateZ(r, sin_q[i], cos_q[i]);
  }
  const Eigen::Vector3d hand_p = r * hand_offset_.translation() + p;
  const Eigen::Matrix3d hand_r = r * hand_offset_.linear();
  return hand_r * tip_offset_.translation() + hand_p;
}

Eigen::Matrix<double, 6, kJoints> Arm::tipJacobian(const Joints& q) const {
  const ArmFrames f = forward(q);
  Eigen::Matrix<double, 6, kJoints> j;
  const Eigen::Vector3d p = f.tip.translation();
  for (int i = 0; i < kJoints; ++i) {
    const Eigen::Vector3d z = f.joint[i].linear().col(2);
    j.block<3, 1>(0, i) = z.cross(p - f.joint[i].translation());
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

std::array<Eigen::Isometry3d, kCapsules> Arm::capsulePoses(const ArmFrames& f) const {
  // Carrying frames, in capsule order (see capsuleSpecs()).
  const std::array<Eigen::Isometry3d, kCapsules> carrier = {f.joint[0],
                                                            f.joint[1],
                                                            f.joint[2],
                                                            f.joint[1] * elbow_visual_,
                                                            f.joint[3],
                                                            f.joint[4],
                                                            f.joint[3] * forearm_visual_,
                                                            f.joint[5],
                                                            f.joint[6],
                                                            f.hand,
                                                            f.hand};
  std::array<Eigen::Isometry3d, kCapsules> out;
  for (int i = 0; i < kCapsules; ++i) {
    out[i] = carrier[i];
    out[i].translation() += specs_[i].center * carrier[i].linear().col(2);
  }
  return out;
}

std::array<Capsule, kCapsules> Arm::capsules(const ArmFrames& frames) const {
  const auto poses = capsulePoses(frames);
  std::array<Capsule, kCapsules> out;
  for (int i = 0; i < kCapsules; ++i) {
    const Eigen::Vector3d half = 0.5 * specs_[i].length * poses[i].linear().col(2);
    out[i] =
        Capsule{poses[i].translation() - half, poses[i].translation() + half, specs_[i].radius};
  }
  return out;
}

std::array<Capsule, kCapsules> Arm::capsulesAt(const Joints& q) const {
  // R, p: the running frame; joint i's frame is (R_{i-1} O_i.R Rz(q_i), p_{i-1} + R_{i-1} O_i.t).
  std::array<Eigen::Matrix3d, kJoints> rot;
  std::array<Eigen::Vector3d, kJoints> pos;
  Joints sin_q, cos_q;
  jointSinCos(q, sin_q, cos_q);
  Eigen::Matrix3d r = mount_.linear();
  Eigen::Vector3d p = mount_.translation();
  for (int i = 0; i < kJoints; ++i) {
    p += r * origin_[i].translation();
    r = r * origin_[i].linear();
    if (i < kJoints - 1) rotateZ(r, sin_q[i], cos_q[i]);
    rot[i] = r;
    pos[i] = p;
  }
  // Capsule carriers as (origin, z axis), in capsule order (see capsuleSpecs()).
  const Eigen::Vector3d hand_z = rot[6] * hand_offset_.linear().col(2);
  const Eigen::Vector3d hand_p = pos[6] + rot[6] * hand_offset_.translation();
  const std::array<Eigen::Vector3d, kCapsules> origin = {
      pos[0],
      pos[1],
      pos[2],
      pos[1] + rot[1] * elbow_visual_.translation(),
      pos[3],
      pos[4],
      pos[3] + rot[3] * forearm_visual_.translation(),
      pos[5],
      pos[6],
      hand_p,
      hand_p};
  const std::array<Eigen::Vector3d, kCapsules> axis = {rot[0].col(2),
                                                       rot[1].col(2),
                                                       rot[2].col(2),
                                                       rot[1] * elbow_visual_.linear().col(2),
                                                       rot[3].col(2),
                                                       rot[4].col(2),
                                                       rot[3] * forearm_visual_.linear().col(2),
                                                       rot[5].col(2),
                                                       rot[6].col(2),
                                                       hand_z,
                                                       hand_z};
  std::array<Capsule, kCapsules> out;
  for (int i = 0; i < kCapsules; ++i) {
    const Eigen::Vector3d c = origin[i] + specs_[i].center * axis[i];
    const Eigen::Vector3d half = 0.5 * specs_[i].length * axis[i];
    out[i] = Capsule{c - half, c + half, specs_[i].radius};
  }
  return out;
}

IkResult Arm::solve(const IkTarget& target, const Joints& seed, const IkSettings& s) const {
  IkResult best;
  best.q = clamp(seed);
  double best_score = std::numeric_limits<double>::infinity();
  Joints q = best.q;
  const Eigen::Vector3d target_axis = target.rotation.col(2);
  for (int it = 0; it <= s.max_iterations; ++it) {
    const ArmFrames f = forward(q);
    const Eigen::Vector3d ep = target.position - f.tip.translation();
    Eigen::Vector3d eo;
    const Eigen::Vector3d axis = f.tip.linear().col(2);
    if (target.free_yaw) {
      // Rotation that takes the current tool axis onto the target axis.
      const Eigen::Vector3d c = axis.cross(target_axis);
      const double sn = c.norm();
      const double ang = std::atan2(sn, axis.dot(target_axis));
      eo = sn > 1e-12 ? Eigen::Vector3d(c * (ang / sn)) : Eigen::Vector3d::Zero();
      if (sn <= 1e-12 && ang > 1.0) {  // exactly opposite: any perpendicular axis
        eo = axis.unitOrthogonal() * ang;
      }
    } else {
      const Eigen::AngleAxisd aa(target.rotation * f.tip.linear().transpose());
      eo = aa.axis() * aa.angle();
    }
    const double pe = ep.norm(), ae = eo.norm();
    const double score = pe + s.orientation_weight * ae;
    if (score < best_score) {
      best_score = score;
      best.q = q;
      best.position_error = pe;
      best.angle_error = ae;
      best.iterations = it;
    }
    if (pe < s.position_tolerance && ae < s.angle_tolerance) {
      best.converged = true;
      break;
    }
    if (it == s.max_iterations) break;
    Eigen::Matrix<double, 6, kJoints> j = tipJacobian(q);
    if (target.free_yaw) {
      // Drop the angular velocity about the current tool axis from the constrained rows.
      const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - axis * axis.transpose();
      j.bottomRows<3>() = proj * j.bottomRows<3>();
    }
    j.bottomRows<3>() *= s.orientation_weight;
    Eigen::Matrix<double, 6, 1> e;
    e << ep, s.orientation_weight * eo;
    const Eigen::Matrix<double, 6, 6> a =
        j * j.transpose() + s.damping * s.damping * Eigen::Matrix<double, 6, 6>::Identity();
    Joints dq = j.transpose() * a.ldlt().solve(e);
    const double n = dq.norm();
    if (n > s.max_step) dq *= s.max_step / n;
    q = clamp(q + dq);
  }
  return best;
}

}  // namespace strm::environments::baxter
