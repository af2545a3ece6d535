// The closed-loop executor (core/executor.*) with a scripted planner on a free plane: the plans it
// keeps for pictures stay bounded and spread over long trials, the real clock's minimum
// cycle period spaces the cycles, the scaled clock multiplies each cycle's measured duration (read
// from an injected wall clock the planner advances, so no assertion depends on this machine's
// speed), and a trial whose plans never leave the start says so.
#include <gtest/gtest.h>

#include <cmath>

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
  Verdict judge(const ExecutedTrace&) const override { return verdict; }
  double traceResolution() const override { return 1.0; }
  Verdict verdict{true, ""};  ///< what the checker says of any trace

 private:
  testing::FreePlane plane_;
};

/// A wall clock for the executor that the planner below advances: each replanning cycle takes
/// exactly `cycle_s` seconds of it.
struct ScriptedClock {
  double now = 100.0;
  double cycle_s = 0.0;
  WallClock reader() {
    return [this] { return now; };
  }
};

/// Plans a tiny step towards (1, 0) every cycle, reaching step S-1 only at x >= 1; each plan's
/// cost is its cycle number, so a kept plan says which cycle made it. With a ScriptedClock, each
/// cycle advances it by its cycle_s.
class CreepingPlanner final : public ReplanningPlanner {
 public:
  explicit CreepingPlanner(ScriptedClock* clock = nullptr) : clock_(clock) {}
  std::string name() const override { return "creep"; }
  int states() const override { return 2; }
  void initialize(const Vec&, const Landmarks&, Rng&) override {}
  Plan replan(const Vec& q, int, const Forecast&, Rng&, CycleStats&) override {
    if (clock_) clock_->now += clock_->cycle_s;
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
  ScriptedClock* clock_;
  int cycle_ = 0;
};

/// Plans to stay at q through every state (what a search finds on a roadmap with no edge: the
/// start vertex's temporal arcs reach the last step), reporting `edges` roadmap edges.
class StayingPlanner final : public ReplanningPlanner {
 public:
  explicit StayingPlanner(std::int64_t edges) : edges_(edges) {}
  std::string name() const override { return "stay"; }
  int states() const override { return 3; }
  void initialize(const Vec&, const Landmarks&, Rng&) override {}
  Plan replan(const Vec& q, int step, const Forecast&, Rng&, CycleStats& stats) override {
    stats.roadmap_edges = edges_;
    Plan p;
    p.found = true;
    p.cost = 1.0;
    p.q = {q, q, q};
    p.step = {step, std::min(step + 1, 2), 2};
    return p;
  }
  void roadmapSnapshot(std::vector<Vec>&, std::vector<std::pair<int, int>>&) const override {}

