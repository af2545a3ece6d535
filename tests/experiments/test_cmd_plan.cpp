// strm plan --dump-graph: the dumped product graph and query are consistent, and the reported cost
// is the BGL shortest path of the dumped graph.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/cli/commands.hpp"
#include "tests/support/search_fixtures.hpp"

namespace strm::cli {
namespace {

int runCli(std::vector<std::string> words) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return run(static_cast<int>(argv.size()), argv.data());
}

core::MaterialisedGraph readDump(const std::filesystem::path& dir, nlohmann::json& query) {
  std::ifstream q(dir / "query.json");
  query = nlohmann::json::parse(q);
  core::MaterialisedGraph g;
  g.start = query["start"].get<core::ProductVertex>();
  g.goals = query["goals"].get<std::vector<core::ProductVertex>>();
  std::ifstream csv(dir / "edges.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "from,to,cost");
  std::unordered_set<core::ProductVertex> seen;
  auto note = [&](core::ProductVertex v) {
    if (seen.insert(v).second) g.vertices.push_back(v);
  };
  note(g.start);
  for (core::ProductVertex v : g.goals) note(v);
  while (std::getline(csv, line)) {
    std::istringstream in(line);
    core::ProductVertex from = 0, to = 0;
    double cost = 0;
    char comma = 0;
    in >> from >> comma >> to >> comma >> cost;
    note(from);
    note(to);
    g.arcs.emplace_back(from, to, cost);
  }
  return g;
}

TEST(CmdPlan, DumpedGraphReproducesTheReportedOptimumForEveryPolicyAndView) {
  const std::filesystem::path root =
      std::filesystem::path(STRM_BINARY_DIR) / "test-output" / "cmd_plan";
  for (const char* view : {"cartesian", "tensor", "spatial-only"}) {
    for (const char* policy : {"dijkstra", "bidijkstra", "bidijkstra-par", "biastar"}) {
      const auto dir = root / (std::string(view) + "-" + policy);
      ASSERT_EQ(runCli({"strm", "plan", "--scenario", "plane", "--seed", "4", "--samples", "150",
                        "--states", "6", "--radius", "0.12", "--policy", policy, "--view", view,
                        "--dump-graph", dir.string()}),
                0);
      nlohmann::json q;
      const core::MaterialisedGraph g = readDump(dir, q);
      EXPECT_EQ(q["policy"], policy);
      EXPECT_EQ(q["view"], view);
      const double want = testing::bglShortest(g);
      ASSERT_TRUE(std::isfinite(want));
      ASSERT_FALSE(q["cost"].is_null());
      EXPECT_TRUE(testing::relClose(q["cost"].get<double>(), want, 1e-12)) << view << " " << policy;
      std::vector<core::PathPoint> path;
      const int S = q["states"].get<int>();
      for (core::ProductVertex id : q["path"].get<std::vector<core::ProductVertex>>())
        path.push_back({id / static_cast<core::ProductVertex>(S), static_cast<int>(id % S)});
      EXPECT_TRUE(testing::relClose(testing::pathCost(g, path, S), want, 1e-12));
    }
  }
}

TEST(CmdPlan, UnknownPolicyViewOrGoalIsAOneLineInputError) {
  EXPECT_EQ(runCli({"strm", "plan", "--scenario", "plane", "--policy", "astar"}), 2);
  EXPECT_EQ(runCli({"strm", "plan", "--scenario", "plane", "--view", "kron"}), 2);
  EXPECT_EQ(
      runCli({"strm", "plan", "--scenario", "plane", "--samples", "10", "--goal-vertex", "99"}), 2);
  EXPECT_EQ(runCli({"strm", "plan", "--scenario", "moon"}), 2);
}

}  // namespace
}  // namespace strm::cli
