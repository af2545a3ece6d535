#include "experiments/cli/trial_flags.hpp"

#include <chrono>

#include "experiments/families.hpp"
#include "variants/registry.hpp"

namespace strm::cli {

using core::InputError;

void addTrialFlags(Args& args) {
  args.option("scenario", "FAMILY", "scenario family: nav2d | baxter", "nav2d")
      .option("seed", "N", "test-case seed", "1")
      .option("variant", "NAME", "named variant (strm variants lists them)", "full")
      .option("search", "POLICY", "override: dijkstra | bidijkstra | bidijkstra-par | biastar | incremental")
      .option("sampling", "POLICY", "override: biased | uniform")
      .option("view", "VIEW", "override: cartesian | tensor | spatial-only")
      .option("loop", "POLICY", "override: replan | open-loop")
      .option("collision", "POLICY", "override: checked | ignored")
      .option("validity", "POLICY", "override: eager | lazy (when an edge's motion is checked)")
      .option("backend", "CHECKER", "override: reference | analytic (the planner's collision checker)")
      .option("n0", "N", "initial roadmap samples (default: the family's)")
      .option("k", "N", "samples added per cycle (default: the family's)")
      .option("eps", "R", "connection radius, configuration units (default: the family's)")
      .option("max-neighbors", "N",
              "connect a new vertex to at most its N nearest within eps (0: all)")
      .option("guide-vertices", "on|off",
              "add the guiding path to the roadmap at the start and when the landmarks move "
              "(default: the family's; PlannerSettings::guide_vertices)")
      .option("states", "S", "task model states (default: the family's)")
      .option("gamma", "G", "biased sampling covariance scale (default: the family's)")
      .option("clock", "real|fixed", "simulated time per cycle: measured wall time, or fixed",
              "real")
      .option("fixed-period-ms", "MS", "cycle period under --clock fixed", "100")
      .option("deadline-ms", "MS", "replanning deadline", "250")
      .option("time-cap", "S", "simulated seconds before the trial is cut off (default: family's)")
      .option("demo-seed", "N", "seed of the demonstrations the model is learned from", "0")
      .option("model", "FILE", "use this learned model (strm learn) instead of learning one");
}

void prepareTrial(const Args& args, PreparedTrial& out) {
  const experiments::Family& fam = experiments::family(args.str("scenario"));
  experiments::TrialSetup& s = out.setup;
  s.family = &fam;
  s.seed = args.integer("seed");
  s.variant = variants::namedVariant(args.str("variant"));
  if (args.given("search")) s.variant.search = args.str("search");
  if (args.given("sampling")) s.variant.sampling = args.str("sampling");
  if (args.given("view")) s.variant.view = args.str("view");
  if (args.given("loop")) s.variant.loop = args.str("loop");
  if (args.given("collision")) s.variant.collision = args.str("collision");
  if (args.given("validity")) s.variant.validity = args.str("validity");
  if (args.given("backend")) s.variant.backend = args.str("backend");
  variants::validate(s.variant, "strm");
  s.planner = fam.planner;
  s.executor = fam.executor;
  core::LearnSettings learn = fam.learn;
  const auto positiveInt = [&](const char* name, long lo) {
    const long v = args.integer(name);
    if (v < lo)
      throw InputError("strm: --" + std::string(name) + " must be at least " + std::to_string(lo));
    return static_cast<int>(v);
  };
  const auto positive = [&](const char* name) {
    const double v = args.number(name);
    if (!(v > 0.0)) throw InputError("strm: --" + std::string(name) + " must be positive");
    return v;
  };
  if (args.given("n0")) s.planner.initial_samples = positiveInt("n0", 1);
  if (args.given("k")) s.planner.samples_per_cycle = positiveInt("k", 0);
  if (args.given("eps")) s.planner.connection_radius = positive("eps");
  if (args.given("max-neighbors")) s.planner.max_neighbors = positiveInt("max-neighbors", 0);
  if (args.given("guide-vertices")) {
    const std::string g = args.str("guide-vertices");
    if (g != "on" && g != "off")
      throw InputError("strm: --guide-vertices must be on or off, got '" + g + "'");
    s.planner.guide_vertices = g == "on";
  }
  if (args.given("states")) learn.states = positiveInt("states", 2);
  if (args.given("gamma")) s.planner.biased.gamma = positive("gamma");
  const std::string clock = args.str("clock");
  if (clock == "real")
    s.executor.clock = core::ClockKind::real;
  else if (clock == "fixed")
    s.executor.clock = core::ClockKind::fixed;
  else
    throw InputError("strm: --clock must be real or fixed, got '" + clock + "'");
  s.executor.fixed_period = positive("fixed-period-ms") / 1000.0;
  s.executor.deadline = positive("deadline-ms") / 1000.0;
  if (args.given("time-cap")) s.executor.time_cap = positive("time-cap");
  const auto t0 = std::chrono::steady_clock::now();
  if (args.given("model")) {
    out.model = core::TaskModel::load(args.str("model"));
  } else {
    out.model = core::learnTaskModel(fam.demonstrations(args.integer("demo-seed")), learn);
  }
  s.learn_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.model = &out.model;
}

}  // namespace strm::cli
