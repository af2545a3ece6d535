#pragma once
// The `incremental` search (docs/design.md §14; our addition, beyond the paper): goal-rooted
// backward Dijkstra labels kept between replanning cycles and repaired instead of recomputed.
//
// Between landmark moves the product graph only grows (new roadmap vertices and their edges; an
// edge's validity never changes) and the goal stays put, so distances to the goal only fall. The
// labels are kept as a label-correcting Dijkstra: a heap holds every vertex whose label fell
// since it was last scanned, and the labels below the heap's top key are exact. A cycle then
//  1. labels each new vertex's product vertices from their out-arcs (the new edges all touch a
//     new vertex; their in-arcs are relaxed when the new vertex is scanned),
//  2. scans from the heap until its top key reaches an upper bound of the start's distance,
//  3. handles the robot's temporary vertex t (joined for this cycle only) in an overlay: t's
//     product vertices are labelled from their neighbours, and every label that falls through t
//     (a path that leaves the robot's configuration and comes back to it later in the task) is
//     propagated in a second heap whose labels are dropped after the search,
//  4. reads the path along the `next` pointers.
// Landmark moves (a new cost epoch), another goal, view or roadmap reset the labels; labels for a
// given goal and for any vertex at the last step are kept apart (IncrementalState). Rebuilding
// them is a unidirectional backward Dijkstra over everything nearer the goal than the robot, which
// after a landmark move evaluates every arc's new cost (on nav2d, millions of arcs: far over the
// deadline in one cycle); so a rebuild is spread over cycles. The reset search itself is answered
// from scratch by the parallel bidirectional search and rebuilds nothing (after a landmark move it
// first fills the whole cost cache in one batch when the last reset reached far:
// IncrementalSettings::batch_share); each later search until the rebuild covers the start spends a
// budget of work on it (IncrementalSettings::rebuild_budget, rebuild_share, rebuild_cap) and is
// then answered from scratch too. Exact: every label below the heap's top key is a shortest
// distance (the decrease-only argument of dynamic SSSP), which the tests check cycle by cycle
// against a from-scratch Dijkstra and Boost Graph Library.
#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"
#include "core/search.hpp"
#include "variants/search/bidijkstra.hpp"
#include "variants/search/bidijkstra_par.hpp"
#include "variants/search/detail/engine.hpp"
#include "variants/search/detail/incremental_state.hpp"

