#include "core/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/detail/timeline.hpp"

namespace strm::core {
namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Simulator {
 public:
  Simulator(Scenario& sc, const ExecutorSettings& set, TrialResult& out, int states)
      : sc_(sc), env_(sc.environment()), set_(set), out_(out), states_(states) {
    timeline_.points.push_back({0.0, sc.start(), 0});
    out_.trace.states = states;
    record(0.0, sc.start(), 0);
  }

  /// Moves the robot along the timeline up to time t_end, recording the trace and telling the
  /// scenario. Returns false on a collision with the true obstacles.
  bool executeUntil(double t_end) {
    while (now_ < t_end) {
      const int i = timeline_.lastAtOrBefore(now_);
      const int n = static_cast<int>(timeline_.points.size());
      // Next event: the next waypoint or t_end.
      double t_next = t_end;
      if (i + 1 < n) t_next = std::min(t_end, timeline_.points[i + 1].t);
      auto [qa, sa] = timeline_.at(now_);
      auto [qb, sb] = timeline_.at(t_next);
      // Reaching a waypoint also passes the zero-duration temporal edges stacked on it.
      if (i + 1 < n && timeline_.points[i + 1].t <= t_next) {
        int j = i + 1;
        while (j + 1 < n && timeline_.points[j + 1].t <= t_next) ++j;
        sb = timeline_.points[j].step;
      }
      if ((qb - qa).squaredNorm() > 0.0 && !env_.isMotionValid(qa, qb)) {
        // Record up to the collision so the checker sees it.
        sampleSegment(qa, qb, now_, t_next, sb);
        now_ = t_next;
        return false;
      }
      if (!sampleSegment(qa, qb, now_, t_next, sb)) return false;  // a moving obstacle's contact
      now_ = t_next;
      if (reachedEnd()) return true;
      if (t_next >= t_end) break;
    }
    return true;
  }

  /// At step S-1 with no motion left on the timeline: a plan made at the last step holds the
  /// robot where it is (any vertex at S-1 is a goal), so later cycles only extend a hold.
  bool reachedEnd() const {
    if (step_ != states_ - 1 || timeline_.points.size() < 2) return false;
    const Vec here = timeline_.at(now_).first;
    for (int i = std::max(0, timeline_.lastAtOrBefore(now_));
         i < static_cast<int>(timeline_.points.size()); ++i)
      if ((timeline_.points[i].q - here).squaredNorm() > 1e-18) return false;
    return true;
  }

  std::pair<Vec, int> predict(double t) const { return timeline_.at(t); }
  /// See Timeline::stepTimes; `from_plan` false: the pace alone.
  std::vector<double> stepTimes(double t_from, int s_from, bool from_plan,
                                const std::vector<double>& step_seconds) const {
    return from_plan && has_plan_ ? timeline_.stepTimes(t_from, s_from, states_, step_seconds)
                                  : stepTimesAtPace(t_from, s_from, states_, step_seconds);
  }
  void install(double from, double start, const Plan& plan) {
    timeline_.install(from, start, plan, env_);
    has_plan_ = true;
  }
  double now() const { return now_; }
  double timelineEnd() const { return timeline_.endTime(); }
  /// Whether the executed motion has left the start configuration.
  bool leftStart() const { return left_start_; }

 private:
  /// Records the motion qa -> qb over [ta, tb]; false (recorded up to the sample where it
  /// happened, time then at that sample) when the robot meets a moving obstacle.
  bool sampleSegment(const Vec& qa, const Vec& qb, double ta, double tb, int step_at_end) {
    const double len = (qb - qa).norm();
    int pieces = std::max(1, static_cast<int>(std::ceil(len / sc_.traceResolution())));
    // While the world moves on its own, the checker needs samples in time as well.
    const double interval = sc_.traceInterval();
    if (std::isfinite(interval) && interval > 0.0)
      pieces = std::max(pieces, static_cast<int>(std::ceil((tb - ta) / interval)));
    const bool moving = sc_.movingObstacleCount() > 0;
    for (int k = 1; k <= pieces; ++k) {
      const double u = static_cast<double>(k) / pieces;
      const int step = k == pieces ? step_at_end : step_;
      const double t = ta + u * (tb - ta);
      record(t, qa + u * (qb - qa), step);
      if (moving) {
        const std::size_t n = out_.trace.q.size();
        if (sc_.movingClearance(out_.trace.q[n - 2], out_.trace.time[n - 2], out_.trace.q[n - 1],
                                t) < 0.0) {
          now_ = t;
          return false;
        }
      }
    }
    return true;
  }
  void record(double t, const Vec& q, int step) {
    step_ = std::max(step_, step);
    if (!out_.trace.q.empty() && (q - out_.trace.q.front()).squaredNorm() > 1e-18)
      left_start_ = true;
    sc_.advance(q, step_, states_, t);
    if (out_.move_sample < 0 && sc_.landmarksMoved()) {
      out_.move_sample = static_cast<int>(out_.trace.q.size());
      out_.committed_at_move.push_back(q);
      for (std::size_t i = static_cast<std::size_t>(std::max(timeline_.lastAtOrBefore(t) + 1, 0));
           i < timeline_.points.size(); ++i)
        out_.committed_at_move.push_back(timeline_.points[i].q);
    }
    out_.trace.time.push_back(t);
    out_.trace.q.push_back(q);
    out_.trace.step.push_back(step_);
    out_.trace.landmarks.push_back(sc_.landmarks());
  }

  Scenario& sc_;
  const Environment& env_;
  const ExecutorSettings& set_;
  TrialResult& out_;
  int states_;
  detail::Timeline timeline_;
  bool has_plan_ = false;  // a plan was installed: the timeline says when steps come
  double now_ = 0.0;
  int step_ = 0;
  bool left_start_ = false;
};

}  // namespace

