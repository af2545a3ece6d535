#pragma once
// `bidijkstra`: bidirectional Dijkstra on one thread, strictly alternating forward and backward
// settles; stops when top_f + top_b >= mu (the best meeting cost), which is exact. With potentials
// it is `biastar`'s search (biastar.hpp).
#include <chrono>
#include <string_view>

#include "core/search.hpp"
#include "variants/search/detail/engine.hpp"

namespace strm::variants {

namespace engine {

/// Bidirectional search on one thread, strictly alternating sides, with forward potential `pot`
/// (backward potential -pot: consistent average potentials, Ikeda et al. / Goldberg–Harrelson).
/// Stops when top_f + top_b >= mu, which (keys include the potentials) is exact; the tops may be
/// lower bounds on each side's keys (topKey), since every vertex either side has settled has its
/// final label. `width`: a lower bound on every arc's reduced cost under `pot` (0: none known; the
/// frontiers then settle in key order).
template <ProductView V, class Pot>
SearchResult runBidirectional(const V& view, const SearchQuery& q, SearchWorkspace& ws, Pot pot,
                              double width) {
  const auto t0 = std::chrono::steady_clock::now();
  Meeting<false> meet;
  initBidirectional(view, q, ws, pot, meet, width);
  const auto back = [&](int step) { return -pot(step); };
  for (bool forward_turn = true;; forward_turn = !forward_turn) {
    const double kf = topKey(ws.forward, pot), kb = topKey(ws.backward, back);
    if (kf + kb >= meet.mu) break;  // also when either side is exhausted (+inf)
    if (forward_turn)
      settleNext<true, LocalAccess>(view, ws.forward, &ws.backward, &meet, pot);
    else
      settleNext<false, LocalAccess>(view, ws.backward, &ws.forward, &meet, back);
  }
  SearchResult r;
  finish(r, ws, true, view.states(), meet.vertex, meet.mu, t0);
  return r;
}
/// The same, its frontiers in buckets as wide as the view's least arc cost without potentials.
template <ProductView V, class Pot>
SearchResult runBidirectional(const V& view, const SearchQuery& q, SearchWorkspace& ws, Pot pot) {
  return runBidirectional(view, q, ws, pot, frontierWidth<Pot>(view));
}

}  // namespace engine

struct BiDijkstra {
  static constexpr std::string_view kName = "bidijkstra";
  static constexpr std::string_view kDoc = "bidirectional Dijkstra on one thread";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return engine::runBidirectional(view, query, workspace, engine::ZeroPotential{});
  }
};
static_assert(core::SearchPolicy<BiDijkstra>);

}  // namespace strm::variants
