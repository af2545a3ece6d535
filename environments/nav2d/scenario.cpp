// nav2d test cases: random obstacles, the scripted beacon jump and the success checker
// (paper §V-A; docs/design.md §8).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "environments/nav2d/detail/common.hpp"
#include "environments/nav2d/detail/seeding.hpp"
#include "environments/nav2d/nav2d.hpp"

namespace strm::environments::nav2d {

namespace {

using detail::kPi;
constexpr int kJumpCandidates = 64;
constexpr int kObstacleSetAttempts = 200;
constexpr int kObstacleDrawsPerSet = 100000;
// Paper placement: the admissible jump directions must include two this far apart (rad), so a
// robot 0.8 m or more from the beacon centre cannot block them all (it blocks the directions
// within asin((r_b + robot_jump_margin) / d) of its bearing, under 70 deg at d = 0.8 m).
constexpr double kJumpSpread = 150.0 * std::numbers::pi / 180.0;

double pointSegmentDistance(const Vec2& c, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((c - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - c).norm();
}

std::string fmt(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x(), p.y());
  return buf;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// The grid both corridor checks search: square cells of side h <= passage_width / 2 over the
// world, n x n of them, numbered row by row.
struct CorridorGrid {
  explicit CorridorGrid(const Params& p)
      : half(0.5 * p.passage_width),
        h(std::max(std::min(half, p.width / 200.0), p.width / 2000.0)),
        n(static_cast<int>(std::ceil(p.width / h))) {}
  int cellOf(const Vec2& q) const {
    const int i = std::clamp(static_cast<int>(q.x() / h), 0, n - 1);
    const int j = std::clamp(static_cast<int>(q.y() / h), 0, n - 1);
    return j * n + i;
  }
  // 1 for a cell whose centre keeps passage_width / 2 from every obstacle and, if `beacon` is
  // given, keep_beacon from it. Each disc visits only the cells of its bounding box; the test per
  // cell is the same, so the grid is the one a test of every cell against every disc gives.
  std::vector<char> freeCells(const std::vector<Circle>& obstacles, const Vec2* beacon = nullptr,
                              double keep_beacon = 0.0) const {
    std::vector<char> free(static_cast<std::size_t>(n) * n, 1);
    const auto block = [&](const Vec2& centre, double reach) {
      const auto first = [&](double v) {
        return std::clamp(static_cast<int>(std::floor(v / h - 0.5)), 0, n - 1);
      };
      const auto last = [&](double v) {
        return std::clamp(static_cast<int>(std::ceil(v / h - 0.5)), 0, n - 1);
      };
      for (int j = first(centre.y() - reach); j <= last(centre.y() + reach); ++j)
        for (int i = first(centre.x() - reach); i <= last(centre.x() + reach); ++i)
          if ((Vec2((i + 0.5) * h, (j + 0.5) * h) - centre).norm() < reach) free[j * n + i] = 0;
    };
    if (beacon) block(*beacon, keep_beacon);
    for (const Circle& o : obstacles) block(o.centre, o.radius + half);
    return free;
  }
  double half, h;
  int n;
};

// True when a corridor of width params.passage_width joins the start, the beacon and the goal:
// a 4-connected flood fill over grid cells whose centres keep passage_width / 2 from every
// obstacle. Consecutive cell centres are one cell apart, which is <= passage_width / 2, so the
// polyline through them is itself collision-free.
bool connected(const Params& p, const std::vector<Circle>& obstacles, const Vec2& beacon,
               const Vec2& goal) {
  const CorridorGrid grid(p);
  const int n = grid.n;
  const auto cellOf = [&](const Vec2& q) { return grid.cellOf(q); };
  const std::vector<char> free = grid.freeCells(obstacles);
  const int from = cellOf(p.start);
  if (!free[from]) return false;
  const int b = cellOf(beacon), g = cellOf(goal);
  std::vector<char> seen(free.size(), 0);
  const auto answered = [&] { return seen[b] && seen[g]; };
  std::vector<int> open{from};  // first in, first out; stops once the answer is known
  seen[from] = 1;
  for (std::size_t head = 0; head < open.size() && !answered(); ++head) {
    const int c = open[head];
    const int i = c % n, j = c / n;
    const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& [x, y] : next) {
      if (x < 0 || y < 0 || x >= n || y >= n) continue;
      const int k = y * n + x;
      if (free[k] && !seen[k]) {
        seen[k] = 1;
        open.push_back(k);
      }
    }
  }
  return answered();
}

}  // namespace

// The paper placement's corridor test: grid cells as in connected(), now also blocking the beacon
// disc (centres within r_b + passage_width / 2 of `beacon`). A breadth-first search over (cell,
// sheet) pairs flips the sheet whenever a vertical step crosses the half-line from the beacon
// centre towards +x (the boundary above the beacon's row, right of its centre); reaching the
// start's cell on the other sheet means a free cycle through the start winds an odd number of
// times around the disc, i.e. a loop around the beacon exists. The goal must be reachable too.
bool hasLoopCorridor(const Params& p, const std::vector<Circle>& obstacles, const Vec2& beacon,
                     const Vec2& goal) {
  const CorridorGrid grid(p);
  const double h = grid.h;
  const int n = grid.n;
  const auto cellOf = [&](const Vec2& q) { return grid.cellOf(q); };
  const std::vector<char> free = grid.freeCells(obstacles, &beacon, p.beacon_radius + grid.half);
  const int from = cellOf(p.start);
  if (!free[from]) return false;
  const int bi = std::clamp(static_cast<int>(beacon.x() / h), 0, n - 1);
  const int bj = std::clamp(static_cast<int>(beacon.y() / h), 0, n - 1);
  const std::size_t cells = free.size();
  const int g = cellOf(goal);
  std::vector<char> seen(2 * cells, 0);
  // First in, first out over a vector (every state enters once); the search stops as soon as the
  // answer is known, since a state once seen stays seen.
  const auto answered = [&] { return seen[cells + from] && (seen[g] || seen[cells + g]); };
  std::vector<std::size_t> open{static_cast<std::size_t>(from)};
  seen[from] = 1;
  for (std::size_t head = 0; head < open.size() && !answered(); ++head) {
    const std::size_t state = open[head];
    const int c = static_cast<int>(state % cells), sheet = static_cast<int>(state / cells);
    const int i = c % n, j = c / n;
    const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& [a, b] : next) {
      if (a < 0 || b < 0 || a >= n || b >= n) continue;
      const int k = b * n + a;
      if (!free[k]) continue;
      const bool crosses = a == i && a > bi && std::min(b, j) == bj;
      const std::size_t to = static_cast<std::size_t>(k) +
                             cells * static_cast<std::size_t>(crosses ? 1 - sheet : sheet);
      if (!seen[to]) {
        seen[to] = 1;
        open.push_back(to);
      }
    }
  }
  return answered();
}

