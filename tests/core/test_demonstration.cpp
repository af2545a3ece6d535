#include "core/demonstration.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/hmm_data.hpp"
#include "tests/support/temp_dir.hpp"

namespace strm::core {
namespace {

using nlohmann::json;

json validFile() {
  json demo = {{"landmarks", {{1.0, 1.0}}},
               {"configurations", {{0.0, 0.0}, {0.5, 0.1}, {1.0, 0.2}, {1.5, 0.3}}}};
  json demo2 = demo;
  demo2["configurations"][1] = {0.4, 0.2};
  return {{"format", "strm-demos"},
          {"version", 1},
          {"robot", "point"},
          {"dt", 0.1},
          {"config_dim", 2},
          {"point_dim", 2},
          {"features", {{"config", true}, {"landmarks", {0}}}},
          {"demonstrations", {demo, demo2}}};
}

const PointFunction kIdentity = [](const Vec& q) { return q; };

std::string errorOf(const json& j, const PointFunction& fn = kIdentity) {
  std::string text = j.dump();
  // JSON has no infinity; the sentinel becomes a literal that overflows a double when parsed.
  if (auto pos = text.find("12345.5"); pos != std::string::npos) text.replace(pos, 7, "1e999");
  try {
    parseDemoSet(text, "demos.json", fn);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DemoFile, ParsesAValidFileAndComputesMissingPointsWithTheRobot) {
  const DemoSet set = parseDemoSet(validFile().dump(), "demos.json", kIdentity);
  ASSERT_EQ(set.demos.size(), 2u);
  EXPECT_EQ(set.demos[0].frames(), 4);
  EXPECT_EQ(set.demos[1].points(0, 1), 0.4);
  EXPECT_EQ(set.features.dim(), 4);
  const Mat f = set.featureMatrix(0);
  EXPECT_DOUBLE_EQ(f(2, 3), 1.5 - 1.0);
}

TEST(DemoFile, RoundTripsThroughSaveAndLoad) {
  strm::testing::TempDir dir;
  const DemoSet set = parseDemoSet(validFile().dump(), "demos.json", kIdentity);
  saveDemoSet(set, dir.file("d.json"));
  const DemoSet back = loadDemoSet(dir.file("d.json"));  // points are in the file now
  ASSERT_EQ(back.demos.size(), set.demos.size());
  EXPECT_EQ(back.demos[1].configurations, set.demos[1].configurations);
  EXPECT_EQ(back.demos[1].points, set.demos[1].points);
  EXPECT_EQ(back.features.landmarks, set.features.landmarks);
}

struct BadCase {
  const char* name;
  std::function<void(json&)> corrupt;
  const char* expected;  // substring of the one-line error
};

TEST(DemoFile, EveryBadInputGivesAOneLineErrorNamingTheFileAndField) {
  const std::vector<BadCase> cases = {
      {"wrong format", [](json& j) { j["format"] = "other"; }, "format"},
      {"missing dt", [](json& j) { j.erase("dt"); }, "missing field 'dt'"},
      {"negative dt", [](json& j) { j["dt"] = -1.0; }, "dt"},
      {"one demonstration", [](json& j) { j["demonstrations"].erase(1); }, "at least two"},
      {"wrong dimension",
       [](json& j) {
         j["demonstrations"][1]["configurations"][2] = {1.0, 2.0, 3.0};
       },
       "demonstrations[1].configurations[2]"},
      {"string for a number", [](json& j) { j["demonstrations"][0]["configurations"][0][1] = "x"; },
       "expected a number"},
      {"infinite number", [](json& j) { j["demonstrations"][0]["landmarks"][0][0] = 12345.5; },
       "overflow"},
      {"too few landmarks",
       [](json& j) {
         j["features"]["landmarks"] = {0, 1};
       },
       "landmarks"},
      {"negative landmark index", [](json& j) { j["features"]["landmarks"] = {-1}; },
       "landmarks[0]: must be an integer in [0, 1000], got -1"},
      {"no feature block",
       [](json& j) {
         j["features"]["config"] = false;
         j["features"]["landmarks"] = json::array();
       },
       "no feature block"},
      {"points of the wrong length",
       [](json& j) {
         j["demonstrations"][0]["points"] = {{0.0, 0.0}};
       },
       "points"},
      {"unsupported version", [](json& j) { j["version"] = 2; }, "version"},
      // Integers are range-checked before conversion: 2^32 + 2 must not become 2.
      {"dimension 2^32 + 2", [](json& j) { j["config_dim"] = 4294967298ULL; },
       "config_dim: must be an integer in [1, 1000], got 4294967298"},
      {"dimension 2.5", [](json& j) { j["config_dim"] = 2.5; },
       "config_dim: must be an integer in [1, 1000], got 2.5"},
      {"dimension 1e300", [](json& j) { j["point_dim"] = 1e300; }, "point_dim: must be an integer"},
      {"a demonstration that never moves",
       [](json& j) {
         for (auto& q : j["demonstrations"][1]["configurations"]) q = {0.5, 0.5};
       },
       "demonstrations[1]: never moves"},
  };
  for (const BadCase& c : cases) {
    json j = validFile();
    c.corrupt(j);
    const std::string err = errorOf(j);
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.name << ": got '" << err << "'";
    EXPECT_NE(err.find("demos.json"), std::string::npos) << c.name << ": " << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << c.name;
  }
}

TEST(DemoFile, MissingPointsWithoutARobotFunctionIsAnError) {
  EXPECT_NE(errorOf(validFile(), {}).find("points"), std::string::npos);
}

TEST(DemoFile, SyntaxErrorsAreReportedWithTheFileName) {
  try {
    parseDemoSet("{\"format\": ", "broken.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: invalid JSON"), std::string::npos);
  }
}

TEST(DemoFile, AMissingFileIsAnInputError) {
  EXPECT_THROW(loadDemoSet("/nonexistent/demos.json"), InputError);
}

}  // namespace
}  // namespace strm::core
