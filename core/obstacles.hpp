#pragma once
// Obstacles that move (docs/design.md §18): balls in the space of the task point p(q) (nav2d's
// discs, a hand over Baxter's table), as the scenario knows them (the truth) and as the sensor
// reports them to the planner (core::Forecast::obstacles).
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/types.hpp"

namespace strm::core {

/// Balls in the task point's space: column j of `centres` (k x M) with radius radii[j].
struct Balls {
  Mat centres;
  std::vector<double> radii;
  int count() const { return static_cast<int>(radii.size()); }
  bool empty() const { return radii.empty(); }
  Vec centre(int j) const { return centres.col(j); }
};

/// Least distance (m) between a point moving straight from pa to pb and a ball centre moving
/// straight from ca to cb over the same interval (their relative motion is a segment), minus r:
/// negative when the point enters the ball. Any dimension; sizes must agree.
inline double sweptClearance(const Vec& pa, const Vec& pb, const Vec& ca, const Vec& cb, double r) {
  const Vec a = pa - ca;
  const Vec d = (pb - cb) - a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp(-a.dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + u * d).norm() - r;
}

/// Whether two axis-aligned boxes [alo, ahi] and [blo, bhi] (same size) overlap (closed).
inline bool boxesOverlap(const double* alo, const double* ahi, const double* blo, const double* bhi,
                         int k) {
  for (int i = 0; i < k; ++i)
    if (ahi[i] < blo[i] || bhi[i] < alo[i]) return false;
  return true;
}

}  // namespace strm::core
