#pragma once
// A seeded test case of the powder-transfer task (paper §V-B; docs/design.md §8) and its success
// checker.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "environments/baxter/capsule_scene.hpp"
#include "environments/baxter/params.hpp"
#include "environments/baxter/scene.hpp"

namespace strm::environments::baxter {

/// The demonstrated dump is feasible over the bowl at `bowl_xy` in `scene`: from a tool-down pose
/// at carry height the spoon tips about its tip to Params::demo_dump_tilt_deg towards
/// Params::demo_dump_lean_deg, as the demonstrator does it, every 5 deg solved by IK from the
/// previous solution (a few seeds), with no contact with the fixed world (roll, lamp shade, ...)
/// nor, for the arm links, with the bowl. The learned model knows only that one dump (the
/// demonstrations never saw the roll), so with the roll in the sweep of the tipping hand (beside
/// the bowl, opposite the lean direction) the task cannot be done by imitation at all; the
/// generator rejects such draws.
bool dumpFeasible(const Scene& scene, const Eigen::Vector2d& bowl_xy);

/// A collision-free, tool-down pose with the spoon tip Params::carry_height over the bowl at
/// `bowl_xy` (IK from the task seed and three turns of s0 beside it), if one is found.
std::optional<Joints> bowlPose(const Scene& scene, const Eigen::Vector2d& bowl_xy);

/// One test case. The bowl and the paper-towel roll are drawn uniformly from the permissible
/// region (the roll redrawn while it overlaps the bowl, with Params::roll_clearance); the lamp
/// shade is fixed. The bowl's second position is drawn at construction too (in the region, clear
/// of the roll, at least Params::bowl_min_move from the first). Both bowl positions and the
/// start are checked to be usable: a collision-free tool-down pose over each bowl exists (IK from
/// the task seed), the demonstrated dump (tipping the spoon about its tip to demo_dump_tilt_deg
/// towards demo_dump_lean_deg) is collision-free over each bowl — a roll standing in the dump's
/// sweep makes the learned task impossible, since the demonstrations know only that dump — and
/// the start (readyConfiguration) is valid; otherwise the draw is repeated.
///
/// Scripted move (advance): once, when the task step s >= states / 3 (past the scoop), the spoon
/// is level (tilt < level_tilt_deg) and its tip is horizontally within the bowl's radius of the
/// bowl centre — i.e. the spoon is over the bowl and has not begun to dump — the bowl jumps to its
/// second position.
///
/// Moving bowl (Params::landmark_motion other than jump): from that trigger on the bowl follows a
/// core::MovingPoint in the bowl region at Params::landmark_speed, seeded by the case's seed,
/// instead of moving once.
///
/// Moving obstacles (Params::moving_obstacles > 0; docs/design.md §18): balls of moving_radius
/// (a person's hand) whose centres go to and fro along x (crossing, at obstacle_speed) inside the
/// region [obstacle_x_min, obstacle_x_max], at a y in [obstacle_y_min, obstacle_y_max] and a z in
/// [obstacle_z_min, obstacle_z_max] drawn per hand with its start and first sense from a stream
/// of their own (the static case is the same with or without them). A draw whose whole line
/// comes within moving_radius + obstacle_clearance of the arm (any capsule, the spoon included)
/// at the start or at the tool-down poses over either bowl position is repeated, so those stay
/// reachable wherever the hand is. Contact: a capsule of the arm (spoon included) within a
/// ball's radius, tested at the trace samples and between them every motion_resolution rad
/// with the centre moving straight between the samples' times (movingClearance).
///
/// Success (judge), first failure reported:
///  1. "collision: link L with O at sample i" — every trace sample and the straight segments
///     between samples at Params::motion_resolution, against the fixed world, and the arm links
///     and hand (not the spoon) against the bowl at the sample's landmark position; before them
///     at each sample, "collision-moving: ... at sample i" — contact with a moving obstacle on
///     the motion into it (see above);
///  2. "no-scoop" — the spoon tip never went inside the bucket (tipInsideBucket);
///  3. "no-dump" — after the scoop the tilt never reached dump_tilt_deg;
///  4. "spilled" — between the last sample inside the bucket before the dump and the dump, the
///     spoon first tilted beyond level_tilt_deg with its tip farther than bowl radius +
///     miss_margin from the (current) bowl;
///  5. "missed-bowl" — the dump (first sample at dump_tilt_deg) had the tip farther than the bowl
///     radius from the current bowl centre, or below its rim, or the tilt began within
///     radius + miss_margin of the bowl but outside its radius;
///  6. "not-finished" — the trace did not reach the end of the task.
class BaxterScenario : public core::Scenario {
 public:
  BaxterScenario(const Params& params, long seed);

