// The closed-loop executor (core/executor.*) with a scripted planner on a free plane: the plans it
// keeps for pictures stay bounded and spread over long trials, and the real clock's minimum
// cycle period spaces the cycles.
#include <gtest/gtest.h>

#include "core/executor.hpp"
#include "tests/support/free_plane.hpp"

namespace strm::core {
namespace {

/// A world where nothing is ever judged a failure; the robot's task ends at step S-1.
class OpenScenario final : public Scenario {
 public:
  std::string family() const override { return "test"; }
  long seed() const override { return 0; }
  const Environment& environment() const override { return plane_; }
  Vec start() const override { return Vec::Zero(2); }
  Landmarks landmarks() const override { return Landmarks::Zero(2, 1); }
  void advance(const Vec&, int, int, double) override {}
  bool landmarksMoved() const override { return false; }
  Verdict judge(const ExecutedTrace&) const override { return {true, ""}; }
  double traceResolution() const override { return 1.0; }

 private:
  testing::FreePlane plane_;
};

/// Plans a tiny step towards (1, 0) every cycle, reaching step S-1 only at x >= 1; each plan's
/// cost is its cycle number, so a kept plan says which cycle made it.
class CreepingPlanner final : public ReplanningPlanner {
 public:
  std::string name() const override { return "creep"; }
  int states() const override { return 2; }
  void initialize(const Vec&, const Landmarks&, Rng&) override {}
  Plan replan(const Vec& q, int, const Landmarks&, Rng&, CycleStats&) override {
    Plan p;
    p.found = true;
    p.cost = static_cast<double>(cycle_++);
    Vec next = q;
    next[0] = std::min(1.0, q[0] + 1e-3);
    p.q = {q, next};
    p.step = {0, next[0] >= 1.0 ? 1 : 0};
    return p;
  }
  void roadmapSnapshot(std::vector<Vec>&, std::vector<std::pair<int, int>>&) const override {}

 private:
  int cycle_ = 0;
};

TEST(Executor, KeepsABoundedSpreadOfPlansIncludingTheFirstAndTheLast) {
  for (int keep : {1, 2, 5, 12}) {
    OpenScenario sc;
    CreepingPlanner planner;
    ExecutorSettings set;
    set.clock = ClockKind::fixed;
    set.fixed_period = 1e-3;
    set.keep_plans = keep;
    Rng rng(1);
    const TrialResult r = runTrial(sc, planner, set, rng);
    ASSERT_GT(r.cycles.size(), 500u) << keep;
    ASSERT_EQ(r.plans.size(), static_cast<std::size_t>(keep));
    EXPECT_EQ(r.plans.front().second.cost, 0.0);  // the first plan
    if (keep > 1) {
      EXPECT_EQ(r.plans.back().second.cost, static_cast<double>(r.cycles.size() - 1));  // last
      for (std::size_t k = 1; k < r.plans.size(); ++k)  // in order, and spread out
        EXPECT_GT(r.plans[k].second.cost - r.plans[k - 1].second.cost,
                  0.2 * static_cast<double>(r.cycles.size()) / keep)
            << keep;
    }
  }
}

TEST(Executor, TheRealClocksMinimumPeriodSpacesTheCycles) {
  OpenScenario sc;
  CreepingPlanner planner;
  ExecutorSettings set;
  set.clock = ClockKind::real;
  set.min_period = 0.05;
  set.time_cap = 2.0;
  Rng rng(1);
  const TrialResult r = runTrial(sc, planner, set, rng);
  ASSERT_GT(r.cycles.size(), 10u);
  for (std::size_t i = 1; i < r.cycles.size(); ++i)
    EXPECT_GE(r.cycles[i].sim_time - r.cycles[i - 1].sim_time, 0.05 - 1e-12) << i;
  ExecutorSettings bad = set;
  bad.min_period = -1.0;
  EXPECT_THROW(runTrial(sc, planner, bad, rng), InputError);
}

}  // namespace
}  // namespace strm::core
