#pragma once
// Runs a strm command in-process as a user would run it, capturing what it prints.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiments/cli/commands.hpp"

namespace strm::testing {

/// `args` without the leading "strm"; returns the exit code, and stdout/stderr if asked. The
/// variant names refer to `registry`'s policies (strm's own by default; a test may extend it).
inline int runCli(std::vector<std::string> args, std::string* out = nullptr,
                  std::string* err = nullptr,
                  const variants::Registry& registry = variants::registry()) {
  args.insert(args.begin(), "strm");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const int rc = cli::run(static_cast<int>(argv.size()), argv.data(), registry);
  const std::string e = ::testing::internal::GetCapturedStderr();
  const std::string o = ::testing::internal::GetCapturedStdout();
  if (err) *err = e;
  if (out) *out = o;
  return rc;
}

}  // namespace strm::testing
