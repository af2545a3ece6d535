#pragma once
// The registry of named variants (Fig. 9's rows and ours) and of the choices on every axis, and
// the factory that composes a planner from them. Registered explicitly, in one table.
#include <memory>
#include <string>
#include <vector>

#include "core/environment.hpp"
#include "core/planner.hpp"
#include "core/scenario.hpp"
#include "core/task_model.hpp"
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

/// The valid choices per axis.
const std::vector<std::string>& searchPolicies();
const std::vector<std::string>& samplingPolicies();
const std::vector<std::string>& productViews();
const std::vector<std::string>& loopPolicies();
const std::vector<std::string>& collisionPolicies();
const std::vector<std::string>& validityPolicies();
const std::vector<std::string>& collisionBackends();

/// The backend axis as the scenario's enum ("reference" or "analytic").
core::CollisionBackend collisionBackend(const VariantSpec& spec);

/// Throws InputError naming `where`, the axis and the valid choices if any axis is unknown.
void validate(const VariantSpec& spec, const std::string& where);

/// Composes the planner: search policy x product view x sampler are static (templates), the
/// collision axis wraps the environment, the loop axis is the executor's (see loop.hpp).
/// `env` and `model` must outlive the planner.
std::unique_ptr<core::ReplanningPlanner> makePlanner(const VariantSpec& spec,
                                                     const core::TaskModel& model,
                                                     const core::Environment& env,
                                                     const PlannerSettings& settings);

}  // namespace strm::variants
