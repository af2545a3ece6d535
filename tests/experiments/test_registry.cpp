// Every named variant (experiments/families.hpp, variants/registry.hpp) builds and plans on a
// small nav2d case, bidijkstra-par's second thread among them: the ThreadSanitizer run takes this
// file. Sweeps, which start processes rather than threads, are in test_sweep_folder.cpp;
// single-threaded trials in test_closed_loop.cpp.
// ctest-labels: threads
#include <gtest/gtest.h>

#include "experiments/families.hpp"
#include "tests/support/nav2d_model.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {
namespace {

using strm::testing::nav2dModel;

TEST(Registry, BuildsEveryNamedVariantAndEachFindsAPlanOnANav2dCase) {
  const Family& f = family("nav2d");
  for (const auto& v : variants::namedVariants()) {
    auto scenario = f.scenario(1, f.scenario_settings);
    variants::PlannerSettings settings = f.planner;
    settings.initial_samples = 800;
    auto planner = variants::makePlanner(v.spec, nav2dModel(), scenario->environment(), settings);
    ASSERT_TRUE(planner) << v.spec.name;
    core::Rng rng(1);
    planner->initialize(scenario->start(), scenario->landmarks(), rng);
    core::CycleStats stats;
    const core::Plan plan =
        planner->replan(scenario->start(), 0, scenario->landmarks(), rng, stats);
    EXPECT_TRUE(plan.found) << v.spec.name;
    EXPECT_GT(stats.settled, 0) << v.spec.name;
    if (plan.found) {
      EXPECT_EQ(plan.step.front(), 0) << v.spec.name;
      EXPECT_LT((plan.q.front() - scenario->start()).norm(), 1e-12) << v.spec.name;
      // Steps never decrease along a product path, except in the spatial-only view, where every
      // configuration carries its own argmin step (the alignment heuristic).
      if (v.spec.view != "spatial-only") {
        for (std::size_t i = 1; i < plan.step.size(); ++i) {
          EXPECT_GE(plan.step[i], plan.step[i - 1]) << v.spec.name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace strm::experiments
