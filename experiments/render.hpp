#pragma once
// Fig. 6-style pictures of trials, as standalone SVG.
#include <string>

#include "core/demonstration.hpp"
#include "experiments/trial.hpp"

namespace strm::experiments {

/// A nav2d trial: regions, obstacles, the beacon before (dashed) and after its jump, the goal, the
/// demonstrations (thin, in their own landmark frames), the final roadmap (faint), a few of the
/// plans along the way (dashed) and the executed path coloured by task step.
/// `outcome.scenario` must be a nav2d scenario; throws InputError otherwise.
std::string renderNav2d(const TrialSetup& setup, const TrialOutcome& outcome,
                        const core::DemoSet& demos);

}  // namespace strm::experiments
