#pragma once
// Pictures of trials, as standalone SVG: nav2d in the style of the paper's Fig. 6, Baxter as a
// top view and two side views of the scene (Fig. 8's layout).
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

/// A Baxter trial in three orthographic panels — top (x-y), side (x-z) and front (y-z), base frame,
/// metres, 10 cm grid: every object of the scene as its projected outline (table, torso, pedestal
/// and head, the bucket's wall panels, the paper-towel roll, the lamp shade), the bowl at its first
/// position (dashed) and where it moved (solid), the demonstrations' spoon-tip paths (thin, as
/// recorded, each towards its own bowl, drawn dotted in the top view), the final roadmap's tips
/// (faint dots), the executed spoon-tip path coloured by task step, markers where the bowl moved
/// and where the dump happened, and the arm's link chain (FK of every frame, with its collision
/// capsules faint) at the start, the bowl's move, the dump and the end. In the SVG every panel's
/// executed path is also one `<polyline class='spoon-path'>` with one point per trace sample, and
/// the bowls are elements of class 'bowl-before' / 'bowl-after'.
/// `outcome.scenario` must be a Baxter scenario; throws InputError otherwise.
std::string renderBaxter(const TrialSetup& setup, const TrialOutcome& outcome,
                         const core::DemoSet& demos);

/// renderNav2d or renderBaxter by the scenario's family; InputError for any other family.
std::string renderTrial(const TrialSetup& setup, const TrialOutcome& outcome,
                        const core::DemoSet& demos);

}  // namespace strm::experiments
