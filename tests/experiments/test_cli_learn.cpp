// strm learn (and run --trace), run in-process as a user would run it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/task_model.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/hmm_data.hpp"
#include "tests/support/temp_dir.hpp"

namespace strm {
namespace {

using testing::runCli;

std::string writeDemos(const testing::TempDir& dir) {
  testing::KnownHmm h;
  h.means = {core::Vec::Zero(2), core::Vec::Ones(2), core::Vec::Constant(2, 2.0)};
  h.covs.assign(3, core::Mat::Identity(2, 2) * 0.01);
  h.durations = {6, 6, 6};
  core::Rng rng(1);
  const core::DemoSet set = testing::sampleDemos(h, 5, rng);
  core::saveDemoSet(set, dir.file("demos.json"));
  return dir.file("demos.json");
}

TEST(StrmLearn, WritesALoadableModelFromADemonstrationsFile) {
  testing::TempDir dir;
  const std::string demos = writeDemos(dir);
  ASSERT_EQ(runCli({"learn", "--demos", demos, "--states", "3", "--out", dir.file("m.json")}), 0);
  const core::TaskModel m = core::TaskModel::load(dir.file("m.json"));
  EXPECT_EQ(m.states(), 3);
  EXPECT_LT((m.mean(2) - core::Vec::Constant(2, 2.0)).norm(), 0.1);
}

TEST(StrmLearn, BadInputGivesAnErrorAndANonZeroExit) {
  testing::TempDir dir;
  const std::string demos = writeDemos(dir);
  const std::string bad_json = dir.write("bad.json", "{ not json");
  const std::string one_demo = dir.write(
      "one.json",
      R"({"format":"strm-demos","version":1,"robot":"p","dt":0.1,"config_dim":1,"point_dim":1,
          "features":{"config":true,"landmarks":[]},
          "demonstrations":[{"landmarks":[],"configurations":[[0],[1]],"points":[[0],[1]]}]})");
  struct Case {
    std::vector<std::string> args;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {{"learn", "--demos", bad_json, "--out", dir.file("o.json")}, "invalid JSON"},
      {{"learn", "--demos", one_demo, "--out", dir.file("o.json")}, "at least two"},
      {{"learn", "--demos", dir.file("missing.json"), "--out", dir.file("o.json")}, "cannot open"},
      {{"learn", "--demos", demos, "--states", "500", "--out", dir.file("o.json")}, "frames"},
      {{"learn", "--demos", demos, "--states", "x", "--out", dir.file("o.json")}, "integer"},
      {{"learn", "--demos", demos, "--shrinkage", "nan", "--out", dir.file("o.json")}, "number"},
      {{"learn", "--demos", demos, "--shrinkage", "0", "--out", dir.file("o.json")}, "shrinkage"},
      {{"learn", "--demos", demos}, "--out"},
      {{"learn", "--demos", demos, "--out", dir.file("o.json"), "--bogus", "1"}, "unknown option"},
      {{"nonsense"}, "unknown command"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(runCli(c.args, nullptr, &err), 2) << c.args.back();
    EXPECT_NE(err.find(c.expected), std::string::npos) << "got: " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.json")));
}

TEST(StrmLearn, LearnsAFamilysOwnDemonstrationsWithItsSettings) {
  testing::TempDir dir;
  ASSERT_EQ(runCli({"learn", "--task", "baxter", "--out", dir.file("m.json"), "--save-demos",
                    dir.file("d.json")}),
            0);
  const core::TaskModel m = core::TaskModel::load(dir.file("m.json"));
  EXPECT_EQ(m.states(), 24);      // the baxter family's S, not the command's default 20
  EXPECT_EQ(m.featureDim(), 10);  // 7 joints + spoon tip - bowl
  const core::DemoSet demos = core::loadDemoSet(dir.file("d.json"));
  EXPECT_EQ(demos.robot, "baxter");
  EXPECT_EQ(demos.demos.size(), 11u);
  // The saved demonstrations, learned from the file with the same settings, give the same model.
  ASSERT_EQ(runCli({"learn", "--demos", dir.file("d.json"), "--states", "24", "--shrinkage", "1e-3",
                    "--out", dir.file("again.json")}),
            0);
  const core::TaskModel again = core::TaskModel::load(dir.file("again.json"));
  for (int s = 0; s < m.states(); ++s) EXPECT_LT((m.mean(s) - again.mean(s)).norm(), 1e-9);
  std::string err;
  EXPECT_EQ(runCli({"learn", "--task", "mars", "--out", dir.file("x.json")}, nullptr, &err), 2);
  EXPECT_NE(err.find("mars"), std::string::npos) << err;
  EXPECT_EQ(runCli({"learn", "--task", "nav2d", "--demos", dir.file("d.json"), "--out",
                    dir.file("x.json")},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find("exactly one"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

TEST(StrmRun, WritesTheExecutedTraceAsCsv) {
  testing::TempDir dir;
  std::string out;
  ASSERT_EQ(runCli({"run", "--scenario", "nav2d", "--seed", "1", "--clock", "fixed", "--variant",
                    "full-serial", "--time-cap", "3", "--trace", dir.file("t.csv")},
                   &out),
            0);
  std::ifstream in(dir.file("t.csv"));
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header.rfind("time_s,step,q0,q1,p0,p1,a0_0,a0_1", 0), 0u) << header;
  const auto fields = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',') + 1;
  };
  std::string line;
  int rows = 0;
  double last_time = -1.0;
  int last_step = 0;
  while (std::getline(in, line)) {
    ++rows;
    ASSERT_EQ(fields(line), fields(header)) << "row " << rows << ": " << line;
    std::istringstream row(line);
    double t;
    char comma;
    int step;
    row >> t >> comma >> step;
    EXPECT_GE(t, last_time) << "row " << rows;
    EXPECT_GE(step, last_step) << "row " << rows;
    last_time = t, last_step = step;
  }
  EXPECT_GT(rows, 10);
  EXPECT_LE(last_time, 3.0 + 1e-9);
  std::string err;
  EXPECT_EQ(runCli({"run", "--seed", "1", "--clock", "fixed", "--time-cap", "1", "--trace",
                    dir.file("no/such/dir/t.csv")},
                   nullptr, &err),
            2);
  EXPECT_NE(err.find("does not exist"), std::string::npos) << err;
}

TEST(StrmLearn, HelpExitsZero) { EXPECT_EQ(runCli({"learn", "--help"}), 0); }

}  // namespace
}  // namespace strm
