// nav2d's analytic collision backend: closed-form point and segment tests against the discs.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "environments/nav2d/detail/common.hpp"
#include "environments/nav2d/nav2d.hpp"

namespace strm::environments::nav2d {

namespace {

using detail::requireSize2;

// Squared distance from c to the segment a + t (b - a), t in [0, 1].
double segmentDistance2(const Vec2& c, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((c - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - c).squaredNorm();
}

}  // namespace

AnalyticWorld::AnalyticWorld(const World& world)
    : params_(world.params()),
      obstacles_(world.obstacles()),
      lower_(world.lowerBounds()),
      upper_(world.upperBounds()) {}

bool AnalyticWorld::inBounds(const core::Vec& q) const {
  requireSize2(q, "configuration");
  return q.allFinite() && q[0] >= 0.0 && q[0] <= params_.width && q[1] >= 0.0 &&
         q[1] <= params_.width;
}

bool AnalyticWorld::isStateValid(const core::Vec& q) const {
  if (!inBounds(q)) return false;
  for (const Circle& c : obstacles_) {
    const double r = c.radius + kMargin;
    if ((Vec2(q[0], q[1]) - c.centre).squaredNorm() <= r * r) return false;
  }
  return true;
}

bool AnalyticWorld::isMotionValid(const core::Vec& a, const core::Vec& b) const {
  // The square is convex: both ends inside keep the whole segment inside.
  if (!inBounds(a) || !inBounds(b)) return false;
  const Vec2 pa(a[0], a[1]), pb(b[0], b[1]);
  for (const Circle& c : obstacles_) {
    const double r = c.radius + kMargin;
    if (segmentDistance2(c.centre, pa, pb) <= r * r) return false;
  }
  return true;
}

double AnalyticWorld::travelTime(const core::Vec& a, const core::Vec& b) const {
  return distance(a, b) / params_.max_speed;
}

double AnalyticWorld::clearance(const core::Vec& q) const {
  requireSize2(q, "configuration");
  double least = std::min({q[0], q[1], params_.width - q[0], params_.width - q[1]});
  for (const Circle& c : obstacles_)
    least = std::min(least, (Vec2(q[0], q[1]) - c.centre).norm() - c.radius);
  return least;
}

double AnalyticWorld::segmentClearance(const core::Vec& a, const core::Vec& b) const {
  requireSize2(a, "configuration");
  requireSize2(b, "configuration");
  double least = std::numeric_limits<double>::infinity();
  for (const Circle& c : obstacles_)
    least =
        std::min(least, std::sqrt(segmentDistance2(c.centre, Vec2(a[0], a[1]), Vec2(b[0], b[1]))) -
                            c.radius);
  return least;
}

bool AnalyticWorld::motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                                      double r) const {
  return detail::segmentClearOfDisc(a, b, c, r);
}

bool AnalyticWorld::sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const {
  return detail::segmentBox(a, b, lo, hi);
}

}  // namespace strm::environments::nav2d
