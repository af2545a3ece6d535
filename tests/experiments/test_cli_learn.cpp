// strm learn, run in-process as a user would run it.
#include <gtest/gtest.h>

#include <filesystem>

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

TEST(StrmLearn, HelpExitsZero) { EXPECT_EQ(runCli({"learn", "--help"}), 0); }

}  // namespace
}  // namespace strm
