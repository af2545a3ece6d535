// strm render: the Baxter picture of a short fixed-clock trial is a well-formed SVG that draws the
// executed spoon-tip path sample by sample, the bowl, the demonstrations and the arm; the nav2d
// picture draws the obstacles, the beacon, the goal, the plans and the executed path; a scenario
// family without a picture is refused in one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/task_model.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "experiments/render.hpp"
#include "tests/support/cli.hpp"
#include "tests/support/nav2d_model.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {
namespace {

/// Checks that tags nest: every `<name ...>` is closed by `</name>` in order, `<... />` closes
/// itself. Returns the first problem, or "" when well-formed.
std::string tagNesting(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    const std::size_t end = svg.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    const std::string tag = svg.substr(i + 1, end - i - 1);
    if (tag.empty()) return "empty tag at " + std::to_string(i);
    if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
    i = end;
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

/// The number of "x,y" pairs in the points attribute of the element with this id.
std::size_t pointsOf(const std::string& svg, const std::string& id) {
  const std::size_t at = svg.find("id='" + id + "'");
  if (at == std::string::npos) return 0;
  const std::size_t from = svg.find("points='", at) + 8;
  const std::string pts = svg.substr(from, svg.find('\'', from) - from);
  return count(pts, ",");
}

class RenderBaxter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Family& fam = family("baxter");
    demos_ = new core::DemoSet(fam.demonstrations(0));
    model_ = new core::TaskModel(core::learnTaskModel(*demos_, fam.learn));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete demos_;
  }
  /// A short trial: small roadmap, fixed clock, a few simulated seconds.
  static TrialSetup shortTrial(long seed) {
    TrialSetup s;
    s.family = &family("baxter");
    s.model = model_;
    s.variant = variants::namedVariant("full");
    s.planner = s.family->planner;
    s.planner.initial_samples = 300;
    s.planner.max_vertices = 400;
    s.executor = s.family->executor;
    s.executor.clock = core::ClockKind::fixed;
    s.executor.record_wall_times = false;
    s.executor.time_cap = 6.0;
    s.seed = seed;
    s.capture_roadmap = true;
    return s;
  }
  static core::DemoSet* demos_;
  static core::TaskModel* model_;
};
core::DemoSet* RenderBaxter::demos_ = nullptr;
core::TaskModel* RenderBaxter::model_ = nullptr;

