#pragma once
// `bidijkstra-par`: the paper's search (§IV-C) — bidirectional Dijkstra with the forward search on
// the calling thread and the backward search on a second thread, sharing the lazy cost cache.
#include <atomic>
#include <chrono>
#include <string_view>

#include "core/search.hpp"
#include "variants/search/detail/engine.hpp"

namespace strm::variants {

namespace engine {

/// Bidirectional Dijkstra with the forward search on the calling thread and the backward search on
/// a second thread (paper §IV-C), the workspace's kept Worker. Each side publishes its top key
/// (topKey, a lower bound on its keys; seq_cst) whenever it changes, before settling the next
/// vertex, and stops when its top + the other's last published top >= mu.
/// Published tops only grow, so a stale value is conservative; labels are stored and cross-read
/// seq_cst, so for every vertex labelled by both sides at least one side records the meeting before
/// it publishes a larger top.
template <ProductView V>
SearchResult runBidirectionalParallel(const V& view, const SearchQuery& q, SearchWorkspace& ws) {
  const auto t0 = std::chrono::steady_clock::now();
  Meeting<true> meet;
  initBidirectional(view, q, ws, ZeroPotential{}, meet, frontierWidth<ZeroPotential>(view));
  // Each top on a cache line of its own, apart from `stop` and the meeting that both only read
  // while searching: a thread's publishing then takes no line the other reads for anything else.
  struct alignas(64) Top {
    std::atomic<double> key;
  };
  Top top_f{topKey(ws.forward)}, top_b{topKey(ws.backward)};
  alignas(64) std::atomic<bool> stop{false};
  auto loop = [&]<bool kForward>(Frontier& me, Frontier& other, Top& my_top, Top& other_top) {
    double published = my_top.key.load(std::memory_order_relaxed);
    while (!stop.load(std::memory_order_acquire)) {
      const double k = topKey<SharedAccess>(me);
      // In bucket mode the top (the bucket's floor) stays for several vertices: publish changes.
      if (k != published) my_top.key.store(published = k, std::memory_order_seq_cst);
      if (k + other_top.key.load(std::memory_order_seq_cst) >= meet.value()) break;
      settleNext<kForward, SharedAccess>(view, me, &other, &meet, ZeroPotential{});
    }
    stop.store(true, std::memory_order_release);
  };
  ws.worker.run([&] { loop.template operator()<false>(ws.backward, ws.forward, top_b, top_f); });
  loop.template operator()<true>(ws.forward, ws.backward, top_f, top_b);
  ws.worker.wait();
  SearchResult r;
  finish(r, ws, true, view.states(), meet.vertex, meet.mu, t0);
  return r;
}

}  // namespace engine

struct BiDijkstraParallel {
  static constexpr std::string_view kName = "bidijkstra-par";
  static constexpr int kThreads = 2;  ///< cores a trial of this policy uses (the sweep's --jobs)
  static constexpr std::string_view kDoc =
      "bidirectional Dijkstra, the backward half on a second thread (the paper's)";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    return engine::runBidirectionalParallel(view, query, workspace);
  }
};
static_assert(core::SearchPolicy<BiDijkstraParallel>);

}  // namespace strm::variants
