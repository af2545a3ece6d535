#pragma once
// The executor's committed motion (core/executor.cpp): timed waypoints of the plans it follows.
#include <algorithm>
#include <utility>
#include <vector>

#include "core/environment.hpp"
#include "core/replanning_planner.hpp"
#include "core/sensing.hpp"
#include "core/types.hpp"

namespace strm::core::detail {

/// The robot's committed motion: timed waypoints, piecewise linear; after the last one the robot
/// holds still.
struct Timeline {
  struct Point {
    double t;
    Vec q;
    int step;
  };
  std::vector<Point> points;

  /// Index of the last point with time <= t (points sorted by time; -1 if none).
  int lastAtOrBefore(double t) const {
    auto it = std::upper_bound(points.begin(), points.end(), t,
                               [](double x, const Point& p) { return x < p.t; });
    return static_cast<int>(it - points.begin()) - 1;
  }
  /// Configuration and task step at time t.
  std::pair<Vec, int> at(double t) const {
    const int i = lastAtOrBefore(t);
    if (i < 0) return {points.front().q, points.front().step};
    if (i + 1 >= static_cast<int>(points.size())) return {points[i].q, points[i].step};
    const Point& a = points[i];
    const Point& b = points[i + 1];
    const double span = b.t - a.t;
    const double u = span > 0.0 ? (t - a.t) / span : 1.0;
    return {a.q + u * (b.q - a.q), a.step};
  }
  /// Replaces the motion after `from` by: hold still until `start`, then follow `plan`.
  void install(double from, double start, const Plan& plan, const Environment& env) {
    auto [q0, s0] = at(from);
    const int i = lastAtOrBefore(from);
    points.resize(static_cast<std::size_t>(std::max(i + 1, 0)));
    if (points.empty() || points.back().t < from) points.push_back({from, q0, s0});
    if (start > from) points.push_back({start, q0, s0});
    double t = start;
    Vec prev = q0;
    for (std::size_t k = 0; k < plan.q.size(); ++k) {
      t += env.travelTime(prev, plan.q[k]);
      points.push_back({t, plan.q[k], plan.step[k]});
      prev = plan.q[k];
    }
  }
  double endTime() const { return points.back().t; }
  /// When the motion after t_from reaches each of `states` task steps (from s_from, the step at
  /// t_from); steps it does not reach continue at `step_seconds`' pace from the last it does.
  std::vector<double> stepTimes(double t_from, int s_from, int states,
                                const std::vector<double>& step_seconds) const {
    std::vector<double> when = stepTimesAtPace(t_from, s_from, states, step_seconds);
    int reached = s_from;
    for (std::size_t i = static_cast<std::size_t>(std::max(lastAtOrBefore(t_from) + 1, 0));
         i < points.size() && reached < states - 1; ++i)
      while (reached < std::min(points[i].step, states - 1))
        when[static_cast<std::size_t>(++reached)] = points[i].t;
    for (int s = reached + 1; s < states; ++s) {
      const auto k = static_cast<std::size_t>(s);
      when[k] = when[k - 1] + (k - 1 < step_seconds.size() ? step_seconds[k - 1] : 0.0);
    }
    return when;
  }
};

}  // namespace strm::core::detail