TEST_F(RenderBaxter, ShortTrialIsAWellFormedSvgWithTheSpoonPathSampleBySample) {
  const TrialSetup setup = shortTrial(0);
  const TrialOutcome outcome = runTrial(setup);
  const std::size_t samples = outcome.result.trace.q.size();
  ASSERT_GT(samples, 10u);
  const std::string svg = renderBaxter(setup, outcome, *demos_);

  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  ASSERT_GE(svg.size(), 7u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(tagNesting(svg), "");
  // Each of the three panels draws the executed path with one point per trace sample.
  for (const char* view : {"top", "side", "front"})
    EXPECT_EQ(pointsOf(svg, std::string("spoon-path-") + view), samples) << view;
  EXPECT_EQ(count(svg, "class='spoon-path'"), 3u);
  // The bowl where it started in every panel, and where it went once it moved.
  EXPECT_EQ(count(svg, "class='bowl-before'"), 3u);
  EXPECT_EQ(count(svg, "class='bowl-after'"), outcome.scenario->landmarksMoved() ? 3u : 0u);
  // Every demonstration in every panel, and the fixed scene's objects by name.
  EXPECT_EQ(count(svg, "class='demo'"), 3 * demos_->demos.size());
  for (const char* object : {"table", "torso_lower", "bucket_wall_0", "lamp_shade"})
    EXPECT_EQ(count(svg, std::string("class='") + object + "'"), 3u) << object;
  // The arm at least at the start and the end, in every panel.
  EXPECT_GE(count(svg, "class='arm'"), 6u);
  EXPECT_EQ(count(svg, "class='arm'") % 3, 0u);
  EXPECT_NE(svg.find("baxter seed 0"), std::string::npos);
}

TEST_F(RenderBaxter, NamesWithXmlCharactersAreEscaped) {
  TrialSetup setup = shortTrial(0);
  setup.variant.name = "a<b & 'c'";  // legal in a spec's variant object
  setup.executor.time_cap = 1.0;
  const std::string svg = renderBaxter(setup, runTrial(setup), *demos_);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;b &amp; &apos;c&apos;"), std::string::npos);
  EXPECT_EQ(tagNesting(svg), "");
}

TEST_F(RenderBaxter, KeepingOnePlanKeepsTheFirst) {
  TrialSetup setup = shortTrial(0);
  setup.executor.keep_plans = 1;  // keep_plans - 1 = 0: the stride must not divide by it
  const TrialOutcome outcome = runTrial(setup);
  ASSERT_GT(outcome.result.cycles.size(), 1u);
  ASSERT_EQ(outcome.result.plans.size(), 1u);
}

TEST_F(RenderBaxter, RefusesATrialOfAnotherFamily) {
  TrialSetup setup = shortTrial(0);
  TrialOutcome outcome;  // no scenario at all
  EXPECT_THROW(renderBaxter(setup, outcome, *demos_), core::InputError);
  EXPECT_THROW(renderTrial(setup, outcome, *demos_), core::InputError);
}

TEST(RenderNav2d, AShortTrialDrawsTheWorldItsPlansAndTheExecutedPath) {
  const Family& fam = family("nav2d");
  const core::DemoSet demos = fam.demonstrations(0);
  TrialSetup s;
  s.family = &fam;
  s.model = &testing::nav2dModel();
  s.variant = variants::namedVariant("full-serial");
  s.planner = fam.planner;
  s.planner.initial_samples = 600;
  s.executor = fam.executor;
  s.executor.clock = core::ClockKind::fixed;
  s.executor.record_wall_times = false;
  s.executor.time_cap = 60.0;
  s.seed = 1;
  s.capture_roadmap = true;
  const TrialOutcome outcome = runTrial(s);
  ASSERT_GT(outcome.result.trace.q.size(), 10u);
  const auto& d =
      dynamic_cast<const environments::nav2d::Nav2dScenario&>(*outcome.scenario).describe();
  const std::string svg = renderNav2d(s, outcome, demos);

  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(tagNesting(svg), "");
  // One red disc per obstacle, one faint dot per roadmap vertex.
  EXPECT_EQ(count(svg, "fill='#d64541' fill-opacity='0.85'/>"), d.obstacles.size());
  EXPECT_EQ(count(svg, "r='0.9'/>"), outcome.roadmap_vertices.size());
  // The beacon where it started (dashed) and where it is, an arrow when it jumped; the goal.
  EXPECT_EQ(count(svg, "stroke='#b08d00' stroke-width='2' stroke-dasharray='5,4'/>"), 1u);
  EXPECT_EQ(count(svg, "fill='#f2c500' stroke='#8a6d00'"), 1u);
  EXPECT_EQ(count(svg, "marker-end='url(#arrow)'"), d.moved ? 1u : 0u);
  EXPECT_EQ(count(svg, "r='4' fill='#1e7a2c'/>"), 1u);
  // Each demonstration and each kept plan is a polyline; the executed path is drawn in runs of
  // one task step each, at least one.
  EXPECT_EQ(count(svg, "stroke-dasharray='4,3' points='"), outcome.result.plans.size());
  EXPECT_GE(outcome.result.plans.size(), 1u);
  EXPECT_EQ(count(svg, "<polyline points='"), demos.demos.size());
  EXPECT_GE(count(svg, "stroke-linejoin='round' points='"), 1u);
  EXPECT_NE(svg.find("nav2d seed 1"), std::string::npos);
  EXPECT_EQ(renderTrial(s, outcome, demos), svg);
}

TEST(CmdRender, UnknownScenarioIsAOneLineError) {
  const std::filesystem::path out =
      std::filesystem::path(STRM_BINARY_DIR) / "test-output" / "render" / "never.svg";
  std::filesystem::remove(out);
  std::string err;
  EXPECT_NE(testing::runCli({"render", "--scenario", "mars", "--out", out.string()}, nullptr, &err),
            0);
  EXPECT_EQ(count(err, "\n"), 1u) << err;
  EXPECT_NE(err.find("mars"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace strm::experiments