 private:
  std::int64_t edges_;
};

/// Never finds a plan.
class HopelessPlanner final : public ReplanningPlanner {
 public:
  std::string name() const override { return "hopeless"; }
  int states() const override { return 3; }
  void initialize(const Vec&, const Landmarks&, Rng&) override {}
  Plan replan(const Vec&, int, const Forecast&, Rng&, CycleStats&) override { return {}; }
  void roadmapSnapshot(std::vector<Vec>&, std::vector<std::pair<int, int>>&) const override {}
};

/// A trial of `planner` in `sc` under the fixed clock.
TrialResult fixedClockTrial(Scenario& sc, ReplanningPlanner& planner, double period,
                            double time_cap = ExecutorSettings{}.time_cap) {
  ExecutorSettings set;
  set.clock = ClockKind::fixed;
  set.fixed_period = period;
  set.time_cap = time_cap;
  Rng rng(1);
  return runTrial(sc, planner, set, rng);
}

/// A trial of 40 ms cycles (scripted) under `set`.
TrialResult timedTrial(ExecutorSettings set) {
  OpenScenario sc;
  ScriptedClock clock;
  clock.cycle_s = 0.04;
  CreepingPlanner planner(&clock);
  set.time_cap = 3.0;
  Rng rng(1);
  return runTrial(sc, planner, set, rng, clock.reader());
}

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

TEST(Executor, TheScaledClockAdvancesSimulatedTimeBySlowdownTimesTheMeasuredCycle) {
  for (double x : {2.0, 4.0, 6.0}) {
    ExecutorSettings set;
    set.clock = ClockKind::scaled;
    set.slowdown = x;
    const TrialResult r = timedTrial(set);
    ASSERT_GT(r.cycles.size(), 5u) << x;
    for (std::size_t i = 1; i < r.cycles.size(); ++i) {
      EXPECT_NEAR(r.cycles[i].sim_time - r.cycles[i - 1].sim_time, x * 0.04, 1e-9) << x;
      EXPECT_NEAR(r.cycles[i].wall_ms, 40.0, 1e-9) << x;  // recorded unscaled
      // 0.16 s is within the 250 ms deadline; 0.24 s too; 6 x 40 ms = 0.24 s is too.
      EXPECT_EQ(r.cycles[i].deadline_missed, x * 0.04 > set.deadline) << x;
    }
    EXPECT_EQ(r.pauses, 0) << x;
  }
}

TEST(Executor, TheScaledClockPausesWhenTheScaledCycleMissesTheDeadline) {
  ExecutorSettings set;
  set.clock = ClockKind::scaled;
  set.slowdown = 8.0;  // 8 x 40 ms = 320 ms > 250 ms: every cycle after the first is a pause
  const TrialResult r = timedTrial(set);
  ASSERT_GT(r.cycles.size(), 3u);
  EXPECT_EQ(r.pauses, static_cast<int>(r.cycles.size()) - 1);
  for (const CycleRecord& c : r.cycles) EXPECT_TRUE(c.deadline_missed);
  for (std::size_t i = 1; i < r.cycles.size(); ++i)
    EXPECT_NEAR(r.cycles[i].sim_time - r.cycles[i - 1].sim_time, 0.32, 1e-9);
  // The robot holds still while each late plan is computed: it covers less ground per second
  // of simulated time than with a 4 x slowdown (0.16 s cycles, no pause).
  ExecutorSettings four = set;
  four.slowdown = 4.0;
  const TrialResult fast = timedTrial(four);
  EXPECT_EQ(fast.pauses, 0);
  EXPECT_LT(r.trace.q.back()[0] / r.sim_time, fast.trace.q.back()[0] / fast.sim_time);
}

TEST(Executor, TheScaledClockWithSlowdownOneIsTheRealClock) {
  ExecutorSettings real;
  real.clock = ClockKind::real;
  real.min_period = 0.01;
  ExecutorSettings scaled = real;
  scaled.clock = ClockKind::scaled;
  scaled.slowdown = 1.0;
  const TrialResult a = timedTrial(real), b = timedTrial(scaled);
  ASSERT_EQ(a.cycles.size(), b.cycles.size());
  ASSERT_GT(a.cycles.size(), 5u);
  for (std::size_t i = 0; i < a.cycles.size(); ++i) {
    EXPECT_EQ(a.cycles[i].sim_time, b.cycles[i].sim_time) << i;
    EXPECT_EQ(a.cycles[i].wall_ms, b.cycles[i].wall_ms) << i;
    EXPECT_EQ(a.cycles[i].deadline_missed, b.cycles[i].deadline_missed) << i;
  }
  EXPECT_EQ(a.pauses, b.pauses);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.trace.q.size(), b.trace.q.size());
  EXPECT_EQ(a.trace.q.back(), b.trace.q.back());
  // The real clock too takes its durations from the injected clock: 40 ms a cycle.
  EXPECT_NEAR(a.cycles[1].sim_time - a.cycles[0].sim_time, 0.04, 1e-9);
  ExecutorSettings bad = scaled;
  bad.slowdown = 0.0;
  EXPECT_THROW(timedTrial(bad), InputError);
}

