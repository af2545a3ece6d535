#pragma once
// Every number of the Baxter powder-transfer task (paper §V-B, Figs. 7-9; docs/design.md §8):
// robot, scene, demonstrator, scenario generator and success checker. Positions are in Baxter's
// base frame (x forward, y to the robot's left, z up), metres; angles in radians unless the name
// says deg. Defaults follow docs/baxter.md's "powder-transfer scene".

#include <numbers>
#include "core/motion.hpp"

namespace strm::environments::baxter {

inline constexpr double kDeg = std::numbers::pi / 180.0;  ///< rad per degree

struct Params {
  // --- robot ---
  bool right_arm = false;           ///< use the right arm (mirrored mount) instead of the left
  double spoon_length = 0.15;       ///< m, spoon tip offset along the hand's z axis (> 0)
  double spoon_radius = 0.012;      ///< m, collision radius of the spoon shaft (hand to tip)
  double joint_speed = 1.0;         ///< rad/s, planning velocity of every joint (<= URDF limit)
  double motion_resolution = 0.02;  ///< rad, Euclidean joint-space step of motion checks
  bool self_collision = true;       ///< check shoulder/upper-arm capsules against wrist/hand/spoon
  /// m, padding around the paper-towel roll, the lamp shade and the robot's body (not the table
  /// and the bucket, which the spoon works next to and inside). The true scene uses 0; the
  /// planner's scene uses planning_margin.
  double collision_margin = 0.0;
  /// m, the planner's collision_margin. Motions are checked every motion_resolution rad, and a
  /// link 1 m from the shoulder moves 2 cm between samples: without a margin the executor, which
  /// checks other sub-segments of the same motions, found grazes of the lamp shade and the roll
  /// in 2 of 40 real-clock trials.
  double planning_margin = 0.003;

  // --- table (a box whose top face is the working surface) ---
  double table_top = -0.155;      ///< m, z of the table top
  double table_thickness = 0.05;  ///< m
  double table_x_min = 0.54;      ///< m
  double table_x_max = 1.46;      ///< m
  double table_y_min = -0.46;     ///< m
  double table_y_max = 0.62;      ///< m (the reference's 0.46, widened so the bucket stands on it)

  // --- bucket: an open container (walls only) standing on the table ---
  double bucket_x = 0.65;       ///< m, centre
  double bucket_y = 0.45;       ///< m, centre
  double bucket_radius = 0.10;  ///< m, outer radius
  double bucket_height = 0.15;  ///< m, wall height above the table top
  double bucket_wall = 0.01;    ///< m, wall thickness
  int bucket_segments = 16;     ///< number of flat wall panels approximating the cylinder

  // --- bowl: the landmark (a solid cylinder for the arm links; the spoon may enter it) ---
  double bowl_radius = 0.08;  ///< m
  double bowl_height = 0.06;  ///< m, rim height above the table top
  /// Permissible region of the bowl's and the roll's centres (Fig. 8): the patch of the table in
  /// front of the robot where a tool-down pose over the bowl is reachable and clear of the bucket.
  double bowl_x_min = 0.62;     ///< m
  double bowl_x_max = 0.80;     ///< m
  double bowl_y_min = -0.08;    ///< m
  double bowl_y_max = 0.24;     ///< m
  double bowl_min_move = 0.12;  ///< m, least distance of the scripted bowl move

  // --- paper-towel roll: a vertical cylinder standing on the table ---
  double roll_radius = 0.06;     ///< m
  double roll_height = 0.28;     ///< m
  double roll_clearance = 0.02;  ///< m, least gap between the roll and the bowl

  // --- lamp shade: a solid cylinder hanging above the table ---
  double lamp_x = 0.70;       ///< m, centre
  double lamp_y = 0.25;       ///< m
  double lamp_radius = 0.15;  ///< m
  double lamp_height = 0.20;  ///< m
  /// m, z of its lower face. The reference suggests 0.40; there no collision-free tool-down pose
  /// exists over a bowl under the shade's footprint (the vertical forearm rises to ~0.45), so the
  /// task would be infeasible for half the region. At 0.50 it still blocks the forearm.
  double lamp_bottom = 0.50;

  // --- task geometry (demonstrator and checker) ---
  double level_tilt_deg = 25.0;  ///< deg, the spoon is "level" while its tilt is below this
  double dump_tilt_deg = 60.0;   ///< deg, a tilt at least this large dumps the powder
  /// deg, how far the demonstrator tips the spoon to dump. 82 rather than 75: a plan follows the
  /// learned dump only as closely as the roadmap's vertices allow (~10-20 deg short at the peak
  /// with the default roadmap), and at 75 the peak often stayed just under dump_tilt_deg. Near 90
  /// the dump is out of reach over much of the bowl region.
  double demo_dump_tilt_deg = 82.0;
  double demo_dump_lean_deg = 45.0;   ///< deg, yaw of the direction the shaft tips to (0 = +x)
  double demo_scoop_tilt_deg = 20.0;  ///< deg, tilt of the spoon as it dips into the bucket
  double scoop_depth = 0.03;          ///< m, the tip is "inside the bucket" this far below the rim
  double carry_height = 0.10;  ///< m, demonstrated tip height above the bowl rim when over it
  double miss_margin = 0.10;   ///< m, a tilt within bowl radius + this is "missed-bowl",
                               ///< farther away it is "spilled"

  // --- demonstrator ---
  int demonstrations = 11;        ///< number of demonstrations (paper: 11)
  double dt = 0.1;                ///< s, time between demonstration frames
  double demo_speed = 0.5;        ///< rad/s, nominal joint speed of demonstrated motion
  double timing_jitter = 0.2;     ///< relative, segment durations are scaled by 1 +- this
  double position_jitter = 0.01;  ///< m, keyframe position noise (uniform per axis, +-)

  // --- scenarios ---
  int cases = 10;  ///< number of default seeded test cases (paper: 10)
  /// jump: the scripted move of BaxterScenario; otherwise the bowl starts moving at that move's
  /// trigger and keeps moving in the bowl region (core::MovingPoint) at landmark_speed m/s.
  core::MotionKind landmark_motion = core::MotionKind::kJump;
  double landmark_speed = 0.0;  ///< m/s of a moving bowl (not of the scripted move)

  // --- moving obstacles (docs/design.md §18): a person's hand crossing the carry path ---
  int moving_obstacles = 0;  ///< hands (balls) that move on their own from the start of the trial
  /// crossing only: to and fro along x (the region's longest side) at a seeded height and y
  core::MotionKind obstacle_motion = core::MotionKind::kCrossing;
  double obstacle_speed = 0.0;  ///< m/s of each hand
  double moving_radius = 0.05;  ///< m, radius of the ball that stands for a hand
  /// The region of a hand's centre: x from the front of the robot to the table's far side; y in
  /// the gap between the bowl region and the bucket, which every carry from the bucket to a bowl
  /// crosses; z from the bowl rim to above the spoon's carry height (the spoon and the hand).
  double obstacle_x_min = 0.45;   ///< m
  double obstacle_x_max = 1.00;   ///< m
  double obstacle_y_min = 0.27;   ///< m
  double obstacle_y_max = 0.32;   ///< m
  double obstacle_z_min = -0.05;  ///< m
  double obstacle_z_max = 0.20;   ///< m
  /// m, least gap between a hand's whole line and the arm at the start and at the tool-down
  /// poses over both bowl positions (a draw that comes nearer is repeated): the start and the
  /// bowls stay reachable wherever the hand is.
  double obstacle_clearance = 0.02;
};

}  // namespace strm::environments::baxter
