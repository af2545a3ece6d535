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
/// metres, 10 cm grid — and two time charts. Panels: every object of the scene as its projected
/// outline (table, torso, pedestal and head, the bucket's wall panels, the paper-towel roll, the
/// lamp shade), the bowl at its first position (dashed) and where it moved (solid), the
/// demonstrations' spoon-tip paths as recorded (thin; in the top view each demonstration's own
/// bowl dotted), the final roadmap's spoon tips (faint dots), the executed spoon-tip path coloured
/// by task step, markers where the bowl moved and where the dump happened (the checker's dump:
/// first sample after the scoop at Params::dump_tilt_deg), and the arm's chain of link frames
/// (FK of every frame, its collision capsules faint) at the start, the bowl's move, the dump and
/// the end. Charts against time: the spoon's tilt with the level and dump thresholds, and the tip's
/// horizontal distance to the bowl's current centre with the bowl radius; the demonstrations (each
/// against its own bowl, in its own time) thin; the time the tip is inside the bucket shaded.
/// In the SVG each panel's executed path is also one `<polyline class='spoon-path'
/// id='spoon-path-top|side|front'>` with one point per trace sample; the bowls are elements of
/// class 'bowl-before' / 'bowl-after', scene objects carry their name as class.
/// `outcome.scenario` must be a Baxter scenario; throws InputError otherwise.
std::string renderBaxter(const TrialSetup& setup, const TrialOutcome& outcome,
                         const core::DemoSet& demos);

/// renderNav2d or renderBaxter by the scenario's family; InputError for any other family.
std::string renderTrial(const TrialSetup& setup, const TrialOutcome& outcome,
                        const core::DemoSet& demos);

}  // namespace strm::experiments
