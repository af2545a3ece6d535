// strm plan: one search on a scenario's roadmap with a chosen search policy and product view
// (docs/design.md §4, §5); --dump-graph writes the materialised product graph and the query so that
// an independent solver can check the result.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "core/demonstration.hpp"
#include "core/roadmap_costs.hpp"
#include "core/search.hpp"
#include "core/task_model.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "environments/plane/plane.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/params.hpp"
#include "variants/registry.hpp"

namespace strm::cli {

namespace {

/// What a plan needs: world, start, landmarks and a task model (owned here).
struct PlanProblem {
  std::unique_ptr<core::Scenario> scenario;  ///< nav2d
  std::unique_ptr<environments::plane::PlaneWorld> plane;
  const core::Environment* env = nullptr;
  core::Vec start;
  core::Landmarks landmarks;
  std::unique_ptr<core::TaskModel> model;
};

PlanProblem makeProblem(const std::string& family, long seed, const Args& args) {
  PlanProblem p;
  if (family == "nav2d") {
    const environments::nav2d::Params params;
    p.scenario = environments::nav2d::makeScenario(params, seed);
    p.env = &p.scenario->environment();
    p.start = p.scenario->start();
    p.landmarks = p.scenario->landmarks();
    if (args.given("model")) {
      p.model = std::make_unique<core::TaskModel>(core::TaskModel::load(args.str("model")));
    } else {
      core::LearnSettings ls = environments::nav2d::learnSettings();
      if (args.given("states")) ls.states = static_cast<int>(args.integer("states", 2, 10000));
      const core::DemoSet demos = environments::nav2d::makeDemonstrations(
          params, static_cast<long>(args.integer("demo-seed", 0, experiments::kMaxSeed)));
      p.model = std::make_unique<core::TaskModel>(core::learnTaskModel(demos, ls));
    }
  } else if (family == "plane") {
    // The small built-in world: unit square, 12 discs, a synthetic S-state loop task.
    core::Rng rng(static_cast<std::uint64_t>(seed));
    p.plane = std::make_unique<environments::plane::PlaneWorld>(
        environments::plane::randomDiscs(rng, 12, 0.02, 0.06));
    p.env = p.plane.get();
    const int states =
        args.given("states") ? static_cast<int>(args.integer("states", 2, 10000)) : 10;
    p.model = std::make_unique<core::TaskModel>(
        args.given("model") ? core::TaskModel::load(args.str("model"))
                            : environments::plane::syntheticTaskModel(states, rng));
    p.start = core::Vec(2);
    p.start << 0.5, 0.2;
    p.landmarks = core::Landmarks(2, 1);
    p.landmarks << 0.5, 0.5;
  } else {
    throw core::InputError("unknown --scenario '" + family + "' (known: nav2d, plane)");
  }
  return p;
}

/// The names of `registry`'s policies on axis `axis`, joined by `sep`.
std::string choicesOf(const variants::Registry& registry, const char* axis, const char* sep) {
  std::string out;
  for (const variants::PolicyInfo& p : registry.axis(axis)->choices)
    out += (out.empty() ? "" : sep) + p.name;
  return out;
}

void declarePlanOptions(Args& args, const variants::Registry& registry) {
  args.option("scenario", "NAME", "scenario family: nav2d, or plane (small built-in world)",
              "nav2d")
      .option("seed", "N", "scenario seed (world, landmarks) and roadmap sampling seed", "1")
      .option("policy", "NAME", "search policy: " + choicesOf(registry, "search", ", "),
              "bidijkstra-par")
      .option("view", "NAME", "product view: " + choicesOf(registry, "view", ", "), "cartesian")
      .option("samples", "N", "valid uniform samples in the roadmap (besides the start)", "1000")
      .option("radius", "EPS",
              "connection radius eps (configuration units; default: W/12 for "
              "nav2d, 0.08 for plane)")
      .option("states", "S", "HMM states when learning (default: the family's)")
      .option("model", "FILE", "a task model (strm learn) instead of learning")
      .option("demo-seed", "N", "seed of the demonstrations the model is learned from", "1")
      .option("goal-vertex", "ID", "plan to this roadmap vertex at step S-1 (default: any vertex)")
      .option("dump-graph", "DIR", "write edges.csv and query.json to DIR");
}

/// What the command line asks for, every value checked before any work.
struct PlanRequest {
  std::string family, policy, view;
  long seed = 1, samples = 0;
};

PlanRequest readPlanRequest(const Args& args, const variants::Registry& registry) {
  PlanRequest r;
  r.family = args.str("scenario");
  r.seed = static_cast<long>(args.integer("seed", 0, experiments::kMaxSeed));
  r.policy = args.str("policy");
  r.view = args.str("view");
  r.samples = static_cast<long>(args.integer("samples", 0, 10000000));
  if (args.given("states")) (void)args.integer("states", 2, 10000);
  if (args.given("demo-seed")) (void)args.integer("demo-seed", 0, experiments::kMaxSeed);
  if (args.given("radius") && !(args.number("radius") > 0.0))
    throw core::InputError("--radius must be positive, got " + args.str("radius"));
  if (args.given("dump-graph")) checkFolder(args.str("dump-graph"));
  const auto known = [&](const char* axis, const std::string& name) {
    for (const variants::PolicyInfo& p : registry.axis(axis)->choices)
      if (p.name == name) return true;
    return false;
  };
  if (!known("search", r.policy))
    throw core::InputError("unknown --policy '" + r.policy +
                           "' (known: " + choicesOf(registry, "search", ", ") + ")");
  if (!known("view", r.view))
    throw core::InputError("unknown --view '" + r.view +
                           "' (known: " + choicesOf(registry, "view", ", ") + ")");
  return r;
}

/// The problem's start plus `samples` valid uniform samples, joined within eps (--radius, else
/// W/12 for nav2d and 0.08 for plane), with the problem's landmarks set. Returns the start's id.
core::VertexId buildRoadmap(const PlanProblem& p, const PlanRequest& r,
                            core::CostedRoadmap& graph) {
  const auto start = graph.addVertex(p.start);
  if (!start) throw core::InputError("the scenario's start configuration is invalid");
  core::Rng rng(static_cast<std::uint64_t>(r.seed) * 7919u + 17u);
  const core::Vec& lo = p.env->lowerBounds();
  const core::Vec& hi = p.env->upperBounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long added = 0;
  for (long attempt = 0; added < r.samples && attempt < 100 * (r.samples + 1); ++attempt) {
    core::Vec q(p.env->dim());
    for (int k = 0; k < q.size(); ++k) q[k] = lo[k] + u(rng) * (hi[k] - lo[k]);
    if (graph.addVertex(q)) ++added;
  }
  graph.setLandmarks(p.landmarks);
  return *start;
}

core::RoadmapSettings roadmapSettings(const Args& args, const PlanProblem& p,
                                      const PlanRequest& r) {
  core::RoadmapSettings rs;
  const double width = p.env->upperBounds()[0] - p.env->lowerBounds()[0];
  rs.connection_radius =
      args.given("radius") ? args.number("radius") : (r.family == "plane" ? 0.08 : width / 12.0);
  // Product vertices are 32-bit ids v*S+s: refuse a roadmap too large for them as bad input.
  if (static_cast<std::uint64_t>(r.samples + 1) * static_cast<std::uint64_t>(p.model->states()) >
      std::uint64_t{0xFFFFFFFFu})
    throw core::InputError("--samples " + std::to_string(r.samples) + " x " +
                           std::to_string(p.model->states()) +
                           " states is more product vertices than 32-bit ids hold (4294967295)");
  return rs;
}

/// From the start at step 0 to --goal-vertex at step S-1, or to any vertex there.
core::SearchQuery makeQuery(const Args& args, const core::CostedRoadmap& graph,
                            core::VertexId start) {
  core::SearchQuery query{.start = start};
  if (args.given("goal-vertex")) {
    const long g = static_cast<long>(args.integer("goal-vertex", 0, 0xFFFFFFFFL));
    if (g < 0 || g >= static_cast<long>(graph.roadmap().vertexCount()))
      throw core::InputError("--goal-vertex " + std::to_string(g) +
                             " is not a roadmap vertex (0.." +
                             std::to_string(graph.roadmap().vertexCount() - 1) + ")");
    query.goal = static_cast<core::VertexId>(g);
  }
  return query;
}

void printResult(const PlanRequest& req, const core::CostedRoadmap& graph, double radius,
                 const core::SearchResult& r) {
  std::printf("%s seed %ld: roadmap %zu vertices, %zu edges (eps %.4g), S = %d\n",
              req.family.c_str(), req.seed, graph.roadmap().vertexCount(),
              graph.roadmap().edgeCount(), radius, graph.states());
  std::printf("%s on %s: %s", req.policy.c_str(), req.view.c_str(), r.found ? "found" : "no path");
  if (r.found) std::printf(", cost %.6f, %zu points", r.cost, r.path.size());
  std::printf("\nsettled %llu, relaxed %llu, cost evaluations %llu, %.3f ms\n",
              static_cast<unsigned long long>(r.settled),
              static_cast<unsigned long long>(r.relaxed),
              static_cast<unsigned long long>(r.cost_evaluations), r.nanoseconds * 1e-6);
}

/// --dump-graph: DIR/edges.csv (every arc of the view reachable from the start) and
/// DIR/query.json (start, goals, cost, path, policy, view, states).
void dumpGraph(const std::filesystem::path& dir, const variants::Registry& registry,
               const PlanRequest& req, const core::CostedRoadmap& graph,
               const core::SearchQuery& query, const core::SearchResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError("cannot create --dump-graph " + dir.string());
  core::CostCounter counter;
  const core::MaterialisedGraph m = registry.materialise(req.view, graph, query, counter);
  std::ofstream edges(dir / "edges.csv");
  if (!edges) throw core::InputError("cannot write " + (dir / "edges.csv").string());
  edges << "from,to,cost\n";
  char line[96];
  for (const auto& [from, to, cost] : m.arcs) {
    std::snprintf(line, sizeof line, "%u,%u,%.17g\n", from, to, cost);
    edges << line;
  }
  const auto S = static_cast<core::ProductVertex>(graph.states());
  nlohmann::json j;
  j["start"] = m.start;
  j["goals"] = m.goals;
  j["cost"] = r.found ? nlohmann::json(r.cost) : nlohmann::json(nullptr);
  std::vector<core::ProductVertex> path;
  for (const core::PathPoint& pt : r.path)
    path.push_back(pt.vertex * S + static_cast<core::ProductVertex>(pt.step));
  j["path"] = path;
  j["policy"] = req.policy;
  j["view"] = req.view;
  j["states"] = graph.states();
  std::ofstream(dir / "query.json") << j.dump(1) << "\n";
  std::printf("wrote %s/edges.csv (%zu arcs) and query.json\n", dir.string().c_str(),
              m.arcs.size());
}

}  // namespace

int cmdPlan(int argc, char** argv, const variants::Registry& registry) {
  Args args("plan",
            "[--scenario nav2d|plane] [--seed N] [--policy P] [--view V] [--samples N] "
            "[--dump-graph DIR]",
            "Builds a roadmap of the scenario's start plus N uniform valid samples, learns (or "
            "loads) the task model,\nand searches once from (start, 0) to the last step with the "
            "chosen policy and product view.\n--dump-graph DIR writes DIR/edges.csv (from,to,cost: "
            "every arc of the product graph reachable\nfrom the start, product ids v*S+s) and "
            "DIR/query.json ({start, goals, cost, path, policy, view}).");
  declarePlanOptions(args, registry);
  if (!args.parse(argc, argv)) return 0;
  const PlanRequest req = readPlanRequest(args, registry);
  PlanProblem p = makeProblem(req.family, req.seed, args);
  const core::RoadmapSettings rs = roadmapSettings(args, p, req);
  core::CostedRoadmap graph(*p.env, *p.model, rs);
  const core::VertexId start = buildRoadmap(p, req, graph);
  const core::SearchQuery query = makeQuery(args, graph, start);
  core::SearchWorkspace ws;
  const core::SearchResult r = registry.search(req.policy, req.view, graph, query, ws);
  printResult(req, graph, rs.connection_radius, r);
  if (args.given("dump-graph")) dumpGraph(args.str("dump-graph"), registry, req, graph, query, r);
  return 0;
}

}  // namespace strm::cli
