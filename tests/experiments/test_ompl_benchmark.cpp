// strm inside OMPL (experiments/baselines/strm_planner.hpp, ompl_benchmark.hpp): StrmPlanner
// answers the initial query with strm's own plan and cost, honours the termination condition
// between cycles, and `strm baseline --ompl-log` writes a benchmark log that an independent
// parser, written from OMPL's documented log grammar (doc/markdown/benchmark.md, "The benchmark
// logfile format"), reads back.
#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/baselines/baseline.hpp"
#include "experiments/baselines/strm_planner.hpp"
#include "experiments/families.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/nav2d_initial_plan.hpp"
#include "tests/support/temp_dir.hpp"
#include "variants/registry.hpp"

namespace strm::experiments::baselines {
namespace {

namespace ob = ompl::base;

bool relClose(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({1.0, std::abs(a), std::abs(b)});
}

/// nav2d seed 1: the family's model, the scenario, strm's initial plan and the problem of the
/// baselines around its last configuration q*, made once.
class StrmPlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const testing::Nav2dInitialPlan& c = testing::nav2dInitialPlan();
    model_ = &c.model;
    scenario_ = c.scenario.get();
    plan_ = &c.plan;
  }

  BaselineQuery query() const {
    BaselineQuery q;
    q.env = &scenario_->planningEnvironment();
    q.model = model_;
    q.landmarks = scenario_->landmarks();
    q.start = scenario_->start();
    q.goal = plan_->path.back().q;
    return q;
  }
  /// The problem definition of the baselines (learned objective), start at `start_tau`.
  ob::ProblemDefinitionPtr problemDefinition(const TimedProblem& p, double start_tau = 0.0) const {
    auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    ob::ScopedState<> s0(p.si);
    fromTimedPoint({p.start.q, start_tau}, s0.get());
    pdef->addStartState(s0);
    pdef->setGoal(p.goal_region);
    pdef->setOptimizationObjective(std::make_shared<LearnedCostObjective>(p.si, p.cost));
    return pdef;
  }
  std::shared_ptr<StrmPlanner> planner(const TimedProblem& p) const {
    return std::make_shared<StrmPlanner>(p.si, *scenario_, *model_, variants::namedVariant("full"),
                                         family("nav2d").planner, 1);
  }

  static const core::TaskModel* model_;
  static const core::Scenario* scenario_;
  static const StrmPlan* plan_;
};
const core::TaskModel* StrmPlannerTest::model_ = nullptr;
const core::Scenario* StrmPlannerTest::scenario_ = nullptr;
const StrmPlan* StrmPlannerTest::plan_ = nullptr;

TEST_F(StrmPlannerTest, AnswersTheInitialQueryWithStrmsOwnPlanEvenWhenTimeIsUpAtOnce) {
  ASSERT_TRUE(plan_->found);
  const TimedProblem p = makeTimedProblem(query(), BaselineSettings{});
  const ob::ProblemDefinitionPtr pdef = problemDefinition(p);
  const auto strm = planner(p);
  strm->setProblemDefinition(pdef);
  // Time is up before the start: the initial plan (roadmap + first search) is still made, and
  // no further cycle.
  EXPECT_EQ(strm->solve(ob::plannerAlwaysTerminatingCondition()),
            ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(strm->plans().size(), 1u);
  EXPECT_EQ(strm->bestPlan(), 0);
  EXPECT_DOUBLE_EQ(strm->plans().front().cost, plan_->cost);  // the trial's first plan
  ASSERT_TRUE(pdef->hasExactSolution());
  const ob::PlannerSolution solution = pdef->getSolutions().front();
  EXPECT_EQ(solution.plannerName_, "strm");
  EXPECT_NE(solution.opt_, nullptr);  // costed by the problem's objective
  EXPECT_FALSE(solution.optimized_);  // whose threshold (-1) no path meets
  EXPECT_TRUE(relClose(solution.cost_.value(), plan_->cost, 1e-6))
      << solution.cost_.value() << " vs " << plan_->cost;
  const auto* geo = dynamic_cast<const ompl::geometric::PathGeometric*>(solution.path_.get());
  ASSERT_NE(geo, nullptr);
  const std::vector<TimedPoint> path = timedPath(*geo, 2);
  ASSERT_EQ(path.size(), plan_->path.size());
  const PathCheck check =
      checkPath(*p.cost, path, p.start, p.goal, p.goal_radius, p.time_weight, 1e-6);
  EXPECT_TRUE(check.valid) << check.reason;
  EXPECT_TRUE(relClose(check.cost, plan_->cost, 1e-6));
  EXPECT_TRUE(geo->check());  // OMPL's own validity check of every state and motion

  ob::PlannerData data(p.si);
  strm->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), path.size());
  EXPECT_EQ(data.numEdges(), path.size() - 1);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.properties["cycles INTEGER"], "1");
  EXPECT_TRUE(relClose(std::stod(data.properties["strm cost REAL"]), plan_->cost, 1e-12));
}

