// The run folder's guarantees (results/README.md): an interrupted sweep resumes with every trial
// once, resume only into the same spec and build, one sweep per folder, damaged rows named, quoted
// variant names, shards merged into what one sweep writes, and the spec checks that keep a grid
// honest.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/json_io.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/schema.hpp"
#include "experiments/sweep.hpp"
#include "experiments/trial.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/quiet_sweep.hpp"
#include "tests/support/temp_dir.hpp"

namespace strm::experiments {
namespace {

// Open-loop trials on one search thread: a few cycles each, and every row repeats exactly.
std::string specText(const std::string& params = R"("n0": 300, "clock": "fixed")") {
  return R"({"name": "folder", "scenario": "nav2d", "seeds": [1, 2, 3],
    "variants": [{"name": "open,serial", "search": "bidijkstra", "loop": "open-loop"}],
    "params": {)" +
         params + "}}";
}

/// CSV lines with every wall-time column blanked (the rest must repeat exactly).
template <std::size_t N>
std::string withoutWallTimes(const std::string& lines,
                             const std::array<std::string_view, N>& columns) {
  static const std::set<std::string_view> wall(experiments::kWallTimeColumns.begin(),
                                               experiments::kWallTimeColumns.end());
  std::string out, line;
  std::istringstream in(lines);
  while (std::getline(in, line)) {
    const auto cells = *splitCsv(line);
    for (std::size_t i = 0; i < cells.size(); ++i)
      out += (i ? "," : "") + (wall.count(columns.at(i)) ? std::string() : cells[i]);
    out += "\n";
  }
  return out;
}

std::string read(const std::string& path) { return core::json_io::readFile(path); }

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

TEST(RunFolder, ResumingWithAnotherSpecIsRefusedNamingTheFieldAndMetaJsonIsKept) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  runSweep(parseSpec(specText(), "a.json", "folder"), testing::quietSweep(run, 1));
  const std::string meta = read(run + "/meta.json");
  const Spec other =
      parseSpec(specText(R"("n0": 300, "clock": "fixed", "eps": 0.75)"), "b.json", "folder");
  const std::string msg = testing::inputErrorOf([&] { runSweep(other, testing::quietSweep(run)); });
  EXPECT_NE(msg.find("spec.params.eps"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(read(run + "/meta.json"), meta);
}

TEST(RunFolder, AShardFolderIsNotResumedAsAnotherShard) {
  testing::TempDir dir;
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  SweepOptions o = testing::quietSweep(dir.file("run"), 0);
  o.shard = {0, 2};
  runSweep(spec, o);
  o.shard = {1, 2};
  EXPECT_NE(testing::inputErrorOf([&] { runSweep(spec, o); }).find("holds shard 0/2"),
            std::string::npos);
}

TEST(RunFolder, AVariantNameWithACommaIsQuotedAndMatchesOnResume) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  EXPECT_EQ(runSweep(spec, testing::quietSweep(run, 1)).trials_run, 1);
  const SweepReport second = runSweep(spec, testing::quietSweep(run));
  EXPECT_EQ(second.trials_skipped, 1);
  EXPECT_EQ(second.trials_run, 2);
  const FolderRows rows = readFolderRows(run, spec, Shard{});
  EXPECT_EQ(rows.done.size(), 3u);
  EXPECT_NE(rows.trial_line.at(0).find(",\"open,serial\",nav2d,1,"), std::string::npos)
      << rows.trial_line.at(0);
}

TEST(RunFolder, ASlowdownSweepResumesTrialByTrialAndItsRowsSayTheirSlowdown) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  const Spec spec = parseSpec(R"({"name": "folder", "scenario": "nav2d", "seeds": [1, 2],
    "variants": [{"name": "open", "search": "bidijkstra", "loop": "open-loop"}],
    "params": {"n0": 300, "clock": "scaled"}, "sweep": {"slowdown": [1, 2.5, 8]}})",
                              "s.json", "folder");
  runSweep(spec, testing::quietSweep(run, 4));
  EXPECT_EQ(readFolderRows(run, spec, Shard{}).done.size(), 4u);
  runSweep(spec, testing::quietSweep(run));  // resumes the last two
  const FolderRows rows = readFolderRows(run, spec, Shard{});
  ASSERT_EQ(rows.done.size(), 6u);
  const auto grid = expandGrid(spec);
  const auto slowdown =
      std::find(kTrialColumns.begin(), kTrialColumns.end(), "slowdown") - kTrialColumns.begin();
  const auto clock =
      std::find(kTrialColumns.begin(), kTrialColumns.end(), "clock") - kTrialColumns.begin();
  for (const GridTrial& t : grid) {
    const auto cells = *splitCsv(rows.trial_line.at(t.index));
    EXPECT_EQ(cells[slowdown], csvNumber(t.slowdown)) << trialName(t);
    EXPECT_EQ(cells[clock], "scaled");
    ASSERT_FALSE(rows.cycle_lines.at(t.index).empty());
    EXPECT_EQ((*splitCsv(rows.cycle_lines.at(t.index).substr(
                  0, rows.cycle_lines.at(t.index).find('\n'))))[5],
              csvNumber(t.slowdown));
  }
  EXPECT_NE(read(run + "/summary.md").find("| open (slowdown 2.5) |"), std::string::npos);
}

