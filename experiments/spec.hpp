#pragma once
// Experiment specs (docs/design.md §9): which scenario family, seeds, variants and parameters a
// sweep runs, and where it writes. Parsed from JSON once, at the edge; every error names the field.
#include <optional>
#include <string>
#include <vector>

#include "core/executor.hpp"
#include "core/task_model.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"
#include "variants/variant.hpp"

namespace strm::experiments {

/// A resolved experiment. JSON fields (unknown fields are refused):
///   name           string   label of the experiment (default: the file's stem)
///   scenario       string   scenario family: "nav2d" | "baxter"                     (required)
///   seeds          [int] or {"first": int, "count": int}   test-case seeds          (required)
///   variants       [string | object]  named variants (see `strm variants`) or objects
///                  {"name", "base", "search", "sampling", "view", "loop", "collision",
///                  "validity", "backend", "prediction", "revalidation", "model"} where every
///                  policy axis not given takes the value of the named variant "base" (default
///                  "full"), and "model" (hmm | tp-gmm) is the task model the variant's trials
///                  plan with, when it sets one (else the spec's params.model, or the sweep
///                  point's) (required)
///   seed_set       string   "report" (every seed >= kFirstReportSeed: seeds no setting was tuned
///                  on, docs/design.md §12) or "development" (every seed < kDevelopmentSeedEnd);
///                  when absent it is inferred from the seeds ("mixed" if they are of neither set)
///   demo_seed      int      seed of the demonstrator whose demonstrations are learned (default 0)
///   params         object   overrides of the family's defaults, all optional:
///       n0 (int >= 1), k (int >= 0), eps (> 0), states (int >= 2), shrinkage (> 0),
///       gamma (> 0), smoothness (>= 0), quadrature_points (1..32), deadline_ms (> 0),
///       clock ("real" | "fixed" | "scaled"), fixed_period_ms (> 0), slowdown (> 0, the scaled
///       clock's), time_cap_s (> 0), max_cycles (int >= 1), connection, connect_k,
///       max_neighbors (int >= 0, 0 = every neighbour within eps), guide_vertices (bool),
///       max_vertices (int >= 1; the roadmap stops growing there, so every n0 must be <= it),
///       placement (nav2d only: "paper" | "clear-loop"); `strm params` lists them all
///   sweep          object   optional axes {"n0": [int, ...], "slowdown": [number, ...], "<param>":
///                  [value, ...], ...}: every variant x seed is run at each point of their product;
///                  a slowdown axis needs the scaled clock; any other parameter of "params" may be
///                  an axis (values checked as there), and a trial's variant label then carries
///                  its point ("fast landmark_speed=0.4 sensor_noise=0.02")
///   output         string   run folder (default "results/runs/<name>")
/// docs/design.md §12: settings are tuned on development seeds [0, kDevelopmentSeedEnd); reported
/// figures come from report seeds [kFirstReportSeed, ...).
inline constexpr long kDevelopmentSeedEnd = 1000;
inline constexpr long kFirstReportSeed = 100000;

/// A "sweep" axis over a parameter other than n0 and slowdown: its values in the unit shown
/// (`Param::get`'s), in the spec's order.
struct ParamAxis {
  std::string name;
  std::vector<double> values;
};

/// A variant of a spec: the planner's choices (the VariantSpec makePlanner reads) and the task
/// model its trials plan with when the variant object sets one. The model is a learning choice,
/// made before the trial starts; the planner never sees it (it reads whatever TaskModel it is
/// handed, through one interface).
struct SpecVariant : variants::VariantSpec {
  std::optional<core::ModelKind> model;  ///< nullopt: the learn setting of the trial's point
};

struct Spec {
  std::string name;
  std::string scenario;
  std::vector<long> seeds;
  std::string seed_set;  ///< "report", "development" or (inferred only) "mixed"
  std::vector<SpecVariant> variants;
  long demo_seed = 0;
  variants::PlannerSettings planner;
  core::LearnSettings learn;
  core::ExecutorSettings executor;
  ScenarioSettings scenario_settings;
  std::vector<int> n0_sweep;           ///< empty: just planner.initial_samples
  std::vector<double> slowdown_sweep;  ///< empty: just executor.slowdown
  /// The other axes, in the spec's order; their points are the product, the last axis fastest.
  std::vector<ParamAxis> param_sweep;
  std::string output;
  std::string source_json;  ///< the resolved spec, as written to meta.json
};

/// Parses and validates a spec. `where` names the source in errors; the family's defaults are
/// applied before the overrides in "params".
Spec parseSpec(const std::string& text, const std::string& where, const std::string& default_name);
Spec loadSpec(const std::string& path);

/// The points of `spec.param_sweep` (one empty point when it has none): one value per axis.
std::vector<std::vector<double>> paramPoints(const Spec& spec);
/// The settings of a point of paramPoints (the spec's, with the point's values set).
TrialSettings settingsAt(const Spec& spec, const std::vector<double>& point);
/// The settings a trial of `variant` at `point` runs with: settingsAt(spec, point), with the
/// variant's model (when it sets one) in place of the point's learn.model.
TrialSettings settingsAt(const Spec& spec, const SpecVariant& variant,
                         const std::vector<double>& point);
/// " landmark_speed=0.4 prediction=kalman" for a point ("" for the empty one): what a variant's
/// label in results appends.
std::string pointLabel(const Spec& spec, const std::vector<double>& point);
/// True when an axis of `spec.param_sweep` changes what is learned (a learn parameter), so points
/// may learn different models (the sweep learns each distinct learn setting once).
bool sweepsLearning(const Spec& spec);

/// The resolved spec as JSON (every field explicit), for meta.json and `strm sweep --dry-run`.
std::string specToJson(const Spec& spec);

}  // namespace strm::experiments
