#pragma once
// nav2d: the simulated navigation task of the paper (§V-A, Fig. 6). A point robot on a square
// world must start at a fixed place, go once counter-clockwise around a beacon without entering
// it, and stop at a goal. Obstacles are circles, queried through a static Box2D world.
//
// Layout of the default world (W = 10 m, y up), as in Fig. 6a:
//
//   y=10 +-------------------------------+
//        |                    +------+   |   green goal region   [7.5, 9.5] x [7.5, 9.5]
//        |                    | goal |   |
//        |                    +------+   |
//        |        +------+               |   yellow beacon region [3.5, 5.5] x [3.5, 5.5]
//        |        |beacon|               |
//        |        +------+               |
//        |   S                           |   fixed start S = (1.5, 1.5)
//   y=0  +-------------------------------+
//       x=0                            x=10
//
// Landmarks (columns of core::Landmarks, 2 x 2): 0 = beacon centre, 1 = goal.
// Features: phi = [q ; q - beacon ; q - goal] (n = 6).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/environment.hpp"
#include "core/motion.hpp"
#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"

class b2World;  // Box2D, kept out of this header

namespace strm::environments::nav2d {

using Vec2 = Eigen::Vector2d;

/// An axis-aligned rectangle [lo, hi] in world coordinates (m).
struct Region {
  Vec2 lo{0.0, 0.0};  ///< lower-left corner, m
  Vec2 hi{0.0, 0.0};  ///< upper-right corner, m
  /// True when p is inside the closed rectangle.
  bool contains(const Vec2& p) const;
  /// A point drawn uniformly from the rectangle.
  Vec2 sample(core::Rng& rng) const;
  Vec2 centre() const { return 0.5 * (lo + hi); }
};

/// A circular obstacle (a closed disc: touching it is a collision).
struct Circle {
  Vec2 centre{0.0, 0.0};  ///< m
  double radius = 0.0;    ///< m, > 0
};

/// How a test case's obstacles are kept away from the task (Nav2dScenario).
enum class Placement {
  /// The paper's text (§V-A: "32 circular obstacles", placed at random): an obstacle may lie
  /// anywhere except over the start, the goal (start_clearance) and the beacon disc itself, so it
  /// may stand on the loop the robot must drive; worlds without a corridor around the beacon
  /// (before and after its jump) and on to the goal are redrawn.
  paper,
  /// Earlier benchmark: no obstacle within jump + r_b + beacon_clearance (~2.1 m) of the beacon,
  /// a disc that holds the whole loop.
  clear_loop,
};

/// Every setting of the nav2d family. The defaults are the benchmark's task.
struct Params {
  // --- world and robot ---
  double width = 10.0;         ///< W: the world is the square [0, W]^2, m
  double max_speed = 1.0;      ///< robot speed limit, m/s (travelTime = distance / max_speed)
  double beacon_radius = 0.5;  ///< r_b: radius of the beacon disc the robot must not enter, m
  Vec2 start{1.5, 1.5};        ///< fixed start position (lower left), m
  Region beacon_region{{3.5, 3.5}, {5.5, 5.5}};  ///< yellow region: beacon centres drawn here, m
  Region goal_region{{7.5, 7.5}, {9.5, 9.5}};    ///< green region: goals drawn here, m
  double motion_resolution = 0.01;  ///< step for discretised checks (ours are exact), m

  // --- demonstrator ---
  int demonstrations = 7;           ///< number of demonstrations (the paper's 7)
  double demo_dt = 0.1;             ///< time between demonstration frames, s
  double loop_radius_min = 1.5;     ///< smallest loop radius around the beacon, in units of r_b
  double loop_radius_max = 2.0;     ///< largest loop radius around the beacon, in units of r_b
  double loop_growth = 0.15;        ///< loop radius grows by up to this fraction over the loop, so
                                    ///< the path crosses itself where the loop closes; unitless
  double demo_speed_min = 0.45;     ///< slowest nominal demonstration speed, fraction of max_speed
  double demo_speed_max = 0.7;      ///< fastest nominal demonstration speed, fraction of max_speed
  double demo_speed_wobble = 0.2;   ///< largest relative speed modulation within a demo; unitless
  double demo_path_noise = 0.03;    ///< amplitude of smooth lateral path noise, m
  double demo_frame_noise = 0.002;  ///< standard deviation of per-frame position noise, m