std::vector<int> homotopyDifference(const std::vector<Vec2>& a, const std::vector<Vec2>& b,
                                    const std::vector<Circle>& obstacles) {
  // The closed polygon a[0..], b[..0] (reversed); its winding number about each centre.
  std::vector<Vec2> loop(a.begin(), a.end());
  loop.insert(loop.end(), b.rbegin(), b.rend());
  std::vector<int> differ;
  if (loop.size() < 3) return differ;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Vec2& c = obstacles[k].centre;
    double turn = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 r0 = loop[i] - c, r1 = loop[(i + 1) % loop.size()] - c;
      turn += std::atan2(r0.x() * r1.y() - r0.y() * r1.x(), r0.dot(r1));
    }
    if (std::lround(turn / (2.0 * kPi)) != 0) differ.push_back(static_cast<int>(k));
  }
  return differ;
}

double windingAngle(const std::vector<Vec2>& q, const std::vector<Vec2>& b, double* max_rise) {
  if (q.size() != b.size())
    throw std::invalid_argument("nav2d windingAngle: " + std::to_string(q.size()) +
                                " samples but " + std::to_string(b.size()) + " beacon positions");
  double total = 0.0, lowest = 0.0, rise = 0.0;
  for (std::size_t i = 1; i < q.size(); ++i) {
    const Vec2 r0 = q[i - 1] - b[i - 1], r1 = q[i] - b[i];
    // The signed angle from r0 to r1 in (-pi, pi]: exact for a straight relative motion that does
    // not pass over the beacon centre.
    const double d = std::atan2(r0.x() * r1.y() - r0.y() * r1.x(), r0.dot(r1));
    total += d;
    lowest = std::min(lowest, total);
    rise = std::max(rise, total - lowest);
  }
  if (max_rise) *max_rise = rise;
  return total;
}

