#pragma once
// `dijkstra`: unidirectional Dijkstra from (q_start, 0) until a goal is settled — the paper's
// "No Bidirectional Search" row (Fig. 9). Exact for non-negative costs.
#include <chrono>
#include <string_view>

#include "core/search.hpp"
#include "variants/search/detail/engine.hpp"

namespace strm::variants {

namespace engine {

/// Dijkstra from the start until no vertex left to settle can reach a goal cheaper than the best
/// goal settled (in key order, the first goal settled; in bucket mode, the cheapest of its
/// bucket's). Goals are not scanned.
template <ProductView V>
SearchResult runUnidirectional(const V& view, const SearchQuery& q, SearchWorkspace& ws) {
  const auto t0 = std::chrono::steady_clock::now();
  checkQuery(view, q);
  Frontier& f = ws.forward;
  f.prepare(view.productSize(), frontierWidth<ZeroPotential>(view));
  ws.backward.prepare(0);
  const ProductVertex s = view.startVertex(q, f.costs);
  label(f, s, static_cast<int>(s % view.states()), 0.0, 0.0, kNoProductVertex);
  ProductVertex goal = kNoProductVertex;
  double cost = kInf;
  while (topKey(f) < cost) {  // +inf when the frontier is empty
    const ProductVertex u = f.heap.top().id;
    if (view.isGoal(u, q, f.costs)) {
      f.heap.pop();
      ++f.settled_count;
      if (f.dist[u] < cost) goal = u, cost = f.dist[u];
      continue;
    }
    settleNext<true, LocalAccess>(view, f, nullptr, static_cast<Meeting<false>*>(nullptr),
                                  ZeroPotential{});
  }
  SearchResult r;
  finish(r, ws, false, view.states(), goal, cost, t0);
  return r;
}

}  // namespace engine

struct Dijkstra {
  static constexpr std::string_view kName = "dijkstra";
  static constexpr std::string_view kDoc =
      "unidirectional Dijkstra (Fig. 9 \"No Bidirectional Search\")";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return engine::runUnidirectional(view, query, workspace);
  }
};
static_assert(core::SearchPolicy<Dijkstra>);

}  // namespace strm::variants
