#include "environments/baxter/scene.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "environments/baxter/capsule_geometry.hpp"

namespace strm::environments::baxter {

namespace {

constexpr unsigned bit(ObjectKind k) { return 1u << static_cast<unsigned>(k); }

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

SceneObject box(std::string name, ObjectKind kind, double x0, double x1, double y0, double y1,
                double z0, double z1) {
  SceneObject o;
  o.name = std::move(name);
  o.kind = kind;
  o.shape = SceneObject::Shape::kBox;
  o.size = Eigen::Vector3d(x1 - x0, y1 - y0, z1 - z0);
  o.pose = at(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1));
  return o;
}

SceneObject cylinder(std::string name, ObjectKind kind, double x, double y, double z0, double r,
                     double h) {
  SceneObject o;
  o.name = std::move(name);
  o.kind = kind;
  o.shape = SceneObject::Shape::kCylinder;
  o.size = Eigen::Vector3d(r, r, h);
  o.pose = at(x, y, z0 + 0.5 * h);
  return o;
}

std::shared_ptr<fcl::CollisionGeometryd> geometryOf(const SceneObject& o) {
  switch (o.shape) {
    case SceneObject::Shape::kBox:
      return std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
    case SceneObject::Shape::kCylinder:
      return std::make_shared<fcl::Cylinderd>(o.size.x(), o.size.z());
    case SceneObject::Shape::kSphere:
      return std::make_shared<fcl::Sphered>(o.size.x());
  }
  return nullptr;
}

// Scene objects carry their index in objects_ as FCL user data; arm probes carry kArmTag.
struct ArmTag {};
ArmTag kArmTag;

struct QueryData {
  const std::vector<SceneObject>* objects = nullptr;
  unsigned mask = 0;
  int hit = -1;  ///< index of the scene object hit
};

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<QueryData*>(cdata);
  fcl::CollisionObjectd* scene = o1->getUserData() == &kArmTag ? o2 : o1;
  const auto index = static_cast<int>(reinterpret_cast<std::intptr_t>(scene->getUserData()));
  if (!(data->mask & bit((*data->objects)[index].kind))) return false;
  fcl::CollisionRequestd request;  // one contact, no penetration depth
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, request, result);
  if (result.isCollision()) {
    data->hit = index;
    return true;
  }
  return false;
}

}  // namespace

// One set of arm collision objects; a query owns one for its duration.
struct Scene::Probe {
  std::array<std::unique_ptr<fcl::CollisionObjectd>, kCapsules> links;
};

class Scene::Lease {
 public:
  explicit Lease(const Scene& s) : scene_(s) {
    std::lock_guard<std::mutex> lock(s.pool_mutex_);
    ++s.checks_;
    if (!s.pool_.empty()) {
      probe_ = std::move(s.pool_.back());
      s.pool_.pop_back();
    }
  }
  ~Lease() {
    if (!probe_) return;
    std::lock_guard<std::mutex> lock(scene_.pool_mutex_);
    scene_.pool_.push_back(std::move(probe_));
  }
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  Probe& probe() {
    if (!probe_) {
      probe_ = std::make_unique<Probe>();
      for (int i = 0; i < kCapsules; ++i) {
        const CapsuleSpec& c = scene_.arm_.capsuleSpecs()[i];
        probe_->links[i] = std::make_unique<fcl::CollisionObjectd>(
            std::make_shared<fcl::Capsuled>(c.radius, c.length));
        probe_->links[i]->setUserData(&kArmTag);
      }
    }
    return *probe_;
  }

 private:
  const Scene& scene_;
  std::unique_ptr<Probe> probe_;
};

