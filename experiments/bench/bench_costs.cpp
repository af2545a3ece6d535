// Learned task costs on the real tasks (docs/design.md §3, §10): the state cost c_s three ways and
// the spatial edge's line integral by moments against the direct quadrature, on nav2d (d = 2, k =
// 2, n = 6: q, p - beacon, p - goal) and Baxter (d = 7, k = 3, n = 10) with models learned from the
// families' demonstrators. The roadmap is the family's (connection radius, 5 quadrature nodes,
// neighbour cap) over 1500 valid vertices drawn around the demonstrations, as biased sampling
// places them.
#include <benchmark/benchmark.h>

#include <random>

#include "core/edge_cost.hpp"
#include "experiments/bench/bench_util.hpp"

namespace {

using namespace strm;

struct CostInstance {
  bench::FamilyCase* c = nullptr;
  std::unique_ptr<core::CostedRoadmap> graph;
  core::Landmarks a;
  std::vector<core::Vec> phis;  ///< phi at every vertex, for the bare quadratic form
};

const char* kFamilyNames[2] = {"nav2d", "baxter"};

CostInstance& costInstance(int family) {
  static CostInstance instances[2];
  CostInstance& inst = instances[family];
  if (inst.graph) return inst;
  inst.c = family == 0 ? &bench::familyCase("nav2d", 1) : &bench::familyCase("baxter", 0);
  const experiments::Family& fam = *inst.c->family;
  const core::Environment& env = inst.c->scenario->environment();
  core::RoadmapSettings rs;
  rs.connection_radius = fam.planner.connection_radius;
  rs.quadrature_points = fam.planner.quadrature_points;
  rs.max_neighbors = fam.planner.max_neighbors;
  inst.graph = std::make_unique<core::CostedRoadmap>(env, *inst.c->model, rs);
  const core::DemoSet demos = fam.demonstrations(0);
  core::Rng rng(11 + family);
  std::normal_distribution<double> noise(0.0, family == 0 ? 0.3 : 0.08);
  for (int added = 0, tries = 0; added < 1500 && tries < 100000; ++tries) {
    const core::Demonstration& d = demos.demos[rng() % demos.demos.size()];
    core::Vec q = d.configurations.col(static_cast<Eigen::Index>(rng() % d.frames()));
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += noise(rng);
    if (inst.graph->addVertex(q)) ++added;
  }
  inst.a = inst.c->scenario->landmarks();
  inst.graph->setLandmarks(inst.a);
  const core::Roadmap& r = inst.graph->roadmap();
  for (core::VertexId v = 0; v < static_cast<core::VertexId>(r.vertexCount()); ++v) {
    const core::Vec& q = r.configuration(v);
    inst.phis.push_back(inst.c->model->features().phi(q, env.taskPoint(q), inst.a));
  }
  return inst;
}

/// c_s at one vertex, every step in turn, then the next vertex. Path 0: the bare quadratic form
/// c_s(phi) on a precomputed phi; 1: by the vertex's moments (what the planner does, no FK);
/// 2: direct, p(q) (FK for Baxter), phi and the quadratic form.
void BM_StateCost(benchmark::State& state) {
  CostInstance& inst = costInstance(static_cast<int>(state.range(0)));
  const int path = static_cast<int>(state.range(1));
  const core::TaskModel& model = *inst.c->model;
  const core::Environment& env = inst.c->scenario->environment();
  const core::CostedRoadmap& g = *inst.graph;
  const auto vertices = static_cast<core::VertexId>(inst.phis.size());
  core::VertexId v = 0;
  int s = 0;
  for (auto _ : state) {
    double c = 0;
    if (path == 0)
      c = model.stateCost(s, inst.phis[v]);
    else if (path == 1)
      c = g.computeVertexCost(v, s);
    else
      c = core::referenceStateCost(model, env, g.roadmap().configuration(v), inst.a, s);
    benchmark::DoNotOptimize(c);
    if (++s == model.states()) s = 0, v = (v + 1) % vertices;
  }
  state.SetItemsProcessed(state.iterations());
  static const char* kPaths[3] = {"quadratic form on phi", "moments (no FK)",
                                  "direct: p(q), phi, quadratic form"};
  state.SetLabel(std::string(kFamilyNames[state.range(0)]) +
                 ", n = " + std::to_string(model.featureDim()) + ": " + kPaths[path]);
}
BENCHMARK(BM_StateCost)->ArgNames({"family", "path"})->ArgsProduct({{0, 1}, {0, 1, 2}});

/// The spatial edge's line integral on the learned tasks (bench_search's BM_EdgeCost is the
/// same loop on the synthetic plane task).
void BM_EdgeCostTask(benchmark::State& state) {
  CostInstance& inst = costInstance(static_cast<int>(state.range(0)));
  const core::CostedRoadmap& g = *inst.graph;
  bench::edgeCostLoop(state, g, state.range(1) == 1,
                      std::string(kFamilyNames[state.range(0)]) + ", " +
                          std::to_string(g.roadmap().edgeCount()) + " edges, m = " +
                          std::to_string(inst.c->scenario->environment().dim() +
                                         inst.c->scenario->environment().pointDim()));
}
BENCHMARK(BM_EdgeCostTask)->ArgNames({"family", "direct"})->ArgsProduct({{0, 1}, {0, 1}});

/// An edge's packed quadrature moments (core::segmentMoments: the task point at each of the
/// roadmap's 5 nodes, an FK for Baxter), every edge of the instance in turn; items are edges.
/// alloc:1 takes the task point through taskPoint's returned Vec instead of taskPointTo: the
/// allocation per node that taskPointTo saves.
void BM_EdgeMoments(benchmark::State& state) {
  CostInstance& inst = costInstance(static_cast<int>(state.range(0)));
  const core::Roadmap& r = inst.graph->roadmap();
  const core::Environment& env = inst.c->scenario->environment();
  const core::QuadratureRule& rule = r.quadrature();
  const int d = env.dim(), m = d + env.pointDim();
  std::vector<double> out(static_cast<std::size_t>(core::packedMomentSize(m)));
  core::Vec q(d), x(m);
  core::EdgeId e = 0;
  for (auto _ : state) {
    const core::Vec& a = r.configuration(r.edge(e).a);
    const core::Vec& b = r.configuration(r.edge(e).b);
    if (state.range(1) == 0) {
      core::segmentMoments(env, a, b, rule, out.data());
    } else {
      std::fill(out.begin(), out.end(), 0.0);
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        q.noalias() = a + rule.nodes[k] * (b - a);
        x.head(d) = q;
        x.tail(env.pointDim()) = env.taskPoint(q);
        core::accumulateMoments(x, rule.weights[k], out.data());
      }
    }
    benchmark::DoNotOptimize(out.data());
    if (++e == r.edgeCount()) e = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(kFamilyNames[state.range(0)]) + ", " +
                 (state.range(1) == 0 ? "taskPointTo" : "taskPoint (a Vec per node)"));
}
BENCHMARK(BM_EdgeMoments)->ArgNames({"family", "alloc"})->ArgsProduct({{0, 1}, {0, 1}});

