// The `incremental` search across replanning cycles: its labels are kept while the roadmap grows,
// the robot's temporary vertex comes and goes, the goal changes and the landmarks move. Every
// cycle's result is compared with a from-scratch Dijkstra and with Boost Graph Library on the
// materialised product graph, on eager and lazy roadmaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/support/sanitized.hpp"
#include "tests/support/search_fixtures.hpp"
#include "variants/registry.hpp"
#include "variants/search/incremental.hpp"

namespace strm::variants {
namespace {

/// What `incremental` keeps in a workspace between searches.
engine::IncrementalState& state(core::SearchWorkspace& ws) {
  return ws.kept<engine::IncrementalState>();
}

struct Replay {
  long seed;
  core::EdgeValidity validity;
  const char* view;
  std::uint64_t rebuild_budget;  ///< small: rebuilds span cycles answered from scratch meanwhile
  double rebuild_share = 0.0;    ///< IncrementalSettings::rebuild_share (0: the budget alone)
  double batch_share = 0.03;     ///< IncrementalSettings::batch_share (0: every cost lazily)
  /// The landmark moves every cycle, planned for as a forecast: landmarks per step along its
  /// motion and a prediction variance growing with the step (every cost changes every cycle).
  bool moving = false;
};

/// What the replays grow: a plane world of 8 discs, a synthetic 6-state task, a lazy or eager
/// roadmap of 120 random vertices (eps 0.16) and two landmarks, all drawn from one seeded rng.
struct GrowingPlane {
  static constexpr int kStates = 6;
  core::Rng rng;
  environments::plane::PlaneWorld world;
  core::TaskModel model;
  core::CostedRoadmap graph;
  core::Landmarks landmarks{2, 2};
  std::uniform_real_distribution<double> unit{0.0, 1.0};

