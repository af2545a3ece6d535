// The composed planner's expansion: the guiding path joining the roadmap (guide_vertices).
#include "variants/composed_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "tests/support/free_plane.hpp"
#include "tests/support/hmm_data.hpp"
#include "variants/registry_of.hpp"
#include "variants/sampling/biased.hpp"

namespace strm::variants {
namespace {

using Planner = ComposedPlanner<BiasedSampler>;

/// A biased-sampling planner named "test" with `settings` (no K samples a cycle, eps = 1).
std::unique_ptr<Planner> makeTest(const core::TaskModel& model, const core::Environment& env,
                                  PlannerSettings settings, const std::string& search = "",
                                  double eps = 1.0) {
  settings.samples_per_cycle = 0;
  settings.connection_radius = eps;
  VariantSpec spec;
  spec.name = "test";
  if (!search.empty()) spec.search = search;
  return std::make_unique<Planner>(spec, model, env, nullptr, settings,
                                   BiasedSampler(model, env, settings.biased),
                                   composition<DefaultPolicies>(spec));
}

std::unique_ptr<Planner> makeBiased(const core::TaskModel& model, const core::Environment& env,
                                    bool guide_vertices) {
  PlannerSettings settings;
  settings.initial_samples = 30;
  settings.guide_vertices = guide_vertices;
  return makeTest(model, env, settings);
}

/// Distance from q to the nearest roadmap vertex.
double nearestVertex(const Planner& planner, const core::Vec& q) {
  double best = std::numeric_limits<double>::infinity();
  const core::Roadmap& rm = planner.graph().roadmap();
  for (std::size_t v = 0; v < rm.vertexCount(); ++v)
    best = std::min(best, (rm.configuration(static_cast<core::VertexId>(v)) - q).norm());
  return best;
}

/// Every point of `path`, and every point along it, is within eps/4 of a vertex: the path's
/// points are vertices, and the points between them are at most eps/2 apart.
void expectGuideInRoadmap(const Planner& planner, const std::vector<core::Vec>& path, double eps) {
  for (std::size_t s = 0; s < path.size(); ++s) {
    EXPECT_LT(nearestVertex(planner, path[s]), 1e-12) << "state " << s;
    if (s + 1 < path.size())
      for (double u : {0.1, 0.25, 0.5, 0.75, 0.9}) {
        const core::Vec q = path[s] + u * (path[s + 1] - path[s]);
        EXPECT_LE(nearestVertex(planner, q), 0.25 * eps + 1e-12) << "state " << s << " u " << u;
      }
  }
}

/// A guide-vertex planner on the free plane, initialised for landmark a; b is where it moves.
struct MovedLandmark : ::testing::Test {
  core::Rng data{3};
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  std::unique_ptr<Planner> planner = makeBiased(model, plane, true);
  const core::Landmarks a = testing::landmark(4.0, 4.0), b = testing::landmark(6.0, 5.0);
  core::Rng rng{1};
  core::CycleStats stats;
  const core::Vec robot = core::Vec::Constant(2, 5.0);

