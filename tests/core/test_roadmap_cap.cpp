// RoadmapSettings::max_neighbors: a new vertex connects to its n nearest earlier vertices within
// eps, checked against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/roadmap.hpp"
#include "tests/support/free_plane.hpp"

namespace strm::core {
namespace {

TEST(RoadmapNeighbourCap, ConnectsEachNewVertexToItsNearestEarlierVerticesWithinEps) {
  testing::FreePlane plane(10.0);
  const int cap = 6;
  const double eps = 2.0;
  Roadmap rm(plane, RoadmapSettings{eps, true, 5, cap});
  Rng rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int i = 0; i < 300; ++i) {
    Vec q(2);
    q << u(rng), u(rng);
    ASSERT_TRUE(rm.addVertex(q));
  }
  for (VertexId v = 0; v < rm.vertexCount(); ++v) {
    std::vector<std::pair<double, VertexId>> earlier;  // brute force
    for (VertexId w = 0; w < v; ++w) {
      const double d = (rm.configuration(w) - rm.configuration(v)).norm();
      if (d <= eps) earlier.emplace_back(d, w);
    }
    std::sort(earlier.begin(), earlier.end());
    if (earlier.size() > std::size_t(cap)) earlier.resize(cap);
    std::vector<VertexId> expected, got;
    for (const auto& [d, w] : earlier) expected.push_back(w);
    for (const RoadmapArc& arc : rm.arcs(v))
      if (arc.to < v) got.push_back(arc.to);
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "vertex " << v;
  }
}

}  // namespace
}  // namespace strm::core
