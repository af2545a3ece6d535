#pragma once
// Small helpers shared by the nav2d sources (internal).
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

}  // namespace strm::environments::nav2d::detail