const char* clockName(ClockKind clock) {
  switch (clock) {
    case ClockKind::real:
      return "real";
    case ClockKind::fixed:
      return "fixed";
    case ClockKind::scaled:
      return "scaled";
    case ClockKind::replay:
      return "replay";
  }
  return "?";
}

namespace {

void checkSettings(const ExecutorSettings& settings) {
  if (!(settings.deadline > 0.0) || !(settings.fixed_period > 0.0) || !(settings.time_cap > 0.0))
    throw InputError("executor: deadline, fixed_period and time_cap must be positive");
  if (!(settings.slowdown > 0.0) || !std::isfinite(settings.slowdown))
    throw InputError("executor: slowdown must be a positive number");
  if (!(settings.min_period >= 0.0)) throw InputError("executor: min_period must be >= 0");
  if (settings.clock == ClockKind::replay && settings.replay_periods.empty())
    throw InputError("executor: the replay clock needs the recorded cycle periods");
  for (const double p : settings.replay_periods)
    if (!(p >= 0.0) || !std::isfinite(p))
      throw InputError("executor: a replayed cycle period is negative or not a number");
}

/// The simulated duration of a replanning cycle that took `wall_ms` of wall time.
double cycleDuration(const ExecutorSettings& settings, int cycle, double wall_ms) {
  // Simulated seconds per measured wall second.
  const double scale = settings.clock == ClockKind::scaled ? settings.slowdown : 1.0;
  if (settings.clock == ClockKind::replay)
    return static_cast<std::size_t>(cycle) < settings.replay_periods.size()
               ? settings.replay_periods[static_cast<std::size_t>(cycle)]
               : settings.fixed_period;
  return measuresWallTime(settings.clock) ? scale * wall_ms / 1000.0 : settings.fixed_period;
}

CycleRecord cycleRecord(int cycle, double t, double wall, const CycleStats& stats, const Plan& plan,
                        double dt, int s_from, const ExecutorSettings& settings,
                        const Scenario& scenario) {
  CycleRecord rec;
  rec.cycle = cycle;
  rec.sim_time = t;
  const double keep = settings.record_wall_times ? 1.0 : 0.0;
  rec.wall_ms = keep * wall;
  rec.expand_ms = keep * stats.expand_ms;
  rec.reevaluate_ms = keep * stats.reevaluate_ms;
  rec.search_ms = keep * stats.search_ms;
  rec.settled = stats.settled;
  rec.relaxed = stats.relaxed;
  rec.cost_evaluations = stats.cost_evaluations;
  rec.roadmap_vertices = stats.roadmap_vertices;
  rec.roadmap_edges = stats.roadmap_edges;
  rec.found = plan.found;
  rec.plan_cost = plan.cost;
  rec.deadline_missed = dt > settings.deadline;
  rec.step = s_from;
  rec.landmarks_moved = scenario.landmarksMoved();
  rec.edges_invalidated = stats.edges_invalidated;
  rec.obstacle_checks = stats.obstacle_checks;
  return rec;
}

/// Plans for pictures: every `stride`-th plan, at most 2 keep_plans of them (the stride doubles
/// when full), and the last one (at most 2 keep_plans + 1 plans in memory); the kept ones are
/// spread over the trial at the end.
class PlanSample {
 public:
  explicit PlanSample(int keep_plans) : kept_(static_cast<std::size_t>(std::max(keep_plans, 0))) {}

