// Search policies on fixed seeded roadmaps (docs/design.md §10): ns per relaxed product arc,
// settled vertices and cost evaluations, for the Cartesian view of the plane world (unit square, 16
// disc obstacles, synthetic S-state loop task), N in {1k, 5k, 20k} and S in {20, 50}; plus edge
// cost evaluation by the moments fast path against the direct quadrature; and the same search by
// textbook code on the materialised graph (BM_SearchReference).
//
// Arguments: policy index (dijkstra, bidijkstra, bidijkstra-par, biastar), N, S, goal (0 = any
// vertex at S-1, 1 = a given vertex), cache (0 = warm: costs cached from an earlier search; 1 =
// cold: landmarks change before every search, as in a replanning cycle).
#include <benchmark/benchmark.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths_no_color_map.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/detail/worker.hpp"
#include "core/replanning_planner.hpp"
#include "core/roadmap_costs.hpp"
#include "core/scenario.hpp"
#include "core/search.hpp"
#include "environments/plane/plane.hpp"
#include "experiments/bench/bench_util.hpp"
#include "variants/registry.hpp"
#include "variants/view/cartesian.hpp"

namespace {

using namespace strm;

struct Instance {
  std::unique_ptr<environments::plane::PlaneWorld> world;
  std::unique_ptr<core::TaskModel> model;
  std::unique_ptr<core::CostedRoadmap> graph;
  core::Landmarks a, b;  ///< two landmark sets 0.02 apart
  core::VertexId start = 0, goal = 0;
};

/// Built once per (N, S) and kept for the process (benchmark fixtures only; never in tests).
Instance& instance(int n, int states) {
  static std::map<std::pair<int, int>, Instance> cache;
  auto [it, fresh] = cache.try_emplace({n, states});
  Instance& inst = it->second;
  if (!fresh) return inst;
  core::Rng rng(20140914 + n);
  inst.world = std::make_unique<environments::plane::PlaneWorld>(
      environments::plane::randomDiscs(rng, 16, 0.02, 0.06));
  inst.model =
      std::make_unique<core::TaskModel>(environments::plane::syntheticTaskModel(states, rng));
  core::RoadmapSettings rs;
  rs.connection_radius = std::sqrt(14.0 / (std::numbers::pi * n));  // ~14 neighbours on average
  rs.quadrature_points = 3;
  inst.graph = std::make_unique<core::CostedRoadmap>(*inst.world, *inst.model, rs);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int added = 0; added < n;) {
    core::Vec q(2);
    q << u(rng), u(rng);
    if (inst.graph->addVertex(q)) ++added;
  }
  inst.a.resize(2, 1);
  inst.a << 0.5, 0.5;
  inst.b = inst.a;
  inst.b(0, 0) += 0.02;
  inst.graph->setLandmarks(inst.a);
  core::Vec s(2);
  s << 0.5, 0.2;  // where the synthetic loop starts and ends
  inst.start = *inst.graph->roadmap().nearest(s);
  s << 0.45, 0.22;
  inst.goal = *inst.graph->roadmap().nearest(s);
  return inst;
}