TEST(RunFolder, AParameterSweepResumesTrialByTrialAndItsRowsCarryTheirPoint) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  // sensor_noise is a column of trials.csv; states is a learning parameter, so each point
  // learns its own model.
  const Spec spec = parseSpec(R"({"name": "folder", "scenario": "nav2d", "seeds": [1, 2],
    "variants": [{"name": "open", "search": "bidijkstra", "loop": "open-loop"}],
    "params": {"n0": 300, "clock": "fixed"},
    "sweep": {"sensor_noise": [0, 0.05], "states": [30, 40]}})",
                              "s.json", "folder");
  runSweep(spec, testing::quietSweep(run, 5));
  EXPECT_EQ(readFolderRows(run, spec, Shard{}).done.size(), 5u);
  runSweep(spec, testing::quietSweep(run));  // resumes the last three
  const FolderRows rows = readFolderRows(run, spec, Shard{});
  ASSERT_EQ(rows.done.size(), 8u);
  const auto column = [](std::string_view name) {
    return std::find(kTrialColumns.begin(), kTrialColumns.end(), name) - kTrialColumns.begin();
  };
  const auto points = paramPoints(spec);
  for (const GridTrial& t : expandGrid(spec)) {
    const auto cells = *splitCsv(rows.trial_line.at(t.index));
    EXPECT_EQ(cells[column("variant")], t.name);
    EXPECT_EQ(cells[column("sensor_noise")], csvNumber(points[t.point][0])) << trialName(t);
    EXPECT_EQ(cells[column("states")], csvNumber(points[t.point][1])) << trialName(t);
  }
  // A point's trial is the trial of a spec that sets the point's values as params.
  const std::string plain_run = dir.file("plain");
  const Spec plain = parseSpec(R"({"name": "folder", "scenario": "nav2d", "seeds": [1, 2],
    "variants": [{"name": "open", "search": "bidijkstra", "loop": "open-loop"}],
    "params": {"n0": 300, "clock": "fixed", "sensor_noise": 0.05, "states": 30}})",
                               "p.json", "folder");
  runSweep(plain, testing::quietSweep(plain_run));
  const FolderRows plain_rows = readFolderRows(plain_run, plain, Shard{});
  for (long seed : {1L, 2L}) {
    const std::size_t swept = seed == 1 ? 4 : 5;  // point (0.05, 30) is the third, after 2 x 2
    auto a = *splitCsv(rows.trial_line.at(swept));
    auto b = *splitCsv(plain_rows.trial_line.at(static_cast<std::size_t>(seed - 1)));
    for (auto name : kWallTimeColumns)
      if (const auto i = static_cast<std::size_t>(column(name)); i < a.size()) a[i] = b[i] = "";
    a[column("variant")] = b[column("variant")] = "";
    EXPECT_EQ(a, b) << "seed " << seed;
  }
  EXPECT_NE(read(run + "/summary.md").find("| open sensor_noise=0.05 states=40 |"),
            std::string::npos);
}

TEST(RunFolder, ASecondSweepOnAFolderIsRefusedNamingTheHoldersPid) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  std::filesystem::create_directories(run);
  const RunFolderLock held(run);
  const std::string msg = testing::inputErrorOf(
      [&] { runSweep(parseSpec(specText(), "a.json", "folder"), testing::quietSweep(run)); });
  EXPECT_NE(msg.find("pid " + std::to_string(::getpid())), std::string::npos) << msg;
  EXPECT_EQ(lockHolder(run), static_cast<long>(::getpid()));
}

TEST(RunFolder, TheLockOfAProcessThatDiedIsTakenOver) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  std::filesystem::create_directories(run);
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  std::ofstream(run + "/lock") << child << "\n";  // what a sweep killed by SIGKILL leaves
  EXPECT_EQ(lockHolder(run), 0);
  EXPECT_EQ(
      runSweep(parseSpec(specText(), "a.json", "folder"), testing::quietSweep(run, 1)).trials_run,
      1);
}