  GrowingPlane(long seed, core::EdgeValidity validity)
      : rng(static_cast<std::uint64_t>(seed)),
        world(environments::plane::randomDiscs(rng, 8, 0.03, 0.1)),
        model(environments::plane::syntheticTaskModel(kStates, rng)),
        graph(world, model, settings(validity)) {
    for (int i = 0; i < 120; ++i) graph.addVertex(sample());
    landmarks << 0.5, 0.2, 0.5, 0.8;
    graph.setLandmarks(landmarks);
  }
  double uniform() { return unit(rng); }
  core::Vec sample() {
    core::Vec q(2);
    q << uniform(), uniform();
    return q;
  }
  static core::RoadmapSettings settings(core::EdgeValidity validity) {
    core::RoadmapSettings rs;
    rs.connection_radius = 0.16;
    rs.quadrature_points = 3;
    rs.validity = validity;
    return rs;
  }
};

/// Cycles of: grow the roadmap, join the robot at a point near the previous plan, search with the
/// kept workspace and with a fresh one, compare, remove the robot.
void replay(const Replay& c, int* compared, int* kept_cycles, int* from_scratch,
            int* batches = nullptr, int* volatile_batches = nullptr) {
  GrowingPlane plane(c.seed, c.validity);
  core::CostedRoadmap& g = plane.graph;
  core::Landmarks& a = plane.landmarks;
  const int S = GrowingPlane::kStates;
  const auto sample = [&] { return plane.sample(); };
  core::SearchWorkspace kept;
  state(kept).rebuild_budget = c.rebuild_budget;
  state(kept).rebuild_share = c.rebuild_share;
  state(kept).batch_share = c.batch_share;
  state(kept).volatile_batch_share = c.batch_share;
  core::Vec robot = sample();
  int step = 0;
  std::optional<core::VertexId> goal;
  const std::string where0 = "seed " + std::to_string(c.seed) + " " + c.view +
                             (c.validity == core::EdgeValidity::kLazy ? " lazy" : " eager");
  for (int cycle = 0; cycle < 40; ++cycle) {
    const std::string where = where0 + " cycle " + std::to_string(cycle);
    for (int i = 0; i < 4; ++i) g.addVertex(sample());
    if (c.moving) {
      a(0, 0) = 0.3 + 0.01 * cycle;
      core::Forecast f(a);
      f.variance = core::Mat::Zero(S, 2);
      for (int s = 0; s < S; ++s) {
        core::Landmarks at = a;
        at(0, 0) += 0.02 * s;
        f.steps.push_back(at);
        f.variance(s, 0) = 1e-4 * (1 + s) * (1 + cycle % 3);
      }
      EXPECT_TRUE(g.setLandmarks(f)) << where;  // every cycle: new costs
    } else if (cycle % 13 == 12) {              // a landmark moves
      a(0, 0) = 0.3 + 0.4 * plane.uniform();
      g.setLandmarks(a);
    }
    if (cycle % 7 == 3)  // the goal changes: a given vertex, or back to the sink
      goal = goal ? std::nullopt
                  : std::optional<core::VertexId>(
                        static_cast<core::VertexId>(g.roadmap().vertexCount() / 2));
    const core::VertexId t = g.joinTemporary(robot);
    core::SearchQuery q;
    q.start = t;
    q.start_step = step;
    q.goal = goal;
    // The planner's hint that costs change every cycle, on every other cycle of a moving
    // landmark: both the from-scratch short cut and the reset path are compared.
    q.costs_volatile = c.moving && cycle % 2 == 1;
    const std::uint64_t resets = state(kept).resets, scratch = state(kept).from_scratch,
                        shortcuts = state(kept).volatile_searches, fills = state(kept).batches;
    const core::SearchResult inc = runSearch("incremental", c.view, g, q, kept);
    const bool shortcut = state(kept).volatile_searches != shortcuts;
    if (shortcut && state(kept).batches != fills && volatile_batches != nullptr)
      ++*volatile_batches;
    if (state(kept).resets == resets && !shortcut) ++*kept_cycles;
    // The result says whether it came from scratch (what a planner's cycle statistics report).
    EXPECT_EQ(inc.from_scratch, shortcut || state(kept).from_scratch == scratch + 1) << where;
    if (shortcut) ++*from_scratch;
    core::SearchWorkspace fresh;
    const core::SearchResult ref = runSearch("dijkstra", c.view, g, q, fresh);
    core::CostCounter counter;
    const core::MaterialisedGraph m = materialiseView(c.view, g, q, counter);
    const double bgl = testing::bglShortest(m);
    ASSERT_EQ(inc.found, ref.found) << where;
    ASSERT_EQ(inc.found, std::isfinite(bgl)) << where;
    if (inc.found) {
      ++*compared;
      EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost)) << where;
      EXPECT_NEAR(inc.cost, bgl, 1e-9 * std::max(1.0, bgl)) << where;
      const double along = testing::pathCost(m, inc.path, S);
      ASSERT_FALSE(std::isnan(along)) << where << ": not a start-to-goal path";
      EXPECT_NEAR(along, inc.cost, 1e-9 * std::max(1.0, along)) << where;
      // The robot moves a little along its plan, and progresses in the task now and then.
      const core::Vec& next =
          g.roadmap().configuration(inc.path[std::min<std::size_t>(1, inc.path.size() - 1)].vertex);
      robot = robot + 0.5 * (next - robot);
      step = std::min(S - 1, inc.path[std::min<std::size_t>(1, inc.path.size() - 1)].step);
    } else {
      robot = sample();
    }
    g.removeTemporary();
  }
  *from_scratch += static_cast<int>(state(kept).from_scratch);
  if (batches != nullptr) *batches += static_cast<int>(state(kept).batches);
}

