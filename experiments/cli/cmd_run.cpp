// strm run: one closed-loop trial, summarised.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/json_io.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/run_output.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/run_folder.hpp"

namespace strm::cli {

// The executed trajectory as CSV text (see --trace).
std::string traceCsv(const core::ExecutedTrace& t, const core::Environment& env) {
  const int d = env.dim(), k = env.pointDim();
  const auto name = [](std::string prefix, int i) { return prefix.append(std::to_string(i)); };
  experiments::CsvRow header;
  header.cell("time_s").cell("step");
  for (int i = 0; i < d; ++i) header.cell(name("q", i));
  for (int i = 0; i < k; ++i) header.cell(name("p", i));
  const core::Landmarks& a0 = t.landmarks.empty() ? core::Landmarks() : t.landmarks.front();
  for (int l = 0; l < a0.cols(); ++l)
    for (int i = 0; i < a0.rows(); ++i) header.cell(name(name("a", l) + "_", i));
  std::string out = header.line();
  for (std::size_t n = 0; n < t.q.size(); ++n) {
    experiments::CsvRow row;
    row.number(t.time[n]).integer(t.step[n]);
    for (int i = 0; i < d; ++i) row.number(t.q[n][i]);
    const core::Vec p = env.taskPoint(t.q[n]);
    for (int i = 0; i < k; ++i) row.number(p[i]);
    if (n < t.landmarks.size() && t.landmarks[n].size() == a0.size())
      for (int l = 0; l < a0.cols(); ++l)
        for (int i = 0; i < a0.rows(); ++i) row.number(t.landmarks[n](i, l));
    out += row.line();
  }
  return out;
}

namespace {

/// What both summaries report beside the trial result's own fields.
struct RunFigures {
  experiments::UpdateStats update;
  int no_plan = 0;
  double last_cost = std::numeric_limits<double>::infinity();
  core::CycleRecord last;
};

RunFigures figuresOf(const core::TrialResult& r) {
  RunFigures f;
  f.update = experiments::updateStats(r.cycles);
  for (const auto& c : r.cycles) {
    if (!c.found)
      ++f.no_plan;
    else
      f.last_cost = c.plan_cost;
  }
  f.last = r.cycles.empty() ? core::CycleRecord{} : r.cycles.back();
  return f;
}

}  // namespace

nlohmann::json trialJson(const experiments::TrialSetup& s, const core::TrialResult& r) {
  const RunFigures f = figuresOf(r);
  const experiments::UpdateStats& u = f.update;
  const int no_plan = f.no_plan;
  const double last_cost = f.last_cost;
  const core::CycleRecord& last = f.last;
  nlohmann::json j = {
      {"variant", s.variant.name},
      {"scenario", s.family->name},
      {"seed", s.seed},
      {"success", r.verdict.success},
      {"failure_reason", r.verdict.reason},
      {"end", r.end},
      {"cycles", r.cycles.size()},
      {"pauses", r.pauses},
      {"no_plan_cycles", no_plan},
      {"update_ms", {{"mean", u.mean}, {"median", u.median}, {"p95", u.p95}, {"max", u.max}}},
      {"roadmap_vertices", last.roadmap_vertices},
      {"roadmap_edges", last.roadmap_edges},
      {"sim_time_s", r.sim_time},
      {"last_plan_cost", std::isinf(last_cost) ? nlohmann::json() : nlohmann::json(last_cost)},
      {"landmarks_moved", last.landmarks_moved},
      {"initial_roadmap_ms", r.initialize_ms},
      {"learn_ms", s.learn_ms},
      {"search", s.variant.search},
      {"sampling", s.variant.sampling},
      {"view", s.variant.view},
      {"loop", s.variant.loop},
      {"collision", s.variant.collision},
      {"n0", s.planner.initial_samples},
      {"k", s.planner.samples_per_cycle},
      {"eps", s.planner.connection_radius},
      {"states", s.model->states()},
      {"model", core::modelKindName(s.model_kind)},
      {"clock", core::clockName(s.executor.clock)},
      {"slowdown", s.executor.slowdown},
      {"left_start", r.left_start},
      {"validity", s.variant.validity},
      {"backend", s.variant.backend},
      {"prediction", s.variant.prediction},
      {"landmark_motion", core::motionName(s.scenario.landmark_motion)},
      {"landmark_speed", s.scenario.landmark_speed},
      {"sensor_noise", s.executor.sensing.noise},
      {"reading_changes",
       std::count_if(r.cycles.begin(), r.cycles.end(),
                     [](const core::CycleRecord& c) { return c.reading_changed; })}};
  return j;
}

namespace {

/// The text summary.
void printSummary(const experiments::TrialSetup& s, const core::TrialResult& r,
                  const RunFigures& f) {
  const experiments::UpdateStats& u = f.update;
  const int no_plan = f.no_plan;
  const core::CycleRecord& last = f.last;
  std::printf("%s seed %ld, variant %s (%s, %s, %s, %s, %s)\n", s.family->name.c_str(), s.seed,
              s.variant.name.c_str(), s.variant.search.c_str(), s.variant.sampling.c_str(),
              s.variant.view.c_str(), s.variant.loop.c_str(), s.variant.collision.c_str());
  std::printf("  result:   %s%s%s (ended: %s after %.1f s simulated)\n",
              r.verdict.success ? "SUCCESS" : "FAILURE", r.verdict.success ? "" : " — ",
              r.verdict.reason.c_str(), r.end.c_str(), r.sim_time);
  std::printf("  cycles:   %zu (%d without a plan), pauses %d\n", r.cycles.size(), no_plan,
              r.pauses);
  std::printf(
      "  update:   mean %.1f ms, median %.1f ms, p95 %.1f ms, max %.1f ms (deadline %.0f)\n",
      u.mean, u.median, u.p95, u.max, s.executor.deadline * 1000.0);
  std::printf(
      "  roadmap:  %lld vertices, %lld edges (initial build %.0f ms; model learned in %.0f ms)\n",
      static_cast<long long>(last.roadmap_vertices), static_cast<long long>(last.roadmap_edges),
      r.initialize_ms, s.learn_ms);
}

}  // namespace

int cmdRun(int argc, char** argv, const variants::Registry& registry) {
  Args args(
      "run", "[--scenario FAMILY] [--seed N] [--variant NAME] [options]",
      "Runs one closed-loop trial (docs/design.md §7): learns the task model from the family's\n"
      "demonstrator, generates test case SEED, and executes it with the chosen variant while\n"
      "the landmarks move. Prints success (or why not), cycles, pauses, update periods and\n"
      "roadmap size; --json prints one JSON object instead, with keys:\n"
      "  variant, scenario, seed, success (bool), failure_reason, end, cycles, pauses,\n"
      "  no_plan_cycles, update_ms {mean, median, p95, max}, roadmap_vertices,\n"
      "  roadmap_edges, sim_time_s, last_plan_cost, landmarks_moved (bool), initial_roadmap_ms,\n"
      "  learn_ms, search, sampling, view, loop, collision, n0, k, eps, states, model, clock,\n"
      "  slowdown, left_start (bool), validity, backend, prediction, landmark_motion,\n"
      "  landmark_speed, sensor_noise, reading_changes (cycles whose reading changed).");
  addTrialFlags(args, registry);
  args.flag("json", "print one JSON object on stdout instead of the text summary");
  args.option("trace", "FILE",
              "also write the executed trajectory as CSV: time_s, step, q0.., p0.. (the task "
              "point p(q)), then every landmark coordinate a<l>_<i>; one row per trace sample");
  args.option("replay-clock", "CYCLES_CSV",
              "rerun a recorded real- or scaled-clock trial deterministically: cycle i advances "
              "the simulated time by the period cycle i took in CYCLES_CSV (wall_ms x slowdown; "
              "a cycles.csv from strm sweep, gunzipped, rows of this variant, scenario, seed and "
              "n0), whatever this cycle takes; cycles past the recording advance "
              "fixed_period_ms. The clock column then says replay");
  if (!args.parse(argc, argv)) return 0;
  if (args.given("trace")) checkWritable(args.str("trace"));
  if (args.given("replay-clock") && args.given("clock"))
    throw core::InputError("--replay-clock sets the clock; leave out --clock");
  PreparedTrial prep;
  prepareTrial(args, prep, registry);
  if (args.given("replay-clock")) {
    prep.setup.executor.clock = core::ClockKind::replay;
    prep.setup.executor.replay_periods = experiments::recordedCyclePeriods(
        args.str("replay-clock"), prep.setup.variant.name, prep.setup.family->name, prep.setup.seed,
        prep.setup.planner.initial_samples);
  }
  const experiments::TrialSetup& s = prep.setup;
  const experiments::TrialOutcome o = experiments::runTrial(s);
  const core::TrialResult& r = o.result;
  // Written whole after the trial (temp file + rename): a trial that fails leaves no trace file.
  if (args.given("trace"))
    experiments::writeFileDurably(args.str("trace"), traceCsv(r.trace, o.scenario->environment()));
  if (args.isSet("json"))
    std::printf("%s\n", trialJson(s, r).dump().c_str());
  else
    printSummary(s, r, figuresOf(r));
  return 0;
}

}  // namespace strm::cli
