// The revalidation axis (core/roadmap.hpp, docs/design.md §18): under every policy, after each
// move of the obstacles, every edge's validity equals a brute-force check against the static
// discs and the moved balls; `cell-map` finds exactly the edges the scan of `lazy` finds; and the
// `incremental` search, whose labels each move of the obstacles repairs (edges blocked and freed
// again), equals a from-scratch Dijkstra and Boost Graph Library on each cycle's valid graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

#include "core/task_model.hpp"
#include "environments/baxter/baxter.hpp"
#include "environments/plane/plane.hpp"
#include "tests/support/sanitized.hpp"
#include "tests/support/search_fixtures.hpp"
#include "variants/registry.hpp"
#include "variants/search/incremental.hpp"

namespace strm::variants {
namespace {

constexpr double kMargin = 0.02;

core::RoadmapSettings settings(core::EdgeValidity validity, core::Revalidation revalidation) {
  core::RoadmapSettings rs;
  rs.connection_radius = 0.16;
  rs.quadrature_points = 3;
  rs.validity = validity;
  rs.revalidation = revalidation;
  rs.obstacle_margin = kMargin;
  rs.cell_size = 0.07;
  return rs;
}

/// Three balls that wander (and now and then jump) in the unit square, from one seeded rng.
struct Wanderers {
  core::Rng rng;
  core::Balls balls;
  std::uniform_real_distribution<double> unit{0.0, 1.0};
  explicit Wanderers(long seed) : rng(static_cast<std::uint64_t>(seed) + 77) {
    balls.centres.resize(2, 3);
    for (int j = 0; j < 3; ++j) {
      balls.centres.col(j) << unit(rng), unit(rng);
      balls.radii.push_back(0.04 + 0.04 * unit(rng));
    }
  }
  void move(int cycle) {
    for (int j = 0; j < 3; ++j) {
      if (j == cycle % 3) continue;  // one ball stands still each cycle
      if (unit(rng) < 0.1)
        balls.centres.col(j) << unit(rng), unit(rng);
      else
        balls.centres.col(j) += 0.03 * core::Vec::NullaryExpr(2, [&] { return unit(rng) - 0.5; });
    }
  }
};

/// Brute force: the static check and the margin-grown balls, edge by edge.
bool expectedValid(const environments::plane::PlaneWorld& world, const core::Roadmap& rm,
                   core::EdgeId e, const core::Balls& balls) {
  const core::Vec& a = rm.configuration(rm.edge(e).a);
  const core::Vec& b = rm.configuration(rm.edge(e).b);
  if (!world.isMotionValid(a, b)) return false;
  for (int j = 0; j < balls.count(); ++j)
    if (!world.motionClearOfBall(a, b, balls.centre(j), balls.radii[std::size_t(j)] + kMargin))
      return false;
  return true;
}

TEST(Revalidation,
     EveryEdgeFollowsTheMovedBallsUnderEveryPolicyAndTheCellMapFindsWhatTheScanFinds) {
  for (long seed = 1; seed <= 3; ++seed)
    for (auto validity : {core::EdgeValidity::kEager, core::EdgeValidity::kLazy}) {
      core::Rng rng(static_cast<std::uint64_t>(seed));
      const environments::plane::PlaneWorld world(
          environments::plane::randomDiscs(rng, 6, 0.03, 0.08));
      using R = core::Revalidation;
      std::vector<std::unique_ptr<core::Roadmap>> maps;
      for (R r : {R::kStatic, R::kAll, R::kLazy, R::kCellMap})
        maps.push_back(std::make_unique<core::Roadmap>(world, settings(validity, r)));
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const auto grow = [&](int n) {
        for (int i = 0; i < n; ++i) {
          core::Vec q(2);
          q << unit(rng), unit(rng);
          for (auto& m : maps) m->addVertex(q);
        }
      };
      grow(150);
      Wanderers w(seed);
      std::size_t blocked = 0, unblocked_again = 0;
      std::vector<bool> was_blocked;
      for (int cycle = 0; cycle < 25; ++cycle) {
        w.move(cycle);
        std::vector<std::size_t> touched;
        for (auto& m : maps) touched.push_back(m->setMovingObstacles(w.balls));
        EXPECT_EQ(touched[0], 0u);  // static ignores them
        EXPECT_EQ(touched[2], touched[3]) << "cell-map and the scan found different edges";
        EXPECT_EQ(touched[1], touched[2]);
        grow(3);  // new edges are judged against the balls too
        const core::Roadmap& ref = *maps[0];
        for (std::size_t e = 0; e < ref.edgeCount(); ++e) {
          const auto id = static_cast<core::EdgeId>(e);
          const bool statically = world.isMotionValid(ref.configuration(ref.edge(id).a),
                                                      ref.configuration(ref.edge(id).b));
          ASSERT_EQ(ref.edgeValid(id), statically);
          const bool expected = expectedValid(world, ref, id, w.balls);
          for (std::size_t p = 1; p < maps.size(); ++p)
            ASSERT_EQ(maps[p]->edgeValid(id), expected)
                << "seed " << seed << " policy " << p << " cycle " << cycle << " edge " << e;
          if (was_blocked.size() <= e) was_blocked.resize(e + 1, false);
          if (statically && !expected) ++blocked;
          if (was_blocked[e] && expected) ++unblocked_again;
          was_blocked[e] = statically && !expected;
        }
      }
      EXPECT_GT(blocked, 100u);         // the balls do block edges
      EXPECT_GT(unblocked_again, 10u);  // and free them again as they go
      // The lazy policies check only what the test asked for; `all` checked on every move.
      EXPECT_GT(maps[1]->obstacleChecks(), 0u);
      EXPECT_EQ(maps[0]->obstacleChecks(), 0u);
    }
}

TEST(Revalidation, IncrementalEqualsAFromScratchDijkstraAndBglOnEachCyclesValidGraph) {
  int compared = 0, resets = 0, repairs = 0;
  std::uint64_t dropped = 0;
  const int seeds = testing::unlessSanitized(4, 2);
  for (long seed = 1; seed <= seeds; ++seed)
    for (auto validity : {core::EdgeValidity::kEager, core::EdgeValidity::kLazy})
      for (auto revalidation :
           {core::Revalidation::kAll, core::Revalidation::kLazy, core::Revalidation::kCellMap}) {
        core::Rng rng(static_cast<std::uint64_t>(seed));
        const environments::plane::PlaneWorld world(
            environments::plane::randomDiscs(rng, 6, 0.03, 0.08));
        const core::TaskModel model = environments::plane::syntheticTaskModel(6, rng);
        core::CostedRoadmap g(world, model, settings(validity, revalidation));
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const auto sample = [&] {
          core::Vec q(2);
          q << unit(rng), unit(rng);
          return q;
        };
        for (int i = 0; i < 140; ++i) g.addVertex(sample());
        core::Landmarks a(2, 2);
        a << 0.5, 0.2, 0.5, 0.8;
        g.setLandmarks(a);
        Wanderers w(seed);
        core::SearchWorkspace kept;
        core::Vec robot = sample();
        int step = 0;
        for (int cycle = 0; cycle < 30; ++cycle) {
          const std::string where =
              "seed " + std::to_string(seed) + " cycle " + std::to_string(cycle);
          // Some cycles the balls stay put: the kept labels must then survive.
          if (cycle % 4 != 1) w.move(cycle);
          g.setMovingObstacles(w.balls);
          for (int i = 0; i < 3; ++i) g.addVertex(sample());
          const core::VertexId t = g.joinTemporary(robot);
          core::SearchQuery q;
          q.start = t;
          q.start_step = step;
          const std::uint64_t before = kept.kept<engine::IncrementalState>().resets;
          const core::SearchResult inc = runSearch("incremental", "cartesian", g, q, kept);
          resets += static_cast<int>(kept.kept<engine::IncrementalState>().resets - before);
          if (cycle == 29) {
            repairs += static_cast<int>(kept.kept<engine::IncrementalState>().repairs);
            dropped += kept.kept<engine::IncrementalState>().repaired;
          }
          core::SearchWorkspace fresh;
          const core::SearchResult ref = runSearch("dijkstra", "cartesian", g, q, fresh);
          core::CostCounter counter;
          const core::MaterialisedGraph m = materialiseView("cartesian", g, q, counter);
          const double bgl = testing::bglShortest(m);
          ASSERT_EQ(inc.found, ref.found) << where;
          ASSERT_EQ(inc.found, std::isfinite(bgl)) << where;
          if (inc.found) {
            ++compared;
            EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost)) << where;
            EXPECT_NEAR(inc.cost, bgl, 1e-9 * std::max(1.0, bgl)) << where;
            const auto& next = inc.path[std::min<std::size_t>(1, inc.path.size() - 1)];
            robot = robot + 0.5 * (g.roadmap().configuration(next.vertex) - robot);
            step = std::min(5, next.step);
          } else {
            robot = sample();
          }
          g.removeTemporary();
        }
      }
  std::printf("%d cycles with a path compared, %d label resets, %d repairs dropping %llu labels\n",
              compared, resets, repairs, static_cast<unsigned long long>(dropped));
  EXPECT_GT(compared, 100);
  EXPECT_GT(resets, 0);
  // Most moves are repaired, not reset, and the repairs do drop labels a blocked edge broke.
  EXPECT_GT(repairs, resets);
  EXPECT_GT(dropped, 0u);
}

