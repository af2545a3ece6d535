#include "variants/registry.hpp"

#include <cstdio>

#include "variants/registry_of.hpp"

namespace strm::variants {

using core::InputError;

const std::vector<NamedVariant>& namedVariants() {
  static const std::vector<NamedVariant> kVariants = {
      {{"full", "bidijkstra-par", "biased", "cartesian", "replan", "checked"},
       "Fig. 9 'Full Method': parallel bidirectional Dijkstra, biased sampling, Cartesian product"},
      {{"no-bidirectional", "dijkstra", "biased", "cartesian", "replan", "checked"},
       "Fig. 9 'No Bidirectional Search': unidirectional Dijkstra"},
      {{"no-obstacle-avoidance", "bidijkstra-par", "biased", "cartesian", "replan", "ignored"},
       "Fig. 9 'No Obstacle Avoidance': the roadmap skips obstacle checks"},
      {{"no-biased-sampling", "bidijkstra-par", "uniform", "cartesian", "replan", "checked"},
       "Fig. 9 'No Biased Sampling': uniform samples in the configuration bounds"},
      {{"no-replanning", "bidijkstra-par", "biased", "cartesian", "open-loop", "checked"},
       "Fig. 9 'No Replanning': one plan for the initial landmarks, executed open loop"},
      {{"no-temporal-roadmap", "bidijkstra-par", "biased", "spatial-only", "replan", "checked"},
       "Fig. 6b: spatial roadmap only, time step by the alignment heuristic"},
      {{"tensor", "bidijkstra-par", "biased", "tensor", "replan", "checked"},
       "§IV-A aside: tensor product of the roadmaps instead of the Cartesian product"},
      {{"full-astar", "biastar", "biased", "cartesian", "replan", "checked"},
       "ours: bidirectional A* with a task-derived admissible heuristic (the paper's future work)"},
      {{"full-serial", "bidijkstra", "biased", "cartesian", "replan", "checked"},
       "ours: bidirectional Dijkstra on one thread (isolates the gain of the second core)"},
      {{"fast", "incremental", "biased", "cartesian", "replan", "checked", "lazy", "analytic"},
       "ours: the fast cycle: incremental search, lazy edge validity, the analytic checker"},
  };
  return kVariants;
}

VariantSpec namedVariant(const std::string& name) {
  std::string known;
  for (const NamedVariant& v : namedVariants()) {
    if (v.spec.name == name) return v.spec;
    known += (known.empty() ? "" : ", ") + v.spec.name;
  }
  throw InputError("unknown variant '" + name + "' (known: " + known + ")");
}

const std::vector<LearningAxis>& learningAxes() {
  static const std::vector<LearningAxis> kAxes = {
      {"model",
       "learned before the trial, not a planner policy; docs/models.md",
       {{core::modelKindName(core::ModelKind::kHmm),
         "the paper's left-to-right HMM of Gaussians, learned by segmental k-means (the default: "
         "a variant that sets no model takes params.model)"},
        {core::modelKindName(core::ModelKind::kTpGmm),
         "a task-parameterized left-to-right HMM: Gaussians in the world's and every landmark's "
         "frame, learned by EM in all frames at once, fused at the sensed landmarks"}}},
  };
  return kAxes;
}

const Registry& registry() {
  static const Registry kDefault = Registry::of<DefaultPolicies>();
  return kDefault;
}

const VariantAxis* Registry::axis(std::string_view name) const {
  for (const VariantAxis& a : axes_)
    if (a.name == name) return &a;
  return nullptr;
}

void Registry::validate(const VariantSpec& spec, const std::string& where) const {
  for (const VariantAxis& a : axes_) {
    const std::string& value = spec.*a.member;
    std::string list;
    bool known = false;
    for (const PolicyInfo& p : a.choices) {
      known = known || p.name == value;
      list += (list.empty() ? "" : ", ") + p.name;
    }
    if (!known)
      throw InputError(where + ": unknown " + a.name + " '" + value + "' (known: " + list + ")");
  }
}

core::CollisionBackend Registry::collisionBackend(const VariantSpec& spec) const {
  validate(spec, "variant '" + spec.name + "'");
  return backend_(spec);
}

void Registry::applyLoop(const VariantSpec& spec, core::ExecutorSettings& settings) const {
  validate(spec, "variant '" + spec.name + "'");
  apply_loop_(spec, settings);
}

void Registry::applyPrediction(const VariantSpec& spec, core::ExecutorSettings& settings) const {
  validate(spec, "variant '" + spec.name + "'");
  apply_prediction_(spec, settings);
}

int Registry::threads(const VariantSpec& spec) const {
  validate(spec, "variant '" + spec.name + "'");
  return threads_(spec);
}

SearchFn Registry::searchFunction(std::string_view policy, std::string_view view) const {
  return search_(policy, view);
}

core::SearchResult Registry::search(std::string_view policy, std::string_view view,
                                    const core::CostedRoadmap& graph,
                                    const core::SearchQuery& query,
                                    core::SearchWorkspace& workspace) const {
  return search_(policy, view)(graph, query, workspace);
}

core::MaterialisedGraph Registry::materialise(std::string_view view,
                                              const core::CostedRoadmap& graph,
                                              const core::SearchQuery& query,
                                              core::CostCounter& counter) const {
  return materialise_(view, graph, query, counter);
}

std::unique_ptr<core::ReplanningPlanner> Registry::makePlanner(
    const VariantSpec& spec, const core::TaskModel& model, const core::Environment& env,
    const PlannerSettings& settings) const {
  validate(spec, "variant '" + spec.name + "'");
  if (model.features().config_dim != env.dim() || model.features().point_dim != env.pointDim())
    throw InputError("task model has configuration/point dimension " +
                     std::to_string(model.features().config_dim) + "/" +
                     std::to_string(model.features().point_dim) + " but the robot has " +
                     std::to_string(env.dim()) + "/" + std::to_string(env.pointDim()));
  return make_planner_(spec, model, env, settings);
}

core::CollisionBackend collisionBackend(const VariantSpec& spec) {
  return registry().collisionBackend(spec);
}

void validate(const VariantSpec& spec, const std::string& where) {
  registry().validate(spec, where);
}

std::unique_ptr<core::ReplanningPlanner> makePlanner(const VariantSpec& spec,
                                                     const core::TaskModel& model,
                                                     const core::Environment& env,
                                                     const PlannerSettings& settings) {
  return registry().makePlanner(spec, model, env, settings);
}

namespace {
std::vector<std::string> choiceNames(const char* axis) {
  std::vector<std::string> out;
  for (const PolicyInfo& p : registry().axis(axis)->choices) out.push_back(p.name);
  return out;
}
}  // namespace

const std::vector<std::string>& searchPolicyNames() {
  static const std::vector<std::string> kNames = choiceNames("search");
  return kNames;
}

const std::vector<std::string>& productViewNames() {
  static const std::vector<std::string> kNames = choiceNames("view");
  return kNames;
}

core::SearchResult runSearch(std::string_view policy, std::string_view view,
                             const core::CostedRoadmap& graph, const core::SearchQuery& query,
                             core::SearchWorkspace& workspace) {
  return registry().search(policy, view, graph, query, workspace);
}

core::MaterialisedGraph materialiseView(std::string_view view, const core::CostedRoadmap& graph,
                                        const core::SearchQuery& query,
                                        core::CostCounter& counter) {
  return registry().materialise(view, graph, query, counter);
}

std::string axesMarkdown(const Registry& registry) {
  std::string o = "| axis | policy | meaning |\n|---|---|---|\n";
  for (const VariantAxis& a : registry.axes())
    for (const PolicyInfo& p : a.choices)
      o += "| `" + a.name + "` | `" + p.name + "` | " + p.doc + " |\n";
  for (const LearningAxis& a : learningAxes())
    for (const PolicyInfo& p : a.choices)
      o += "| `" + a.name + "` | `" + p.name + "` | *" + a.what + "*: " + p.doc + " |\n";
  return o;
}

std::string variantsText(const Registry& registry) {
  std::string axes;
  for (const VariantAxis& a : registry.axes()) axes += (axes.empty() ? "" : ", ") + a.name;
  std::string o = "named variants (" + axes + "):\n";
  char line[512];
  for (const NamedVariant& v : namedVariants()) {
    std::string choices;
    for (const VariantAxis& a : registry.axes())
      choices += (choices.empty() ? "" : ", ") + v.spec.*a.member;
    std::snprintf(line, sizeof line, "  %-22s %s\n  %-22s   %s\n", v.spec.name.c_str(),
                  choices.c_str(), "", v.description.c_str());
    o += line;
  }
  o += "\naxes (a spec's variant field and strm run's flag; the policies and what they do):\n";
  for (const VariantAxis& a : registry.axes()) {
    o += "  " + a.name + "\n";
    for (const PolicyInfo& p : a.choices) {
      std::snprintf(line, sizeof line, "    %-16s %s\n", p.name.c_str(), p.doc.c_str());
      o += line;
    }
  }
  o += "\nlearning axes (a spec's variant field, or flag --task-model; named variants set none):\n";
  for (const LearningAxis& a : learningAxes()) {
    o += "  " + a.name + "  (" + a.what + ")\n";
    for (const PolicyInfo& p : a.choices) {
      std::snprintf(line, sizeof line, "    %-16s %s\n", p.name.c_str(), p.doc.c_str());
      o += line;
    }
  }
  return o;
}

}  // namespace strm::variants
