// The OMPL baselines (experiments/baselines/): the continuous-time objective is strm's
// product-graph cost on paths whose time advances at integer steps, the motion validator only lets
// time run forward, every planner returns a checked path (or honestly none), and bad input is
// refused.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include "core/json_io.hpp"
#include "core/roadmap_costs.hpp"
#include "core/search.hpp"
#include "experiments/baselines/baseline.hpp"
#include "experiments/baselines/time_space.hpp"
#include "experiments/csv.hpp"
#include "experiments/families.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/nav2d_initial_plan.hpp"
#include "variants/registry.hpp"

namespace strm::experiments::baselines {
namespace {

/// nav2d seed 1: the family's learned model, the scenario and strm's initial plan, made once.
class Nav2dBaseline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const testing::Nav2dInitialPlan& c = testing::nav2dInitialPlan();
    model_ = &c.model;
    scenario_ = c.scenario.get();
    plan_ = &c.plan;
  }
  static const core::Environment& env() { return scenario_->environment(); }
  static TimedCost timedCost() { return TimedCost(env(), *model_, scenario_->landmarks(), 5); }

  static const core::TaskModel* model_;
  static const core::Scenario* scenario_;
  static const StrmPlan* plan_;
};
const core::TaskModel* Nav2dBaseline::model_ = nullptr;
const core::Scenario* Nav2dBaseline::scenario_ = nullptr;
const StrmPlan* Nav2dBaseline::plan_ = nullptr;

bool relClose(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({1.0, std::abs(a), std::abs(b)});
}

TEST_F(Nav2dBaseline, ObjectiveEqualsTheProductGraphCostOfAHandBuiltPath) {
  // Four hand-placed vertices in the free lower-left corner, joined by spatial edges at steps 0,
  // 1 and 2 with temporal edges in between: (a,0) -> (b,0) -> (b,1) -> (c,1) -> (c,2) -> (d,2).
  core::RoadmapSettings rs;
  rs.connection_radius = 2.0;
  core::CostedRoadmap graph(env(), *model_, rs);
  std::vector<core::Vec> q(4, core::Vec::Zero(2));
  q[0] << 1.5, 1.5;
  q[1] << 2.2, 1.4;
  q[2] << 2.9, 1.9;
  q[3] << 3.1, 2.7;
  for (const core::Vec& v : q) ASSERT_TRUE(graph.addVertex(v).has_value());
  graph.setLandmarks(scenario_->landmarks());
  const auto edgeBetween = [&](core::VertexId a, core::VertexId b) {
    for (const core::RoadmapArc& arc : graph.roadmap().arcs(a))
      if (arc.to == b) return arc.edge;
    ADD_FAILURE() << "no roadmap edge " << a << "-" << b;
    return core::EdgeId{0};
  };
  core::CostCounter counter;
  const double strm_cost =
      graph.spatialCost(edgeBetween(0, 1), 0, counter) + graph.temporalCost(1, 0, counter) +
      graph.spatialCost(edgeBetween(1, 2), 1, counter) + graph.temporalCost(2, 1, counter) +
      graph.spatialCost(edgeBetween(2, 3), 2, counter);
  const std::vector<TimedPoint> path = {{q[0], 0.0}, {q[1], 0.0}, {q[1], 1.0},
                                        {q[2], 1.0}, {q[2], 2.0}, {q[3], 2.0}};
  const TimedCost cost = timedCost();
  EXPECT_TRUE(std::isfinite(strm_cost));
  EXPECT_TRUE(relClose(cost.pathCost(path), strm_cost, 1e-6))
      << cost.pathCost(path) << " vs " << strm_cost;

  // The same through the OMPL objective on OMPL states.
  auto shared = std::make_shared<const TimedCost>(cost);
  const ompl::base::SpaceInformationPtr si = makeTimeSpace(shared, 1.0);
  LearnedCostObjective objective(si, shared);
  double ompl_cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    ompl::base::ScopedState<> a(si), b(si);
    fromTimedPoint(path[i - 1], a.get());
    fromTimedPoint(path[i], b.get());
    ompl_cost += objective.motionCost(a.get(), b.get()).value();
  }
  EXPECT_TRUE(relClose(ompl_cost, strm_cost, 1e-6)) << ompl_cost << " vs " << strm_cost;
}