  void SetUp() override { planner->initialize(robot, a, rng); }
  std::size_t vertices() const { return planner->graph().roadmap().vertexCount(); }
};

TEST_F(MovedLandmark, TheGuidingPathJoinsTheRoadmapAtTheStartAndAfterTheMove) {
  expectGuideInRoadmap(*planner, planner->sampler().guidingPath().path(), 1.0);
  const std::size_t before = vertices();
  planner->replan(robot, 0, a, rng, stats);
  // Same landmarks: nothing is added (K = 0 and no burst).
  EXPECT_EQ(vertices(), before);
  // Moved: the new path (for b) goes in at most guide_vertices_per_cycle points a cycle.
  planner->replan(robot, 0, b, rng, stats);
  // The path as optimised for b in that cycle (later cycles refine it a little).
  const std::vector<core::Vec> moved = planner->sampler().guidingPath().path();
  EXPECT_GT(vertices() - before, 0u);
  EXPECT_LE(vertices() - before, std::size_t(PlannerSettings{}.guide_vertices_per_cycle));
  for (int cycle = 0; cycle < 20; ++cycle) planner->replan(robot, 0, b, rng, stats);
  expectGuideInRoadmap(*planner, moved, 1.0);
}

TEST_F(MovedLandmark, OnlyTheStatesFromTheRobotsStepOnJoin) {
  planner->replan(robot, 3, b, rng, stats);
  const std::vector<core::Vec> path = planner->sampler().guidingPath().path();
  for (int cycle = 0; cycle < 20; ++cycle) planner->replan(robot, 3, b, rng, stats);
  for (int s = 0; s < model.states(); ++s) {
    const double d = nearestVertex(*planner, path[s]);
    if (s >= 3)
      EXPECT_LT(d, 1e-12) << "state " << s;
    else
      EXPECT_GT(d, 1e-9) << "state " << s << " is behind the robot and was added anyway";
  }
}

TEST(GuideVertices, OffByDefaultTheRoadmapHasOnlyItsSamples) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  auto planner = makeBiased(model, plane, false);
  core::Landmarks a(2, 1);
  a << 4.0, 4.0;
  core::Rng rng(1);
  planner->initialize(core::Vec::Constant(2, 5.0), a, rng);
  EXPECT_EQ(planner->graph().roadmap().vertexCount(), 30u);
  const std::vector<core::Vec>& path = planner->sampler().guidingPath().path();
  int on_path = 0;
  for (const core::Vec& q : path) on_path += nearestVertex(*planner, q) < 1e-12;
  EXPECT_EQ(on_path, 0);
}

TEST(GuideVertices, InvalidPointsOfThePathAreLeftOut) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  core::Landmarks a(2, 1);
  a << 4.0, 4.0;
  // Where the path goes without obstacles; then a disc over its middle state.
  testing::FreePlane free_plane;
  auto probe = makeBiased(model, free_plane, true);
  core::Rng rng(1);
  probe->initialize(core::Vec::Constant(2, 5.0), a, rng);
  const core::Vec middle = probe->sampler().guidingPath().path()[2];
  testing::FreePlane blocked(10.0, 1.0, {{middle, 0.5}});
  auto planner = makeBiased(model, blocked, true);
  core::Rng rng2(1);
  planner->initialize(core::Vec::Constant(2, 5.0), a, rng2);
  const core::Roadmap& rm = planner->graph().roadmap();
  for (std::size_t v = 0; v < rm.vertexCount(); ++v)
    EXPECT_TRUE(blocked.isStateValid(rm.configuration(static_cast<core::VertexId>(v))));
  EXPECT_GT(nearestVertex(*planner, middle), 0.5 - 1e-12);
}

// Partway through an initial build whose vertices join every neighbour within eps (nothing bounds
// the edges a vertex brings, so nothing was reserved up front), the planner reserves for the
// whole build, extrapolated from its first eighth: the rest of the build does not reallocate.
// Against bare roadmaps that insert the same vertices in the same order.
TEST(InitialBuild, ReservesTheWholeBuildAfterItsFirstEighth) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  PlannerSettings settings;
  settings.initial_samples = 1024;
  settings.guide_vertices = false;
  auto planner = makeTest(model, plane, settings);
  core::Rng rng(1);
  planner->initialize(core::Vec::Constant(2, 5.0), testing::landmark(4.0, 4.0), rng);
  const core::Roadmap& rm = planner->graph().roadmap();
  ASSERT_EQ(rm.vertexCount(), 1024u);
  const core::RoadmapSettings bare{.connection_radius = 1.0};
  core::Roadmap eighth(plane, bare), whole(plane, bare);
  for (core::VertexId v = 0; v < 1024; ++v) {
    if (v < 128) eighth.addVertex(rm.configuration(v));
    whole.addVertex(rm.configuration(v));
  }
  ASSERT_EQ(whole.edgeCount(), rm.edgeCount()) << "the same roadmap";
  EXPECT_LE(rm.reallocations(), eighth.reallocations()) << "no reallocation after the first eighth";
  EXPECT_GE(whole.reallocations(), eighth.reallocations() + 4) << "unreserved, the arrays double";
}