TEST(Incremental, EveryCycleEqualsAFromScratchDijkstraAndBgl) {
  int compared = 0, kept = 0, from_scratch = 0, batches = 0, lazy_batches = 0;
  const int seeds = testing::unlessSanitized(6, 3);
  for (long seed = 1; seed <= seeds; ++seed)
    for (auto validity : {core::EdgeValidity::kEager, core::EdgeValidity::kLazy})
      for (const char* view : {"cartesian", "tensor", "spatial-only"})
        for (std::uint64_t budget : {std::uint64_t{1} << 40, std::uint64_t{300}})
          for (double share : {0.0, 0.5}) {
            replay({seed, validity, view, budget, share}, &compared, &kept, &from_scratch,
                   &batches);
            if (budget == 300)  // the lazy path after landmark moves too
              replay({seed, validity, view, budget, share, 0.0}, &compared, &kept, &from_scratch,
                     &lazy_batches);
          }
  std::printf(
      "%d cycles with a path compared, %d searched on kept labels, %d answered from scratch "
      "while rebuilding, %d batch cost fills\n",
      compared, kept, from_scratch, batches);
  // More than the first search of each eager replay (12 a seed): after landmark moves too.
  EXPECT_GT(batches, 12 * seeds);
  EXPECT_EQ(lazy_batches, 0);
  EXPECT_GT(from_scratch, 50);  // the small budget spreads rebuilds over cycles
  EXPECT_GT(compared, 300);
  EXPECT_GT(kept, 300);  // most cycles reuse the labels: the test exercises the repair
}

TEST(Incremental, ALandmarkThatMovesEveryCycleKeepsEveryAnswerEqualToDijkstraAndBgl) {
  // Every cost changes every cycle (per-step landmarks and widened Gaussians from a forecast):
  // the kept labels never survive a cycle, and every answer must still be the optimum.
  // A search answered from scratch alone (the costs changed the cycle before too) fills the cost
  // cache in one batch when the last from-scratch answer reached far (batch_share), never
  // without a share.
  int compared = 0, kept = 0, from_scratch = 0, unused = 0, filled = 0, filled_without = 0;
  for (long seed = 1; seed <= testing::unlessSanitized(3, 1); ++seed)
    for (auto validity : {core::EdgeValidity::kEager, core::EdgeValidity::kLazy})
      for (const char* view : {"cartesian", "tensor", "spatial-only"})
        for (double batch : {0.03, 0.0}) {
          Replay r{seed, validity, view, std::uint64_t{300}, 0.5, batch};
          r.moving = true;
          replay(r, &compared, &kept, &from_scratch, &unused,
                 batch > 0.0 ? &filled : &filled_without);
        }
  EXPECT_GT(compared, 100);
  EXPECT_EQ(kept, 0);  // no cycle searched on the last cycle's labels
  EXPECT_GT(from_scratch, 0);
  EXPECT_GT(filled, 0);
  EXPECT_EQ(filled_without, 0);
}

TEST(Incremental, ARebuildGivenAShareOfTheFromScratchAnswersWorkEndsInFewerSearches) {
  // Exactness with the share is checked cycle by cycle above; here only the count of searches
  // answered from scratch while rebuilding.
  int scratch_budget = 0, scratch_share = 0, compared = 0, kept = 0;
  for (long seed = 1; seed <= 6; ++seed) {
    replay({seed, core::EdgeValidity::kLazy, "cartesian", 300, 0.0}, &compared, &kept,
           &scratch_budget);
    replay({seed, core::EdgeValidity::kLazy, "cartesian", 300, 0.5}, &compared, &kept,
           &scratch_share);
  }
  std::printf("answered from scratch: %d with the budget alone, %d with a share of 0.5\n",
              scratch_budget, scratch_share);
  EXPECT_GT(scratch_budget, 20);
  EXPECT_LT(scratch_share, scratch_budget);  // 35 against 59 when written
}

