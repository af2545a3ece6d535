// The task model as a variant's field (docs/specs.md, docs/models.md): a variant object may set
// "model" and start from a named variant ("base"); a spec whose variants differ only in their
// model learns each model once and its rows say which each trial planned with; the variant that
// sets none runs the trials a plain spec runs; such a spec resumes trial by trial; `strm
// variants` lists the axis as a learning choice; and on the command line a model file's kind is
// the trial's.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/json_io.hpp"
#include "experiments/params.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/schema.hpp"
#include "experiments/spec.hpp"
#include "experiments/sweep.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/input_error.hpp"
#include "tests/support/quiet_sweep.hpp"
#include "tests/support/temp_dir.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {
namespace {

using core::ModelKind;

// Open-loop trials on one search thread: a few cycles each, and every row repeats exactly.
constexpr const char* kOpen = R"({"name": "open", "search": "bidijkstra", "loop": "open-loop"})";
constexpr const char* kOpenTp =
    R"({"name": "open-tp", "search": "bidijkstra", "loop": "open-loop", "model": "tp-gmm"})";

std::string specText(const std::string& variants, const std::string& params = "",
                     const std::string& rest = "") {
  return R"({"name": "m", "scenario": "nav2d", "seeds": [1, 2], "variants": [)" + variants +
         R"(], "params": {"n0": 300, "clock": "fixed")" + params + "}" + rest + "}";
}

std::size_t column(std::string_view name) {
  return static_cast<std::size_t>(std::find(kTrialColumns.begin(), kTrialColumns.end(), name) -
                                  kTrialColumns.begin());
}

/// A trials.csv line's cells with the wall-time columns and (when asked) the variant blanked.
std::vector<std::string> comparable(const std::string& line, bool blank_variant) {
  std::vector<std::string> cells = *splitCsv(line);
  for (std::string_view name : kWallTimeColumns)
    if (const std::size_t i = column(name); i < cells.size()) cells[i] = "";
  if (blank_variant) cells.at(column("variant")) = "";
  return cells;
}

/// cycles.csv lines of a trial with the wall-time columns and the variant blanked.
std::string comparableCycles(const std::string& lines) {
  static const std::set<std::string_view> wall(kWallTimeColumns.begin(), kWallTimeColumns.end());
  std::string out, line;
  std::istringstream in(lines);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = *splitCsv(line);
    for (std::size_t i = 0; i < cells.size(); ++i)
      out += (i ? "," : "") + ((wall.count(kCycleColumns.at(i)) || kCycleColumns.at(i) == "variant")
                                   ? std::string()
                                   : cells[i]);
    out += "\n";
  }
  return out;
}

nlohmann::json metaModels(const std::string& folder) {
  return nlohmann::json::parse(core::json_io::readFile(folder + "/meta.json")).at("models");
}

TEST(ModelAxis, AVariantObjectSetsTheModelAndStartsFromItsBase) {
  const Spec s =
      parseSpec(specText(R"("fast", {"name": "fast-tp", "base": "fast", "model": "tp-gmm"},
                  {"name": "d", "search": "dijkstra"})"),
                "spec.json", "spec");
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_FALSE(s.variants[0].model);
  ASSERT_TRUE(s.variants[1].model);
  EXPECT_EQ(*s.variants[1].model, ModelKind::kTpGmm);
  // Every policy axis of fast-tp is fast's; an object without a base starts from full.
  variants::VariantSpec fast = variants::namedVariant("fast");
  fast.name = "fast-tp";
  EXPECT_EQ(static_cast<const variants::VariantSpec&>(s.variants[1]), fast);
  EXPECT_EQ(s.variants[2].validity, variants::namedVariant("full").validity);
  EXPECT_FALSE(s.variants[2].model);
  // A trial's model: its variant's when it sets one, else the learn setting of its point.
  EXPECT_EQ(settingsAt(s, s.variants[0], {}).learn.model, ModelKind::kHmm);
  EXPECT_EQ(settingsAt(s, s.variants[1], {}).learn.model, ModelKind::kTpGmm);
  const Spec axis =
      parseSpec(specText(R"("full", {"name": "h", "model": "hmm"})", R"(, "model": "tp-gmm")",
                         R"(, "sweep": {"model": ["hmm", "tp-gmm"]})"),
                "spec.json", "spec");
  const auto points = paramPoints(axis);
  ASSERT_EQ(points.size(), 2u);
  for (const auto& p : points)
    EXPECT_EQ(settingsAt(axis, axis.variants[1], p).learn.model, ModelKind::kHmm);
  EXPECT_EQ(settingsAt(axis, axis.variants[0], points[1]).learn.model, ModelKind::kTpGmm);
  // The resolved spec (meta.json) says the model of the variant that sets one, and only there.
  const Spec again = parseSpec(s.source_json, "meta.json", "spec");
  ASSERT_TRUE(again.variants[1].model);
  EXPECT_EQ(*again.variants[1].model, ModelKind::kTpGmm);
  EXPECT_FALSE(again.variants[0].model);
  EXPECT_EQ(again.source_json, s.source_json);
  const nlohmann::json resolved = nlohmann::json::parse(s.source_json);
  EXPECT_FALSE(resolved.at("variants")[0].contains("model"));
  EXPECT_EQ(resolved.at("variants")[1].at("model"), "tp-gmm");
  EXPECT_FALSE(resolved.at("variants")[1].contains("base"));  // resolved: every axis explicit
}