Nav2dScenario::Nav2dScenario(const Params& params, long seed)
    : params_(params), seed_(seed), world_(params), planning_(params), analytic_(world_) {
  core::Rng rng = detail::seededRng(seed, detail::kScenarioStream);
  beacon_before_ = params_.beacon_region.sample(rng);
  goal_ = params_.goal_region.sample(rng);
  beacon_now_ = beacon_before_;

  const double jump = params_.jump_fraction * params_.width;
  const bool paper = params_.placement == Placement::paper;
  // clear_loop keeps obstacles off the loop; paper only off the beacon disc itself.
  const double zone =
      paper ? params_.beacon_radius : jump + params_.beacon_radius + params_.beacon_clearance;
  std::uniform_real_distribution<double> pos(0.0, params_.width);
  std::uniform_real_distribution<double> rad(params_.obstacle_radius_min,
                                             params_.obstacle_radius_max);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * kPi);
  // The first seeded direction whose jump is admissible, without the robot test.
  const auto nominalJump = [&](Vec2& to) {
    for (double a : jump_directions_) {
      to = beacon_before_ + jump * Vec2(std::cos(a), std::sin(a));
      if (jumpAllowed(to, nullptr)) return true;
    }
    return false;
  };
  std::vector<Circle> obstacles;
  bool ok = false, jump_ok = false;
  for (int attempt = 0; attempt < kObstacleSetAttempts && !ok; ++attempt) {
    obstacles.clear();
    for (int draw = 0;
         draw < kObstacleDrawsPerSet && static_cast<int>(obstacles.size()) < params_.obstacles;
         ++draw) {
      const Circle c{{pos(rng), pos(rng)}, rad(rng)};
      if ((c.centre - params_.start).norm() - c.radius < params_.start_clearance) continue;
      if ((c.centre - goal_).norm() - c.radius < params_.start_clearance) continue;
      if ((c.centre - beacon_before_).norm() - c.radius < zone) continue;
      obstacles.push_back(c);
    }
    if (static_cast<int>(obstacles.size()) != params_.obstacles) continue;
    if (paper ? !hasLoopCorridor(params_, obstacles, beacon_before_, goal_)
              : !connected(params_, obstacles, beacon_before_, goal_))
      continue;
    // The jump directions come after the obstacles in the seeded stream, so that clear_loop's
    // cases do not depend on what the paper placement draws.
    world_ = World(params_, obstacles);
    jump_directions_.clear();
    for (int i = 0; i < kJumpCandidates; ++i) jump_directions_.push_back(angle(rng));
    jump_ok = nominalJump(nominal_after_);
    ok = jump_ok || !paper;  // clear_loop reports a missing direction below
    if (ok && paper) {
      // Only directions whose landing disc also leaves a loop corridor stay candidates, so the
      // direction advance() picks for the robot's position was checked like the nominal one.
      std::vector<double> admissible;
      for (double a : jump_directions_) {
        const Vec2 to = beacon_before_ + jump * Vec2(std::cos(a), std::sin(a));
        if (jumpAllowed(to, nullptr) && hasLoopCorridor(params_, obstacles, to, goal_))
          admissible.push_back(a);
      }
      double spread = 0.0;
      for (double a : admissible)
        for (double b : admissible)
          spread = std::max(spread, std::abs(std::remainder(a - b, 2.0 * kPi)));
      ok = spread >= kJumpSpread;
      if (ok) {
        jump_directions_ = std::move(admissible);
        nominal_after_ = beacon_before_ + jump * Vec2(std::cos(jump_directions_.front()),
                                                      std::sin(jump_directions_.front()));
      }
    }
  }
  if (!ok)
    throw core::InputError("nav2d scenario " + std::to_string(seed) +
                           ": cannot place the obstacles with the required clearances and a "
                           "free corridor; lower obstacles or the clearances");
  std::vector<Circle> grown = world_.obstacles();
  for (Circle& c : grown) c.radius += AnalyticWorld::kMargin;
  planning_ = World(params_, std::move(grown));
  analytic_ = AnalyticWorld(world_);
  if (!jump_ok)
    throw core::InputError("nav2d scenario " + std::to_string(seed) +
                           ": no admissible beacon jump direction; check the regions and "
                           "jump_fraction");
  // Moving discs from a stream of their own: the static case above is the same with or without.
  if (params_.moving_obstacles > 0) {
    core::Rng mrng = detail::seededRng(seed, detail::kMovingStream);
    const double d = params_.moving_radius + params_.start_clearance;
    const core::Vec lo = (params_.start.array() + d).matrix();
    const core::Vec hi = (params_.goal_region.lo.array() - d).matrix();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int j = 0; j < params_.moving_obstacles; ++j) {
      const double ux = unit(mrng), uy = unit(mrng);
      core::Vec start = lo + (hi - lo).cwiseProduct(core::Vec(Vec2(ux, uy)));
      core::Vec box_lo = lo, box_hi = hi;
      if (params_.obstacle_motion == core::MotionKind::kCrossing) {
        const int across = unit(mrng) < 0.5 ? 0 : 1;  // the coordinate held fixed
        box_lo[across] = box_hi[across] = start[across];
      }
      moving_.emplace_back(params_.obstacle_motion, box_lo, box_hi, start, params_.obstacle_speed,
                           static_cast<std::uint64_t>(mrng()));
    }
  }
}