  void add(double t, Plan plan) {
    if (kept_ > 0 && count_ % stride_ == 0) {
      sampled_.emplace_back(t, plan);
      if (sampled_.size() > 2 * kept_) {
        std::size_t w = 0;
        for (std::size_t r = 0; r < sampled_.size(); r += 2, ++w)
          if (w != r) sampled_[w] = std::move(sampled_[r]);
        sampled_.resize(w);
        stride_ *= 2;
      }
    }
    ++count_;
    last_ = {t, std::move(plan)};
  }

  /// A spread of the plans, the first and the last among them.
  std::vector<std::pair<double, Plan>> spread() && {
    const std::size_t keep = kept_;
    if (keep > 0 && count_ > 0 && (count_ - 1) % stride_ != 0) sampled_.push_back(std::move(last_));
    const std::size_t n = sampled_.size();
    std::vector<std::pair<double, Plan>> out;
    for (std::size_t k = 0; k < std::min(n, keep); ++k)
      out.push_back(sampled_[keep >= n ? k : keep == 1 ? 0 : k * (n - 1) / (keep - 1)]);
    return out;
  }

 private:
  std::size_t kept_;
  std::vector<std::pair<double, Plan>> sampled_;
  std::pair<double, Plan> last_;
  std::size_t count_ = 0, stride_ = 1;
};

/// A failed trial whose robot never moved although it had plans: says why (the plans held it).
/// Without any plan the checker's reason stands.
void explainNeverLeftStart(TrialResult& out, int S) {
  const bool any_plan = std::any_of(out.cycles.begin(), out.cycles.end(),
                                    [](const CycleRecord& c) { return c.found; });
  if (out.left_start || !any_plan || (out.end != "never-moved" && out.verdict.success)) return;
  const std::int64_t edges = out.cycles.empty() ? 0 : out.cycles.back().roadmap_edges;
  out.verdict.success = false;
  out.verdict.reason =
      edges == 0 ? "roadmap-disconnected: the roadmap has no edge, so every plan holds the "
                   "robot at its start through all " +
                       std::to_string(S) + " states"
                 : "plan-never-left-start: every plan held the robot at its start through all " +
                       std::to_string(S) + " states (" + std::to_string(edges) + " roadmap edges)";
}

}  // namespace

