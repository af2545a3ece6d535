// Faults against a running `strm sweep` (the binary, as a child process): SIGKILL at 20 seeded
// random moments with a resume after each, SIGTERM, and a file-size limit. Each ends with every
// trial exactly once and rows equal to an uninterrupted run's except the wall-time columns.
// ctest-labels: faults
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "core/json_io.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/schema.hpp"
#include "tests/support/temp_dir.hpp"

namespace strm::experiments {
namespace {

// 6 fixed-clock nav2d trials on one search thread (every row repeats), 12 time steps so the model
// is learned fast: the test runs strm many times.
const char* kSpec = R"({"name": "faults", "scenario": "nav2d", "seeds": [1, 2, 3],
  "variants": ["full-serial", {"name": "open", "search": "bidijkstra", "loop": "open-loop"}],
  "params": {"n0": 200, "clock": "fixed", "fixed_period_ms": 250, "time_cap_s": 30,
             "states": 12}})";

struct Child {
  pid_t pid = -1;
  std::string err_path;
};

/// Starts `strm sweep SPEC --output DIR --quiet`, stderr into a file; `fsize` > 0 sets
/// RLIMIT_FSIZE (with SIGXFSZ ignored, so a write past it fails with EFBIG).
Child start(const std::string& spec, const std::string& out, const std::string& err,
            rlim_t fsize = 0) {
  const std::string strm = std::string(STRM_BINARY_DIR) + "/strm";
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* e = std::fopen(err.c_str(), "w");
    if (e) ::dup2(::fileno(e), 2);
    if (std::FILE* o = std::fopen("/dev/null", "w")) ::dup2(::fileno(o), 1);
    if (fsize > 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{fsize, fsize};
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    ::execl(strm.c_str(), strm.c_str(), "sweep", spec.c_str(), "--output", out.c_str(), "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return {pid, err};
}

/// Exit code, or 128 + signal.
int wait(const Child& c) {
  int status = 0;
  ::waitpid(c.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read(const std::string& path) { return core::json_io::readFile(path); }

/// A run folder's rows with every wall-time column blanked.
std::string rowsWithoutWallTimes(const std::string& folder) {
  static const std::set<std::string> wall(experiments::kWallTimeColumns.begin(),
                                          experiments::kWallTimeColumns.end());
  std::string out;
  for (const char* f : {"trials.csv", "cycles.csv"}) {
    std::istringstream in(read(folder + "/" + f));
    std::string line;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
      const auto cells = *splitCsv(line);
      if (header.empty()) header = cells;
      for (std::size_t i = 0; i < cells.size(); ++i)
        out += (i ? "," : "") + (wall.count(header.at(i)) ? std::string() : cells[i]);
      out += "\n";
    }
  }
  return out;
}

/// The uninterrupted run every fault is compared with, made once for the suite.
class SweepFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new testing::TempDir;
    spec_ = shared_->write("faults.json", kSpec);
    const auto t0 = std::chrono::steady_clock::now();
    ref_code_ = wait(start(spec_, shared_->file("ref"), shared_->file("ref.err")));
    ref_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (ref_code_ == 0) reference_ = rowsWithoutWallTimes(shared_->file("ref"));
    learn_s_ =
        1e-3 *
        nlohmann::json::parse(read(shared_->file("ref/meta.json")))["learn_ms"].get<double>();
  }
  static void TearDownTestSuite() { delete shared_; }
  void SetUp() override { ASSERT_EQ(ref_code_, 0) << read(shared_->file("ref.err")); }

  testing::TempDir dir_;
  static inline testing::TempDir* shared_ = nullptr;
  static inline std::string spec_, reference_;
  static inline double ref_seconds_ = 0, learn_s_ = 0;
  static inline int ref_code_ = -1;
};

TEST_F(SweepFaults, SigkillAtTwentySeededMomentsThenResumeGivesTheUninterruptedRows) {
  std::mt19937 rng(20141014);
  const std::string run = dir_.file("run");
  // A moment within the run that starts: learning, then the trials still to run.
  const double learn_s = learn_s_;
  const auto moment = [&] {
    int left = 6;
    if (std::filesystem::exists(run + "/trials.csv")) {
      std::istringstream in(read(run + "/trials.csv"));
      std::string line;
      std::getline(in, line);
      while (std::getline(in, line)) --left;
    }
    const double span = learn_s + std::max(0.0, ref_seconds_ - learn_s) * left / 6.0;
    return std::uniform_real_distribution<double>(0.0, span)(rng);
  };
  // Each moment kills a run in progress: a run that finishes first is checked, and the folder
  // starts over, so the 20 kills fall all along a sweep (learning, trials, writes, summary).
  int killed = 0, completed = 0;
  for (int attempt = 0; killed < 20 && attempt < 100; ++attempt) {
    const Child c = start(spec_, run, dir_.file("kill.err"));
    std::this_thread::sleep_for(std::chrono::duration<double>(moment()));
    ::kill(c.pid, SIGKILL);
    const int code = wait(c);
    if (code == 128 + SIGKILL) {
      ++killed;
      continue;
    }
    ASSERT_EQ(code, 0) << read(dir_.file("kill.err"));  // finished before the kill: never an error
    ++completed;
    EXPECT_EQ(rowsWithoutWallTimes(run), reference_);
    std::filesystem::remove_all(run);
  }
  ASSERT_EQ(killed, 20);
  std::printf("20 runs killed by SIGKILL (uninterrupted run %.1f s), %d finished first\n",
              ref_seconds_, completed);
  ASSERT_EQ(wait(start(spec_, run, dir_.file("last.err"))), 0) << read(dir_.file("last.err"));
  EXPECT_EQ(rowsWithoutWallTimes(run), reference_);
  EXPECT_EQ(lockHolder(run), 0);
}

TEST_F(SweepFaults, SigtermEndsTheSweepCleanlyAndTheRunResumes) {
  const std::string run = dir_.file("run");
  const Child c = start(spec_, run, dir_.file("term.err"));
  int status = 0;
  while (!std::filesystem::exists(run + "/meta.json"))  // the model is learned: trials begin
    ASSERT_EQ(::waitpid(c.pid, &status, WNOHANG), 0) << read(dir_.file("term.err"));
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(wait(c), 128 + SIGTERM);
  const std::string err = read(dir_.file("term.err"));
  EXPECT_NE(err.find("strm sweep: stopped by SIGTERM"), std::string::npos) << err;
  EXPECT_EQ(lockHolder(run), 0);
  EXPECT_EQ(read(run + "/lock"), "");  // released cleanly, not left to be taken over
  ASSERT_EQ(wait(start(spec_, run, dir_.file("resume.err"))), 0) << read(dir_.file("resume.err"));
  EXPECT_EQ(rowsWithoutWallTimes(run), reference_);
}

TEST_F(SweepFaults, AFileSizeLimitGivesAOneLineErrorAndNoDamagedRow) {
  const std::string run = dir_.file("run");
  const auto limit =
      static_cast<rlim_t>(std::filesystem::file_size(shared_->file("ref/cycles.csv")) / 2);
  EXPECT_EQ(wait(start(spec_, run, dir_.file("fsize.err"), limit)), 2);
  const std::string err = read(dir_.file("fsize.err"));
  EXPECT_NE(err.find("cycles.csv: write failed (File too large)"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;  // one line
  // The files end with a complete row, and hold no row of the trial that failed.
  for (const char* f : {"trials.csv", "cycles.csv"}) {
    const std::string text = read(run + "/" + f);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << f;
  }
  const Spec spec = parseSpec(kSpec, "faults.json", "faults");
  const FolderRows rows = readFolderRows(run, spec, Shard{});
  EXPECT_EQ(rows.cut_lines, 0);
  EXPECT_EQ(rows.unfinished_cycle_rows, 0);
  EXPECT_LT(rows.done.size(), 6u);
  ASSERT_EQ(wait(start(spec_, run, dir_.file("resume.err"))), 0) << read(dir_.file("resume.err"));
  EXPECT_EQ(rowsWithoutWallTimes(run), reference_);
}

}  // namespace
}  // namespace strm::experiments