// Baxter with a hand crossing the carry path (environments/baxter/scenario.hpp): a roadmap
// about the demonstrations in the capsule kernel's scene, the hand where the scenario has it
// every half second; each cycle the incremental search equals a from-scratch Dijkstra on the
// valid graph, and under each policy every edge's validity equals a brute-force check.
TEST(Revalidation, BaxterIncrementalEqualsAFromScratchDijkstraAsAHandCrosses) {
  namespace bx = environments::baxter;
  bx::Params p;
  p.moving_obstacles = 1;
  p.obstacle_speed = 0.1;
  const bx::BaxterScenario scenario(p, 3);
  const core::DemoSet demos = bx::makeDemonstrations(bx::Params{}, 0);
  const core::TaskModel model = core::learnTaskModel(demos, bx::learnSettings());
  const core::Environment& env = scenario.planningEnvironment(core::CollisionBackend::kAnalytic);
  const double margin = 0.03;
  int compared = 0, resets = 0, repairs = 0;
  std::size_t blocked = 0;
  for (auto revalidation :
       {core::Revalidation::kAll, core::Revalidation::kLazy, core::Revalidation::kCellMap}) {
    core::RoadmapSettings rs;
    rs.connection_radius = 0.6;
    rs.max_neighbors = 12;
    rs.quadrature_points = 3;
    rs.validity = core::EdgeValidity::kLazy;
    rs.revalidation = revalidation;
    rs.obstacle_margin = margin;
    rs.cell_size = 0.1;
    core::CostedRoadmap g(env, model, rs);
    core::Rng rng(21);
    std::normal_distribution<double> jitter(0.0, 0.12);
    std::uniform_int_distribution<int> pick_demo(0, static_cast<int>(demos.demos.size()) - 1);
    const auto sample = [&] {
      const core::Demonstration& d = demos.demos[std::size_t(pick_demo(rng))];
      std::uniform_int_distribution<int> pick_frame(0, d.frames() - 1);
      core::Vec q = d.configurations.col(pick_frame(rng));
      for (int i = 0; i < q.size(); ++i) q[i] += jitter(rng);
      return q;
    };
    for (int i = 0; i < 220; ++i) g.addVertex(sample());
    g.setLandmarks(scenario.landmarks());
    core::SearchWorkspace kept;
    core::Vec robot = scenario.start();
    int step = 0;
    for (int cycle = 0; cycle < 16; ++cycle) {
      const std::string where = "policy " + std::to_string(static_cast<int>(revalidation)) +
                                " cycle " + std::to_string(cycle);
      const core::Balls balls = scenario.movingObstaclesAt(0.5 * cycle);
      g.setMovingObstacles(balls);
      for (int i = 0; i < 2; ++i) g.addVertex(sample());
      if (cycle % 5 == 0) {
        const core::Roadmap& rm = g.roadmap();
        for (std::size_t e = 0; e < rm.edgeCount(); ++e) {
          const auto id = static_cast<core::EdgeId>(e);
          const core::Vec& a = rm.configuration(rm.edge(id).a);
          const core::Vec& b = rm.configuration(rm.edge(id).b);
          const bool statically = env.isMotionValid(a, b);
          const bool clear = env.motionClearOfBall(a, b, balls.centre(0), balls.radii[0] + margin);
          ASSERT_EQ(rm.edgeValid(id), statically && clear) << where << " edge " << e;
          if (statically && !clear) ++blocked;
        }
      }
      const core::VertexId t = g.joinTemporary(robot);
      core::SearchQuery q;
      q.start = t;
      q.start_step = step;
      const std::uint64_t before = kept.kept<engine::IncrementalState>().resets;
      const core::SearchResult inc = runSearch("incremental", "cartesian", g, q, kept);
      resets += static_cast<int>(kept.kept<engine::IncrementalState>().resets - before);
      if (cycle == 15) repairs += static_cast<int>(kept.kept<engine::IncrementalState>().repairs);
      core::SearchWorkspace fresh;
      const core::SearchResult ref = runSearch("dijkstra", "cartesian", g, q, fresh);
      ASSERT_EQ(inc.found, ref.found) << where;
      if (inc.found) {
        ++compared;
        EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost)) << where;
        const auto& next = inc.path[std::min<std::size_t>(1, inc.path.size() - 1)];
        robot = robot + 0.5 * (g.roadmap().configuration(next.vertex) - robot);
        step = std::min(model.states() - 1, next.step);
      }
      g.removeTemporary();
    }
  }
  std::printf(
      "%d Baxter cycles with a path compared, %d label resets, %d repairs, %zu blocked "
      "edges\n",
      compared, resets, repairs, blocked);
  EXPECT_GT(compared, 20);
  EXPECT_GT(resets, 0);
  EXPECT_GT(repairs, 0);
  EXPECT_GT(blocked, 0u);  // the hand does block edges of the roadmap
}

}  // namespace
}  // namespace strm::variants
