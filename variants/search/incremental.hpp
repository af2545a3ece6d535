#pragma once
// `incremental` (ours, beyond the paper; docs/design.md §14): goal-rooted backward Dijkstra labels
// kept in the workspace between replanning cycles and repaired as the roadmap grows, reset when
// the landmarks move or the goal changes; a moved robot start is an overlay plus a path read-out.
// The algorithm and why it is exact: detail/incremental_engine.hpp; what it keeps and its
// settings: detail/incremental_state.hpp.
#include <string_view>

#include "core/search.hpp"
#include "variants/search/detail/incremental_engine.hpp"
#include "variants/search/detail/incremental_state.hpp"

namespace strm::variants {

struct Incremental {
  static constexpr std::string_view kName = "incremental";
  static constexpr std::string_view kDoc =
      "goal-rooted labels kept and repaired between cycles (ours)";
  /// Its labels survive only for one goal: the planner keeps the previous cycle's goal vertex
  /// within PlannerSettings::goal_hysteresis (variants/composed_planner.hpp).
  static constexpr bool kKeepsGoal = true;
  /// The planner's settings for the rebuild (PlannerSettings::incremental), kept in `workspace`
  /// for every later search.
  template <class Settings>
  static void configure(core::SearchWorkspace& workspace, const Settings& settings) {
    static_cast<IncrementalSettings&>(workspace.kept<engine::IncrementalState>()) =
        settings.incremental;
  }
  template <engine::GraphBackedView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return engine::runIncremental(view, query, workspace);
  }
};

}  // namespace strm::variants
