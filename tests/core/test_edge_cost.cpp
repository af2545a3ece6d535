// Edge costs (core/edge_cost.hpp, core/roadmap_costs.hpp): quadrature, hand-computed spatial and
// temporal costs, moments fast path vs the direct evaluator, and the epoch-stamped lazy cache.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "core/edge_cost.hpp"
#include "core/roadmap_costs.hpp"
#include "environments/plane/plane.hpp"
#include "tests/support/search_fixtures.hpp"

namespace strm::core {
namespace {

Vec vec(std::initializer_list<double> v) {
  Vec out(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(GaussLegendre, WeightsSumToOneAndPolynomialsUpToDegree2nMinus1AreExact) {
  for (int n = 1; n <= 12; ++n) {
    const QuadratureRule rule = QuadratureRule::gaussLegendre(n);
    double sum = 0.0;
    for (double w : rule.weights) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-14) << n;
    for (int degree = 0; degree <= 2 * n - 1; ++degree) {
      double integral = 0.0;
      for (int k = 0; k < n; ++k) integral += rule.weights[k] * std::pow(rule.nodes[k], degree);
      EXPECT_NEAR(integral, 1.0 / (degree + 1), 1e-13) << "n " << n << " degree " << degree;
    }
  }
  EXPECT_THROW(QuadratureRule::gaussLegendre(0), std::invalid_argument);
}

/// S = 2, features [q; q - a0], Sigma_0 = I, Sigma_1 = 4 I, mu_0 = 0, mu_1 = [1, 0, 0.5, 0],
/// stay 0.5 (so -log a_ss = -log a_{s,s+1} = log 2), w_s = 2, a0 = (0.5, 0).
TaskModel handModel() {
  FeatureSpec f{.config_dim = 2, .point_dim = 2, .use_config = true, .landmarks = {0}};
  return TaskModel(f, {Vec::Zero(4), vec({1, 0, 0.5, 0})},
                   {Mat::Identity(4, 4), 4.0 * Mat::Identity(4, 4)}, {0.5, 0.5}, {2.0, 2.0});
}

TEST(EdgeCost, SpatialAndTemporalCostsMatchHandComputedValues) {
  const environments::plane::PlaneWorld world;
  const TaskModel model = handModel();
  CostedRoadmap g(world, model, {.connection_radius = 1.5, .quadrature_points = 2});
  const VertexId a = *g.addVertex(vec({0, 0}));
  const VertexId b = *g.addVertex(vec({1, 0}));
  ASSERT_EQ(g.roadmap().edgeCount(), 1u);
  Landmarks lm(2, 1);
  lm << 0.5, 0.0;
  g.setLandmarks(lm);
  CostCounter c;
  const double ln2 = std::log(2.0), ln4 = std::log(4.0);
  // Along q(t) = (t, 0): phi = [t, 0, t - 0.5, 0].
  // s = 0: c_0 = 0.5 (t^2 + (t - 0.5)^2), integral 5/24; cost 2 * 1 * 5/24 + log 2.
  EXPECT_NEAR(g.spatialCost(0, 0, c), 5.0 / 12.0 + ln2, 1e-14);
  // s = 1: k_min = 0, 0.5 log det (4 I) = 2 log 4; c_1 = (t - 1)^2 / 4 + 2 log 4, integral
  // 1/12 + 2 log 4; cost 2 (1/12 + 2 log 4) + log 2.
  EXPECT_NEAR(g.spatialCost(0, 1, c), 2.0 * (1.0 / 12.0 + 2.0 * ln4) + ln2, 1e-13);
  // Temporal at (0,0): phi - mu_1 = [-1, 0, -1, 0], c_1 = 0.5 * 2 / 4 + 2 log 4.
  EXPECT_NEAR(g.temporalCost(a, 0, c), 0.25 + 2.0 * ln4 + ln2, 1e-13);
  // Temporal at (1,0): phi = mu_1, c_1 = 2 log 4.
  EXPECT_NEAR(g.temporalCost(b, 0, c), 2.0 * ln4 + ln2, 1e-13);
  EXPECT_NEAR(g.vertexCost(a, 0, c), 0.125, 1e-14);
  // The reference evaluator agrees.
  const QuadratureRule rule = QuadratureRule::gaussLegendre(2);
  EXPECT_NEAR(referenceSpatialCost(model, world, vec({0, 0}), vec({1, 0}), lm, 0, rule),
              5.0 / 12.0 + ln2, 1e-14);
  EXPECT_NEAR(referenceTemporalCost(model, world, vec({0, 0}), lm, 0), 0.25 + 2.0 * ln4 + ln2,
              1e-13);
}

/// A random S-state model over [q; p(q) - a0; p(q) - a1] (n = 6, lifted m = 4) for a 2-D arm.
TaskModel randomArmModel(Rng& rng, int S) {
  FeatureSpec f{.config_dim = 2, .point_dim = 2, .use_config = true, .landmarks = {0, 1}};
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Vec> means;
  std::vector<Mat> covs;
  for (int s = 0; s < S; ++s) {
    Vec mu(6);
    for (int i = 0; i < 6; ++i) mu[i] = n01(rng);
    Mat L = Mat::Random(6, 6) * 0.3 + Mat::Identity(6, 6) * 0.5;
    means.push_back(mu);
    covs.push_back(L * L.transpose() + 0.01 * Mat::Identity(6, 6));
  }
  return TaskModel(f, means, covs, std::vector<double>(S, 0.8), std::vector<double>(S, 1.5));
}

TEST(EdgeCost, MomentsFastPathAgreesWithDirectQuadratureForANonlinearTaskPoint) {
  const testing::TwoLinkArm arm;
  for (long seed = 0; seed < 4; ++seed) {
    Rng rng(seed);
    const int S = 6;
    const TaskModel model = randomArmModel(rng, S);
    std::normal_distribution<double> n01(0.0, 1.0);
    CostedRoadmap g(arm, model, {.connection_radius = 0.8, .quadrature_points = 5});
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 150; ++i) g.addVertex(vec({u(rng), u(rng)}));
    ASSERT_GT(g.roadmap().edgeCount(), 100u);
    Landmarks lm(2, 2);
    lm << n01(rng), n01(rng), n01(rng), n01(rng);
    g.setLandmarks(lm);
    double worst = 0.0;
    for (EdgeId e = 0; e < g.roadmap().edgeCount(); ++e) {
      for (int s = 0; s < S; ++s) {
        const double fast = g.computeLineIntegral(e, s), direct = g.directLineIntegral(e, s);
        worst = std::max(worst, std::abs(fast - direct) / std::max(1e-300, std::abs(direct)));
        ASSERT_TRUE(testing::relClose(fast, direct, 1e-9)) << "edge " << e << " s " << s;
      }
    }
    for (VertexId v = 0; v < g.roadmap().vertexCount(); ++v)
      for (int s = 0; s < S; ++s)
        ASSERT_TRUE(testing::relClose(
            g.computeVertexCost(v, s),
            referenceStateCost(model, arm, g.roadmap().configuration(v), lm, s), 1e-9));
    std::printf("seed %ld: worst relative moments-vs-direct difference %.2e\n", seed, worst);
  }
}

TEST(EdgeCost, CostsAreLazyCachedAndCountedOncePerEpoch) {
  auto inst = testing::makePlaneInstance(1, 100, 5, 0.15, 0);
  CostedRoadmap& g = *inst.graph;
  CostCounter c;
  EXPECT_EQ(g.validCachedCosts(), 0u) << "nothing is evaluated before it is asked for";
  const double first = g.spatialCost(0, 2, c);
  EXPECT_EQ(c.evaluations, 1u);
  EXPECT_EQ(g.spatialCost(0, 2, c), first);
  EXPECT_EQ(c.evaluations, 1u) << "a second request is a cache hit";
  g.temporalCost(3, 1, c);
  EXPECT_EQ(c.evaluations, 2u);
  EXPECT_EQ(g.validCachedCosts(), 2u);
}

TEST(EdgeCost, ReservingKeepsEveryCachedCostAndTheStructure) {
  // Two copies of one roadmap; one reserves room mid-way, after costs were cached, and again
  // below its size (a no-op). Structure, cached entries and values must not change.
  auto a = testing::makePlaneInstance(3, 150, 5, 0.15, 0);
  auto b = testing::makePlaneInstance(3, 150, 5, 0.15, 0);
  CostedRoadmap& ga = *a.graph;
  CostedRoadmap& gb = *b.graph;
  CostCounter c;
  for (EdgeId e = 0; e < ga.roadmap().edgeCount(); e += 3) ga.spatialCost(e, 1, c);
  for (VertexId v = 0; v < ga.roadmap().vertexCount(); v += 2) ga.temporalCost(v, 2, c);
  const std::size_t cached = ga.validCachedCosts();
  ga.reserve(4 * ga.roadmap().vertexCount(), 4 * ga.roadmap().edgeCount());
  EXPECT_EQ(ga.validCachedCosts(), cached);
  ga.reserve(1, 1);
  EXPECT_EQ(ga.validCachedCosts(), cached);
  Rng rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Vec q = vec({u(rng), u(rng)});
    EXPECT_EQ(ga.addVertex(q).has_value(), gb.addVertex(q).has_value());
  }
  ASSERT_EQ(ga.roadmap().vertexCount(), gb.roadmap().vertexCount());
  ASSERT_EQ(ga.roadmap().edgeCount(), gb.roadmap().edgeCount());
  CostCounter ca, cb;
  for (EdgeId e = 0; e < ga.roadmap().edgeCount(); ++e)
    for (int s = 0; s < ga.states(); ++s)
      ASSERT_EQ(ga.spatialCost(e, s, ca), gb.spatialCost(e, s, cb))
          << "edge " << e << " step " << s;
  for (VertexId v = 0; v < ga.roadmap().vertexCount(); ++v)
    for (int s = 0; s + 1 < ga.states(); ++s)
      ASSERT_EQ(ga.temporalCost(v, s, ca), gb.temporalCost(v, s, cb));
  // The entries cached before the reserve were hits: a evaluated that many fewer.
  EXPECT_EQ(ca.evaluations + cached, cb.evaluations);
}

TEST(EdgeCost, MovingAUsedLandmarkInvalidatesEveryCachedCostAndAnUnusedOneNone) {
  auto inst = testing::makePlaneInstance(2, 200, 6, 0.12, 0);
  CostedRoadmap& g = *inst.graph;
  const Landmarks before = g.landmarks();
  CostCounter c;
  for (EdgeId e = 0; e < g.roadmap().edgeCount(); ++e)
    for (int s = 0; s < g.states(); ++s) g.spatialCost(e, s, c);
  for (VertexId v = 0; v < g.roadmap().vertexCount(); ++v)
    for (int s = 0; s < g.states(); ++s) g.vertexCost(v, s, c);
  const std::size_t all = g.validCachedCosts();
  EXPECT_EQ(all, (g.roadmap().edgeCount() + g.roadmap().vertexCount()) * g.states());

  // The synthetic model uses landmark 0 only: moving landmark 1 changes no cost.
  Landmarks unused = before;
  unused(0, 1) += 0.3;
  EXPECT_FALSE(g.setLandmarks(unused));
  EXPECT_EQ(g.validCachedCosts(), all);

  Landmarks moved = before;
  moved(1, 0) += 0.1;
  const std::uint32_t epoch = g.epoch();
  EXPECT_TRUE(g.setLandmarks(moved));
  EXPECT_NE(g.epoch(), epoch);
  EXPECT_EQ(g.validCachedCosts(), 0u);
  CostCounter c2;
  for (EdgeId e = 0; e < g.roadmap().edgeCount(); e += 7) {
    const double v = g.lineIntegral(e, 3, c2);
    EXPECT_TRUE(testing::relClose(v, g.directLineIntegral(e, 3))) << "recomputed for new landmarks";
  }
  EXPECT_GT(c2.evaluations, 0u);
}

TEST(EdgeCost, TemporaryVertexSlotsAreFreshAfterEveryJoin) {
  auto inst = testing::makePlaneInstance(3, 150, 4, 0.15, 0);
  CostedRoadmap& g = *inst.graph;
  Rng rng(5);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  for (int cycle = 0; cycle < 6; ++cycle) {
    const VertexId t = g.joinTemporary(vec({u(rng), u(rng)}));
    CostCounter c;
    for (const RoadmapArc& arc : g.roadmap().arcs(t)) {
      const double cached = g.lineIntegral(arc.edge, 1, c);
      EXPECT_TRUE(testing::relClose(cached, g.directLineIntegral(arc.edge, 1)));
    }
    EXPECT_TRUE(testing::relClose(
        g.vertexCost(t, 2, c), referenceStateCost(g.model(), g.roadmap().environment(),
                                                  g.roadmap().configuration(t), g.landmarks(), 2)));
    g.removeTemporary();
  }
}

/// evaluateAll against the lazy path: every edge's and vertex's cost at every step, the robot's
/// temporary vertex and a learned keep-out included, on one thread and on two, for one reading
/// and for a forecast (landmarks per step, widened Gaussians: a landmark that keeps moving).
TEST(EdgeCost, ABatchFillGivesTheLazyValuesBitForBitAndLeavesNothingToEvaluate) {
  const testing::TwoLinkArm arm;
  // Step counts that use every chunk width of the kernel (32, 24, 16, 8, 4 and single steps).
  for (const auto& [S, two_threads, forecast] :
       {std::tuple{50, false, false}, std::tuple{7, true, false}, std::tuple{24, true, false},
        std::tuple{61, false, false}, std::tuple{45, true, false}, std::tuple{24, true, true},
        std::tuple{45, false, true}}) {
    Rng rng(11);
    TaskModel model = randomArmModel(rng, S);
    model.setLandmarkClearance({0.6, 0.0});
    CostedRoadmap g(arm, model, {.connection_radius = 0.8, .quadrature_points = 5});
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int i = 0; i < 400; ++i) g.addVertex(vec({u(rng), u(rng)}));
    ASSERT_GT(g.roadmap().edgeCount(), 16 * 32 * 2u) << "large enough to split over two threads";
    Landmarks lm(2, 2);
    lm << 0.3, -1.0, 0.9, 1.2;
    Forecast f(lm);
    if (forecast) {
      f.variance = Mat::Zero(S, 2);
      for (int s = 0; s < S; ++s) {
        Landmarks at = lm;
        at(0, 1) += 0.01 * s;
        f.steps.push_back(at);
        f.variance(s, 1) = 1e-3 * s;
      }
    }
    g.setLandmarks(f);
    CostCounter lazy;
    g.spatialCost(0, 1, lazy);  // one entry cached lazily beforehand: the batch rewrites it
    const VertexId t = g.joinTemporary(vec({0.4, 1.0}));
    detail::Worker worker;
    g.evaluateAll(two_threads ? &worker : nullptr);
    EXPECT_EQ(g.validCachedCosts(), g.costEntries());
    CostCounter c;
    int infinite = 0;
    for (EdgeId e = 0; e < g.roadmap().edgeCount(); ++e)
      for (int s = 0; s < S; ++s) {
        const double batch = g.lineIntegral(e, s, c);
        if (!g.roadmap().edgeValid(e)) continue;  // +inf before the cache is asked
        ASSERT_EQ(batch, g.computeLineIntegral(e, s)) << "edge " << e << " s " << s;
        infinite += std::isinf(batch);
      }
    for (VertexId v = 0; v <= t; ++v)
      for (int s = 0; s < S; ++s) {
        const double batch = g.vertexCost(v, s, c);
        ASSERT_EQ(batch, g.computeVertexCost(v, s)) << "vertex " << v << " s " << s;
        infinite += std::isinf(batch);
      }
    EXPECT_EQ(c.evaluations, 0u) << "after a batch fill every request is a hit";
    EXPECT_GT(infinite, 0) << "the keep-out was exercised";
    // The robot's ids are reset when it leaves; new ids (the first of them in the batch's last,
    // part-written cache line) are computed on request, and the batch's entries stay hits.
    g.removeTemporary();
    EXPECT_EQ(g.validCachedCosts(), g.costEntries());
    const std::size_t edges_before = g.roadmap().edgeCount();
    while (g.roadmap().edgeCount() < edges_before + 20) g.addVertex(vec({u(rng), u(rng)}));
    CostCounter fresh;
    for (EdgeId e = 0; e < g.roadmap().edgeCount(); ++e)
      for (int s = 0; s < S; ++s)
        ASSERT_EQ(g.lineIntegral(e, s, fresh), g.computeLineIntegral(e, s)) << "edge " << e;
    EXPECT_EQ(fresh.evaluations, (g.roadmap().edgeCount() - edges_before) * std::size_t(S))
        << "exactly the new edges' entries were computed";
  }
}

TEST(EdgeCost, RejectsAModelWhoseDimensionsDoNotMatchTheEnvironment) {
  const testing::TwoLinkArm arm;
  FeatureSpec f{.config_dim = 3, .point_dim = 2, .use_config = true, .landmarks = {}};
  const TaskModel model(f, {Vec::Zero(3), Vec::Zero(3)}, {Mat::Identity(3, 3), Mat::Identity(3, 3)},
                        {0.5, 0.5}, {1.0, 1.0});
  EXPECT_THROW(CostedRoadmap(arm, model), InputError);
}

}  // namespace
}  // namespace strm::core