  // --- test cases (scenarios) ---
  int obstacles = 32;                      ///< number of circular obstacles (the paper's 32)
  Placement placement = Placement::paper;  ///< where obstacles may stand (see Placement)
  double obstacle_radius_min = 0.2;        ///< smallest obstacle radius, m
  double obstacle_radius_max = 0.6;        ///< largest obstacle radius, m
  double start_clearance = 0.5;     ///< obstacle-free margin around the start and the goal, m
  double beacon_clearance = 0.6;    ///< obstacle-free margin around the beacon disc, at its
                                    ///< initial position and at every position it may jump to, m
  double jump_fraction = 0.1;       ///< beacon jump length as a fraction of W (the paper's 10%)
  double jump_trigger = 0.25;       ///< the beacon jumps when step >= jump_trigger * S; unitless
  double robot_jump_margin = 0.25;  ///< the jumping beacon's path keeps r_b + this from the
                                    ///< robot, m: max_speed x the 250 ms deadline, the farthest
                                    ///< the robot may travel before any planner can react
  double goal_tolerance = 0.5;      ///< success needs the trace to end this close to the goal, m
  double trace_resolution = 0.05;   ///< largest gap between trace samples the checker needs, m
  double passage_width = 0.1;       ///< generated cases keep a corridor at least this wide from
                                    ///< start past the beacon to the goal (grid check), m

  // --- a moving beacon (docs/design.md §17) ---
  /// jump: the scripted jump above; otherwise the beacon starts moving at the jump trigger and
  /// keeps moving inside beacon_region (core::MovingPoint).
  core::MotionKind landmark_motion = core::MotionKind::kJump;
  double landmark_speed = 0.0;  ///< m/s of a moving beacon (not of a jump)

  // --- moving obstacles (docs/design.md §18) ---
  int moving_obstacles = 0;  ///< discs that move on their own from the start of the trial
  /// constant-velocity (bouncing in their region), random-walk, or crossing (to and fro along a
  /// line across the corridor from the start past the beacon to the goal); not jump
  core::MotionKind obstacle_motion = core::MotionKind::kConstantVelocity;
  double obstacle_speed = 0.0;  ///< m/s of each moving disc
  double moving_radius = 0.35;  ///< m, radius of each moving disc
};

/// Throws core::InputError naming the field if a setting is out of range or the regions do not
/// fit the world.
void validate(const Params& params);

/// The nav2d robot and world: a holonomic point robot (d = 2, p(q) = q, k = 2) in [0, W]^2 with
/// static circular obstacles.
///
/// Collision queries go through a static, never-stepped Box2D world (one static body holding a
/// circle fixture per obstacle): a state is checked by an AABB query (broad phase) followed by
/// b2Fixture::TestPoint on every hit (narrow phase); a motion is checked exactly for a point
/// robot — both ends valid, then a b2World::RayCast that reports any crossing (Box2D ignores
/// shapes containing the ray origin, which the end-point test covers). Box2D computes in float,
/// so decisions within about 1e-5 m of an obstacle boundary may go either way.
/// Const methods do not mutate Box2D state (its queries use stack-local traversal), so they are
/// safe from several threads at once. Configurations must have 2 entries (else
/// std::invalid_argument). The beacon is a landmark, not an obstacle: it is not part of
/// validity (the checker judges it).
class World : public core::Environment {
 public:
  /// A world with the given obstacles. Throws core::InputError on invalid params or a non-finite
  /// or non-positive obstacle.
  World(const Params& params, std::vector<Circle> obstacles);
  /// An obstacle-free world (the demonstrations' world).
  explicit World(const Params& params);
  World(const World& other);
  World& operator=(const World& other);
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  ~World() override;

