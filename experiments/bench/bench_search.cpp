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

#include "core/roadmap_costs.hpp"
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
  std::uint32_t states = 0;
  double width = 0.0;  ///< the view's arcCostLowerBound
  bool isGoal(std::uint32_t u) const { return u % states == states - 1; }
};

ProductCsr& productCsr(int n, int states) {
  static std::map<std::pair<int, int>, ProductCsr> cache;
  auto [it, fresh] = cache.try_emplace({n, states});
  ProductCsr& g = it->second;
  if (!fresh) return g;
  Instance& inst = instance(n, states);
  const variants::CartesianView view(*inst.graph);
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
  g.start = view.startVertex(core::SearchQuery{.start = inst.start}, counter);
  g.states = static_cast<std::uint32_t>(states);
  g.width = core::arcCostLowerBound(view);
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
    search_ns +=
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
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

/// Edge line integrals at every step: moments fast path (arg 0) or direct quadrature (arg 1). The
/// same loop on the learned nav2d and Baxter tasks is BM_EdgeCostTask (bench_costs.cpp).
void BM_EdgeCost(benchmark::State& state) {
  bench::edgeCostLoop(state, *instance(5000, 20).graph, state.range(0) == 1,
                      "plane, 3 nodes, m = 4");
}
BENCHMARK(BM_EdgeCost)->ArgName("direct")->Arg(0)->Arg(1);

}  // namespace
