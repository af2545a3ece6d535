#pragma once
// The closed-loop executor (paper §IV-C, Fig. 5; docs/design.md §7): a simulator that owns the true
// world (a Scenario) and drives a ReplanningPlanner cycle after cycle.
#include <functional>
#include <string>
#include <vector>

#include "core/replanning_planner.hpp"
#include "core/scenario.hpp"
#include "core/sensing.hpp"

namespace strm::core {

enum class ClockKind {
  real,   ///< simulated time advances by each cycle's measured wall time (the paper's setting)
  fixed,  ///< each cycle advances `fixed_period`; deterministic for a seed
  /// simulated time advances `slowdown` x each cycle's measured wall time: a machine `slowdown`
  /// times slower than this one (the deadline, hand-over horizon, min_period and pauses all see
  /// the scaled duration; slowdown 1 is the real clock)
  scaled,
  /// each cycle advances the period recorded for it (`replay_periods`, e.g. the wall times of an
  /// earlier real-clock trial's cycles.csv: `strm run --replay-clock`), so a real-clock trial can
  /// be rerun deterministically; cycles past the recording advance `fixed_period`
  replay,
};

/// The loop axis's effect on the executor (variants/loop/loop.hpp declares its policies).
enum class Loop {
  kReplan,    ///< sense, plan and hand over a plan every cycle (the paper's closed loop)
  kOpenLoop,  ///< one plan for the initial landmarks, executed to its end (Fig. 9 "No Replanning")
};

/// "real" | "fixed" | "scaled" | "replay", as specs and trials.csv spell a clock.
const char* clockName(ClockKind clock);
/// Whether simulated time follows measured wall time (real or scaled): such runs' timings depend
/// on the machine and its load.
inline bool measuresWallTime(ClockKind clock) {
  return clock == ClockKind::real || clock == ClockKind::scaled;
}

/// The executor's source of wall time: seconds on a monotonic clock. Empty: std::chrono's
/// steady_clock. Tests inject a clock the planner advances by a known amount per cycle.
using WallClock = std::function<double()>;

struct ExecutorSettings {
  double deadline = 0.25;  ///< s, from sensing to plan hand-over (paper: 250 ms)
  ClockKind clock = ClockKind::real;
  double fixed_period = 0.1;           ///< s of simulated time per cycle under the fixed clock
  double slowdown = 1.0;               ///< scaled clock: simulated s per measured wall s, > 0
  std::vector<double> replay_periods;  ///< replay clock: s of simulated time of cycle 0, 1, ...
  double time_cap = 120.0;             ///< s of simulated time before the trial is cut off
  /// Cap on replanning cycles. A fast planner replans back to back thousands of times a second
  /// under the real clock: a trial can take tens of thousands of cycles.
  int max_cycles = 1000000;
  /// s: under the real (or scaled) clock, a cycle starts no sooner than this after the previous one
  /// started (a sensor's rate; the update period recorded is still the cycle's own wall time). 0:
  /// back to back, the paper's setting.
  double min_period = 0.0;
  Loop loop = Loop::kReplan;      ///< replan every cycle, or one plan executed open loop
  bool record_wall_times = true;  ///< false: wall-clock fields recorded as 0 (byte-identical runs)
  double horizon_factor = 1.5;    ///< real/scaled: hand-over horizon / previous cycle's duration
  double min_horizon = 0.02;      ///< s, smallest hand-over horizon under the real/scaled clock
  int keep_plans = 12;            ///< plans kept in the result for pictures (spread over the trial)
  /// What the robot's sensor reports of the landmarks (defaults: the truth at every cycle).
  SensingSettings sensing;
  /// What a cycle plans for (the `prediction` axis; default: the last reading).
  PredictionSettings prediction;
  /// Expected seconds the robot spends in each task step, for predictions of a step's landmarks
  /// (the model's expected durations x its frame period); empty: every step is planned for the
  /// hand-over time.
  std::vector<double> step_seconds;
};

/// One replanning cycle's record (a row of cycles.csv).
struct CycleRecord {
  int cycle = 0;
  double sim_time = 0.0;  ///< s, simulated time at which the cycle sensed the landmarks
  double wall_ms = 0.0;   ///< whole cycle, ms (expand + reevaluate + search + overhead)
  double expand_ms = 0.0, reevaluate_ms = 0.0, search_ms = 0.0;
  std::int64_t settled = 0, relaxed = 0, cost_evaluations = 0;
  std::int64_t roadmap_vertices = 0, roadmap_edges = 0;
  bool found = false;
  double plan_cost = 0.0;  ///< +inf written as "inf" when no plan
  bool deadline_missed = false;
  int step = 0;                  ///< task step the plan started from
  bool landmarks_moved = false;  ///< the scripted landmark move has happened by this cycle
  bool reading_changed = false;  ///< the sensor's reading differs from the previous cycle's
  /// Moving obstacles (CycleStats): edges re-checked or marked, exact edge-obstacle tests.
  std::int64_t edges_invalidated = 0, obstacle_checks = 0;
};

/// How a trial ended.
struct TrialResult {
  Verdict verdict;  ///< the scenario's checker on the executed trace
  /// "reached-end", "time-cap", "cycle-cap", "collision", "plan-ended" (open loop) or
  /// "never-moved": the robot got to step S-1 on plans that never left its start configuration
  /// (the verdict then fails with "roadmap-disconnected" when the roadmap had no edge, else
  /// "plan-never-left-start"); such a trial is not "reached-end"
  std::string end;
  ExecutedTrace trace;
  std::vector<CycleRecord> cycles;
  int pauses = 0;              ///< cycles after the first that ended past their deadline
  double sim_time = 0.0;       ///< s at the end of the trial
  bool left_start = false;     ///< the executed motion ever left the start configuration
  double initialize_ms = 0.0;  ///< wall time of the untimed initial roadmap construction
  std::vector<std::pair<double, Plan>> plans;  ///< a few plans with the time they were made
  /// The trace sample at which the scenario first reported its landmarks moved (-1: never).
  int move_sample = -1;
  /// The motion the robot was committed to at that sample: its configuration there, then the
  /// remaining waypoints of the plan it was following (empty if the landmarks never moved). The
  /// executed path after the move is trace.q[move_sample..]; comparing the two tells whether the
  /// replanner changed homotopy class (nav2d's homotopy_changed column).
  std::vector<Vec> committed_at_move;
};

/// Runs one closed-loop trial.
///
/// Timing model: a cycle that starts at simulated time t senses the landmarks and plans from the
/// state the robot will be in at t + h on its committed motion, where h, the hand-over horizon,
/// is the cycle's expected duration: `fixed_period` under the fixed clock, otherwise
/// horizon_factor x the previous cycle's duration (at least min_horizon), never more than the
/// deadline. The plan takes effect at t + max(h, dt), dt = the cycle's duration (its measured
/// wall time under the real clock, slowdown x that under the scaled one, fixed_period under the
/// fixed one); the next cycle
/// starts as soon as this one ends (t + dt). A cycle with dt > deadline is a pause: the robot
/// holds still from t + h (<= the deadline) until the plan arrives. (A cycle that ends between
/// t + h and the deadline also holds the robot briefly; that is not counted as a pause.)
/// The robot follows plans at its velocity limits (Environment::travelTime); its task progress is
/// the step of the last plan point it has reached. The trial ends when the robot is at step S-1
/// with no motion left on its plan, on the time or cycle cap, or when its motion collides with
/// the true obstacles or (at a trace sample, or between two: Scenario::movingClearance) a moving
/// one. The first cycle (robot at rest) is not counted as a pause. Moving obstacles are read by a
/// second sensor with the landmarks' settings (seeded apart) into Forecast::obstacles; with any,
/// a cycle that finds no plan holds the robot at its hand-over point (going on along a plan
/// that an obstacle now blocks would drive into it).
/// CycleRecord::wall_ms is always the measured time (`wall_clock`), unscaled.
TrialResult runTrial(Scenario& scenario, ReplanningPlanner& planner,
                     const ExecutorSettings& settings, Rng& rng, const WallClock& wall_clock = {});

}  // namespace strm::core