TEST_F(StrmPlannerTest, FurtherCyclesRunWhileTheConditionAllowsAndOnlyImprove) {
  const TimedProblem p = makeTimedProblem(query(), BaselineSettings{});
  const ob::ProblemDefinitionPtr pdef = problemDefinition(p);
  const auto strm = planner(p);
  strm->setProblemDefinition(pdef);
  // A condition that allows exactly three more cycles (it is asked once before each).
  int asked = 0;
  const ob::PlannerTerminationCondition three([&] { return ++asked > 3; });
  EXPECT_EQ(strm->solve(three), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(strm->plans().size(), 4u);
  // A second call continues the same roadmap: two more cycles.
  asked = 1;
  EXPECT_EQ(strm->solve(three), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(strm->plans().size(), 6u);
  // The problem's best solution is the cheapest plan that reaches the goal.
  double best = INFINITY;
  for (const StrmPlan& plan : strm->plans())
    if (plan.found && (plan.path.back().q - p.goal.q).norm() <= p.goal_radius + 1e-9)
      best = std::min(best, plan.objective_cost);
  ASSERT_GE(strm->bestPlan(), 0);
  EXPECT_TRUE(relClose(strm->plans()[strm->bestPlan()].objective_cost, best, 1e-12));
  EXPECT_TRUE(relClose(pdef->getSolutions().front().cost_.value(), best, 1e-9));
  // clear() starts over: the same initial plan again.
  strm->clear();
  pdef->clearSolutionPaths();
  EXPECT_TRUE(strm->plans().empty());
  EXPECT_EQ(strm->solve(ob::plannerAlwaysTerminatingCondition()),
            ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(strm->plans().size(), 1u);
  EXPECT_DOUBLE_EQ(strm->plans().front().cost, plan_->cost);
}

TEST_F(StrmPlannerTest, APlanToAnotherGoalIsNoSolution) {
  BaselineQuery q = query();
  q.goal = q.start;  // a goal strm never ends at
  const TimedProblem p = makeTimedProblem(q, BaselineSettings{});
  const ob::ProblemDefinitionPtr pdef = problemDefinition(p);
  const auto strm = planner(p);
  strm->setProblemDefinition(pdef);
  EXPECT_EQ(strm->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(pdef->hasSolution());
  ASSERT_EQ(strm->plans().size(), 1u);
  EXPECT_TRUE(strm->plans().front().found);
  ob::PlannerData data(p.si);
  strm->getPlannerData(data);
  EXPECT_EQ(data.properties["plans to other goals INTEGER"], "1");
}

TEST_F(StrmPlannerTest, AStartAfterTaskTimeZeroIsAnInvalidStart) {
  const TimedProblem p = makeTimedProblem(query(), BaselineSettings{});
  const auto strm = planner(p);
  strm->setProblemDefinition(problemDefinition(p, 1.0));
  EXPECT_EQ(strm->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::INVALID_START);
  EXPECT_TRUE(strm->plans().empty());
}

TEST_F(StrmPlannerTest, ASpaceThatIsNotTheTimeSpaceIsRefused) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  EXPECT_THROW(StrmPlanner(si, *scenario_, *model_, variants::namedVariant("full"),
                           family("nav2d").planner, 1),
               ompl::Exception);
}

TEST_F(StrmPlannerTest, StandsNextToAnOmplPlannerInAUsersOwnBenchmark) {
  // The snippet of results/baselines/README.md, with a short request.
  const Family& fam = family("nav2d");
  const core::Vec q_star = plan_->path.back().q;
  auto cost =
      std::make_shared<const TimedCost>(scenario_->planningEnvironment(), *model_,
                                        scenario_->landmarks(), fam.planner.quadrature_points);
  const double w = defaultTimeWeight(*model_);
  auto si = makeTimeSpace(cost, w);
  ompl::geometric::SimpleSetup ss(si);
  ob::ScopedState<> start(si);
  fromTimedPoint({scenario_->start(), 0.0}, start.get());
  ss.setStartState(start);
  ss.setGoal(std::make_shared<TimedGoalRegion>(si, q_star, model_->states(), 0.01, w));
  ss.setOptimizationObjective(std::make_shared<LearnedCostObjective>(si, cost));
  ompl::tools::Benchmark b(ss, "mine");
  b.addPlanner(std::make_shared<StrmPlanner>(si, *scenario_, *model_,
                                             variants::namedVariant("full"), fam.planner, 1));
  b.addPlanner(std::make_shared<ompl::geometric::RRTstar>(si));
  ompl::tools::Benchmark::Request request(0.3, 4096.0, 1);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  b.benchmark(request);
  const auto& planners = b.getRecordedExperimentData().planners;
  ASSERT_EQ(planners.size(), 2u);
  EXPECT_EQ(planners[0].name, "geometric_strm");
  ASSERT_EQ(planners[0].runs.size(), 1u);
  EXPECT_EQ(planners[0].runs[0].at("solved BOOLEAN"), "1");
  // The run's first plan is the trial's; later cycles within the request's time may only improve
  // on it (how many run depends on the machine's speed).
  const auto& run = planners[0].runs[0];
  EXPECT_TRUE(relClose(std::stod(run.at("initial cost REAL")), plan_->cost, 1e-6));
  EXPECT_LE(std::stod(run.at("best cost REAL")), plan_->cost * (1.0 + 1e-6));
}

// ---- The benchmark log, read back by a parser of OMPL's documented grammar.

struct LogPlanner {
  std::string name;
  std::map<std::string, std::string> common;
  std::vector<std::string> properties;  ///< "name TYPE", in the log's order
  std::vector<std::map<std::string, std::string>> runs;
  std::vector<std::string> progress_properties;
  std::vector<std::vector<std::vector<std::string>>> progress;  ///< run -> time point -> values
};
struct Log {
  std::string version_line, experiment;
  std::map<std::string, std::string> experiment_properties;
  double time_limit = 0.0;
  int runs_per_planner = -1;
  std::vector<LogPlanner> planners;
};

/// Reads a leading integer and checks the rest of the line is `rest`.
int countLine(std::istream& in, const std::string& rest) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("log ends before '" + rest + "'");
  std::size_t used = 0;
  const int n = std::stoi(line, &used);
  if (line.substr(used) != rest) throw std::runtime_error("expected '" + rest + "': " + line);
  return n;
}
std::string prefixed(std::istream& in, const std::string& prefix) {
  std::string line;
  if (!std::getline(in, line) || line.rfind(prefix, 0) != 0)
    throw std::runtime_error("expected a line starting '" + prefix + "': " + line);
  return line.substr(prefix.size());
}
void multiLine(std::istream& in) {
  std::string line;
  std::getline(in, line);
  if (line != "<<<|") throw std::runtime_error("expected <<<|: " + line);
  while (std::getline(in, line) && line != "|>>>") {
  }
  if (line != "|>>>") throw std::runtime_error("unterminated <<<| block");
}
std::vector<std::string> split(const std::string& text, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t next; (next = text.find(sep, at)) != std::string::npos; at = next + sep.size())
    out.push_back(text.substr(at, next - at));
  if (at != text.size()) out.push_back(text.substr(at));  // a missing trailing separator
  return out;
}

Log parseLog(std::istream& in) {
  Log log;
  std::getline(in, log.version_line);  // library_name " version " version_number
  log.experiment = prefixed(in, "Experiment ");
  const int nprops = countLine(in, " experiment properties");
  for (int i = 0; i < nprops; ++i) {
    std::string line;
    std::getline(in, line);
    const std::size_t eq = line.find(" = ");
    log.experiment_properties[line.substr(0, eq)] = line.substr(eq + 3);
  }
  prefixed(in, "Running on ");
  prefixed(in, "Starting at ");
  multiLine(in);                        // setup
  if (in.peek() == '<') multiLine(in);  // cpuinfo
  countLine(in, " is the random seed");
  log.time_limit = std::stod(prefixed(in, ""));  // float " seconds per run"
  std::string line;
  std::getline(in, line);  // float " MB per run"
  if (line.find(" MB per run") == std::string::npos) throw std::runtime_error("memory: " + line);
  std::getline(in, line);
  if (line.find(" runs per planner") != std::string::npos) {
    log.runs_per_planner = std::stoi(line);
    std::getline(in, line);
  }
  if (line.find(" seconds spent to collect the data") == std::string::npos)
    throw std::runtime_error("total time: " + line);
  std::getline(in, line);
  int nplanners = 0;
  if (line.find(" enum type") != std::string::npos) {
    const int nenums = std::stoi(line);
    for (int i = 0; i < nenums; ++i) std::getline(in, line);  // name|value|value...
    nplanners = countLine(in, " planners");
  } else {
    std::istringstream(line) >> nplanners;
  }
  for (int k = 0; k < nplanners; ++k) {
    LogPlanner p;
    std::getline(in, p.name);
    const int ncommon = countLine(in, " common properties");
    for (int i = 0; i < ncommon; ++i) {
      std::getline(in, line);
      const std::size_t eq = line.find(" = ");
      p.common[line.substr(0, eq)] = eq == std::string::npos ? "" : line.substr(eq + 3);
    }
    const int nrun_props = countLine(in, " properties for each run");
    for (int i = 0; i < nrun_props; ++i) {
      std::getline(in, line);
      p.properties.push_back(line);
    }
    const int nruns = countLine(in, " runs");
    for (int r = 0; r < nruns; ++r) {
      std::getline(in, line);
      const std::vector<std::string> values = split(line, "; ");
      if (static_cast<int>(values.size()) != nrun_props)
        throw std::runtime_error(p.name + " run " + std::to_string(r) + ": " +
                                 std::to_string(values.size()) + " values for " +
                                 std::to_string(nrun_props) + " properties");
      std::map<std::string, std::string> run;
      for (int i = 0; i < nrun_props; ++i) run[p.properties[i]] = values[i];
      p.runs.push_back(run);
    }
    std::getline(in, line);
    if (line != ".") {  // int " progress properties for each run"
      const int nprog = std::stoi(line);
      for (int i = 0; i < nprog; ++i) {
        std::getline(in, line);
        p.progress_properties.push_back(line);
      }
      const int nprog_runs = countLine(in, " runs");
      for (int r = 0; r < nprog_runs; ++r) {
        std::getline(in, line);
        std::vector<std::vector<std::string>> points;
        for (const std::string& point : split(line, ";")) {
          std::vector<std::string> values = split(point, ",");
          if (static_cast<int>(values.size()) != nprog)
            throw std::runtime_error(p.name + ": a progress point of " +
                                     std::to_string(values.size()) + " values");
          points.push_back(values);
        }
        p.progress.push_back(points);
      }
      std::getline(in, line);
    }
    if (line != ".") throw std::runtime_error(p.name + ": expected '.', got " + line);
    log.planners.push_back(p);
  }
  return log;
}

/// The number after `key` in `text` (e.g. "strm's own cost 1244.3").
double numberAfter(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return NAN;
  return std::stod(text.substr(at + key.size()));
}

TEST(OmplBenchmarkLog, HoldsStrmAndTheOmplPlannersWithTheLearnedCost) {
  strm::testing::TempDir dir;
  const std::string path = dir.file("nav2d.log");
  std::string out, err;
  ASSERT_EQ(strm::testing::runCli(
                {"baseline", "--scenario", "nav2d", "--seed", "1", "--planners", "rrtstar",
                 "--budget", "0.5", "--strm-budget", "0", "--ompl-log", path, "--ompl-runs", "2"},
                &out, &err),
            0)
      << err;
  const double strm_reported = numberAfter(out, "strm's own cost ");
  ASSERT_TRUE(std::isfinite(strm_reported)) << out;

  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  Log log;
  ASSERT_NO_THROW(log = parseLog(in));
  EXPECT_EQ(log.version_line.rfind("OMPL version 1.5", 0), 0u) << log.version_line;
  EXPECT_EQ(log.experiment, "strm_baseline_nav2d_seed1");
  EXPECT_EQ(log.experiment_properties["scenario_seed INTEGER"], "1");
  EXPECT_EQ(log.time_limit, 0.5);
  EXPECT_EQ(log.runs_per_planner, 2);
  ASSERT_EQ(log.planners.size(), 2u);
  EXPECT_EQ(log.planners[0].name, "geometric_strm");
  EXPECT_EQ(log.planners[1].name, "geometric_RRTstar");

  for (const LogPlanner& p : log.planners) {
    SCOPED_TRACE(p.name);
    EXPECT_EQ(p.runs.size(), 2u);
    // Typed property names (name, then one of OMPL's types).
    for (const std::string& prop : p.properties) {
      const std::string type = prop.substr(prop.rfind(' ') + 1);
      EXPECT_TRUE(type == "REAL" || type == "INTEGER" || type == "BOOLEAN" || type == "ENUM")
          << prop;
    }
    for (const char* wanted : {"time REAL", "solved BOOLEAN", "status ENUM", "best valid cost REAL",
                               "rejected paths INTEGER", "graph states INTEGER"})
      EXPECT_NE(std::find(p.properties.begin(), p.properties.end(), wanted), p.properties.end())
          << wanted;
    // Progress data: "time REAL" and "best cost" among the names, one row per run.
    EXPECT_NE(std::find(p.progress_properties.begin(), p.progress_properties.end(), "time REAL"),
              p.progress_properties.end());
    EXPECT_NE(
        std::find(p.progress_properties.begin(), p.progress_properties.end(), "best cost REAL"),
        p.progress_properties.end());
    EXPECT_EQ(p.progress.size(), 2u);
    for (const auto& run : p.runs) {
      if (run.at("solved BOOLEAN") != "1") continue;
      // The reported solution, if it passes the check, is one of the run's checked solutions.
      const double cost = std::stod(run.at("solution cost REAL"));
      const double valid = std::stod(run.at("best valid cost REAL"));
      if (run.at("correct solution BOOLEAN") == "1") {
        EXPECT_LE(valid, cost * (1 + 1e-12));
      }
    }
  }

  // strm: every run solved, on its own cost, its first plan the one the CSV run reported.
  const LogPlanner& strm = log.planners[0];
  EXPECT_EQ(strm.common.at("seed"), "1");
  for (const auto& run : strm.runs) {
    EXPECT_EQ(run.at("solved BOOLEAN"), "1");
    EXPECT_EQ(run.at("approximate solution BOOLEAN"), "0");
    EXPECT_EQ(run.at("correct solution BOOLEAN"), "1");
    EXPECT_EQ(run.at("rejected paths INTEGER"), "0");
    const double cost = std::stod(run.at("solution cost REAL"));
    ASSERT_TRUE(std::isfinite(cost));
    EXPECT_TRUE(relClose(cost, std::stod(run.at("strm cost REAL")), 1e-6))
        << cost << " vs " << run.at("strm cost REAL");
    EXPECT_TRUE(relClose(cost, std::stod(run.at("best valid cost REAL")), 1e-12));
    const double initial = std::stod(run.at("initial cost REAL"));
    EXPECT_TRUE(relClose(initial, strm_reported, 1e-5)) << initial << " vs " << strm_reported;
    EXPECT_LE(cost, initial * (1 + 1e-6));
    EXPECT_GE(std::stoi(run.at("cycles INTEGER")), 1);
  }
  // Its progress rows: best cost never rises.
  const auto& names = strm.progress_properties;
  const std::size_t best_at =
      std::find(names.begin(), names.end(), "best cost REAL") - names.begin();
  for (const auto& run : strm.progress) {
    double previous = INFINITY;
    for (const auto& point : run) {
      const double c = std::stod(point[best_at]);
      EXPECT_LE(c, previous);
      previous = c;
    }
  }
}

TEST(OmplBenchmarkLog, AnUnwritableLogIsRefusedBeforeAnyWork) {
  strm::testing::TempDir dir;
  const std::string blocker = dir.write("file.txt", "keep");
  for (const std::string& bad :
       {dir.file("no/such/folder/x.log"), blocker + "/x.log", dir.path().string()}) {
    SCOPED_TRACE(bad);
    std::string out, err;
    EXPECT_EQ(strm::testing::runCli({"baseline", "--seed", "1", "--planners", "rrtstar", "--budget",
                                     "0.1", "--ompl-log", bad},
                                    &out, &err),
              2);
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    EXPECT_EQ(err.rfind("strm baseline: --ompl-log ", 0), 0u) << err;
    EXPECT_EQ(out, "");  // refused before any planning
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);  // only file.txt
}

TEST(OmplBenchmarkLog, SeveralSeedsNeedASeedPlaceholder) {
  strm::testing::TempDir dir;
  std::string err;
  EXPECT_EQ(strm::testing::runCli({"baseline", "--seeds", "1,2", "--ompl-log", dir.file("x.log")},
                                  nullptr, &err),
            2);
  EXPECT_NE(err.find("{seed}"), std::string::npos) << err;
  EXPECT_EQ(strm::testing::runCli({"baseline", "--ompl-runs", "0", "--ompl-log", dir.file("x.log")},
                                  nullptr, &err),
            2);
  EXPECT_NE(err.find("--ompl-runs"), std::string::npos) << err;
}

}  // namespace
}  // namespace strm::experiments::baselines
