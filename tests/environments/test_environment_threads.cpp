// ctest-labels: threads
// The collision checkers may be queried from several threads at once (the parallel search does):
// nav2d's Box2D world, Baxter's FCL scene and its capsule kernel each give every thread the
// answers of a serial pass. These are the environment tests the ThreadSanitizer run needs; the
// single-threaded ones are in test_nav2d.cpp, test_baxter_scene.cpp and test_capsule_scene.cpp.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <thread>
#include <vector>

#include "environments/baxter/baxter.hpp"
#include "environments/baxter/capsule_scene.hpp"
#include "environments/baxter/scene.hpp"
#include "environments/nav2d/nav2d.hpp"

namespace strm::environments {
namespace {

/// Runs query(0..n-1) once serially, then on `threads` threads at once (odd ones in reverse
/// order, so the threads meet in the middle); every thread must give the serial answers.
void expectThreadsAgreeWithSerial(std::size_t n, int threads,
                                  const std::function<char(std::size_t)>& query) {
  std::vector<char> serial(n);
  for (std::size_t i = 0; i < n; ++i) serial[i] = query(i);
  std::vector<std::vector<char>> got(threads, std::vector<char>(n));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = t % 2 ? n - 1 - k : k;
        got[t][i] = query(i);
      }
    });
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(got[t], serial) << "thread " << t;
}

std::vector<baxter::Joints> uniformJoints(core::Rng& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<baxter::Joints> qs(n);
  for (baxter::Joints& q : qs)
    for (int i = 0; i < baxter::kJoints; ++i)
      q[i] = baxter::Arm::lower()[i] + u(rng) * (baxter::Arm::upper()[i] - baxter::Arm::lower()[i]);
  return qs;
}

TEST(Nav2dWorld, ConcurrentQueriesFromTwoThreadsAgreeWithSerialOnes) {
  const nav2d::Nav2dScenario sc(nav2d::Params{}, 14);
  const nav2d::World& world = sc.world();
  core::Rng rng(14);
  std::uniform_real_distribution<double> u(0.0, sc.params().width);
  std::vector<core::Vec> pts(4001, core::Vec::Zero(2));
  for (core::Vec& p : pts) p << u(rng), u(rng);
  expectThreadsAgreeWithSerial(4000, 2, [&](std::size_t i) {
    return static_cast<char>(world.isStateValid(pts[i]) +
                             2 * world.isMotionValid(pts[i], pts[i + 1]));
  });
}

TEST(BaxterScene, ConcurrentQueriesAgreeWithSerialOnes) {
  const baxter::Scene scene(baxter::Params{}, baxter::Layout{true, {0.72, 0.15}});
  core::Rng rng(3);
  const std::vector<baxter::Joints> qs = uniformJoints(rng, 3000);
  expectThreadsAgreeWithSerial(qs.size(), 2, [&](std::size_t i) {
    return static_cast<char>(scene.isStateValid(core::Vec(qs[i])));
  });
}

TEST(CapsuleScene, IsSafeToQueryFromSeveralThreads) {
  const baxter::BaxterScenario sc(baxter::Params{}, 1);
  const auto& ana = dynamic_cast<const baxter::CapsuleScene&>(
      sc.planningEnvironment(core::CollisionBackend::kAnalytic));
  core::Rng rng(5);
  const std::vector<baxter::Joints> qs = uniformJoints(rng, 2000);
  expectThreadsAgreeWithSerial(
      qs.size(), 4, [&](std::size_t i) { return static_cast<char>(ana.inContact(qs[i])); });
}

}  // namespace
}  // namespace strm::environments
