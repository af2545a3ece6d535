#pragma once
// The result schema of a run folder (docs/design.md §9): column names of trials.csv and cycles.csv,
// in order. results/README.md documents every column; tests/experiments/test_schema.cpp pins them.
#include <array>
#include <string_view>

namespace strm::experiments {

/// Bumped whenever a column is added, removed, renamed or changes meaning. 3: homotopy_changed,
/// left_start, connection, connect_k, slowdown (trials.csv) and slowdown (cycles.csv) added; end
/// may be "never-moved".
/// 4: prediction, reading_changes and the moving-world settings (landmark_motion, landmark_speed,
/// reading_period_ms, sensor_noise, occlusion_rate, occlusion_s) in trials.csv, reading_changed in
/// cycles.csv; moving obstacles: revalidation, moving_obstacles, obstacle_motion, obstacle_speed,
/// moving_clearance_m and obstacle_checks_mean in trials.csv, edges_invalidated and
/// obstacle_checks in cycles.csv.
/// 5: model (the task model learned or read: hmm | tp-gmm) at the end of trials.csv.
inline constexpr int kSchemaVersion = 5;

inline constexpr std::array<std::string_view, 64> kTrialColumns = {"schema_version",
                                                                   "variant",
                                                                   "scenario",
                                                                   "seed",
                                                                   "success",
                                                                   "failure_reason",
                                                                   "end",
                                                                   "pauses",
                                                                   "cycles",
                                                                   "no_plan_cycles",
                                                                   "update_mean_ms",
                                                                   "update_median_ms",
                                                                   "update_p95_ms",
                                                                   "update_max_ms",
                                                                   "search_mean_ms",
                                                                   "expand_mean_ms",
                                                                   "reevaluate_mean_ms",
                                                                   "settled_mean",
                                                                   "relaxed_mean",
                                                                   "cost_evaluations_mean",
                                                                   "sim_time_s",
                                                                   "roadmap_vertices",
                                                                   "roadmap_edges",
                                                                   "first_plan_cost",
                                                                   "last_plan_cost",
                                                                   "landmarks_moved",
                                                                   "reading_changes",
                                                                   "homotopy_changed",
                                                                   "left_start",
                                                                   "search",
                                                                   "sampling",
                                                                   "view",
                                                                   "loop",
                                                                   "collision",
                                                                   "validity",
                                                                   "backend",
                                                                   "prediction",
                                                                   "revalidation",
                                                                   "n0",
                                                                   "k",
                                                                   "eps",
                                                                   "connection",
                                                                   "connect_k",
                                                                   "states",
                                                                   "deadline_ms",
                                                                   "clock",
                                                                   "fixed_period_ms",
                                                                   "slowdown",
                                                                   "time_cap_s",
                                                                   "initial_roadmap_ms",
                                                                   "learn_ms",
                                                                   "trial_wall_s",
                                                                   "landmark_motion",
                                                                   "landmark_speed",
                                                                   "reading_period_ms",
                                                                   "sensor_noise",
                                                                   "occlusion_rate",
                                                                   "occlusion_s",
                                                                   "moving_obstacles",
                                                                   "obstacle_motion",
                                                                   "obstacle_speed",
                                                                   "moving_clearance_m",
                                                                   "obstacle_checks_mean",
                                                                   "model"};

inline constexpr std::array<std::string_view, 25> kCycleColumns = {"schema_version",
                                                                   "variant",
                                                                   "scenario",
                                                                   "seed",
                                                                   "n0",
                                                                   "slowdown",
                                                                   "cycle",
                                                                   "sim_time_s",
                                                                   "wall_ms",
                                                                   "expand_ms",
                                                                   "reevaluate_ms",
                                                                   "search_ms",
                                                                   "settled",
                                                                   "relaxed",
                                                                   "cost_evaluations",
                                                                   "roadmap_vertices",
                                                                   "roadmap_edges",
                                                                   "found",
                                                                   "plan_cost",
                                                                   "deadline_missed",
                                                                   "step",
                                                                   "landmarks_moved",
                                                                   "reading_changed",
                                                                   "edges_invalidated",
                                                                   "obstacle_checks"};

/// The columns of either file that hold wall-clock times: the only ones that differ between two
/// runs of the same fixed-clock sweep (tests compare everything else).
inline constexpr std::array<std::string_view, 14> kWallTimeColumns = {
    "update_mean_ms", "update_median_ms",   "update_p95_ms",      "update_max_ms", "search_mean_ms",
    "expand_mean_ms", "reevaluate_mean_ms", "initial_roadmap_ms", "learn_ms",      "trial_wall_s",
    "wall_ms",        "expand_ms",          "reevaluate_ms",      "search_ms"};

}  // namespace strm::experiments