TEST(Executor, TheReplayClockAdvancesEachCycleByItsRecordedPeriodWhateverItTakes) {
  // A real-clock trial whose cycles took 40 ms each on the injected clock, replayed with its
  // cycles' periods changed: the replay follows the recording, not the 40 ms the cycles take now,
  // and so reproduces the recorded trial where the recording is the real one.
  ExecutorSettings real;
  real.clock = ClockKind::real;
  const TrialResult recorded = timedTrial(real);
  ASSERT_GT(recorded.cycles.size(), 10u);
  ExecutorSettings replay = real;
  replay.clock = ClockKind::replay;
  for (const CycleRecord& c : recorded.cycles) replay.replay_periods.push_back(c.wall_ms / 1000.0);
  const TrialResult same = timedTrial(replay);
  ASSERT_EQ(same.cycles.size(), recorded.cycles.size());
  for (std::size_t i = 0; i < same.cycles.size(); ++i)
    EXPECT_EQ(same.cycles[i].sim_time, recorded.cycles[i].sim_time) << i;
  EXPECT_EQ(same.trace.q.back(), recorded.trace.q.back());

  replay.replay_periods = {0.01, 0.3, 0.02};  // cycle 1 is a pause; later cycles: fixed_period
  replay.fixed_period = 0.07;
  const TrialResult r = timedTrial(replay);
  ASSERT_GT(r.cycles.size(), 6u);
  EXPECT_NEAR(r.cycles[1].sim_time - r.cycles[0].sim_time, 0.01, 1e-12);
  EXPECT_NEAR(r.cycles[2].sim_time - r.cycles[1].sim_time, 0.3, 1e-12);
  EXPECT_NEAR(r.cycles[3].sim_time - r.cycles[2].sim_time, 0.02, 1e-12);
  for (std::size_t i = 4; i < r.cycles.size(); ++i)
    EXPECT_NEAR(r.cycles[i].sim_time - r.cycles[i - 1].sim_time, 0.07, 1e-12) << i;
  EXPECT_EQ(r.pauses, 1);
  EXPECT_TRUE(r.cycles[1].deadline_missed);
  EXPECT_NEAR(r.cycles[1].wall_ms, 40.0, 1e-9);  // the measured time is still recorded
  EXPECT_STREQ(clockName(ClockKind::replay), "replay");

  ExecutorSettings none = real;
  none.clock = ClockKind::replay;
  EXPECT_THROW(timedTrial(none), InputError);
  none.replay_periods = {0.01, std::nan("")};
  EXPECT_THROW(timedTrial(none), InputError);
}

TEST(Executor, APlanThatNeverLeavesTheStartEndsTheTrialAsNeverMovedNotReachedEnd) {
  for (std::int64_t edges : {0, 7}) {
    OpenScenario sc;  // its checker would call anything a success
    StayingPlanner planner(edges);
    ExecutorSettings set;
    set.clock = ClockKind::fixed;
    Rng rng(1);
    const TrialResult r = runTrial(sc, planner, set, rng);
    EXPECT_EQ(r.end, "never-moved") << edges;
    EXPECT_FALSE(r.left_start);
    EXPECT_FALSE(r.trace.reached_end);
    EXPECT_FALSE(r.verdict.success);
    const std::string want = edges == 0 ? "roadmap-disconnected:" : "plan-never-left-start:";
    EXPECT_EQ(r.verdict.reason.rfind(want, 0), 0u) << r.verdict.reason;
  }
  OpenScenario sc;
  CreepingPlanner creeping;
  const TrialResult moved = fixedClockTrial(sc, creeping, 0.01);
  EXPECT_EQ(moved.end, "reached-end");
  EXPECT_TRUE(moved.left_start);
  EXPECT_TRUE(moved.verdict.success);
}

TEST(Executor, WithoutAnyPlanTheCheckersReasonStandsThoughTheRobotNeverMoved) {
  OpenScenario sc;
  sc.verdict = {false, "not-finished: the task's last step was never reached"};
  HopelessPlanner planner;
  const TrialResult r = fixedClockTrial(sc, planner, 0.1, 2.0);
  EXPECT_EQ(r.end, "time-cap");
  EXPECT_FALSE(r.left_start);
  EXPECT_FALSE(r.verdict.success);
  EXPECT_EQ(r.verdict.reason, sc.verdict.reason);  // not "roadmap-disconnected" nor "plan-never..."
}

}  // namespace
}  // namespace strm::core
