#include "experiments/trial.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <numeric>

#include "environments/nav2d/nav2d.hpp"
#include "experiments/schema.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {

namespace {

std::string csvText(std::string s) {
  // The schema never quotes: commas and newlines in free text become ';' and ' '.
  std::replace(s.begin(), s.end(), ',', ';');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string connectionName(core::Connection c) {
  switch (c) {
    case core::Connection::kRadius:
      return "radius";
    case core::Connection::kKNearest:
      return "knearest";
    case core::Connection::kPrmStar:
      return "prmstar";
  }
  return "?";
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

std::string trialHeader() { return csvHeader(kTrialColumns); }
std::string cycleHeader() { return csvHeader(kCycleColumns); }

UpdateStats updateStats(const std::vector<core::CycleRecord>& cycles) {
  std::vector<double> w;
  for (const auto& c : cycles) w.push_back(c.wall_ms);
  UpdateStats s;
  if (w.empty()) return s;
  std::sort(w.begin(), w.end());
  s.mean = mean(w);
  const auto at = [&](double q) {
    const double pos = q * static_cast<double>(w.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(i);
    return i + 1 < w.size() ? w[i] * (1 - f) + w[i + 1] * f : w[i];
  };
  s.median = at(0.5);
  s.p95 = at(0.95);
  s.max = w.back();
  return s;
}

TrialOutcome runTrial(const TrialSetup& setup) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<core::Scenario> scenario = setup.family->scenario(setup.seed, setup.scenario);
  variants::PlannerSettings planner_settings = setup.planner;
  const variants::Registry& registry = setup.registry ? *setup.registry : variants::registry();
  std::unique_ptr<core::ReplanningPlanner> planner = registry.makePlanner(
      setup.variant, *setup.model,
      scenario->planningEnvironment(registry.collisionBackend(setup.variant)), planner_settings);
  core::ExecutorSettings exec = setup.executor;
  registry.applyLoop(setup.variant, exec);
  registry.applyPrediction(setup.variant, exec);
  if (exec.prediction.kind != core::PredictionKind::kNone && exec.step_seconds.empty() &&
      setup.model->framePeriod() > 0.0)
    for (int s = 0; s < setup.model->states(); ++s)
      exec.step_seconds.push_back(setup.model->expectedDuration(s) * setup.model->framePeriod());
  core::Rng rng(static_cast<std::uint64_t>(setup.seed) * 0x9E3779B97F4A7C15ull + 0x5EEDull);
  TrialOutcome out;
  out.result = core::runTrial(*scenario, *planner, exec, rng);
  out.trial_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (setup.capture_roadmap) {
    planner->roadmapSnapshot(out.roadmap_vertices, out.roadmap_edges);
    out.guiding_path = planner->guidingPath();
  }
  out.scenario = std::move(scenario);
  return out;
}

std::string homotopyChanged(const TrialOutcome& o) {
  const auto* nav = dynamic_cast<const environments::nav2d::Nav2dScenario*>(o.scenario.get());
  const core::TrialResult& r = o.result;
  if (!nav || r.move_sample < 0 || !r.trace.reached_end || r.committed_at_move.empty()) return "";
  std::vector<environments::nav2d::Vec2> executed, committed;
  for (std::size_t i = static_cast<std::size_t>(r.move_sample); i < r.trace.q.size(); ++i)
    executed.emplace_back(r.trace.q[i][0], r.trace.q[i][1]);
  for (const core::Vec& q : r.committed_at_move) committed.emplace_back(q[0], q[1]);
  return environments::nav2d::homotopyDifference(executed, committed, nav->world().obstacles())
                 .empty()
             ? "0"
             : "1";
}

std::string trialRow(const TrialSetup& s, const TrialOutcome& o) {
  const core::TrialResult& r = o.result;
  const UpdateStats u = updateStats(r.cycles);
  std::vector<double> search, expand, reeval, settled, relaxed, evals, obstacle_checks;
  int no_plan = 0, reading_changes = 0;
  double first_cost = std::numeric_limits<double>::infinity(), last_cost = first_cost;
  for (const auto& c : r.cycles) {
    search.push_back(c.search_ms);
    expand.push_back(c.expand_ms);
    reeval.push_back(c.reevaluate_ms);
    settled.push_back(static_cast<double>(c.settled));
    relaxed.push_back(static_cast<double>(c.relaxed));
    evals.push_back(static_cast<double>(c.cost_evaluations));
    obstacle_checks.push_back(static_cast<double>(c.obstacle_checks));
    if (!c.found) ++no_plan;
    if (c.reading_changed) ++reading_changes;
    if (c.found && std::isinf(first_cost)) first_cost = c.plan_cost;
    if (c.found) last_cost = c.plan_cost;
  }
  const bool moved = !r.cycles.empty() && r.cycles.back().landmarks_moved;
  const core::CycleRecord last = r.cycles.empty() ? core::CycleRecord{} : r.cycles.back();
  CsvRow row;
  row.integer(kSchemaVersion)
      .text(s.variant.name)
      .text(s.family->name)
      .integer(s.seed)
      .flag(r.verdict.success)
      .cell(csvText(r.verdict.reason))
      .text(r.end)
      .integer(r.pauses)
      .integer(static_cast<long long>(r.cycles.size()))
      .integer(no_plan)
      .number(u.mean)
      .number(u.median)
      .number(u.p95)
      .number(u.max)
      .number(mean(search))
      .number(mean(expand))
      .number(mean(reeval))
      .number(mean(settled))
      .number(mean(relaxed))
      .number(mean(evals))
      .number(r.sim_time)
      .integer(last.roadmap_vertices)
      .integer(last.roadmap_edges)
      .number(first_cost)
      .number(last_cost)
      .flag(moved)
      .integer(reading_changes)
      .cell(homotopyChanged(o))
      .flag(r.left_start)
      .text(s.variant.search)
      .text(s.variant.sampling)
      .text(s.variant.view)
      .text(s.variant.loop)
      .text(s.variant.collision)
      .text(s.variant.validity)
      .text(s.variant.backend)
      .text(s.variant.prediction)
      .text(s.variant.revalidation)
      .integer(s.planner.initial_samples)
      .integer(s.planner.samples_per_cycle)
      .number(s.planner.connection_radius)
      .cell(connectionName(s.planner.connection))
      .integer(s.planner.connect_k)
      .integer(s.model->states())
      .number(s.executor.deadline * 1000.0)
      .cell(core::clockName(s.executor.clock))
      .number(s.executor.fixed_period * 1000.0)
      .number(s.executor.slowdown)
      .number(s.executor.time_cap)
      .number(r.initialize_ms)
      .number(s.learn_ms)
      .number(s.executor.record_wall_times ? o.trial_wall_s : 0.0)
      .cell(core::motionName(s.scenario.landmark_motion))
      .number(s.scenario.landmark_speed)
      .number(s.executor.sensing.reading_period * 1000.0)
      .number(s.executor.sensing.noise)
      .number(s.executor.sensing.occlusion_rate)
      .number(s.executor.sensing.occlusion_s)
      .integer(s.scenario.moving_obstacles)
      .cell(core::motionName(s.scenario.obstacle_motion))
      .number(s.scenario.obstacle_speed)
      .number(r.verdict.moving_clearance)
      .number(mean(obstacle_checks))
      .text(core::modelKindName(s.model_kind));
  static_assert(kTrialColumns.size() == 64);
  return row.str();
}

std::string cycleRows(const TrialSetup& s, const TrialOutcome& o) {
  std::string out;
  for (const auto& c : o.result.cycles)
    out += CsvRow()
               .integer(kSchemaVersion)
               .text(s.variant.name)
               .text(s.family->name)
               .integer(s.seed)
               .integer(s.planner.initial_samples)
               .number(s.executor.slowdown)
               .integer(c.cycle)
               .number(c.sim_time)
               .number(c.wall_ms)
               .number(c.expand_ms)
               .number(c.reevaluate_ms)
               .number(c.search_ms)
               .integer(c.settled)
               .integer(c.relaxed)
               .integer(c.cost_evaluations)
               .integer(c.roadmap_vertices)
               .integer(c.roadmap_edges)
               .flag(c.found)
               .number(c.plan_cost)
               .flag(c.deadline_missed)
               .integer(c.step)
               .flag(c.landmarks_moved)
               .flag(c.reading_changed)
               .integer(c.edges_invalidated)
               .integer(c.obstacle_checks)
               .line();
  static_assert(kCycleColumns.size() == 25);
  return out;
}

}  // namespace strm::experiments
