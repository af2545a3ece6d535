#pragma once
// The Baxter kinematic scene: the arm's capsule model against an FCL world of fixed objects
// (paper §V-B, Fig. 8; docs/design.md §8).
//
// Collision model (what is checked against what):
//  - every arm capsule (10 URDF links + hand) and the spoon shaft against the table, the bucket's
//    walls (the bucket is open: 16 wall panels, so the spoon can enter it), the paper-towel roll
//    and the lamp shade;
//  - the links below the shoulder (from the upper elbow on) against the robot's own body: torso
//    (two boxes), pedestal and head sphere. The two shoulder capsules are mounted in the torso and
//    overlap it at every configuration, so they are exempt;
//  - self-collision (Params::self_collision): shoulder and upper-elbow capsules (0-3) against
//    wrist, hand and spoon (8-10), and the shoulders (0-1) against the lower forearm (7), by exact
//    segment-segment distance. Adjacent and near-adjacent links are not checked (their URDF
//    cylinders touch at the joints);
//  - the bowl is a landmark and moves, so it is NOT part of the planning world (the core's planner
//    assumes static obstacles, paper §III); bowlContact() checks the arm links and hand (not the
//    spoon, which may dip below the rim) against a bowl at a given position, for the checker.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/environment.hpp"
#include "environments/baxter/kinematics.hpp"
#include "environments/baxter/params.hpp"

namespace fcl {
template <typename S>
class BroadPhaseCollisionManager;
template <typename S>
class CollisionObject;
}  // namespace fcl

namespace strm::environments::baxter {

/// What a scene object is, for collision filtering and for renderers.
enum class ObjectKind { kBody, kTable, kBucket, kRoll, kLamp, kBowl };

/// Self-collision pairs (capsule indices, see Arm::capsuleSpecs()) that the scenes test: the
/// shoulder and upper-elbow capsules (0-3) against wrist, hand and spoon (8-10), and the shoulders
/// (0-1) against the lower forearm (7).
inline constexpr std::array<std::pair<int, int>, 14> kSelfCollisionPairs = {{{0, 8},
                                                                             {0, 9},
                                                                             {0, 10},
                                                                             {1, 8},
                                                                             {1, 9},
                                                                             {1, 10},
                                                                             {2, 8},
                                                                             {2, 9},
                                                                             {2, 10},
                                                                             {3, 8},
                                                                             {3, 9},
                                                                             {3, 10},
                                                                             {0, 7},
                                                                             {1, 7}}};

/// True when the scenes test arm capsule `capsule` against fixed objects of kind `kind` (see the
/// file comment; the bowl is tested only by Scene::bowlContact).
constexpr bool testsAgainst(int capsule, ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kTable:
    case ObjectKind::kBucket:
    case ObjectKind::kRoll:
    case ObjectKind::kLamp:
      return true;
    case ObjectKind::kBody:
      return capsule >= 3;
    case ObjectKind::kBowl:
      return false;
  }
  return false;
}

/// A primitive of the scene, enough to draw it.
struct SceneObject {
  enum class Shape { kBox, kCylinder, kSphere };
  std::string name;  ///< "table", "bucket_wall_3", "roll", "lamp_shade", "torso_lower", ...
  ObjectKind kind = ObjectKind::kBody;
  Shape shape = Shape::kBox;
  /// Box: full side lengths (x, y, z) in its own frame. Cylinder: (radius, radius, height) along
  /// its own z. Sphere: (radius, radius, radius). Metres.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< centre and axes in base
};

/// The random part of a world: the roll's position (the bowl is a landmark, not an obstacle).
struct Layout {
  bool roll = false;                    ///< the paper-towel roll is present
  Eigen::Vector2d roll_xy{0.72, 0.25};  ///< m, roll centre on the table
};

/// The first contact found by a collision query.
struct Contact {
  std::string link;    ///< arm capsule name ("wrist", "spoon", ...)
  std::string object;  ///< scene object name, or another link's name for self-collision
};

/// Arm + FCL scene as a core::Environment: d = 7 joint angles (rad), task point = spoon tip
/// (k = 3, base frame). Const methods are thread-safe: the FCL world is read-only after
/// construction and every query leases its own arm collision objects from a small pool.
/// The interior samples of the straight joint-space segment a -> b, every `resolution` rad
/// (Euclidean), coarse to fine (midpoint first) so that collisions are found early: true when
/// `inContact(q)` is false at every one. Both backends' motion checks sample through it.
template <class InContact>
bool interiorSamplesFree(const core::Vec& a, const core::Vec& b, double resolution,
                         InContact&& inContact) {
  const int steps = static_cast<int>(std::ceil((b - a).norm() / resolution));
  if (steps <= 1) return true;
  const Joints ja(a), delta(b - a);
  for (int stride = 1 << static_cast<int>(std::ceil(std::log2(steps))); stride >= 1; stride /= 2)
    for (int k = stride; k < steps; k += 2 * stride)
      if (inContact(Joints(ja + delta * (static_cast<double>(k) / steps)))) return false;
  return true;
}

