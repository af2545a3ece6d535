#include "environments/baxter/task.hpp"

#include <cmath>

namespace strm::environments::baxter {

double spoonTilt(const Eigen::Isometry3d& tip) {
  return angleBetween(tip.linear().col(2), -Eigen::Vector3d::UnitZ());
}

Eigen::Matrix3d toolRotation(double tilt, double lean_yaw) {
  const Eigen::Vector3d d(std::cos(lean_yaw), std::sin(lean_yaw), 0.0);
  const Eigen::Vector3d z = std::sin(tilt) * d - std::cos(tilt) * Eigen::Vector3d::UnitZ();
  // x: horizontal, perpendicular to the lean plane; y completes a right-handed frame.
  const Eigen::Vector3d x = Eigen::Vector3d(-d.y(), d.x(), 0.0);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

Joints taskSeed() { return (Joints() << -0.5, 0.0, -1.6, 1.45, 1.6, 1.6, 0.0).finished(); }

Joints readyConfiguration(const Params& p, const Arm& arm) {
  const Eigen::Vector3d tip(p.bucket_x - 0.05, p.bucket_y + 0.05,
                            p.table_top + p.bucket_height + 0.12);
  const IkResult r = arm.solve(IkTarget{tip, toolRotation(0.0, 0.0), true}, taskSeed());
  if (!r.converged)
    throw core::InputError("baxter: the ready pose above the bucket is out of reach");
  return r.q;
}

Eigen::Vector3d bowlLandmark(const Params& p, const Eigen::Vector2d& xy) {
  return {xy.x(), xy.y(), p.table_top + p.bowl_height};
}

bool tipInsideBucket(const Params& p, const Eigen::Vector3d& tip) {
  const double r = std::hypot(tip.x() - p.bucket_x, tip.y() - p.bucket_y);
  const double rim = p.table_top + p.bucket_height;
  return r <= p.bucket_radius - p.bucket_wall - p.spoon_radius && tip.z() <= rim - p.scoop_depth &&
         tip.z() >= p.table_top;
}

double horizontalDistance(const Eigen::Vector3d& tip, const Eigen::Vector2d& xy) {
  return std::hypot(tip.x() - xy.x(), tip.y() - xy.y());
}

Eigen::Vector2d sampleRegion(const Params& p, core::Rng& rng) {
  std::uniform_real_distribution<double> ux(p.bowl_x_min, p.bowl_x_max);
  std::uniform_real_distribution<double> uy(p.bowl_y_min, p.bowl_y_max);
  const double x = ux(rng);
  return {x, uy(rng)};
}

}  // namespace strm::environments::baxter
