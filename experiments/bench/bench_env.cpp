// Robot and world queries (docs/design.md §10): Baxter forward kinematics (every link frame; the
// spoon tip; the tip Jacobian) and state and motion validity in the Baxter FCL scene, the same
// scene through the analytic capsule kernel, and the nav2d Box2D world, each on a pool of seeded
// configurations that are known to be free or colliding.
//
// Validity arguments: free (0) = valid states / valid motions; colliding (1) = invalid states /
// motions between two valid ends that cross an obstacle. Motions are straight segments of at
// most the family's connection radius (Baxter 0.3 rad, nav2d 0.5), as the roadmap checks them.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "environments/baxter/baxter.hpp"
#include "environments/baxter/capsule_scene.hpp"
#include "environments/nav2d/nav2d.hpp"
#include "experiments/bench/bench_util.hpp"

namespace {

using namespace strm;
namespace bx = environments::baxter;

core::Vec uniformIn(const core::Environment& env, core::Rng& rng) {
  core::Vec q(env.dim());
  for (int i = 0; i < env.dim(); ++i)
    q[i] = std::uniform_real_distribution<double>(env.lowerBounds()[i], env.upperBounds()[i])(rng);
  return q;
}

/// Seeded pools of states and short motions, split by outcome.
struct Pools {
  std::vector<core::Vec> free_states, colliding_states;
  std::vector<std::pair<core::Vec, core::Vec>> free_motions, colliding_motions;
};

Pools makePools(const core::Environment& env, double radius, std::uint64_t seed) {
  Pools p;
  core::Rng rng(seed);
  constexpr std::size_t kWanted = 256;
  for (int i = 0;
       i < 200000 && (p.free_states.size() < kWanted || p.colliding_states.size() < kWanted); ++i) {
    core::Vec q = uniformIn(env, rng);
    auto& pool = env.isStateValid(q) ? p.free_states : p.colliding_states;
    if (pool.size() < kWanted) pool.push_back(std::move(q));
  }
  std::normal_distribution<double> n01;
  for (int i = 0;
       i < 200000 && (p.free_motions.size() < kWanted || p.colliding_motions.size() < kWanted);
       ++i) {
    const core::Vec& a = p.free_states[static_cast<std::size_t>(i) % p.free_states.size()];
    core::Vec dir(env.dim());
    for (int k = 0; k < env.dim(); ++k) dir[k] = n01(rng);
    const double len = radius * std::uniform_real_distribution<double>(0.5, 1.0)(rng);
    core::Vec b = a + dir.normalized() * len;
    if (!env.isStateValid(b)) continue;
    auto& pool = env.isMotionValid(a, b) ? p.free_motions : p.colliding_motions;
    if (pool.size() < kWanted) pool.emplace_back(a, std::move(b));
  }
  return p;
}

struct World {
  const core::Environment* env = nullptr;
  const bx::Scene* scene = nullptr;  ///< Baxter only, for its state-check counter
  Pools pools;
};

/// Family 0 = nav2d (case 1), 1 = baxter (case 0, with the roll).
World& world(int family) {
  static World worlds[2];
  World& w = worlds[family];
  if (w.env) return w;
  bench::FamilyCase& c =
      family == 0 ? bench::familyCase("nav2d", 1) : bench::familyCase("baxter", 0);
  w.env = &c.scenario->environment();
  if (family == 1) w.scene = &dynamic_cast<const bx::BaxterScenario&>(*c.scenario).scene();
  w.pools = makePools(*w.env, c.family->planner.connection_radius, 42 + family);
  return w;
}

const char* kFamilyNames[2] = {"nav2d", "baxter"};

void BM_StateValidity(benchmark::State& state) {
  World& w = world(static_cast<int>(state.range(0)));
  const bool colliding = state.range(1) == 1;
  const auto& pool = colliding ? w.pools.colliding_states : w.pools.free_states;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.env->isStateValid(pool[i]));
    if (++i == pool.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(kFamilyNames[state.range(0)]) + (colliding ? "/colliding" : "/free"));
}
BENCHMARK(BM_StateValidity)->ArgNames({"family", "colliding"})->ArgsProduct({{0, 1}, {0, 1}});

void BM_MotionValidity(benchmark::State& state) {
  World& w = world(static_cast<int>(state.range(0)));
  const bool colliding = state.range(1) == 1;
  const auto& pool = colliding ? w.pools.colliding_motions : w.pools.free_motions;
  if (pool.empty()) {
    state.SkipWithError("no such motions in the pool");
    return;
  }
  const long long checks0 = w.scene ? w.scene->checks() : 0;
  double length = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w.env->isMotionValid(pool[i].first, pool[i].second));
    length += (pool[i].second - pool[i].first).norm();
    if (++i == pool.size()) i = 0;
  }
  using C = benchmark::Counter;
  state.SetItemsProcessed(state.iterations());
  state.counters["length"] = C(length, C::kAvgIterations);
  if (w.scene) {
    const double checks = static_cast<double>(w.scene->checks() - checks0);
    state.counters["checks"] = C(checks, C::kAvgIterations);
    state.counters["per_check"] = C(checks, C::kIsRate | C::kInvert);
  }
  state.SetLabel(std::string(kFamilyNames[state.range(0)]) + (colliding ? "/colliding" : "/free") +
                 " (" + std::to_string(pool.size()) + " motions)");
}
BENCHMARK(BM_MotionValidity)->ArgNames({"family", "colliding"})->ArgsProduct({{0, 1}, {0, 1}});