TEST_F(Nav2dBaseline, ObjectiveEqualsTheSearchedCostOfEveryOptimalPath) {
  // A uniform roadmap, searched by Dijkstra in the Cartesian view: its optimum, as a timed path.
  core::RoadmapSettings rs;
  rs.connection_radius = 1.2;
  core::CostedRoadmap graph(env(), *model_, rs);
  const auto start = graph.addVertex(scenario_->start());
  ASSERT_TRUE(start.has_value());
  core::Rng rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int added = 0, attempt = 0; added < 400 && attempt < 20000; ++attempt) {
    core::Vec q(2);
    q << 10.0 * u(rng), 10.0 * u(rng);
    if (graph.addVertex(q)) ++added;
  }
  graph.setLandmarks(scenario_->landmarks());
  core::SearchWorkspace ws;
  const core::SearchResult r =
      variants::runSearch("dijkstra", "cartesian", graph, core::SearchQuery{.start = *start}, ws);
  ASSERT_TRUE(r.found);
  std::vector<TimedPoint> path;
  for (const core::PathPoint& p : r.path)
    path.push_back({graph.roadmap().configuration(p.vertex), static_cast<double>(p.step)});
  EXPECT_TRUE(relClose(timedCost().pathCost(path), r.cost, 1e-6))
      << timedCost().pathCost(path) << " vs " << r.cost;
}

TEST_F(Nav2dBaseline, StrmPlanScoredByTheObjectiveIsStrmsOwnCost) {
  ASSERT_TRUE(plan_->found);
  EXPECT_TRUE(relClose(plan_->objective_cost, plan_->cost, 1e-6))
      << plan_->objective_cost << " vs " << plan_->cost;
}

TEST_F(Nav2dBaseline, FurtherStrmCyclesStartFromTheInitialPlanAndOnlyImproveOnItsGoal) {
  const Family& fam = family("nav2d");
  const std::vector<StrmPlan> plans =
      runStrmPlans(*scenario_, *model_, variants::namedVariant("full"), fam.planner, 1, 0.5);
  ASSERT_FALSE(plans.empty());
  EXPECT_DOUBLE_EQ(plans.front().cost, plan_->cost);  // the same generator: the trial's plan
  for (std::size_t i = 1; i < plans.size(); ++i) EXPECT_GE(plans[i].time_s, plans[i - 1].time_s);
  // Rows: best_cost never rises, and starts at the initial plan's objective cost.
  const std::string rows = strmRows(plans, "nav2d", 1, 0.01);
  std::istringstream in(rows);
  std::string line;
  double previous = INFINITY;
  int n = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsv(line).value();
    ASSERT_EQ(f.size(), 8u) << line;
    EXPECT_EQ(f[0], "strm");
    const double best = std::stod(f[4]);
    if (n == 0) {
      EXPECT_TRUE(relClose(best, plans.front().objective_cost, 1e-12));
    }
    EXPECT_LE(best, previous);
    previous = best;
    ++n;
  }
  EXPECT_EQ(n, static_cast<int>(plans.size()));
}

TEST_F(Nav2dBaseline, ADiagonalMotionCostsItsPiecesSplitAtIntegerTimes) {
  const TimedCost cost = timedCost();
  core::Vec a(2), b(2);
  a << 1.5, 1.5;
  b << 2.5, 2.0;
  const TimedPoint p{a, 0.5}, r{b, 2.5};
  // tau reaches 1 at u = 1/4 and 2 at u = 3/4.
  const TimedPoint m1{a + 0.25 * (b - a), 1.0}, m2{a + 0.75 * (b - a), 2.0};
  EXPECT_TRUE(relClose(cost.motionCost(p, r),
                       cost.motionCost(p, m1) + cost.motionCost(m1, m2) + cost.motionCost(m2, r),
                       1e-9));
  // Waiting costs nothing; entering a step alone costs the temporal edge.
  EXPECT_EQ(cost.motionCost({a, 1.2}, {a, 1.7}), 0.0);
  EXPECT_TRUE(relClose(cost.motionCost({a, 1.0}, {a, 2.0}),
                       core::referenceTemporalCost(*model_, env(), a, scenario_->landmarks(), 1),
                       1e-12));
  EXPECT_TRUE(std::isinf(cost.motionCost(r, p)));
  EXPECT_LE(cost.crossingLowerBound(0.5, 2.5), cost.motionCost(p, r));
}

