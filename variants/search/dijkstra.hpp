#pragma once
// `dijkstra`: unidirectional Dijkstra from (q_start, 0) until a goal is settled — the paper's
// "No Bidirectional Search" row (Fig. 9). Exact for non-negative costs.
#include <string_view>

#include "core/detail/search_step.hpp"
#include "core/search.hpp"

namespace strm::variants {

struct Dijkstra {
  static constexpr std::string_view kName = "dijkstra";
  static constexpr std::string_view kDoc =
      "unidirectional Dijkstra (Fig. 9 \"No Bidirectional Search\")";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return core::detail::runUnidirectional(view, query, workspace);
  }
};
static_assert(core::SearchPolicy<Dijkstra>);

}  // namespace strm::variants
