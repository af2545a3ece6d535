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
// An update of the moving obstacles (Roadmap::validityEpoch: edges blocked and freed, costs
// that rise and fall) is repaired: the labels whose paths cross a newly blocked edge are dropped
// and relabelled from the heap (IncrementalRun::repairValidity). Landmark moves (a new cost
// epoch), two updates at once, another goal, view or roadmap reset the labels; labels for a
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

/// Under costs of a new epoch (a landmark move), fills the whole cost cache in one batch
/// (CostedRoadmap::evaluateAll, both threads) when `first` or when the last from-scratch answer
/// relaxed at least `share` arcs per cache entry (IncrementalSettings::batch_share, or
/// volatile_batch_share for a search answered from scratch alone), so that this search likely
/// reaches as far; decided once per epoch, so a second search under the same costs (the other
/// label set's reset) does not fill again. Every cost is the lazy path's to the bit, so no
/// answer depends on it. Returns the entries filled (0: none).
inline std::uint64_t fillCostsIfFar(const CostedRoadmap& g, IncrementalState& st,
                                    SearchWorkspace& ws, bool first, double share) {
  if (st.batch_graph == &g && st.batch_epoch == g.epoch()) return 0;
  st.batch_graph = &g;
  st.batch_epoch = g.epoch();
  if (!(share > 0.0) || !(first || static_cast<double>(st.reset_relaxed) >=
                                       share * static_cast<double>(g.costEntries())))
    return 0;
  g.evaluateAll(&ws.worker);
  ++st.batches;
  return g.costEntries();
}

/// One incremental search's context: the view, the query, the kept state and this search's
/// counters, with a member function per step of runIncremental (docs above).
template <GraphBackedView V>
struct IncrementalRun {
  IncrementalRun(const V& view_, const SearchQuery& q_, SearchWorkspace& ws_,
                 std::chrono::steady_clock::time_point t0_)
      : view(view_),
        q(q_),
        ws(ws_),
        g(view_.graph()),
        S(static_cast<ProductVertex>(view_.states())),
        temp(g.roadmap().temporaryVertex()),
        st(ws_.kept<IncrementalState>()),
        L(st.labelsFor(q_.goal)),                           // this query's kind of goal
        regular(temp ? *temp : g.roadmap().vertexCount()),  // t is the last vertex
        temp_first(temp ? static_cast<ProductVertex>(*temp) * S : 0),
        temp_span(temp ? S : 0),
        n(view_.productSize()),
        t0(t0_) {}

  const V& view;
  const SearchQuery& q;
  SearchWorkspace& ws;
  const CostedRoadmap& g;
  const ProductVertex S;
  const std::optional<VertexId> temp;
  IncrementalState& st;
  IncrementalLabels& L;
  const std::size_t regular;
  // t's product vertices are [t S, t S + S): a range test, not a division per arc.
  const ProductVertex temp_first;
  const ProductVertex temp_span;
  const std::size_t n;
  const std::chrono::steady_clock::time_point t0;
  CostCounter costs;
  std::uint64_t settled = 0, relaxed = 0;
  std::vector<ProductVertex> nodes;  ///< nodesOf's buffer
  std::vector<double> chain;         ///< startBound's labels of t's product vertices
  bool reset = false;                ///< this search reset the labels
  ProductVertex start = kNoProductVertex;
  bool temp_checked = false;  ///< robotStuck has looked at t's arcs

  bool isTemp(ProductVertex x) const { return x - temp_first < temp_span; }

  // The product vertices a roadmap vertex has in this view, in decreasing step (every step in a
  // layered view; the assigned one in spatial-only), found through the view's own start mapping.
  auto nodesOf(VertexId v) {
    nodes.clear();
    for (int s = static_cast<int>(S); s-- > 0;) {
      const ProductVertex x = view.startVertex(SearchQuery{v, s, std::nullopt}, costs);
      if (std::find(nodes.begin(), nodes.end(), x) == nodes.end()) nodes.push_back(x);
    }
    return nodes;
  }

