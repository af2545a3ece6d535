#include "environments/baxter/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "environments/baxter/baxter.hpp"
#include "environments/baxter/capsule_geometry.hpp"

namespace strm::environments::baxter {

std::optional<Joints> bowlPose(const Scene& scene, const Eigen::Vector2d& bowl) {
  const Params& p = scene.params();
  const Eigen::Vector3d tip = bowlLandmark(p, bowl) + Eigen::Vector3d(0, 0, p.carry_height);
  Joints seed = taskSeed();
  for (int k = 0; k < 4; ++k) {
    seed[0] = taskSeed()[0] + 0.25 * k;
    const IkResult r = scene.arm().solve(IkTarget{tip, toolRotation(0.0, 0.0), true}, seed);
    if (r.converged && !scene.firstContact(r.q)) return r.q;
  }
  return std::nullopt;
}

namespace {

bool bowlReachable(const Scene& scene, const Eigen::Vector2d& bowl) {
  return bowlPose(scene, bowl).has_value();
}

// The moving obstacles' settings; throws InputError naming the first one out of range.
void checkObstacleParams(const Params& p) {
  const auto fail = [](const std::string& field, const std::string& what) {
    throw core::InputError("baxter: " + field + " " + what);
  };
  if (p.moving_obstacles < 0) fail("moving_obstacles", "must be non-negative");
  if (p.moving_obstacles == 0) return;
  if (p.obstacle_motion != core::MotionKind::kCrossing)
    fail("obstacle_motion", "must be crossing (a hand crossing the carry path)");
  if (!(p.obstacle_speed >= 0.0) || !std::isfinite(p.obstacle_speed))
    fail("obstacle_speed", "must be a number >= 0");
  if (!(p.moving_radius > 0.0) || !std::isfinite(p.moving_radius))
    fail("moving_radius", "must be a positive number");
  if (!(p.obstacle_clearance >= 0.0)) fail("obstacle_clearance", "must be a number >= 0");
  if (!(p.obstacle_x_min < p.obstacle_x_max) || !(p.obstacle_y_min <= p.obstacle_y_max) ||
      !(p.obstacle_z_min <= p.obstacle_z_max))
    fail("obstacle region", "must have min <= max (x: min < max)");
}

// Least distance (m) between the arm's capsules at q and the segment [a, b], minus their radii.
double armSegmentClearance(const Arm& arm, const Joints& q, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  double least = std::numeric_limits<double>::infinity();
  for (const Capsule& c : arm.capsulesAt(q))
    least =
        std::min(least, std::sqrt(geometry::segmentSegmentDistance2(c.a, c.b, a, b)) - c.radius);
  return least;
}

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
  char buf[320];
  std::snprintf(buf, sizeof buf, f, a, b, c, d, e);
  return buf;
}

}  // namespace

bool dumpFeasible(const Scene& scene, const Eigen::Vector2d& bowl) {
  const Params& p = scene.params();
  const Eigen::Vector3d tip = bowlLandmark(p, bowl) + Eigen::Vector3d(0, 0, p.carry_height);
  const double lean = p.demo_dump_lean_deg * kDeg, dump = p.demo_dump_tilt_deg * kDeg;
  const int pieces = std::max(1, static_cast<int>(std::ceil(dump / (5 * kDeg))));
  Joints seed = taskSeed();
  for (int k = 0; k < 4; ++k) {
    seed[0] = taskSeed()[0] + 0.25 * k;
    Joints q = seed;
    bool ok = true;
    for (int i = 0; i <= pieces && ok; ++i) {
      const double tilt = dump * static_cast<double>(i) / pieces;
      const IkResult r = scene.arm().solve(IkTarget{tip, toolRotation(tilt, lean), true}, q);
      ok = r.converged && !scene.firstContact(r.q) && !scene.bowlContact(r.q, bowl);
      q = r.q;
    }
    if (ok) return true;
  }
  return false;
}