/// The batch fill (CostedRoadmap::evaluateAll, `incremental`'s re-evaluation after a landmark
/// move): every edge and vertex cost at every step, on one thread or two; items are cost entries.
void BM_EvaluateAll(benchmark::State& state) {
  CostInstance& inst = costInstance(static_cast<int>(state.range(0)));
  const core::CostedRoadmap& g = *inst.graph;
  core::detail::Worker worker;
  const bool two = state.range(1) == 2;
  for (auto _ : state) g.evaluateAll(two ? &worker : nullptr);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.costEntries()));
  state.SetLabel(std::string(kFamilyNames[state.range(0)]) + ", " +
                 std::to_string(g.costEntries()) + " entries");
}
BENCHMARK(BM_EvaluateAll)
    ->ArgNames({"family", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond);

/// Segmental k-means' emission matrix for one demonstration (demo seed 0's first): log N of every
/// frame under every state, a column at a time (TaskModel::logLikelihood) or a state's whole row at
/// once (logLikelihoods, what learning uses). Items are (frame, state).
void BM_Emissions(benchmark::State& state) {
  const int family = static_cast<int>(state.range(0));
  bench::FamilyCase& c = bench::familyCase(kFamilyNames[family], family == 0 ? 1 : 0);
  const core::TaskModel& model = *c.model;
  const core::Mat feats = c.family->demonstrations(0).featureMatrix(0);
  const bool batch = state.range(1) == 1;
  core::Mat log_em(model.states(), feats.cols());
  for (auto _ : state) {
    for (int s = 0; s < model.states(); ++s) {
      if (batch)
        log_em.row(s) = model.logLikelihoods(s, feats);
      else
        for (Eigen::Index t = 0; t < feats.cols(); ++t)
          log_em(s, t) = model.logLikelihood(s, feats.col(t));
    }
    benchmark::DoNotOptimize(log_em.data());
  }
  state.SetItemsProcessed(state.iterations() * log_em.size());
  state.SetLabel(std::string(kFamilyNames[family]) + ", " + std::to_string(feats.cols()) +
                 " frames x " + std::to_string(model.states()) + " states");
}
BENCHMARK(BM_Emissions)->ArgNames({"family", "batch"})->ArgsProduct({{0, 1}, {0, 1}});

/// The whole of learning a family's task model from its demonstrations (demo seed 0, generated
/// once outside the loop): what `strm learn --task NAME` and every sweep's first trial pay.
void BM_LearnTaskModel(benchmark::State& state) {
  const experiments::Family& fam = experiments::family(kFamilyNames[state.range(0)]);
  const core::DemoSet demos = fam.demonstrations(0);
  for (auto _ : state) benchmark::DoNotOptimize(core::learnTaskModel(demos, fam.learn));
  state.SetLabel(kFamilyNames[state.range(0)]);
}
BENCHMARK(BM_LearnTaskModel)->ArgNames({"family"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