void BM_Search(benchmark::State& state) {
  const std::string policy = variants::searchPolicyNames()[state.range(0)];
  Instance& inst = instance(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  core::SearchQuery q{.start = inst.start};
  if (state.range(3) == 1) q.goal = inst.goal;
  const bool cold = state.range(4) == 1;
  core::SearchWorkspace ws;
  variants::runSearch(policy, "cartesian", *inst.graph, q, ws);  // warm up caches and workspace
  double settled = 0, relaxed = 0, evals = 0, search_ns = 0;
  bool flip = false;
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      inst.graph->setLandmarks((flip = !flip) ? inst.b : inst.a);
      state.ResumeTiming();
    }
    const core::SearchResult r = variants::runSearch(policy, "cartesian", *inst.graph, q, ws);
    benchmark::DoNotOptimize(r.cost);
    settled += static_cast<double>(r.settled);
    relaxed += static_cast<double>(r.relaxed);
    evals += static_cast<double>(r.cost_evaluations);
    search_ns += static_cast<double>(r.nanoseconds);
  }
  inst.graph->setLandmarks(inst.a);
  using C = benchmark::Counter;
  state.counters["settled"] = C(settled, C::kAvgIterations);
  state.counters["relaxed"] = C(relaxed, C::kAvgIterations);
  state.counters["evals"] = C(evals, C::kAvgIterations);
  state.counters["ns_per_arc"] = relaxed > 0 ? search_ns / relaxed : 0.0;
  state.SetLabel(policy + (q.goal ? "/given-goal" : "/any-goal") + (cold ? "/cold" : "/warm"));
}
BENCHMARK(BM_Search)
    ->ArgNames({"policy", "N", "S", "goal", "cold"})
    ->ArgsProduct({{0, 1, 2, 3}, {1000, 5000, 20000}, {20, 50}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.1);

/// The same search (BM_Search's Cartesian view, any goal, warm) done by textbook code on the
/// product graph materialised once as a compressed sparse row graph with its costs: what a plain
/// Dijkstra costs per relaxed arc on these graphs and this machine, a floor the implicit view's
/// search can be held to (it evaluates and caches costs lazily, checks motions, keeps parents and
/// prefetches; this does none of that). impl 0: core's FrontierQueue in key order (a radix heap);
/// 1: the same queue in buckets of the view's least arc cost (what `dijkstra` uses); 2: the Boost
/// Graph Library's dijkstra_shortest_paths_no_color_map (a 4-ary heap with decrease-key), stopped
/// by its visitor at the first goal it examines.
struct ProductCsr {
  std::vector<std::uint32_t> first;  ///< arcs of u: [first[u], first[u + 1])
  std::vector<std::uint32_t> to;
  std::vector<double> cost;
  core::ProductVertex start = 0;
  core::ProductVertex goal = core::kNoProductVertex;  ///< none: any vertex at the last step
  std::uint32_t states = 0;
  double width = 0.0;  ///< the view's arcCostLowerBound
  bool isGoal(std::uint32_t u) const {
    return goal == core::kNoProductVertex ? u % states == states - 1 : u == goal;
  }
};

/// Nanoseconds of wall time since t0.
double nanosSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
}

/// The Cartesian view of `graph` materialised with every cost under its current landmarks (every
/// product vertex's arcs, reachable from the query's start or not), the query's start and goal.
ProductCsr csrOf(const core::CostedRoadmap& graph, const core::SearchQuery& query) {
  ProductCsr g;
  const variants::CartesianView view(graph);
  core::CostCounter counter;
  const auto size = static_cast<std::uint32_t>(view.productSize());
  g.first.reserve(size + 1);
  g.first.push_back(0);
  for (std::uint32_t u = 0; u < size; ++u) {
    view.forEachOut(u, counter, [&](core::ProductVertex w, int, auto&& cost) {
      const double c = cost();
      if (!std::isfinite(c)) return;  // an invalid motion is no arc
      g.to.push_back(w);
      g.cost.push_back(c);
    });
    g.first.push_back(static_cast<std::uint32_t>(g.to.size()));
  }
  g.start = view.startVertex(query, counter);
  if (query.goal)
    g.goal = *query.goal * static_cast<core::ProductVertex>(graph.states()) +
             static_cast<core::ProductVertex>(graph.states() - 1);
  g.states = static_cast<std::uint32_t>(graph.states());
  g.width = core::arcCostLowerBound(view);
  return g;
}

ProductCsr& productCsr(int n, int states) {
  static std::map<std::pair<int, int>, ProductCsr> cache;
  auto [it, fresh] = cache.try_emplace({n, states});
  ProductCsr& g = it->second;
  if (!fresh) return g;
  const Instance& inst = instance(n, states);
  g = csrOf(*inst.graph, core::SearchQuery{.start = inst.start});
  return g;
}

