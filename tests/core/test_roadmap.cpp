// Spatial roadmap (core/roadmap.hpp): PRM structure against brute force, the temporary vertex,
// and that validity is only ever asked of the environment (and not at all when disabled).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "core/roadmap.hpp"
#include "environments/plane/plane.hpp"
#include "tests/support/search_fixtures.hpp"

namespace strm::core {
namespace {

using environments::plane::PlaneWorld;

Vec point(double x, double y) {
  Vec q(2);
  q << x, y;
  return q;
}

TEST(Roadmap, EdgesAreExactlyTheValidPairsWithinTheRadius) {
  for (long seed = 0; seed < 6; ++seed) {
    Rng rng(seed);
    const PlaneWorld world(environments::plane::randomDiscs(rng, 12, 0.03, 0.12));
    RoadmapSettings settings;
    settings.connection_radius = 0.15;
    Roadmap rm(world, settings);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int rejected = 0;
    for (int i = 0; i < 400; ++i) {
      const Vec q = point(u(rng), u(rng));
      if (!rm.addVertex(q)) {
        EXPECT_FALSE(world.isStateValid(q));
        ++rejected;
      }
    }
    EXPECT_GT(rejected, 0) << "the obstacles should reject some samples";
    std::set<std::pair<VertexId, VertexId>> edges;
    for (EdgeId e = 0; e < rm.edgeCount(); ++e) {
      const RoadmapEdge& edge = rm.edge(e);
      const Vec& a = rm.configuration(edge.a);
      const Vec& b = rm.configuration(edge.b);
      EXPECT_LE((a - b).norm(), settings.connection_radius);
      EXPECT_NEAR(edge.length, (a - b).norm(), 1e-15);
      EXPECT_TRUE(world.isMotionValid(a, b));
      EXPECT_TRUE(edges.insert(std::minmax(edge.a, edge.b)).second) << "duplicate edge";
    }
    for (VertexId i = 0; i < rm.vertexCount(); ++i) {
      EXPECT_TRUE(world.isStateValid(rm.configuration(i)));
      for (VertexId j = i + 1; j < rm.vertexCount(); ++j) {
        const bool want =
            (rm.configuration(i) - rm.configuration(j)).norm() <= settings.connection_radius &&
            world.isMotionValid(rm.configuration(i), rm.configuration(j));
        EXPECT_EQ(edges.count({i, j}) == 1, want) << i << " " << j;
      }
      // Adjacency is consistent with the edge list.
      for (const RoadmapArc& arc : rm.arcs(i)) {
        const RoadmapEdge& edge = rm.edge(arc.edge);
        EXPECT_TRUE((edge.a == i && edge.b == arc.to) || (edge.b == i && edge.a == arc.to));
      }
    }
  }
}

TEST(Roadmap, KNearestRulesJoinEachNewVertexToItsNearestAtAnyDistance) {
  const PlaneWorld world;  // no obstacles: every motion is valid
  for (Connection rule : {Connection::kKNearest, Connection::kPrmStar}) {
    RoadmapSettings settings;
    settings.connection_radius = 1e-6;  // far below the spacing: the radius rule joins nothing
    settings.connection = rule;
    settings.connect_k = 4;
    Roadmap rm(world, settings);
    Rng rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::size_t want_edges = 0;
    for (int i = 0; i < 300; ++i) {
      const std::size_t n = rm.vertexCount();
      const auto v = rm.addVertex(point(u(rng), u(rng)));
      ASSERT_TRUE(v.has_value());
      const std::size_t k =
          rule == Connection::kKNearest ? 4 : static_cast<std::size_t>(prmStarNeighbors(n + 1, 2));
      const std::size_t joined = std::min(k, n);
      want_edges += joined;
      // The new vertex's arcs (its own, all to older vertices) go to its `joined` nearest.
      ASSERT_EQ(rm.arcs(*v).size(), joined) << i;
      // Brute force: the `joined` nearest older vertices (random points: no ties).
      std::vector<std::pair<double, VertexId>> by_distance;
      for (VertexId w = 0; w < *v; ++w)
        by_distance.emplace_back((rm.configuration(w) - rm.configuration(*v)).norm(), w);
      std::sort(by_distance.begin(), by_distance.end());
      std::set<VertexId> want, got;
      for (std::size_t j = 0; j < joined; ++j) want.insert(by_distance[j].second);
      for (const RoadmapArc& arc : rm.arcs(*v)) got.insert(arc.to);
      EXPECT_EQ(got, want) << i;
    }
    EXPECT_EQ(rm.edgeCount(), want_edges);
  }
  // k(n) = ceil(e (1 + 1/d) ln n): 2-D, n = 1000: 2.718 x 1.5 x 6.908 = 28.2 -> 29.
  EXPECT_EQ(prmStarNeighbors(1000, 2), 29);
  EXPECT_EQ(prmStarNeighbors(1, 7), 1);
  RoadmapSettings bad;
  bad.connection = Connection::kKNearest;
  bad.connect_k = 0;
  EXPECT_THROW(Roadmap(world, bad), InputError);
}

TEST(Roadmap, StoresTheLiftedPointOfEveryVertex) {
  const testing::TwoLinkArm arm;
  Roadmap rm(arm, {.connection_radius = 0.5});
  const Vec q = point(0.3, -1.1);
  const VertexId v = *rm.addVertex(q);
  ASSERT_EQ(rm.lifted(v).size(), 4);
  EXPECT_EQ(rm.lifted(v).head(2), q);
  EXPECT_TRUE(rm.lifted(v).tail(2).isApprox(arm.taskPoint(q)));
}

TEST(Roadmap, TemporaryVertexJoinsValidNeighboursAndLeavesNoTrace) {
  Rng rng(7);
  const PlaneWorld world({{0.5, 0.5, 0.1}});
  Roadmap rm(world, {.connection_radius = 0.2});
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i) rm.addVertex(point(u(rng), u(rng)));
  const std::size_t n = rm.vertexCount(), m = rm.edgeCount();
  std::vector<std::size_t> degree;
  for (VertexId v = 0; v < n; ++v) degree.push_back(rm.arcs(v).size());