core::Balls Nav2dScenario::movingObstaclesAt(double t) const {
  core::Balls b;
  b.centres.resize(2, static_cast<Eigen::Index>(moving_.size()));
  for (std::size_t j = 0; j < moving_.size(); ++j) {
    b.centres.col(static_cast<Eigen::Index>(j)) = moving_[j].at(t);
    b.radii.push_back(params_.moving_radius);
  }
  return b;
}

double Nav2dScenario::movingClearance(const core::Vec& qa, double ta, const core::Vec& qb,
                                      double tb) const {
  double least = std::numeric_limits<double>::infinity();
  for (const core::MovingPoint& m : moving_)
    least =
        std::min(least, core::sweptClearance(qa, qb, m.at(ta), m.at(tb), params_.moving_radius));
  return least;
}

bool Nav2dScenario::jumpAllowed(const Vec2& to, const Vec2* robot) const {
  const double keep = params_.beacon_radius + params_.beacon_clearance;
  if (to.x() < keep || to.y() < keep || to.x() > params_.width - keep ||
      to.y() > params_.width - keep)
    return false;
  for (const Circle& c : world_.obstacles())
    if ((to - c.centre).norm() - c.radius < keep) return false;
  const double away = params_.beacon_radius + params_.start_clearance;
  if ((to - goal_).norm() < away || (to - params_.start).norm() < away) return false;
  if (robot && pointSegmentDistance(*robot, beacon_before_, to) <
                   params_.beacon_radius + params_.robot_jump_margin)
    return false;
  return true;
}

