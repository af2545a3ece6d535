#include "experiments/spec.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "core/json_io.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "experiments/build_info.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/schema.hpp"
#include "experiments/trial.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {
namespace {

const char* kValid = R"({"scenario": "nav2d", "seeds": [1, 2], "variants": ["full",
  {"name": "mine", "search": "biastar", "view": "tensor"}],
  "params": {"n0": 300, "clock": "fixed", "deadline_ms": 200, "max_neighbors": 12,
             "guide_vertices": true}, "sweep": {"n0": [100, 200]}})";

TEST(Spec, EveryShippedSpecSaysWhichSeedSetItUsesAndReproduceHasTheReportCounts) {
  const std::string dir = std::string(STRM_SOURCE_DIR) + "/experiments/specs";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    ++n;
    const std::string path = e.path().string();
    const auto raw = core::json_io::parse(core::json_io::readFile(path), path);
    EXPECT_TRUE(raw.contains("seed_set")) << path << " does not say which seeds it uses";
    const Spec s = loadSpec(path);
    EXPECT_EQ(s.seed_set, "report") << path;  // every shipped spec reports (docs/design.md §12)
  }
  EXPECT_GE(n, 7);
  // strm reproduce --full: at least 50 nav2d cases with the paper's placement (20 with the
  // clear-loop one, the comparison), 30 Baxter cases per row.
  EXPECT_GE(loadSpec(dir + "/nav2d.json").seeds.size(), 50u);
  EXPECT_GE(loadSpec(dir + "/nav2d-clear-loop.json").seeds.size(), 20u);
  EXPECT_EQ(loadSpec(dir + "/nav2d.json").scenario_settings.nav2d_placement, Nav2dPlacement::paper);
  // Ours, fast, on the same 50 cases (the nav2d table's second row).
  const Spec nav2d = loadSpec(dir + "/nav2d.json"), nav2d_fast = loadSpec(dir + "/nav2d-fast.json");
  EXPECT_EQ(nav2d_fast.seeds, nav2d.seeds);
  ASSERT_EQ(nav2d_fast.variants.size(), 1u);
  EXPECT_EQ(nav2d_fast.variants[0].name, "fast");
  EXPECT_EQ(nav2d_fast.scenario_settings.nav2d_placement, Nav2dPlacement::paper);
  EXPECT_EQ(loadSpec(dir + "/nav2d-clear-loop.json").scenario_settings.nav2d_placement,
            Nav2dPlacement::clear_loop);
  const Spec fig9 = loadSpec(dir + "/fig9.json");
  EXPECT_GE(fig9.seeds.size(), 30u);
  EXPECT_EQ(fig9.variants.size(), 6u);  // Fig. 9's five rows and ours, `fast`
  EXPECT_EQ(fig9.variants.back().name, "fast");
}

TEST(Spec, ParsesAValidSpecAndAppliesOverridesOnTheFamilyDefaults) {
  const Spec s = parseSpec(kValid, "spec.json", "spec");
  EXPECT_EQ(s.name, "spec");
  EXPECT_EQ(s.seeds, (std::vector<long>{1, 2}));
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[1].search, "biastar");
  EXPECT_EQ(s.variants[1].view, "tensor");
  EXPECT_EQ(s.variants[1].sampling, "biased");  // unspecified axes come from "full"
  EXPECT_EQ(s.planner.initial_samples, 300);
  EXPECT_EQ(s.planner.max_neighbors, 12);
  EXPECT_TRUE(s.planner.guide_vertices);  // nav2d's default is off
  // The resolved spec (meta.json) carries both, and reads back the same.
  const Spec again = parseSpec(s.source_json, "meta.json", "spec");
  EXPECT_EQ(again.planner.max_neighbors, 12);
  EXPECT_TRUE(again.planner.guide_vertices);
  EXPECT_EQ(s.executor.clock, core::ClockKind::fixed);
  EXPECT_DOUBLE_EQ(s.executor.deadline, 0.2);
  EXPECT_EQ(s.n0_sweep, (std::vector<int>{100, 200}));
  EXPECT_EQ(s.output, "results/runs/spec");
}