TrialResult runTrial(Scenario& scenario, ReplanningPlanner& planner,
                     const ExecutorSettings& settings, Rng& rng, const WallClock& wall_clock) {
  checkSettings(settings);
  const auto now = [&] { return wall_clock ? wall_clock() : steadySeconds(); };
  const auto msSince = [&](double t0) { return 1000.0 * (now() - t0); };
  // Under the fixed clock a cycle lasts fixed_period; otherwise its (measured, scaled or
  // replayed) duration, but at least min_period.
  const bool periodic = settings.clock == ClockKind::fixed;
  TrialResult out;
  const int S = planner.states();
  Simulator sim(scenario, settings, out, S);
  // The sensor's streams are seeded by the test case alone, apart from the planner's generator.
  Sensor sensor(settings.sensing, static_cast<std::uint64_t>(scenario.seed()));
  Predictor predictor(settings.prediction, settings.sensing.noise);
  {
    std::vector<std::optional<Box>> regions;
    for (Eigen::Index l = 0; l < scenario.landmarks().cols(); ++l)
      regions.push_back(scenario.landmarkRegion(static_cast<int>(l)));
    predictor.setRegions(std::move(regions));
  }
  // Moving obstacles: their centres read like landmarks by a second sensor, seeded apart; their
  // radii are known.
  const int obstacles = scenario.movingObstacleCount();
  Sensor obstacle_sensor(settings.sensing,
                         static_cast<std::uint64_t>(scenario.seed()) ^ 0x0B57AC1E5ull);
  const auto senseObstacles = [&](double at) {
    Balls b = scenario.movingObstaclesAt(at);
    if (obstacles > 0) b.centres = obstacle_sensor.read(at, b.centres).value;
    return b;
  };
  const Reading& first = sensor.read(0.0, scenario.landmarks());
  predictor.observe(first);
  const auto truth = [&scenario](double at) { return scenario.landmarksAt(at); };
  const double t_init = now();
  planner.initialize(scenario.start(), first.value, rng);
  out.initialize_ms = settings.record_wall_times ? msSince(t_init) : 0.0;
  PlanSample plans(settings.keep_plans);
  bool has_plan = false;
  double last_dt = settings.deadline;
  out.end = "time-cap";
  const bool replans = settings.loop == Loop::kReplan;
  for (int cycle = 0;; ++cycle) {
    if (cycle >= settings.max_cycles) {
      out.end = "cycle-cap";
      break;
    }
    const double t = sim.now();
    if (t >= settings.time_cap) break;
    double dt = 0.0;
    if (replans || !has_plan) {
      const Reading& reading = sensor.read(t, scenario.landmarks());
      predictor.observe(reading);
      const bool reading_changed = reading.changed;
      // Hand-over horizon: when this cycle's plan is expected to arrive (see the header).
      const double horizon =
          settings.clock == ClockKind::fixed
              ? std::min(settings.fixed_period, settings.deadline)
              : std::min(settings.deadline,
                         std::max(settings.min_horizon, settings.horizon_factor * last_dt));
      const auto [q_from, s_from] = sim.predict(t + horizon);
      CycleStats stats;
      const double t0 = now();
      Forecast forecast = predictor.forecast(
          t + horizon,
          sim.stepTimes(t + horizon, s_from, settings.prediction.timing == StepTiming::kPlan,
                        settings.step_seconds),
          truth);
      if (obstacles > 0) forecast.obstacles = senseObstacles(t);
      Plan plan = planner.replan(q_from, s_from, forecast, rng, stats);
      const double wall = msSince(t0);
      dt = cycleDuration(settings, cycle, wall);
      CycleRecord rec = cycleRecord(cycle, t, wall, stats, plan, dt, s_from, settings, scenario);
      rec.reading_changed = reading_changed;
      last_dt = dt;
      if (rec.deadline_missed && cycle > 0) ++out.pauses;
      out.cycles.push_back(rec);
      if (plan.found) {
        // Takes effect at the horizon, or when it arrives if that is later.
        sim.install(t + horizon, t + std::max(dt, horizon), plan);
        has_plan = true;
        plans.add(t, std::move(plan));
      } else if (obstacles > 0 && has_plan) {
        Plan hold;
        hold.found = true;
        hold.q = {q_from};
        hold.step = {s_from};
        sim.install(t + horizon, t + std::max(dt, horizon), hold);
      }
    }
    if (!replans && has_plan) dt = std::max(dt, sim.timelineEnd() - t + 1e-9);
    if (!replans && !has_plan && dt == 0.0) dt = settings.fixed_period;
    const double t_end =
        std::min(t + (periodic ? dt : std::max(dt, settings.min_period)), settings.time_cap);
    if (!sim.executeUntil(t_end)) {
      out.end = "collision";
      break;
    }
    if (sim.reachedEnd()) {
      // Every plan held the robot at its start through all the task's states (e.g. a roadmap
      // with no edge): nothing later can move it, and it did not do the task.
      out.end = sim.leftStart() ? "reached-end" : "never-moved";
      out.trace.reached_end = sim.leftStart();
      break;
    }
    if (!replans && has_plan && sim.now() >= sim.timelineEnd()) {
      out.end = "plan-ended";  // open loop: the one plan ran out before step S-1 was reached
      break;
    }
  }
  out.sim_time = sim.now();
  out.left_start = sim.leftStart();
  out.plans = std::move(plans).spread();
  out.verdict = scenario.judge(out.trace);
  if (obstacles > 0)
    for (std::size_t i = 0; i < out.trace.q.size(); ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1;
      out.verdict.moving_clearance =
          std::min(out.verdict.moving_clearance,
                   scenario.movingClearance(out.trace.q[a], out.trace.time[a], out.trace.q[i],
                                            out.trace.time[i]));
    }
  explainNeverLeftStart(out, S);
  return out;
}

}  // namespace strm::core
