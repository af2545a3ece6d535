// nav2d synthetic demonstrator (paper §V-A, Fig. 6a; docs/design.md §8).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "environments/nav2d/detail/common.hpp"
#include "environments/nav2d/detail/seeding.hpp"
#include "environments/nav2d/nav2d.hpp"

namespace strm::environments::nav2d {

namespace {

using detail::kPi;
constexpr int kPiecePoints = 600;  // dense polyline points per piece of the path

Vec2 polar(const Vec2& centre, double r, double theta) {
  return centre + r * Vec2(std::cos(theta), std::sin(theta));
}

// The geometric path of one demonstration as a dense polyline (start and goal exact).
std::vector<Vec2> demoPath(const Params& p, const Vec2& beacon, const Vec2& goal, core::Rng& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double loop_r =
      p.beacon_radius * (p.loop_radius_min + u01(rng) * (p.loop_radius_max - p.loop_radius_min));
  const double growth = loop_r * p.loop_growth * (0.5 + 0.5 * u01(rng));
  // The loop starts and ends where the counter-clockwise tangent points at the goal, so the path
  // leaves the loop heading for the goal.
  const Vec2 to_goal = goal - beacon;
  const double theta0 =
      std::atan2(to_goal.y(), to_goal.x()) - kPi / 2.0 + std::clamp(0.1 * normal(rng), -0.2, 0.2);
  const Vec2 from_beacon = p.start - beacon;
  const double r_start = from_beacon.norm();
  const double phi_start = std::atan2(from_beacon.y(), from_beacon.x());
  // Counter-clockwise sweep of the approach, in (0, 2 pi].
  double sweep = std::fmod(theta0 - phi_start, 2.0 * kPi);
  if (sweep <= 0.0) sweep += 2.0 * kPi;

  std::vector<Vec2> path;
  path.reserve(3 * kPiecePoints);
  // Approach: a spiral from the start whose radius falls as u^2, so it meets the loop tangentially.
  for (int i = 0; i < kPiecePoints; ++i) {
    const double u = 1.0 - static_cast<double>(i) / kPiecePoints;  // 1 at the start, -> 0
    path.push_back(polar(beacon, loop_r + (r_start - loop_r) * u * u, theta0 - u * sweep));
  }
  path.front() = p.start;
  // One full counter-clockwise loop, radius growing by `growth`.
  for (int i = 0; i <= kPiecePoints; ++i) {
    const double f = static_cast<double>(i) / kPiecePoints;
    path.push_back(polar(beacon, loop_r + growth * f, theta0 + 2.0 * kPi * f));
  }
  // Exit: a cubic Hermite curve leaving along the loop's tangent and arriving at the goal.
  const Vec2 p0 = path.back();
  const double dr = growth / (2.0 * kPi);
  const Vec2 t0 = (dr * Vec2(std::cos(theta0), std::sin(theta0)) +
                   (loop_r + growth) * Vec2(-std::sin(theta0), std::cos(theta0)))
                      .normalized();
  const double len = (goal - p0).norm();
  const Vec2 m0 = len * t0, m1 = len * (goal - p0).normalized();
  for (int i = 1; i <= kPiecePoints; ++i) {
    const double t = static_cast<double>(i) / kPiecePoints;
    const double t2 = t * t, t3 = t2 * t;
    path.push_back((2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * goal +
                   (t3 - t2) * m1);
  }
  path.back() = goal;

  // Smooth lateral noise: a few sine modes of the normalised arc length, zero at both ends.
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
  const double total = arc.back();
  double amp[3];
  for (int k = 0; k < 3; ++k) amp[k] = p.demo_path_noise * normal(rng) / (k + 1);
  std::vector<Vec2> noisy = path;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Vec2 tangent = (path[i + 1] - path[i - 1]).normalized();
    const Vec2 normal_dir(-tangent.y(), tangent.x());
    double offset = 0.0;
    for (int k = 0; k < 3; ++k) offset += amp[k] * std::sin(kPi * (k + 1) * arc[i] / total);
    noisy[i] = path[i] + offset * normal_dir;
  }
  return noisy;
}

// Samples a polyline at a fixed dt under a smooth speed profile (m/s as a function of arc length),
// slowing the whole motion slightly so the last frame lands exactly on the end.
core::Mat timeSample(const std::vector<Vec2>& path, const Params& p, core::Rng& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double v0 =
      p.max_speed * (p.demo_speed_min + u01(rng) * (p.demo_speed_max - p.demo_speed_min));
  const double wobble = p.demo_speed_wobble * u01(rng);
  const double cycles = 1.0 + std::floor(3.0 * u01(rng));
  const double psi = 2.0 * kPi * u01(rng);
  constexpr double kRamp = 0.5;  // m of gentle start and stop
  std::vector<double> arc(path.size(), 0.0), time(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i)
    arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
  const double total = arc.back();
  auto speed = [&](double s) {
    const double ease = std::clamp(std::min(s, total - s) / kRamp, 0.15, 1.0);
    return v0 * ease * (1.0 + wobble * std::sin(2.0 * kPi * cycles * s / total + psi));
  };
  for (std::size_t i = 1; i < path.size(); ++i)
    time[i] = time[i - 1] + (arc[i] - arc[i - 1]) / speed(0.5 * (arc[i] + arc[i - 1]));
  const int intervals = std::max(1, static_cast<int>(std::ceil(time.back() / p.demo_dt)));
  const double stretch = intervals * p.demo_dt / time.back();  // >= 1: never faster than planned
  core::Mat frames(2, intervals + 1);
  std::size_t seg = 1;
  for (int j = 0; j <= intervals; ++j) {
    const double t = j * p.demo_dt / stretch;
    while (seg + 1 < path.size() && time[seg] < t) ++seg;
    const double span = time[seg] - time[seg - 1];
    const double f = span > 0.0 ? std::clamp((t - time[seg - 1]) / span, 0.0, 1.0) : 1.0;
    frames.col(j) = (1.0 - f) * path[seg - 1] + f * path[seg];
  }
  frames.col(0) = path.front();
  frames.col(intervals) = path.back();
  return frames;
}

}  // namespace

core::DemoSet makeDemonstrations(const Params& params, long seed) {
  validate(params);
  core::Rng rng = detail::seededRng(seed, detail::kDemonstrationStream);
  std::normal_distribution<double> noise(0.0, params.demo_frame_noise);
  core::DemoSet set;
  set.robot = "nav2d";
  set.dt = params.demo_dt;
  set.features = featureSpec();
  set.landmark_names = {"beacon", "goal"};
  for (int i = 0; i < params.demonstrations; ++i) {
    const Vec2 beacon = params.beacon_region.sample(rng);
    const Vec2 goal = params.goal_region.sample(rng);
    core::Mat q = timeSample(demoPath(params, beacon, goal, rng), params, rng);
    if (params.demo_frame_noise > 0.0)
      for (int t = 1; t + 1 < q.cols(); ++t)
        for (int r = 0; r < 2; ++r) q(r, t) += noise(rng);
    core::Demonstration demo;
    demo.configurations = q;
    demo.points = q;
    demo.landmarks = core::Landmarks(2, 2);
    demo.landmarks << beacon.x(), goal.x(), beacon.y(), goal.y();  // columns: beacon, goal
    set.demos.push_back(std::move(demo));
  }
  return set;
}

}  // namespace strm::environments::nav2d