BaxterScenario::BaxterScenario(const Params& p, long seed) : params_(p), seed_(seed) {
  checkObstacleParams(p);
  core::Rng rng(static_cast<std::uint64_t>(seed) * 0xD1B54A32D192ED03ull + 5);
  const double apart = p.bowl_radius + p.roll_radius + p.roll_clearance;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const Eigen::Vector2d bowl = sampleRegion(p, rng);
    Eigen::Vector2d roll = sampleRegion(p, rng);
    int tries = 0;
    while ((roll - bowl).norm() < apart && ++tries < 1000) roll = sampleRegion(p, rng);
    Eigen::Vector2d after = sampleRegion(p, rng);
    tries = 0;
    while (((after - roll).norm() < apart || (after - bowl).norm() < p.bowl_min_move) &&
           ++tries < 1000)
      after = sampleRegion(p, rng);
    if ((roll - bowl).norm() < apart || (after - roll).norm() < apart) continue;
    auto scene = std::make_unique<Scene>(p, Layout{true, roll});
    Params padded = p;
    padded.collision_margin = p.planning_margin;
    auto planning_scene = std::make_unique<Scene>(padded, Layout{true, roll});
    const Joints start = readyConfiguration(p, scene->arm());
    if (!scene->isStateValid(core::Vec(start)) || !planning_scene->isStateValid(core::Vec(start)))
      continue;
    if (!bowlReachable(*scene, bowl) || !bowlReachable(*scene, after)) continue;
    if (!dumpFeasible(*scene, bowl) || !dumpFeasible(*scene, after)) continue;
    scene_ = std::move(scene);
    planning_scene_ = std::move(planning_scene);
    analytic_scene_ = std::make_unique<CapsuleScene>(*planning_scene_);
    start_ = start;
    bowl_before_ = bowl;
    bowl_after_ = after;
    bowl_now_ = bowl;
    placeObstacles();
    return;
  }
  throw core::InputError("baxter: no usable test case in 200 draws for seed " +
                         std::to_string(seed) + "; check the region and obstacle sizes");
}

void BaxterScenario::placeObstacles() {
  const Params& p = params_;
  if (p.moving_obstacles == 0) return;
  // What must stay reachable wherever a hand is: the start and a tool-down pose over each bowl.
  std::vector<Joints> keep = {Joints(start_)};
  for (const Eigen::Vector2d& bowl : {bowl_before_, bowl_after_})
    if (const auto q = bowlPose(*scene_, bowl)) keep.push_back(*q);
  core::Rng rng(static_cast<std::uint64_t>(seed_) * 0x9E3779B97F4A7C15ull + 0x4A4Dull);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  for (int j = 0; j < p.moving_obstacles; ++j) {
    bool placed = false;
    for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
      const double y = between(p.obstacle_y_min, p.obstacle_y_max);
      const double z = between(p.obstacle_z_min, p.obstacle_z_max);
      const double x = between(p.obstacle_x_min, p.obstacle_x_max);
      const Eigen::Vector3d lo(p.obstacle_x_min, y, z), hi(p.obstacle_x_max, y, z);
      const std::uint64_t motion_seed = rng();
      placed = true;
      for (const Joints& q : keep)
        placed = placed && armSegmentClearance(scene_->arm(), q, lo, hi) >=
                               p.moving_radius + p.obstacle_clearance;
      if (placed)
        moving_.emplace_back(core::MotionKind::kCrossing, core::Vec(lo), core::Vec(hi),
                             core::Vec(Eigen::Vector3d(x, y, z)), p.obstacle_speed, motion_seed);
    }
    if (!placed)
      throw core::InputError("baxter: no line for moving obstacle " + std::to_string(j) +
                             " in 200 draws clear of the start and the bowls for seed " +
                             std::to_string(seed_) + "; check the obstacle region and radius");
  }
}

core::Balls BaxterScenario::movingObstaclesAt(double t) const {
  core::Balls b;
  b.centres.resize(3, static_cast<Eigen::Index>(moving_.size()));
  for (std::size_t j = 0; j < moving_.size(); ++j) {
    b.centres.col(static_cast<Eigen::Index>(j)) = moving_[j].at(t);
    b.radii.push_back(params_.moving_radius);
  }
  return b;
}

