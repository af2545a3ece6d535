// KdTree (core/nearest.hpp) against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "core/nearest.hpp"

namespace strm::core {
namespace {

std::vector<Vec> randomPoints(Rng& rng, int n, int dim, bool clustered) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec> pts;
  for (int i = 0; i < n; ++i) {
    Vec p(dim);
    for (int k = 0; k < dim; ++k) p[k] = clustered ? std::round(u(rng) * 4.0) / 4.0 : u(rng);
    pts.push_back(p);
  }
  return pts;
}

TEST(KdTree, RadiusQueriesEqualBruteForceInSeveralDimensions) {
  for (int dim : {1, 2, 3, 7}) {
    for (long seed = 0; seed < 5; ++seed) {
      Rng rng(seed * 31 + dim);
      const bool clustered = seed % 2 == 1;  // many coincident points
      const auto pts = randomPoints(rng, 700, dim, clustered);
      KdTree tree(dim, 4);
      for (std::size_t i = 0; i < pts.size(); ++i)
        tree.insert(pts[i], static_cast<std::uint32_t>(i * 3));
      ASSERT_EQ(tree.size(), pts.size());
      const auto queries = randomPoints(rng, 40, dim, false);
      for (const Vec& q : queries) {
        for (double r : {0.0, 0.05, 0.2, 0.6}) {
          std::vector<std::uint32_t> got;
          tree.radius(q, r, got);
          std::sort(got.begin(), got.end());
          std::vector<std::uint32_t> want;
          for (std::size_t i = 0; i < pts.size(); ++i)
            if ((pts[i] - q).norm() <= r) want.push_back(static_cast<std::uint32_t>(i * 3));
          EXPECT_EQ(got, want) << "dim " << dim << " seed " << seed << " r " << r;
        }
      }
    }
  }
}

TEST(KdTree, NearestIsAsCloseAsTheBruteForceNearest) {
  for (int dim : {2, 7}) {
    Rng rng(dim);
    const auto pts = randomPoints(rng, 500, dim, false);
    KdTree tree(dim);
    EXPECT_FALSE(tree.nearest(pts[0]).has_value());
    for (std::size_t i = 0; i < pts.size(); ++i) tree.insert(pts[i], static_cast<std::uint32_t>(i));
    for (const Vec& q : randomPoints(rng, 100, dim, false)) {
      double best = 1e300;
      for (const Vec& p : pts) best = std::min(best, (p - q).norm());
      const auto got = tree.nearest(q);
      ASSERT_TRUE(got.has_value());
      EXPECT_DOUBLE_EQ((pts[*got] - q).norm(), best);
    }
  }
}

TEST(KdTree, NearestKHoldsTheKClosestPointsLikeBruteForce) {
  for (int dim : {1, 3, 7}) {
    for (long seed = 0; seed < 4; ++seed) {
      Rng rng(seed * 17 + dim);
      const bool clustered = seed % 2 == 1;  // ties at equal distances
      const auto pts = randomPoints(rng, 600, dim, clustered);
      KdTree tree(dim, 4);
      std::vector<std::uint32_t> none;
      tree.nearestK(pts[0], 3, none);
      EXPECT_TRUE(none.empty());
      for (std::size_t i = 0; i < pts.size(); ++i)
        tree.insert(pts[i], static_cast<std::uint32_t>(i));
      for (const Vec& q : randomPoints(rng, 30, dim, false)) {
        std::vector<double> d;
        for (const Vec& p : pts) d.push_back((p - q).squaredNorm());
        std::vector<double> sorted = d;
        std::sort(sorted.begin(), sorted.end());
        for (int k : {0, 1, 5, 40, 600, 900}) {
          std::vector<std::uint32_t> got;
          tree.nearestK(q, k, got);
          const std::size_t want = std::min<std::size_t>(k, pts.size());
          ASSERT_EQ(got.size(), want) << k;
          EXPECT_EQ(std::set<std::uint32_t>(got.begin(), got.end()).size(), want);
          // Every returned point is no farther than the k-th closest distance.
          for (std::uint32_t id : got) EXPECT_LE(d[id], sorted[want - 1]) << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace strm::core
