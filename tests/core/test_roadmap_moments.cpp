// ctest-labels: threads
// Deferred edge moments (Roadmap::deferMoments / computeDeferredMoments): an initial roadmap's
// moments computed afterwards, on one thread or shared with the kept worker, or by the worker
// while the roadmap grows (pipelined), are those insertion computes, bit for bit (the TSan preset
// runs this file).
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>

#include "core/detail/worker.hpp"
#include "core/roadmap.hpp"
#include "environments/plane/plane.hpp"

namespace strm::core {
namespace {

/// A seeded plane roadmap of n vertices; its moments deferred after the first `eager` vertices
/// (and computed on `pipeline` from then on, if given); room for n vertices and 20000 edges
/// reserved after the first `reserve_at`, if given.
void build(Roadmap& rm, long seed, int n, int eager, detail::Worker* pipeline = nullptr,
           int reserve_at = -1) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    if (i == eager) rm.deferMoments(pipeline);
    if (i == reserve_at) rm.reserve(std::size_t(n), 20000);
    Vec q(2);
    q << u(rng), u(rng);
    rm.addVertex(q);
  }
}

/// A plane world of ten seeded discs.
environments::plane::PlaneWorld discWorld(long seed) {
  Rng rng(seed);
  return environments::plane::PlaneWorld(environments::plane::randomDiscs(rng, 10, 0.03, 0.1));
}

RoadmapSettings momentSettings() {
  RoadmapSettings settings;
  settings.connection_radius = 0.12;
  settings.quadrature_points = 4;
  return settings;
}

/// Every edge's moments in `got` are those in `want`, bit for bit.
void expectSameMoments(const Roadmap& got, const Roadmap& want, const std::string& where) {
  ASSERT_EQ(got.edgeCount(), want.edgeCount()) << where;
  const std::size_t bytes = std::size_t(want.momentSize()) * sizeof(double);
  for (EdgeId e = 0; e < want.edgeCount(); ++e)
    ASSERT_EQ(std::memcmp(got.edgeMoments(e), want.edgeMoments(e), bytes), 0)
        << where << ", edge " << e;
}

/// The worker takes a new job: no old one holds it.
void expectWorkerFree(detail::Worker& worker, const std::string& where) {
  bool ran = false;
  worker.run([&] { ran = true; });
  worker.wait();
  EXPECT_TRUE(ran) << where;
}

TEST(RoadmapMoments, DeferredMomentsEqualTheMomentsInsertionComputes) {
  const environments::plane::PlaneWorld world = discWorld(3);
  const RoadmapSettings settings = momentSettings();
  detail::Worker worker;
  for (long seed = 1; seed <= 3; ++seed)
    for (const bool shared : {false, true})
      for (const int eager_vertices : {0, 150}) {
        Roadmap eager(world, settings), deferred(world, settings);
        build(eager, seed, 400, 400);
        build(deferred, seed, 400, eager_vertices);
        ASSERT_GT(eager.edgeCount(), 1000u);
        ASSERT_EQ(deferred.edgeCount(), eager.edgeCount());
        const std::string where =
            "seed " + std::to_string(seed) + (shared ? ", shared" : ", one thread");
        // Not computed yet: the deferred edges' moments are still zero.
        EXPECT_EQ(deferred.edgeMoments(static_cast<EdgeId>(deferred.edgeCount() - 1))[0], 0.0);
        deferred.computeDeferredMoments(shared ? &worker : nullptr);
        deferred.computeDeferredMoments(&worker);  // nothing left: a no-op
        expectSameMoments(deferred, eager, where);
        // After the deferral, new edges get their moments at insertion again.
        Vec q(2);
        q << 0.5, 0.5;
        deferred.addVertex(q);
        eager.addVertex(q);
        expectSameMoments(deferred, eager, where + ", after the deferral");
      }
}

TEST(RoadmapMoments, PipelinedMomentsEqualTheMomentsInsertionComputes) {
  // The worker computes the moments while the roadmap grows: with room reserved (it runs to the
  // end of the build), without (every reallocation pauses it until that insertion is done) and
  // with room reserved partway (the reservation pauses it; it goes on after).
  const environments::plane::PlaneWorld world = discWorld(5);
  const RoadmapSettings settings = momentSettings();
  detail::Worker worker;
  enum Room { kReserved, kGrowing, kReservedPartway };
  for (long seed = 1; seed <= 3; ++seed)
    for (const Room room : {kReserved, kGrowing, kReservedPartway})
      for (const int eager_vertices : {0, 150}) {
        Roadmap eager(world, settings), pipelined(world, settings);
        if (room == kReserved) pipelined.reserve(400, 20000);
        build(eager, seed, 400, 400);
        build(pipelined, seed, 400, eager_vertices, &worker, room == kReservedPartway ? 200 : -1);
        ASSERT_GT(eager.edgeCount(), 1000u);
        if (room != kGrowing) {
          ASSERT_LT(eager.edgeCount(), 20000u);
        }
        pipelined.computeDeferredMoments(&worker);
        const char* how[] = {", reserved", ", growing", ", reserved partway"};
        const std::string where = "seed " + std::to_string(seed) + how[room] + ", eager " +
                                  std::to_string(eager_vertices);
        expectSameMoments(pipelined, eager, where);
        expectWorkerFree(worker, where);
      }
}

TEST(RoadmapMoments, ARoadmapDestroyedMidPipelineStopsItsJobFirst) {
  // Destroying the roadmap while its worker still computes moments must end the job before the
  // arrays go (ASan and TSan run this file).
  const environments::plane::PlaneWorld world = discWorld(7);
  const RoadmapSettings settings = momentSettings();
  detail::Worker worker;
  for (long seed = 1; seed <= 3; ++seed) {
    auto rm = std::make_unique<Roadmap>(world, settings);
    rm->reserve(300, 20000);
    build(*rm, seed, 300, 0, &worker);
    rm.reset();
    expectWorkerFree(worker, "seed " + std::to_string(seed));
  }
}

}  // namespace
}  // namespace strm::core