TEST(Spec, ASlowdownAxisUnderTheScaledClockNestsInsideN0AndNamesItsTrials) {
  const Spec s = parseSpec(R"({"scenario": "nav2d", "seeds": [1, 2], "variants": ["full", "fast"],
    "params": {"clock": "scaled", "connection": "knearest", "connect_k": 9},
    "sweep": {"n0": [100, 200], "slowdown": [1, 2.5, 16]}})",
                           "spec.json", "spec");
  EXPECT_EQ(s.executor.clock, core::ClockKind::scaled);
  EXPECT_EQ(s.planner.connection, core::Connection::kKNearest);
  EXPECT_EQ(s.planner.connect_k, 9);
  EXPECT_EQ(s.slowdown_sweep, (std::vector<double>{1, 2.5, 16}));
  const std::vector<GridTrial> grid = expandGrid(s);
  ASSERT_EQ(grid.size(), 2u * 2u * 3u * 2u);
  // variants x n0 x slowdown x seeds, in that order.
  EXPECT_EQ(grid[1].seed, 2);
  EXPECT_EQ(grid[2].slowdown, 2.5);
  EXPECT_EQ(grid[6].n0, 200);
  EXPECT_EQ(grid[12].variant->name, "fast");
  EXPECT_EQ(trialName(grid[3]), "full seed 2 n0 100 slowdown 2.5");
  // The resolved spec keeps both axes.
  const Spec again = parseSpec(s.source_json, "meta.json", "spec");
  EXPECT_EQ(again.slowdown_sweep, s.slowdown_sweep);
  EXPECT_EQ(again.n0_sweep, s.n0_sweep);
  EXPECT_EQ(again.planner.connection, core::Connection::kKNearest);
  // Without the axis the name has no slowdown part.
  const Spec plain = parseSpec(kValid, "spec.json", "spec");
  EXPECT_EQ(trialName(expandGrid(plain)[0]), "full seed 1 n0 100");
}

TEST(Spec, AParameterAxisRunsEveryVariantAtEachPointOfTheProductAndLabelsItsTrials) {
  const Spec s = parseSpec(R"({"scenario": "nav2d", "seeds": [1, 2], "variants": ["full", "fast"],
    "params": {"clock": "fixed", "landmark_motion": "random-walk", "landmark_speed": 0.7},
    "sweep": {"n0": [100, 200], "landmark_speed": [0.1, 0.4],
              "landmark_motion": ["constant-velocity", "sinusoid"]}})",
                           "spec.json", "spec");
  ASSERT_EQ(s.param_sweep.size(), 2u);
  EXPECT_EQ(s.param_sweep[0].name, "landmark_motion");  // the spec's object, read in key order
  EXPECT_EQ(s.param_sweep[1].values, (std::vector<double>{0.1, 0.4}));
  const auto points = paramPoints(s);
  ASSERT_EQ(points.size(), 4u);  // the last axis varies fastest
  EXPECT_EQ(points[1][1], 0.4);
  EXPECT_EQ(pointLabel(s, points[3]), " landmark_motion=sinusoid landmark_speed=0.4");
  // A point's settings are the spec's with the point's values; the axis overrides "params".
  const TrialSettings at = settingsAt(s, points[2]);
  EXPECT_EQ(at.scenario.landmark_motion, core::MotionKind::kSinusoid);
  EXPECT_DOUBLE_EQ(at.scenario.landmark_speed, 0.1);
  EXPECT_EQ(at.executor.clock, core::ClockKind::fixed);
  EXPECT_DOUBLE_EQ(s.scenario_settings.landmark_speed, 0.7);
  EXPECT_FALSE(sweepsLearning(s));
  // variants x points x n0 x seeds; every trial of a point carries its label.
  const std::vector<GridTrial> grid = expandGrid(s);
  ASSERT_EQ(grid.size(), 2u * 4u * 2u * 2u);
  EXPECT_EQ(grid[4].point, 1u);
  EXPECT_EQ(grid[4].name, "full landmark_motion=constant-velocity landmark_speed=0.4");
  EXPECT_EQ(trialName(grid[5]),
            "full landmark_motion=constant-velocity landmark_speed=0.4 seed 2 n0 100");
  EXPECT_EQ(grid[16].variant->name, "fast");
  EXPECT_EQ(grid[16].point, 0u);
  // The resolved spec keeps the axes, spelt as in "params".
  const Spec again = parseSpec(s.source_json, "meta.json", "spec");
  ASSERT_EQ(again.param_sweep.size(), 2u);
  EXPECT_EQ(again.param_sweep[0].values, s.param_sweep[0].values);
  EXPECT_EQ(again.param_sweep[1].values, s.param_sweep[1].values);
  EXPECT_NE(s.source_json.find(R"("sinusoid")"), std::string::npos);
  // Without a parameter axis there is one empty point and the names are the variants'.
  const Spec plain = parseSpec(kValid, "spec.json", "spec");
  EXPECT_EQ(paramPoints(plain).size(), 1u);
  EXPECT_EQ(expandGrid(plain)[0].name, "full");
}