  int dim() const override { return 2; }
  const core::Vec& lowerBounds() const override { return lower_; }
  const core::Vec& upperBounds() const override { return upper_; }
  int pointDim() const override { return 2; }
  core::Vec taskPoint(const core::Vec& q) const override { return q; }
  void taskPointTo(const core::Vec& q, double* out) const override {
    out[0] = q[0];
    out[1] = q[1];
  }
  bool isStateValid(const core::Vec& q) const override;
  /// Exact for a point robot (see the class comment).
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override;
  /// The segment's distance from c exceeds r (exact, in double).
  bool motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                         double r) const override;
  /// The segment's bounding box (a point robot sweeps the segment).
  bool sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const override;
  double motionResolution() const override { return params_.motion_resolution; }
  /// Distance / max_speed, s.
  double travelTime(const core::Vec& a, const core::Vec& b) const override;

  /// True when q lies in the closed square [0, W]^2.
  bool inBounds(const core::Vec& q) const;
  /// True when q is in (or on) an obstacle (Box2D broad + narrow phase); ignores bounds.
  bool inObstacle(const core::Vec& q) const;
  /// True when the segment a -> b meets an obstacle, including a or b lying in one; ignores bounds.
  bool segmentHitsObstacle(const core::Vec& a, const core::Vec& b) const;

  const Params& params() const { return params_; }
  double width() const { return params_.width; }
  const std::vector<Circle>& obstacles() const { return obstacles_; }

 private:
  void build();

  Params params_;
  std::vector<Circle> obstacles_;
  core::Vec lower_, upper_;
  std::unique_ptr<b2World> world_;
};

/// The analytic collision backend of a World: the same bounds, obstacles and settings, checked in
/// closed form in double precision (a state: squared distance to every obstacle centre against its
/// squared radius; a motion: both ends in bounds, then the point-segment distance from every
/// centre, exact for a point robot), every disc grown by kMargin. No Box2D, no broad phase: with
/// 32 discs a linear scan is faster than the tree. Conservative against World, which decides in
/// Box2D's float arithmetic and so can differ within ~1e-4 m of a boundary: whatever this accepts,
/// World accepts (the judge uses World), and the two agree farther than kMargin + 1e-4 m from
/// every boundary (tests/environments/test_nav2d.cpp). Immutable and thread-safe.
class AnalyticWorld : public core::Environment {
 public:
  /// Clearance (m) kept from every obstacle, by this world and by the scenario's reference
  /// planning world (Box2D with every disc grown by it). Box2D decides in float, so its test of a
  /// motion and its tests of parts of that motion (the executor's pieces between hand-over points,
  /// the checker's between trace samples, their ends rounded anew) can disagree near a boundary;
  /// a motion planned this far from every disc has all its parts valid in the true world. Without
  /// it robot joins that graze a disc are accepted, and a later hand-over point on one is found
  /// inside: the trial ends in "collision".
  static constexpr double kMargin = 1e-3;

  /// The robot and world of `world` (copied; `world` need not outlive this object).
  explicit AnalyticWorld(const World& world);