TEST(Incremental, AResetSearchRebuildsNothingAndALaterOneAtMostItsCap) {
  auto inst = testing::makePlaneInstance(7, 300, 6, 0.2, 4);
  core::CostedRoadmap& g = *inst.graph;
  // The largest rebuild work of a search answered from scratch, over two landmark moves.
  const auto largest = [&](std::uint64_t cap) {
    core::SearchWorkspace kept;
    state(kept).rebuild_budget = 200;
    state(kept).rebuild_share = 0.5;
    state(kept).rebuild_cap = cap;
    std::uint64_t most = 0;
    const auto cycle = [&](double x, double y, int step) {
      core::Vec robot(2);
      robot << x, y;
      core::SearchQuery q;
      q.start = g.joinTemporary(robot);
      q.start_step = step;
      q.goal = static_cast<core::VertexId>(40);
      const core::SearchResult inc = runSearch("incremental", "cartesian", g, q, kept);
      core::SearchWorkspace fresh;
      const core::SearchResult ref = runSearch("dijkstra", "cartesian", g, q, fresh);
      EXPECT_EQ(inc.found, ref.found) << x << " " << y;
      if (ref.found) {
        EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost)) << x << " " << y;
      }
      g.removeTemporary();
      if (inc.from_scratch) most = std::max(most, state(kept).rebuild_work);
      return inc;
    };
    core::Landmarks a = g.landmarks();
    for (int move = 0; move < 2; ++move) {
      // The reset search answers from scratch and leaves the rebuild to the next searches: only
      // the goal's product vertices are labelled (a budget of 200 arcs labels more).
      EXPECT_TRUE(cycle(0.1, 0.1, 0).from_scratch);
      EXPECT_LE(state(kept).given.touched.size(), 6u);
      for (int i = 0; i < 300 && state(kept).given.building; ++i)
        cycle(0.1 + 0.001 * i, 0.1 + 0.0005 * i, std::min(5, i / 60));
      EXPECT_FALSE(state(kept).given.building);
      a(0, 0) += 0.1;
      g.setLandmarks(a);
    }
    return most;
  };
  const std::uint64_t capped = largest(1000), uncapped = largest(std::uint64_t{1} << 40);
  std::printf(
      "largest rebuild work of a search answered from scratch: %llu capped at 1000, %llu "
      "uncapped\n",
      static_cast<unsigned long long>(capped), static_cast<unsigned long long>(uncapped));
  EXPECT_LT(capped, uncapped);
  EXPECT_LT(capped, 2000u);  // the cap, the scan that crossed it and the bound's pass over t
}

TEST(Incremental, AGoalAtTheRobotsOwnVertexIsSearchedFromScratch) {
  auto inst = testing::makePlaneInstance(11, 80, 4, 0.25, 0);
  core::CostedRoadmap& g = *inst.graph;
  core::Vec q(2);
  q << 0.5, 0.5;
  const core::VertexId t = g.joinTemporary(q);
  core::SearchQuery query;
  query.start = t;
  query.start_step = 0;
  query.goal = t;
  core::SearchWorkspace ws, fresh;
  const core::SearchResult inc = runSearch("incremental", "cartesian", g, query, ws);
  const core::SearchResult ref = runSearch("dijkstra", "cartesian", g, query, fresh);
  ASSERT_EQ(inc.found, ref.found);
  EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost));
  EXPECT_EQ(state(ws).resets, 0u);  // nothing was kept for a one-cycle goal
}

