#pragma once
// The analytic collision backend of the Baxter scene: the arm's capsules against the scene's fixed
// primitives by closed-form distance tests (capsule_geometry.hpp), without FCL. It answers the
// same questions as Scene — same collision model (Scene's objects with their margins, the same
// capsule-vs-kind filter and self-collision pairs, see scene.hpp), same bounds, task point, travel
// time and motion sampling — several times faster (strm_bench; docs/design.md §14).
//
// Exactness: capsule-box, capsule-sphere and capsule-capsule tests are exact distance tests;
// capsule-cylinder tests bound the distance to within 1e-10 m and count a capsule closer than
// that to contact as touching (conservative). FCL (the reference, Scene) decides with GJK/MPR
// tolerances; tests/environments/test_capsule_scene.cpp states the band where the two may differ.
#include <array>
#include <vector>

#include "core/environment.hpp"
#include "environments/baxter/kinematics.hpp"
#include "environments/baxter/params.hpp"
#include "environments/baxter/scene.hpp"

namespace strm::environments::baxter {

/// Arm + fixed world as a core::Environment (d = 7, k = 3), checked in closed form. Immutable
/// after construction: const methods are thread-safe and take no lock.
class CapsuleScene : public core::Environment {
 public:
  /// The robot and the fixed world of `scene` (its objects as padded there, its settings); the
  /// scene is copied from and need not outlive this object.
  explicit CapsuleScene(const Scene& scene);

  // core::Environment
  int dim() const override { return kJoints; }
  const core::Vec& lowerBounds() const override { return lower_; }
  const core::Vec& upperBounds() const override { return upper_; }
  int pointDim() const override { return 3; }
  /// Spoon-tip position (m).
  core::Vec taskPoint(const core::Vec& q) const override;
  void taskPointTo(const core::Vec& q, double* out) const override;
  /// Joint limits and no contact, as Scene::isStateValid.
  bool isStateValid(const core::Vec& q) const override;
  /// Samples the straight segment as Scene::isMotionValid does (ends, then the interior every
  /// motionResolution() rad in bisection order).
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override;
  /// The interior samples of isMotionValid only (the ends are known valid).
  bool isMotionValidBetweenValid(const core::Vec& a, const core::Vec& b) const override;
  /// No arm capsule (spoon included) meets the ball (c, r) at the motion samples of
  /// isMotionValid (ends included), by exact capsule-point distance.
  bool motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                         double r) const override;
  /// As Scene's (the same capsules at the same samples).
  bool sweptCover(const core::Vec& a, const core::Vec& b,
                  std::vector<double>& boxes) const override;
  bool sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const override;
  double motionResolution() const override { return params_.motion_resolution; }
  /// max_i |b_i - a_i| / joint_speed (s).
  double travelTime(const core::Vec& a, const core::Vec& b) const override;

  /// True when some tested capsule pair or capsule-object pair touches at q (joint limits are not
  /// checked), as Scene::firstContact(q).has_value().
  bool inContact(const Joints& q) const;
  /// The least signed clearance (m) over every pair the scene tests at q: distance between the
  /// capsule's axis and the object (or the other capsule's axis) minus the radii; negative in
  /// contact (a capsule axis inside an object gives minus its radius). For tests and diagnosis:
  /// no culling, cylinder distances converged to 1e-12 m.
  double clearance(const Joints& q) const;

  const Arm& arm() const { return arm_; }
  const Params& params() const { return params_; }

 private:
  /// A scene object in the form the tests need.
  struct Primitive {
    SceneObject::Shape shape = SceneObject::Shape::kBox;
    Eigen::Matrix3d to_local;  ///< base -> object frame rotation (transpose of the pose's)
    Eigen::Vector3d centre;    ///< object centre in base (m)
    Eigen::Vector3d half;      ///< box: half sides; cylinder: (R, R, H/2); sphere: (r, r, r) (m)
    Eigen::Vector3d lo, hi;    ///< axis-aligned bounds in base (m)
  };
  /// The objects of one kind, contiguous in prims_, with the union of their bounds.
  struct Group {
    ObjectKind kind = ObjectKind::kBody;
    int begin = 0, end = 0;
    Eigen::Vector3d lo, hi;
  };

  bool capsulesTouch(const std::array<Capsule, kCapsules>& caps) const;

  Params params_;
  Arm arm_;
  core::Vec lower_, upper_;
  std::vector<Primitive> prims_;
  std::vector<Group> groups_;
  std::array<std::vector<int>, kCapsules>
      groups_of_;  ///< per capsule, the groups it is tested with
  std::array<double, kSelfCollisionPairs.size()> self_reach2_{};  ///< m^2, see the constructor
};

}  // namespace strm::environments::baxter
