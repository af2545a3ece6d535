#include "environments/plane/plane.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strm::environments::plane {

PlaneWorld::PlaneWorld(std::vector<Disc> obstacles, double speed)
    : obstacles_(std::move(obstacles)),
      speed_(speed),
      lo_(core::Vec::Zero(2)),
      hi_(core::Vec::Ones(2)) {}

bool PlaneWorld::isStateValid(const core::Vec& q) const {
  if (q.size() != 2 || !(q.array() >= 0.0).all() || !(q.array() <= 1.0).all()) return false;
  for (const Disc& d : obstacles_)
    if (std::hypot(q[0] - d.x, q[1] - d.y) <= d.r) return false;
  return true;
}

bool PlaneWorld::motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                                   double r) const {
  const core::Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).squaredNorm() > r * r;
}

bool PlaneWorld::sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const {
  for (int i = 0; i < 2; ++i) {
    lo[i] = std::min(a[i], b[i]);
    hi[i] = std::max(a[i], b[i]);
  }
  return true;
}

bool PlaneWorld::isMotionValid(const core::Vec& a, const core::Vec& b) const {
  if (!isStateValid(a) || !isStateValid(b)) return false;  // the square is convex
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  for (const Disc& d : obstacles_) {
    double t = len2 > 0.0 ? ((d.x - a[0]) * dx + (d.y - a[1]) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    if (std::hypot(a[0] + t * dx - d.x, a[1] + t * dy - d.y) <= d.r) return false;
  }
  return true;
}

std::vector<Disc> randomDiscs(core::Rng& rng, int count, double r_min, double r_max) {
  std::uniform_real_distribution<double> u(0.0, 1.0), r(r_min, r_max);
  std::vector<Disc> out;
  for (int i = 0; i < count; ++i) {
    const double x = u(rng), y = u(rng);
    out.push_back({x, y, r(rng)});
  }
  return out;
}

core::TaskModel syntheticTaskModel(int states, core::Rng& rng) {
  core::FeatureSpec f;
  f.config_dim = 2;
  f.point_dim = 2;
  f.use_config = true;
  f.landmarks = {0};
  std::uniform_real_distribution<double> sd(0.03, 0.12), angle(0.0, std::numbers::pi),
      stay(0.5, 0.95);
  const double radius = 0.3;
  std::vector<core::Vec> means;
  std::vector<core::Mat> covs;
  std::vector<double> stays, weights;
  const double length = 2.0 * std::numbers::pi * radius;
  for (int s = 0; s < states; ++s) {
    const double th =
        -0.5 * std::numbers::pi + 2.0 * std::numbers::pi * s / std::max(1, states - 1);
    core::Vec q(2);
    q << 0.5 + radius * std::cos(th), 0.5 + radius * std::sin(th);
    core::Vec mu(4);
    mu << q, q - core::Vec::Constant(2, 0.5);
    means.push_back(mu);
    // Sigma = L L^T, L lower triangular with a dominant diagonal: always SPD, correlated.
    core::Mat L = core::Mat::Zero(4, 4);
    for (int i = 0; i < 4; ++i) {
      L(i, i) = sd(rng);
      for (int j = 0; j < i; ++j) L(i, j) = 0.25 * (angle(rng) / std::numbers::pi - 0.5) * L(i, i);
    }
    const core::Mat cov = L * L.transpose();
    covs.push_back(cov);
    stays.push_back(stay(rng));
    weights.push_back(states / length);
  }
  return core::TaskModel(f, means, covs, stays, weights);
}

}  // namespace strm::environments::plane
