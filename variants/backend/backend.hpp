#pragma once
// The backend axis: which collision checker the planner validates with — the scenario's reference
// library (FCL for Baxter, Box2D for nav2d) or its closed-form kernel (docs/design.md §14).
#include <string_view>

#include "core/scenario.hpp"

namespace strm::variants {

struct ReferenceBackend {
  static constexpr std::string_view kName = "reference";
  static constexpr std::string_view kDoc = "the scenario's reference checker (FCL, Box2D)";
  static constexpr core::CollisionBackend kBackend = core::CollisionBackend::kReference;
};

struct AnalyticBackend {
  static constexpr std::string_view kName = "analytic";
  static constexpr std::string_view kDoc = "the scenario's closed-form kernel (ours)";
  static constexpr core::CollisionBackend kBackend = core::CollisionBackend::kAnalytic;
};

}  // namespace strm::variants
