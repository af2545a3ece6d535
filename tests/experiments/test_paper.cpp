// The paper's figures and the success intervals printed beside them (experiments/paper.hpp).
#include "experiments/paper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace strm::experiments {
namespace {

TEST(Wilson, MatchesPublishedValues) {
  // 8/10: [0.490, 0.943] (Wilson 1927; e.g. Newcombe 1998, Table I method 3).
  const Interval a = wilsonInterval(8, 10);
  EXPECT_NEAR(a.lo, 0.4902, 5e-4);
  EXPECT_NEAR(a.hi, 0.9433, 5e-4);
  // 15/15 (the paper's 2D result): [0.796, 1].
  const Interval b = wilsonInterval(15, 15);
  EXPECT_NEAR(b.lo, 0.7961, 5e-4);
  EXPECT_DOUBLE_EQ(b.hi, 1.0);
  // 0/10: [0, 0.278].
  const Interval c = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 0.2775, 5e-4);
  // 5/10: symmetric about 1/2, [0.237, 0.763].
  const Interval d = wilsonInterval(5, 10);
  EXPECT_NEAR(d.lo, 0.2366, 5e-4);
  EXPECT_NEAR(d.lo + d.hi, 1.0, 1e-12);
  // No trials: no information.
  EXPECT_DOUBLE_EQ(wilsonInterval(0, 0).lo, 0.0);
  EXPECT_DOUBLE_EQ(wilsonInterval(0, 0).hi, 1.0);
}

TEST(Wilson, NarrowsAsTrialsGrow) {
  const Interval small = wilsonInterval(8, 10), large = wilsonInterval(80, 100);
  EXPECT_LT(large.hi - large.lo, small.hi - small.lo);
}

TEST(Wilson, SuccessTextShowsCountRateAndInterval) {
  EXPECT_EQ(successText(8, 10), "8/10 (80%, 95% CI 49-94%)");
  EXPECT_EQ(successText(30, 30), "30/30 (100%, 95% CI 89-100%)");
}

/// What analysis/strm_results.py makes of the paper's figures and of the Wilson interval of every
/// k/n for n = 1..40, as JSON (run by /usr/bin/python3, which the analysis scripts use).
nlohmann::json pythonFigures() {
  const std::filesystem::path script =
      std::filesystem::path(STRM_BINARY_DIR) / "test-output" / "paper_figures.py";
  std::filesystem::create_directories(script.parent_path());
  std::ofstream(script) << "import json, sys\n"
                           "sys.path.insert(0, '" STRM_SOURCE_DIR
                           "/analysis')\n"
                           "import strm_results as sr\n"
                           "rows = [dict(scenario=s, variant=r.variant, label=r.label,\n"
                           "             success_rate=r.success_rate, pauses=r.pauses,\n"
                           "             update_ms=r.update_ms, successes=r.successes,\n"
                           "             trials=r.trials, source=r.source)\n"
                           "        for s, table in sr.PAPER.items() for r in table.values()]\n"
                           "iv = [[k, n, *sr.wilson_interval(k, n)]\n"
                           "      for n in range(1, 41) for k in range(n + 1)]\n"
                           "print(json.dumps(dict(rows=rows, intervals=iv)))\n";
  FILE* pipe = popen(("/usr/bin/python3 " + script.string()).c_str(), "r");
  if (pipe == nullptr) return nullptr;
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  if (pclose(pipe) != 0) return nullptr;
  return nlohmann::json::parse(out);
}

TEST(Paper, TheAnalysisScriptsReadTheSameFiguresAndComputeTheSameIntervals) {
  const nlohmann::json py = pythonFigures();
  ASSERT_TRUE(py.is_object()) << "/usr/bin/python3 could not import analysis/strm_results.py";
  std::map<std::pair<std::string, std::string>, nlohmann::json> by_key;
  for (const nlohmann::json& r : py["rows"]) by_key[{r["scenario"], r["variant"]}] = r;
  ASSERT_EQ(by_key.size(), paperRows().size());
  ASSERT_FALSE(paperRows().empty());
  for (const PaperRow& row : paperRows()) {
    const auto it = by_key.find({row.scenario, row.variant});
    ASSERT_NE(it, by_key.end()) << row.scenario << " " << row.variant;
    const nlohmann::json& r = it->second;
    EXPECT_EQ(r["label"], row.label);
    EXPECT_EQ(r["success_rate"].get<double>(), row.success_rate);
    EXPECT_EQ(r["pauses"].is_null(), !row.pauses.has_value());
    if (row.pauses) {
      EXPECT_EQ(r["pauses"].get<double>(), *row.pauses);
    }
    EXPECT_EQ(r["update_ms"].is_null(), !row.update_ms.has_value());
    if (row.update_ms) {
      EXPECT_EQ(r["update_ms"].get<double>(), *row.update_ms);
    }
    EXPECT_EQ(r["successes"], row.successes);
    EXPECT_EQ(r["trials"], row.trials);
    EXPECT_EQ(r["source"], row.source);
    EXPECT_EQ(row.successes, static_cast<int>(std::lround(row.success_rate * row.trials)))
        << row.label;
  }
  ASSERT_EQ(py["intervals"].size(), 40u * 43u / 2u);
  for (const nlohmann::json& iv : py["intervals"]) {
    const Interval ci = wilsonInterval(iv[0].get<int>(), iv[1].get<int>());
    EXPECT_DOUBLE_EQ(iv[2].get<double>(), ci.lo) << iv.dump();
    EXPECT_DOUBLE_EQ(iv[3].get<double>(), ci.hi) << iv.dump();
  }
}

}  // namespace
}  // namespace strm::experiments
