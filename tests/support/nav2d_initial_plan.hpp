#pragma once
// nav2d case 1 as the baseline tests use it: the family's model (demo seed 0), the scenario and
// strm's initial plan with the full variant, made once per test process (after OMPL's global
// generator is seeded, so every baseline test starts from the same state).
#include <ompl/util/RandomNumbers.h>

#include <memory>

#include "experiments/baselines/baseline.hpp"
#include "experiments/families.hpp"
#include "variants/registry.hpp"

namespace strm::testing {

struct Nav2dInitialPlan {
  core::TaskModel model;
  std::unique_ptr<core::Scenario> scenario;
  experiments::baselines::StrmPlan plan;
};

inline const Nav2dInitialPlan& nav2dInitialPlan() {
  static const Nav2dInitialPlan kCase = [] {
    ompl::RNG::setSeed(7);  // OMPL's generator is global; seed it before any planner exists
    const experiments::Family& fam = experiments::family("nav2d");
    core::TaskModel model = core::learnTaskModel(fam.demonstrations(0), fam.learn);
    std::unique_ptr<core::Scenario> scenario = fam.scenario(1, fam.scenario_settings);
    experiments::baselines::StrmPlan plan = experiments::baselines::runStrmInitialPlan(
        *scenario, model, variants::namedVariant("full"), fam.planner, 1);
    return Nav2dInitialPlan{std::move(model), std::move(scenario), std::move(plan)};
  }();
  return kCase;
}

}  // namespace strm::testing