TEST_F(Nav2dBaseline, MotionValidatorRejectsTimeDecreasingMotions) {
  auto shared = std::make_shared<const TimedCost>(timedCost());
  const ompl::base::SpaceInformationPtr si = makeTimeSpace(shared, 1.0);
  core::Vec a(2), b(2);
  a << 1.5, 1.5;
  b << 2.0, 1.8;
  ASSERT_TRUE(env().isMotionValid(a, b));
  ompl::base::ScopedState<> s1(si), s2(si), s3(si);
  fromTimedPoint({a, 1.0}, s1.get());
  fromTimedPoint({b, 3.0}, s2.get());
  fromTimedPoint({b, 1.0}, s3.get());
  const auto& mv = si->getMotionValidator();
  EXPECT_TRUE(mv->checkMotion(s1.get(), s2.get()));   // forward in time
  EXPECT_FALSE(mv->checkMotion(s2.get(), s1.get()));  // backward in time
  EXPECT_TRUE(mv->checkMotion(s1.get(), s3.get()));   // at constant time, both ways
  EXPECT_TRUE(mv->checkMotion(s3.get(), s1.get()));
  EXPECT_FALSE(mv->checkMotion(s2.get(), s3.get()));  // same place, time going back
  std::pair<ompl::base::State*, double> last(si->allocState(), -1.0);
  EXPECT_FALSE(mv->checkMotion(s2.get(), s1.get(), last));
  EXPECT_EQ(last.second, 0.0);
  si->freeState(last.first);

  // A motion the environment refuses is refused whatever the times.
  core::Rng rng(11);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  bool found = false;
  for (int i = 0; i < 20000 && !found; ++i) {
    core::Vec x(2), y(2);
    x << u(rng), u(rng);
    y << u(rng), u(rng);
    if (!shared->isStateValid(x) || !shared->isStateValid(y) || env().isMotionValid(x, y)) continue;
    found = true;
    EXPECT_FALSE(shared->isMotionValid({x, 0.0}, {y, 5.0}));
  }
  EXPECT_TRUE(found) << "no blocked motion found in nav2d";
}

TEST_F(Nav2dBaseline, EveryPlannerReturnsACheckedForwardInTimePathOrNone) {
  ASSERT_TRUE(plan_->found);
  BaselineQuery query;
  query.env = &env();
  query.model = model_;
  query.landmarks = scenario_->landmarks();
  query.start = scenario_->start();
  query.goal = plan_->path.back().q;
  BaselineSettings settings;
  settings.budget_s = 0.5;
  const TimedCost cost = timedCost();
  const double weight = defaultTimeWeight(*model_);
  int solved = 0;  // the path checks below must run for some planner, or the test says nothing
  for (const std::string& name : plannerNames()) {
    SCOPED_TRACE(name);
    const BaselineRun run = runOmplBaseline(name, query, settings);
    EXPECT_EQ(run.error, "");
    ASSERT_FALSE(run.samples.empty());
    for (std::size_t i = 1; i < run.samples.size(); ++i) {
      EXPECT_GE(run.samples[i].time_s, run.samples[i - 1].time_s);
      EXPECT_LE(run.samples[i].best_cost, run.samples[i - 1].best_cost);
    }
    const CostSample& last = run.samples.back();
    if (!last.solved) {
      EXPECT_TRUE(std::isinf(last.best_cost));
      EXPECT_TRUE(run.best_path.empty());
      continue;
    }
    ++solved;
    ASSERT_GE(run.best_path.size(), 2u);
    for (std::size_t i = 1; i < run.best_path.size(); ++i)
      EXPECT_GE(run.best_path[i].tau, run.best_path[i - 1].tau);
    EXPECT_EQ(run.best_path.front().tau, 0.0);
    const PathCheck check =
        checkPath(cost, run.best_path, {query.start, 0.0}, {query.goal, cost.states() - 1.0},
                  goalRadius(settings, env()), weight, 1e-6);
    EXPECT_LE((run.best_path.back().q - query.goal).norm(), goalRadius(settings, env()) + 1e-6);
    EXPECT_NEAR(run.best_path.back().tau, cost.states() - 1.0, 1e-6);
    EXPECT_TRUE(check.valid) << check.reason;
    EXPECT_TRUE(relClose(check.cost, last.best_cost, 1e-12));
    EXPECT_LE(last.symmetric_cost, last.best_cost);
  }
  EXPECT_GE(solved, 1) << "no planner solved the query in its budget";
}