TEST(Incremental, ARobotWithNoValidMotionHasNoPathAndLeavesTheKeptLabelsExact) {
  core::Rng rng(5);
  const environments::plane::PlaneWorld world({{0.5, 0.5, 0.1}});
  const int S = 4;
  const core::TaskModel model = environments::plane::syntheticTaskModel(S, rng);
  for (const auto validity : {core::EdgeValidity::kEager, core::EdgeValidity::kLazy}) {
    core::RoadmapSettings rs;
    rs.connection_radius = 0.25;
    rs.quadrature_points = 3;
    rs.validity = validity;
    core::CostedRoadmap g(world, model, rs);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
      core::Vec q(2);
      q << u(rng), u(rng);
      g.addVertex(q);
    }
    core::Landmarks a(2, 2);
    a << 0.5, 0.2, 0.5, 0.8;
    g.setLandmarks(a);
    core::SearchWorkspace kept;
    const auto cycle = [&](double x, double y) {
      core::Vec robot(2);
      robot << x, y;
      core::SearchQuery q;
      q.start = g.joinTemporary(robot);
      q.start_step = 0;
      q.goal = static_cast<core::VertexId>(150);
      core::SearchResult inc = runSearch("incremental", "cartesian", g, q, kept);
      core::SearchWorkspace fresh;
      const core::SearchResult ref = runSearch("dijkstra", "cartesian", g, q, fresh);
      EXPECT_EQ(inc.found, ref.found) << x << " " << y;
      if (ref.found) {
        EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost));
      }
      g.removeTemporary();
      return inc;
    };
    ASSERT_TRUE(cycle(0.1, 0.1).found);
    // Inside the disc: every motion from the robot collides. Nothing is scanned (the kept labels
    // covered only what the first cycle needed; completing them meant the whole graph).
    const core::SearchResult stuck = cycle(0.5, 0.52);
    EXPECT_FALSE(stuck.found);
    EXPECT_EQ(stuck.settled, 0u);
    const std::uint64_t resets = state(kept).resets;
    EXPECT_TRUE(cycle(0.9, 0.15).found);
    EXPECT_TRUE(cycle(0.12, 0.1).found);
    EXPECT_EQ(state(kept).resets, resets) << "the labels were kept";
  }
}

TEST(Incremental, AGivenGoalAndAnyGoalInOneCycleKeepBothLabelsAndStayExact) {
  // The planner's cycle when the best final vertex is out of reach: that goal first, then any
  // vertex at the last step. Each kind keeps its own labels, so after the first cycle neither
  // resets (with one set of labels, each search would reset the labels the other had built: two
  // searches from scratch a cycle). Every answer equals a from-scratch Dijkstra's.
  for (long seed = 1; seed <= 3; ++seed) {
    GrowingPlane plane(seed, core::EdgeValidity::kLazy);
    core::CostedRoadmap& g = plane.graph;
    const int S = GrowingPlane::kStates;
    const auto sample = [&] { return plane.sample(); };
    core::SearchWorkspace kept;
    state(kept).rebuild_budget = std::uint64_t{1} << 40;  // rebuilds end in one search
    const auto goal = static_cast<core::VertexId>(60);
    std::uint64_t resets_after_first = 0, scratch_after_first = 0;
    for (int cycle = 0; cycle < 12; ++cycle) {
      for (int i = 0; i < 4; ++i) g.addVertex(sample());
      const core::VertexId t = g.joinTemporary(sample());
      for (const std::optional<core::VertexId> kind :
           {std::optional(goal), std::optional<core::VertexId>()}) {
        const core::SearchQuery q{.start = t, .start_step = cycle % S, .goal = kind};
        const core::SearchResult inc = runSearch("incremental", "cartesian", g, q, kept);
        core::SearchWorkspace fresh;
        const core::SearchResult ref = runSearch("dijkstra", "cartesian", g, q, fresh);
        const std::string where = "seed " + std::to_string(seed) + " cycle " +
                                  std::to_string(cycle) + (kind ? " given goal" : " any goal");
        ASSERT_EQ(inc.found, ref.found) << where;
        if (ref.found) {
          EXPECT_NEAR(inc.cost, ref.cost, 1e-9 * std::max(1.0, ref.cost)) << where;
        }
      }
      g.removeTemporary();
      if (cycle == 1) {
        resets_after_first = state(kept).resets;
        scratch_after_first = state(kept).from_scratch;
      }
    }
    EXPECT_EQ(resets_after_first, 2u) << "seed " << seed << ": one reset for each kind of goal";
    EXPECT_EQ(state(kept).resets, resets_after_first) << "seed " << seed;
    EXPECT_EQ(state(kept).from_scratch, scratch_after_first) << "seed " << seed;
  }
}

}  // namespace
}  // namespace strm::variants