double BaxterScenario::movingClearance(const core::Vec& qa, double ta, const core::Vec& qb,
                                       double tb) const {
  double least = std::numeric_limits<double>::infinity();
  if (moving_.empty()) return least;
  const Joints a = Scene::toJoints(qa), b = Scene::toJoints(qb);
  std::vector<Eigen::Vector3d> from, to;
  for (const core::MovingPoint& m : moving_) {
    from.emplace_back(m.at(ta));
    to.emplace_back(m.at(tb));
  }
  const int steps =
      std::max(1, static_cast<int>(std::ceil((b - a).norm() / params_.motion_resolution)));
  for (int k = 0; k <= steps; ++k) {
    const double u = static_cast<double>(k) / steps;
    const auto caps = scene_->arm().capsulesAt(Joints(a + u * (b - a)));
    for (std::size_t j = 0; j < moving_.size(); ++j) {
      const Eigen::Vector3d c = from[j] + u * (to[j] - from[j]);
      for (const Capsule& cap : caps)
        least = std::min(least, std::sqrt(geometry::pointSegmentDistance2(c, cap.a, cap.b)) -
                                    cap.radius - params_.moving_radius);
    }
  }
  return least;
}

const core::Environment& BaxterScenario::planningEnvironment(core::CollisionBackend backend) const {
  if (backend == core::CollisionBackend::kAnalytic) return *analytic_scene_;
  return *planning_scene_;
}

core::Landmarks BaxterScenario::landmarks() const {
  core::Landmarks a(3, 1);
  a.col(0) = bowlLandmark(params_, bowlNow());
  return a;
}

core::Landmarks BaxterScenario::landmarksAt(double t) const {
  core::Landmarks a = landmarks();
  if (moved_ && params_.landmark_motion != core::MotionKind::kJump)
    a.col(0) = bowlLandmark(params_, motion_.at(t - move_time_));
  return a;
}

std::optional<core::Box> BaxterScenario::landmarkRegion(int l) const {
  if (l != 0 || params_.landmark_motion == core::MotionKind::kJump) return std::nullopt;
  const Params& p = params_;
  return core::Box{bowlLandmark(p, Eigen::Vector2d(p.bowl_x_min, p.bowl_y_min)),
                   bowlLandmark(p, Eigen::Vector2d(p.bowl_x_max, p.bowl_y_max))};
}

double BaxterScenario::traceInterval() const {
  double interval = std::numeric_limits<double>::infinity();
  if (params_.landmark_motion != core::MotionKind::kJump && params_.landmark_speed > 0.0)
    interval = 0.25 * params_.bowl_radius / params_.landmark_speed;
  if (!moving_.empty() && params_.obstacle_speed > 0.0)
    interval = std::min(interval, 0.25 * params_.moving_radius / params_.obstacle_speed);
  return interval;
}

void BaxterScenario::advance(const core::Vec& q, int step, int states, double time) {
  const bool jumps = params_.landmark_motion == core::MotionKind::kJump;
  if (moved_ && !jumps) {
    bowl_now_ = motion_.at(time - move_time_);
    return;
  }
  if (moved_ || q.size() != kJoints) return;
  if (3 * step < states) return;
  const Eigen::Isometry3d tip = scene_->arm().tip(Joints(q));
  if (spoonTilt(tip) >= params_.level_tilt_deg * kDeg) return;
  if (horizontalDistance(tip.translation(), bowl_before_) > params_.bowl_radius) return;
  moved_ = true;
  move_time_ = time;
  if (jumps) {
    bowl_now_ = bowl_after_;
    return;
  }
  const Params& p = params_;
  motion_ =
      core::MovingPoint(p.landmark_motion, Eigen::Vector2d(p.bowl_x_min, p.bowl_y_min),
                        Eigen::Vector2d(p.bowl_x_max, p.bowl_y_max), bowl_before_, p.landmark_speed,
                        static_cast<std::uint64_t>(seed_) * 0xA24BAED4963EE407ull + 0xB0ull);
}