  // The best out-arc of x into vertices labelled by `distOf` (+inf: not labelled), starting from
  // `best`; costs are evaluated only for arcs that could improve it. Returns (distance, via).
  template <class DistOf>
  std::pair<double, ProductVertex> bestOut(ProductVertex x, double best, DistOf&& distOf) {
    ProductVertex via = kNoProductVertex;
    view.forEachOut(x, costs, [&](ProductVertex w, int, auto&& cost) {
      ++relaxed;
      const double dw = distOf(w);
      if (!(dw < best)) return;
      const double d = dw + arcCostUnchecked(cost);
      if (d < best && arcValid(cost)) best = d, via = w;
    });
    return std::pair{best, via};
  }
  // The persistent labels as bestOut's `distOf` (t's product vertices unlabelled).
  auto persistent() const {
    return [this](ProductVertex w) { return isTemp(w) ? kInf : L.dist[w]; };
  }
  // x's step is x % S; the scans pass it (the views give every arc's target step).
  void labelAt(ProductVertex x, int step, double d, ProductVertex via) {
    if (L.dist[x] == kInf) L.touched.push_back(x);
    L.dist[x] = d;
    L.next[x] = via;
    L.heap.push({d, x, step});
  }
  void label(ProductVertex x, double d, ProductVertex via) {
    labelAt(x, static_cast<int>(x % S), d, via);
  }

  // Sizes the persistent and overlay labels for this view's product vertices.
  void growLabels() {
    if (L.dist.size() < n) {
      L.dist.resize(n, kInf);
      L.next.resize(n, kNoProductVertex);
    }
    if (st.odist.size() < n) {
      st.odist.resize(n, kInf);
      st.onext.resize(n, kNoProductVertex);
    }
  }

  // Whether the kept labels are for another roadmap, view, cost epoch, goal or a shrunk roadmap.
  bool otherCosts() const {
    return !L.valid || L.graph != &g || L.view != V::kName || L.epoch != g.epoch() ||
           L.goal != q.goal || L.states != static_cast<int>(S) || regular < L.known_vertices;
  }
  // Whether the moving obstacles moved since the labels were last brought up to date: one
  // update behind, repairValidity() follows it; further behind, the labels are reset.
  bool validityBehind() const { return L.validity != g.roadmap().validityEpoch(); }
  bool needsReset() const {
    return otherCosts() || (validityBehind() && L.validity + 1 != g.roadmap().validityEpoch());
  }

