#pragma once
// `bidijkstra-par`: the paper's search (§IV-C) — bidirectional Dijkstra with the forward search on
// the calling thread and the backward search on a second thread, sharing the lazy cost cache.
// Stopping rule and memory ordering: core/detail/search_step.hpp (runBidirectionalParallel).
#include <string_view>

#include "core/detail/search_step.hpp"
#include "core/search.hpp"

namespace strm::variants {

struct BiDijkstraParallel {
  static constexpr std::string_view kName = "bidijkstra-par";
  static constexpr int kThreads = 2;  ///< cores a trial of this policy uses (the sweep's --jobs)
  static constexpr std::string_view kDoc =
      "bidirectional Dijkstra, the backward half on a second thread (the paper's)";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return core::detail::runBidirectionalParallel(view, query, workspace);
  }
};
static_assert(core::SearchPolicy<BiDijkstraParallel>);

}  // namespace strm::variants
