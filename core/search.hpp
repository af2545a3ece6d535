#pragma once
// Exact shortest-path search over product views (paper §IV-C; docs/design.md §5): the result type,
// the reusable workspace and the search-policy concept. The policies (variants/search/) are built
// of one shared search step (core/detail/search_step.hpp).
#include <concepts>
#include <cstdint>
#include <limits>
#include <memory>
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

namespace detail {
/// One object per type, whose address names the type (SearchWorkspace::kept).
template <class T>
inline constexpr char kTypeTag = 0;
}  // namespace detail

/// Labels and heaps reused across searches (one per planner; not shared by concurrent searches).
struct SearchWorkspace {
  detail::Frontier forward, backward;
  detail::Worker worker;  ///< the second thread of `bidijkstra-par`

  /// What a policy keeps between searches, of the policy's own type T (`incremental`'s labels,
  /// variants/search/detail/incremental_state.hpp): value-initialised on first use; asking for
  /// another type replaces it.
  template <class T>
  T& kept() {
    if (kept_type_ != &detail::kTypeTag<T>) {
      kept_ = std::unique_ptr<void, void (*)(void*)>(new T(),
                                                     [](void* p) { delete static_cast<T*>(p); });
      kept_type_ = &detail::kTypeTag<T>;
    }
    return *static_cast<T*>(kept_.get());
  }

 private:
  std::unique_ptr<void, void (*)(void*)> kept_{nullptr, [](void*) {}};
  const void* kept_type_ = nullptr;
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
