// The one declaration per trial parameter (experiments/params.hpp) drives the spec parser, the
// command-line flags, --help, docs/specs.md's table and the resolved spec; these tests hold them to
// it.
#include "experiments/params.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/json_io.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/families.hpp"
#include "experiments/spec.hpp"
#include "tests/support/cli.hpp"

namespace strm::experiments {
namespace {

using core::InputError;
using core::json_io::Json;

/// A value inside p's range that differs from the nav2d default, as spec JSON.
Json otherValue(const Param& p) {
  const TrialSettings d{family("nav2d").planner, family("nav2d").learn, family("nav2d").executor,
                        family("nav2d").scenario_settings};
  const double v = p.get(d);
  switch (p.kind) {
    case ParamKind::integer:
      return Json(static_cast<long long>(v == p.lo ? p.lo + 1 : p.lo));
    case ParamKind::number:
      return Json(v == p.hi ? p.hi / 2 : (p.lo_open ? p.lo : v) + (p.hi - p.lo) * 1e-7 + 1e-3);
    case ParamKind::boolean:
      return Json(v == 0.0);
    case ParamKind::choice:
      if (p.name == "obstacle_motion") return Json("random-walk");  // jump is not an obstacle's
      return Json(p.choices.at(v == 0.0 ? 1 : 0));
  }
  return Json();
}

std::string specWith(const std::string& key, const Json& value) {
  Json j = {{"scenario", "nav2d"}, {"seeds", {1}}, {"variants", {"full"}}};
  j["params"][key] = value;
  if (key == "n0") j["params"]["max_vertices"] = 10000000;  // n0 may not exceed it
  if (key == "max_vertices") j["params"]["n0"] = 1;
  // Settings of one mode only: set the mode too (checkParams refuses them otherwise).
  if (key == "connect_k") j["params"]["connection"] = "knearest";
  if (key == "slowdown") j["params"]["clock"] = "scaled";
  if (key == "landmark_speed") j["params"]["landmark_motion"] = "sinusoid";
  if (key == "obstacle_speed" || key == "obstacle_motion") j["params"]["moving_obstacles"] = 1;
  return j.dump();
}

TEST(Params, EverySpecKeyAndItsFlagSetTheSameSetting) {
  for (const Param& p : params()) {
    const Json value = otherValue(p);
    const Spec spec = parseSpec(specWith(p.name, value), "s.json", "s");
    const TrialSettings from_spec{spec.planner, spec.learn, spec.executor, spec.scenario_settings};
    EXPECT_EQ(paramToJson(p, from_spec), value) << p.name;

    cli::Args args("run", "", "");
    cli::addTrialFlags(args);
    std::string text = value.is_string() ? value.get<std::string>() : value.dump();
    if (value.is_boolean()) text = value.get<bool>() ? "on" : "off";
    std::vector<std::string> argv = {"run", "--" + p.flag, text};
    std::vector<char*> ptrs;
    for (std::string& a : argv) ptrs.push_back(a.data());
    ASSERT_TRUE(args.parse(static_cast<int>(ptrs.size()), ptrs.data()));
    TrialSettings from_flags{family("nav2d").planner, family("nav2d").learn,
                             family("nav2d").executor, family("nav2d").scenario_settings};
    cli::applyParamFlags(args, from_flags, false);
    EXPECT_EQ(paramToJson(p, from_flags), value) << "--" << p.flag;
  }
}

// Each default is written once: a family's planner, executor and scenario settings are the
// settings' own initializers except exactly where its table of values (Family::values) says, and
// no entry there repeats an initializer.
TEST(Params, AFamilyDepartsFromTheSettingsDefaultsExactlyWhereItsTableSays) {
  for (const Family& f : families()) {
    ASSERT_FALSE(f.values.empty()) << f.name;
    const TrialSettings own{f.planner, f.learn, f.executor, f.scenario_settings};
    const TrialSettings defaults{variants::PlannerSettings{}, f.learn, core::ExecutorSettings{},
                                 ScenarioSettings{}};
    for (const Param& p : params()) {
      if (p.group == ParamGroup::learn || !appliesTo(p, f.name)) continue;
      bool listed = false;
      for (const FamilyValue& v : f.values) listed = listed || v.param == p.name;
      EXPECT_EQ(listed, paramToJson(p, own) != paramToJson(p, defaults)) << f.name << " " << p.name;
    }
  }
}

TEST(Params, OutOfRangeValuesAreRefusedNamingTheFieldAndTheRange) {
  for (const Param& p : params()) {
    if (p.kind == ParamKind::boolean) continue;
    const Json bad = p.kind == ParamKind::choice ? Json("no-such-choice") : Json(p.hi * 10 + 1);
    try {
      parseSpec(specWith(p.name, bad), "s.json", "s");
      ADD_FAILURE() << p.name << " accepted " << bad.dump();
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("s.json: params." + p.name), std::string::npos) << msg;
      EXPECT_NE(msg.find(rangeText(p)), std::string::npos) << msg;
    }
    EXPECT_THROW(parseParamText(p, bad.is_string() ? "no-such-choice" : bad.dump(), "--" + p.flag),
                 InputError)
        << p.flag;
  }
}

TEST(Params, InvalidUtf8OnTheCommandLineIsAnInputErrorNotACrash) {
  // Found by tests/fuzz/fuzz_args: the message's JSON dump threw nlohmann's type_error.
  const std::string bad =
      "\xff\xff\xff\xff"
      "d";
  EXPECT_THROW(parseParamText(*findParam("clock"), bad, "--clock"), InputError);
  EXPECT_THROW(parseParamText(*findParam("n0"), bad, "--n0"), InputError);
}

TEST(Params, TheResolvedSpecListsEveryParameter) {
  const Spec spec =
      parseSpec(R"({"scenario": "baxter", "seeds": [1], "variants": ["full"]})", "s.json", "s");
  const Json resolved = Json::parse(spec.source_json);
  std::size_t baxter_params = 0;
  for (const Param& p : params()) baxter_params += appliesTo(p, "baxter");
  ASSERT_EQ(resolved["params"].size(), baxter_params);
  EXPECT_FALSE(resolved["params"].contains("placement"));  // nav2d only
  const TrialSettings d{family("baxter").planner, family("baxter").learn, family("baxter").executor,
                        family("baxter").scenario_settings};
  for (const Param& p : params()) {
    if (appliesTo(p, "baxter")) {
      EXPECT_EQ(resolved["params"][p.name], paramToJson(p, d)) << p.name;
    }
  }
}

TEST(Params, AFamilysOwnParameterIsRefusedForAnotherFamily) {
  try {
    parseSpec(R"({"scenario": "baxter", "seeds": [1], "variants": ["full"],
                  "params": {"placement": "paper"}})",
              "s.json", "s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("params.placement: applies to the nav2d family only"),
              std::string::npos)
        << e.what();
  }
  const Spec nav = parseSpec(R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
                                 "params": {"placement": "clear-loop"}})",
                             "s.json", "s");
  EXPECT_EQ(nav.scenario_settings.nav2d_placement, Nav2dPlacement::clear_loop);
  EXPECT_EQ(Json::parse(nav.source_json)["params"]["placement"], "clear-loop");
  // The default is the paper's placement.
  EXPECT_EQ(family("nav2d").scenario_settings.nav2d_placement, Nav2dPlacement::paper);
}