  // After one update of the moving obstacles (Roadmap::lastValidityChanges): the labels kept
  // exact with costs that rose and fell, without a reset. Costs rise only on the edges valid
  // before the update, so a label stays a path length of the new graph unless its chain of
  // `next` arcs crosses one that is now invalid. Those labels (the update's affected set) are
  // dropped, and each affected vertex waits in a second heap keyed by its old label, a lower
  // bound of its new distance while no freed edge shortens its path; when the scan reaches that
  // key it relabels from its out-arcs (relabelDeferred), so an affected vertex is looked at only
  // if this or a later search needs its distance. Costs fall only on the edges blocked before:
  // their ends relabel from their out-arcs at once, and a path shortened through one is found
  // by the scan from there. Then every label is a path length of the new graph, and every vertex
  // whose label may exceed its out-arcs' is on one of the heaps at a key no higher than its new
  // distance, so the scan's invariant (labels below both heaps' top key are exact) holds as after
  // a decrease-only repair. In the manner of LPA*'s under-consistent vertices (Koenig,
  // Likhachev & Furcy, AIJ 2004), for all the update's edges at once.
  void repairValidity() {
    const core::Roadmap& rm = g.roadmap();
    const auto changes = rm.lastValidityChanges();
    enum : std::uint8_t { kOpen = 0, kExact = 1, kAffected = 2 };
    st.flag.assign(regular, 0);
    for (const auto& c : changes)
      if (c.before == core::Roadmap::Before::kValid)
        st.flag[rm.edge(c.edge).a] = st.flag[rm.edge(c.edge).b] = 1;
    // The arc x -> next[x] between two roadmap vertices crosses their edge; only one whose ends
    // both touch a formerly valid changed edge may have become invalid (checked now if marked).
    const auto arcBlocked = [&](ProductVertex x, ProductVertex w) {
      const auto u = static_cast<VertexId>(x / S), v = static_cast<VertexId>(w / S);
      if (u == v || !st.flag[u] || !st.flag[v]) return false;
      for (const core::RoadmapArc& arc : rm.arcs(u))
        if (arc.to == v) return !rm.edgeValid(arc.edge);
      return false;
    };
    st.mark.assign(n, kOpen);
    for (const ProductVertex x : L.touched)
      if (L.dist[x] < kInf && L.next[x] != kNoProductVertex && arcBlocked(x, L.next[x]))
        st.mark[x] = kAffected;
    // Affected: a chain reaching a blocked arc (goal labels end their chains, exactly).
    std::size_t affected = 0;
    for (const ProductVertex x : L.touched) {
      st.stack.clear();
      ProductVertex y = x;
      while (y != kNoProductVertex && st.mark[y] == kOpen) st.stack.push_back(y), y = L.next[y];
      const std::uint8_t m = y == kNoProductVertex ? std::uint8_t{kExact} : st.mark[y];
      for (const ProductVertex z : st.stack) st.mark[z] = m;
    }
    std::erase_if(L.touched, [&](ProductVertex x) {
      if (st.mark[x] != kAffected) return false;
      L.deferred.push({L.dist[x], x, static_cast<int>(x % S)});
      L.dist[x] = kInf;
      L.next[x] = kNoProductVertex;
      ++affected;
      return true;
    });
    // Decreases: the ends of the edges that may have come free.
    st.flag.assign(regular, 0);
    for (const auto& c : changes)
      if (c.before == core::Roadmap::Before::kBlocked)
        for (const VertexId v : {rm.edge(c.edge).a, rm.edge(c.edge).b}) {
          if (v >= L.known_vertices || st.flag[v]) continue;
          st.flag[v] = 1;
          for (const ProductVertex x : nodesOf(v)) {
            if (view.isGoal(x, q, costs)) continue;
            const auto [best, via] = bestOut(x, L.dist[x], persistent());
            if (via != kNoProductVertex) label(x, best, via);
          }
        }
    L.validity = rm.validityEpoch();
    // A blocked way can put the start far (or out of reach): the scan to it then spends the
    // rebuild's budget per search, the answer from scratch meanwhile, as after a reset.
    L.building = true;
    ++st.repairs;
    st.repaired += affected;
  }
  // The deferred heap's top key (+inf: empty).
  double topKeyD() const { return L.deferred.empty() ? kInf : L.deferred.top().key; }
  // Relabels the deferred heap's top from its out-arcs (it may have been labelled since through
  // a scan, from one out-arc only).
  void relabelDeferred() {
    const ProductVertex x = L.deferred.top().id;
    L.deferred.pop();
    ++settled;
    const auto [best, via] = bestOut(x, L.dist[x], persistent());
    if (via != kNoProductVertex) label(x, best, via);
  }
  // Both heaps' top key: labels below it are exact.
  double topKey() { return std::min(topKeyP(), topKeyD()); }
  // Scans or relabels whichever heap's top is lower.
  void advance() {
    if (topKeyD() <= topKeyP())
      relabelDeferred();
    else
      scanP();
  }

  // Drops the labels, starts a rebuild from the goal set, and after a landmark move maybe fills
  // the whole cost cache in one batch.
  void resetLabels() {
    const bool first = st.resets == 0;
    for (ProductVertex x : L.touched) L.dist[x] = kInf, L.next[x] = kNoProductVertex;
    L.touched.clear();
    L.heap.clear();
    L.deferred.clear();
    L.graph = &g;
    L.view = V::kName;
    L.epoch = g.epoch();
    L.validity = g.roadmap().validityEpoch();
    L.goal = q.goal;
    L.states = static_cast<int>(S);
    L.valid = true;
    L.building = true;
    L.scratch_relaxed = 0;
    ++st.resets;
    costs.evaluations += fillCostsIfFar(g, st, ws, first, st.batch_share);
    view.forEachGoal(q, costs, [&](ProductVertex x) {
      if (!isTemp(x) && L.dist[x] != 0.0) label(x, 0.0, kNoProductVertex);
    });
  }

