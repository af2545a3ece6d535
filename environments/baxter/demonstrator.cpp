// The synthetic demonstrator of the powder-transfer task (see baxter.hpp).
#include <cmath>
#include <vector>

#include "environments/baxter/baxter.hpp"

namespace strm::environments::baxter {

namespace {

struct Keyframe {
  Eigen::Vector3d tip;    ///< tip position target (m)
  double tilt = 0.0;      ///< rad
  double lean_yaw = 0.0;  ///< rad
  bool stop = false;      ///< zero joint velocity here (otherwise the spline passes through)
  double dwell = 0.0;     ///< s held still after arriving (implies stop)
  double min_time = 0.6;  ///< s, least duration of the segment that ends here
};

// Keyframes relative to the bucket and the bowl, with position noise.
std::vector<Keyframe> keyframes(const Params& p, const Eigen::Vector2d& bowl, core::Rng& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Draws in a fixed order (function arguments have none), into a named vector (GCC 12 warns
  // spuriously on Eigen temporaries here).
  auto jitter = [&](double scale) {
    Eigen::Vector3d j;
    for (int i = 0; i < 3; ++i) j[i] = u(rng) * scale * p.position_jitter;
    return j;
  };
  const double rim = p.table_top + p.bucket_height, bottom = p.table_top;
  const double bx = p.bucket_x, by = p.bucket_y;
  const double wrim = p.table_top + p.bowl_height;
  const double carry_z = wrim + p.carry_height;
  const double dump = p.demo_dump_tilt_deg * kDeg, lean = p.demo_dump_lean_deg * kDeg;
  const double scoop_tilt = p.demo_scoop_tilt_deg * kDeg + u(rng) * 3 * kDeg;
  const Eigen::Vector3d over_bowl = Eigen::Vector3d(bowl.x(), bowl.y(), carry_z) + jitter(0.5);
  const Eigen::Vector3d lift = Eigen::Vector3d(bx + 0.01, by, rim + 0.05) + jitter(1.0);
  std::vector<Keyframe> k;
  k.push_back({Eigen::Vector3d(bx, by, rim + 0.05) + jitter(1.0), 0.0, 0.0, false, 0.0, 0.8});
  k.push_back({Eigen::Vector3d(bx - 0.03, by, bottom + 0.035) + jitter(0.5), scoop_tilt, M_PI, true,
               0.2, 0.8});
  k.push_back(
      {Eigen::Vector3d(bx + 0.03, by, bottom + 0.045) + jitter(0.5), 0.0, 0.0, true, 0.0, 0.8});
  k.push_back({lift, 0.0, 0.0, false, 0.0, 0.8});
  // Carry: level waypoints every third of the way, slightly arched.
  for (const double f : {1.0 / 3.0, 2.0 / 3.0}) {
    const Eigen::Vector3d w =
        (1 - f) * lift + f * over_bowl + Eigen::Vector3d(0, 0, 0.02) + jitter(0.5);
    k.push_back({w, 0.0, 0.0, false, 0.0, 0.4});
  }
  // A 1 s level hover over the bowl before tipping: the model then keeps level states after the
  // spoon arrives, and a plan re-aiming at a bowl moved at that moment can travel in them instead
  // of tipping on the way.
  k.push_back({over_bowl, 0.0, 0.0, true, 1.0, 0.6});
  k.push_back({over_bowl, 0.5 * dump, lean, false, 0.0, 0.5});
  k.push_back({over_bowl, dump, lean, true, 0.5, 0.5});
  k.push_back({over_bowl + Eigen::Vector3d(0, 0, 0.03), 0.0, 0.0, false, 0.0, 0.8});
  k.push_back(
      {over_bowl + Eigen::Vector3d(-0.05, 0.0, 0.12) + jitter(1.0), 0.0, 0.0, true, 0.0, 0.6});
  return k;
}

// Cubic Hermite interpolation of joint keyframes q[i] at times t[i] with velocities v[i].
core::Mat sample(const std::vector<Joints>& q, const std::vector<Joints>& v,
                 const std::vector<double>& t, double dt) {
  const int frames = static_cast<int>(std::floor(t.back() / dt + 1e-9)) + 1;
  core::Mat out(kJoints, frames);
  std::size_t seg = 0;
  for (int f = 0; f < frames; ++f) {
    const double time = f * dt;
    while (seg + 2 < t.size() && time > t[seg + 1]) ++seg;
    const double h = t[seg + 1] - t[seg];
    const double s = h > 0 ? std::clamp((time - t[seg]) / h, 0.0, 1.0) : 1.0;
    const double s2 = s * s, s3 = s2 * s;
    out.col(f) = (2 * s3 - 3 * s2 + 1) * q[seg] + (s3 - 2 * s2 + s) * h * v[seg] +
                 (-2 * s3 + 3 * s2) * q[seg + 1] + (s3 - s2) * h * v[seg + 1];
  }
  return out;
}

// One demonstration with the bowl at `bowl`, or false when IK or the collision check fails.
bool demonstrate(const Params& p, const Scene& scene, const Joints& ready,
                 const Eigen::Vector2d& bowl, core::Rng& rng, core::Demonstration* out) {
  const Arm& arm = scene.arm();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Joints> q{ready};
  std::vector<double> t{0.0};
  std::vector<bool> stop{true};
  Eigen::Isometry3d prev = arm.tip(ready);
  for (const Keyframe& k : keyframes(p, bowl, rng)) {
    // The segment is followed in task space: intermediate targets every ~2 cm and ~5 deg, each
    // solved from the previous solution, so that joint-space interpolation stays close to the
    // demonstrated tip path and keeps the spoon level where both ends are level.
    const Eigen::Vector3d a0 = prev.linear().col(2);
    const Eigen::Vector3d a1 = toolRotation(k.tilt, k.lean_yaw).col(2);
    const Eigen::Vector3d p0 = prev.translation();
    const int pieces = std::max(
        1, static_cast<int>(
               std::ceil(std::max((k.tip - p0).norm() / 0.02, angleBetween(a0, a1) / (5 * kDeg)))));
    const Joints start = q.back();
    for (int i = 1; i <= pieces; ++i) {
      const double f = static_cast<double>(i) / pieces;
      Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
      rot.col(2) = ((1 - f) * a0 + f * a1).normalized();
      const IkResult r = arm.solve(IkTarget{(1 - f) * p0 + f * k.tip, rot, true}, q.back());
      if (!r.converged) return false;
      q.push_back(r.q);
      t.push_back(0.0);  // set below, once the segment's duration is known
      stop.push_back(false);
    }
    const double motion = (q.back() - start).cwiseAbs().maxCoeff() / p.demo_speed;
    const double duration = std::max(k.min_time, motion) * (1.0 + p.timing_jitter * u(rng));
    const double t0 = t[t.size() - pieces - 1];
    for (int i = 1; i <= pieces; ++i)
      t[t.size() - pieces - 1 + i] = t0 + duration * static_cast<double>(i) / pieces;
    stop.back() = k.stop || k.dwell > 0;
    if (k.dwell > 0) {
      t.push_back(t.back() + k.dwell * (1.0 + p.timing_jitter * u(rng)));
      q.push_back(q.back());
      stop.push_back(true);
    }
    prev = arm.tip(q.back());
  }
  stop.back() = true;
  std::vector<Joints> v(q.size(), Joints::Zero());
  for (std::size_t i = 1; i + 1 < q.size(); ++i)
    if (!stop[i]) v[i] = (q[i + 1] - q[i - 1]) / (t[i + 1] - t[i - 1]);
  core::Demonstration d;
  d.configurations = sample(q, v, t, p.dt);
  d.points.resize(3, d.configurations.cols());
  for (int f = 0; f < d.configurations.cols(); ++f) {
    const Joints qf = Arm::clamp(Joints(d.configurations.col(f)));
    d.configurations.col(f) = qf;
    if (scene.firstContact(qf)) return false;
    d.points.col(f) = arm.tip(qf).translation();
  }
  d.landmarks = bowlLandmark(p, bowl);
  *out = std::move(d);
  return true;
}

}  // namespace

core::FeatureSpec featureSpec() {
  core::FeatureSpec f;
  f.config_dim = kJoints;
  f.point_dim = 3;
  f.use_config = true;
  f.landmarks = {0};
  return f;
}

core::LearnSettings learnSettings() {
  core::LearnSettings s;
  s.states = 24;
  // 1e-3 ((0.03 rad)^2, (3 cm)^2), not 1e-4: the demonstrations span a 2-D family (the bowl's
  // position) in a 10-D feature space, so with 1e-4 the states' Gaussians are ~1 cm / 0.01 rad
  // thin across it. No 7-D roadmap of a few thousand vertices follows such a thin tube, and the
  // cheapest plan then stacks the remaining temporal edges wherever the robot is (a plan from
  // the carry skipping to the last step far from the bowl: "no-dump").
  s.shrinkage = 1e-3;
  return s;
}

namespace {
void checkParams(const Params& p) {
  if (!(p.dt > 0.0) || !(p.demo_speed > 0.0))
    throw core::InputError("baxter: dt and demo_speed must be positive");
}
// Demonstrations are given without the roll and the lamp shade (paper §V-B).
Params demoScene(const Params& p) {
  Params d = p;
  d.lamp_bottom = 1e3;
  return d;
}
core::Rng demoRng(long seed) {
  return core::Rng(static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull + 11);
}
}  // namespace

core::Demonstration demonstrateAt(const Params& p, const Eigen::Vector2d& bowl, long seed) {
  checkParams(p);
  const Scene scene(demoScene(p), Layout{});
  const Joints ready = readyConfiguration(p, scene.arm());
  core::Rng rng = demoRng(seed);
  core::Demonstration d;
  for (int attempt = 0; attempt < 50; ++attempt)
    if (demonstrate(p, scene, ready, bowl, rng, &d)) return d;
  throw core::InputError("baxter: no feasible demonstration for the bowl at (" +
                         std::to_string(bowl.x()) + ", " + std::to_string(bowl.y()) + ")");
}

core::DemoSet makeDemonstrations(const Params& p, long seed) {
  if (p.demonstrations < 2) throw core::InputError("baxter: demonstrations must be >= 2");
  checkParams(p);
  const Scene scene(demoScene(p), Layout{});
  const Joints ready = readyConfiguration(p, scene.arm());
  core::Rng rng = demoRng(seed);
  core::DemoSet set;
  set.robot = "baxter";
  set.dt = p.dt;
  set.features = featureSpec();
  set.landmark_names = {"bowl"};
  for (int i = 0; i < p.demonstrations; ++i) {
    core::Demonstration d;
    int attempts = 0;
    while (!demonstrate(p, scene, ready, sampleRegion(p, rng), rng, &d)) {
      if (++attempts >= 50)
        throw core::InputError(
            "baxter: the demonstrator found no feasible demonstration in 50 "
            "tries; check the bowl region and the scene parameters");
    }
    set.demos.push_back(std::move(d));
  }
  return set;
}

std::vector<long> defaultSeeds(const Params& p) {
  std::vector<long> s;
  for (int i = 0; i < p.cases; ++i) s.push_back(i);
  return s;
}

}  // namespace strm::environments::baxter
