#include "variants/registry.hpp"

#include <algorithm>

#include "variants/collision/ignored.hpp"
#include "variants/planner.hpp"
#include "variants/sampling/biased.hpp"
#include "variants/sampling/uniform.hpp"
#include "variants/search/registry.hpp"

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

const std::vector<std::string>& searchPolicies() { return searchPolicyNames(); }
const std::vector<std::string>& samplingPolicies() {
  static const std::vector<std::string> k = {"biased", "uniform"};
  return k;
}
const std::vector<std::string>& productViews() { return productViewNames(); }
const std::vector<std::string>& loopPolicies() {
  static const std::vector<std::string> k = {"replan", "open-loop"};
  return k;
}
const std::vector<std::string>& collisionPolicies() {
  static const std::vector<std::string> k = {"checked", "ignored"};
  return k;
}
const std::vector<std::string>& validityPolicies() {
  static const std::vector<std::string> k = {"eager", "lazy"};
  return k;
}
const std::vector<std::string>& collisionBackends() {
  static const std::vector<std::string> k = {"reference", "analytic"};
  return k;
}

namespace {
void check(const std::string& value, const std::vector<std::string>& valid, const char* axis,
           const std::string& where) {
  if (std::find(valid.begin(), valid.end(), value) != valid.end()) return;
  std::string list;
  for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
  throw InputError(where + ": unknown " + axis + " '" + value + "' (known: " + list + ")");
}
}  // namespace

core::CollisionBackend collisionBackend(const VariantSpec& spec) {
  validate(spec, "variant '" + spec.name + "'");
  return spec.backend == "analytic" ? core::CollisionBackend::kAnalytic
                                    : core::CollisionBackend::kReference;
}

void validate(const VariantSpec& spec, const std::string& where) {
  check(spec.search, searchPolicies(), "search", where);
  check(spec.sampling, samplingPolicies(), "sampling", where);
  check(spec.view, productViews(), "view", where);
  check(spec.loop, loopPolicies(), "loop", where);
  check(spec.collision, collisionPolicies(), "collision", where);
  check(spec.validity, validityPolicies(), "validity", where);
  check(spec.backend, collisionBackends(), "backend", where);
}

std::unique_ptr<core::ReplanningPlanner> makePlanner(const VariantSpec& spec,
                                                     const core::TaskModel& model,
                                                     const core::Environment& env,
                                                     const PlannerSettings& settings) {
  validate(spec, "variant '" + spec.name + "'");
  if (model.features().config_dim != env.dim() || model.features().point_dim != env.pointDim())
    throw InputError("task model has configuration/point dimension " +
                     std::to_string(model.features().config_dim) + "/" +
                     std::to_string(model.features().point_dim) + " but the robot has " +
                     std::to_string(env.dim()) + "/" + std::to_string(env.pointDim()));
  std::unique_ptr<core::Environment> owned;
  if (spec.collision == "ignored") owned = std::make_unique<ObstacleBlindEnvironment>(env);
  const core::Environment& planning_env = owned ? *owned : env;
  if (spec.sampling == "uniform")
    return std::make_unique<ComposedPlanner<UniformSampler>>(
        spec, model, planning_env, std::move(owned), settings, UniformSampler(planning_env));
  return std::make_unique<ComposedPlanner<BiasedSampler>>(
      spec, model, planning_env, std::move(owned), settings,
      BiasedSampler(model, planning_env, settings.biased));
}

}  // namespace strm::variants