/// Dijkstra over `g` with its frontier in `queue` set to `width` (FrontierQueue::setWidth), until
/// no key left is below the cheapest goal settled. Adds to relaxed and settled; returns the goal's
/// distance.
double csrDijkstra(const ProductCsr& g, double width, core::detail::FrontierQueue& queue,
                   std::vector<double>& dist, std::vector<std::uint32_t>& touched,
                   std::uint64_t& relaxed, std::uint64_t& settled) {
  for (std::uint32_t v : touched) dist[v] = core::detail::kInf;
  touched.clear();
  queue.clear();
  queue.setWidth(width);
  dist[g.start] = 0.0;
  touched.push_back(g.start);
  queue.push({0.0, g.start, 0});
  double best = core::detail::kInf;
  while (!queue.empty()) {
    const core::detail::HeapEntry e = queue.top();
    if (queue.floor() >= best) break;
    queue.pop();
    if (e.key != dist[e.id]) continue;  // stale
    ++settled;
    if (g.isGoal(e.id)) {
      best = std::min(best, e.key);
      continue;
    }
    for (std::uint32_t i = g.first[e.id]; i < g.first[e.id + 1]; ++i) {
      ++relaxed;
      const std::uint32_t w = g.to[i];
      const double d = e.key + g.cost[i];
      if (d < dist[w]) {
        if (dist[w] == core::detail::kInf) touched.push_back(w);
        dist[w] = d;
        queue.push({d, w, 0});
      }
    }
  }
  return best;
}

/// `g` with every arc reversed, searched from g's goal towards its start (g must have a goal).
ProductCsr reversed(const ProductCsr& g) {
  ProductCsr r;
  const std::size_t size = g.first.size() - 1;
  r.first.assign(size + 1, 0);
  for (std::uint32_t w : g.to) ++r.first[w + 1];
  for (std::size_t v = 0; v < size; ++v) r.first[v + 1] += r.first[v];
  r.to.resize(g.to.size());
  r.cost.resize(g.cost.size());
  std::vector<std::uint32_t> fill(r.first.begin(), r.first.end() - 1);
  for (std::uint32_t u = 0; u < size; ++u)
    for (std::uint32_t i = g.first[u]; i < g.first[u + 1]; ++i) {
      const std::uint32_t at = fill[g.to[i]]++;
      r.to[at] = u;
      r.cost[at] = g.cost[i];
    }
  r.start = g.goal;
  r.goal = g.start;
  r.states = g.states;
  r.width = g.width;
  return r;
}

/// One side of csrBidirectional: its frontier and labels.
struct CsrSide {
  core::detail::FrontierQueue queue;
  std::vector<double> dist;
  std::vector<std::uint32_t> touched;
};

/// Textbook bidirectional Dijkstra: forward over `fg` from its start, backward over `bg` (its
/// reverse) from fg's goal, strictly alternating, frontiers in buckets of the least arc cost;
/// stops when the two frontiers' floors sum to at least mu, the best meeting found (exact: a
/// shorter path would hold a vertex below both floors). Adds to relaxed and settled; returns mu.
double csrBidirectional(const ProductCsr& fg, const ProductCsr& bg, CsrSide& f, CsrSide& b,
                        std::uint64_t& relaxed, std::uint64_t& settled) {
  const auto reset = [](const ProductCsr& g, CsrSide& side) {
    for (std::uint32_t v : side.touched) side.dist[v] = core::detail::kInf;
    side.touched.clear();
    side.queue.clear();
    side.queue.setWidth(g.width);
    side.dist[g.start] = 0.0;
    side.touched.push_back(g.start);
    side.queue.push({0.0, g.start, 0});
  };
  reset(fg, f);
  reset(bg, b);
  double mu = fg.start == bg.start ? 0.0 : core::detail::kInf;
  bool forward = true;
  while (!f.queue.empty() && !b.queue.empty()) {
    f.queue.top();
    b.queue.top();
    if (f.queue.floor() + b.queue.floor() >= mu) break;
    CsrSide& side = forward ? f : b;
    const CsrSide& other = forward ? b : f;
    const ProductCsr& g = forward ? fg : bg;
    forward = !forward;
    const core::detail::HeapEntry e = side.queue.top();
    side.queue.pop();
    if (e.key != side.dist[e.id]) continue;  // stale
    ++settled;
    for (std::uint32_t i = g.first[e.id]; i < g.first[e.id + 1]; ++i) {
      ++relaxed;
      const std::uint32_t w = g.to[i];
      const double d = e.key + g.cost[i];
      if (d < side.dist[w]) {
        if (side.dist[w] == core::detail::kInf) side.touched.push_back(w);
        side.dist[w] = d;
        side.queue.push({d, w, 0});
        mu = std::min(mu, d + other.dist[w]);
      }
    }
  }
  return mu;
}

