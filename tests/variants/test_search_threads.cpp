// ctest-labels: threads
// bidijkstra-par (two threads) repeated many times: always the exact optimum, never a data race
// (the TSan preset runs this file).
#include <gtest/gtest.h>

#include "tests/support/sanitized.hpp"
#include "tests/support/search_fixtures.hpp"
#include "variants/registry.hpp"
#include "variants/search/incremental.hpp"

namespace strm::variants {
namespace {

TEST(ParallelBidirectionalSearch, RepeatedRunsAlwaysReturnTheExactOptimum) {
  const bool sanitized = testing::sanitized();
  const int repeats = sanitized ? 15 : 60;
  for (long seed = 0; seed < 6; ++seed) {
    auto inst = testing::makePlaneInstance(500 + seed, 150 + 60 * seed, 4 + 2 * seed, 0.14, 6);
    const core::CostedRoadmap& g = *inst.graph;
    const auto n = static_cast<core::VertexId>(g.roadmap().vertexCount());
    for (const std::string& view : productViewNames()) {
      for (int k = 0; k < 3; ++k) {
        core::SearchQuery q{.start = static_cast<core::VertexId>((seed * 13 + k) % n)};
        if (k == 2) q.goal = static_cast<core::VertexId>((seed * 29 + 5) % n);
        // Two landmark sets, alternated: every run starts from a cold (invalidated) cache.
        core::Landmarks la = g.landmarks(), lb = la;
        lb(0, 0) += 0.05;
        core::MaterialisedGraph graphs[2];
        double want_ab[2];
        for (int which = 0; which < 2; ++which) {
          inst.graph->setLandmarks(which == 0 ? la : lb);
          core::CostCounter counter;
          graphs[which] = materialiseView(view, g, q, counter);
          want_ab[which] = testing::bglShortest(graphs[which]);
        }
        core::SearchWorkspace ws;
        for (int r = 0; r < repeats; ++r) {
          inst.graph->setLandmarks(r % 2 == 0 ? la : lb);
          const double want = want_ab[r % 2];
          const core::SearchResult res = runSearch("bidijkstra-par", view, g, q, ws);
          ASSERT_EQ(res.found, std::isfinite(want))
              << view << " seed " << seed << " query " << k << " run " << r << " want " << want;
          if (res.found) {
            ASSERT_TRUE(testing::relClose(res.cost, want))
                << view << " seed " << seed << " run " << r << ": " << res.cost << " vs " << want;
          }
          if (res.found && r % 10 < 2) {  // path checks are slow (they index every arc)
            const double along = testing::pathCost(graphs[r % 2], res.path, g.states());
            ASSERT_TRUE(testing::relClose(along, want)) << "path of the wrong cost";
          }
        }
      }
    }
  }
}

TEST(ParallelBidirectionalSearch, ColdCachesEvaluatedConcurrentlyGiveTheSameCosts) {
  const bool sanitized = testing::sanitized();
  for (int r = 0; r < (sanitized ? 10 : 40); ++r) {
    auto inst = testing::makePlaneInstance(900 + r, 400, 10, 0.08, 8);
    core::SearchWorkspace ws;
    const core::SearchQuery q{.start = 0};
    const core::SearchResult par = runSearch("bidijkstra-par", "cartesian", *inst.graph, q, ws);
    auto again = testing::makePlaneInstance(900 + r, 400, 10, 0.08, 8);
    const core::SearchResult seq = runSearch("bidijkstra", "cartesian", *again.graph, q, ws);
    ASSERT_EQ(par.found, seq.found);
    if (par.found) {
      ASSERT_TRUE(testing::relClose(par.cost, seq.cost)) << r;
    }
  }
}

TEST(IncrementalSearch, BatchCostFillsOnTwoThreadsThenExactAnswers) {
  // Every landmark move gives `incremental` new costs; its reset fills the cache on both threads
  // (CostedRoadmap::evaluateAll with the workspace's worker), then searches on both.
  const bool sanitized = testing::sanitized();
  auto inst = testing::makePlaneInstance(77, 500, 8, 0.1, 6);
  const core::CostedRoadmap& g = *inst.graph;
  ASSERT_GT(g.roadmap().edgeCount(), 2 * 16 * 32u) << "large enough for the fill to split";
  core::Landmarks la = g.landmarks(), lb = la;
  lb(0, 0) += 0.05;
  const core::SearchQuery q{.start = 3, .goal = 250};
  double want[2];
  for (int which = 0; which < 2; ++which) {
    inst.graph->setLandmarks(which == 0 ? la : lb);
    core::CostCounter counter;
    want[which] = testing::bglShortest(materialiseView("cartesian", g, q, counter));
  }
  core::SearchWorkspace ws;
  const int repeats = sanitized ? 6 : 20;
  for (int r = 0; r < repeats; ++r) {
    inst.graph->setLandmarks(r % 2 == 0 ? la : lb);
    const core::SearchResult res = runSearch("incremental", "cartesian", g, q, ws);
    ASSERT_EQ(res.found, std::isfinite(want[r % 2])) << "run " << r;
    if (res.found) {
      ASSERT_TRUE(testing::relClose(res.cost, want[r % 2])) << "run " << r;
    }
  }
  EXPECT_EQ(ws.kept<engine::IncrementalState>().batches, static_cast<std::uint64_t>(repeats));
}

}  // namespace
}  // namespace strm::variants
