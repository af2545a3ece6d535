// The experiment runner end to end on small nav2d cases: every named variant builds and plans
// (bidijkstra-par's second thread among them), and a sweep resumes. Single-threaded trials are in
// test_closed_loop.cpp, outside the ThreadSanitizer run.
// ctest-labels: threads
#include "experiments/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "core/json_io.hpp"
#include "experiments/families.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/schema.hpp"
#include "experiments/trial.hpp"
#include "tests/support/nav2d_model.hpp"
#include "tests/support/temp_dir.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {
namespace {

using strm::testing::nav2dModel;

TEST(Registry, BuildsEveryNamedVariantAndEachFindsAPlanOnANav2dCase) {
  const Family& f = family("nav2d");
  for (const auto& v : variants::namedVariants()) {
    auto scenario = f.scenario(1, f.scenario_settings);
    variants::PlannerSettings settings = f.planner;
    settings.initial_samples = 800;
    auto planner = variants::makePlanner(v.spec, nav2dModel(), scenario->environment(), settings);
    ASSERT_TRUE(planner) << v.spec.name;
    core::Rng rng(1);
    planner->initialize(scenario->start(), scenario->landmarks(), rng);
    core::CycleStats stats;
    const core::Plan plan =
        planner->replan(scenario->start(), 0, scenario->landmarks(), rng, stats);
    EXPECT_TRUE(plan.found) << v.spec.name;
    EXPECT_GT(stats.settled, 0) << v.spec.name;
    if (plan.found) {
      EXPECT_EQ(plan.step.front(), 0) << v.spec.name;
      EXPECT_LT((plan.q.front() - scenario->start()).norm(), 1e-12) << v.spec.name;
      // Steps never decrease along a product path, except in the spatial-only view, where every
      // configuration carries its own argmin step (the alignment heuristic).
      if (v.spec.view != "spatial-only") {
        for (std::size_t i = 1; i < plan.step.size(); ++i) {
          EXPECT_GE(plan.step[i], plan.step[i - 1]) << v.spec.name;
        }
      }
    }
  }
}

/// Rows of a CSV file as cells (quoted fields unquoted), header first.
std::vector<std::vector<std::string>> csvRows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(*splitCsv(line));
  return rows;
}

std::size_t col(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
  const auto& h = rows.at(0);
  return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
}

TEST(Sweep, AnInterruptedSweepResumesWithEveryTrialAndItsCyclesExactlyOnce) {
  testing::TempDir dir;
  const std::string text =
      R"({"scenario": "nav2d", "seeds": [1, 2], "variants": ["no-replanning", "full"],
      "params": {"n0": 600, "clock": "fixed", "time_cap_s": 40}})";
  const Spec spec = parseSpec(text, "resume.json", "resume");
  SweepOptions opt;
  opt.progress = false;
  opt.output = dir.file("run");
  opt.max_trials = 2;  // "killed" after two trials (no-replanning, seeds 1 and 2)
  SweepReport first = runSweep(spec, opt);
  EXPECT_EQ(first.trials_run, 2);
  // An interruption in the middle of writing leaves a cut-off trial line behind, and the cycle
  // rows of the trial that was running (full, seed 2): complete rows with every column.
  auto cycles = csvRows(dir.file("run/cycles.csv"));
  ASSERT_GE(cycles.size(), 2u);
  std::vector<std::string> orphan = cycles[1];
  orphan[col(cycles, "variant")] = "full";
  orphan[col(cycles, "seed")] = "2";
  std::string orphan_line;
  for (std::size_t i = 0; i < orphan.size(); ++i) orphan_line += (i ? "," : "") + orphan[i];
  std::ofstream(dir.file("run/cycles.csv"), std::ios::app) << orphan_line << "\n";
  std::ofstream(dir.file("run/trials.csv"), std::ios::app) << "1,full,nav2d,2,1,,reach";
  opt.max_trials = -1;
  SweepReport second = runSweep(spec, opt);
  EXPECT_EQ(second.trials_skipped, 2);
  EXPECT_EQ(second.trials_run, 2);
  const auto trials = csvRows(dir.file("run/trials.csv"));
  cycles = csvRows(dir.file("run/cycles.csv"));
  std::map<std::string, int> trial_count, cycle_count;
  for (std::size_t i = 1; i < cycles.size(); ++i)
    ++cycle_count[cycles[i][col(cycles, "variant")] + "/" + cycles[i][col(cycles, "seed")]];
  int successes_full = 0;
  for (std::size_t i = 1; i < trials.size(); ++i) {
    const std::string key =
        trials[i][col(trials, "variant")] + "/" + trials[i][col(trials, "seed")];
    ++trial_count[key];
    // Each trial's cycles.csv rows are exactly its own: the orphan row of full/2 was dropped.
    EXPECT_EQ(cycle_count[key], std::stoi(trials[i][col(trials, "cycles")])) << key;
    if (trials[i][col(trials, "variant")] == "full")
      successes_full += trials[i][col(trials, "success")] == "1";
  }
  EXPECT_EQ(trial_count.size(), 4u);
  for (const auto& [key, n] : trial_count) EXPECT_EQ(n, 1) << key;
  EXPECT_EQ(cycle_count.size(), 4u);
  for (const char* f : {"trials.csv", "cycles.csv", "summary.md", "meta.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("run/") + f))) << f;
  // The summary's own success column for full, as counted from trials.csv (not the paper's).
  const std::string summary = core::json_io::readFile(dir.file("run/summary.md"));
  const std::string expected = "| full | 600 | 2 | " + std::to_string(successes_full) + "/2 (";
  EXPECT_NE(summary.find(expected), std::string::npos) << expected << "\n" << summary;
}

}  // namespace
}  // namespace strm::experiments