Scene::Scene(const Params& p, const Layout& layout)
    : params_(p),
      layout_(layout),
      arm_(p.right_arm ? Side::kRight : Side::kLeft, p.spoon_length, p.spoon_radius),
      lower_(Arm::lower()),
      upper_(Arm::upper()) {
  if (!(p.motion_resolution > 0.0) || !(p.joint_speed > 0.0))
    throw core::InputError("baxter: motion_resolution and joint_speed must be positive");
  if (p.bucket_segments < 6) throw core::InputError("baxter: bucket_segments must be >= 6");
  if (!(p.collision_margin >= 0.0) || !(p.planning_margin >= 0.0))
    throw core::InputError("baxter: collision_margin and planning_margin must be >= 0");
  // The robot's body (docs/baxter.md).
  objects_.push_back(box("torso_lower", ObjectKind::kBody, -0.22, 0.20, -0.34, 0.34, -0.06, 0.30));
  objects_.push_back(box("torso_upper", ObjectKind::kBody, -0.22, 0.12, -0.23, 0.23, 0.30, 0.60));
  objects_.push_back(box("pedestal", ObjectKind::kBody, -0.50, 0.42, -0.42, 0.42, -0.92, -0.06));
  SceneObject head;
  head.name = "head";
  head.kind = ObjectKind::kBody;
  head.shape = SceneObject::Shape::kSphere;
  head.size = Eigen::Vector3d::Constant(0.22);
  head.pose = at(0.04, 0.0, 0.75);
  objects_.push_back(head);
  objects_.push_back(box("table", ObjectKind::kTable, p.table_x_min, p.table_x_max, p.table_y_min,
                         p.table_y_max, p.table_top - p.table_thickness, p.table_top));
  // Open bucket: flat panels whose outer faces' corners lie on the outer radius's polygon.
  const int n = p.bucket_segments;
  const double width = 2.0 * p.bucket_radius * std::tan(M_PI / n);
  for (int i = 0; i < n; ++i) {
    const double th = 2.0 * M_PI * i / n;
    const double rc = p.bucket_radius - 0.5 * p.bucket_wall;
    SceneObject w;
    w.name = "bucket_wall_" + std::to_string(i);
    w.kind = ObjectKind::kBucket;
    w.shape = SceneObject::Shape::kBox;
    w.size = Eigen::Vector3d(p.bucket_wall, width, p.bucket_height);
    w.pose = at(p.bucket_x + rc * std::cos(th), p.bucket_y + rc * std::sin(th),
                p.table_top + 0.5 * p.bucket_height, th);
    objects_.push_back(w);
  }
  if (layout.roll)
    objects_.push_back(cylinder("roll", ObjectKind::kRoll, layout.roll_xy.x(), layout.roll_xy.y(),
                                p.table_top, p.roll_radius, p.roll_height));
  objects_.push_back(cylinder("lamp_shade", ObjectKind::kLamp, p.lamp_x, p.lamp_y, p.lamp_bottom,
                              p.lamp_radius, p.lamp_height));

  // The safety margin (Params::collision_margin) pads the obstacles the task keeps away from; the
  // table and the bucket, which the spoon works next to and inside, stay exact.
  for (SceneObject& o : objects_) {
    if (o.kind != ObjectKind::kRoll && o.kind != ObjectKind::kLamp && o.kind != ObjectKind::kBody)
      continue;
    const double m = p.collision_margin;
    switch (o.shape) {
      case SceneObject::Shape::kBox:
        o.size += Eigen::Vector3d::Constant(2 * m);
        break;
      case SceneObject::Shape::kCylinder:
        o.size += Eigen::Vector3d(m, m, 2 * m);
        break;
      case SceneObject::Shape::kSphere:
        o.size += Eigen::Vector3d::Constant(m);
        break;
    }
  }

  manager_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    auto obj = std::make_unique<fcl::CollisionObjectd>(geometryOf(objects_[i]), objects_[i].pose);
    obj->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    obj->computeAABB();
    manager_->registerObject(obj.get());
    fcl_objects_.push_back(std::move(obj));
  }
  manager_->setup();

  for (int i = 0; i < kCapsules; ++i)
    for (const ObjectKind k : {ObjectKind::kBody, ObjectKind::kTable, ObjectKind::kBucket,
                               ObjectKind::kRoll, ObjectKind::kLamp, ObjectKind::kBowl})
      if (testsAgainst(i, k)) masks_[i] |= bit(k);
}

Scene::~Scene() = default;

Joints Scene::toJoints(const core::Vec& q) {
  if (q.size() != kJoints) throw core::InputError("baxter: a configuration needs 7 joint angles");
  return Joints(q);
}

core::Vec Scene::taskPoint(const core::Vec& q) const { return arm_.tipPosition(toJoints(q)); }

void Scene::taskPointTo(const core::Vec& q, double* out) const {
  Eigen::Map<Eigen::Vector3d> p(out);
  p = arm_.tipPosition(toJoints(q));
}

long long Scene::checks() const {
  std::lock_guard<std::mutex> lock(pool_mutex_);
  return checks_;
}

std::optional<Contact> Scene::query(const Joints& q, const Eigen::Vector2d* bowl_xy) const {
  const ArmFrames frames = arm_.forward(q);
  const auto poses = arm_.capsulePoses(frames);
  if (!bowl_xy && params_.self_collision) {
    const auto caps = arm_.capsules(frames);
    for (const auto& [i, j] : kSelfCollisionPairs) {
      const double r = caps[i].radius + caps[j].radius;
      if (geometry::segmentSegmentDistance2(caps[i].a, caps[i].b, caps[j].a, caps[j].b) < r * r)
        return Contact{arm_.capsuleSpecs()[i].name, arm_.capsuleSpecs()[j].name};
    }
  }
  Lease lease(*this);
  Probe& probe = lease.probe();
  if (bowl_xy) {
    // One cylinder, checked directly (no broad phase needed).
    const SceneObject bowl = bowlObject(*bowl_xy);
    const fcl::CollisionObjectd obj(geometryOf(bowl), bowl.pose);
    for (int i = 0; i < kCapsules - 1; ++i) {  // the spoon (last capsule) is exempt
      fcl::CollisionObjectd& link = *probe.links[i];
      link.setTransform(poses[i]);
      link.computeAABB();
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(&link, &obj, request, result) > 0)
        return Contact{arm_.capsuleSpecs()[i].name, "bowl"};
    }
    return std::nullopt;
  }
  // Distal links first: they are the ones that usually touch the world.
  for (int i = kCapsules - 1; i >= 0; --i) {
    fcl::CollisionObjectd& link = *probe.links[i];
    link.setTransform(poses[i]);
    link.computeAABB();
    QueryData data{&objects_, masks_[i], -1};
    manager_->collide(&link, &data, collideCallback);
    if (data.hit >= 0) return Contact{arm_.capsuleSpecs()[i].name, objects_[data.hit].name};
  }
  return std::nullopt;
}

