#include "experiments/families.hpp"

#include <memory>
#include <mutex>
#include <stdexcept>

#include "environments/baxter/baxter.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "experiments/params.hpp"

namespace strm::experiments {
namespace {

/// Family::task_point_speed of a demonstrator: computed once, on first use.
std::function<double()> taskPointSpeed(std::function<core::DemoSet(long)> demonstrations) {
  auto speed = std::make_shared<std::once_flag>();
  auto value = std::make_shared<double>(0.0);
  return [demonstrations = std::move(demonstrations), speed, value] {
    std::call_once(*speed, [&] { *value = core::meanTaskPointSpeed(demonstrations(0)); });
    return *value;
  };
}

/// Sets f's settings from its table of values (Family::values), each through its trial
/// parameter's own range check, as a spec's value would be.
void applyValues(Family& f) {
  TrialSettings s{f.planner, f.learn, f.executor, f.scenario_settings};
  for (const FamilyValue& v : f.values) {
    const Param* p = findParam(v.param);
    if (p == nullptr || !appliesTo(*p, f.name))
      throw std::logic_error("family " + f.name + ": no parameter '" + v.param + "'");
    p->set(s, readParam(*p, v.value, "family " + f.name + ": " + v.param));
  }
  f.planner = s.planner;
  f.learn = s.learn;
  f.executor = s.executor;
  f.scenario_settings = s.scenario;
}

Family nav2dFamily() {
  namespace nav = environments::nav2d;
  Family f;
  f.name = "nav2d";
  f.description = "point robot, loop counter-clockwise around a moving beacon, stop at the goal";
  const nav::Params params;
  f.demonstrations = [params](long seed) { return nav::makeDemonstrations(params, seed); };
  f.demonstrations_of = [params](long seed, int count) {
    nav::Params p = params;
    p.demonstrations = count;
    return nav::makeDemonstrations(p, seed);
  };
  f.task_point_speed = taskPointSpeed(f.demonstrations);
  f.scenario = [params, speed = f.task_point_speed](long seed, const ScenarioSettings& s) {
    nav::Params p = params;
    p.placement = s.nav2d_placement == Nav2dPlacement::paper ? nav::Placement::paper
                                                             : nav::Placement::clear_loop;
    if (s.extrapolation_margin > 0.0) {
      const double shift = p.beacon_region.hi.x() - p.beacon_region.lo.x() + s.extrapolation_margin;
      p.beacon_region.lo.x() += shift;
      p.beacon_region.hi.x() += shift;
    }
    p.landmark_motion = s.landmark_motion;
    if (s.landmark_motion != core::MotionKind::kJump) p.landmark_speed = s.landmark_speed * speed();
    p.moving_obstacles = s.moving_obstacles;
    p.obstacle_motion = s.obstacle_motion;
    if (s.moving_obstacles > 0) p.obstacle_speed = s.obstacle_speed * speed();
    return nav::makeScenario(p, seed);
  };
  f.task_point = [](const core::Vec& q) { return q; };
  f.learn = nav::learnSettings();
  f.values = {
      {"demonstrations", params.demonstrations},
      {"clearance_factor", 0.9},  // the beacon is "never touched" in every demonstration
      {"n0", 1500},
      {"k", 10},
      {"eps", 0.5},
      {"max_vertices", 4000},
      {"move_samples", 600},
      // A beacon that keeps moving bursts once per 10 cm of travel; the jump (1 m) is one move.
      {"move_distance", 0.1},
      {"gamma", 2.0},
      // Revisit edges when a disc has moved half the margin from where they were judged
      // (development seeds: a quarter of the checks, the same outcomes).
      {"obstacle_tolerance", 0.05},
  };
  applyValues(f);
  for (long s = 1; s <= 15; ++s) f.default_seeds.push_back(s);
  return f;
}

Family baxterFamily() {
  namespace bx = environments::baxter;
  Family f;
  f.name = "baxter";
  f.description = "Baxter's left arm scoops powder from a bucket into a bowl that moves mid-task";
  const bx::Params params;
  f.demonstrations = [params](long seed) { return bx::makeDemonstrations(params, seed); };
  f.demonstrations_of = [params](long seed, int count) {
    bx::Params p = params;
    p.demonstrations = count;
    return bx::makeDemonstrations(p, seed);
  };
  f.task_point_speed = taskPointSpeed(f.demonstrations);
  f.scenario = [params, speed = f.task_point_speed](long seed, const ScenarioSettings& s) {
    bx::Params p = params;
    p.landmark_motion = s.landmark_motion;
    if (s.landmark_motion != core::MotionKind::kJump) p.landmark_speed = s.landmark_speed * speed();
    p.moving_obstacles = s.moving_obstacles;
    p.obstacle_motion = s.obstacle_motion;
    if (s.moving_obstacles > 0) p.obstacle_speed = s.obstacle_speed * speed();
    return bx::makeScenario(p, seed);
  };
  auto scene = std::make_shared<bx::Scene>(params, bx::Layout{});
  f.task_point = [scene](const core::Vec& q) { return scene->taskPoint(q); };
  f.learn = bx::learnSettings();
  f.values = {
      {"demonstrations", params.demonstrations},
      {"n0", 1200},
      {"k", 5},
      {"eps", 0.3},
      // Biased samples crowd the task's narrow band: within 0.3 rad a vertex has 150-230
      // neighbours. The 80 nearest keep 9/10 of seeds 0..9 (fixed clock) while halving the update
      // period.
      {"max_neighbors", 80},
      {"max_vertices", 3000},
      {"guide_vertices", true},
      {"move_samples", 300},
      // A bowl that keeps moving bursts once per 10 cm; the scripted move is at least 12 cm.
      {"move_distance", 0.1},
      {"move_samples_per_cycle", 10},
      {"time_cap_s", 90.0},
      // A hand (moving obstacle) of 5 cm between a bowl and the bucket 11 cm apart: nav2d's
      // 0.1 m margin would close the gap; 3 cm is several cycles of its motion.
      {"obstacle_margin", 0.03},
      // Revisit edges when a hand has moved half the margin from where they were judged.
      {"obstacle_tolerance", 0.015},
  };
  applyValues(f);
  f.default_seeds = bx::defaultSeeds(params);
  return f;
}

}  // namespace

core::DemoSet familyDemonstrations(const Family& f, long seed, const core::LearnSettings& learn) {
  if (learn.demonstrations <= 0) return f.demonstrations(seed);
  return f.demonstrations_of(seed, learn.demonstrations);
}

const std::vector<Family>& families() {
  static const std::vector<Family> kFamilies = {nav2dFamily(), baxterFamily()};
  return kFamilies;
}

const Family& family(const std::string& name) {
  std::string known;
  for (const Family& f : families()) {
    if (f.name == name) return f;
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw core::InputError("unknown scenario family '" + name + "' (known: " + known + ")");
}

}  // namespace strm::experiments