/// Calls f(q) at every configuration the motion checks sample on a -> b: both ends and the
/// interior samples of interiorSamplesFree (in order from a).
template <class F>
void forMotionSamples(const core::Vec& a, const core::Vec& b, double resolution, F&& f) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution)));
  const Joints ja(a), delta(b - a);
  for (int k = 0; k <= steps; ++k) f(Joints(ja + delta * (static_cast<double>(k) / steps)));
}

/// Environment::sweptCover of the arm on a -> b: one box per capsule (spoon included) per motion
/// sample (forMotionSamples), padded by `pad` m.
void armSweptCover(const Arm& arm, const core::Vec& a, const core::Vec& b, double resolution,
                   double pad, std::vector<double>& boxes);
/// Environment::sweptBox from that cover.
void armSweptBox(const Arm& arm, const core::Vec& a, const core::Vec& b, double resolution,
                 double pad, double* lo, double* hi);

class Scene : public core::Environment {
 public:
  Scene(const Params& params, const Layout& layout);
  ~Scene() override;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // core::Environment
  int dim() const override { return kJoints; }
  const core::Vec& lowerBounds() const override { return lower_; }
  const core::Vec& upperBounds() const override { return upper_; }
  int pointDim() const override { return 3; }
  /// Spoon-tip position (m).
  core::Vec taskPoint(const core::Vec& q) const override;
  void taskPointTo(const core::Vec& q, double* out) const override;
  /// Joint limits and no contact (see the file comment for what is checked).
  bool isStateValid(const core::Vec& q) const override;
  /// Samples the straight joint-space segment every motionResolution() rad (Euclidean), ends
  /// included, in bisection order so that collisions are found early.
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override;
  /// The interior samples of isMotionValid only (the ends are known valid).
  bool isMotionValidBetweenValid(const core::Vec& a, const core::Vec& b) const override;
  /// Moving obstacles (docs/design.md §18): no arm capsule (spoon included) meets the ball (c, r)
  /// at the motion samples of isMotionValid (ends included), by FCL against a sphere.
  bool motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                         double r) const override;
  /// The capsules' boxes at those samples (armSweptCover) and their union.
  bool sweptCover(const core::Vec& a, const core::Vec& b,
                  std::vector<double>& boxes) const override;
  bool sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const override;
  double motionResolution() const override { return params_.motion_resolution; }
  /// max_i |b_i - a_i| / joint_speed (s).
  double travelTime(const core::Vec& a, const core::Vec& b) const override;

  /// The first contact at q, or nothing when collision-free. Joint limits are not checked.
  std::optional<Contact> firstContact(const Joints& q) const;
  /// Contact of the arm links or hand (not the spoon) with a bowl whose centre is at bowl_xy.
  std::optional<Contact> bowlContact(const Joints& q, const Eigen::Vector2d& bowl_xy) const;

  const Arm& arm() const { return arm_; }
  const Params& params() const { return params_; }
  const Layout& layout() const { return layout_; }
  /// Every fixed object of the planning world (what a renderer draws; the bowl is separate).
  const std::vector<SceneObject>& objects() const { return objects_; }
  /// The bowl drawn as a scene object at bowl_xy (standing on the table).
  SceneObject bowlObject(const Eigen::Vector2d& bowl_xy) const;

  /// Number of state checks run so far (all threads), for measurements.
  long long checks() const;

  static Joints toJoints(const core::Vec& q);

 private:
  struct Probe;
  class Lease;
  std::optional<Contact> query(const Joints& q, const Eigen::Vector2d* bowl_xy) const;

  Params params_;
  Layout layout_;
  Arm arm_;
  core::Vec lower_, upper_;
  std::vector<SceneObject> objects_;
  std::vector<std::unique_ptr<fcl::CollisionObject<double>>> fcl_objects_;
  std::unique_ptr<fcl::BroadPhaseCollisionManager<double>> manager_;
  std::array<unsigned, kCapsules> masks_{};  ///< per capsule, bit per ObjectKind it is tested with
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<Probe>> pool_;
  mutable long long checks_ = 0;  ///< guarded by pool_mutex_
};

}  // namespace strm::environments::baxter