TEST(Params, SeedSetsAreValidatedAgainstDesignSection12) {
  const auto spec = [](const std::string& seeds, const std::string& set) {
    return parseSpec(R"({"scenario": "nav2d", "variants": ["full"], "seeds": )" + seeds +
                         (set.empty() ? "" : R"(, "seed_set": ")" + set + "\"") + "}",
                     "s.json", "s");
  };
  EXPECT_EQ(spec(R"({"first": 100000, "count": 3})", "report").seed_set, "report");
  EXPECT_EQ(spec("[0, 999]", "development").seed_set, "development");
  EXPECT_EQ(spec("[5]", "").seed_set, "development");  // inferred
  EXPECT_EQ(spec("[100005]", "").seed_set, "report");
  EXPECT_EQ(spec("[5, 100005]", "").seed_set, "mixed");
  EXPECT_THROW(spec("[99999]", "report"), InputError);
  EXPECT_THROW(spec("[1000]", "development"), InputError);
  EXPECT_THROW(spec("[1]", "tuning"), InputError);
  EXPECT_EQ(Json::parse(spec("[100000]", "report").source_json)["seed_set"], "report");
}

TEST(Params, N0AboveMaxVerticesIsRefusedNotClamped) {
  try {
    parseSpec(R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
                  "params": {"n0": 6000, "max_vertices": 4000}})",
              "s.json", "s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("n0 (6000) exceeds max_vertices (4000)"),
              std::string::npos)
        << e.what();
  }
  // The sweep's points are checked too, and may not repeat.
  EXPECT_THROW(parseSpec(R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
                             "sweep": {"n0": [500, 6000]}})",
                         "s.json", "s"),
               InputError);
  EXPECT_THROW(parseSpec(R"({"scenario": "nav2d", "seeds": [1], "variants": ["full"],
                             "sweep": {"n0": [500, 500]}})",
                         "s.json", "s"),
               InputError);
}

TEST(Params, TheSpecsDocCarriesExactlyTheGeneratedTable) {
  std::ifstream in(std::string(STRM_SOURCE_DIR) + "/docs/specs.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::string begin = "<!-- params-table:begin -->\n", end = "<!-- params-table:end -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), paramsMarkdown())
      << "regenerate with: strm params --markdown";
}

TEST(Params, RunAndSweepHelpListEveryParameter) {
  std::string run_help, sweep_help;
  ASSERT_EQ(testing::runCli({"run", "--help"}, &run_help), 0);
  ASSERT_EQ(testing::runCli({"sweep", "--help"}, &sweep_help), 0);
  for (const Param& p : params()) {
    EXPECT_NE(run_help.find("--" + p.flag + " "), std::string::npos) << p.flag;
    EXPECT_NE(sweep_help.find("  " + p.name + ": " + rangeText(p)), std::string::npos) << p.name;
  }
}

}  // namespace
}  // namespace strm::experiments
