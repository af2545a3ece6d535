#pragma once
// Closed-form distances between a segment (a capsule's axis) and the primitives of the Baxter
// scene, for the analytic collision backend (capsule_scene.hpp). A capsule of radius r touches a
// primitive exactly when the distance from its axis segment to the primitive is at most r.
//
// Boxes and cylinders are given in their own frame (the caller maps the segment into it):
//  - box: [-h, h] per axis (h = half side lengths), solid;
//  - cylinder: radius R around the z axis, z in [-H, H] (H = half height), solid.
// Every function is pure and allocation-free.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace strm::environments::baxter::geometry {

using V3 = Eigen::Vector3d;

/// Squared distance (m^2) from point p to segment [a, b]. Exact.
inline double pointSegmentDistance2(const V3& p, const V3& a, const V3& b) {
  const V3 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

/// Squared distance (m^2) between segments [p0, p1] and [q0, q1]: closest points by clamped
/// parameters (Ericson, Real-Time Collision Detection, §5.1.9). Exact.
inline double segmentSegmentDistance2(const V3& p0, const V3& p1, const V3& q0, const V3& q1) {
  const V3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-16 && e <= 1e-16) return r.squaredNorm();
  if (a <= 1e-16) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-16) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-16 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - q0 - t * d2).squaredNorm();
}

/// Squared distance (m^2) from segment [a, b] to the solid box [-h, h] (box frame). Exact.
///
/// With x(t) = a + t (b - a), the squared distance g(t) = |x(t) - clamp(x(t), -h, h)|^2 is convex
/// and piecewise quadratic, so g'(t) is continuous, nondecreasing and linear between the (at most
/// six) parameters where some x_i(t) = +-h_i. The breakpoints bracket the root of g' to an
/// interval free of breakpoints, where g' is linear: its root is then found exactly.
inline double segmentBoxDistance2(const V3& a, const V3& b, const V3& h) {
  const V3 d = b - a;
  auto excess = [&](double t, int i) {
    const double x = a[i] + t * d[i];
    return x - std::clamp(x, -h[i], h[i]);
  };
  auto slope = [&](double t) {  // g'(t) / 2
    return d[0] * excess(t, 0) + d[1] * excess(t, 1) + d[2] * excess(t, 2);
  };
  auto value = [&](double t) {
    const double e0 = excess(t, 0), e1 = excess(t, 1), e2 = excess(t, 2);
    return e0 * e0 + e1 * e1 + e2 * e2;
  };
  double lo = 0.0, hi = 1.0, slo = slope(0.0), shi = slope(1.0);
  if (slo >= 0.0) return value(0.0);
  if (shi <= 0.0) return value(1.0);
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double face : {-h[i], h[i]}) {
      const double t = (face - a[i]) / d[i];
      if (!(t > lo && t < hi)) continue;
      const double s = slope(t);
      if (s <= 0.0) {
        lo = t;
        slo = s;
      } else {
        hi = t;
        shi = s;
      }
    }
  }
  return value(lo + (hi - lo) * (-slo / (shi - slo)));
}

/// Distance (m) from point p to the solid cylinder (cylinder frame). Exact.
inline double pointCylinderDistance(const V3& p, double R, double H) {
  const double u = std::max(std::hypot(p.x(), p.y()) - R, 0.0);
  const double v = std::max(std::abs(p.z()) - H, 0.0);
  return std::hypot(u, v);
}

/// Certified bounds on a distance: lower <= true distance <= upper (m).
struct DistanceBounds {
  double lower = 0.0;
  double upper = 0.0;
};

/// Bounds on the distance (m) from segment [a, b] to the solid cylinder (cylinder frame).
///
/// The distance f(t) from x(t) = a + t (b - a) to a convex set is convex in t and continuously
/// differentiable wherever it is positive (df/dt = the unit vector to the nearest point, dotted
/// with b - a). The minimiser is bracketed by the sign of f' and the bracket cut at the crossing
/// of its two end tangents, which is also a certified lower bound (a convex function lies above
/// its tangents); the upper bound is the least value seen. Iterates until the bounds are within
/// `tolerance` of each other, or the upper bound drops below `decide` (then the segment is closer
/// than `decide`), or the lower bound reaches it (then it is not). Cylinder ends meet the side in a
/// rim circle, where the exact distance from a line is the root of a quartic; the bracketing
/// avoids it at the price of a tolerance.
inline DistanceBounds segmentCylinderDistance(const V3& a, const V3& b, double R, double H,
                                              double decide = -1.0, double tolerance = 1e-10) {
  const V3 d = b - a;
  // f and f' at t; f' is only needed (and defined) where f > 0.
  auto eval = [&](double t, double& slope) {
    const V3 x = a + t * d;
    const double rho = std::hypot(x.x(), x.y());
    const double u = std::max(rho - R, 0.0), v = std::max(std::abs(x.z()) - H, 0.0);
    const double f = std::hypot(u, v);
    slope = 0.0;
    if (f > 0.0) {
      const double du = u > 0.0 ? (x.x() * d.x() + x.y() * d.y()) / rho : 0.0;
      const double dv = v > 0.0 ? (x.z() > 0.0 ? d.z() : -d.z()) : 0.0;
      slope = (u * du + v * dv) / f;
    }
    return f;
  };
  double slo = 0.0, shi = 0.0;
  double flo = eval(0.0, slo), fhi = eval(1.0, shi);
  if (flo == 0.0 || fhi == 0.0) return {0.0, 0.0};
  if (slo >= 0.0) return {flo, flo};
  if (shi <= 0.0) return {fhi, fhi};
  double lo = 0.0, hi = 1.0, upper = std::min(flo, fhi);
  for (int it = 0; it < 200; ++it) {
    // Crossing of the tangents at lo (falling) and hi (rising).
    const double tx = (fhi - flo + slo * lo - shi * hi) / (slo - shi);
    const double lower = std::max(0.0, flo + slo * (tx - lo));
    if (upper - lower <= tolerance || upper < decide || (decide >= 0.0 && lower >= decide))
      return {lower, upper};
    const double w = hi - lo;
    const double t = std::clamp(tx, lo + 0.05 * w, hi - 0.05 * w);
    double s = 0.0;
    const double f = eval(t, s);
    upper = std::min(upper, f);
    if (f == 0.0 || s == 0.0) return {f, f};
    if (s < 0.0) {
      lo = t, flo = f, slo = s;
    } else {
      hi = t, fhi = f, shi = s;
    }
  }
  const double tx = (fhi - flo + slo * lo - shi * hi) / (slo - shi);
  return {std::max(0.0, flo + slo * (tx - lo)), upper};
}

}  // namespace strm::environments::baxter::geometry
