#pragma once
// The step every search policy's loop is made of (docs/design.md §5): labels, the settle-and-relax
// scan, the meeting of two frontiers, the query's checks and the read-out of a path. A direction
// settles vertices in key order (key = distance + potential), or in buckets of keys as wide as the
// least reduced arc cost when the view states one (FrontierQueue: within a bucket no vertex can
// lower another), with lazy deletion, and skips an arc before evaluating its cost whenever its
// target is labelled at or below the current key (reduced costs are >= 0; in key order every
// settled vertex is; in a bucket one settled with a larger key is not skipped, but no arc improves
// it either). The searches built of it are the policies' own (variants/search/: dijkstra.hpp,
// bidijkstra.hpp, bidijkstra_par.hpp, biastar.hpp, incremental.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

#include "core/detail/prefetch.hpp"
#include "core/detail/search_state.hpp"
#include "core/product_view.hpp"
#include "core/search.hpp"

namespace strm::core::detail {

/// Potential zero: plain Dijkstra.
struct ZeroPotential {
  double operator()(int /*step*/) const { return 0.0; }
};

/// A potential that depends on the time step only; `sign` -1 gives the backward potential.
struct StepPotential {
  const double* table;
  double sign;
  double operator()(int step) const { return sign * table[step]; }
};

/// Best meeting found so far: mu = min over vertices labelled by both sides of d_f + d_b.
template <bool kShared>
struct Meeting {
  double mu = kInf;
  ProductVertex vertex = kNoProductVertex;
  void offer(double cost, ProductVertex v) {
    if (cost < mu) mu = cost, vertex = v;
  }
  double value() const { return mu; }
};

template <>
struct Meeting<true> {
  std::mutex mutex;
  std::atomic<double> fast{kInf};  ///< == mu; read without the lock by the stopping rule
  double mu = kInf;
  ProductVertex vertex = kNoProductVertex;
  void offer(double cost, ProductVertex v) {
    if (cost >= fast.load(std::memory_order_seq_cst)) return;  // fast only decreases
    std::lock_guard lock(mutex);
    if (cost < mu) {
      mu = cost;
      vertex = v;
      fast.store(cost, std::memory_order_seq_cst);
    }
  }
  double value() const { return fast.load(std::memory_order_seq_cst); }
};

template <class Access = LocalAccess>
void label(Frontier& f, ProductVertex w, int step, double d, double key, ProductVertex from) {
  if (Access::own(f.dist[w]) == kInf) f.touched.push_back(w);
  Access::store(f.dist[w], d);
  f.parent[w] = from;
  f.heap.push({key, w, step});
}

/// A lower bound on the key of every vertex still to settle, +inf if none: the key of the next
/// (FrontierQueue::floor; in bucket mode the bottom of its bucket). Discards stale entries (key
/// above the vertex's current label + potential; the current entry's key is recomputed
/// bit-identically) at the top, so that top() is then a vertex to settle.
template <class Access = LocalAccess, class Pot = ZeroPotential>
double topKey(Frontier& f, Pot pot = {}) {
  while (!f.heap.empty()) {
    const HeapEntry& e = f.heap.top();
    if (e.key == Access::own(f.dist[e.id]) + pot(e.step)) return f.heap.floor();
    f.heap.pop();
  }
  return kInf;
}

/// The bucket width of a search's frontier (FrontierQueue::setWidth): the view's lower bound on
/// every arc's cost when the search has no potential (its keys are distances), else 0.
template <class Pot, ProductView V>
double frontierWidth(const V& view) {
  if constexpr (std::is_same_v<Pot, ZeroPotential>)
    return arcCostLowerBound(view);
  else
    return 0.0;
}

/// The hints a scan of u (just popped from `heap`) gives a prefetching view, two scans ahead: the
/// heap's hints (Heap::hints) name the entry most likely to be the next top, then a few likely to
/// follow it (the arcs u relaxes rarely beat them all). Starts loading the next top's label and
/// arcs, where the others' arcs are kept, and u's arcs' costs and target labels, so that each scan
/// finds its arcs in cache rather than waiting for dependent misses. Hints only: a stale heap
/// entry is harmless. `dist` is the labels the scan reads (indexable by ProductVertex).
template <bool kForward, ProductView V, class Heap, class Labels>
void prefetchScan(const V& view, const Heap& heap, const Labels& dist, ProductVertex u) {
  if constexpr (PrefetchingView<V>) {
    bool next = true;
    heap.hints([&](ProductVertex id) {
      if (next) {
        prefetch(&dist[id]);
        view.prefetchVertex(id, 1);
        next = false;
      } else {
        view.prefetchVertex(id, 0);
      }
    });
    const auto load_label = [&](ProductVertex w) { prefetch(&dist[w]); };
    if constexpr (kForward)
      view.prefetchOut(u, load_label);
    else
      view.prefetchIn(u, load_label);
  }
}

/// Settles the top vertex of `me` (call after topKey() returned a finite key) and relaxes its
/// out-arcs (kForward) or in-arcs. Offers meetings against `other` when given. Returns the vertex.
template <bool kForward, class Access, ProductView V, class Pot, class Meet>
ProductVertex settleNext(const V& view, Frontier& me, const Frontier* other, Meet* meet, Pot pot) {
  const HeapEntry top = me.heap.top();
  me.heap.pop();
  const ProductVertex u = top.id;
  ++me.settled_count;
  prefetchScan<kForward>(view, me.heap, me.dist, u);
  const double du = Access::own(me.dist[u]);
  const double ku = top.key;
  // Warm (Frontier::warm): every arc's cached cost is read whether or not the arc is open,
  // so that the loop has no branch on `open` (true about half the time, in no order a predictor
  // learns). A cost not cached is still computed only for an open arc. Cold, only open arcs
  // read their costs: reading the others' too finds nothing to use and, on two threads, reads
  // lines the other side is filling, which slows bidijkstra-par with fresh landmarks.
  const std::uint64_t evaluations = me.costs.evaluations;
  auto scan = [&]<bool kWarm>() {
    auto visit = [&](ProductVertex w, int sw, auto&& cost) {
      ++me.relaxed_count;
      const double dw = Access::own(me.dist[w]);
      const double pw = pot(sw);
      // du + c + pw >= ku for any reduced cost >= 0: no improvement (always if w is settled).
      const bool open = dw + pw > ku;
      double c;
      if (!scanCost<kWarm>(cost, open, c)) return;
      const double nd = du + c;
      if (!(open & (nd < dw))) return;
      if (!arcValid(cost)) return;  // a motion is checked only if it would improve
      label<Access>(me, w, sw, nd, nd + pw, u);
      if (other != nullptr) {
        const double ow = Access::other(other->dist[w]);
        if (ow != kInf) meet->offer(nd + ow, w);
      }
    };
    if constexpr (kForward)
      view.forEachOut(u, me.costs, visit);
    else
      view.forEachIn(u, me.costs, visit);
  };
  if (me.warm)
    scan.template operator()<true>();
  else
    scan.template operator()<false>();
  // Warm while scans compute no cost (an open arc's cost not cached): the arcs that are not open
  // have often never been asked, and say nothing of how fresh the cache is.
  me.warm = me.costs.evaluations == evaluations;
  return u;
}

template <ProductView V>
void checkQuery(const V& view, const SearchQuery& q) {
  const std::size_t n = view.productSize() / static_cast<std::size_t>(view.states());
  if (q.start >= n)
    throw InputError("search: start vertex " + std::to_string(q.start) + " is not in the roadmap");
  if (q.start_step < 0 || q.start_step >= view.states())
    throw InputError("search: start step " + std::to_string(q.start_step) + " is not in 0.." +
                     std::to_string(view.states() - 1));
  if (q.goal && *q.goal >= n)
    throw InputError("search: goal vertex " + std::to_string(*q.goal) + " is not in the roadmap");
  if (view.productSize() >= kNoProductVertex)
    throw InputError("search: the product graph has " + std::to_string(view.productSize()) +
                     " vertices (roadmap x states), more than 32-bit ids hold; lower max_vertices "
                     "or states");
}

inline void finish(SearchResult& r, const SearchWorkspace& ws, bool bidirectional, int states,
                   ProductVertex meet, double mu, std::chrono::steady_clock::time_point t0) {
  r.settled = ws.forward.settled_count + (bidirectional ? ws.backward.settled_count : 0);
  r.relaxed = ws.forward.relaxed_count + (bidirectional ? ws.backward.relaxed_count : 0);
  r.cost_evaluations =
      ws.forward.costs.evaluations + (bidirectional ? ws.backward.costs.evaluations : 0);
  if (meet != kNoProductVertex && mu < kInf) {
    r.found = true;
    r.cost = mu;
    std::vector<ProductVertex> ids;
    for (ProductVertex x = meet; x != kNoProductVertex; x = ws.forward.parent[x]) ids.push_back(x);
    std::reverse(ids.begin(), ids.end());
    if (bidirectional)
      for (ProductVertex x = ws.backward.parent[meet]; x != kNoProductVertex;
           x = ws.backward.parent[x])
        ids.push_back(x);
    const auto S = static_cast<ProductVertex>(states);
    r.path.reserve(ids.size());
    for (ProductVertex x : ids) r.path.push_back({x / S, static_cast<int>(x % S)});
  }
  r.nanoseconds =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
          .count();
}

/// Labels both sources; the backward sources (goals) check the forward start for a meeting.
/// `width`: the frontiers' bucket width (FrontierQueue::setWidth), a lower bound on every reduced
/// arc cost under `pot`.
template <ProductView V, class Pot, class Meet>
void initBidirectional(const V& view, const SearchQuery& q, SearchWorkspace& ws, Pot pot,
                       Meet& meet, double width) {
  checkQuery(view, q);
  ws.forward.prepare(view.productSize(), width);
  ws.backward.prepare(view.productSize(), width);
  const ProductVertex s = view.startVertex(q, ws.forward.costs);
  const int ss = static_cast<int>(s % view.states());
  label(ws.forward, s, ss, 0.0, pot(ss), kNoProductVertex);
  view.forEachGoal(q, ws.backward.costs, [&](ProductVertex g) {
    if (ws.backward.dist[g] == 0.0) return;
    const int sg = static_cast<int>(g % view.states());
    label(ws.backward, g, sg, 0.0, -pot(sg), kNoProductVertex);
    if (ws.forward.dist[g] != kInf) meet.offer(ws.forward.dist[g], g);
  });
}

}  // namespace strm::core::detail
