// The cell-map revalidation's price (docs/design.md §18): building a nav2d roadmap (plain
// Roadmap, k-nearest connection, 15 neighbours) with and without the map against its size, with
// the map's memory and entries as counters, and one update of 4 moved discs through the map
// against the scan of every edge that `lazy` makes.
#include <benchmark/benchmark.h>

#include <random>

#include "experiments/bench/bench_util.hpp"

namespace {

using namespace strm;

core::RoadmapSettings cellSettings(core::Revalidation r) {
  core::RoadmapSettings rs;
  rs.connection = core::Connection::kKNearest;
  rs.connect_k = 15;
  rs.connection_radius = 0.5;
  rs.quadrature_points = 1;
  rs.revalidation = r;
  rs.obstacle_margin = 0.1;
  return rs;
}

std::unique_ptr<core::Roadmap> buildRoadmap(const core::Environment& env, core::Revalidation r,
                                            int vertices) {
  auto rm = std::make_unique<core::Roadmap>(env, cellSettings(r));
  rm->reserve(static_cast<std::size_t>(vertices), static_cast<std::size_t>(vertices) * 15);
  core::Rng rng(5);
  std::uniform_real_distribution<double> unit(0.0, 10.0);
  while (rm->vertexCount() < static_cast<std::size_t>(vertices)) {
    core::Vec q(2);
    q << unit(rng), unit(rng);
    rm->addVertex(q);
  }
  return rm;
}

core::Balls discs(double shift) {
  core::Balls b;
  b.centres.resize(2, 4);
  b.centres << 3.0 + shift, 4.5, 6.0, 5.0 - shift, 3.0, 6.0 + shift, 4.0, 5.0;
  b.radii = {0.35, 0.35, 0.35, 0.35};
  return b;
}

void BM_RoadmapBuild(benchmark::State& state) {
  const auto r = static_cast<core::Revalidation>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const core::Environment& env = bench::familyCase("nav2d", 1).scenario->environment();
  std::size_t bytes = 0, entries = 0, edges = 0;
  for (auto _ : state) {
    auto rm = buildRoadmap(env, r, n);
    bytes = rm->cellMapBytes();
    entries = rm->cellEntries();
    edges = rm->edgeCount();
    benchmark::DoNotOptimize(rm);
  }
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["cell_map_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["cell_entries"] = static_cast<double>(entries);
}
BENCHMARK(BM_RoadmapBuild)
    ->ArgsProduct({{static_cast<int>(core::Revalidation::kStatic),
                    static_cast<int>(core::Revalidation::kCellMap)},
                   {1000, 2000, 5000, 10000, 20000}})
    ->Unit(benchmark::kMillisecond);

void BM_ObstacleUpdate(benchmark::State& state) {
  const auto r = static_cast<core::Revalidation>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const core::Environment& env = bench::familyCase("nav2d", 1).scenario->environment();
  auto rm = buildRoadmap(env, r, n);
  double shift = 0.0;
  std::size_t marked = 0;
  for (auto _ : state) {
    shift = shift > 0.5 ? 0.0 : shift + 0.02;  // each update moves every disc 2 cm
    marked = rm->setMovingObstacles(discs(shift));
  }
  state.counters["edges_marked"] = static_cast<double>(marked);
}
BENCHMARK(BM_ObstacleUpdate)
    ->ArgsProduct({{static_cast<int>(core::Revalidation::kLazy),
                    static_cast<int>(core::Revalidation::kCellMap)},
                   {1000, 2000, 5000, 10000, 20000}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
