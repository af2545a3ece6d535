#pragma once
// `bidijkstra`: bidirectional Dijkstra on one thread, strictly alternating forward and backward
// settles; stops when top_f + top_b >= mu (the best meeting cost), which is exact.
#include <string_view>

#include "core/detail/search_step.hpp"
#include "core/search.hpp"

namespace strm::variants {

struct BiDijkstra {
  static constexpr std::string_view kName = "bidijkstra";
  static constexpr std::string_view kDoc = "bidirectional Dijkstra on one thread";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return core::detail::runBidirectional(view, query, workspace, core::detail::ZeroPotential{});
  }
};
static_assert(core::SearchPolicy<BiDijkstra>);

}  // namespace strm::variants