  int dim() const override { return 2; }
  const core::Vec& lowerBounds() const override { return lower_; }
  const core::Vec& upperBounds() const override { return upper_; }
  int pointDim() const override { return 2; }
  core::Vec taskPoint(const core::Vec& q) const override { return q; }
  void taskPointTo(const core::Vec& q, double* out) const override {
    out[0] = q[0];
    out[1] = q[1];
  }
  /// In the closed square and outside every closed disc. Throws std::invalid_argument unless q
  /// has 2 entries, as World.
  bool isStateValid(const core::Vec& q) const override;
  /// Both ends in the square and the segment meets no closed disc (exact).
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override;
  /// As World's.
  bool motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                         double r) const override;
  bool sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const override;
  double motionResolution() const override { return params_.motion_resolution; }
  /// Distance / max_speed, s.
  double travelTime(const core::Vec& a, const core::Vec& b) const override;

  /// Least signed distance (m) from q to the obstacle boundaries (not grown by kMargin) and the
  /// world's edges: negative inside an obstacle or outside the square. For tests.
  double clearance(const core::Vec& q) const;
  /// Least distance (m) from the segment a -> b to an obstacle's boundary, signed: negative when
  /// the segment enters an obstacle (minus the deepest the segment's closest point goes). For
  /// tests.
  double segmentClearance(const core::Vec& a, const core::Vec& b) const;

 private:
  bool inBounds(const core::Vec& q) const;

  Params params_;
  std::vector<Circle> obstacles_;
  core::Vec lower_, upper_;
};

/// The features of the task: FeatureSpec{config_dim 2, point_dim 2, use_config, landmarks {0, 1}}.
core::FeatureSpec featureSpec();

/// The synthetic demonstrator (docs/design.md §8): `params.demonstrations` demonstrations, each
/// with a beacon and a goal drawn uniformly from their regions. Each path starts at params.start,
/// spirals in counter-clockwise to a loop of radius in [loop_radius_min, loop_radius_max] * r_b
/// that starts and ends at the angle theta0 = (angle of goal from beacon) - 90 deg (+ noise), goes
/// once around (radius growing by up to loop_growth, so the path crosses itself where the loop
/// closes) and leaves tangentially for the goal. Smooth (C1) with smooth lateral noise, traversed
/// at a per-demo nominal speed with a smooth speed modulation and gentle start and stop, sampled
/// every demo_dt (last frame exactly at the goal), plus small per-frame noise. Points equal the
/// configurations. A pure function of (params, seed).
core::DemoSet makeDemonstrations(const Params& params, long seed);

/// Axis-aligned description of a generated test case, for renderers and reports.
struct Description {
  double width = 0.0;           ///< W, m
  double beacon_radius = 0.0;   ///< r_b, m
  double goal_tolerance = 0.0;  ///< m
  Vec2 start;                   ///< m
  Region beacon_region, goal_region;
  std::vector<Circle> obstacles;
  Vec2 goal;           ///< m
  Vec2 beacon_before;  ///< beacon centre before the jump, m
  Vec2 beacon_after;   ///< beacon centre after the jump (if it has not happened yet: the
                       ///< position it jumps to unless the robot is in the way), m
  bool moved = false;  ///< the jump has happened
};