// A roadmap with no edge (eps 0.01): the best final vertex is out of reach in every cycle, so
// every cycle re-arms the exploration. It adds its samples until the roadmap holds max_vertices +
// move_samples + explore_samples vertices, the size the arrays are reserved for, and then stops
// (uncapped, this roadmap grew by 4 vertices a cycle for as long as the trial ran).
TEST(Exploration, StopsAtTheRoadmapSizeTheArraysAreReservedFor) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  PlannerSettings settings;
  settings.initial_samples = 10;
  settings.max_vertices = 10;
  settings.move_samples = 3;
  settings.explore_samples = 6;
  settings.move_samples_per_cycle = 4;
  settings.guide_vertices = false;
  auto planner = makeTest(model, plane, settings, "", 0.01);
  const core::Landmarks a = testing::landmark(4.0, 4.0);
  const core::Vec robot = core::Vec::Constant(2, 9.5);
  core::Rng rng(1);
  planner->initialize(robot, a, rng);
  const core::Roadmap& rm = planner->graph().roadmap();
  ASSERT_EQ(rm.vertexCount(), 10u);
  ASSERT_EQ(rm.edgeCount(), 0u);
  std::vector<std::size_t> sizes;
  for (int cycle = 0; cycle < 20; ++cycle) {
    core::CycleStats stats;
    const core::Plan plan = planner->replan(robot, 0, a, rng, stats);
    EXPECT_FALSE(plan.found) << "cycle " << cycle;
    sizes.push_back(rm.vertexCount());
  }
  EXPECT_EQ(sizes[0], 14u) << "the first cycle explores";
  EXPECT_EQ(sizes[1], 18u);
  EXPECT_EQ(sizes[2], 19u) << "10 + 3 + 6";
  EXPECT_EQ(sizes.back(), 19u) << "and stops there";
}

/// A planner whose new vertices (and the robot's) join only their 2 nearest within eps.
std::unique_ptr<Planner> makeCapped(const core::TaskModel& model, const core::Environment& env,
                                    bool join_committed, const std::string& search) {
  PlannerSettings settings;
  settings.initial_samples = 300;
  settings.max_neighbors = 2;
  settings.join_committed = join_committed;
  return makeTest(model, env, settings, search);
}

/// A fresh planner from `make()`, initialised for landmark `a` with the robot at `robot`, and
/// its first plan from there (the plan it is then committed to).
template <class Make>
std::pair<std::unique_ptr<Planner>, core::Plan> withFirstPlan(Make&& make, const core::Vec& robot,
                                                              const core::Landmarks& a) {
  auto planner = make();
  core::Rng rng(1);
  planner->initialize(robot, a, rng);
  core::CycleStats stats;
  core::Plan first = planner->replan(robot, 0, a, rng, stats);
  return {std::move(planner), std::move(first)};
}

/// For every spatial edge V -> X of the first plan from the robot: how many of the plans made
/// from a hand-over point P just past V on that edge (the robot at the edge's step; a fresh
/// planner each time, so the first plan is the one committed to) go back through V, and of how
/// many edges. Without obstacles the rest of the edge, P -> X, is always a better start than
/// P -> V -> X (the line integral is additive along the segment, and every edge adds -log a_ss).
std::pair<int, int> plansBackThroughV(bool join_committed, const std::string& search) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  const core::Landmarks a = testing::landmark(4.0, 4.0);
  const core::Vec robot = core::Vec::Constant(2, 5.0);
  const auto fresh = [&] {
    return withFirstPlan([&] { return makeCapped(model, plane, join_committed, search); }, robot,
                         a);
  };
  const core::Plan first = fresh().second;
  EXPECT_TRUE(first.found);
  int edges = 0, back = 0;
  for (std::size_t k = 1; k + 1 < first.q.size(); ++k) {
    const core::Vec& v = first.q[k];
    const core::Vec& x = first.q[k + 1];
    if ((x - v).norm() < 1e-9 || (v - robot).norm() < 1e-9) continue;  // temporal or robot's
    ++edges;
    auto [planner, again] = fresh();
    const core::Vec p = v + 0.05 * (x - v);
    core::Rng rng(2);
    core::CycleStats stats;
    const core::Plan plan = planner->replan(p, first.step[k + 1], a, rng, stats);
    EXPECT_TRUE(plan.found);
    const bool via_v = std::any_of(plan.q.begin(), plan.q.end(),
                                   [&](const core::Vec& q) { return (q - v).norm() < 1e-12; });
    back += via_v;
  }
  return {back, edges};
}