core::Landmarks Nav2dScenario::landmarks() const {
  core::Landmarks a(2, 2);
  a.col(0) = beacon_now_;
  a.col(1) = goal_;
  return a;
}

core::Landmarks Nav2dScenario::landmarksAt(double t) const {
  core::Landmarks a = landmarks();
  if (moved_ && params_.landmark_motion != core::MotionKind::kJump)
    a.col(0) = motion_.at(t - jump_time_);
  return a;
}

std::optional<core::Box> Nav2dScenario::landmarkRegion(int l) const {
  if (l != 0 || params_.landmark_motion == core::MotionKind::kJump) return std::nullopt;
  return core::Box{params_.beacon_region.lo, params_.beacon_region.hi};
}

double Nav2dScenario::traceInterval() const {
  double speed = 0.0;
  if (params_.landmark_motion != core::MotionKind::kJump) speed = params_.landmark_speed;
  if (!moving_.empty()) speed = std::max(speed, params_.obstacle_speed);
  if (!(speed > 0.0)) return std::numeric_limits<double>::infinity();
  return 0.25 * params_.trace_resolution / speed;
}

void Nav2dScenario::advance(const core::Vec& q, int step, int states, double time) {
  const bool jumps = params_.landmark_motion == core::MotionKind::kJump;
  if (moved_ && !jumps) {
    beacon_now_ = motion_.at(time - jump_time_);
    return;
  }
  if (moved_ || states <= 0 || static_cast<double>(step) < params_.jump_trigger * states) return;
  if (!jumps) {
    const Region& r = params_.beacon_region;
    motion_ = core::MovingPoint(
        params_.landmark_motion, r.lo, r.hi, beacon_before_, params_.landmark_speed,
        static_cast<std::uint64_t>(seed_) * 0xA24BAED4963EE407ull + 0xBEAull);
    moved_ = true;
    jump_time_ = time;
    jump_step_ = step;
    return;
  }
  const double jump = params_.jump_fraction * params_.width;
  if (q.size() != 2)
    throw std::invalid_argument("nav2d advance: the configuration must have 2 entries, got " +
                                std::to_string(q.size()));
  const Vec2 robot(q[0], q[1]);
  beacon_now_ = nominal_after_;
  for (double a : jump_directions_) {
    const Vec2 to = beacon_before_ + jump * Vec2(std::cos(a), std::sin(a));
    if (jumpAllowed(to, &robot)) {
      beacon_now_ = to;
      break;
    }
  }
  moved_ = true;
  jump_time_ = time;
  jump_step_ = step;
}