/// One nav2d test case (paper §V-A): 32 random circular obstacles (radius uniform in
/// [obstacle_radius_min, obstacle_radius_max], centre uniform in the world) kept start_clearance
/// away from the start and goal, and, by params.placement:
///  - paper: off the initial beacon disc (radius r_b); an obstacle set is redrawn unless a
///    corridor of width passage_width leads from the start once around the beacon disc (a cycle
///    of odd winding about it) and to the goal, for the initial beacon and for the disc it will
///    jump to, and unless the admissible jump directions (below) include two at least 150 deg
///    apart (so that the robot on its loop, 0.8 m or more from the beacon centre, cannot block
///    every direction and have the beacon land on it); a direction is admissible only if its
///    landing disc also leaves such a corridor, so whichever one the robot's position selects
///    was checked;
///  - clear_loop: clear of the disc of radius jump + r_b + beacon_clearance around the initial
///    beacon (which holds every disc the beacon may jump to, with margin); obstacle sets that
///    leave no corridor from the start via the beacon to the goal are redrawn.
/// Beacon and goal are drawn independently from their regions.
///
/// Moving beacon (landmark_motion other than jump): from the first advance() with step >=
/// jump_trigger * S on, the beacon follows a core::MovingPoint in beacon_region at
/// landmark_speed, seeded by the case's seed; the checker judges each trace sample against the
/// beacon of its time.
///
/// Moving obstacles (moving_obstacles > 0; docs/design.md §18): discs of radius moving_radius
/// that move from time 0 at obstacle_speed, each a core::MovingPoint seeded by the case's seed
/// and its index. Their centres stay in the box [start + d, goal_region.lo - d] in each
/// coordinate, d = moving_radius + start_clearance, so a disc never covers the start or the
/// goal region; constant-velocity and random-walk ones start anywhere in it, crossing ones on a
/// seeded horizontal or vertical line through it, going to and fro along it (across the
/// diagonal corridor from the start past the beacon to the goal). The checker fails a trial with
/// "collision-moving" where a segment between trace samples, taken with each disc's centre
/// moving straight between the samples' times, comes within a disc's radius.
///
/// Scripted motion: when advance() first sees step >= jump_trigger * S, the beacon jumps
/// jump_fraction * W in a direction drawn from the seed: the first of a seeded sequence of
/// directions for which the new disc stays inside the world, clear of obstacles, start and goal by
/// the margins above, and whose jump path keeps r_b + robot_jump_margin from the robot's current
/// position (if no direction passes the robot test, the first that passes the others is used).
///
/// A pure function of (params, seed); one object serves one trial (advance() mutates it).
class Nav2dScenario : public core::Scenario {
 public:
  Nav2dScenario(const Params& params, long seed);

  std::string family() const override { return "nav2d"; }
  long seed() const override { return seed_; }
  const core::Environment& environment() const override { return world_; }
  /// A Box2D World over the same obstacles with every radius grown by AnalyticWorld::kMargin:
  /// whatever it accepts, every part of it included, world() accepts.
  const core::Environment& planningEnvironment() const override { return planning_; }
  /// kReference: planningEnvironment(); kAnalytic: an AnalyticWorld over world(), which keeps the
  /// same margin in closed form.
  const core::Environment& planningEnvironment(core::CollisionBackend backend) const override {
    if (backend == core::CollisionBackend::kAnalytic) return analytic_;
    return planningEnvironment();
  }
  core::Vec start() const override { return params_.start; }
  /// 2 x 2: column 0 = beacon centre (current), column 1 = goal.
  core::Landmarks landmarks() const override;
  void advance(const core::Vec& q, int step, int states, double time) override;
  bool landmarksMoved() const override { return moved_; }
  core::Landmarks landmarksAt(double t) const override;
  /// The beacon's region when it moves on its own (landmark 0, not under `jump`); nothing else.
  std::optional<core::Box> landmarkRegion(int l) const override;
  /// A quarter of trace_resolution at the speed of a moving beacon or of the moving discs (the
  /// faster); +inf when nothing moves on its own.
  double traceInterval() const override;
  int movingObstacleCount() const override { return static_cast<int>(moving_.size()); }
  core::Balls movingObstaclesAt(double t) const override;
  double movingClearance(const core::Vec& qa, double ta, const core::Vec& qb,
                         double tb) const override;

  /// Success (docs/design.md §8). Checks, in this order, reporting the first failure:
  ///  1. in time order over the samples, "collision" (a segment between consecutive samples leaves
  ///     the world or meets an obstacle, exact), "collision-moving" (it meets a moving disc; see
  ///     above) and "entered-beacon" (a sample strictly inside the
  ///     beacon disc of its own time, or a segment meeting the disc that held during it);
  ///  2. "not-finished" if !trace.reached_end (or the trace is empty);
  ///  3. "no-loop": the robot's angle about the beacon is accumulated over consecutive samples i-1,
  ///     i as the wrapped difference of the angles of q_i - b_i and q_{i-1} - b_{i-1}, i.e. the
  ///     winding of the relative vector; at the jump instant this treats the beacon as sliding
  ///     straight from its old to its new centre while the robot stands, which keeps the count
  ///     frame-independent. The task needs some stretch of the trace over which the accumulated
  ///     angle rises by >= 2 pi (max over i <= j of A_j - A_i; 1e-9 rad of rounding allowed); the
  ///     demonstrations' total is about 3 pi and a path that goes past the beacon without a loop
  ///     gets about pi;
  ///  4. "missed-goal": the last sample is farther than goal_tolerance from the goal.
  /// A segment meeting the disc during the jump interval is judged against the old disc (the
  /// robot moved while the beacon was still there) and the new sample against the new disc.
  /// Throws std::invalid_argument if the trace's arrays differ in length.
  core::Verdict judge(const core::ExecutedTrace& trace) const override;
  double traceResolution() const override { return params_.trace_resolution; }