  for (int cycle = 0; cycle < 5; ++cycle) {
    const Vec q = point(0.3 + 0.05 * cycle, 0.5);
    const VertexId t = rm.joinTemporary(q);
    EXPECT_EQ(t, n);
    EXPECT_EQ(rm.temporaryVertex(), t);
    EXPECT_THROW(rm.addVertex(point(0.1, 0.1)), std::logic_error);
    std::size_t want = 0;
    for (VertexId v = 0; v < n; ++v)
      if ((rm.configuration(v) - q).norm() <= 0.2 && world.isMotionValid(rm.configuration(v), q))
        ++want;
    EXPECT_EQ(rm.arcs(t).size(), want);
    EXPECT_EQ(rm.edgeCount(), m + want);
    rm.removeTemporary();
    EXPECT_FALSE(rm.temporaryVertex().has_value());
    EXPECT_EQ(rm.vertexCount(), n);
    EXPECT_EQ(rm.edgeCount(), m);
    for (VertexId v = 0; v < n; ++v) EXPECT_EQ(rm.arcs(v).size(), degree[v]);
  }
  EXPECT_TRUE(rm.addVertex(point(0.9, 0.9)).has_value());
}

TEST(Roadmap, TemporaryVertexAlsoJoinsTheGivenVerticesBeyondTheNeighbourCap) {
  const PlaneWorld world({{0.5, 0.8, 0.05}});
  for (const EdgeValidity validity : {EdgeValidity::kEager, EdgeValidity::kLazy}) {
    Roadmap rm(world, {.connection_radius = 0.3, .max_neighbors = 2, .validity = validity});
    // A row of vertices 0.05 apart: a point near vertex 0 has vertices 0 and 1 as its two
    // nearest; vertex 4 is within eps but beyond the cap; vertex 9 is farther than eps.
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(rm.addVertex(point(0.2 + 0.05 * i, 0.5)));
    const std::size_t m = rm.edgeCount();
    const Vec q = point(0.21, 0.5);
    const auto neighbours = [&](VertexId t) {
      std::set<VertexId> out;
      for (const RoadmapArc& arc : rm.arcs(t))
        if (rm.edgeValid(arc.edge)) out.insert(arc.to);
      return out;
    };
    VertexId t = rm.joinTemporary(q);
    EXPECT_EQ(neighbours(t), (std::set<VertexId>{0, 1}));
    rm.removeTemporary();
    // Repeats and already joined vertices give one edge each; a far one is joined all the same.
    const std::vector<VertexId> also = {4, 1, 4, 9};
    t = rm.joinTemporary(q, also);
    EXPECT_EQ(neighbours(t), (std::set<VertexId>{0, 1, 4, 9}));
    EXPECT_EQ(rm.arcs(t).size(), 4u);
    EXPECT_EQ(rm.arcs(4).back().to, t);
    rm.removeTemporary();
    EXPECT_EQ(rm.edgeCount(), m);
    for (VertexId v = 0; v < rm.vertexCount(); ++v)
      for (const RoadmapArc& arc : rm.arcs(v)) EXPECT_LT(arc.to, rm.vertexCount());
    const std::vector<VertexId> unknown = {10};
    EXPECT_THROW(rm.joinTemporary(q, unknown), InputError);
    EXPECT_FALSE(rm.temporaryVertex().has_value());
  }
}

TEST(Roadmap, AJoinedVertexBehindAnObstacleGetsNoValidEdge) {
  const PlaneWorld world({{0.5, 0.5, 0.05}});
  Roadmap rm(world, {.connection_radius = 0.5, .max_neighbors = 1});
  ASSERT_TRUE(rm.addVertex(point(0.3, 0.5)));
  ASSERT_TRUE(rm.addVertex(point(0.7, 0.5)));
  const std::vector<VertexId> also = {1};
  const VertexId t = rm.joinTemporary(point(0.31, 0.5), also);
  EXPECT_EQ(rm.arcs(t).size(), 1u) << "eager: the motion through the disc is no edge";
  EXPECT_EQ(rm.arcs(t).front().to, 0u);
  rm.removeTemporary();
}

TEST(Roadmap, TheEndsOfTheRobotsCheckedMotionJoinItValidWithoutACheck) {
  // The robot at (0.5, 0.5) stands inside a disc: every motion from it fails the check, except
  // those to the ends of the motion it is on, which the planner says were checked already.
  const PlaneWorld world({{0.5, 0.5, 0.01}});
  for (const EdgeValidity validity : {EdgeValidity::kEager, EdgeValidity::kLazy}) {
    Roadmap rm(world, {.connection_radius = 0.5, .validity = validity});
    for (const double x : {0.3, 0.7, 0.5})
      ASSERT_TRUE(rm.addVertex(point(x, x == 0.5 ? 0.3 : 0.5)));
    const Vec q = point(0.5, 0.5);
    ASSERT_FALSE(world.isStateValid(q));
    const std::size_t checks = rm.motionChecks();
    const std::vector<VertexId> checked = {0, 1};
    const VertexId t = rm.joinTemporary(q, {}, checked);
    std::set<VertexId> valid;
    for (const RoadmapArc& arc : rm.arcs(t))
      if (rm.edgeValid(arc.edge)) valid.insert(arc.to);
    EXPECT_EQ(valid, (std::set<VertexId>{0, 1}));
    EXPECT_EQ(rm.arcs(t).size(), validity == EdgeValidity::kLazy ? 3u : 2u);
    EXPECT_EQ(rm.motionChecks() - checks, 1u) << "only the motion to vertex 2 is checked";
    rm.removeTemporary();
    const std::vector<VertexId> unknown = {3};
    EXPECT_THROW(rm.joinTemporary(q, {}, unknown), InputError);
  }
}

TEST(Roadmap, AsksOnlyTheEnvironmentAndNothingWhenValidityChecksAreOff) {
  const PlaneWorld world({{0.5, 0.5, 0.2}});
  testing::CountingEnvironment counting(world);
  Rng rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec> samples;
  for (int i = 0; i < 200; ++i) samples.push_back(point(u(rng), u(rng)));

  Roadmap checked(counting, {.connection_radius = 0.2});
  for (const Vec& q : samples) checked.addVertex(q);
  EXPECT_EQ(counting.state_checks.load(), 200);
  EXPECT_EQ(counting.motion_checks.load(), static_cast<long>(checked.motionChecks()));
  EXPECT_GT(counting.motion_checks.load(), 0);

  counting.state_checks = 0;
  counting.motion_checks = 0;
  Roadmap unchecked(counting, {.connection_radius = 0.2, .check_validity = false});
  for (const Vec& q : samples) EXPECT_TRUE(unchecked.addVertex(q).has_value());
  unchecked.joinTemporary(point(0.5, 0.5));
  EXPECT_EQ(counting.state_checks.load(), 0);
  EXPECT_EQ(counting.motion_checks.load(), 0);
  EXPECT_GT(unchecked.edgeCount(), checked.edgeCount()) << "edges through the disc are kept";
}

TEST(Roadmap, RejectsBadSettingsAndDimensions) {
  const PlaneWorld world;
  EXPECT_THROW(Roadmap(world, {.connection_radius = 0.0}), InputError);
  Roadmap rm(world);
  EXPECT_THROW(rm.addVertex(Vec::Zero(3)), InputError);
}

}  // namespace
}  // namespace strm::core