/// Every file of a folder with its contents: what a refused sweep must leave as it was.
std::map<std::string, std::string> listing(const std::string& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(folder))
    files[e.path().filename().string()] = read(e.path().string());
  return files;
}

TEST(RunFolder, ASweepRefusedForWhatItsFolderHoldsChangesNothingThereNotEvenALock) {
  testing::TempDir dir;
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  // Run folders as they are copied or shipped: without the lock file a sweep leaves.
  const std::string other_spec = dir.file("other-spec");
  runSweep(parseSpec(specText(R"("n0": 300, "clock": "fixed", "eps": 0.75)"), "b.json", "folder"),
           testing::quietSweep(other_spec, 1));
  std::filesystem::remove(other_spec + "/lock");
  const std::string older = dir.file("older");
  std::filesystem::create_directories(older);
  dir.write("older/meta.json", R"({"schema_version": 1, "spec": {}})"
                               "\n");
  dir.write("older/trials.csv", "schema_version,variant\n");
  const std::string other_schema = dir.file("other-schema");
  std::filesystem::create_directories(other_schema);
  dir.write("other-schema/meta.json", metaJson(spec, Shard{}, 0.0));
  dir.write("other-schema/trials.csv", "schema_version,variant,scenario\n");
  dir.write("other-schema/cycles.csv", cycleHeader() + "\n");
  // A pair, not a structured binding: clang 14 cannot capture a binding in the lambda below.
  for (const auto& kept :
       std::vector<std::pair<std::string, std::string>>{{other_spec, "another spec or build"},
                                                        {older, "older strm"},
                                                        {other_schema, "another schema"}}) {
    const std::string& folder = kept.first;
    const std::string& reason = kept.second;
    const auto before = listing(folder);
    const std::string msg =
        testing::inputErrorOf([&] { runSweep(spec, testing::quietSweep(folder)); });
    EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(listing(folder), before) << folder;
  }
  // A merge into a folder that holds a run is refused the same way.
  const std::string whole = dir.file("whole");
  runSweep(spec, testing::quietSweep(whole));
  const auto before = listing(other_schema);
  const std::string msg = testing::inputErrorOf([&] { mergeRuns(other_schema, {whole}); });
  EXPECT_NE(msg.find("holds a run already"), std::string::npos) << msg;
  EXPECT_EQ(listing(other_schema), before);
}

