// Search policies on fixed seeded roadmaps (DESIGN §10): ns per relaxed product arc, settled
// vertices and cost evaluations, for the Cartesian view of the plane world (unit square, 16 disc
// obstacles, synthetic S-state loop task), N in {1k, 5k, 20k} and S in {20, 50}; plus edge cost
// evaluation by the moments fast path against the direct quadrature.
//
// Arguments: policy index (dijkstra, bidijkstra, bidijkstra-par, biastar), N, S, goal (0 = any
// vertex at S-1, 1 = a given vertex), cache (0 = warm: costs cached from an earlier search; 1 =
// cold: landmarks change before every search, as in a replanning cycle).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "core/roadmap_costs.hpp"
#include "core/search.hpp"
#include "environments/plane/plane.hpp"
#include "experiments/bench/bench_util.hpp"
#include "variants/search/registry.hpp"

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

/// Edge line integrals at every step: moments fast path (arg 0) or direct quadrature (arg 1). The
/// same loop on the learned nav2d and Baxter tasks is BM_EdgeCostTask (bench_costs.cpp).
void BM_EdgeCost(benchmark::State& state) {
  bench::edgeCostLoop(state, *instance(5000, 20).graph, state.range(0) == 1,
                      "plane, 3 nodes, m = 4");
}
BENCHMARK(BM_EdgeCost)->ArgName("direct")->Arg(0)->Arg(1);

}  // namespace
