// The policy lists (variants/policies.hpp) are the one declaration of every axis: the registry,
// `strm variants`, `strm run --help`, the README's table and the errors are derived from them, and
// a registry extended outside variants/ (here by a toy search policy) runs the new policy by name
// through strm run's and strm plan's own code.
#include "variants/registry.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/cli.hpp"
#include "variants/policies.hpp"
#include "variants/registry_of.hpp"

namespace strm::variants {
namespace {

/// Searches run by the toy policy below, over every thread (bidirectional searches may not be
/// the toy's, but the toy itself runs on the caller's thread).
std::atomic<int> toy_searches{0};

/// A toy search policy declared in the test tree: Dijkstra, counting its calls.
struct ToySearch {
  static constexpr std::string_view kName = "toy";
  static constexpr std::string_view kDoc = "Dijkstra that counts its calls (a test's policy)";
  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    ++toy_searches;
    return Dijkstra{}.search(view, query, workspace);
  }
};
static_assert(core::SearchPolicy<ToySearch>);

using ToyPolicies = Policies<Append<SearchPolicies, ToySearch>>;
// A name picks one policy: Registry::of refuses a list in which two share it.
static_assert(distinctNames(Append<SearchPolicies, ToySearch>{}));
static_assert(!distinctNames(PolicyList<ToySearch, Dijkstra, ToySearch>{}));

const Registry& toyRegistry() {
  static const Registry kToy = Registry::of<ToyPolicies>();
  return kToy;
}

std::string sourceFile(const std::string& path) {
  std::ifstream in(std::string(STRM_SOURCE_DIR) + "/" + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PolicyList, NamesDocsAndTheKnownListFollowTheDeclarationOrder) {
  EXPECT_EQ(names<SearchPolicies>(),
            (std::vector<std::string>{"dijkstra", "bidijkstra", "bidijkstra-par", "biastar",
                                      "incremental"}));
  EXPECT_EQ(knownList<Samplers>(), "biased, uniform");
  EXPECT_EQ(infos<LoopPolicies>().at(1).name, "open-loop");
  EXPECT_EQ(infos<LoopPolicies>().at(1).doc, std::string(OpenLoop::kDoc));
  EXPECT_TRUE(contains<ProductViews>("spatial-only"));
  EXPECT_FALSE(contains<ProductViews>("kron"));
  EXPECT_EQ((names<Append<SearchPolicies, ToySearch>>().back()), "toy");
}

TEST(PolicyList, DispatchRoutesEachNameToItsTypeAndRefusesOthersListingTheKnownOnes) {
  for (const std::string& name : names<CollisionBackends>())
    EXPECT_EQ(
        dispatch<CollisionBackends>(
            "backend", name, []<class B>(std::type_identity<B>) { return std::string(B::kName); }),
        name);
  try {
    dispatch<Samplers>("sampling", "gaussian", [](auto) { return 0; });
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "unknown sampling 'gaussian' (known: biased, uniform)");
  }
}

TEST(Registry, EveryAxisIsItsListInVariantSpecOrder) {
  const std::vector<VariantAxis>& axes = registry().axes();
  ASSERT_EQ(axes.size(), 9u);
  const std::vector<std::vector<PolicyInfo>> lists = {
      infos<SearchPolicies>(),    infos<Samplers>(),           infos<ProductViews>(),
      infos<LoopPolicies>(),      infos<CollisionPolicies>(),  infos<ValidityPolicies>(),
      infos<CollisionBackends>(), infos<PredictionPolicies>(), infos<RevalidationPolicies>()};
  const std::vector<std::string> names = {"search",  "sampling",   "view",
                                          "loop",    "collision",  "validity",
                                          "backend", "prediction", "revalidation"};
  for (std::size_t i = 0; i < axes.size(); ++i) {
    EXPECT_EQ(axes[i].name, names[i]);
    EXPECT_EQ(axes[i].choices, lists[i]) << axes[i].name;
  }
  // Every named variant's choices are registered (and `full` holds VariantSpec's defaults).
  for (const NamedVariant& v : namedVariants()) EXPECT_NO_THROW(validate(v.spec, v.spec.name));
  EXPECT_EQ(namedVariant("full"), VariantSpec{});
}

TEST(Registry, TheLoopAndBackendAxesAreTheirPoliciesEffects) {
  VariantSpec spec;
  core::ExecutorSettings exec;
  spec.loop = "open-loop";
  registry().applyLoop(spec, exec);
  EXPECT_EQ(exec.loop, core::Loop::kOpenLoop);
  spec.loop = "replan";
  registry().applyLoop(spec, exec);
  EXPECT_EQ(exec.loop, core::Loop::kReplan);
  spec.backend = "analytic";
  EXPECT_EQ(registry().collisionBackend(spec), core::CollisionBackend::kAnalytic);
  EXPECT_EQ(registry().threads(spec), 2);  // bidijkstra-par
  spec.search = "dijkstra";
  EXPECT_EQ(registry().threads(spec), 1);
  spec.loop = "sometimes";
  EXPECT_THROW(registry().applyLoop(spec, exec), core::InputError);
}

TEST(Registry, TheReadmeCarriesExactlyTheGeneratedTableOfAxes) {
  const std::string text = sourceFile("README.md");
  const std::string begin = "<!-- axes-table:begin -->\n", end = "<!-- axes-table:end -->";
  const auto b = text.find(begin), e = text.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(text.substr(b + begin.size(), e - b - begin.size()), axesMarkdown(registry()))
      << "regenerate with: strm variants --markdown";
  // The spec table's variant row (docs/specs.md) names every field of a variant object, in
  // order: the name, the base, every policy axis, every learning axis.
  std::string fields = "`{\"name\", \"base\"";
  for (const VariantAxis& a : registry().axes()) fields += ", \"" + a.name + "\"";
  for (const LearningAxis& a : learningAxes()) fields += ", \"" + a.name + "\"";
  EXPECT_NE(sourceFile("docs/specs.md")
                .find("| `variants` | names from `strm variants`, or objects " + fields + "}`"),
            std::string::npos)
      << fields;
}

/// What `strm variants` and `strm run --help` say of `reg`'s axes, checked against its lists.
void expectListedEverywhere(const Registry& reg) {
  std::string variants_out, help_out, markdown;
  ASSERT_EQ(testing::runCli({"variants"}, &variants_out, nullptr, reg), 0);
  ASSERT_EQ(testing::runCli({"run", "--help"}, &help_out, nullptr, reg), 0);
  ASSERT_EQ(testing::runCli({"variants", "--markdown"}, &markdown, nullptr, reg), 0);
  EXPECT_EQ(markdown, axesMarkdown(reg));
  EXPECT_NE(variants_out.find(variantsText(reg)), std::string::npos);
  for (const VariantAxis& a : reg.axes()) {
    std::string choices;
    for (const PolicyInfo& p : a.choices) {
      choices += (choices.empty() ? "" : " | ") + p.name;
      EXPECT_NE(variants_out.find("    " + p.name), std::string::npos) << p.name;
      EXPECT_NE(variants_out.find(p.doc), std::string::npos) << p.doc;
    }
    EXPECT_NE(help_out.find("--" + a.name + " POLICY\n      override: " + choices + "\n"),
              std::string::npos)
        << a.name;
  }
}

TEST(Registry, StrmVariantsAndRunHelpListEveryPolicyOfEveryAxis) {
  expectListedEverywhere(registry());
}

TEST(Registry, AToyPolicyFromTheTestTreeIsListedAndRunByNameThroughStrmRun) {
  expectListedEverywhere(toyRegistry());
  std::string out, err;
  const std::vector<std::string> trial = {
      "run",   "--scenario", "nav2d", "--seed", "1", "--search",     "toy", "--clock",
      "fixed", "--n0",       "300",   "--k",    "5", "--max-cycles", "40",  "--json"};
  // strm's own registry does not know it.
  EXPECT_EQ(testing::runCli(trial, &out, &err), 2);
  EXPECT_NE(err.find("unknown search 'toy' (known: dijkstra, bidijkstra, bidijkstra-par, "
                     "biastar, incremental)"),
            std::string::npos)
      << err;
  // The extended one runs it: every cycle's search is the toy's.
  toy_searches = 0;
  ASSERT_EQ(testing::runCli(trial, &out, &err, toyRegistry()), 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["search"], "toy");
  const int cycles = j["cycles"].get<int>();
  EXPECT_GT(cycles, 0);
  EXPECT_GE(toy_searches.load(), cycles);
  EXPECT_LE(toy_searches.load(), 2 * cycles);  // at most one fallback search per cycle
}

TEST(Registry, AToyPolicyFromTheTestTreeSearchesOneRoadmapThroughStrmPlan) {
  std::string out, err;
  const std::vector<std::string> plan = {
      "plan",     "--scenario", "plane",    "--seed", "4",        "--samples", "150",
      "--states", "6",          "--radius", "0.12",   "--policy", "toy"};
  EXPECT_EQ(testing::runCli(plan, &out, &err), 2);
  EXPECT_NE(err.find("unknown --policy 'toy' (known: dijkstra, bidijkstra, bidijkstra-par, "
                     "biastar, incremental)"),
            std::string::npos)
      << err;
  toy_searches = 0;
  ASSERT_EQ(testing::runCli(plan, &out, &err, toyRegistry()), 0) << err;
  EXPECT_EQ(toy_searches.load(), 1);  // strm plan's one search is the toy's
  // ... and it finds what Dijkstra finds on the same roadmap: "<policy> on cartesian: found, cost
  // C, P points".
  std::vector<std::string> dijkstra = plan;
  dijkstra.back() = "dijkstra";
  std::string want;
  ASSERT_EQ(testing::runCli(dijkstra, &want, &err), 0) << err;
  const auto answer = [](const std::string& text, const std::string& policy) {
    const std::size_t at = text.find(policy + " on cartesian: ");
    return at == std::string::npos
               ? std::string()
               : text.substr(at + policy.size(), text.find('\n', at) - at - policy.size());
  };
  EXPECT_NE(answer(out, "toy").find("found, cost"), std::string::npos) << out;
  EXPECT_EQ(answer(out, "toy"), answer(want, "dijkstra"));
}

}  // namespace
}  // namespace strm::variants
