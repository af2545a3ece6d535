// Search policies x product views (variants/search, variants/view) against an independent BGL
// Dijkstra on the materialised product graph, on many seeded random roadmaps and task models.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>
#include <string_view>

#include "tests/support/search_fixtures.hpp"
#include "variants/policies.hpp"
#include "variants/registry.hpp"
#include "variants/view/cartesian.hpp"
#include "variants/view/spatial_only.hpp"
#include "variants/view/tensor.hpp"

namespace strm::variants {
namespace {

using core::SearchQuery;
using core::SearchResult;

struct Case {
  long seed;
  int n, states;
  double eps;
  int obstacles;
};

void checkAgainstBgl(const core::CostedRoadmap& g, const SearchQuery& q, const std::string& view,
                     core::SearchWorkspace& ws, const std::string& what, int* found_count) {
  core::CostCounter counter;
  const core::MaterialisedGraph m = materialiseView(view, g, q, counter);
  const double want = testing::bglShortest(m);
  for (const std::string& policy : searchPolicyNames()) {
    const SearchResult r = runSearch(policy, view, g, q, ws);
    const std::string where = what + " " + policy + "/" + view;
    ASSERT_EQ(r.found, std::isfinite(want)) << where;
    if (!r.found) {
      EXPECT_TRUE(r.path.empty()) << where;
      EXPECT_TRUE(std::isinf(r.cost)) << where;
      continue;
    }
    ++*found_count;
    EXPECT_TRUE(testing::relClose(r.cost, want)) << where << ": " << r.cost << " vs BGL " << want;
    const double along = testing::pathCost(m, r.path, g.states());
    ASSERT_FALSE(std::isnan(along)) << where << ": the returned path is not a start-to-goal path";
    EXPECT_TRUE(testing::relClose(along, r.cost)) << where << ": path costs " << along;
    EXPECT_TRUE(r.settled > 0 || r.cost == 0.0) << where;  // cost 0: the start is a goal
  }
}

TEST(Search, EveryPolicyOnEveryViewReturnsTheExactOptimumOfBgl) {
  const std::vector<Case> cases = {
      {1, 60, 4, 0.25, 0},  {2, 120, 6, 0.18, 6}, {3, 200, 8, 0.14, 10}, {4, 80, 12, 0.2, 4},
      {5, 250, 5, 0.1, 12}, {6, 40, 3, 0.3, 2},   {7, 150, 10, 0.16, 8}, {8, 300, 7, 0.09, 15},
  };
  int found = 0, queries = 0;
  for (const Case& c : cases) {
    for (long rep = 0; rep < 3; ++rep) {
      auto inst = testing::makePlaneInstance(c.seed * 100 + rep, c.n, c.states, c.eps, c.obstacles);
      const core::CostedRoadmap& g = *inst.graph;
      const auto n = static_cast<core::VertexId>(g.roadmap().vertexCount());
      core::Rng rng(static_cast<std::uint64_t>(c.seed * 7 + rep));
      std::uniform_int_distribution<core::VertexId> pick(0, n - 1);
      std::uniform_int_distribution<int> step(0, c.states - 1);
      core::SearchWorkspace ws;  // reused: also checks that stale labels never leak
      for (int k = 0; k < 4; ++k) {
        SearchQuery q;
        q.start = pick(rng);
        q.start_step = k % 2 == 0 ? 0 : step(rng);
        if (k >= 2) q.goal = pick(rng);
        for (const std::string& view : productViewNames()) {
          checkAgainstBgl(g, q, view, ws,
                          "seed " + std::to_string(c.seed) + "/" + std::to_string(rep) + " query " +
                              std::to_string(k),
                          &found);
          ++queries;
        }
      }
    }
  }
  std::printf("%d view queries x %zu policies, %d results with a path\n", queries,
              searchPolicyNames().size(), found);
  EXPECT_GT(found, queries);  // most queries have a path ...
}

// The arc loop reads costs one way while its scans find them cached and another while they
// compute them (core/detail/search_step.hpp, Frontier::warm). Each policy searches with no cost
// cached, then again with its own costs cached, then after the landmarks move (every cost stale,
// the frontier still warm from the search before); every answer against BGL on the graph of the
// costs of that moment (materialised after the searches, so that they find no cost BGL's
// enumeration computed).
TEST(Search, ColdWarmAndStaleCostsAllGiveTheExactOptimumOfBgl) {
  int compared = 0;
  for (long seed = 1; seed <= 6; ++seed) {
    auto inst = testing::makePlaneInstance(9000 + seed, 150, 6, 0.16, 8);
    core::CostedRoadmap& g = *inst.graph;
    const auto n = static_cast<core::VertexId>(g.roadmap().vertexCount());
    core::Rng rng(static_cast<std::uint64_t>(seed));
    std::uniform_int_distribution<core::VertexId> pick(0, n - 1);
    SearchQuery q;
    q.start = pick(rng);
    if (seed % 2 == 0) q.goal = pick(rng);
    const core::Landmarks base = g.landmarks();
    double shift = 0.0;
    const auto move = [&] {  // every landmark, a little further each time: a new epoch
      shift += 0.01;
      core::Landmarks a = base;
      a.array() += shift;
      ASSERT_TRUE(g.setLandmarks(a));
    };
    for (const std::string& policy : searchPolicyNames()) {
      if (policy == "incremental") continue;  // keeps labels between searches: its own tests
      core::SearchWorkspace ws;
      std::vector<SearchResult> runs;
      std::vector<double> want;
      move();  // nothing cached
      runs.push_back(runSearch(policy, "cartesian", g, q, ws));
      runs.push_back(runSearch(policy, "cartesian", g, q, ws));  // its own costs cached
      EXPECT_GT(runs[0].cost_evaluations, 0u) << policy;
      // (The parallel search's sides interleave differently from run to run, so its second run
      // may reach a few arcs the first did not.)
      if (policy != "bidijkstra-par") {
        EXPECT_EQ(runs[1].cost_evaluations, 0u) << policy;
      }
      core::CostCounter counter;
      want.push_back(testing::bglShortest(materialiseView("cartesian", g, q, counter)));
      want.push_back(want.back());
      move();  // every cost stale, the frontier warm from the search before
      runs.push_back(runSearch(policy, "cartesian", g, q, ws));
      EXPECT_GT(runs[2].cost_evaluations, 0u) << policy;
      want.push_back(testing::bglShortest(materialiseView("cartesian", g, q, counter)));
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string where =
            policy + " seed " + std::to_string(seed) + " run " + std::to_string(i);
        ASSERT_EQ(runs[i].found, std::isfinite(want[i])) << where;
        if (!runs[i].found) continue;
        EXPECT_TRUE(testing::relClose(runs[i].cost, want[i]))
            << where << ": " << runs[i].cost << " vs BGL " << want[i];
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 40);
}

/// A sparse random digraph as a product view of one step, its arcs as costs, `width` its stated
/// least arc cost: long arcs (up to 20000 widths) make the searches' frontiers wait beyond their
/// bucket window and come back into it (core/detail/search_state.hpp, FrontierQueue).
struct SparseView {
  static constexpr std::string_view kName = "sparse";
  static constexpr bool kStepMonotone = false;
  std::vector<std::vector<std::pair<core::ProductVertex, double>>> out, in;
  std::vector<bool> goal;
  double width = 0.0;
  int states() const { return 1; }
  std::size_t productSize() const { return out.size(); }
  core::ProductVertex startVertex(const SearchQuery& q, core::CostCounter&) const {
    return q.start;
  }
  bool isGoal(core::ProductVertex u, const SearchQuery&, core::CostCounter&) const {
    return goal[u];
  }
  double stepLowerBound(int) const { return 0.0; }
  double arcCostLowerBound() const { return width; }
  template <class F>
  void forEachGoal(const SearchQuery&, core::CostCounter&, F&& f) const {
    for (core::ProductVertex g = 0; g < goal.size(); ++g)
      if (goal[g]) f(g);
  }
  template <class F>
  void forEachOut(core::ProductVertex u, core::CostCounter&, F&& f) const {
    for (auto [w, c] : out[u]) f(w, 0, [c = c] { return c; });
  }
  template <class F>
  void forEachIn(core::ProductVertex u, core::CostCounter&, F&& f) const {
    for (auto [w, c] : in[u]) f(w, 0, [c = c] { return c; });
  }
};
static_assert(core::ProductView<SparseView>);

TEST(Search, FrontiersInBucketsGiveTheOptimumOfKeyOrderOnGraphsWithVeryLongArcs) {
  core::SearchWorkspace ws;
  int graphs_with_a_path = 0;
  for (std::uint32_t seed = 0; seed < 3000; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    SparseView view;
    const int n = 20 + static_cast<int>(rng() % 60);
    view.out.resize(n);
    view.in.resize(n);
    view.goal.assign(n, false);
    const double spread = seed % 2 == 0 ? 8000.0 : 20000.0;  // widths; the window holds 4096
    for (int i = 0, m = n * (1 + static_cast<int>(rng() % 3)); i < m; ++i) {
      const auto a = static_cast<core::ProductVertex>(rng() % n);
      const auto b = static_cast<core::ProductVertex>(rng() % n);
      if (a == b) continue;
      const double c = 1.0 + (unit(rng) < 0.3 ? 50.0 : spread) * unit(rng);
      view.out[a].push_back({b, c});
      view.in[b].push_back({a, c});
    }
    for (int g = 0, goals = 1 + static_cast<int>(rng() % 4); g < goals; ++g)
      view.goal[1 + rng() % (n - 1)] = true;
    const SearchQuery q{.start = 0};
    view.width = 0.0;  // key order: the reference
    const double want = engine::runUnidirectional(view, q, ws).cost;
    view.width = 1.0;
    const double got[] = {engine::runUnidirectional(view, q, ws).cost,
                          engine::runBidirectional(view, q, ws, engine::ZeroPotential{}).cost,
                          engine::runBidirectionalParallel(view, q, ws).cost};
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(std::isinf(want) ? std::isinf(got[k]) : testing::relClose(got[k], want))
          << "seed " << seed << " driver " << k << ": " << got[k] << " against " << want;
    graphs_with_a_path += std::isfinite(want) ? 1 : 0;
  }
  EXPECT_GT(graphs_with_a_path, 1500);
}

TEST(Search, NoPathIsReportedExactlyWhenTheGoalIsUnreachable) {
  // Two halves separated by a wall of discs: goals on the far side are unreachable.
  std::vector<environments::plane::Disc> wall;
  for (int i = 0; i <= 20; ++i) wall.push_back({0.5, i / 20.0, 0.04});
  const environments::plane::PlaneWorld world(wall);
  core::Rng rng(11);
  const core::TaskModel model = environments::plane::syntheticTaskModel(5, rng);
  core::CostedRoadmap g(world, model, {.connection_radius = 0.12});
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    core::Vec q(2);
    q << u(rng), u(rng);
    g.addVertex(q);
  }
  core::Landmarks a(2, 1);
  a << 0.5, 0.5;
  g.setLandmarks(a);
  core::SearchWorkspace ws;
  int unreachable = 0, reachable = 0, found = 0;
  for (core::VertexId goal = 0; goal < 40; ++goal) {
    SearchQuery q{.start = 0, .start_step = 0, .goal = goal};
    const bool same_side =
        (g.roadmap().configuration(0)[0] < 0.5) == (g.roadmap().configuration(goal)[0] < 0.5);
    for (const std::string& view : productViewNames()) {
      checkAgainstBgl(g, q, view, ws, "goal " + std::to_string(goal), &found);
      for (const std::string& policy : searchPolicyNames()) {
        const SearchResult r = runSearch(policy, view, g, q, ws);
        if (!same_side) {
          EXPECT_FALSE(r.found) << policy << "/" << view << " crossed the wall";
        }
        (r.found ? reachable : unreachable)++;
      }
    }
  }
  EXPECT_GT(unreachable, 0);
  EXPECT_GT(reachable, 0);
}

TEST(Search, OnALazyRoadmapEveryPolicyIsExactAndChecksOnlyTheMotionsThatWouldLowerALabel) {
  // Under lazy validity a motion is checked when a search first needs it. The searches compare an
  // arc's unchecked cost first (core::ArcCost), so they check only the arcs that would lower a
  // label, not every arc they consider. Each search runs on a fresh roadmap (nothing checked yet);
  // BGL then gets the materialised graph, which checks every reachable motion.
  std::uint64_t checks = 0, edges = 0;
  int found = 0;
  for (long seed = 1; seed <= 4; ++seed)
    for (const std::string& view : productViewNames())
      for (const std::string& policy : searchPolicyNames())
        for (const bool given_goal : {false, true}) {
          auto inst = testing::makePlaneInstance(300 + seed, 250, 6, 0.16, 10, 3,
                                                 core::EdgeValidity::kLazy);
          const core::CostedRoadmap& g = *inst.graph;
          SearchQuery q{.start = 0, .start_step = 0};
          if (given_goal) q.goal = static_cast<core::VertexId>(g.roadmap().vertexCount() - 1);
          core::SearchWorkspace ws;
          const std::uint64_t before = g.roadmap().motionChecks();
          const SearchResult r = runSearch(policy, view, g, q, ws);
          checks += g.roadmap().motionChecks() - before;
          edges += g.roadmap().edgeCount();
          core::CostCounter counter;
          const double want = testing::bglShortest(materialiseView(view, g, q, counter));
          const std::string where =
              policy + "/" + view + " seed " + std::to_string(seed) + (given_goal ? " goal" : "");
          ASSERT_EQ(r.found, std::isfinite(want)) << where;
          if (!r.found) continue;
          ++found;
          EXPECT_TRUE(testing::relClose(r.cost, want)) << where << ": " << r.cost << " vs " << want;
        }
  std::printf("%d paths; %llu motions checked by the searches, of %llu edges\n", found,
              static_cast<unsigned long long>(checks), static_cast<unsigned long long>(edges));
  EXPECT_GT(found, 100);
  // Checking only the arcs that would lower a label stays well under a third of the edges here;
  // checking every arc a search considers would check more than half of them.
  EXPECT_LT(checks, edges / 3);
}

TEST(Search, ReverseArcsAreExactlyTheForwardArcsReversed) {
  auto inst = testing::makePlaneInstance(21, 120, 6, 0.15, 5);
  const core::CostedRoadmap& g = *inst.graph;
  auto check = [&](const auto& view) {
    core::CostCounter c;
    std::map<std::pair<core::ProductVertex, core::ProductVertex>, double> out, in;
    const auto N = static_cast<core::ProductVertex>(g.roadmap().vertexCount());
    const auto S = static_cast<core::ProductVertex>(g.states());
    for (core::ProductVertex v = 0; v < N; ++v) {
      // spatial-only views only use each vertex's assigned step
      core::ProductVertex lo = 0, hi = S;
      if constexpr (!std::decay_t<decltype(view)>::kStepMonotone) {
        lo = view.startVertex(SearchQuery{.start = v}, c) % S;
        hi = lo + 1;
      }
      for (core::ProductVertex s = lo; s < hi; ++s) {
        const core::ProductVertex u = v * S + s;
        view.forEachOut(u, c, [&](core::ProductVertex w, int step, auto&& cost) {
          EXPECT_EQ(static_cast<core::ProductVertex>(step), w % S);
          out[{u, w}] = cost();
        });
        view.forEachIn(u, c, [&](core::ProductVertex w, int step, auto&& cost) {
          EXPECT_EQ(static_cast<core::ProductVertex>(step), w % S);
          in[{w, u}] = cost();
        });
      }
    }
    EXPECT_EQ(out, in) << std::decay_t<decltype(view)>::kName;
    for (const auto& [arc, cost] : out) EXPECT_GE(cost, 0.0);
  };
  check(CartesianView(g));
  check(TensorView(g));
  check(SpatialOnlyView(g));
}

TEST(ProductViews, ArcsCostWhatTheViewHeadersDocument) {
  // Two vertices (0,0) and (1,0), S = 3, unit covariances, stay 0.5.
  const environments::plane::PlaneWorld world;
  core::FeatureSpec f{.config_dim = 2, .point_dim = 2, .use_config = true, .landmarks = {0}};
  core::Vec m0 = core::Vec::Zero(4), m1(4), m2(4);
  m1 << 1, 0, 0.5, 0;
  m2 << 1, 0, 1, 0;
  const core::TaskModel model(f, {m0, m1, m2}, std::vector<core::Mat>(3, core::Mat::Identity(4, 4)),
                              {0.5, 0.5, 0.5}, {2.0, 2.0, 2.0});
  core::CostedRoadmap g(world, model, {.connection_radius = 1.5, .quadrature_points = 2});
  core::Vec q(2);
  q << 0, 0;
  const core::VertexId a = *g.addVertex(q);
  q << 1, 0;
  const core::VertexId b = *g.addVertex(q);
  core::Landmarks lm(2, 1);
  lm << 0.5, 0.0;
  g.setLandmarks(lm);
  core::CostCounter c;
  const auto S = static_cast<core::ProductVertex>(g.states());
  std::map<core::ProductVertex, double> out;
  TensorView(g).forEachOut(a * S + 0, c,
                           [&](core::ProductVertex w, int, auto&& cost) { out[w] = cost(); });
  ASSERT_EQ(out.size(), 3u);  // spatial (b,0), diagonal (b,1), temporal (a,1)
  EXPECT_DOUBLE_EQ(out[b * S + 0], g.spatialCost(0, 0, c));
  EXPECT_DOUBLE_EQ(out[b * S + 1], g.lineIntegral(0, 1, c) + model.advanceCost(0));
  EXPECT_DOUBLE_EQ(out[a * S + 1], g.temporalCost(a, 0, c));
  // sigma = argmin_s c_s: phi(0,0) = [0,0,-0.5,0] is nearest mu_0; phi(1,0) = [1,0,0.5,0] = mu_1.
  const int sa = g.assignedStep(a, c), sb = g.assignedStep(b, c);
  EXPECT_EQ(sa, 0);
  EXPECT_EQ(sb, 1);
  out.clear();
  SpatialOnlyView(g).forEachOut(a * S + sa, c, [&](core::ProductVertex w, int step, auto&& cost) {
    EXPECT_EQ(step, sb);
    out[w] = cost();
  });
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[b * S + sb], 0.5 * (g.spatialCost(0, sa, c) + g.spatialCost(0, sb, c)));
  // Cartesian: spatial (b,0) and temporal (a,1) only.
  out.clear();
  CartesianView(g).forEachOut(a * S + 0, c,
                              [&](core::ProductVertex w, int, auto&& cost) { out[w] = cost(); });
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(out.count(b * S + 1), 0u);
}

// The searches without potentials settle their frontier in buckets as wide as the view's
// arcCostLowerBound (core/detail/search_state.hpp, FrontierQueue), which is exact only if no arc
// costs less: every arc of every materialised graph against it, on the random instances.
template <class View>
void checkArcCostLowerBound(const core::CostedRoadmap& g, const std::string& what) {
  const View view(g);
  const double bound = core::arcCostLowerBound(view);
  EXPECT_GT(bound, 0.0) << what << ": these models' transitions all cost something";
  core::CostCounter c;
  double least = INFINITY;
  for (core::VertexId v = 0; v < g.roadmap().vertexCount(); ++v)
    for (int s = 0; s < g.states(); ++s)
      view.forEachOut(
          v * static_cast<core::ProductVertex>(g.states()) + s, c,
          [&](core::ProductVertex, int, auto&& cost) { least = std::min(least, cost()); });
  EXPECT_LE(bound, least) << what;
  EXPECT_GT(bound, 0.2 * least) << what << ": a bound far below every arc buys little";
}

TEST(ProductViews, NoArcCostsLessThanTheViewsStatedLowerBound) {
  for (long seed = 1; seed <= 6; ++seed) {
    auto inst = testing::makePlaneInstance(seed, 150, 3 + static_cast<int>(seed), 0.15, 6);
    checkArcCostLowerBound<CartesianView>(*inst.graph, "cartesian, seed " + std::to_string(seed));
    checkArcCostLowerBound<TensorView>(*inst.graph, "tensor, seed " + std::to_string(seed));
  }
  EXPECT_EQ(core::arcCostLowerBound(core::detail::ProductViewArchetype{}), 0.0);  // none stated
}

TEST(Search, LazyEvaluationEvaluatesFarFewerCostsThanTheProductGraphHasArcs) {
  for (const std::string& view : productViewNames()) {
    auto inst = testing::makePlaneInstance(31, 800, 20, 0.06, 10);
    const core::CostedRoadmap& g = *inst.graph;
    core::CostCounter counter;
    const SearchQuery q{.start = 0};
    std::size_t arcs = 0;
    {
      // Count arcs without evaluating (a fresh counter; materialising evaluates, so use a copy).
      auto copy = testing::makePlaneInstance(31, 800, 20, 0.06, 10);
      arcs = materialiseView(view, *copy.graph, q, counter).arcs.size();
    }
    core::SearchWorkspace ws;
    // `incremental` fills the whole cache on its first search (IncrementalState::batch_share,
    // tested in test_edge_cost); here its lazy path.
    ws.kept<engine::IncrementalState>().batch_share = 0.0;
    for (const std::string& policy : searchPolicyNames()) {
      auto fresh = testing::makePlaneInstance(31, 800, 20, 0.06, 10);
      const SearchResult r = runSearch(policy, view, *fresh.graph, q, ws);
      ASSERT_TRUE(r.found);
      std::printf("%-14s %-13s: %8llu cost evaluations, %8llu relaxed, %7llu settled, %8zu arcs\n",
                  policy.c_str(), view.c_str(), static_cast<unsigned long long>(r.cost_evaluations),
                  static_cast<unsigned long long>(r.relaxed),
                  static_cast<unsigned long long>(r.settled), arcs);
      // spatial-only must compute sigma(q) = argmin_s c_s(q) (S vertex costs) for every vertex it
      // reaches, and for every vertex when the goal is the virtual sink: printed, not compared.
      if (view != "spatial-only") {
        EXPECT_LT(r.cost_evaluations, arcs) << policy << "/" << view;
      }
    }
    (void)g;
  }
}

TEST(Search, BidirectionalSearchesSettleFewerVerticesThanDijkstraOnAStandardCase) {
  auto inst = testing::makePlaneInstance(41, 1500, 20, 0.05, 12);
  core::SearchWorkspace ws;
  // The goal is a given vertex: the virtual sink (any vertex at S-1) starts the backward search
  // from all N vertices of the last layer, which limits what a bidirectional search can save.
  const core::VertexId goal = *inst.graph->roadmap().nearest(core::Vec::Constant(2, 0.2));
  for (const SearchQuery& q : {SearchQuery{.start = 0}, SearchQuery{.start = 0, .goal = goal}}) {
    const SearchResult uni = runSearch("dijkstra", "cartesian", *inst.graph, q, ws);
    ASSERT_TRUE(uni.found);
    for (const char* policy : {"bidijkstra", "bidijkstra-par", "biastar"}) {
      const SearchResult bi = runSearch(policy, "cartesian", *inst.graph, q, ws);
      std::printf("%s goal: %-14s settled %6llu vs dijkstra %6llu\n", q.goal ? "given" : "any  ",
                  policy, static_cast<unsigned long long>(bi.settled),
                  static_cast<unsigned long long>(uni.settled));
      EXPECT_TRUE(testing::relClose(bi.cost, uni.cost));
      if (q.goal && std::string(policy) != "bidijkstra-par") {
        EXPECT_LT(bi.settled, uni.settled);
      }
    }
  }
}

TEST(Search, UnknownNamesAndBadQueriesAreInputErrors) {
  auto inst = testing::makePlaneInstance(51, 30, 3, 0.3, 0);
  core::SearchWorkspace ws;
  EXPECT_THROW(runSearch("astar", "cartesian", *inst.graph, {}, ws), core::InputError);
  EXPECT_THROW(runSearch("dijkstra", "kron", *inst.graph, {}, ws), core::InputError);
  EXPECT_THROW(runSearch("dijkstra", "cartesian", *inst.graph, SearchQuery{.start = 1000}, ws),
               core::InputError);
  EXPECT_THROW(runSearch("bidijkstra", "cartesian", *inst.graph,
                         SearchQuery{.start = 0, .start_step = 3}, ws),
               core::InputError);
}

}  // namespace
}  // namespace strm::variants

