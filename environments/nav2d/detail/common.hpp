#pragma once
// Small helpers shared by the nav2d sources (internal).
#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/types.hpp"

namespace strm::environments::nav2d::detail {

inline constexpr double kPi = std::numbers::pi;

/// Throws std::invalid_argument unless q has 2 coordinates; `what` names it in the message.
inline void requireSize2(const core::Vec& q, const char* what) {
  if (q.size() != 2)
    throw std::invalid_argument(std::string("nav2d: ") + what + " must have 2 coordinates, got " +
                                std::to_string(q.size()));
}

/// A point robot's motion a -> b keeps clear of the closed disc (c, r): the segment's distance
/// from c exceeds r.
inline bool segmentClearOfDisc(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                               double r) {
  requireSize2(a, "a motion's start");
  requireSize2(b, "a motion's end");
  const core::Vec ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).squaredNorm() > r * r;
}

/// The bounding box of the segment a -> b (what a point robot sweeps).
inline bool segmentBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) {
  for (int i = 0; i < 2; ++i) {
    lo[i] = std::min(a[i], b[i]);
    hi[i] = std::max(a[i], b[i]);
  }
  return true;
}

}  // namespace strm::environments::nav2d::detail
