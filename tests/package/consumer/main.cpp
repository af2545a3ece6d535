// A program outside strm's tree, built against the installed package (tests/package/): learns a
// task model from a demonstrations file and plans one nav2d query, as `strm plan --policy dijkstra
// --model MODEL` does (same roadmap: the case's start plus 1000 uniform valid samples, eps = W/12).
// usage: strm_consumer DEMOS.json MODEL_OUT.json [SEED]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>

#include <strm/core/demonstration.hpp>
#include <strm/core/roadmap_costs.hpp>
#include <strm/core/search.hpp>
#include <strm/core/task_model.hpp>
#include <strm/environments/nav2d/nav2d.hpp>
#include <strm/variants/registry.hpp>

int main(int argc, char** argv) try {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: strm_consumer DEMOS.json MODEL_OUT.json [SEED]\n");
    return 2;
  }
  namespace core = strm::core;
  namespace nav2d = strm::environments::nav2d;
  const long seed = argc == 4 ? std::atol(argv[3]) : 1;

  // Learn: the demonstrations file (strm-demos JSON) with nav2d's learning settings.
  const core::DemoSet demos = core::loadDemoSet(argv[1]);
  const core::TaskModel model = core::learnTaskModel(demos, nav2d::learnSettings());
  model.save(argv[2]);
  std::printf("learned %d states over %d features from %zu demonstrations\n", model.states(),
              model.featureDim(), demos.demos.size());

  // Plan: nav2d case `seed`, a roadmap of its start and 1000 valid uniform samples.
  const auto scenario = nav2d::makeScenario(nav2d::Params{}, seed);
  const core::Environment& env = scenario->environment();
  core::RoadmapSettings rs;
  rs.connection_radius = (env.upperBounds()[0] - env.lowerBounds()[0]) / 12.0;
  core::CostedRoadmap graph(env, model, rs);
  const auto start = graph.addVertex(scenario->start());
  if (!start) throw core::InputError("the start configuration is invalid");
  core::Rng rng(static_cast<std::uint64_t>(seed) * 7919u + 17u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const long samples = 1000;
  long added = 0;
  for (long attempt = 0; added < samples && attempt < 100 * (samples + 1); ++attempt) {
    core::Vec q(env.dim());
    for (int k = 0; k < q.size(); ++k)
      q[k] = env.lowerBounds()[k] + u(rng) * (env.upperBounds()[k] - env.lowerBounds()[k]);
    if (graph.addVertex(q)) ++added;
  }
  graph.setLandmarks(scenario->landmarks());
  core::SearchWorkspace workspace;
  const core::SearchResult r = strm::variants::runSearch(
      "dijkstra", "cartesian", graph, core::SearchQuery{.start = *start}, workspace);
  std::printf("nav2d seed %ld: roadmap %zu vertices, %zu edges\n", seed,
              graph.roadmap().vertexCount(), graph.roadmap().edgeCount());
  if (!r.found || !std::isfinite(r.cost)) {
    std::printf("no finite plan\n");
    return 1;
  }
  std::printf("plan cost %.6f, %zu points\n", r.cost, r.path.size());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "strm_consumer: %s\n", e.what());
  return 2;
}
