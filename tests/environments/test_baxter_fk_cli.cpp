// strm fk --robot baxter, run in-process as a user would run it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/cli.hpp"

namespace strm {
namespace {

using testing::runCli;

TEST(StrmFk, PrintsTheHandAndSpoonTipPosesAtZero) {
  std::string out;
  ASSERT_EQ(runCli({"fk", "--robot", "baxter", "--q", "0,0,0,0,0,0,0"}, &out), 0);
  EXPECT_NE(out.find("hand  position 0.797"), std::string::npos) << out;
  EXPECT_NE(out.find("0.992"), std::string::npos) << out;
  EXPECT_NE(out.find("tip"), std::string::npos) << out;
  EXPECT_NE(out.find("quaternion(x,y,z,w) -0.270"), std::string::npos) << out;
}

TEST(StrmFk, BadConfigurationsGiveAOneLineErrorAndANonZeroExit) {
  struct Case {
    std::vector<std::string> args;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {{"fk", "--robot", "baxter", "--q", "0,0,0"}, "needs 7 joint angles, got 3"},
      {{"fk", "--robot", "baxter", "--q", "0,0,0,0,0,0,0,0"}, "needs 7 joint angles, got 8"},
      {{"fk", "--robot", "baxter", "--q", "0,0,nan,0,0,0,0"}, "--q"},
      {{"fk", "--robot", "baxter", "--q", "0,0,0,x,0,0,0"}, "--q"},
      {{"fk", "--robot", "baxter", "--q", "0,2.0,0,0,0,0,0"}, "joint s1 = 2 is outside its limits"},
      {{"fk", "--robot", "baxter", "--q", "0,0,0,-0.5,0,0,0"}, "joint e1"},
      {{"fk", "--robot", "pr2", "--q", "0,0,0,0,0,0,0"}, "unknown --robot"},
      {{"fk", "--robot", "baxter"}, "q"},
      {{"fk", "--robot", "baxter", "--arm", "middle", "--q", "0,0,0,0,0,0,0"}, "--arm"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_NE(runCli(c.args, nullptr, &err), 0) << c.args.back();
    EXPECT_NE(err.find(c.expected), std::string::npos) << "stderr: " << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  }
}

}  // namespace
}  // namespace strm