TEST(JoinCommitted, APlanFromAPointOnThePlansEdgeFinishesThatEdgeInsteadOfGoingBack) {
  for (const std::string search : {"incremental", "bidijkstra-par"}) {
    const auto [back, edges] = plansBackThroughV(true, search);
    EXPECT_GE(edges, 3) << search;
    EXPECT_EQ(back, 0) << search << ": of " << edges << " edges";
  }
}

TEST(JoinCommitted, WithoutItTheNeighbourCapSendsPlansBackThroughTheVertexJustPassed) {
  // The failure join_committed removes (Baxter's `fast` oscillated about such a vertex forever).
  const auto [back, edges] = plansBackThroughV(false, "incremental");
  EXPECT_GE(back, 1) << "of " << edges << " edges";
}

/// The free plane with a disc that only state checks see: motions are checked at their ends and
/// at every `motionResolution()` from their start, as the real checkers do, so a disc smaller
/// than the resolution that sits between two samples of an edge leaves the edge valid while the
/// points inside it are invalid states (as a hand-over point inside Baxter's planning margin).
class SampledPlane final : public testing::FreePlane {
 public:
  SampledPlane(core::Vec centre, double radius)
      : FreePlane(10.0, 1.0, {{std::move(centre), radius}}) {}
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override {
    const double len = (b - a).norm();
    for (double d = 0.0; d < len; d += motionResolution())
      if (!isStateValid(a + (d / len) * (b - a))) return false;
    return isStateValid(b);
  }
};

/// The first plan from the robot, and the plan made next from a point P on its spatial edge
/// V -> X (between two of the edge's check samples) inside a disc that only state checks see.
struct StuckOnTheEdge {
  core::Plan first, from_p;
  core::Vec p;
};
StuckOnTheEdge planFromInsideTheMargin(bool join_committed, const std::string& search) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  const core::Landmarks a = testing::landmark(4.0, 4.0);
  const core::Vec robot = core::Vec::Constant(2, 5.0);
  PlannerSettings settings;
  settings.initial_samples = 300;
  settings.join_committed = join_committed;
  const auto firstPlan = [&](const core::Environment& env) {
    return withFirstPlan([&] { return makeTest(model, env, settings, search); }, robot, a);
  };
  testing::FreePlane plane;
  const core::Plan open = firstPlan(plane).second;
  EXPECT_TRUE(open.found);
  // The first spatial edge V -> X between two roadmap vertices; P halfway between two samples.
  std::size_t k = 1;
  while (k + 1 < open.q.size() &&
         ((open.q[k + 1] - open.q[k]).norm() < 0.05 || (open.q[k] - robot).norm() < 1e-9))
    ++k;
  EXPECT_LT(k + 1, open.q.size());
  const core::Vec& v = open.q[k];
  const core::Vec dir = (open.q[k + 1] - v).normalized();
  StuckOnTheEdge out;
  out.p = v + 2.5 * plane.motionResolution() * dir;
  const SampledPlane margin(out.p, 1e-3);
  EXPECT_FALSE(margin.isStateValid(out.p));
  EXPECT_TRUE(margin.isMotionValid(v, open.q[k + 1]));
  auto [planner, first] = firstPlan(margin);
  out.first = first;
  core::Rng rng(2);
  core::CycleStats stats;
  out.from_p = planner->replan(out.p, open.step[k + 1], a, rng, stats);
  return out;
}

