#pragma once
// One trial of an experiment, and its rows in the result schema (experiments/schema.hpp).
#include <memory>
#include <string>
#include <vector>

#include "core/executor.hpp"
#include "core/task_model.hpp"
#include "experiments/csv.hpp"
#include "experiments/families.hpp"
#include "variants/variant.hpp"

namespace strm::variants {
class Registry;
}  // namespace strm::variants

namespace strm::experiments {

struct TrialSetup {
  const Family* family = nullptr;
  const core::TaskModel* model = nullptr;
  core::ModelKind model_kind = core::ModelKind::kHmm;  ///< which learner made `model` (the row's)
  variants::VariantSpec variant;
  variants::PlannerSettings planner;
  core::ExecutorSettings executor;
  ScenarioSettings scenario;  ///< how the family generates the test case
  long seed = 0;
  double learn_ms = 0.0;         ///< recorded in the row (the model is learned once per experiment)
  bool capture_roadmap = false;  ///< keep the final roadmap in the outcome (for `strm render`)
  /// The policies the variant's names refer to; nullptr: variants::registry(), strm's own.
  const variants::Registry* registry = nullptr;
};

/// Update-period statistics of a trial's cycles, ms.
struct UpdateStats {
  double mean = 0, median = 0, p95 = 0, max = 0;
};
UpdateStats updateStats(const std::vector<core::CycleRecord>& cycles);

struct TrialOutcome {
  core::TrialResult result;
  double trial_wall_s = 0.0;
  std::unique_ptr<core::Scenario>
      scenario;  ///< the case as it ended (landmarks moved), for pictures
  std::vector<core::Vec> roadmap_vertices;  ///< the final spatial roadmap (when captured)
  std::vector<std::pair<int, int>> roadmap_edges;
  std::vector<core::Vec> guiding_path;  ///< the sampler's last guiding trajectory (when captured)
};

/// Generates the scenario for the seed, composes the planner, runs the closed loop. The trial's
/// generator is seeded from the scenario seed (and nothing else), so fixed-clock runs repeat.
TrialOutcome runTrial(const TrialSetup& setup);

/// The homotopy_changed field: for a nav2d trial whose beacon jumped and whose robot reached the
/// end, "1" when the path executed from the jump on and the plan the robot was committed to at
/// the jump (core::TrialResult::committed_at_move) differ in homotopy class relative to the
/// obstacles (environments::nav2d::homotopyDifference), else "0"; "" otherwise (other families,
/// no jump, unfinished trials).
std::string homotopyChanged(const TrialOutcome& outcome);

/// The trials.csv row (no newline) and the cycles.csv rows (each ending in a newline).
std::string trialRow(const TrialSetup& setup, const TrialOutcome& outcome);
std::string cycleRows(const TrialSetup& setup, const TrialOutcome& outcome);
/// The CSV header line for trials.csv / cycles.csv (no newline).
std::string trialHeader();
std::string cycleHeader();

}  // namespace strm::experiments