  std::string family() const override { return "baxter"; }
  long seed() const override { return seed_; }
  const core::Environment& environment() const override { return *scene_; }
  /// The same scene with Params::planning_margin of padding around the roll, the lamp shade and
  /// the robot's body (the planner validates in it; the executor and the checker use scene()).
  const core::Environment& planningEnvironment() const override { return *planning_scene_; }
  /// kReference: the FCL planning scene above; kAnalytic: a CapsuleScene over it (same padded
  /// objects, closed-form tests).
  const core::Environment& planningEnvironment(core::CollisionBackend backend) const override;
  core::Vec start() const override { return start_; }
  /// 3 x 1: the bowl centre at rim height.
  core::Landmarks landmarks() const override;
  void advance(const core::Vec& q, int step, int states, double time) override;
  bool landmarksMoved() const override { return moved_; }
  core::Landmarks landmarksAt(double t) const override;
  /// The bowl's region (at its height) when it moves on its own (landmark 0, not under `jump`).
  std::optional<core::Box> landmarkRegion(int l) const override;
  /// The time a moving bowl takes to move a quarter of its radius, or a moving obstacle a
  /// quarter of moving_radius (the shorter); +inf when nothing moves on its own.
  double traceInterval() const override;
  int movingObstacleCount() const override { return static_cast<int>(moving_.size()); }
  core::Balls movingObstaclesAt(double t) const override;
  /// Least distance between a hand and the arm's capsules (spoon included) minus the radii, at
  /// qa, qb and every motion_resolution rad between, each hand's centre taken as moving
  /// straight from its place at ta to its place at tb.
  double movingClearance(const core::Vec& qa, double ta, const core::Vec& qb,
                         double tb) const override;
  core::Verdict judge(const core::ExecutedTrace& trace) const override;
  /// Params::motion_resolution (rad).
  double traceResolution() const override { return params_.motion_resolution; }

  // For renderers and tests.
  const Scene& scene() const { return *scene_; }
  const Params& params() const { return params_; }
  Eigen::Vector2d bowlBefore() const { return bowl_before_; }
  Eigen::Vector2d bowlAfter() const { return bowl_after_; }
  Eigen::Vector2d bowlNow() const { return bowl_now_; }
  Eigen::Vector2d rollXY() const { return scene_->layout().roll_xy; }
  /// Simulated time of the bowl's move (s), or a negative number before it.
  double moveTime() const { return move_time_; }

 private:
  /// Draws the moving obstacles' lines (see the class comment); after the case is drawn.
  void placeObstacles();

  Params params_;
  long seed_;
  std::unique_ptr<Scene> scene_, planning_scene_;
  std::unique_ptr<CapsuleScene> analytic_scene_;  ///< over *planning_scene_
  core::Vec start_;
  Eigen::Vector2d bowl_before_, bowl_after_, bowl_now_;
  core::MovingPoint motion_;               ///< of a moving bowl, from move_time_ on
  std::vector<core::MovingPoint> moving_;  ///< the hands' centres, from time 0
  bool moved_ = false;
  double move_time_ = -1.0;
};

}  // namespace strm::environments::baxter
