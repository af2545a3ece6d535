// Closed-loop trials on one thread (full-serial and the Baxter no-edge case): a short fixed-clock
// nav2d trial succeeds and repeats byte for byte, a disconnected roadmap says so, a timed trial
// replayed from its cycles.csv rows repeats it, and a recorded real-clock case that collided
// replays without a collision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "environments/nav2d/nav2d.hpp"
#include "experiments/families.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/schema.hpp"
#include "experiments/trial.hpp"
#include "tests/support/nav2d_model.hpp"
#include "tests/support/sanitized.hpp"
#include "tests/support/temp_dir.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {
namespace {

using strm::testing::nav2dModel;

TrialSetup smallSetup(const std::string& variant, long seed) {
  TrialSetup s;
  s.family = &family("nav2d");
  s.model = &nav2dModel();
  s.variant = variants::namedVariant(variant);
  s.planner = s.family->planner;
  s.planner.initial_samples = 1200;
  s.executor = s.family->executor;
  s.executor.clock = core::ClockKind::fixed;
  s.executor.fixed_period = 0.1;
  s.executor.time_cap = 60.0;
  s.executor.record_wall_times = false;
  s.seed = seed;
  return s;
}

TEST(ClosedLoop, AUniformBaxterRoadmapWithNoEdgeEndsNeverMovedAndSaysTheRoadmapIsDisconnected) {
  // Fig. 9's old "no biased sampling" row: 1200 uniform samples in 7-D, none within eps of
  // another, so the only plan is the start vertex's temporal arcs: not "reached-end".
  const Family& f = family("baxter");
  static const core::TaskModel model = core::learnTaskModel(f.demonstrations(0), f.learn);
  TrialSetup s;
  s.family = &f;
  s.model = &model;
  s.variant = variants::namedVariant("no-biased-sampling");
  s.planner = f.planner;
  s.executor = f.executor;
  s.executor.clock = core::ClockKind::fixed;
  s.executor.record_wall_times = false;
  s.seed = 100000;
  const TrialOutcome o = runTrial(s);
  EXPECT_EQ(o.result.end, "never-moved");
  EXPECT_FALSE(o.result.verdict.success);
  EXPECT_EQ(o.result.verdict.reason.rfind("roadmap-disconnected:", 0), 0u)
      << o.result.verdict.reason;
  const auto row = *splitCsv(trialRow(s, o));
  const auto col = [&](std::string_view name) {
    return row[std::find(kTrialColumns.begin(), kTrialColumns.end(), name) - kTrialColumns.begin()];
  };
  EXPECT_EQ(col("end"), "never-moved");
  EXPECT_EQ(col("left_start"), "0");
  EXPECT_EQ(col("roadmap_edges"), "0");
  EXPECT_EQ(col("failure_reason").rfind("roadmap-disconnected", 0), 0u);
  EXPECT_EQ(col("connection"), "radius");
  EXPECT_EQ(col("clock"), "fixed");
}

TEST(ClosedLoop, AShortFixedClockNav2dTrialSucceeds) {
  // One search thread, so the outcome cannot depend on how two threads interleave.
  TrialOutcome o = runTrial(smallSetup("full-serial", 1));
  EXPECT_TRUE(o.result.verdict.success) << o.result.verdict.reason;
  EXPECT_EQ(o.result.end, "reached-end");
  EXPECT_TRUE(o.result.cycles.back().landmarks_moved);  // the beacon jumped during the trial
  // The executor kept the motion the robot was committed to at the jump, from where it stood.
  ASSERT_GE(o.result.move_sample, 0);
  ASSERT_GE(o.result.committed_at_move.size(), 2u);
  EXPECT_EQ(o.result.committed_at_move.front(),
            o.result.trace.q[static_cast<std::size_t>(o.result.move_sample)]);
  // homotopy_changed compares the path executed from the jump with the plan committed to at it:
  // "0" when they are the same path, "1" when one of them loops once around an obstacle.
  const std::vector<core::Vec> executed(o.result.trace.q.begin() + o.result.move_sample,
                                        o.result.trace.q.end());
  o.result.committed_at_move = executed;
  EXPECT_EQ(homotopyChanged(o), "0");
  const auto* nav = dynamic_cast<const environments::nav2d::Nav2dScenario*>(o.scenario.get());
  ASSERT_NE(nav, nullptr);
  const environments::nav2d::Circle& obstacle = nav->world().obstacles().front();
  std::vector<core::Vec> detour = {executed.front()};
  for (int i = 0; i <= 32; ++i) {  // a small circle about the obstacle's centre, then back
    const double a = 2.0 * M_PI * i / 32;
    core::Vec q(2);
    q << obstacle.centre.x() + 0.1 * obstacle.radius * std::cos(a),
        obstacle.centre.y() + 0.1 * obstacle.radius * std::sin(a);
    detour.push_back(q);
  }
  detour.insert(detour.end(), executed.begin(), executed.end());
  o.result.committed_at_move = detour;
  EXPECT_EQ(homotopyChanged(o), "1");
  // Not a nav2d case (here: none at all): empty.
  EXPECT_EQ(homotopyChanged(TrialOutcome{}), "");
}

// One search thread: bidijkstra-par's work counters (settled, relaxed, evaluations) depend on how
// its two threads interleave, and among equal-cost optima it may meet at another vertex.
TEST(ClosedLoop, UnderTheFixedClockATrialIsDeterministicByteForByte) {
  const TrialSetup s = smallSetup("full-serial", 3);
  const TrialOutcome a = runTrial(s), b = runTrial(s);
  EXPECT_EQ(trialRow(s, a), trialRow(s, b));
  EXPECT_EQ(cycleRows(s, a), cycleRows(s, b));
  EXPECT_FALSE(cycleRows(s, a).empty());
}

TEST(ClosedLoop, ATimedTrialReplayedFromItsCyclesCsvRepeatsIt) {
  // The scaled clock (10 x the measured cycle, so the 18 s task takes about 2 s) stands in for
  // the real one: its periods vary from run to run, so only the replay repeats it. How many
  // cycles fit depends on this machine's speed.
  TrialSetup s = smallSetup("full-serial", 2);
  s.executor.clock = core::ClockKind::scaled;
  s.executor.slowdown = 10.0;
  s.executor.record_wall_times = true;
  const TrialOutcome recorded = runTrial(s);
  ASSERT_GE(recorded.result.cycles.size(), 2u);
  const strm::testing::TempDir dir;
  const std::string csv = dir.write("cycles.csv", cycleHeader() + "\n" + cycleRows(s, recorded));
  TrialSetup replay = s;
  replay.executor.clock = core::ClockKind::replay;
  replay.executor.slowdown = 1.0;
  replay.executor.replay_periods =
      recordedCyclePeriods(csv, s.variant.name, "nav2d", s.seed, s.planner.initial_samples);
  ASSERT_EQ(replay.executor.replay_periods.size(), recorded.result.cycles.size());
  const TrialOutcome again = runTrial(replay);
  ASSERT_EQ(again.result.cycles.size(), recorded.result.cycles.size());
  for (std::size_t i = 0; i < again.result.cycles.size(); ++i) {
    EXPECT_EQ(again.result.cycles[i].sim_time, recorded.result.cycles[i].sim_time) << i;
    EXPECT_EQ(again.result.cycles[i].plan_cost, recorded.result.cycles[i].plan_cost) << i;
  }
  EXPECT_EQ(again.result.end, recorded.result.end);
  EXPECT_EQ(again.result.trace.q.back(), recorded.result.trace.q.back());
  EXPECT_EQ(again.result.verdict.success, recorded.result.verdict.success);

  // What cannot be replayed says why.
  const auto refused = [&](const std::string& path, long seed) {
    try {
      recordedCyclePeriods(path, s.variant.name, "nav2d", seed, s.planner.initial_samples);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused(csv, 3).find("no cycles of variant full-serial, scenario nav2d, seed 3"),
            std::string::npos);
  EXPECT_NE(refused(dir.write("t.csv", trialHeader() + "\n"), 2).find("not a cycles.csv"),
            std::string::npos);
  TrialSetup fixed = smallSetup("full-serial", 2);
  fixed.executor.time_cap = 1.0;
  const std::string untimed =
      dir.write("fixed.csv", cycleHeader() + "\n" + cycleRows(fixed, runTrial(fixed)));
  EXPECT_NE(refused(untimed, 2).find("record no wall time"), std::string::npos);
}

TEST(ClosedLoop, TheRealClockRunOfNav2dSeed9001ReplayedFromItsCyclesDoesNotCollide) {
  // A real-clock `full` trial on a seed outside the project's sets (default settings, 90 s cap),
  // replayed from its cycles.csv as `strm run --replay-clock` does. Its robot joined the roadmap
  // by a motion that Box2D accepted 7e-8 m from a disc; the hand-over points of the ~0.5 ms cycles
  // that followed on it were rounded anew, Box2D found one inside the disc and the executor
  // stopped there ("collision" at t = 16 s). The one-thread search finds the same plans.
  // The collision comes after 3600 cycles, none of which can be left out; the sanitizer passes,
  // at several times the cost a cycle, leave this one case to the release pass.
  if (strm::testing::sanitized()) GTEST_SKIP() << "a 3600-cycle replay: the release pass runs it";
  const strm::testing::TempDir dir;
  const std::string csv = dir.file("cycles.csv");
  const std::string gz = std::string(STRM_SOURCE_DIR) +
                         "/tests/experiments/data/nav2d-9001-full-collision.cycles.csv.gz";
  ASSERT_EQ(std::system(("gzip -dc '" + gz + "' > '" + csv + "'").c_str()), 0) << gz;
  TrialSetup s;
  s.family = &family("nav2d");
  s.model = &nav2dModel();
  s.variant = variants::namedVariant("full-serial");
  s.planner = s.family->planner;
  s.executor = s.family->executor;
  s.scenario = s.family->scenario_settings;
  s.executor.time_cap = 90.0;
  s.seed = 9001;
  s.executor.clock = core::ClockKind::replay;
  s.executor.replay_periods =
      recordedCyclePeriods(csv, "full", "nav2d", s.seed, s.planner.initial_samples);
  ASSERT_GT(s.executor.replay_periods.size(), 3000u);
  const TrialOutcome o = runTrial(s);
  EXPECT_NE(o.result.end, "collision") << o.result.verdict.reason;
  EXPECT_EQ(o.result.verdict.reason.rfind("collision", 0), std::string::npos)
      << o.result.verdict.reason;
}

}  // namespace
}  // namespace strm::experiments