TEST(RunFolder, AMetaJsonWithARepeatedKeyIsRefusedInOneLineBySweepMergeAndStatus) {
  testing::TempDir dir;
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  const std::string run = dir.file("run");
  runSweep(spec, testing::quietSweep(run, 1));
  std::filesystem::remove(run + "/lock");
  // The second "shard" would silently win if the file were read without json_io.
  std::string meta = read(run + "/meta.json");
  const std::size_t brace = meta.rfind('}');
  ASSERT_NE(brace, std::string::npos);
  meta.insert(brace, ",\n \"shard\": {\"index\": 0, \"count\": 1}\n");
  dir.write("run/meta.json", meta);
  const auto before = listing(run);
  for (const std::string& msg :
       {testing::inputErrorOf([&] { runSweep(spec, testing::quietSweep(run)); }),
        testing::inputErrorOf([&] { mergeRuns(dir.file("merged"), {run}); }),
        testing::inputErrorOf([&] { runStatus({run}); })}) {
    EXPECT_NE(msg.find(run + "/meta.json: duplicate key 'shard'"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_EQ(listing(run), before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("merged")));
}

TEST(RunFolder, ADamagedRowWithTheRightColumnCountIsAOneLineErrorNamingTheLine) {
  testing::TempDir dir;
  const std::string run = dir.file("run");
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  runSweep(spec, testing::quietSweep(run, 2));
  std::string trials = read(run + "/trials.csv");
  const std::size_t line2 = trials.find('\n') + 1;
  const std::size_t seed_at = trials.find(",nav2d,", line2) + 7;
  trials.replace(seed_at, 1, "x");  // seed 1 -> x: same number of columns
  core::json_io::writeFile(run + "/trials.csv", trials);
  const std::string msg = testing::inputErrorOf([&] { runSweep(spec, testing::quietSweep(run)); });
  EXPECT_NE(msg.find("trials.csv line 2: seed 'x' is not a number"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  // Garbage in a number column too.
  trials.replace(seed_at, 1, "1");
  const std::string good = trials;
  std::string garbage = good;
  const std::size_t end_line2 = garbage.find('\n', line2);
  // obstacle_checks_mean, the last number column (model, a text one, follows it).
  const std::size_t last_comma = garbage.rfind(',', end_line2);
  const std::size_t before = garbage.rfind(',', last_comma - 1);
  garbage.replace(before + 1, last_comma - before - 1, "12abc");
  core::json_io::writeFile(run + "/trials.csv", garbage);
  const std::string msg2 = testing::inputErrorOf([&] { runSweep(spec, testing::quietSweep(run)); });
  EXPECT_NE(msg2.find("line 2: obstacle_checks_mean '12abc' is not a number"), std::string::npos)
      << msg2;
  core::json_io::writeFile(run + "/trials.csv", good);
  EXPECT_EQ(runSweep(spec, testing::quietSweep(run)).trials_run, 1);
}

TEST(RunFolder, MaxTrialsBelowZeroIsRefused) {
  std::string err;
  EXPECT_EQ(testing::runCli({"sweep", "x.json", "--max-trials", "-5"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--max-trials: must be an integer in [0, "), std::string::npos) << err;
  EXPECT_EQ(testing::runCli({"sweep", "x.json", "--jobs", "0"}, nullptr, &err), 2);
  EXPECT_EQ(testing::runCli({"sweep", "x.json", "--shard", "4/4"}, nullptr, &err), 2);
  EXPECT_NE(err.find("--shard: expected I/N"), std::string::npos) << err;
}

TEST(RunFolder, ARealClockSweepWithMoreJobsThanCoresIsRefusedWithTheReason) {
  testing::TempDir dir;
  const Spec spec = parseSpec(specText(R"("n0": 300, "clock": "real")"), "a.json", "folder");
  SweepOptions o = testing::quietSweep(dir.file("run"));
  o.jobs = 4096;
  EXPECT_NE(testing::inputErrorOf([&] { runSweep(spec, o); }).find("a real-clock sweep's timings"),
            std::string::npos);
}

TEST(Spec, DuplicateN0ValuesAndN0AboveMaxVerticesAreRefused) {
  const auto spec = [](const std::string& extra) {
    return R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"], )" + extra + "}";
  };
  EXPECT_NE(testing::inputErrorOf([&] {
              parseSpec(spec(R"("sweep": {"n0": [500, 900, 500]})"), "s", "s");
            }).find("sweep.n0[2]: n0 500 is listed twice"),
            std::string::npos);
  EXPECT_NE(testing::inputErrorOf([&] {
              parseSpec(spec(R"("sweep": {"n0": [500, 6000]})"), "s", "s");
            }).find("n0 (6000) exceeds max_vertices (4000)"),
            std::string::npos);
  EXPECT_NE(testing::inputErrorOf([&] {
              parseSpec(spec(R"("params": {"n0": 5000})"), "s", "s");
            }).find("exceeds max_vertices"),
            std::string::npos);
  const Spec raised =
      parseSpec(spec(R"("params": {"max_vertices": 8000}, "sweep": {"n0": [6000]})"), "s", "s");
  EXPECT_EQ(raised.planner.max_vertices, 8000);
  EXPECT_NE(raised.source_json.find("\"max_vertices\": 8000"), std::string::npos);
}

TEST(Merge, ShardsMergeIntoWhatOneSweepWritesAndTheJobsRunnerWritesTheSame) {
  testing::TempDir dir;
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  SweepOptions whole = testing::quietSweep(dir.file("whole"));
  whole.jobs = 2;
  runSweep(spec, whole);
  for (int i = 0; i < 2; ++i) {
    SweepOptions o = testing::quietSweep(dir.file("s" + std::to_string(i)));
    o.shard = {i, 2};
    runSweep(spec, o);
  }
  const MergeReport rep = mergeRuns(dir.file("merged"), {dir.file("s1"), dir.file("s0")});
  EXPECT_EQ(rep.trials, 3);
  const FolderRows a = readFolderRows(dir.file("whole"), spec, Shard{});
  const FolderRows b = readFolderRows(dir.file("merged"), spec, Shard{});
  ASSERT_EQ(a.done, b.done);
  EXPECT_EQ(a.done, (std::vector<std::size_t>{0, 1, 2}));  // grid order in both
  // Equal but for the wall-time columns.
  for (std::size_t idx : a.done) {
    EXPECT_EQ(withoutWallTimes(a.trial_line.at(idx), kTrialColumns),
              withoutWallTimes(b.trial_line.at(idx), kTrialColumns))
        << idx;
    EXPECT_FALSE(a.cycle_lines.at(idx).empty());
    EXPECT_EQ(withoutWallTimes(a.cycle_lines.at(idx), kCycleColumns),
              withoutWallTimes(b.cycle_lines.at(idx), kCycleColumns))
        << idx;
  }
  for (const char* f : {"summary.md", "meta.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("merged/") + f))) << f;
  EXPECT_NE(read(dir.file("merged/meta.json")).find("merged_from"), std::string::npos);
  EXPECT_NE(runStatus({dir.file("merged")}).find("complete"), std::string::npos);
}

TEST(Merge, AMissingShardADuplicateAndAnotherSpecAreRefusedByName) {
  testing::TempDir dir;
  const Spec spec = parseSpec(specText(), "a.json", "folder");
  for (int i = 0; i < 2; ++i) {
    SweepOptions o = testing::quietSweep(dir.file("s" + std::to_string(i)));
    o.shard = {i, 2};
    runSweep(spec, o);
  }
  const std::string missing =
      testing::inputErrorOf([&] { mergeRuns(dir.file("m1"), {dir.file("s0")}); });
  EXPECT_NE(missing.find("1 trials missing: open,serial seed 2 n0 300 (no folder holds shard 1/2)"),
            std::string::npos)
      << missing;
  const std::string dup = testing::inputErrorOf([&] {
    mergeRuns(dir.file("m2"), {dir.file("s0"), dir.file("s1"), dir.file("s0")});
  });
  EXPECT_NE(dup.find("appear in two folders: open,serial seed 1 n0 300"), std::string::npos) << dup;
  SweepOptions o = testing::quietSweep(dir.file("other"));
  o.shard = {1, 2};
  runSweep(parseSpec(specText(R"("n0": 300, "clock": "fixed", "k": 7)"), "b.json", "folder"), o);
  const std::string other = testing::inputErrorOf([&] {
    mergeRuns(dir.file("m3"), {dir.file("s0"), dir.file("other")});
  });
  EXPECT_NE(other.find("spec.params.k: 10 -> 7"), std::string::npos) << other;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m1/trials.csv")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("m3/trials.csv")));
}

}  // namespace
}  // namespace strm::experiments

namespace strm::experiments {
namespace {

TEST(Slurm, TheArrayAsksForTheThreadsOfARealClockTrialAndTheMergeWaitsForIt) {
  testing::TempDir dir;
  const std::string real = dir.write(
      "real.json", R"({"name": "r", "scenario": "nav2d", "seeds": [1, 2, 3], "variants": ["full"],
                      "params": {"clock": "real"}})");
  ASSERT_EQ(testing::runCli({"slurm", real, "--out", dir.file("job"), "--shards", "3",
                             "--partition", "short", "--time", "1:00:00"}),
            0);
  const std::string array = read(dir.file("job/array.sbatch"));
  for (const char* line :
       {"#SBATCH --array=0-2\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=1:00:00\n", "--shard \"$SLURM_ARRAY_TASK_ID/3\"", "/logs/shard-%a.log\n"})
    EXPECT_NE(array.find(line), std::string::npos) << line << "\n" << array;
  const std::string merge = read(dir.file("job/merge.sbatch"));
  EXPECT_NE(merge.find(" merge '" + dir.file("job/merged") + "' '" + dir.file("job/shards/0") +
                       "' '" + dir.file("job/shards/1") + "' '" + dir.file("job/shards/2") + "'"),
            std::string::npos)
      << merge;
  EXPECT_NE(read(dir.file("job/submit.sh")).find("--dependency=afterok:$array"), std::string::npos);
  // The spec the tasks run is the resolved one, and another spec into the folder is refused.
  EXPECT_EQ(parseSpec(read(dir.file("job/spec.json")), "spec.json", "r").source_json,
            parseSpec(read(real), "real.json", "r").source_json);
  const std::string fixed = dir.write(
      "fixed.json", R"({"name": "f", "scenario": "nav2d", "seeds": [1, 2], "variants": ["full"],
                       "params": {"clock": "fixed"}})");
  std::string err;
  EXPECT_EQ(
      testing::runCli({"slurm", fixed, "--out", dir.file("job"), "--shards", "2"}, nullptr, &err),
      2);
  EXPECT_NE(err.find("holds the job of another spec"), std::string::npos) << err;
  EXPECT_EQ(
      testing::runCli({"slurm", fixed, "--out", dir.file("job2"), "--shards", "3"}, nullptr, &err),
      2);
  EXPECT_NE(err.find("--shards must be in [1, 2]"), std::string::npos) << err;
  ASSERT_EQ(testing::runCli({"slurm", fixed, "--out", dir.file("job3"), "--shards", "2"}), 0);
  EXPECT_NE(read(dir.file("job3/array.sbatch")).find("#SBATCH --cpus-per-task=1\n"),
            std::string::npos);
}

}  // namespace
}  // namespace strm::experiments
