#include "environments/baxter/capsule_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "environments/baxter/capsule_geometry.hpp"

namespace strm::environments::baxter {

namespace {

using geometry::V3;

// Axis-aligned bounds in base of an object with the given pose and shape.
void boundsOf(const SceneObject& o, V3& lo, V3& hi) {
  V3 extent = V3::Zero();
  const Eigen::Matrix3d abs_r = o.pose.linear().cwiseAbs();
  switch (o.shape) {
    case SceneObject::Shape::kBox:
      extent = abs_r * (0.5 * o.size);
      break;
    case SceneObject::Shape::kCylinder: {
      // A disc of radius R normal to axis z reaches R sqrt(1 - z_i^2) along base axis i.
      const V3 z = o.pose.linear().col(2);
      for (int i = 0; i < 3; ++i)
        extent[i] = o.size.x() * std::sqrt(std::max(0.0, 1.0 - z[i] * z[i])) +
                    0.5 * o.size.z() * std::abs(z[i]);
      break;
    }
    case SceneObject::Shape::kSphere:
      extent = V3::Constant(o.size.x());
      break;
  }
  lo = o.pose.translation() - extent;
  hi = o.pose.translation() + extent;
}

bool overlaps(const V3& lo1, const V3& hi1, const V3& lo2, const V3& hi2) {
  return lo1.x() <= hi2.x() && lo2.x() <= hi1.x() && lo1.y() <= hi2.y() && lo2.y() <= hi1.y() &&
         lo1.z() <= hi2.z() && lo2.z() <= hi1.z();
}

}  // namespace

CapsuleScene::CapsuleScene(const Scene& scene)
    : params_(scene.params()),
      arm_(scene.arm()),
      lower_(scene.lowerBounds()),
      upper_(scene.upperBounds()) {
  // (2 x the largest midpoint distance at which a self-collision pair can touch)^2.
  for (std::size_t k = 0; k < kSelfCollisionPairs.size(); ++k) {
    const CapsuleSpec& a = arm_.capsuleSpecs()[kSelfCollisionPairs[k].first];
    const CapsuleSpec& b = arm_.capsuleSpecs()[kSelfCollisionPairs[k].second];
    const double reach = 0.5 * (a.length + b.length) + a.radius + b.radius;
    self_reach2_[k] = 4.0 * reach * reach * (1.0 + 1e-9);
  }
  // Group the objects by kind so that a capsule far from, say, the bucket skips its 16 panels
  // with one bounds test.
  for (const ObjectKind kind : {ObjectKind::kTable, ObjectKind::kBucket, ObjectKind::kRoll,
                                ObjectKind::kLamp, ObjectKind::kBody}) {
    Group g;
    g.kind = kind;
    g.begin = static_cast<int>(prims_.size());
    g.lo = V3::Constant(std::numeric_limits<double>::infinity());
    g.hi = -g.lo;
    for (const SceneObject& o : scene.objects()) {
      if (o.kind != kind) continue;
      Primitive p;
      p.shape = o.shape;
      p.to_local = o.pose.linear().transpose();
      p.centre = o.pose.translation();
      switch (o.shape) {
        case SceneObject::Shape::kBox:
          p.half = 0.5 * o.size;
          break;
        case SceneObject::Shape::kCylinder:
          p.half = V3(o.size.x(), o.size.y(), 0.5 * o.size.z());
          break;
        case SceneObject::Shape::kSphere:
          p.half = o.size;
          break;
      }
      boundsOf(o, p.lo, p.hi);
      g.lo = g.lo.cwiseMin(p.lo);
      g.hi = g.hi.cwiseMax(p.hi);
      prims_.push_back(p);
    }
    g.end = static_cast<int>(prims_.size());
    if (g.end == g.begin) continue;
    for (int i = 0; i < kCapsules; ++i)
      if (testsAgainst(i, kind)) groups_of_[i].push_back(static_cast<int>(groups_.size()));
    groups_.push_back(g);
  }
}

core::Vec CapsuleScene::taskPoint(const core::Vec& q) const {
  return arm_.tipPosition(Scene::toJoints(q));
}

void CapsuleScene::taskPointTo(const core::Vec& q, double* out) const {
  Eigen::Map<Eigen::Vector3d> p(out);
  p = arm_.tipPosition(Scene::toJoints(q));
}

bool CapsuleScene::capsulesTouch(const std::array<Capsule, kCapsules>& caps) const {
  if (params_.self_collision) {
    for (std::size_t k = 0; k < kSelfCollisionPairs.size(); ++k) {
      const auto [i, j] = kSelfCollisionPairs[k];
      // Bounding spheres about the segments' midpoints first: most pairs are far apart.
      if ((caps[i].a + caps[i].b - caps[j].a - caps[j].b).squaredNorm() > self_reach2_[k]) continue;
      const double r = caps[i].radius + caps[j].radius;
      if (geometry::segmentSegmentDistance2(caps[i].a, caps[i].b, caps[j].a, caps[j].b) < r * r)
        return true;
    }
  }
  // Distal links first: they are the ones that usually touch the world.
  for (int c = kCapsules - 1; c >= 0; --c) {
    const V3& a = caps[c].a;
    const V3& b = caps[c].b;
    const double r = caps[c].radius;
    const V3 lo = a.cwiseMin(b).array() - r, hi = a.cwiseMax(b).array() + r;
    for (const int gi : groups_of_[c]) {
      const Group& g = groups_[gi];
      if (!overlaps(lo, hi, g.lo, g.hi)) continue;
      for (int k = g.begin; k < g.end; ++k) {
        const Primitive& p = prims_[k];
        if (!overlaps(lo, hi, p.lo, p.hi)) continue;
        switch (p.shape) {
          case SceneObject::Shape::kBox: {
            const V3 la = p.to_local * (a - p.centre), lb = p.to_local * (b - p.centre);
            if (geometry::segmentBoxDistance2(la, lb, p.half) < r * r) return true;
            break;
          }
          case SceneObject::Shape::kCylinder: {
            const V3 la = p.to_local * (a - p.centre), lb = p.to_local * (b - p.centre);
            if (geometry::segmentCylinderDistance(la, lb, p.half.x(), p.half.z(), r).lower < r)
              return true;
            break;
          }
          case SceneObject::Shape::kSphere: {
            const double reach = p.half.x() + r;
            if (geometry::pointSegmentDistance2(p.centre, a, b) < reach * reach) return true;
            break;
          }
        }
      }
    }
  }
  return false;
}

bool CapsuleScene::inContact(const Joints& q) const { return capsulesTouch(arm_.capsulesAt(q)); }

double CapsuleScene::clearance(const Joints& q) const {
  const auto caps = arm_.capsulesAt(q);
  double least = std::numeric_limits<double>::infinity();
  if (params_.self_collision)
    for (const auto& [i, j] : kSelfCollisionPairs)
      least = std::min(least, std::sqrt(geometry::segmentSegmentDistance2(caps[i].a, caps[i].b,
                                                                          caps[j].a, caps[j].b)) -
                                  caps[i].radius - caps[j].radius);
  for (int c = 0; c < kCapsules; ++c) {
    const V3& a = caps[c].a;
    const V3& b = caps[c].b;
    for (const int gi : groups_of_[c]) {
      for (int k = groups_[gi].begin; k < groups_[gi].end; ++k) {
        const Primitive& p = prims_[k];
        const V3 la = p.to_local * (a - p.centre), lb = p.to_local * (b - p.centre);
        double d = 0.0;
        switch (p.shape) {
          case SceneObject::Shape::kBox:
            d = std::sqrt(geometry::segmentBoxDistance2(la, lb, p.half));
            break;
          case SceneObject::Shape::kCylinder:
            d = geometry::segmentCylinderDistance(la, lb, p.half.x(), p.half.z(), -1.0, 1e-12)
                    .upper;
            break;
          case SceneObject::Shape::kSphere:
            d = std::sqrt(geometry::pointSegmentDistance2(p.centre, a, b)) - p.half.x();
            break;
        }
        least = std::min(least, d - caps[c].radius);
      }
    }
  }
  return least;
}

bool CapsuleScene::isStateValid(const core::Vec& q) const {
  if (q.size() != kJoints) return false;
  const Joints j(q);
  return Arm::withinLimits(j) && !inContact(j);
}

bool CapsuleScene::isMotionValid(const core::Vec& a, const core::Vec& b) const {
  if (!isStateValid(b) || !isStateValid(a)) return false;
  return isMotionValidBetweenValid(a, b);
}

bool CapsuleScene::isMotionValidBetweenValid(const core::Vec& a, const core::Vec& b) const {
  // The joint-limit box is convex: a segment between configurations inside it stays inside.
  return interiorSamplesFree(a, b, params_.motion_resolution,
                             [&](const Joints& q) { return inContact(q); });
}

bool CapsuleScene::motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                                     double r) const {
  const Joints ja = Scene::toJoints(a), jb = Scene::toJoints(b);
  if (c.size() != 3) throw core::InputError("baxter: a moving obstacle needs 3 coordinates");
  const V3 centre(c);
  const auto touches = [&](const Joints& q) {
    for (const Capsule& cap : arm_.capsulesAt(q)) {
      const double reach = cap.radius + r;
      if (geometry::pointSegmentDistance2(centre, cap.a, cap.b) <= reach * reach) return true;
    }
    return false;
  };
  return !touches(ja) && !touches(jb) &&
         interiorSamplesFree(a, b, params_.motion_resolution, touches);
}

bool CapsuleScene::sweptCover(const core::Vec& a, const core::Vec& b,
                              std::vector<double>& boxes) const {
  armSweptCover(arm_, a, b, params_.motion_resolution, 1e-6, boxes);
  return true;
}

bool CapsuleScene::sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const {
  armSweptBox(arm_, a, b, params_.motion_resolution, 1e-6, lo, hi);
  return true;
}

double CapsuleScene::travelTime(const core::Vec& a, const core::Vec& b) const {
  return (b - a).cwiseAbs().maxCoeff() / params_.joint_speed;
}

}  // namespace strm::environments::baxter
