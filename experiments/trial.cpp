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

std::string csvNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

namespace {

std::string csvText(std::string s) {
  // The schema never quotes: commas and newlines in free text become ';' and ' '.
  std::replace(s.begin(), s.end(), ',', ';');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

template <class It>
std::string join(It begin, It end) {
  std::string out;
  for (It it = begin; it != end; ++it) {
    if (it != begin) out += ',';
    out += *it;
  }
  return out;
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

std::string csvQuoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string trialHeader() { return join(kTrialColumns.begin(), kTrialColumns.end()); }
std::string cycleHeader() { return join(kCycleColumns.begin(), kCycleColumns.end()); }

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
  std::vector<double> search, expand, reeval, settled, relaxed, evals;
  int no_plan = 0;
  double first_cost = std::numeric_limits<double>::infinity(), last_cost = first_cost;
  for (const auto& c : r.cycles) {
    search.push_back(c.search_ms);
    expand.push_back(c.expand_ms);
    reeval.push_back(c.reevaluate_ms);
    settled.push_back(static_cast<double>(c.settled));
    relaxed.push_back(static_cast<double>(c.relaxed));
    evals.push_back(static_cast<double>(c.cost_evaluations));
    if (!c.found) ++no_plan;
    if (c.found && std::isinf(first_cost)) first_cost = c.plan_cost;
    if (c.found) last_cost = c.plan_cost;
  }
  const bool moved = !r.cycles.empty() && r.cycles.back().landmarks_moved;
  const core::CycleRecord last = r.cycles.empty() ? core::CycleRecord{} : r.cycles.back();
  const std::vector<std::string> f = {
      std::to_string(kSchemaVersion),
      csvQuoted(s.variant.name),
      s.family->name,
      std::to_string(s.seed),
      r.verdict.success ? "1" : "0",
      csvText(r.verdict.reason),
      r.end,
      std::to_string(r.pauses),
      std::to_string(r.cycles.size()),
      std::to_string(no_plan),
      csvNumber(u.mean),
      csvNumber(u.median),
      csvNumber(u.p95),
      csvNumber(u.max),
      csvNumber(mean(search)),
      csvNumber(mean(expand)),
      csvNumber(mean(reeval)),
      csvNumber(mean(settled)),
      csvNumber(mean(relaxed)),
      csvNumber(mean(evals)),
      csvNumber(r.sim_time),
      std::to_string(last.roadmap_vertices),
      std::to_string(last.roadmap_edges),
      csvNumber(first_cost),
      csvNumber(last_cost),
      moved ? "1" : "0",
      homotopyChanged(o),
      r.left_start ? "1" : "0",
      s.variant.search,
      s.variant.sampling,
      s.variant.view,
      s.variant.loop,
      s.variant.collision,
      s.variant.validity,
      s.variant.backend,
      std::to_string(s.planner.initial_samples),
      std::to_string(s.planner.samples_per_cycle),
      csvNumber(s.planner.connection_radius),
      connectionName(s.planner.connection),
      std::to_string(s.planner.connect_k),
      std::to_string(s.model->states()),
      csvNumber(s.executor.deadline * 1000.0),
      core::clockName(s.executor.clock),
      csvNumber(s.executor.fixed_period * 1000.0),
      csvNumber(s.executor.slowdown),
      csvNumber(s.executor.time_cap),
      csvNumber(r.initialize_ms),
      csvNumber(s.learn_ms),
      csvNumber(s.executor.record_wall_times ? o.trial_wall_s : 0.0)};
  static_assert(kTrialColumns.size() == 49);
  return join(f.begin(), f.end());
}

std::string cycleRows(const TrialSetup& s, const TrialOutcome& o) {
  std::string out;
  const std::string key = std::to_string(kSchemaVersion) + "," + csvQuoted(s.variant.name) + "," +
                          s.family->name + "," + std::to_string(s.seed) + "," +
                          std::to_string(s.planner.initial_samples) + "," +
                          csvNumber(s.executor.slowdown) + ",";
  for (const auto& c : o.result.cycles) {
    out += key + std::to_string(c.cycle) + "," + csvNumber(c.sim_time) + "," +
           csvNumber(c.wall_ms) + "," + csvNumber(c.expand_ms) + "," + csvNumber(c.reevaluate_ms) +
           "," + csvNumber(c.search_ms) + "," + std::to_string(c.settled) + "," +
           std::to_string(c.relaxed) + "," + std::to_string(c.cost_evaluations) + "," +
           std::to_string(c.roadmap_vertices) + "," + std::to_string(c.roadmap_edges) + "," +
           (c.found ? "1" : "0") + "," + csvNumber(c.plan_cost) + "," +
           (c.deadline_missed ? "1" : "0") + "," + std::to_string(c.step) + "," +
           (c.landmarks_moved ? "1" : "0") + "\n";
  }
  return out;
}

}  // namespace strm::experiments
