#pragma once
// The registry of named variants (Fig. 9's rows and ours), and the Registry built from the policy
// lists (variants/policies.hpp): the axes with their choices and docs, the validation of a
// VariantSpec, and the factory that composes a planner from it. Registered explicitly: the default
// registry is built from DefaultPolicies; another (a test's, with a toy policy appended) is built
// by Registry::of<Policies<...>>() (variants/registry_of.hpp) and handed to cli::run. The one
// search of a roadmap by policy and view name (strm plan, benchmarks, tests) goes through it too.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/environment.hpp"
#include "core/executor.hpp"
#include "core/product_view.hpp"
#include "core/replanning_planner.hpp"
#include "core/roadmap_costs.hpp"
#include "core/scenario.hpp"
#include "core/search.hpp"
#include "core/task_model.hpp"
#include "variants/policy_list.hpp"
#include "variants/search/dispatch.hpp"
#include "variants/variant.hpp"

namespace strm::variants {

struct NamedVariant {
  VariantSpec spec;
  std::string description;  ///< one line, e.g. the Fig. 9 row it reproduces
};

/// Every named variant, in the order tables list them.
const std::vector<NamedVariant>& namedVariants();
/// The variant called `name`; InputError listing the known names otherwise.
VariantSpec namedVariant(const std::string& name);

/// One policy axis of a variant: its field in a spec's variant object (and flag on the command
/// line), the VariantSpec member it sets, and its policies' names and docs, from the axis's list.
struct VariantAxis {
  std::string name;
  std::string VariantSpec::*member = nullptr;
  std::vector<PolicyInfo> choices;
};

/// An axis of a spec's variant objects that is not a planner policy: no VariantSpec member, and
/// nothing makePlanner reads. `model` picks the task model a trial's planner is handed, learned
/// before the trial starts (experiments/spec.hpp, SpecVariant); the planner reads whichever it is
/// handed through core::TaskModel. Listed after the policy axes, saying what it is, by `strm
/// variants` and the README's table.
struct LearningAxis {
  std::string name;
  std::string what;  ///< what kind of choice it is, shown beside the name
  std::vector<PolicyInfo> choices;
};
/// The learning axes, in the order lists show them: "model" (hmm | tp-gmm, core::ModelKind's).
const std::vector<LearningAxis>& learningAxes();

/// The policy lists at run time: a value built once from a Policies<...> type.
class Registry {
 public:
  /// The registry of `P` (a variants::Policies<...>); defined in variants/registry_of.hpp.
  template <class P>
  static Registry of();

  /// Every axis, in VariantSpec's order (search, sampling, view, loop, collision, validity,
  /// backend, prediction).
  const std::vector<VariantAxis>& axes() const { return axes_; }
  /// The axis called `name`, or nullptr.
  const VariantAxis* axis(std::string_view name) const;

  /// Throws InputError "<where>: unknown <axis> 'x' (known: a, b)" if any axis names no policy.
  void validate(const VariantSpec& spec, const std::string& where) const;
  /// The backend axis as the scenario's enum.
  core::CollisionBackend collisionBackend(const VariantSpec& spec) const;
  /// The loop axis applied to the executor's settings.
  void applyLoop(const VariantSpec& spec, core::ExecutorSettings& settings) const;
  /// The prediction axis applied to the executor's settings.
  void applyPrediction(const VariantSpec& spec, core::ExecutorSettings& settings) const;
  /// Cores a trial of `spec` keeps busy (its search policy's kThreads, else 1).
  int threads(const VariantSpec& spec) const;
  /// Search policy `policy` on product view `view`, as a function of a costed roadmap; InputError
  /// naming an unknown view (checked first) or policy, with the known names.
  SearchFn searchFunction(std::string_view policy, std::string_view view) const;
  /// One search of `graph` by policy `policy` on view `view` (searchFunction).
  core::SearchResult search(std::string_view policy, std::string_view view,
                            const core::CostedRoadmap& graph, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const;
  /// The part of view `view` of `graph` reachable from the query's start, every cost evaluated.
  core::MaterialisedGraph materialise(std::string_view view, const core::CostedRoadmap& graph,
                                      const core::SearchQuery& query,
                                      core::CostCounter& counter) const;
  /// Composes the planner: search policy x product view x sampler are static (templates), the
  /// collision axis wraps the environment, validity sets the roadmap's edge checks (the loop,
  /// prediction and backend axes are the executor's and the scenario's: applyLoop,
  /// applyPrediction, collisionBackend). `env` and
  /// `model` must outlive the planner.
  std::unique_ptr<core::ReplanningPlanner> makePlanner(const VariantSpec& spec,
                                                       const core::TaskModel& model,
                                                       const core::Environment& env,
                                                       const PlannerSettings& settings) const;

 private:
  std::vector<VariantAxis> axes_;
  std::unique_ptr<core::ReplanningPlanner> (*make_planner_)(const VariantSpec&,
                                                            const core::TaskModel&,
                                                            const core::Environment&,
                                                            const PlannerSettings&) = nullptr;
  core::CollisionBackend (*backend_)(const VariantSpec&) = nullptr;
  void (*apply_loop_)(const VariantSpec&, core::ExecutorSettings&) = nullptr;
  void (*apply_prediction_)(const VariantSpec&, core::ExecutorSettings&) = nullptr;
  int (*threads_)(const VariantSpec&) = nullptr;
  SearchFn (*search_)(std::string_view policy, std::string_view view) = nullptr;
  core::MaterialisedGraph (*materialise_)(std::string_view, const core::CostedRoadmap&,
                                          const core::SearchQuery&, core::CostCounter&) = nullptr;
};

/// The registry of DefaultPolicies (variants/policies.hpp): what strm runs.
const Registry& registry();

/// registry().collisionBackend(spec), registry().validate(spec, where),
/// registry().makePlanner(...).
core::CollisionBackend collisionBackend(const VariantSpec& spec);
void validate(const VariantSpec& spec, const std::string& where);
std::unique_ptr<core::ReplanningPlanner> makePlanner(const VariantSpec& spec,
                                                     const core::TaskModel& model,
                                                     const core::Environment& env,
                                                     const PlannerSettings& settings);

/// The names of the default registry's search policies and product views, in order.
const std::vector<std::string>& searchPolicyNames();
const std::vector<std::string>& productViewNames();
/// registry().search(...) and registry().materialise(...).
core::SearchResult runSearch(std::string_view policy, std::string_view view,
                             const core::CostedRoadmap& graph, const core::SearchQuery& query,
                             core::SearchWorkspace& workspace);
core::MaterialisedGraph materialiseView(std::string_view view, const core::CostedRoadmap& graph,
                                        const core::SearchQuery& query, core::CostCounter& counter);

/// The README's table of axes (Markdown: axis, policy, meaning; ending in a newline): the policy
/// axes, then the learning axes (learningAxes).
std::string axesMarkdown(const Registry& registry);
/// `strm variants`: the named variants with their choice on every axis, then every axis's
/// policies with their docs, then the learning axes' choices.
std::string variantsText(const Registry& registry);

}  // namespace strm::variants
