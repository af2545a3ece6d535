#pragma once
// The sampling axis of the planner (paper §IV-C "Expansion", docs/design.md §6).
#include <concepts>
#include <string_view>

#include "core/types.hpp"

namespace strm::core {

/// A sampling policy proposes configurations for roadmap expansion; the planner validates them
/// (rejection sampling) and inserts the valid ones.
///   update(a)  — new sensed landmarks (the biased policy re-optimises its guiding path);
///   draw(rng)  — one candidate, not yet validated (it may even lie outside the bounds).
template <class S>
concept Sampler = requires(S s, const Landmarks& a, Rng& rng) {
  {s.update(a)};
  { s.draw(rng) } -> std::same_as<Vec>;
  { S::kName } -> std::convertible_to<std::string_view>;
};

}  // namespace strm::core