void BM_SearchReference(benchmark::State& state) {
  const int impl = static_cast<int>(state.range(0));
  const ProductCsr& g =
      productCsr(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  const std::size_t size = g.first.size() - 1;
  std::uint64_t relaxed = 0, settled = 0;
  double search_ns = 0.0, cost = 0.0;
  const auto timed = [&](auto&& search) {
    const auto t0 = std::chrono::steady_clock::now();
    cost = search();
    search_ns += nanosSince(t0);
    benchmark::DoNotOptimize(cost);
  };
  if (impl < 2) {
    core::detail::FrontierQueue queue;
    std::vector<double> dist(size, core::detail::kInf);
    std::vector<std::uint32_t> touched;
    const double width = impl == 1 ? g.width : 0.0;
    for (auto _ : state)
      timed([&] { return csrDijkstra(g, width, queue, dist, touched, relaxed, settled); });
  } else {
    using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
                                                     boost::property<boost::edge_weight_t, double>>;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
    arcs.reserve(g.to.size());
    for (std::uint32_t u = 0; u < size; ++u)
      for (std::uint32_t i = g.first[u]; i < g.first[u + 1]; ++i) arcs.emplace_back(u, g.to[i]);
    const Graph bg(boost::edges_are_sorted, arcs.begin(), arcs.end(), g.cost.begin(), size);
    std::vector<double> dist(size);
    std::vector<std::size_t> parent(size);
    struct Reached {
      double cost;
    };
    struct Visitor : boost::default_dijkstra_visitor {
      const ProductCsr* g;
      const std::vector<double>* dist;
      std::uint64_t *relaxed, *settled;
      void examine_vertex(std::size_t u, const Graph&) {
        ++*settled;
        if (g->isGoal(static_cast<std::uint32_t>(u))) throw Reached{(*dist)[u]};
      }
      void examine_edge(boost::graph_traits<Graph>::edge_descriptor, const Graph&) { ++*relaxed; }
    };
    Visitor visitor;
    visitor.g = &g;
    visitor.dist = &dist;
    visitor.relaxed = &relaxed;
    visitor.settled = &settled;
    for (auto _ : state)
      timed([&] {
        try {
          boost::dijkstra_shortest_paths_no_color_map(
              bg, g.start,
              boost::distance_map(dist.data()).predecessor_map(parent.data()).visitor(visitor));
        } catch (const Reached& r) {
          return r.cost;
        }
        return core::detail::kInf;
      });
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["relaxed"] = static_cast<double>(relaxed) / n;
  state.counters["settled"] = static_cast<double>(settled) / n;
  state.counters["cost"] = cost;
  state.counters["ns_per_arc"] = relaxed > 0 ? search_ns / static_cast<double>(relaxed) : 0.0;
  state.SetLabel(impl == 0 ? "csr/key-order" : impl == 1 ? "csr/buckets" : "bgl");
}
BENCHMARK(BM_SearchReference)
    ->ArgNames({"impl", "N", "S"})
    ->ArgsProduct({{0, 1, 2}, {1000, 5000, 20000}, {20, 50}})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.1);

/// The search after nav2d's beacon jumps (the paper's scenario), on a planner's own roadmap: case
/// 1's `full` planner grown at the start, cycle by cycle, to its max_vertices, then rebuilt as a
/// costed roadmap from the same vertices; the beacon jumps as when the robot, on the guiding path,
/// enters the trigger step; the query starts there and ends at the best final vertex for the new
/// beacon. Every cost changed, so any exact search is a search from scratch: what the from-scratch
/// answer costs when it is done by textbook code (a floor for `fast`'s jump cycle,
/// docs/design.md §17) beside strm's searches. impl 0: the textbook bucket Dijkstra
/// (BM_SearchReference impl 1) on the graph materialised with the new costs (not timed: a floor
/// that pays nothing for costs); 1: CostedRoadmap::evaluateAll on two threads, every new cost
/// (what `fast` pays before its from-scratch answer); 2-4: `dijkstra`, `bidijkstra-par`,
/// `biastar` with the new costs evaluated lazily (the landmark alternates before each search); 5:
/// the textbook bidirectional Dijkstra on one thread on the materialised graph, costs not timed.
/// impl 0 also reports what per-step potentials could prune: the sum over the remaining steps of
/// biastar's bounds (step_bounds) and of each step's least state cost over the roadmap's vertices
/// for the new beacon (step_minima), beside the path's cost.
struct MoveInstance {
  std::unique_ptr<core::Scenario> scenario;
  std::unique_ptr<core::CostedRoadmap> graph;
  core::Landmarks before, after;
  core::SearchQuery query;
};

MoveInstance& moveInstance() {
  static MoveInstance inst;
  if (inst.graph) return inst;
  bench::FamilyCase& c = bench::familyCase("nav2d", 1);
  inst.scenario = c.family->scenario(c.scenario->seed(), c.family->scenario_settings);
  const variants::VariantSpec full = variants::namedVariant("full");
  const core::Environment& env =
      inst.scenario->planningEnvironment(variants::collisionBackend(full));
  const variants::PlannerSettings& settings = c.family->planner;
  const std::unique_ptr<core::ReplanningPlanner> planner =
      variants::makePlanner(full, *c.model, env, settings);
  core::Rng rng(5);
  const core::Vec start = inst.scenario->start();
  inst.before = inst.scenario->landmarks();
  planner->initialize(start, inst.before, rng);
  core::CycleStats stats;
  for (int i = 0; i < 1000 && stats.roadmap_vertices < settings.max_vertices; ++i) {
    stats = {};
    planner->replan(start, 0, inst.before, rng, stats);
  }
  std::vector<core::Vec> vertices;
  std::vector<std::pair<int, int>> edges;
  planner->roadmapSnapshot(vertices, edges);
  core::RoadmapSettings rs;
  rs.connection_radius = settings.connection_radius;
  rs.quadrature_points = settings.quadrature_points;
  rs.max_neighbors = settings.max_neighbors;
  rs.connection = settings.connection;
  rs.connect_k = settings.connect_k;
  inst.graph = std::make_unique<core::CostedRoadmap>(env, *c.model, rs);
  for (const core::Vec& q : vertices) inst.graph->addVertex(q);
  const std::vector<core::Vec> guide = planner->guidingPath();
  const int S = inst.graph->states();
  int step = 0;
  while (step < S && !inst.scenario->landmarksMoved()) {
    inst.scenario->advance(guide.at(static_cast<std::size_t>(step)), step, S, 0.0);
    if (!inst.scenario->landmarksMoved()) ++step;
  }
  inst.after = inst.scenario->landmarks();
  inst.graph->setLandmarks(inst.after);
  inst.query = core::SearchQuery{.start = *inst.graph->roadmap().nearest(guide.at(step)),
                                 .start_step = step};
  // The goal: of the last step's vertices the start reaches, the one with the least state cost
  // (the planner's best final vertex).
  const ProductCsr g = csrOf(*inst.graph, inst.query);
  std::vector<char> seen(g.first.size() - 1, 0);
  std::vector<std::uint32_t> open{static_cast<std::uint32_t>(g.start)};
  seen[g.start] = 1;
  core::CostCounter counter;
  double least = core::detail::kInf;
  while (!open.empty()) {
    const std::uint32_t u = open.back();
    open.pop_back();
    if (g.isGoal(u)) {
      const auto v = static_cast<core::VertexId>(u / g.states);
      const double cost = inst.graph->temporalCost(v, S - 1, counter);
      if (cost < least) least = cost, inst.query.goal = v;
    }
    for (std::uint32_t i = g.first[u]; i < g.first[u + 1]; ++i)
      if (!seen[g.to[i]]) seen[g.to[i]] = 1, open.push_back(g.to[i]);
  }
  return inst;
}

void BM_LandmarkMoveSearch(benchmark::State& state) {
  const int impl = static_cast<int>(state.range(0));
  MoveInstance& inst = moveInstance();
  core::CostedRoadmap& graph = *inst.graph;
  std::uint64_t relaxed = 0, settled = 0;
  double ns = 0.0, cost = 0.0;
  if (impl == 0) {
    graph.setLandmarks(inst.after);
    // How much of the path's cost per-step bounds account for: biastar's (landmark-free) and,
    // for the new beacon, each remaining step's least state cost over every roadmap vertex.
    const variants::CartesianView view(graph);
    core::CostCounter counter;
    double bounds = 0.0, minima = 0.0;
    for (int s = inst.query.start_step + 1; s < graph.states(); ++s) {
      double least = core::detail::kInf;
      for (std::size_t v = 0; v < graph.roadmap().vertexCount(); ++v)
        least = std::min(least, graph.temporalCost(static_cast<core::VertexId>(v), s, counter));
      bounds += view.stepLowerBound(s);
      minima += least;
    }
    state.counters["step_bounds"] = bounds;
    state.counters["step_minima"] = minima;
    const ProductCsr g = csrOf(graph, inst.query);
    core::detail::FrontierQueue queue;
    std::vector<double> dist(g.first.size() - 1, core::detail::kInf);
    std::vector<std::uint32_t> touched;
    for (auto _ : state) {
      const auto t0 = std::chrono::steady_clock::now();
      cost = csrDijkstra(g, g.width, queue, dist, touched, relaxed, settled);
      ns += nanosSince(t0);
      benchmark::DoNotOptimize(cost);
    }
  } else if (impl == 5) {
    graph.setLandmarks(inst.after);
    const ProductCsr g = csrOf(graph, inst.query);
    const ProductCsr r = reversed(g);
    CsrSide f, b;
    f.dist.assign(g.first.size() - 1, core::detail::kInf);
    b.dist = f.dist;
    for (auto _ : state) {
      const auto t0 = std::chrono::steady_clock::now();
      cost = csrBidirectional(g, r, f, b, relaxed, settled);
      ns += nanosSince(t0);
      benchmark::DoNotOptimize(cost);
    }
  } else if (impl == 1) {
    core::detail::Worker worker;
    bool flip = false;
    for (auto _ : state) {
      state.PauseTiming();
      graph.setLandmarks((flip = !flip) ? inst.before : inst.after);
      state.ResumeTiming();
      const auto t0 = std::chrono::steady_clock::now();
      graph.evaluateAll(&worker);
      ns += nanosSince(t0);
    }
    state.counters["entries"] = static_cast<double>(graph.costEntries());
  } else {
    const std::string policy = impl == 2 ? "dijkstra" : impl == 3 ? "bidijkstra-par" : "biastar";
    core::SearchWorkspace ws;
    for (auto _ : state) {
      state.PauseTiming();
      graph.setLandmarks(inst.before);
      graph.setLandmarks(inst.after);
      state.ResumeTiming();
      const core::SearchResult r = variants::runSearch(policy, "cartesian", graph, inst.query, ws);
      benchmark::DoNotOptimize(r.cost);
      cost = r.cost;
      relaxed += r.relaxed;
      settled += r.settled;
      ns += static_cast<double>(r.nanoseconds);
    }
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["ms"] = ns / n * 1e-6;
  state.counters["relaxed"] = static_cast<double>(relaxed) / n;
  state.counters["settled"] = static_cast<double>(settled) / n;
  state.counters["ns_per_arc"] = relaxed > 0 ? ns / static_cast<double>(relaxed) : 0.0;
  state.counters["cost"] = cost;
  state.counters["start_step"] = inst.query.start_step;
  state.counters["vertices"] = static_cast<double>(graph.roadmap().vertexCount());
  state.counters["edges"] = static_cast<double>(graph.roadmap().edgeCount());
  const char* names[] = {"textbook/buckets", "evaluate-all/2-threads", "dijkstra", "bidijkstra-par",
                         "biastar",          "textbook/bidirectional"};
  state.SetLabel(names[impl]);
}
BENCHMARK(BM_LandmarkMoveSearch)
    ->ArgName("impl")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

/// Edge line integrals at every step: moments fast path (arg 0) or direct quadrature (arg 1). The
/// same loop on the learned nav2d and Baxter tasks is BM_EdgeCostTask (bench_costs.cpp).
void BM_EdgeCost(benchmark::State& state) {
  bench::edgeCostLoop(state, *instance(5000, 20).graph, state.range(0) == 1,
                      "plane, 3 nodes, m = 4");
}
BENCHMARK(BM_EdgeCost)->ArgName("direct")->Arg(0)->Arg(1);

}  // namespace