// nav2d seed 1 with a 20-sample initial roadmap: the first searches find no plan, and a later
// cycle (each adds K samples around the guiding path, as a trial's cycles do) finds one. The seed
// must not be skipped, and strm's row reports when its first plan came.
TEST(Baselines, AHardCaseWhoseFirstSearchFindsNoPlanIsNotSkipped) {
  const std::string dir = ::testing::TempDir();
  const std::string csv = dir + "/hard_case.csv";
  const std::vector<std::string> hard = {
      "baseline", "--scenario", "nav2d",   "--seeds",  "1",   "--variant",     "fast", "--n0",
      "20",       "--planners", "rrtstar", "--budget", "0.1", "--strm-budget", "0.5"};
  std::vector<std::string> with_out = hard;
  with_out.insert(with_out.end(), {"--out", csv});
  std::string out, err;
  ASSERT_EQ(strm::testing::runCli(with_out, &out, &err), 0) << err;
  EXPECT_EQ(out.find("skipped)"), std::string::npos) << out;
  EXPECT_NE(out.find("seeds: 1, skipped 0"), std::string::npos) << out;
  const std::size_t at = out.find("first plan at cycle ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_GT(std::stoi(out.substr(at + 20)), 1) << "the first search found a plan: not a hard case";
  // The CSV: strm's rows before its first plan have no cost, the OMPL planner ran on the seed.
  std::istringstream in(core::json_io::readFile(csv));
  std::string line;
  std::getline(in, line);  // header
  int strm_rows = 0, unsolved_first = 0, rrtstar_rows = 0;
  bool solved_yet = false;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsv(line).value();
    if (f[0] == "rrtstar") ++rrtstar_rows;
    if (f[0] != "strm") continue;
    ++strm_rows;
    if (f[5] == "1") solved_yet = true;
    if (!solved_yet) {
      ++unsolved_first;
      EXPECT_TRUE(std::isinf(std::stod(f[4]))) << line;
    }
  }
  EXPECT_GT(unsolved_first, 0);
  EXPECT_TRUE(solved_yet);
  EXPECT_GT(strm_rows, unsolved_first);
  EXPECT_GT(rrtstar_rows, 0) << "the seed was skipped";
  // With no budget past the initial plan the same case has no plan: skipped, and counted.
  std::vector<std::string> no_budget = hard;
  no_budget.back() = "0";
  ASSERT_EQ(strm::testing::runCli(no_budget, &out, &err), 0) << err;
  EXPECT_NE(out.find("seed 1 skipped"), std::string::npos) << out;
  EXPECT_NE(out.find("seeds: 1, skipped 1 (no strm plan within --strm-budget: 1)"),
            std::string::npos)
      << out;
}

TEST(Baselines, UnknownPlannerIsAnInputError) {
  EXPECT_THROW(validatePlanner("rrt"), core::InputError);
  EXPECT_NO_THROW(validatePlanner("bitstar"));
  std::string err;
  EXPECT_EQ(strm::testing::runCli({"baseline", "--planners", "rrtstar,prm"}, nullptr, &err), 2);
  EXPECT_NE(err.find("unknown planner 'prm'"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
}

TEST(Baselines, BadNumbersAreRefusedBeforeAnyWork) {
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"baseline", "--budget", "0"},
        std::vector<std::string>{"baseline", "--budget", "nan"},
        std::vector<std::string>{"baseline", "--seeds", "1,2.5"},
        std::vector<std::string>{"baseline", "--time-weight", "-1"},
        std::vector<std::string>{"baseline", "--append"},
        std::vector<std::string>{"baseline", "--scenario", "moon"}}) {
    std::string err;
    EXPECT_EQ(strm::testing::runCli(bad, nullptr, &err), 2) << bad[1];
    EXPECT_FALSE(err.empty());
  }
}

}  // namespace
}  // namespace strm::experiments::baselines