TEST(ModelAxis, AnUnknownModelOrBaseInAVariantObjectIsOneLineNamingTheField) {
  const auto parse = [](const std::string& variant) {
    return testing::inputErrorOf([&] { parseSpec(specText(variant), "s.json", "s"); });
  };
  EXPECT_EQ(parse(R"({"name": "x", "model": "gmr"})"),
            R"(s.json: variants[0].model: must be one of hmm | tp-gmm, got "gmr")");
  EXPECT_EQ(parse(R"({"name": "x", "model": 2})"),
            "s.json: variants[0].model: must be one of hmm | tp-gmm, got 2");
  const std::string base = parse(R"({"name": "x", "base": "fastest"})");
  EXPECT_EQ(base.rfind("s.json: variants[0].base: unknown variant 'fastest' (known: full", 0), 0u)
      << base;
  EXPECT_EQ(base.find('\n'), std::string::npos);
}

TEST(ModelAxis, TwoVariantsDifferingOnlyInTheirModelLearnTwoModelsAndSayEachInTheirRows) {
  testing::TempDir dir;
  const Spec both = parseSpec(specText(std::string(kOpen) + ", " + kOpenTp), "s.json", "m");
  const std::string run = dir.file("both");
  runSweep(both, testing::quietSweep(run));
  const nlohmann::json models = metaModels(run);
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(models[0].at("model"), "hmm");
  EXPECT_EQ(models[1].at("model"), "tp-gmm");
  EXPECT_EQ(models[1].at("learn").at("model"), "tp-gmm");
  EXPECT_EQ(models[0].at("learn").at("states"), models[1].at("learn").at("states"));
  EXPECT_GE(models[1].at("learn_ms").get<double>(), 0.0);
  const FolderRows rows = readFolderRows(run, both, Shard{});
  ASSERT_EQ(rows.done.size(), 4u);
  for (const GridTrial& t : expandGrid(both))
    EXPECT_EQ(splitCsv(rows.trial_line.at(t.index))->at(column("model")),
              t.variant->name == "open" ? "hmm" : "tp-gmm")
        << trialName(t);
  // The two models plan differently (else the rows below would say nothing of which was used).
  EXPECT_NE(comparableCycles(rows.cycle_lines.at(0)), comparableCycles(rows.cycle_lines.at(2)));
  // Each variant's trials are those of a plain spec with its model as the learn setting.
  for (const bool tp : {false, true}) {
    const Spec plain =
        parseSpec(specText(kOpen, tp ? R"(, "model": "tp-gmm")" : ""), "p.json", "m");
    const std::string plain_run = dir.file(tp ? "plain-tp" : "plain");
    runSweep(plain, testing::quietSweep(plain_run));
    EXPECT_EQ(metaModels(plain_run).size(), 1u);
    const FolderRows p = readFolderRows(plain_run, plain, Shard{});
    for (std::size_t seed = 0; seed < 2; ++seed) {
      const std::size_t in_both = (tp ? 2 : 0) + seed;
      // The variant's own rows carry its name; the hmm variant's are the plain spec's outright.
      EXPECT_EQ(comparable(rows.trial_line.at(in_both), tp), comparable(p.trial_line.at(seed), tp))
          << (tp ? "tp-gmm" : "hmm") << " seed " << seed + 1;
      EXPECT_EQ(comparableCycles(rows.cycle_lines.at(in_both)),
                comparableCycles(p.cycle_lines.at(seed)));
    }
  }
}