namespace strm::variants::engine {

/// A view that exposes the costed roadmap it walks (for the epoch, vertex counts and the
/// temporary vertex); product vertex (v, s) must be v * S + s.
template <class V>
concept GraphBackedView = ProductView<V> && requires(const V& view) {
  { view.graph() } -> std::same_as<const CostedRoadmap&>;
};

template <GraphBackedView V>
SearchResult runIncremental(const V& view, const SearchQuery& q, SearchWorkspace& ws) {
  const auto t0 = std::chrono::steady_clock::now();
  checkQuery(view, q);
  const CostedRoadmap& g = view.graph();
  const auto S = static_cast<ProductVertex>(view.states());
  const std::optional<VertexId> temp = g.roadmap().temporaryVertex();
  // A goal at the robot's own vertex lives for one cycle: nothing to keep.
  if (q.goal && temp && *q.goal == *temp) return runBidirectional(view, q, ws, ZeroPotential{});
  IncrementalState& st = ws.kept<IncrementalState>();
  IncrementalLabels& L = st.labelsFor(q.goal);  // this query's kind of goal
  const std::size_t regular = temp ? *temp : g.roadmap().vertexCount();  // t is the last vertex
  // t's product vertices are [t S, t S + S): a range test, not a division per arc.
  const ProductVertex temp_first = temp ? static_cast<ProductVertex>(*temp) * S : 0;
  const ProductVertex temp_span = temp ? S : 0;
  const auto isTemp = [&](ProductVertex x) { return x - temp_first < temp_span; };
  SearchResult r;
  CostCounter costs;
  std::uint64_t settled = 0, relaxed = 0;
  // The product vertices a roadmap vertex has in this view, in decreasing step (every step in a
  // layered view; the assigned one in spatial-only), found through the view's own start mapping.
  std::vector<ProductVertex> nodes;
  const auto nodesOf = [&](VertexId v) {
    nodes.clear();
    for (int s = static_cast<int>(S); s-- > 0;) {
      const ProductVertex x = view.startVertex(SearchQuery{v, s, std::nullopt}, costs);
      if (std::find(nodes.begin(), nodes.end(), x) == nodes.end()) nodes.push_back(x);
    }
    return nodes;
  };

  const std::size_t n = view.productSize();
  if (L.dist.size() < n) {
    L.dist.resize(n, kInf);
    L.next.resize(n, kNoProductVertex);
  }
  if (st.odist.size() < n) {
    st.odist.resize(n, kInf);
    st.onext.resize(n, kNoProductVertex);
  }
  // The best out-arc of x into vertices labelled by `distOf` (+inf: not labelled), starting from
  // `best`; costs are evaluated only for arcs that could improve it. Returns (distance, via).
  const auto bestOut = [&](ProductVertex x, double best, auto&& distOf) {
    ProductVertex via = kNoProductVertex;
    view.forEachOut(x, costs, [&](ProductVertex w, int, auto&& cost) {
      ++relaxed;
      const double dw = distOf(w);
      if (!(dw < best)) return;
      const double d = dw + arcCostUnchecked(cost);
      if (d < best && arcValid(cost)) best = d, via = w;
    });
    return std::pair{best, via};
  };
  const auto persistent = [&](ProductVertex w) { return isTemp(w) ? kInf : L.dist[w]; };
  // x's step is x % S; the scans pass it (the views give every arc's target step).
  const auto labelAt = [&](ProductVertex x, int step, double d, ProductVertex via) {
    if (L.dist[x] == kInf) L.touched.push_back(x);
    L.dist[x] = d;
    L.next[x] = via;
    L.heap.push({d, x, step});
  };
  const auto label = [&](ProductVertex x, double d, ProductVertex via) {
    labelAt(x, static_cast<int>(x % S), d, via);
  };

  const bool reset = !L.valid || L.graph != &g || L.view != V::kName || L.epoch != g.epoch() ||
                     L.goal != q.goal || L.states != static_cast<int>(S) ||
                     regular < L.known_vertices;
  if (reset) {
    const bool first = st.resets == 0;
    // New costs, unless the other set's reset already decided on a batch for them.
    const bool new_costs = st.batch_graph != &g || st.batch_epoch != g.epoch();
    for (ProductVertex x : L.touched) L.dist[x] = kInf, L.next[x] = kNoProductVertex;
    L.touched.clear();
    L.heap.clear();
    L.graph = &g;
    L.view = V::kName;
    L.epoch = g.epoch();
    L.goal = q.goal;
    L.states = static_cast<int>(S);
    L.valid = true;
    L.building = true;
    L.scratch_relaxed = 0;
    ++st.resets;
    // New costs: fill the whole cache at once when the last reset's search reached far enough
    // for that to pay (IncrementalSettings::batch_share).
    if (new_costs && st.batch_share > 0.0 &&
        (first || static_cast<double>(st.reset_relaxed) >=
                      st.batch_share * static_cast<double>(g.costEntries()))) {
      g.evaluateAll(&ws.worker);
      costs.evaluations += g.costEntries();
      ++st.batches;
    }
    st.batch_graph = &g;
    st.batch_epoch = g.epoch();
    view.forEachGoal(q, costs, [&](ProductVertex x) {
      if (!isTemp(x) && L.dist[x] != 0.0) label(x, 0.0, kNoProductVertex);
    });
  } else {
    // 1. New vertices: their product vertices from their out-arcs (into labelled vertices).
    for (std::size_t v = L.known_vertices; v < regular; ++v) {
      for (const ProductVertex x : nodesOf(static_cast<VertexId>(v))) {
        if (view.isGoal(x, q, costs)) {
          if (L.dist[x] != 0.0) label(x, 0.0, kNoProductVertex);
          continue;
        }
        const auto [best, via] = bestOut(x, L.dist[x], persistent);
        if (via != kNoProductVertex) label(x, best, via);
      }
    }
  }
  L.known_vertices = regular;

  // 2. Scan the persistent heap up to an upper bound of the start's distance.
  const auto topKeyP = [&] {
    while (!L.heap.empty()) {
      const HeapEntry& e = L.heap.top();
      if (e.key == L.dist[e.id]) return e.key;
      L.heap.pop();
    }
    return kInf;
  };
  const auto scanP = [&] {
    const HeapEntry top = L.heap.top();
    L.heap.pop();
    ++settled;
    const ProductVertex x = top.id;
    prefetchScan<false>(view, L.heap, L.dist, x);  // as the bidirectional search's scans
    const double dx = L.dist[x];
    view.forEachIn(x, costs, [&](ProductVertex y, int sy, auto&& cost) {
      ++relaxed;
      const double dy = L.dist[y];
      const bool open = dy > dx && !isTemp(y);  // costs >= 0: no improvement otherwise
      double c;
      if (!scanCost<true>(cost, open, c)) return;  // as settleNext's warm scans
      const double d = dx + c;
      if (!(open & (d < dy))) return;
      if (arcValid(cost)) labelAt(y, sy, d, x);
    });
  };
  const ProductVertex start = view.startVertex(q, costs);
  // Upper bound of the start's distance in the graph with t: its persistent label, or for the
  // robot's vertex the best chain of t's own arcs (t's product vertices in decreasing step, which
  // is a topological order of arcs between them in step-monotone views; other arcs between t's
  // vertices are left out, which keeps it an upper bound).
  std::vector<double> chain;
  const auto startBound = [&] {
    if (!isTemp(start)) return L.dist[start];
    chain.assign(S, kInf);
    for (const ProductVertex x : nodesOf(*temp)) {
      const ProductVertex s = x % S;
      chain[s] = bestOut(x, view.isGoal(x, q, costs) ? 0.0 : kInf, [&](ProductVertex w) {
                   return isTemp(w) ? (w % S > s ? chain[w % S] : kInf) : L.dist[w];
                 }).first;
    }
    return chain[start % S];
  };
  // Between bound updates (each costs a pass over t's arcs), batches of scans that double; while
  // rebuilding, only up to the budget.
  bool covered = false;
  // A robot with no valid motion to any neighbour (its configuration judged in collision, e.g. a
  // hand-over point between the samples at which a plan edge was checked) reaches only its own
  // product vertices, none of them the goal (a goal at t was handled above): no path, answered
  // without scanning. Otherwise an infinite bound would scan the whole graph (on Baxter, millions
  // of arcs and a pause) before saying so. Checked only while the bound is infinite.
  bool temp_checked = false;
  const auto robotStuck = [&] {
    if (temp_checked || !isTemp(start) || !q.goal) return false;
    temp_checked = true;
    for (const RoadmapArc& arc : g.roadmap().arcs(*temp))
      if (g.roadmap().edgeValid(arc.edge)) return false;
    return true;
  };
  // The rebuild's work: arcs relaxed plus evaluation_weight per cost evaluated. Nothing on the
  // reset search itself (its from-scratch answer evaluates the new epoch's costs, which the
  // rebuild then finds cached); then at least rebuild_budget and rebuild_share of the last
  // from-scratch answer's arcs, at most rebuild_cap.
  const auto work = [&] {
    return relaxed + static_cast<std::uint64_t>(st.evaluation_weight *
                                                static_cast<double>(costs.evaluations));
  };
  const std::uint64_t budget =
      reset
          ? 0
          : std::max<std::uint64_t>(
                st.rebuild_budget,
                std::min<std::uint64_t>(
                    st.rebuild_cap > 0 ? st.rebuild_cap : std::numeric_limits<std::uint64_t>::max(),
                    static_cast<std::uint64_t>(st.rebuild_share *
                                               static_cast<double>(L.scratch_relaxed))));
  const auto spent = [&] { return L.building && work() >= budget; };
  for (long batch = 256;; batch *= 2) {
    const double bound = startBound();
    if (topKeyP() >= bound) {
      covered = true;
      break;
    }
    if (bound == kInf && robotStuck()) {
      r.settled = settled;
      r.relaxed = relaxed;
      r.cost_evaluations = costs.evaluations;
      r.nanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - t0)
                          .count();
      return r;
    }
    if (spent()) break;
    for (long i = 0; i < batch && topKeyP() < bound && !spent(); ++i) scanP();
  }
  st.rebuild_work = work();
  if (!covered) {  // still rebuilding: this cycle's answer from scratch
    ++st.from_scratch;
    SearchResult b = runBidirectionalParallel(view, q, ws);
    b.from_scratch = true;
    L.scratch_relaxed = b.relaxed;
    if (reset) st.reset_relaxed = b.relaxed;
    b.settled += settled;
    b.relaxed += relaxed;
    b.cost_evaluations += costs.evaluations;
    b.nanoseconds =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count();
    return b;
  }
  L.building = false;

