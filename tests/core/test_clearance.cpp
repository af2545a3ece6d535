// The learned landmark keep-out (LearnSettings::clearance_factor): learned from demonstrations,
// saved with the model, and enforced by the costed roadmap.
#include <gtest/gtest.h>

#include <cmath>

#include "core/roadmap_costs.hpp"
#include "core/task_model.hpp"
#include "tests/support/free_plane.hpp"

namespace strm::core {
namespace {

TaskModel twoStateModel(double clearance) {
  Vec m0(4), m1(4);
  m0 << 1, 1, 0, 0;
  m1 << 3, 3, 0, 0;
  TaskModel m(FeatureSpec{2, 2, true, {0}}, {m0, m1}, {Mat::Identity(4, 4), Mat::Identity(4, 4)},
              {0.5, 0.5}, {1.0, 1.0});
  if (clearance > 0) m.setLandmarkClearance({clearance});
  return m;
}

TEST(Clearance, IsLearnedAsAFractionOfTheClosestDemonstratedApproach) {
  DemoSet set;
  set.robot = "plane";
  set.dt = 0.1;
  set.features = FeatureSpec{2, 2, true, {0}};
  for (double closest : {2.0, 1.5}) {  // straight lines passing the landmark at (5, 5)
    Demonstration d;
    d.landmarks = Mat::Constant(2, 1, 5.0);
    d.configurations.resize(2, 21);
    for (int t = 0; t <= 20; ++t) d.configurations.col(t) << t * 0.5, 5.0 + closest;
    d.points = d.configurations;
    set.demos.push_back(d);
  }
  LearnSettings ls;
  ls.states = 3;
  ls.clearance_factor = 0.8;
  const TaskModel m = learnTaskModel(set, ls);
  EXPECT_NEAR(m.landmarkClearance(0), 0.8 * 1.5, 1e-12);
  const TaskModel back = TaskModel::fromJson(m.toJson(), "m.json");
  EXPECT_NEAR(back.landmarkClearance(0), 1.2, 1e-12);
  ls.clearance_factor = 0.0;
  EXPECT_FALSE(learnTaskModel(set, ls).hasLandmarkClearance());
  ls.clearance_factor = 1.5;
  EXPECT_THROW(learnTaskModel(set, ls), InputError);
}

struct Fixture {
  testing::FreePlane plane{10.0};
  TaskModel model;
  CostedRoadmap graph;
  explicit Fixture(double clearance)
      : model(twoStateModel(clearance)), graph(plane, model, RoadmapSettings{3.0, true, 5}) {}
  VertexId add(double x, double y) {
    Vec q(2);
    q << x, y;
    return *graph.addVertex(q);
  }
  EdgeId edgeBetween(VertexId a, VertexId b) {
    for (const RoadmapArc& arc : graph.roadmap().arcs(a))
      if (arc.to == b) return arc.edge;
    throw std::logic_error("no edge");
  }
};

TEST(Clearance, BlocksEdgesAndVerticesInsideTheKeepOutOnly) {
  Fixture f(1.0);
  const VertexId a = f.add(2, 2), b = f.add(4, 2), c = f.add(3, 2.5);
  Landmarks lm(2, 1);
  lm << 3.0, 2.3;  // 0.3 below the chord a-b's midpoint and 0.2 from c
  f.graph.setLandmarks(lm);
  CostCounter n;
  EXPECT_TRUE(std::isinf(f.graph.lineIntegral(f.edgeBetween(a, b), 0, n)));
  EXPECT_TRUE(std::isinf(f.graph.vertexCost(c, 1, n)));
  EXPECT_TRUE(std::isfinite(f.graph.vertexCost(a, 1, n)));
  lm << 3.0, 5.0;  // far from everything: the same edge is an ordinary edge again
  f.graph.setLandmarks(lm);
  EXPECT_TRUE(std::isfinite(f.graph.lineIntegral(f.edgeBetween(a, b), 0, n)));
  EXPECT_TRUE(std::isfinite(f.graph.vertexCost(c, 1, n)));
}

TEST(Clearance, AForecastKeepsEachStepOutOfWhereItsLandmarkWillBeAndTheBatchAgrees) {
  for (const bool batch : {false, true}) {
    Fixture f(1.0);
    const VertexId a = f.add(2, 2), b = f.add(4, 2), c = f.add(3, 6), d = f.add(3, 2.8);
    Forecast forecast;
    forecast.now = Landmarks::Constant(2, 1, 9.0);  // far from everything now
    forecast.steps = {Landmarks::Constant(2, 1, 9.0), Landmarks(2, 1)};
    forecast.steps[1] << 3.0, 2.3;  // step 1's landmark 0.3 off the chord a-b
    f.graph.setLandmarks(forecast);
    if (batch) f.graph.evaluateAll();
    CostCounter n;
    EXPECT_TRUE(std::isfinite(f.graph.lineIntegral(f.edgeBetween(a, b), 0, n))) << batch;
    EXPECT_TRUE(std::isinf(f.graph.lineIntegral(f.edgeBetween(a, b), 1, n))) << batch;
    EXPECT_TRUE(std::isfinite(f.graph.vertexCost(d, 0, n))) << batch;
    EXPECT_TRUE(std::isinf(f.graph.vertexCost(d, 1, n))) << batch;     // 0.5 from it
    EXPECT_TRUE(std::isfinite(f.graph.vertexCost(a, 1, n))) << batch;  // 1.04 from it
    EXPECT_TRUE(std::isfinite(f.graph.vertexCost(c, 1, n))) << batch;
    // The current landmark keeps every step out, as without a forecast.
    forecast.now << 3.0, 6.2;
    f.graph.setLandmarks(forecast);
    if (batch) f.graph.evaluateAll();
    EXPECT_TRUE(std::isinf(f.graph.vertexCost(c, 0, n))) << batch;
    EXPECT_TRUE(std::isinf(f.graph.vertexCost(c, 1, n))) << batch;
  }
}

TEST(Clearance, LetsTheRobotMoveAwayButNotDeeper) {
  Fixture f(1.0);
  const VertexId away = f.add(3, 4.5), deeper = f.add(3.4, 2.6);
  Landmarks lm(2, 1);
  lm << 3.0, 2.0;
  f.graph.setLandmarks(lm);
  Vec robot(2);
  robot << 3.0, 2.8;  // 0.8 from the landmark: already inside the 1.0 keep-out
  const VertexId r = f.graph.joinTemporary(robot);
  CostCounter n;
  EXPECT_TRUE(std::isfinite(f.graph.vertexCost(r, 1, n)));
  EXPECT_TRUE(std::isfinite(f.graph.lineIntegral(f.edgeBetween(r, away), 0, n)));
  EXPECT_TRUE(std::isinf(f.graph.lineIntegral(f.edgeBetween(r, deeper), 0, n)));
  f.graph.removeTemporary();
}

TEST(Clearance, TheCachedAnswerOfTheRobotsEdgeIsNotReusedByItsNextPosition) {
  // The answer is cached per edge and epoch; the robot's next vertex reuses the edge id.
  Fixture f(1.0);
  const VertexId v = f.add(4.4, 2.0);  // 1.4 from the landmark: outside the keep-out
  Landmarks lm(2, 1);
  lm << 3.0, 2.0;
  f.graph.setLandmarks(lm);
  CostCounter n;
  Vec robot(2);
  robot << 4.4, 3.5;  // the chord to v stays 1.4 from the landmark
  VertexId r = f.graph.joinTemporary(robot);
  const EdgeId first = f.edgeBetween(r, v);
  EXPECT_TRUE(std::isfinite(f.graph.lineIntegral(first, 0, n)));
  EXPECT_TRUE(std::isfinite(f.graph.vertexCost(r, 1, n)));
  f.graph.removeTemporary();
  robot << 1.6, 2.0;  // the chord to v runs through the landmark
  r = f.graph.joinTemporary(robot);
  ASSERT_EQ(f.edgeBetween(r, v), first);
  EXPECT_TRUE(std::isinf(f.graph.lineIntegral(first, 0, n)));
  EXPECT_TRUE(std::isinf(f.graph.lineIntegral(first, 1, n)));
  f.graph.removeTemporary();
}

TEST(Clearance, IsOffWithoutALearnedRadius) {
  // The same model with and without a learned radius: without one, an edge through the landmark
  // is costed like any other, and every edge costs what it costs with the radius where the
  // radius keeps nothing out.
  EXPECT_FALSE(Fixture(0.0).model.hasLandmarkClearance());
  EXPECT_TRUE(Fixture(0.5).model.hasLandmarkClearance());
  const auto cost = [](double clearance, double landmark_y, int step) {
    Fixture f(clearance);
    const VertexId a = f.add(2, 2), b = f.add(4, 2);
    Landmarks lm(2, 1);
    lm << 3.0, landmark_y;
    f.graph.setLandmarks(lm);
    CostCounter n;
    return f.graph.lineIntegral(f.edgeBetween(a, b), step, n);
  };
  for (int step : {0, 1}) {
    // The landmark on the edge: kept out with the radius, costed without.
    EXPECT_TRUE(std::isfinite(cost(0.0, 2.0, step)));
    EXPECT_TRUE(std::isinf(cost(0.5, 2.0, step)));
    // 1 m off the edge, outside the 0.5 m keep-out: the same cost with and without the radius.
    EXPECT_TRUE(std::isfinite(cost(0.0, 3.0, step)));
    EXPECT_EQ(cost(0.0, 3.0, step), cost(0.5, 3.0, step));
  }
}

}  // namespace
}  // namespace strm::core