  const World& world() const { return world_; }
  const Params& params() const { return params_; }
  Vec2 goal() const { return goal_; }
  Vec2 beaconBefore() const { return beacon_before_; }
  /// After the jump: where it jumped. Before: where it will jump unless the robot is in the way.
  Vec2 beaconAfter() const { return moved_ ? beacon_now_ : nominal_after_; }
  Vec2 beacon() const { return beacon_now_; }
  /// Simulated time (s) and task step at which the jump happened (-1 before).
  double jumpTime() const { return jump_time_; }
  int jumpStep() const { return jump_step_; }
  Description describe() const;

 private:
  bool jumpAllowed(const Vec2& to, const Vec2* robot) const;

  Params params_;
  long seed_ = 0;
  World world_;
  World planning_;          ///< world_ with every disc grown by AnalyticWorld::kMargin
  AnalyticWorld analytic_;  ///< over world_
  Vec2 goal_, beacon_before_, beacon_now_, nominal_after_;
  std::vector<double> jump_directions_;    // seeded candidate angles, rad
  core::MovingPoint motion_;               // of a moving beacon, from jump_time_ on
  std::vector<core::MovingPoint> moving_;  // the moving discs' centres, from time 0
  bool moved_ = false;
  double jump_time_ = -1.0;
  int jump_step_ = -1;
};

/// A test case as the simulator sees it (a Nav2dScenario).
std::unique_ptr<core::Scenario> makeScenario(const Params& params, long seed);

/// Recommended learning settings for this task: S = 40 states (the loop then spans about states
/// 11..27, ~20 deg each, and step S/4 falls near the start of the loop, as in the paper) and
/// shrinkage 1e-3 m^2 (a 3 cm standard-deviation floor per feature).
core::LearnSettings learnSettings();

/// The paper placement's corridor test: true when a corridor of width params.passage_width (a
/// 4-connected chain of grid cells whose centres keep passage_width / 2 from every obstacle and
/// r_b + passage_width / 2 from `beacon`) leads from params.start once around the beacon disc
/// (a closed chain through the start that winds an odd number of times about it) and to `goal`.
bool hasLoopCorridor(const Params& params, const std::vector<Circle>& obstacles, const Vec2& beacon,
                     const Vec2& goal);

/// Obstacles about which two paths with common ends differ in homotopy class: the indices of the
/// obstacles whose centre the closed loop "a, then b reversed" winds around a non-zero number of
/// times (the ends are joined by straight segments if they differ). Two paths are in the same
/// class (relative to the obstacle centres) exactly when this is empty. Paths with fewer than 2
/// points are treated as single points.
std::vector<int> homotopyDifference(const std::vector<Vec2>& a, const std::vector<Vec2>& b,
                                    const std::vector<Circle>& obstacles);

/// Signed winding angle (rad) accumulated along the samples q[i] about the centres b[i], as the
/// checker computes it (see Nav2dScenario::judge); `max_rise` (optional) receives
/// max over i <= j of A_j - A_i. Sizes must match.
double windingAngle(const std::vector<Vec2>& q, const std::vector<Vec2>& b,
                    double* max_rise = nullptr);

}  // namespace strm::environments::nav2d
