// One whole replanning cycle of the full planner or of `fast` (docs/design.md §7, §10, §14): expand
// (K samples around the guiding path), re-evaluate for the sensed landmarks, search from the
// robot's state to the end of the task. The planner is the registry's "full" variant composed by
// makePlanner on a family's test case with the family's settings (nav2d case 1, Baxter case 0),
// initialised once (untimed), warmed up for 3 cycles, then timed for a fixed number of cycles from
// the start configuration at step 0 (the longest search of a trial).
//
// BM_ReplanCycle arguments: family (0 = nav2d, 1 = baxter); moving (0 = the landmarks stay, costs
// stay cached; 1 = the first landmark alternates between two positions 0.05 apart in x every cycle,
// so every cycle re-evaluates all costs it touches, as in the cycle after the bowl or the beacon
// moved). With moving landmarks the family's move burst (PlannerSettings::move_samples) is off: in
// a trial it follows the one scripted move, here it would grow the roadmap by up to 100 vertices
// per cycle. variant: 0 = `full` (the paper's policies), 1 = `fast` (incremental search, lazy
// validity, analytic checker); with still landmarks `fast` repairs its kept labels every cycle,
// with moving ones it rebuilds them (a new cost epoch every cycle: its worst case).
//
// BM_ReplanCycleBySize: how a cycle's cost grows with the roadmap. The same cycle with still
// landmarks, the initial roadmap built with n0 = vertices (1000 to 20000; max_vertices raised to
// match, so K = 30 samples are still added every cycle), warmed up for 10 cycles (so `fast`'s
// kept labels are built). analysis/plot_cycle_scaling.py draws its JSON output and fits the
// slope of log(cycle time) against log(vertices).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "experiments/bench/bench_util.hpp"
#include "variants/registry.hpp"

namespace {

using namespace strm;

/// One cycle of `variant` on the family's case, timed `state`'s iterations; n0 = 0: the family's.
void replanCycle(benchmark::State& state, int family, bool moving, const char* variant, int n0,
                 int warm_cycles) {
  bench::FamilyCase& c =
      family == 0 ? bench::familyCase("nav2d", 1) : bench::familyCase("baxter", 0);
  const std::unique_ptr<core::Scenario> scenario =
      c.family->scenario(c.scenario->seed(), c.family->scenario_settings);
  variants::PlannerSettings settings = c.family->planner;
  if (moving) settings.move_samples = 0;
  if (n0 > 0) {
    settings.initial_samples = n0;
    settings.max_vertices = std::max(settings.max_vertices, n0 + 1000);
  }
  const std::unique_ptr<core::ReplanningPlanner> planner = variants::makePlanner(
      variants::namedVariant(variant), *c.model,
      scenario->planningEnvironment(variants::collisionBackend(variants::namedVariant(variant))),
      settings);
  core::Rng rng(5);
  const core::Vec start = scenario->start();
  const core::Landmarks a = scenario->landmarks();
  core::Landmarks b = a;
  b(0, 0) += 0.05;  // m for Baxter; nav2d world units
  planner->initialize(start, a, rng);
  for (int i = 0; i < warm_cycles; ++i) {
    core::CycleStats warm;
    planner->replan(start, 0, a, rng, warm);
  }
  double expand = 0, reevaluate = 0, search = 0, relaxed = 0, settled = 0, evals = 0, found = 0,
         scratch = 0;
  core::CycleStats last;
  bool flip = false;
  std::vector<double> cycle_ms;  // each iteration's wall time, for the median
  for (auto _ : state) {
    core::CycleStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    const core::Plan plan = planner->replan(start, 0, moving && (flip = !flip) ? b : a, rng, stats);
    benchmark::DoNotOptimize(plan.cost);
    cycle_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    expand += stats.expand_ms;
    reevaluate += stats.reevaluate_ms;
    search += stats.search_ms;
    relaxed += static_cast<double>(stats.relaxed);
    settled += static_cast<double>(stats.settled);
    evals += static_cast<double>(stats.cost_evaluations);
    found += plan.found ? 1.0 : 0.0;
    scratch += stats.search_from_scratch ? 1.0 : 0.0;
    last = stats;
  }
  using C = benchmark::Counter;
  std::sort(cycle_ms.begin(), cycle_ms.end());
  if (!cycle_ms.empty()) state.counters["median_ms"] = cycle_ms[cycle_ms.size() / 2];
  state.counters["expand_ms"] = C(expand, C::kAvgIterations);
  state.counters["reeval_us"] = C(reevaluate * 1e3, C::kAvgIterations);
  state.counters["search_ms"] = C(search, C::kAvgIterations);
  state.counters["relaxed"] = C(relaxed, C::kAvgIterations);
  state.counters["settled"] = C(settled, C::kAvgIterations);
  state.counters["evals"] = C(evals, C::kAvgIterations);
  state.counters["ns_per_arc"] = relaxed > 0 ? search * 1e6 / relaxed : 0.0;
  state.counters["found"] = C(found, C::kAvgIterations);
  // `fast`: share of the timed cycles answered from scratch while its kept labels were rebuilt.
  state.counters["from_scratch"] = C(scratch, C::kAvgIterations);
  state.counters["vertices"] = static_cast<double>(last.roadmap_vertices);
  state.counters["edges"] = static_cast<double>(last.roadmap_edges);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(variant) + ", " + (family == 0 ? "nav2d" : "baxter") +
                 ", S = " + std::to_string(planner->states()) +
                 (moving ? ", landmarks move every cycle" : ", landmarks still"));
}
void BM_ReplanCycle(benchmark::State& state) {
  replanCycle(state, static_cast<int>(state.range(0)), state.range(1) == 1,
              state.range(2) == 0 ? "full" : "fast", 0, 3);
}
void BM_ReplanCycleBySize(benchmark::State& state) {
  replanCycle(state, static_cast<int>(state.range(0)), false, state.range(1) == 0 ? "full" : "fast",
              static_cast<int>(state.range(2)), 10);
}
BENCHMARK(BM_ReplanCycle)
    ->ArgNames({"family", "moving", "variant"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Iterations(40)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_ReplanCycleBySize)
    ->ArgNames({"family", "variant", "vertices"})
    ->ArgsProduct({{0, 1}, {0, 1}, {1000, 2000, 5000, 10000, 20000}})
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);

}  // namespace