std::optional<Contact> Scene::firstContact(const Joints& q) const { return query(q, nullptr); }

std::optional<Contact> Scene::bowlContact(const Joints& q, const Eigen::Vector2d& bowl_xy) const {
  return query(q, &bowl_xy);
}

SceneObject Scene::bowlObject(const Eigen::Vector2d& xy) const {
  return cylinder("bowl", ObjectKind::kBowl, xy.x(), xy.y(), params_.table_top, params_.bowl_radius,
                  params_.bowl_height);
}

bool Scene::isStateValid(const core::Vec& q) const {
  if (q.size() != kJoints) return false;
  const Joints j(q);
  if (!Arm::withinLimits(j)) return false;
  return !firstContact(j).has_value();
}

bool Scene::isMotionValid(const core::Vec& a, const core::Vec& b) const {
  if (!isStateValid(b) || !isStateValid(a)) return false;
  return isMotionValidBetweenValid(a, b);
}

bool Scene::isMotionValidBetweenValid(const core::Vec& a, const core::Vec& b) const {
  // The joint-limit box is convex: a segment between configurations inside it stays inside.
  return interiorSamplesFree(a, b, params_.motion_resolution,
                             [&](const Joints& q) { return firstContact(q).has_value(); });
}

void armSweptCover(const Arm& arm, const core::Vec& a, const core::Vec& b, double resolution,
                   double pad, std::vector<double>& boxes) {
  forMotionSamples(Scene::toJoints(a), Scene::toJoints(b), resolution, [&](const Joints& q) {
    for (const Capsule& c : arm.capsulesAt(q)) {
      const double r = c.radius + pad;
      const Eigen::Vector3d lo = c.a.cwiseMin(c.b).array() - r, hi = c.a.cwiseMax(c.b).array() + r;
      boxes.insert(boxes.end(), {lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()});
    }
  });
}

void armSweptBox(const Arm& arm, const core::Vec& a, const core::Vec& b, double resolution,
                 double pad, double* lo, double* hi) {
  std::vector<double> boxes;
  armSweptCover(arm, a, b, resolution, pad, boxes);
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::numeric_limits<double>::infinity();
    hi[i] = -std::numeric_limits<double>::infinity();
  }
  for (std::size_t k = 0; k < boxes.size(); k += 6)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], boxes[k + i]);
      hi[i] = std::max(hi[i], boxes[k + 3 + i]);
    }
}

bool Scene::motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                              double r) const {
  const Joints ja = toJoints(a), jb = toJoints(b);
  if (c.size() != 3) throw core::InputError("baxter: a moving obstacle needs 3 coordinates");
  const fcl::CollisionObjectd ball(std::make_shared<fcl::Sphered>(r), at(c[0], c[1], c[2]));
  Lease lease(*this);
  Probe& probe = lease.probe();
  const auto touches = [&](const Joints& q) {
    const auto poses = arm_.capsulePoses(arm_.forward(q));
    for (int i = kCapsules - 1; i >= 0; --i) {
      fcl::CollisionObjectd& link = *probe.links[i];
      link.setTransform(poses[i]);
      link.computeAABB();
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(&link, &ball, request, result) > 0) return true;
    }
    return false;
  };
  return !touches(ja) && !touches(jb) &&
         interiorSamplesFree(a, b, params_.motion_resolution, touches);
}

// The FCL capsules are the capsulesAt ones up to rounding: a micrometre of padding covers it.
bool Scene::sweptCover(const core::Vec& a, const core::Vec& b, std::vector<double>& boxes) const {
  armSweptCover(arm_, a, b, params_.motion_resolution, 1e-6, boxes);
  return true;
}

bool Scene::sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const {
  armSweptBox(arm_, a, b, params_.motion_resolution, 1e-6, lo, hi);
  return true;
}

double Scene::travelTime(const core::Vec& a, const core::Vec& b) const {
  return (b - a).cwiseAbs().maxCoeff() / params_.joint_speed;
}

}  // namespace strm::environments::baxter
