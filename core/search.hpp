#pragma once
// Exact shortest-path search over product views (paper §IV-C; DESIGN §5): the result type, the
// reusable workspace and the search-policy concept. Policies (variants/search/) share one engine
// (core/detail/search_step.hpp).
#include <concepts>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "core/detail/search_state.hpp"
#include "core/product_view.hpp"

namespace strm::core {

/// What one search did and found.
struct SearchResult {
  bool found = false;  ///< a start-to-goal path exists in the view
  double cost = std::numeric_limits<double>::infinity();  ///< its (minimum) cost; inf if none
  std::vector<PathPoint> path;  ///< product vertices (v, s) from start to goal; empty if none
  std::uint64_t settled = 0;    ///< product vertices settled (both directions)
  std::uint64_t relaxed = 0;    ///< arcs scanned from settled vertices (both directions)
  std::uint64_t cost_evaluations = 0;  ///< cost-cache misses (edge integrals and vertex costs)
  std::int64_t nanoseconds = 0;        ///< wall time of the search call
  /// `incremental` only: its kept labels did not cover the start yet (after a reset), so a
  /// from-scratch bidirectional search gave this answer.
  bool from_scratch = false;
};

/// Labels and heaps reused across searches (one per planner; not shared by concurrent searches).
struct SearchWorkspace {
  detail::Frontier forward, backward;
  detail::IncrementalState incremental;  ///< kept between searches by `incremental`
  detail::Worker worker;                 ///< the second thread of `bidijkstra-par`
};

/// A search policy: `search(view, query, workspace)` returns the exact minimum-cost path of the
/// view from `query` or found = false, for any ProductView. `kName` is its registry name.
template <class P>
concept SearchPolicy = requires(const P& policy, const detail::ProductViewArchetype& view,
                                const SearchQuery& query, SearchWorkspace& workspace) {
  { P::kName } -> std::convertible_to<std::string_view>;
  { policy.search(view, query, workspace) } -> std::same_as<SearchResult>;
};

}  // namespace strm::core
