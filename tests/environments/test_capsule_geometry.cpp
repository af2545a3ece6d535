// The closed-form distances of the analytic Baxter backend against brute force: the distance from
// densely sampled points of the segment, computed exactly per point. With N samples of a segment
// of length L, the sampled minimum is an upper bound of the true distance and exceeds it by at
// most L / (2 N) (the point distance is 1-Lipschitz), which is the slack each check allows.
#include <gtest/gtest.h>

#include <random>

#include "core/types.hpp"
#include "environments/baxter/capsule_geometry.hpp"

namespace strm::environments::baxter::geometry {
namespace {

constexpr int kSamples = 4000;

double pointBoxDistance(const V3& p, const V3& h) {
  return (p - p.cwiseMax(-h).cwiseMin(h)).norm();
}

// min over the sampled segment points of `point_distance`.
template <class F>
double sampledMinimum(const V3& a, const V3& b, F&& point_distance) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSamples; ++k)
    best = std::min(best, point_distance(a + (b - a) * (static_cast<double>(k) / kSamples)));
  return best;
}

V3 uniform(core::Rng& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return V3(u(rng), u(rng), u(rng));
}

// Segments around a unit-sized primitive: random ends, short and long, many through it.
std::pair<V3, V3> randomSegment(core::Rng& rng) {
  std::uniform_real_distribution<double> len(0.0, 1.5);
  const V3 a = uniform(rng, -1.2, 1.2);
  V3 dir = uniform(rng, -1.0, 1.0);
  if (std::uniform_int_distribution<int>(0, 7)(rng) == 0) dir = V3::Unit(rng() % 3);  // parallel
  return {a, a + dir.normalized() * len(rng)};
}

void expectWithinSampling(double exact, double sampled, const V3& a, const V3& b) {
  const double slack = (b - a).norm() / (2.0 * kSamples) + 1e-12;
  EXPECT_LE(exact, sampled + 1e-12) << "a " << a.transpose() << " b " << b.transpose();
  EXPECT_GE(exact, sampled - slack) << "a " << a.transpose() << " b " << b.transpose();
}

TEST(CapsuleGeometry, PointSegmentDistanceMatchesDenseSampling) {
  core::Rng rng(1);
  for (int n = 0; n < 300; ++n) {
    const auto [a, b] = randomSegment(rng);
    const V3 p = uniform(rng, -1.5, 1.5);
    const double exact = std::sqrt(pointSegmentDistance2(p, a, b));
    expectWithinSampling(exact, sampledMinimum(a, b, [&](const V3& x) { return (x - p).norm(); }),
                         a, b);
  }
  EXPECT_DOUBLE_EQ(pointSegmentDistance2(V3(1, 2, 3), V3(0, 0, 0), V3(0, 0, 0)), 14.0);
}

TEST(CapsuleGeometry, SegmentSegmentDistanceMatchesDenseSampling) {
  core::Rng rng(2);
  for (int n = 0; n < 300; ++n) {
    const auto [a, b] = randomSegment(rng);
    auto [c, d] = randomSegment(rng);
    if (n % 10 == 0) d = c + (b - a) * 0.7;  // parallel segments
    const double exact = std::sqrt(segmentSegmentDistance2(a, b, c, d));
    // Named copies: clang 14 cannot capture structured bindings in a lambda.
    const V3 c0 = c, d0 = d;
    const double sampled = sampledMinimum(
        a, b, [&](const V3& x) { return std::sqrt(pointSegmentDistance2(x, c0, d0)); });
    expectWithinSampling(exact, sampled, a, b);
  }
}

TEST(CapsuleGeometry, SegmentBoxDistanceMatchesDenseSampling) {
  core::Rng rng(3);
  int inside = 0, outside = 0;
  for (int n = 0; n < 2000; ++n) {
    const auto [a, b] = randomSegment(rng);
    const V3 h = uniform(rng, 0.05, 0.8);
    const double exact = std::sqrt(segmentBoxDistance2(a, b, h));
    const double sampled =
        sampledMinimum(a, b, [&](const V3& x) { return pointBoxDistance(x, h); });
    expectWithinSampling(exact, sampled, a, b);
    (exact == 0.0 ? inside : outside)++;
  }
  // Both regimes were exercised.
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 200);
}

TEST(CapsuleGeometry, SegmentBoxDistanceOfKnownCases) {
  const V3 h(1, 1, 1);
  // Parallel to a face, 0.5 above it.
  EXPECT_NEAR(std::sqrt(segmentBoxDistance2(V3(-3, 0, 1.5), V3(3, 0, 1.5), h)), 0.5, 1e-15);
  // Skew past an edge: the line x = 2 - t, y = t, z = 0 passes the edge (1, 1, z) at distance
  // |1 + 1 - 2| / sqrt(2) = 0 ... shifted by 0.3 along x: 0.3 / sqrt(2).
  EXPECT_NEAR(std::sqrt(segmentBoxDistance2(V3(2.3, 0, 0), V3(0.3, 2, 0), h)), 0.3 / std::sqrt(2),
              1e-15);
  // Through the box.
  EXPECT_EQ(segmentBoxDistance2(V3(-2, 0.2, 0.1), V3(2, -0.3, 0.0), h), 0.0);
  // A degenerate segment is a point.
  EXPECT_NEAR(segmentBoxDistance2(V3(2, 3, 1), V3(2, 3, 1), h), 1 + 4, 1e-15);
}

