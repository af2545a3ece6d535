#pragma once
// Product graphs of the spatial roadmap and the temporal roadmap (paper §IV-A, Fig. 4;
// docs/design.md §4), walked implicitly: a view enumerates the out- and in-arcs of a product vertex
// on demand and never materialises the graph. Concrete views live in variants/view/.
#include <concepts>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string_view>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/roadmap.hpp"
#include "core/roadmap_costs.hpp"

namespace strm::core {

/// Product vertex (v, s) packed as v * S + s (S = number of time steps), so the ids of one
/// configuration's time steps are adjacent and growing the roadmap never renumbers.
using ProductVertex = std::uint32_t;
inline constexpr ProductVertex kNoProductVertex = std::numeric_limits<ProductVertex>::max();

/// A product vertex unpacked: spatial roadmap vertex and time step.
struct PathPoint {
  VertexId vertex;
  int step;
  friend bool operator==(const PathPoint&, const PathPoint&) = default;
};

/// Start and goal of a search (docs/design.md §3): start at (start, start_step) — (q_start, 0) for
/// a fresh plan, the robot's current (q, s) when replanning; the view maps it to its product
/// vertex. Goal either the given vertex at step S-1, or (no goal) any vertex at step S-1, a virtual
/// sink.
struct SearchQuery {
  VertexId start = 0;
  int start_step = 0;                           ///< 0 <= start_step < S
  std::optional<VertexId> goal = std::nullopt;  ///< nothing = any vertex at the last step
  /// A hint from the planner: the costs (or, with moving obstacles, the edges' validity) changed
  /// in this cycle and the one before, so labels kept for the next cycle would likely be dropped
  /// unused. Policies that
  /// keep nothing ignore it; no answer depends on it.
  bool costs_volatile = false;
};

/// The cost of an arc whose motion may not be checked yet (lazy validity; docs/design.md §14), as a
/// view hands it to a search: calling it gives the cost, +inf for an invalid motion (checked
/// first); `unchecked()` is the cost the arc has if its motion is valid, `valid()` checks the
/// motion (once per edge: the roadmap remembers). A search that compares unchecked() first checks
/// only the arcs that would improve a label (arcCostUnchecked, arcValid), where calling it checks
/// every arc the search considers (on Baxter, ~100 a vertex).
template <class Cost, class Valid>
struct ArcCost {
  Cost unchecked;
  Valid valid;
  double operator()() const {
    return valid() ? unchecked() : std::numeric_limits<double>::infinity();
  }
};
// Spelled out for compilers without C++20's deduction for aggregates (clang 14).
template <class Cost, class Valid>
ArcCost(Cost, Valid) -> ArcCost<Cost, Valid>;

/// True and the arc's cost if its view can read it without computing anything (a cached cost);
/// false otherwise (a plain cost thunk: always). `cost` is the cost arcCostUnchecked would give.
template <class C>
bool arcCostCached(C&& cost, double& c) {
  if constexpr (requires { cost.cached(c); })
    return cost.cached(c);
  else
    return false;
}

/// The cost a view's arc has if its motion is valid (a plain cost thunk: its cost).
template <class C>
double arcCostUnchecked(C&& cost) {
  if constexpr (requires { cost.unchecked(); })
    return cost.unchecked();
  else
    return cost();
}
/// Whether a view's arc is valid, checking it if not known yet (a plain cost thunk: always; its
/// cost already says +inf for an invalid motion).
template <class C>
bool arcValid(C&& cost) {
  if constexpr (requires { cost.valid(); })
    return cost.valid();
  else
    return true;
}

/// The cost a scan compares for an arc, if there is one to compare: its cached cost, read whether
/// or not the arc is `open` (could improve its target) when kReadCached, so that a warm scan has
/// no branch on `open`; otherwise, for an open arc only, arcCostUnchecked (which may evaluate).
/// False: the arc is not open and its cost was not read.
template <bool kReadCached, class C>
[[gnu::always_inline]] inline bool scanCost(C&& cost, bool open, double& c) {
  if (!kReadCached || !arcCostCached(cost, c)) [[unlikely]] {
    if (!open) return false;
    c = arcCostUnchecked(cost);
  }
  return true;
}

/// An arc along roadmap edge e of `graph` that costs `cost()` if its motion is valid (ArcCost).
template <class Cost>
auto edgeArc(const CostedRoadmap& graph, EdgeId e, Cost cost) {
  return ArcCost{std::move(cost), [&graph, e] { return graph.edgeValid(e); }};
}
/// The spatial arc along edge e at step s (its line integral - log a_ss), an ArcCost that can
/// also read a cached cost (arcCostCached).
struct SpatialArc {
  const CostedRoadmap* graph;
  EdgeId e;
  int s;
  CostCounter* counter;
  double unchecked() const { return graph->spatialCostUnchecked(e, s, *counter); }
  bool valid() const { return graph->edgeValid(e); }
  bool cached(double& c) const { return graph->cachedSpatialCost(e, s, c); }
  double operator()() const {
    return valid() ? unchecked() : std::numeric_limits<double>::infinity();
  }
};
inline SpatialArc spatialArc(const CostedRoadmap& graph, EdgeId e, int s, CostCounter& counter) {
  return {&graph, e, s, &counter};
}
/// The temporal arc (v, s) -> (v, s+1), s + 1 < S (its cost c_{s+1}(q_v) - log a_{s,s+1}); always
/// valid, and can read a cached cost (arcCostCached).
struct TemporalArc {
  const CostedRoadmap* graph;
  VertexId v;
  int s;
  CostCounter* counter;
  double operator()() const { return graph->temporalCost(v, s, *counter); }
  bool cached(double& c) const { return graph->cachedTemporalCost(v, s, c); }
};
inline TemporalArc temporalArc(const CostedRoadmap& graph, VertexId v, int s,
                               CostCounter& counter) {
  return {&graph, v, s, &counter};
}

/// The view's lower bound on every arc's cost (ProductView's optional arcCostLowerBound), 0 if it
/// states none.
template <class V>
double arcCostLowerBound(const V& view) {
  if constexpr (requires { view.arcCostLowerBound(); })
    return view.arcCostLowerBound();
  else
    return 0.0;
}

namespace detail {
/// Archetypes used only to state the concept (unevaluated).
struct ArcVisitorArchetype {
  /// (target product vertex, target step, thunk returning the arc cost; calling it may evaluate)
  template <class Cost>
  void operator()(ProductVertex, int, Cost&&) const;
};
struct GoalVisitorArchetype {
  void operator()(ProductVertex) const;
};
struct CostThunkArchetype {
  double operator()() const;
};
}  // namespace detail

/// A product view: an implicit directed graph over product vertices with non-negative arc costs.
///
/// - `forEachOut(u, counter, f)` calls f(w, step(w), cost) for every arc u -> w; `forEachIn(u,
///   counter, f)` calls f(w, step(w), cost) for every arc w -> u (for backward search). `cost()` is
///   a cheap callable that returns the arc's cost, evaluating (lazily, adding to `counter`) only
///   if it is called: searches skip arcs they cannot improve before asking.
/// - `startVertex(query, counter)`: the product vertex where the query's search starts.
/// - `forEachGoal(query, counter, f)`: every goal product vertex (backward sources, distance 0);
///   `isGoal(u, query, counter)` agrees with it.
/// - Optional `prefetchOut(u, f)` / `prefetchIn(u, f)`: a hint that forEachOut / forEachIn(u) is
///   about to run; starts loading the arcs' cost caches and calls f(w) for every arc's target w so
///   the search can start loading its labels (the arc loop is bound by memory latency: this lets
///   the loads of all arcs overlap). `prefetchVertex(u, stage)`: a hint that u is likely to be
///   relaxed soon; stage 0 starts loading what locates u's arcs, stage 1 (may read what stage 0
///   loaded) the arcs themselves. None may change any result; searches call them when present.
/// - Optional `arcCostLowerBound()`: a lower bound >= 0 on the cost of every arc of the view (0 if
///   none is known), which lets a search without potentials settle its frontier in buckets of
///   that width (core/detail/search_state.hpp, FrontierQueue).
/// - `stepLowerBound(k)`, 1 <= k < S: a lower bound on the cost of any arc that enters step k from
///   step k-1, used for admissible potentials when `kStepMonotone` (steps never decrease along an
///   arc and every start-to-goal path crosses each step once).
template <class V>
concept ProductView = requires(const V& view, ProductVertex u, int k, const SearchQuery& query,
                               CostCounter& counter, detail::ArcVisitorArchetype arcs,
                               detail::GoalVisitorArchetype goals) {
  { V::kName } -> std::convertible_to<std::string_view>;
  { V::kStepMonotone } -> std::convertible_to<bool>;
  { view.states() } -> std::same_as<int>;
  { view.productSize() } -> std::same_as<std::size_t>;
  { view.startVertex(query, counter) } -> std::same_as<ProductVertex>;
  { view.isGoal(u, query, counter) } -> std::same_as<bool>;
  { view.stepLowerBound(k) } -> std::same_as<double>;
  view.forEachGoal(query, counter, goals);
  view.forEachOut(u, counter, arcs);
  view.forEachIn(u, counter, arcs);
};

namespace detail {
/// A declaration-only view that models ProductView, to state the search-policy concept.
struct ProductViewArchetype {
  static constexpr std::string_view kName = "archetype";
  static constexpr bool kStepMonotone = true;
  int states() const;
  std::size_t productSize() const;
  ProductVertex startVertex(const SearchQuery&, CostCounter&) const;
  bool isGoal(ProductVertex, const SearchQuery&, CostCounter&) const;
  double stepLowerBound(int) const;
  template <class F>
  void forEachGoal(const SearchQuery&, CostCounter&, F&&) const;
  template <class F>
  void forEachOut(ProductVertex, CostCounter&, F&&) const;
  template <class F>
  void forEachIn(ProductVertex, CostCounter&, F&&) const;
};
static_assert(ProductView<ProductViewArchetype>);

struct TargetVisitorArchetype {
  void operator()(ProductVertex) const;
};
}  // namespace detail

/// Views that implement the optional prefetch hints (see ProductView).
template <class V>
concept PrefetchingView = ProductView<V> &&
    requires(const V& view, ProductVertex u, int k, detail::TargetVisitorArchetype targets) {
  view.prefetchOut(u, targets);
  view.prefetchIn(u, targets);
  view.prefetchVertex(u, k);
};

/// The part of a product graph reachable from the start, materialised (for tests, --dump-graph).
struct MaterialisedGraph {
  ProductVertex start = kNoProductVertex;
  std::vector<ProductVertex> vertices;  ///< reached, in breadth-first order (start first)
  std::vector<ProductVertex> goals;     ///< reached goal vertices
  std::vector<std::tuple<ProductVertex, ProductVertex, double>> arcs;  ///< (from, to, cost)
};

/// Breadth-first enumeration of every arc reachable from the query's start, evaluating every cost.
template <ProductView V>
MaterialisedGraph materialise(const V& view, const SearchQuery& query, CostCounter& counter) {
  MaterialisedGraph g;
  g.start = view.startVertex(query, counter);
  std::unordered_set<ProductVertex> seen{g.start};
  std::deque<ProductVertex> queue{g.start};
  while (!queue.empty()) {
    const ProductVertex u = queue.front();
    queue.pop_front();
    g.vertices.push_back(u);
    if (view.isGoal(u, query, counter)) g.goals.push_back(u);
    view.forEachOut(u, counter, [&](ProductVertex w, int, auto&& cost) {
      const double c = cost();
      if (c == std::numeric_limits<double>::infinity()) return;  // a blocked arc is no arc
      g.arcs.emplace_back(u, w, c);
      if (seen.insert(w).second) queue.push_back(w);
    });
  }
  return g;
}

}  // namespace strm::core