  // 1. New vertices: their product vertices from their out-arcs (into labelled vertices).
  void labelNewVertices() {
    for (std::size_t v = L.known_vertices; v < regular; ++v) {
      for (const ProductVertex x : nodesOf(static_cast<VertexId>(v))) {
        if (view.isGoal(x, q, costs)) {
          if (L.dist[x] != 0.0) label(x, 0.0, kNoProductVertex);
          continue;
        }
        const auto [best, via] = bestOut(x, L.dist[x], persistent());
        if (via != kNoProductVertex) label(x, best, via);
      }
    }
  }

  // The persistent heap's top key, past stale entries (+inf: empty).
  double topKeyP() {
    while (!L.heap.empty()) {
      const HeapEntry& e = L.heap.top();
      if (e.key == L.dist[e.id]) return e.key;
      L.heap.pop();
    }
    return kInf;
  }
  // Scans the persistent heap's top: relaxes its in-arcs.
  void scanP() {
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
  }
  // Upper bound of the start's distance in the graph with t: its persistent label, or for the
  // robot's vertex the best chain of t's own arcs (t's product vertices in decreasing step, which
  // is a topological order of arcs between them in step-monotone views; other arcs between t's
  // vertices are left out, which keeps it an upper bound).
  double startBound() {
    if (!isTemp(start)) return L.dist[start];
    chain.assign(S, kInf);
    for (const ProductVertex x : nodesOf(*temp)) {
      const ProductVertex s = x % S;
      chain[s] = bestOut(x, view.isGoal(x, q, costs) ? 0.0 : kInf, [&](ProductVertex w) {
                   return isTemp(w) ? (w % S > s ? chain[w % S] : kInf) : L.dist[w];
                 }).first;
    }
    return chain[start % S];
  }
  // A robot with no valid motion to any neighbour (its configuration judged in collision, e.g. a
  // hand-over point between the samples at which a plan edge was checked) reaches only its own
  // product vertices, none of them the goal (a goal at t was handled above): no path, answered
  // without scanning. Otherwise an infinite bound would scan the whole graph (on Baxter, millions
  // of arcs and a pause) before saying so. Checked only while the bound is infinite.
  bool robotStuck() {
    if (temp_checked || !isTemp(start) || !q.goal) return false;
    temp_checked = true;
    for (const RoadmapArc& arc : g.roadmap().arcs(*temp))
      if (g.roadmap().edgeValid(arc.edge)) return false;
    return true;
  }
  // The rebuild's work: arcs relaxed plus evaluation_weight per cost evaluated. Nothing on the
  // reset search itself (its from-scratch answer evaluates the new epoch's costs, which the
  // rebuild then finds cached); then at least rebuild_budget and rebuild_share of the last
  // from-scratch answer's arcs, at most rebuild_cap.
  std::uint64_t work() const {
    return relaxed + static_cast<std::uint64_t>(st.evaluation_weight *
                                                static_cast<double>(costs.evaluations));
  }
  std::uint64_t rebuildBudget() const {
    return reset ? 0
                 : std::max<std::uint64_t>(
                       st.rebuild_budget,
                       std::min<std::uint64_t>(
                           st.rebuild_cap > 0 ? st.rebuild_cap
                                              : std::numeric_limits<std::uint64_t>::max(),
                           static_cast<std::uint64_t>(st.rebuild_share *
                                                      static_cast<double>(L.scratch_relaxed))));
  }

  enum class Scan { kCovered, kStuck, kSpent };
  // 2. Scans the persistent heap up to an upper bound of the start's distance: covered, the
  // robot stuck, or the rebuild's budget spent first.
  Scan scanToStartBound() {
    start = view.startVertex(q, costs);
    // Between bound updates (each costs a pass over t's arcs), batches of scans that double;
    // while rebuilding, only up to the budget.
    bool covered = false;
    const std::uint64_t budget = rebuildBudget();
    const auto spent = [&] { return L.building && work() >= budget; };
    for (long batch = 256;; batch *= 2) {
      const double bound = startBound();
      if (topKey() >= bound) {
        covered = true;
        break;
      }
      if (bound == kInf && robotStuck()) return Scan::kStuck;
      if (spent()) break;
      for (long i = 0; i < batch && topKey() < bound && !spent(); ++i) advance();
    }
    st.rebuild_work = work();
    return covered ? Scan::kCovered : Scan::kSpent;
  }

