#pragma once
// Shared pieces of the microbenchmarks: the families' learned models and test cases (built once
// per process — benchmark fixtures only, never in tests) and the edge-cost timing loop.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "core/roadmap_costs.hpp"
#include "core/task_model.hpp"
#include "experiments/families.hpp"

namespace strm::bench {

/// A family's test case with the model learned from its demonstrations (demo seed 0).
struct FamilyCase {
  const experiments::Family* family = nullptr;
  std::unique_ptr<core::TaskModel> model;
  std::unique_ptr<core::Scenario> scenario;
};

/// The case `seed` of family `name`; the model is learned on first use.
inline FamilyCase& familyCase(const std::string& name, long seed) {
  static std::map<std::pair<std::string, long>, FamilyCase> cache;
  static std::map<std::string, std::unique_ptr<core::TaskModel>> models;
  auto [it, fresh] = cache.try_emplace({name, seed});
  FamilyCase& c = it->second;
  if (!fresh) return c;
  c.family = &experiments::family(name);
  auto& model = models[name];
  if (!model)
    model = std::make_unique<core::TaskModel>(
        core::learnTaskModel(c.family->demonstrations(0), c.family->learn));
  c.model = std::make_unique<core::TaskModel>(*model);
  c.scenario = c.family->scenario(seed, c.family->scenario_settings);
  return c;
}

/// Edge line integrals, every step of an edge in turn, then the next edge: the moments fast path
/// (direct = false; O(m^2) per edge and step, no FK) or the direct quadrature (explicit phi and
/// p(q) at every node). Reports items/s (line integrals) and the label.
inline void edgeCostLoop(benchmark::State& state, const core::CostedRoadmap& g, bool direct,
                         const std::string& what) {
  const auto edges = static_cast<core::EdgeId>(g.roadmap().edgeCount());
  core::EdgeId e = 0;
  int s = 0;
  for (auto _ : state) {
    const double c = direct ? g.directLineIntegral(e, s) : g.computeLineIntegral(e, s);
    benchmark::DoNotOptimize(c);
    if (++s == g.states()) s = 0, e = (e + 1) % edges;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(what +
                 (direct ? ": direct (explicit phi at every node)" : ": moments (O(m^2) dot)"));
}

}  // namespace strm::bench