// ---- Baxter: the analytic backend (CapsuleScene) on the same scene and pools as the FCL rows
// above (BM_StateValidity / BM_MotionValidity with family:1), so the two can be divided.

const bx::CapsuleScene& capsuleScene() {
  static const bx::CapsuleScene scene(*world(1).scene);
  return scene;
}

void BM_BaxterCapsuleStateValidity(benchmark::State& state) {
  const World& w = world(1);
  const bx::CapsuleScene& scene = capsuleScene();
  const bool colliding = state.range(0) == 1;
  const auto& pool = colliding ? w.pools.colliding_states : w.pools.free_states;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.isStateValid(pool[i]));
    if (++i == pool.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string("baxter capsule kernel") + (colliding ? "/colliding" : "/free"));
}
BENCHMARK(BM_BaxterCapsuleStateValidity)->ArgNames({"colliding"})->Arg(0)->Arg(1);

void BM_BaxterCapsuleMotionValidity(benchmark::State& state) {
  const World& w = world(1);
  const bx::CapsuleScene& scene = capsuleScene();
  const bool colliding = state.range(0) == 1;
  const auto& pool = colliding ? w.pools.colliding_motions : w.pools.free_motions;
  if (pool.empty()) {
    state.SkipWithError("no such motions in the pool");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.isMotionValid(pool[i].first, pool[i].second));
    if (++i == pool.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string("baxter capsule kernel") + (colliding ? "/colliding" : "/free") +
                 " (" + std::to_string(pool.size()) + " motions)");
}
BENCHMARK(BM_BaxterCapsuleMotionValidity)->ArgNames({"colliding"})->Arg(0)->Arg(1);

// ---- nav2d: the analytic backend (AnalyticWorld) on the Box2D rows' world and pools (family:0).

void BM_Nav2dAnalyticValidity(benchmark::State& state) {
  const World& w = world(0);
  static const environments::nav2d::AnalyticWorld analytic(
      dynamic_cast<const environments::nav2d::World&>(*w.env));
  const bool motion = state.range(0) == 1, colliding = state.range(1) == 1;
  const auto& states = colliding ? w.pools.colliding_states : w.pools.free_states;
  const auto& motions = colliding ? w.pools.colliding_motions : w.pools.free_motions;
  std::size_t i = 0;
  for (auto _ : state) {
    if (motion) {
      benchmark::DoNotOptimize(analytic.isMotionValid(motions[i].first, motions[i].second));
      if (++i == motions.size()) i = 0;
    } else {
      benchmark::DoNotOptimize(analytic.isStateValid(states[i]));
      if (++i == states.size()) i = 0;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string("nav2d analytic ") + (motion ? "motion" : "state") +
                 (colliding ? "/colliding" : "/free"));
}
BENCHMARK(BM_Nav2dAnalyticValidity)
    ->ArgNames({"motion", "colliding"})
    ->ArgsProduct({{0, 1}, {0, 1}});

// ---- Baxter kinematics

std::vector<bx::Joints> jointPool() {
  core::Rng rng(7);
  std::vector<bx::Joints> qs(256);
  for (bx::Joints& q : qs)
    for (int i = 0; i < bx::kJoints; ++i)
      q[i] = std::uniform_real_distribution<double>(bx::Arm::lower()[i], bx::Arm::upper()[i])(rng);
  return qs;
}

template <class F>
void armLoop(benchmark::State& state, F&& f) {
  const bx::Arm arm;
  const std::vector<bx::Joints> qs = jointPool();
  std::size_t i = 0;
  for (auto _ : state) {
    f(arm, qs[i]);
    if (++i == qs.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BaxterFkAllFrames(benchmark::State& state) {
  armLoop(state, [](const bx::Arm& arm, const bx::Joints& q) {
    bx::ArmFrames f = arm.forward(q);
    benchmark::DoNotOptimize(f);
  });
}
BENCHMARK(BM_BaxterFkAllFrames);

void BM_BaxterFkCapsules(benchmark::State& state) {
  armLoop(state, [](const bx::Arm& arm, const bx::Joints& q) {
    auto caps = arm.capsules(arm.forward(q));
    benchmark::DoNotOptimize(caps);
  });
}
BENCHMARK(BM_BaxterFkCapsules);

void BM_BaxterCapsulesAt(benchmark::State& state) {
  armLoop(state, [](const bx::Arm& arm, const bx::Joints& q) {
    auto caps = arm.capsulesAt(q);
    benchmark::DoNotOptimize(caps);
  });
}
BENCHMARK(BM_BaxterCapsulesAt);

void BM_BaxterSpoonTip(benchmark::State& state) {
  armLoop(state, [](const bx::Arm& arm, const bx::Joints& q) {
    Eigen::Vector3d p = arm.tip(q).translation();
    benchmark::DoNotOptimize(p);
  });
}
BENCHMARK(BM_BaxterSpoonTip);

void BM_BaxterTipPosition(benchmark::State& state) {
  armLoop(state, [](const bx::Arm& arm, const bx::Joints& q) {
    Eigen::Vector3d p = arm.tipPosition(q);
    benchmark::DoNotOptimize(p);
  });
}
BENCHMARK(BM_BaxterTipPosition);

void BM_BaxterTipJacobian(benchmark::State& state) {
  armLoop(state, [](const bx::Arm& arm, const bx::Joints& q) {
    auto j = arm.tipJacobian(q);
    benchmark::DoNotOptimize(j);
  });
}
BENCHMARK(BM_BaxterTipJacobian);

}  // namespace
