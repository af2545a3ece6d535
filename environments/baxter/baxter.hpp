#pragma once
// The Baxter powder-transfer task (paper §V-B, Figs. 7-9; docs/design.md §8): Baxter's left arm
// with a spoon scoops powder from a fixed bucket and dumps it into a bowl (the landmark) that is
// moved once mid-task, avoiding a paper-towel roll and a hanging lamp shade.
//
//   Params                       every number (params.hpp)
//   Arm                          URDF kinematics, spoon-tip Jacobian, DLS IK (kinematics.hpp)
//   Scene                        arm + FCL world as a core::Environment, d = 7, k = 3 (scene.hpp)
//   makeDemonstrations           the 11 synthetic demonstrations
//   makeScenario / BaxterScenario the seeded test cases and the success checker (scenario.hpp)
#include <memory>
#include <vector>

#include "core/demonstration.hpp"
#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "environments/baxter/kinematics.hpp"
#include "environments/baxter/params.hpp"
#include "environments/baxter/scenario.hpp"
#include "environments/baxter/scene.hpp"
#include "environments/baxter/task.hpp"

namespace strm::environments::baxter {

/// Feature blocks of the task: the 7 joint angles and the spoon tip relative to the bowl
/// (landmark 0 = bowl centre at rim height): n = 10, as in the paper.
core::FeatureSpec featureSpec();

/// The synthetic demonstrator (docs/design.md §8): Params::demonstrations demonstrations, each with
/// the bowl at a random permissible location. Keyframes relative to the bucket and the bowl (above
/// the bucket, dip in tilted, scoop level, lift, carry level, over the bowl, tilt to dump, back
/// level, retreat) are solved by damped-least-squares IK, each seeded by the previous solution,
/// and joined by a cubic Hermite spline in joint space sampled every Params::dt, with random
/// segment durations (+- timing_jitter) and keyframe positions (+- position_jitter). Every
/// frame is collision-free in the fixed scene without roll or lamp (neither is present when
/// demonstrating). Deterministic for a seed. Throws InputError if the parameters make it
/// impossible (e.g. an unreachable region).
core::DemoSet makeDemonstrations(const Params& params, long seed);

/// One demonstration as makeDemonstrations makes them, with the bowl at `bowl_xy` (m) and the
/// noise drawn from `seed`. Throws InputError if 50 noise draws give no feasible one.
core::Demonstration demonstrateAt(const Params& params, const Eigen::Vector2d& bowl_xy, long seed);

/// One test case (see BaxterScenario).
std::unique_ptr<core::Scenario> makeScenario(const Params& params, long seed);

/// The default test cases' seeds: 0 .. Params::cases - 1.
std::vector<long> defaultSeeds(const Params& params);

/// Recommended learning settings for this task: S = 24 states; shrinkage 1e-3 (feature units are
/// rad and m, so 1e-3 is (0.03 rad)^2 or (3 cm)^2; see the definition for why not smaller).
core::LearnSettings learnSettings();

}  // namespace strm::environments::baxter