  // 3. The overlay: labels that fall through the robot's vertex, for this search only.
  const auto dist = [&](ProductVertex x) { return std::min(st.odist[x], L.dist[x]); };
  const auto olabel = [&](ProductVertex x, double d, ProductVertex via) {
    if (st.odist[x] == kInf) st.otouched.push_back(x);
    st.odist[x] = d;
    st.onext[x] = via;
    st.oheap.push({d, x, static_cast<int>(x % S)});
  };
  if (temp) {
    for (const ProductVertex x : nodesOf(*temp)) {
      const auto [best, via] = bestOut(x, view.isGoal(x, q, costs) ? 0.0 : kInf, persistent);
      if (best < kInf) olabel(x, best, via);
    }
    for (;;) {
      while (!st.oheap.empty() && st.oheap.top().key != st.odist[st.oheap.top().id]) st.oheap.pop();
      if (st.oheap.empty() || st.oheap.top().key >= dist(start)) break;
      const HeapEntry top = st.oheap.top();
      st.oheap.pop();
      ++settled;
      const ProductVertex x = top.id;
      const double dx = st.odist[x];
      view.forEachIn(x, costs, [&](ProductVertex y, int, auto&& cost) {
        ++relaxed;
        if (dist(y) <= dx) return;
        const double d = dx + arcCostUnchecked(cost);
        if (d < dist(y) && arcValid(cost)) olabel(y, d, x);
      });
    }
  }

  // 4. The path, along the next pointers (the overlay's where it is lower).
  const double cost = dist(start);
  if (cost < kInf) {
    r.found = true;
    r.cost = cost;
    ProductVertex x = start;
    for (std::size_t guard = 0; x != kNoProductVertex && guard <= n; ++guard) {
      r.path.push_back({x / S, static_cast<int>(x % S)});
      x = st.odist[x] < L.dist[x] ? st.onext[x] : L.next[x];
    }
    if (x != kNoProductVertex)
      throw std::logic_error("incremental search: a cycle of next pointers");
  }
  for (ProductVertex x : st.otouched) st.odist[x] = kInf, st.onext[x] = kNoProductVertex;
  st.otouched.clear();
  st.oheap.clear();
  r.settled = settled;
  r.relaxed = relaxed;
  r.cost_evaluations = costs.evaluations;
  r.nanoseconds =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
          .count();
  return r;
}

}  // namespace strm::variants::engine
