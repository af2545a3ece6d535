// A scenario family of one's own: "visit", a point robot in the unit square that must pass by a
// marker and then stop in the far corner, where the marker jumps once while the robot is on its
// way. docs/adding-a-scenario.md walks through it; ctest builds and runs it
// (docs.example_scenario).
//
// usage: example_scenario [--variant NAME] [SEED ...]
//   one fixed-clock trial per seed (default 1 2 3) of the named variant (default `full`); prints a
//   line per trial, exit 1 if any trial fails
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "environments/plane/plane.hpp"
#include "experiments/families.hpp"
#include "experiments/trial.hpp"
#include "variants/registry.hpp"

namespace visit {

using strm::core::Landmarks;
using strm::core::Vec;

const Vec kStart = Vec::Constant(2, 0.1);
const Vec kGoal = Vec::Constant(2, 0.9);
constexpr double kVisitRadius = 0.05;  // the robot must pass this close to the marker
constexpr double kGoalRadius = 0.08;   // and end this close to the goal

// Step 1: the world. PlaneWorld is the unit square with disc obstacles; one disc on the way from
// the marker to the goal.
std::shared_ptr<const strm::environments::plane::PlaneWorld> makeWorld() {
  return std::make_shared<strm::environments::plane::PlaneWorld>(
      std::vector<strm::environments::plane::Disc>{{0.62, 0.8, 0.07}});
}

// A marker position: somewhere in the upper-left quarter, clear of the disc.
Vec markerFor(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Vec{{0.1 + 0.3 * u(rng), 0.55 + 0.3 * u(rng)}};
}

// Step 2: the demonstrator. Each demonstration goes start -> marker -> goal in straight lines at
// an even speed, with the marker somewhere else each time, so learning sees which part of the
// motion follows the marker and which the square.
strm::core::DemoSet makeDemonstrations(long seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  strm::core::DemoSet set;
  set.robot = "visit";
  set.dt = 0.1;
  set.features.config_dim = 2;
  set.features.point_dim = 2;
  set.features.use_config = true;
  set.features.landmarks = {0};
  set.landmark_names = {"marker"};
  for (int d = 0; d < 8; ++d) {
    const Vec marker = markerFor(rng);
    const int frames = 40;
    strm::core::Demonstration demo;
    demo.configurations.resize(2, frames);
    for (int t = 0; t < frames; ++t) {
      const double f = static_cast<double>(t) / (frames - 1);
      demo.configurations.col(t) = f < 0.5 ? Vec(kStart + (marker - kStart) * (2 * f))
                                           : Vec(marker + (kGoal - marker) * (2 * f - 1));
    }
    demo.points = demo.configurations;  // p(q) = q
    demo.landmarks = marker;
    set.demos.push_back(demo);
  }
  return set;
}

// Step 3: the test case: the true world, the start, the sensed landmarks, the scripted move and
// the success checker.
class VisitScenario final : public strm::core::Scenario {
 public:
  explicit VisitScenario(long seed)
      : seed_(seed), world_(makeWorld()), rng_(static_cast<std::uint64_t>(seed) + 7) {
    marker_ = markerFor(rng_);
    do moved_to_ = markerFor(rng_);  // a jump the robot cannot ignore
    while ((moved_to_ - marker_).norm() < 0.15);
  }
  std::string family() const override { return "visit"; }
  long seed() const override { return seed_; }
  const strm::core::Environment& environment() const override { return *world_; }
  Vec start() const override { return kStart; }
  Landmarks landmarks() const override { return marker_; }
  // The marker jumps once, when the robot is a fifth of the way through the task.
  void advance(const Vec&, int step, int states, double) override {
    if (!moved_ && step >= states / 5) {
      marker_ = moved_to_;
      moved_ = true;
    }
  }
  bool landmarksMoved() const override { return moved_; }
  strm::core::Verdict judge(const strm::core::ExecutedTrace& trace) const override {
    bool visited = false;
    for (std::size_t i = 0; i < trace.q.size(); ++i) {
      if (!world_->isStateValid(trace.q[i])) return {false, "collision"};
      visited = visited || (trace.q[i] - trace.landmarks[i].col(0)).norm() <= kVisitRadius;
    }
    if (!visited) return {false, "no-visit"};
    if (trace.q.empty() || (trace.q.back() - kGoal).norm() > kGoalRadius)
      return {false, "missed-goal"};
    return {true, ""};
  }
  double traceResolution() const override { return 0.01; }

 private:
  long seed_;
  std::shared_ptr<const strm::environments::plane::PlaneWorld> world_;
  std::mt19937_64 rng_;
  Vec marker_, moved_to_;
  bool moved_ = false;
};

// Step 4: the family: what an experiment needs to name, learn and run the scenario.
strm::experiments::Family family() {
  strm::experiments::Family f;
  f.name = "visit";
  f.description = "point robot passes by a marker that jumps once, then stops in the far corner";
  f.demonstrations = makeDemonstrations;
  f.scenario = [](long seed, const strm::experiments::ScenarioSettings&) {
    return std::make_unique<VisitScenario>(seed);
  };
  f.task_point = [](const Vec& q) { return q; };
  f.learn.states = 12;
  f.learn.shrinkage = 1e-4;
  f.planner.initial_samples = 600;
  f.planner.samples_per_cycle = 5;
  f.planner.connection_radius = 0.15;
  f.planner.max_vertices = 1500;
  f.planner.move_samples = 100;
  f.executor.time_cap = 30.0;
  f.default_seeds = {1, 2, 3};
  return f;
}

}  // namespace visit

// Step 5: learn once, then run one closed-loop trial per seed.
int main(int argc, char** argv) {
  const strm::experiments::Family fam = visit::family();
  std::string variant = "full";
  std::vector<long> seeds;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--variant" && i + 1 < argc)
      variant = argv[++i];
    else
      seeds.push_back(std::stol(argv[i]));
  }
  if (seeds.empty()) seeds = fam.default_seeds;

  const strm::core::TaskModel model =
      strm::core::learnTaskModel(fam.demonstrations(/*seed=*/0), fam.learn);
  int failures = 0;
  for (long seed : seeds) {
    strm::experiments::TrialSetup setup;
    setup.family = &fam;
    setup.model = &model;
    setup.variant = strm::variants::namedVariant(variant);
    setup.planner = fam.planner;
    setup.executor = fam.executor;
    setup.executor.clock = strm::core::ClockKind::fixed;  // deterministic: 0.1 s a cycle
    setup.seed = seed;
    const strm::experiments::TrialOutcome out = strm::experiments::runTrial(setup);
    const strm::core::TrialResult& r = out.result;
    std::cout << "visit seed " << seed << ", " << variant << ": "
              << (r.verdict.success ? "success" : "failure")
              << (r.verdict.reason.empty() ? "" : " (" + r.verdict.reason + ")") << ", "
              << r.cycles.size() << " cycles, marker moved " << (r.move_sample >= 0 ? "yes" : "no")
              << "\n";
    failures += r.verdict.success ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
