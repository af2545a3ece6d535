#pragma once
// `incremental` (ours, beyond the paper; DESIGN §14): goal-rooted backward Dijkstra labels kept in
// the workspace between replanning cycles and repaired as the roadmap grows, reset when the
// landmarks move or the goal changes; a moved robot start is an overlay plus a path read-out.
// Exact: variants/search/detail/incremental_engine.hpp.
#include <string_view>

#include "variants/search/detail/incremental_engine.hpp"
#include "core/search.hpp"

namespace strm::variants {

struct Incremental {
  static constexpr std::string_view kName = "incremental";
  static constexpr std::string_view kDoc =
      "goal-rooted labels kept and repaired between cycles (ours)";
  /// Its labels survive only for one goal: the planner keeps the previous cycle's goal vertex
  /// within PlannerSettings::goal_hysteresis (variants/composed_planner.hpp).
  static constexpr bool kKeepsGoal = true;
  template <core::detail::GraphBackedView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return core::detail::runIncremental(view, query, workspace);
  }
};

}  // namespace strm::variants