  // Still rebuilding: this cycle's answer from scratch, with the rebuild's counters added.
  SearchResult fromScratch() {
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

  // A vertex's distance with the robot's vertex: the lower of the overlay's and persistent label.
  double dist(ProductVertex x) const { return std::min(st.odist[x], L.dist[x]); }
  void olabel(ProductVertex x, double d, ProductVertex via) {
    if (st.odist[x] == kInf) st.otouched.push_back(x);
    st.odist[x] = d;
    st.onext[x] = via;
    st.oheap.push({d, x, static_cast<int>(x % S)});
  }
  // 3. The overlay: labels that fall through the robot's vertex, for this search only.
  void overlay() {
    if (!temp) return;
    for (const ProductVertex x : nodesOf(*temp)) {
      const auto [best, via] = bestOut(x, view.isGoal(x, q, costs) ? 0.0 : kInf, persistent());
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

  // 4. The path, along the next pointers (the overlay's where it is lower); drops the overlay.
  SearchResult readPath() {
    SearchResult r;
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
    count(r);
    return r;
  }

  // This search's counters and time into r.
  void count(SearchResult& r) const {
    r.settled = settled;
    r.relaxed = relaxed;
    r.cost_evaluations = costs.evaluations;
    r.nanoseconds =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count();
  }
};

template <GraphBackedView V>
SearchResult runIncremental(const V& view, const SearchQuery& q, SearchWorkspace& ws) {
  const auto t0 = std::chrono::steady_clock::now();
  checkQuery(view, q);
  const std::optional<VertexId> temp = view.graph().roadmap().temporaryVertex();
  // A goal at the robot's own vertex lives for one cycle: nothing to keep.
  if (q.goal && temp && *q.goal == *temp) return runBidirectional(view, q, ws, ZeroPotential{});
  // Costs that change every cycle (SearchQuery::costs_volatile) and labels not for these costs:
  // labels built now would be dropped at the next cycle, so it is answered from scratch alone
  // (no rebuild; the costs in one batch when the last from-scratch answer reached far:
  // volatile_batch_share; else lazily), and the kept labels wait for costs that last (they are
  // reset then, as after any move).
  IncrementalState& st = ws.kept<IncrementalState>();
  const IncrementalLabels& labels = st.labelsFor(q.goal);
  const std::uint32_t validity = view.graph().roadmap().validityEpoch();
  if (q.costs_volatile && (labels.epoch != view.graph().epoch() ||
                           (labels.validity != validity && labels.validity + 1 != validity))) {
    ++st.volatile_searches;
    const std::uint64_t filled =
        fillCostsIfFar(view.graph(), st, ws, false, st.volatile_batch_share);
    SearchResult r = runBidirectionalParallel(view, q, ws);
    st.reset_relaxed = r.relaxed;
    r.cost_evaluations += filled;
    r.from_scratch = true;
    r.nanoseconds =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
            .count();
    return r;
  }
  IncrementalRun<V> run(view, q, ws, t0);
  run.growLabels();
  // Another roadmap, view, epoch or goal: the labels start again from the goal set; otherwise
  // the new vertices are labelled.
  run.reset = run.needsReset();
  if (run.reset) {
    run.resetLabels();
  } else {
    if (run.validityBehind()) run.repairValidity();
    run.labelNewVertices();
  }
  run.L.known_vertices = run.regular;
  switch (run.scanToStartBound()) {
    case IncrementalRun<V>::Scan::kStuck: {  // no path, answered without scanning
      SearchResult r;
      run.count(r);
      return r;
    }
    case IncrementalRun<V>::Scan::kSpent:  // still rebuilding
      return run.fromScratch();
    case IncrementalRun<V>::Scan::kCovered:
      break;
  }
  run.L.building = false;
  run.overlay();
  return run.readPath();
}

}  // namespace strm::variants::engine