TEST(ModelAxis, EachDistinctLearnSettingIsLearnedOnceWhateverSetsIt) {
  testing::TempDir dir;
  // Two variants x a model axis: four (variant, point) pairs, two learn settings.
  const Spec s = parseSpec(specText(std::string(kOpen) + ", " + kOpenTp, "",
                                    R"(, "sweep": {"model": ["hmm", "tp-gmm"]})"),
                           "s.json", "m");
  runSweep(s, testing::quietSweep(dir.file("run"), 0));
  const nlohmann::json models = metaModels(dir.file("run"));
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(models[0].at("model"), "hmm");
  EXPECT_EQ(models[1].at("model"), "tp-gmm");
  // A learning axis over two values with one variant: a model a value.
  const Spec states =
      parseSpec(specText(kOpen, "", R"(, "sweep": {"states": [30, 40]})"), "s.json", "m");
  runSweep(states, testing::quietSweep(dir.file("states"), 0));
  const nlohmann::json by_states = metaModels(dir.file("states"));
  ASSERT_EQ(by_states.size(), 2u);
  EXPECT_EQ(by_states[0].at("learn").at("states"), 30);
  EXPECT_EQ(by_states[1].at("learn").at("states"), 40);
}

TEST(ModelAxis, ASpecOfTwoModelsResumesTrialByTrialIntoTheRowsOfOneRun) {
  testing::TempDir dir;
  const Spec s = parseSpec(specText(std::string(kOpen) + ", " + kOpenTp), "s.json", "m");
  runSweep(s, testing::quietSweep(dir.file("whole")));
  const std::string run = dir.file("run");
  EXPECT_EQ(runSweep(s, testing::quietSweep(run, 3)).trials_run,
            3);  // stops inside open-tp's trials
  const SweepReport second = runSweep(s, testing::quietSweep(run));
  EXPECT_EQ(second.trials_skipped, 3);
  EXPECT_EQ(second.trials_run, 1);
  const FolderRows whole = readFolderRows(dir.file("whole"), s, Shard{});
  const FolderRows resumed = readFolderRows(run, s, Shard{});
  ASSERT_EQ(resumed.done.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(comparable(resumed.trial_line.at(i), false),
              comparable(whole.trial_line.at(i), false))
        << i;
    EXPECT_EQ(comparableCycles(resumed.cycle_lines.at(i)),
              comparableCycles(whole.cycle_lines.at(i)));
  }
  // meta.json is the first call's: it lists both models, learned before any trial ran.
  EXPECT_EQ(metaModels(run).size(), 2u);
}

TEST(ModelAxis, StrmVariantsListsTheModelAxisAsALearningChoiceWithTheParameterChoices) {
  const std::vector<variants::LearningAxis>& axes = variants::learningAxes();
  ASSERT_EQ(axes.size(), 1u);
  EXPECT_EQ(axes[0].name, "model");
  EXPECT_EQ(variants::registry().axis("model"), nullptr) << "not a planner policy axis";
  std::vector<std::string> names;
  for (const variants::PolicyInfo& p : axes[0].choices) names.push_back(p.name);
  EXPECT_EQ(names, findParam("model")->choices);
  std::string out, markdown;
  ASSERT_EQ(testing::runCli({"variants"}, &out), 0);
  ASSERT_EQ(testing::runCli({"variants", "--markdown"}, &markdown), 0);
  EXPECT_NE(out.find("learning axes"), std::string::npos);
  EXPECT_NE(out.find("  model  (" + axes[0].what + ")\n"), std::string::npos) << out;
  for (const variants::PolicyInfo& p : axes[0].choices) {
    EXPECT_NE(out.find("    " + p.name), std::string::npos) << p.name;
    EXPECT_NE(markdown.find("| `model` | `" + p.name + "` | *" + axes[0].what + "*: " + p.doc),
              std::string::npos)
        << p.name;
  }
}

TEST(ModelAxis, OnTheCommandLineAModelFilesKindIsTheTrialsAndAnotherTaskModelIsRefused) {
  testing::TempDir dir;
  const std::string file = dir.file("m.json");
  ASSERT_EQ(testing::runCli({"learn", "--task", "nav2d", "--out", file}), 0);
  const std::vector<std::string> trial = {"run",        "--model", file,        "--clock",
                                          "fixed",      "--n0",    "300",       "--search",
                                          "bidijkstra", "--loop",  "open-loop", "--json"};
  std::string out, err;
  std::vector<std::string> conflicting = trial;
  conflicting.insert(conflicting.end(), {"--task-model", "tp-gmm"});
  EXPECT_EQ(testing::runCli(conflicting, &out, &err), 2);
  EXPECT_EQ(err, "strm run: --task-model tp-gmm: the model file " + file +
                     " holds a model of kind hmm; leave out --task-model or learn one of kind "
                     "tp-gmm (strm learn --model tp-gmm)\n");
  EXPECT_TRUE(out.empty());
  // The same kind is no conflict, and the trial records the file's kind.
  std::vector<std::string> agreeing = trial;
  agreeing.insert(agreeing.end(), {"--task-model", "hmm"});
  ASSERT_EQ(testing::runCli(agreeing, &out, &err), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(out).at("model"), "hmm");
}

}  // namespace
}  // namespace strm::experiments