TEST(JoinCommitted, ARobotInsideThePlanningMarginOnItsCheckedEdgeFinishesTheEdge) {
  for (const std::string search : {"incremental", "bidijkstra-par"}) {
    const StuckOnTheEdge r = planFromInsideTheMargin(true, search);
    ASSERT_TRUE(r.first.found) << search;
    ASSERT_TRUE(r.from_p.found) << search;
    // It moves on: some point of the plan is not P (without the unchecked join every motion from
    // P is invalid, and the only plan left walks through the remaining states standing at P).
    EXPECT_TRUE(std::any_of(r.from_p.q.begin(), r.from_p.q.end(), [&](const core::Vec& q) {
      return (q - r.p).norm() > 1e-9;
    })) << search;
  }
}

TEST(JoinCommitted, WithoutItARobotInsideThePlanningMarginHasNoMotion) {
  const StuckOnTheEdge r = planFromInsideTheMargin(false, "incremental");
  ASSERT_TRUE(r.first.found);
  EXPECT_TRUE(std::all_of(r.from_p.q.begin(), r.from_p.q.end(),
                          [&](const core::Vec& q) { return (q - r.p).norm() < 1e-12; }));
}

/// The plan made with `search` from the best end point there is (a 2 cm grid's minimum of the
/// last state's cost c_{S-1}, better than every roadmap vertex) at `step`, one cycle after a plan
/// from elsewhere chose a goal vertex; goal_hysteresis is so large that the incremental search
/// would keep that vertex. Returns the plan and the end point.
std::pair<core::Plan, core::Vec> planFromTheBestEndPoint(const std::string& search, int step) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  const core::Landmarks a = testing::landmark(4.0, 4.0);
  PlannerSettings settings;
  settings.initial_samples = 300;
  settings.goal_hysteresis = 1e9;
  auto planner = makeTest(model, plane, settings, search);
  core::Rng rng(1);
  const core::Vec robot = core::Vec::Constant(2, 5.0);
  planner->initialize(robot, a, rng);
  core::CycleStats stats;
  EXPECT_TRUE(planner->replan(robot, 0, a, rng, stats).found);
  const int last = model.states() - 1;
  const auto cost = [&](const core::Vec& q) {
    return model.stateCost(last, model.features().phi(q, q, a));
  };
  core::Vec best = robot;
  for (int i = 0; i <= 500; ++i)
    for (int j = 0; j <= 500; ++j) {
      core::Vec q(2);
      q << 0.02 * i, 0.02 * j;
      if (cost(q) < cost(best)) best = q;
    }
  core::CostCounter counter;
  const core::Roadmap& rm = planner->graph().roadmap();
  for (std::size_t v = 0; v < rm.vertexCount(); ++v)
    EXPECT_LT(cost(best),
              planner->graph().vertexCost(static_cast<core::VertexId>(v), last, counter));
  return {planner->replan(best, step, a, rng, stats), best};
}

TEST(GoalHysteresis, ARobotAtTheBestEndPointEndsItsPlanThereAsWithoutHysteresis) {
  // Before, the incremental search kept the previous goal vertex and drove the robot past the
  // better end point (nav2d development seed 5 missed the goal disc so).
  for (const std::string search : {"incremental", "bidijkstra-par"})
    for (const int step : {0, 3, 4}) {  // 4 = S - 1, the last state
      const auto [plan, best] = planFromTheBestEndPoint(search, step);
      ASSERT_TRUE(plan.found) << search << " step " << step;
      EXPECT_LT((plan.q.back() - best).norm(), 1e-12) << search << " step " << step;
      EXPECT_EQ(plan.step.back(), 4) << search << " step " << step;
    }
}

TEST(BiasedSampling, AGammaThatLeavesNoCovarianceFactorIsAnInputError) {
  core::Rng data(3);
  const core::TaskModel model = testing::landmarkTask(data);
  testing::FreePlane plane;
  BiasedSamplingSettings settings;
  // > 0, as the params table asks, but gamma x Sigma underflows to 0.
  settings.gamma = std::numeric_limits<double>::denorm_min();
  EXPECT_THROW(BiasedSampler(model, plane, settings), core::InputError);
  settings.gamma = 1.0;
  EXPECT_NO_THROW(BiasedSampler(model, plane, settings));
}

}  // namespace
}  // namespace strm::variants
