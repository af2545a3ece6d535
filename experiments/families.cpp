#include "experiments/families.hpp"

#include "environments/baxter/baxter.hpp"
#include "environments/nav2d/nav2d.hpp"

namespace strm::experiments {
namespace {

Family nav2dFamily() {
  namespace nav = environments::nav2d;
  Family f;
  f.name = "nav2d";
  f.description = "point robot, loop counter-clockwise around a moving beacon, stop at the goal";
  const nav::Params params;
  f.demonstrations = [params](long seed) { return nav::makeDemonstrations(params, seed); };
  f.scenario = [params](long seed, const ScenarioSettings& s) {
    nav::Params p = params;
    p.placement = s.nav2d_placement == Nav2dPlacement::paper ? nav::Placement::paper
                                                             : nav::Placement::clear_loop;
    return nav::makeScenario(p, seed);
  };
  f.task_point = [](const core::Vec& q) { return q; };
  f.learn = nav::learnSettings();
  f.learn.clearance_factor = 0.9;  // the beacon is "never touched" in every demonstration
  f.planner.initial_samples = 1500;
  f.planner.samples_per_cycle = 10;
  f.planner.connection_radius = 0.5;
  f.planner.max_vertices = 4000;
  f.planner.move_samples = 600;
  f.planner.biased.gamma = 2.0;
  f.executor.time_cap = 120.0;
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
  f.scenario = [params](long seed, const ScenarioSettings&) {
    return bx::makeScenario(params, seed);
  };
  auto scene = std::make_shared<bx::Scene>(params, bx::Layout{});
  f.task_point = [scene](const core::Vec& q) { return scene->taskPoint(q); };
  f.learn = bx::learnSettings();
  f.planner.initial_samples = 1200;
  f.planner.samples_per_cycle = 5;
  f.planner.connection_radius = 0.3;
  // Biased samples crowd the task's narrow band: within 0.3 rad a vertex has 150-230 neighbours.
  // The 80 nearest keep 9/10 of seeds 0..9 (fixed clock) while halving the update period.
  f.planner.max_neighbors = 80;
  f.planner.max_vertices = 3000;
  f.planner.guide_vertices = true;
  f.planner.move_samples = 300;
  f.planner.move_samples_per_cycle = 10;
  f.executor.time_cap = 90.0;
  f.default_seeds = bx::defaultSeeds(params);
  return f;
}

}  // namespace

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