TEST(CapsuleGeometry, PointCylinderDistanceMatchesDenseSurfaceSampling) {
  // Outside points against a dense grid of the cylinder's surface (side and both caps).
  core::Rng rng(4);
  const double R = 0.4, H = 0.3;
  std::vector<V3> surface;
  for (int i = 0; i < 720; ++i) {
    const double th = 2 * M_PI * i / 720;
    for (int k = 0; k <= 300; ++k)
      surface.emplace_back(R * std::cos(th), R * std::sin(th), -H + 2 * H * k / 300);
    for (int k = 0; k < 200; ++k) {
      const double rho = R * k / 200;
      surface.emplace_back(rho * std::cos(th), rho * std::sin(th), H);
      surface.emplace_back(rho * std::cos(th), rho * std::sin(th), -H);
    }
  }
  for (int n = 0; n < 60; ++n) {
    const V3 p = uniform(rng, -1.0, 1.0);
    const double exact = pointCylinderDistance(p, R, H);
    if (std::hypot(p.x(), p.y()) <= R && std::abs(p.z()) <= H) {
      EXPECT_EQ(exact, 0.0);
      continue;
    }
    double sampled = std::numeric_limits<double>::infinity();
    for (const V3& s : surface) sampled = std::min(sampled, (s - p).norm());
    // Grid spacing: 2 pi R / 720 around, 2 H / 300 and R / 200 along: within 2e-3 m.
    EXPECT_LE(exact, sampled + 1e-12) << p.transpose();
    EXPECT_GE(exact, sampled - 2e-3) << p.transpose();
  }
}

TEST(CapsuleGeometry, SegmentCylinderBoundsEncloseTheDenseSamplingMinimum) {
  core::Rng rng(5);
  int touching = 0, apart = 0;
  for (int n = 0; n < 2000; ++n) {
    const auto [a, b] = randomSegment(rng);
    const double R = std::uniform_real_distribution<double>(0.05, 0.7)(rng);
    const double H = std::uniform_real_distribution<double>(0.05, 0.7)(rng);
    const DistanceBounds d = segmentCylinderDistance(a, b, R, H, -1.0, 1e-12);
    EXPECT_LE(d.lower, d.upper);
    EXPECT_LE(d.upper - d.lower, 1e-12);
    const double sampled =
        sampledMinimum(a, b, [&](const V3& x) { return pointCylinderDistance(x, R, H); });
    expectWithinSampling(d.lower, sampled, a, b);
    expectWithinSampling(d.upper, sampled, a, b);
    (d.upper == 0.0 ? touching : apart)++;
  }
  EXPECT_GT(touching, 50);
  EXPECT_GT(apart, 200);
}

TEST(CapsuleGeometry, SegmentCylinderDecisionIsConservativeAndTight) {
  // Stopping early at `decide` = r must give the same answer as the converged distance, except
  // where that distance is within the default tolerance (1e-10 m) above r.
  core::Rng rng(6);
  int closer = 0;
  for (int n = 0; n < 20000; ++n) {
    const auto [a, b] = randomSegment(rng);
    const double R = 0.3, H = 0.2;
    const double r = std::uniform_real_distribution<double>(0.0, 0.2)(rng);
    const double exact = segmentCylinderDistance(a, b, R, H, -1.0, 1e-13).upper;
    const bool touches = segmentCylinderDistance(a, b, R, H, r).lower < r;
    if (exact < r) {
      EXPECT_TRUE(touches) << "never misses a contact";
    } else if (exact >= r + 1e-10) {
      EXPECT_FALSE(touches);
    }
    closer += exact < r;
  }
  EXPECT_GT(closer, 500);
}

TEST(CapsuleGeometry, SegmentCylinderOfKnownCases) {
  const double R = 1.0, H = 1.0;
  // Passing the side at height 0, 0.5 from it.
  EXPECT_NEAR(segmentCylinderDistance(V3(1.5, -2, 0), V3(1.5, 2, 0), R, H).upper, 0.5, 1e-10);
  // Over the top cap, 0.25 above it.
  EXPECT_NEAR(segmentCylinderDistance(V3(-3, 0.2, 1.25), V3(3, 0.2, 1.25), R, H).upper, 0.25,
              1e-10);
  // Past the rim diagonally: the point (2, 0, 2) is sqrt(2) from the rim point (1, 0, 1).
  EXPECT_NEAR(segmentCylinderDistance(V3(2, -1, 2), V3(2, 1, 2), R, H).upper, std::sqrt(2.0),
              1e-10);
  // Through it.
  EXPECT_EQ(segmentCylinderDistance(V3(0, 0, -3), V3(0, 0, 3), R, H).upper, 0.0);
}

}  // namespace
}  // namespace strm::environments::baxter::geometry