core::Verdict Nav2dScenario::judge(const core::ExecutedTrace& trace) const {
  const std::size_t n = trace.q.size();
  if (trace.time.size() != n || trace.step.size() != n || trace.landmarks.size() != n)
    throw std::invalid_argument("nav2d judge: trace arrays differ in length (time " +
                                std::to_string(trace.time.size()) + ", q " + std::to_string(n) +
                                ", step " + std::to_string(trace.step.size()) + ", landmarks " +
                                std::to_string(trace.landmarks.size()) + ")");
  auto fail = [](const std::string& reason) { return core::Verdict{false, reason}; };
  if (n == 0) return fail("not-finished: empty trace");
  std::vector<Vec2> q(n), beacon(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (trace.q[i].size() != 2 || trace.landmarks[i].rows() != 2 || trace.landmarks[i].cols() < 2)
      throw std::invalid_argument("nav2d judge: sample " + std::to_string(i) +
                                  " needs a 2-vector configuration and 2 x 2 landmarks");
    q[i] = Vec2(trace.q[i][0], trace.q[i][1]);
    beacon[i] = trace.landmarks[i].col(0);
  }
  const double rb = params_.beacon_radius;
  auto at = [&](std::size_t i) {
    return " at t=" + fmt(trace.time[i]) + " s (sample " + std::to_string(i) + ")";
  };

  // 1. Safety, in time order.
  const auto failMoving = [&](std::size_t i) {
    if (i == 0)
      return fail("collision-moving: first sample " + fmt(q[0]) + " is in a moving obstacle" +
                  at(0));
    return fail("collision-moving: motion " + fmt(q[i - 1]) + " -> " + fmt(q[i]) +
                " meets a moving obstacle" + at(i));
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!moving_.empty()) {
      const std::size_t a = i == 0 ? 0 : i - 1;
      if (movingClearance(trace.q[a], trace.time[a], trace.q[i], trace.time[i]) < 0.0)
        return failMoving(i);
    }
    if (i == 0) {
      if (!world_.isStateValid(trace.q[0]))
        return fail("collision: first sample " + fmt(q[0]) +
                    " is outside the world or in an "
                    "obstacle" +
                    at(0));
      if ((q[0] - beacon[0]).norm() < rb)
        return fail("entered-beacon: first sample " + fmt(q[0]) + " is inside the beacon at " +
                    fmt(beacon[0]) + at(0));
      continue;
    }
    if (!world_.isMotionValid(trace.q[i - 1], trace.q[i])) {
      const bool out = !world_.inBounds(trace.q[i - 1]) || !world_.inBounds(trace.q[i]);
      return fail("collision: motion " + fmt(q[i - 1]) + " -> " + fmt(q[i]) +
                  (out ? " leaves the world" : " meets an obstacle") + at(i));
    }
    const double d = pointSegmentDistance(beacon[i - 1], q[i - 1], q[i]);
    if (d < rb)
      return fail("entered-beacon: motion " + fmt(q[i - 1]) + " -> " + fmt(q[i]) + " comes " +
                  fmt(d) + " m from the beacon at " + fmt(beacon[i - 1]) + " (radius " + fmt(rb) +
                  ")" + at(i));
    if (beacon[i] != beacon[i - 1] && (q[i] - beacon[i]).norm() < rb)
      return fail("entered-beacon: sample " + fmt(q[i]) + " is inside the moved beacon at " +
                  fmt(beacon[i]) + at(i));
  }

  // 2. Completion.
  if (!trace.reached_end)
    return fail("not-finished: the trace stops at " + fmt(q.back()) + at(n - 1) + ", step " +
                std::to_string(trace.step.back()) + " of " + std::to_string(trace.states) +
                ", before the plan's end");

  // 3. A full counter-clockwise loop about the moving beacon.
  double rise = 0.0;
  const double total = windingAngle(q, beacon, &rise);
  // A hair of tolerance so that an exact single loop is not lost to rounding.
  if (rise < 2.0 * kPi - 1e-9)
    return fail("no-loop: the largest counter-clockwise turn about the beacon is " + fmt(rise) +
                " rad (" + fmt(rise / (2.0 * kPi)) + " turns), need 2 pi; net turn " + fmt(total) +
                " rad");

  // 4. End at the goal.
  const Vec2 goal = trace.landmarks.back().col(1);
  const double miss = (q.back() - goal).norm();
  if (miss > params_.goal_tolerance)
    return fail("missed-goal: the trace ends at " + fmt(q.back()) + ", " + fmt(miss) +
                " m from the goal " + fmt(goal) + " (tolerance " + fmt(params_.goal_tolerance) +
                " m)");
  return {true, ""};
}

Description Nav2dScenario::describe() const {
  Description d;
  d.width = params_.width;
  d.beacon_radius = params_.beacon_radius;
  d.goal_tolerance = params_.goal_tolerance;
  d.start = params_.start;
  d.beacon_region = params_.beacon_region;
  d.goal_region = params_.goal_region;
  d.obstacles = world_.obstacles();
  d.goal = goal_;
  d.beacon_before = beacon_before_;
  d.beacon_after = beaconAfter();
  d.moved = moved_;
  return d;
}

std::unique_ptr<core::Scenario> makeScenario(const Params& params, long seed) {
  return std::make_unique<Nav2dScenario>(params, seed);
}

}  // namespace strm::environments::nav2d
