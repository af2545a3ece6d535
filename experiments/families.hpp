#pragma once
// The scenario families an experiment can name ("nav2d", "baxter"): each brings its demonstrator,
// test-case generator, learning settings and planner defaults. Registered explicitly.
//
// Defaults, each written once: a trial parameter's default (experiments/params.cpp) is its
// setting's initializer (PlannerSettings, ExecutorSettings, ..., and for learning the
// environment's learnSettings()) unless a family's table of values (Family::values, in
// families.cpp) gives it another; `strm params` shows the result per family.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/executor.hpp"
#include "core/json_io.hpp"
#include "core/motion.hpp"
#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "variants/variant.hpp"

namespace strm::experiments {

/// nav2d's obstacle placement (environments::nav2d::Placement), named as in specs.
enum class Nav2dPlacement {
  paper,       ///< "paper": obstacles anywhere but over the start, the goal and the beacon disc
  clear_loop,  ///< "clear-loop": no obstacle within ~2.1 m of the beacon (the whole loop)
};

/// The settings of a family's test-case generator that a spec may set (parameters of group
/// `scenario`; each names the one family it applies to). Defaults are the benchmark's.
struct ScenarioSettings {
  Nav2dPlacement nav2d_placement = Nav2dPlacement::paper;  ///< nav2d only
  /// How the task's landmark moves from its trigger on (docs/design.md §17).
  core::MotionKind landmark_motion = core::MotionKind::kJump;
  /// Speed of a moving landmark, as a fraction of the family's demonstrations' mean task-point
  /// speed (core::meanTaskPointSpeed of its demonstrations for demo seed 0).
  double landmark_speed = 0.2;
  /// Moving obstacles (docs/design.md §18): how many (0: none, the paper's world), how they move
  /// and their speed, in the same unit as landmark_speed.
  int moving_obstacles = 0;
  core::MotionKind obstacle_motion = core::MotionKind::kConstantVelocity;
  double obstacle_speed = 0.3;
  /// nav2d, landmark extrapolation (docs/models.md): 0, the test case's beacon is drawn from the
  /// demonstrations' beacon region; m > 0, from that region moved right (+x) by its width plus
  /// m, so that every test beacon is at least m from every demonstrated one in x.
  double extrapolation_margin = 0.0;
};

/// A family's value of one trial parameter, by the parameter's spec name, in its spec spelling.
struct FamilyValue {
  std::string param;
  core::json_io::Json value;
};

struct Family {
  std::string name;
  std::string description;
  std::function<core::DemoSet(long seed)> demonstrations;
  /// The demonstrator making `count` (>= 1) demonstrations instead of its default number; the
  /// `demonstrations` parameter (learn.demonstrations) picks it (familyDemonstrations).
  std::function<core::DemoSet(long seed, int count)> demonstrations_of;
  /// The test case of a seed, generated with `settings` (the fields of other families ignored).
  std::function<std::unique_ptr<core::Scenario>(long seed, const ScenarioSettings& settings)>
      scenario;
  /// p(q) of the family's robot, for demonstration files without task points.
  std::function<core::Vec(const core::Vec&)> task_point;
  /// Mean task-point speed of the family's demonstrations for demo seed 0, m/s: the unit of the
  /// speed settings of moving objects. Computed on first use.
  std::function<double()> task_point_speed;
  core::LearnSettings learn;
  variants::PlannerSettings planner;
  core::ExecutorSettings executor;
  ScenarioSettings scenario_settings;
  /// Where the family departs from the settings' defaults; learn, planner, executor and
  /// scenario_settings above are the defaults with these applied.
  std::vector<FamilyValue> values;
  std::vector<long> default_seeds;
};

/// The demonstrations a trial learns from: `learn.demonstrations` of them (0 or the family's
/// default number: Family::demonstrations itself) for `seed`.
core::DemoSet familyDemonstrations(const Family& f, long seed, const core::LearnSettings& learn);

/// Every family, in a fixed order.
const std::vector<Family>& families();
/// The family called `name`; InputError listing the known names otherwise.
const Family& family(const std::string& name);

}  // namespace strm::experiments
