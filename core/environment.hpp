#pragma once
// The robot-and-world interface that the planner sees. Robots implement it in environments/;
// nothing in core/ knows a specific robot.
#include <vector>

#include "core/obstacles.hpp"
#include "core/types.hpp"

namespace strm::core {

/// A configuration space with bounds, a task point p(q) and static obstacles; a robot that can
/// meet moving ones (docs/design.md §18) also answers whether a motion keeps clear of a ball.
///
/// Distances are Euclidean in configuration space and motions are straight segments, as in the
/// paper's roadmap (§IV-A). Implementations must be safe to call concurrently from several
/// threads for const methods.
class Environment {
 public:
  virtual ~Environment() = default;

  /// Configuration dimension d.
  virtual int dim() const = 0;
  /// Lower and upper configuration bounds (size d each).
  virtual const Vec& lowerBounds() const = 0;
  virtual const Vec& upperBounds() const = 0;

  /// Dimension k of the task point p(q) (2 for a planar point, 3 for a tool tip).
  virtual int pointDim() const = 0;
  /// p(q): the task point whose position relative to the landmarks enters the features
  /// (docs/design.md §3).
  virtual Vec taskPoint(const Vec& q) const = 0;
  /// p(q) written to out[0, pointDim()): the same values as taskPoint without its allocation (the
  /// edge moments take one at every quadrature node). The default copies taskPoint's result.
  virtual void taskPointTo(const Vec& q, double* out) const {
    const Vec p = taskPoint(q);
    for (Eigen::Index i = 0; i < p.size(); ++i) out[i] = p[i];
  }
  /// dp/dq (k x d). The default is a central finite difference; robots with an analytic
  /// Jacobian override it.
  virtual Mat taskPointJacobian(const Vec& q) const {
    constexpr double kStep = 1e-6;
    Mat J(pointDim(), dim());
    Vec a = q, b = q;
    for (int i = 0; i < dim(); ++i) {
      a[i] = q[i] + kStep;
      b[i] = q[i] - kStep;
      J.col(i) = (taskPoint(a) - taskPoint(b)) / (2.0 * kStep);
      a[i] = b[i] = q[i];
    }
    return J;
  }

  /// True when q is inside the bounds and collision-free.
  virtual bool isStateValid(const Vec& q) const = 0;
  /// True when the straight motion a -> b is valid: checked exactly where the robot allows it,
  /// otherwise at motionResolution() in configuration-space distance. Both ends must be valid.
  virtual bool isMotionValid(const Vec& a, const Vec& b) const = 0;
  /// isMotionValid for a motion whose two ends are already known to be valid (roadmap vertices):
  /// implementations may skip re-checking the ends. The default is isMotionValid.
  virtual bool isMotionValidBetweenValid(const Vec& a, const Vec& b) const {
    return isMotionValid(a, b);
  }
  /// Whether the straight motion a -> b keeps the robot clear of the closed ball (c, r) in the
  /// task point's space (a moving obstacle where the sensor saw it). The default: true, for a
  /// robot with no model of moving obstacles (they are then judged, never avoided).
  virtual bool motionClearOfBall(const Vec& a, const Vec& b, const Vec& c, double r) const {
    static_cast<void>(a), static_cast<void>(b), static_cast<void>(c), static_cast<void>(r);
    return true;
  }
  /// An axis-aligned box [lo, hi] of the task point's space (pointDim() entries each) that holds
  /// the whole robot along the straight motion a -> b: the revalidation axis re-checks only the
  /// edges whose box meets a moved obstacle. The default: false (unknown: every edge is a
  /// candidate).
  virtual bool sweptBox(const Vec& a, const Vec& b, double* lo, double* hi) const {
    static_cast<void>(a), static_cast<void>(b), static_cast<void>(lo), static_cast<void>(hi);
    return false;
  }
  /// Axis-aligned boxes of the task point's space (2 pointDim() doubles each, lo then hi,
  /// appended to `boxes`) whose union holds every part of the robot that motionClearOfBall tests
  /// along a -> b: a finer cover than one box for a robot with links (the cell map registers an
  /// edge in the cells these touch). The default: false (none; sweptBox alone).
  virtual bool sweptCover(const Vec& a, const Vec& b, std::vector<double>& boxes) const {
    static_cast<void>(a), static_cast<void>(b), static_cast<void>(boxes);
    return false;
  }
  /// Configuration-space step used by discretised motion checks.
  virtual double motionResolution() const = 0;

  /// Time (s) the robot needs to move straight from a to b at its velocity limits.
  virtual double travelTime(const Vec& a, const Vec& b) const = 0;

  /// Euclidean distance in configuration space.
  static double distance(const Vec& a, const Vec& b) { return (a - b).norm(); }
};

}  // namespace strm::core