core::Verdict BaxterScenario::judge(const core::ExecutedTrace& trace) const {
  const Params& p = params_;
  const Scene& scene = *scene_;
  const std::size_t n = trace.q.size();
  auto fail = [](std::string reason) { return core::Verdict{false, std::move(reason)}; };
  auto bowlAt = [&](std::size_t i) -> Eigen::Vector2d {
    if (i < trace.landmarks.size() && trace.landmarks[i].rows() == 3 &&
        trace.landmarks[i].cols() >= 1)
      return trace.landmarks[i].col(0).head<2>();
    return bowl_before_;
  };
  if (n == 0) return fail("not-finished: empty trace");
  // 1. collisions, at the samples and between them.
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec& b = trace.q[i];
    if (b.size() != kJoints) return fail("collision: sample " + std::to_string(i) + " malformed");
    const core::Vec a = i > 0 ? trace.q[i - 1] : b;
    if (!moving_.empty() && i < trace.time.size()) {
      const double ta = trace.time[i > 0 ? i - 1 : i], tb = trace.time[i];
      const double clear = movingClearance(a, ta, b, tb);
      if (clear < 0.0)
        return fail(
            fmt("collision-moving: the arm comes %.3f m into a moving obstacle on the "
                "motion into sample %.0f (t = %.2f s)",
                -clear, static_cast<double>(i), tb));
    }
    const int steps =
        std::max(1, static_cast<int>(std::ceil((b - a).norm() / p.motion_resolution)));
    for (int k = (i > 0 ? 1 : steps); k <= steps; ++k) {
      const Joints q(a + (b - a) * (static_cast<double>(k) / steps));
      if (!Arm::withinLimits(q))
        return fail("collision: joint limits exceeded at sample " + std::to_string(i));
      auto c = scene.firstContact(q);
      if (!c) c = scene.bowlContact(q, bowlAt(i));
      if (c)
        return fail("collision: link " + c->link + " with " + c->object + " at sample " +
                    std::to_string(i));
    }
  }
  // Task geometry per sample.
  std::vector<Eigen::Vector3d> tip(n);
  std::vector<double> tilt(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Isometry3d t = scene.arm().tip(Joints(trace.q[i]));
    tip[i] = t.translation();
    tilt[i] = spoonTilt(t);
  }
  // 2. scoop.
  std::size_t first_in = n;
  for (std::size_t i = 0; i < n && first_in == n; ++i)
    if (tipInsideBucket(p, tip[i])) first_in = i;
  if (first_in == n) return fail("no-scoop: the spoon tip never went inside the bucket");
  // 3. the dump: the first sample after the scoop at the dump tilt.
  std::size_t dump = n;
  for (std::size_t i = first_in; i < n && dump == n; ++i)
    if (tilt[i] >= p.dump_tilt_deg * kDeg && !tipInsideBucket(p, tip[i])) dump = i;
  if (dump == n) {
    double most = 0;
    for (std::size_t i = first_in; i < n; ++i) most = std::max(most, tilt[i]);
    return fail(fmt("no-dump: the largest tilt after the scoop was %.0f deg (dumping needs %.0f)",
                    most / kDeg, p.dump_tilt_deg));
  }
  std::size_t last_in = first_in;
  for (std::size_t i = first_in; i < dump; ++i)
    if (tipInsideBucket(p, tip[i])) last_in = i;
  // 4. level from the scoop to the dump: where did the tilt first leave "level"?
  std::size_t onset = dump;
  for (std::size_t i = last_in + 1; i < dump && onset == dump; ++i)
    if (tilt[i] > p.level_tilt_deg * kDeg) onset = i;
  const double onset_dist = horizontalDistance(tip[onset], bowlAt(onset));
  if (onset_dist > p.bowl_radius + p.miss_margin)
    return fail(
        fmt("spilled: the spoon tilted %.0f deg at sample %.0f with the tip %.3f m from "
            "the bowl",
            tilt[onset] / kDeg, static_cast<double>(onset), onset_dist));
  // 5. over the current bowl when dumping.
  const double dump_dist = horizontalDistance(tip[dump], bowlAt(dump));
  const double rim = p.table_top + p.bowl_height;
  if (dump_dist > p.bowl_radius || onset_dist > p.bowl_radius || tip[dump].z() < rim)
    return fail(
        fmt("missed-bowl: at the dump (sample %.0f) the tip was %.3f m from the bowl centre and "
            "%.3f m above its rim; the tilt began %.3f m from it (radius %.3f)",
            static_cast<double>(dump), dump_dist, tip[dump].z() - rim, onset_dist, p.bowl_radius));
  // 6. the end.
  if (!trace.reached_end) return fail("not-finished: the end of the task was not reached");
  return core::Verdict{true, ""};
}

std::unique_ptr<core::Scenario> makeScenario(const Params& params, long seed) {
  return std::make_unique<BaxterScenario>(params, seed);
}

}  // namespace strm::environments::baxter