namespace strm::variants {
namespace {

/// A view whose product graph is 2^32 vertices: too large for the 32-bit product ids.
struct HugeView {
  static constexpr std::string_view kName = "huge";
  static constexpr bool kStepMonotone = true;
  int states() const { return 2; }
  std::size_t productSize() const { return std::size_t{1} << 32; }
  core::ProductVertex startVertex(const core::SearchQuery&, core::CostCounter&) const { return 0; }
  bool isGoal(core::ProductVertex, const core::SearchQuery&, core::CostCounter&) const {
    return false;
  }
  double stepLowerBound(int) const { return 0.0; }
  template <class F>
  void forEachGoal(const core::SearchQuery&, core::CostCounter&, F&&) const {}
  template <class F>
  void forEachOut(core::ProductVertex, core::CostCounter&, F&&) const {}
  template <class F>
  void forEachIn(core::ProductVertex, core::CostCounter&, F&&) const {}
};
static_assert(core::ProductView<HugeView>);

TEST(Search, AProductGraphBeyond32BitIdsIsAnInputErrorNamingItsSize) {
  core::SearchWorkspace ws;
  try {
    engine::runUnidirectional(HugeView{}, core::SearchQuery{}, ws);
    FAIL() << "accepted a product graph of 2^32 vertices";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("4294967296 vertices"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strm::variants