TEST(Spec, AnAxisOverALearningParameterLearnsAModelAPoint) {
  const Spec s = parseSpec(R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
    "sweep": {"states": [10, 20]}})",
                           "spec.json", "spec");
  EXPECT_TRUE(sweepsLearning(s));
  EXPECT_EQ(settingsAt(s, paramPoints(s)[1]).learn.states, 20);
}

TEST(Spec, EverySpecInTheRepositoryParses) {
  int parsed = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::string(STRM_SOURCE_DIR) + "/experiments/specs")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(loadSpec(entry.path().string())) << entry.path();
    ++parsed;
  }
  EXPECT_GE(parsed, 25);  // the folders of specs (moving-landmarks/, moving-obstacles/) included
}

TEST(Spec, RefusesBadSpecsWithAMessageNamingTheField) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "bogus": 1})",
       "unknown field 'bogus'"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["fastest"]})",
       "unknown variant 'fastest'"},
      {R"({"scenario": "mars", "seeds": [1], "variants": ["full"]})",
       "unknown scenario family 'mars'"},
      {R"({"scenario": "nav2d", "seeds": "1", "variants": ["full"]})", "seeds"},
      {R"({"scenario": "nav2d", "seeds": [1, 1], "variants": ["full"]})", "twice"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": []})", "variants"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"n0": "many"}})",
       "params.n0"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"eps": -1}})",
       "params.eps"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"clock": "slow"}})",
       "params.clock"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "params": {"guide_vertices": 1}})",
       "params.guide_vertices"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"max_neighbors": -1}})",
       "params.max_neighbors"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"speed": 2}})",
       "unknown field 'speed'"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": [{"name": "x", "search": "bfs"}]})",
       "unknown search 'bfs'"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": [{"search": "dijkstra"}]})",
       "missing field 'name'"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full", "full"]})", "repeats"},
      {R"({"scenario": "nav2d", "seeds": [1], )", "invalid JSON"},
      {R"({"seeds": [1], "variants": ["full"]})", "missing field 'scenario'"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "sweep": {"slowdown": [2]}})",
       "needs \"clock\": \"scaled\""},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"clock": "scaled"},
          "sweep": {"slowdown": [2, 0]}})",
       "sweep.slowdown[1]"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"clock": "scaled"},
          "sweep": {"slowdown": [2, 2.0]}})",
       "listed twice"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "sweep": {}})",
       "expected an axis"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "sweep": {"speed": [1]}})",
       "unknown axis 'speed'"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "sweep": {"landmark_speed": []}})",
       "sweep.landmark_speed: expected a non-empty array"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "sweep": {"landmark_speed": [0.2, -1]}})",
       "sweep.landmark_speed[1]"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "sweep": {"sensor_noise": [0.02, 0.02]}})",
       "listed twice"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "sweep": {"landmark_motion": ["jump", "orbit"]}})",
       "sweep.landmark_motion[1]"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "sweep": {"max_vertices": [4000, 100]}})",
       "at max_vertices=100"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"clock": "scaled"},
          "sweep": {"slowdown": [2], "clock": ["scaled", "fixed"]}})",
       "slowdown is an axis but the clock is fixed"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"slowdown": 0}})",
       "params.slowdown"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
          "params": {"connection": "nearest"}})",
       "params.connection"},
      {R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"connect_k": 0}})",
       "params.connect_k"},
  };
  for (const Case& c : cases) {
    try {
      parseSpec(c.text, "spec.json", "spec");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const core::InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(c.expected), std::string::npos) << "got: " << msg;
      EXPECT_NE(msg.find("spec.json"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST(Spec, ThePaperPlacementIsTheDefault) {
  // A nav2d spec that names no placement generates the test cases "placement": "paper" does;
  // "clear-loop" differs wherever the paper placement put an obstacle within its zone.
  namespace nav2d = environments::nav2d;
  const auto obstacles = [](const std::string& placement, long seed) {
    const std::string params = placement.empty() ? "" : R"(, "placement": ")" + placement + R"(")";
    const Spec spec = parseSpec(
        R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], "params": {"clock": "fixed")" +
            params + "}}",
        "s.json", "s");
    const auto scenario = family("nav2d").scenario(seed, spec.scenario_settings);
    const auto* nav = dynamic_cast<const nav2d::Nav2dScenario*>(scenario.get());
    EXPECT_NE(nav, nullptr);
    std::vector<std::array<double, 3>> out;
    for (const nav2d::Circle& c : nav->describe().obstacles)
      out.push_back({c.centre.x(), c.centre.y(), c.radius});
    return out;
  };
  const nav2d::Params p;
  const double zone = p.jump_fraction * p.width + p.beacon_radius + p.beacon_clearance;
  int differing = 0;
  for (long seed : {1L, 2L, 3L, 4L, 5L, 100000L, 100001L}) {
    const auto by_default = obstacles("", seed);
    EXPECT_EQ(by_default, obstacles("paper", seed)) << "seed " << seed;
    const auto scenario = family("nav2d").scenario(seed, ScenarioSettings{});
    const nav2d::Vec2 beacon =
        dynamic_cast<const nav2d::Nav2dScenario&>(*scenario).describe().beacon_before;
    bool in_zone = false;
    for (const auto& [x, y, r] : by_default)
      in_zone = in_zone || (nav2d::Vec2(x, y) - beacon).norm() - r < zone;
    if (in_zone) {
      EXPECT_NE(by_default, obstacles("clear-loop", seed)) << "seed " << seed;
      ++differing;
    }
  }
  EXPECT_GT(differing, 0);
}

TEST(BuildInfo, TheCommitIsAFullShaWithADirtyMarkOrUnknown) {
  // Read at build time (experiments/git_sha.cmake), so meta.json names the binary's commit.
  // "unknown" exactly when the source tree is not a git checkout of its own (a tree unpacked
  // from an archive, even inside another repository).
  const std::string sha(buildInfo().git_sha);
  const bool checkout = std::filesystem::exists(std::filesystem::path(STRM_SOURCE_DIR) / ".git");
  if (!checkout) {
    EXPECT_EQ(sha, "unknown");
    return;
  }
  const std::string head = sha.substr(0, 40);
  EXPECT_EQ(head.find_first_not_of("0123456789abcdef"), std::string::npos) << sha;
  EXPECT_EQ(head.size(), 40u) << sha;
  EXPECT_TRUE(sha.size() == 40 || sha.substr(40) == "+dirty") << sha;
}

TEST(Schema, TheCsvHeadersArePinned) {
  // Golden headers: changing a column must bump kSchemaVersion and update results/README.md.
  EXPECT_EQ(kSchemaVersion, 5);
  EXPECT_EQ(trialHeader(),
            "schema_version,variant,scenario,seed,success,failure_reason,end,pauses,cycles,"
            "no_plan_cycles,update_mean_ms,update_median_ms,update_p95_ms,update_max_ms,"
            "search_mean_ms,expand_mean_ms,reevaluate_mean_ms,settled_mean,relaxed_mean,"
            "cost_evaluations_mean,sim_time_s,roadmap_vertices,roadmap_edges,first_plan_cost,"
            "last_plan_cost,landmarks_moved,reading_changes,homotopy_changed,left_start,search,"
            "sampling,view,loop,collision,validity,backend,prediction,revalidation,n0,k,eps,"
            "connection,"
            "connect_k,states,deadline_ms,clock,fixed_period_ms,slowdown,time_cap_s,"
            "initial_roadmap_ms,learn_ms,trial_wall_s,landmark_motion,landmark_speed,"
            "reading_period_ms,sensor_noise,occlusion_rate,occlusion_s,moving_obstacles,"
            "obstacle_motion,obstacle_speed,moving_clearance_m,obstacle_checks_mean,model");
  EXPECT_EQ(cycleHeader(),
            "schema_version,variant,scenario,seed,n0,slowdown,cycle,sim_time_s,wall_ms,expand_ms,"
            "reevaluate_ms,search_ms,settled,relaxed,cost_evaluations,roadmap_vertices,"
            "roadmap_edges,found,plan_cost,deadline_missed,step,landmarks_moved,reading_changed,"
            "edges_invalidated,obstacle_checks");
}

TEST(Registry, EveryNamedVariantIsValidAndNamedUniquely) {
  std::set<std::string> names;
  for (const auto& v : variants::namedVariants()) {
    EXPECT_NO_THROW(variants::validate(v.spec, v.spec.name));
    EXPECT_TRUE(names.insert(v.spec.name).second) << v.spec.name;
  }
  for (const char* paper :
       {"full", "no-bidirectional", "no-obstacle-avoidance", "no-biased-sampling", "no-replanning",
        "no-temporal-roadmap", "tensor", "full-astar"})
    EXPECT_TRUE(names.count(paper)) << paper;
}

}  // namespace
}  // namespace strm::experiments
