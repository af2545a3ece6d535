#include "core/guiding_path.hpp"

#include <gtest/gtest.h>

#include "tests/support/free_plane.hpp"
#include "tests/support/hmm_data.hpp"

namespace strm::core {
namespace {

using testing::landmarkTask;

TEST(GuidingPath, LowersTheObjectiveItMinimisesFromTheMeansStart) {
  Rng rng(4);
  const TaskModel model = landmarkTask(rng);
  testing::FreePlane plane;
  for (int trial = 0; trial < 10; ++trial) {
    Landmarks a(2, 1);
    a << 3.0 + 0.4 * trial, 6.5 - 0.3 * trial;
    GuidingPath guide(model, plane);
    std::vector<Vec> start;
    for (int s = 0; s < model.states(); ++s) start.push_back(model.mean(s).head(2));
    const double before = guide.objective(start, a);
    const double after = guide.optimise(a);
    EXPECT_LT(after, before) << "trial " << trial;
    EXPECT_NEAR(after, guide.objective(guide.path(), a), 1e-9);
  }
}

TEST(GuidingPath, EndsAtAStationaryPoint) {
  Rng rng(5);
  const TaskModel model = landmarkTask(rng);
  testing::FreePlane plane;
  Landmarks a(2, 1);
  a << 4.0, 5.0;
  GuidingPath guide(model, plane);
  guide.optimise(a);
  std::vector<Vec> p = guide.path();
  const double F = guide.objective(p, a);
  // Central differences of F at the optimum are ~0 relative to the scale of F.
  for (int s = 0; s < model.states(); ++s)
    for (int i = 0; i < 2; ++i) {
      const double h = 1e-5;
      p[s][i] += h;
      const double fp = guide.objective(p, a);
      p[s][i] -= 2 * h;
      const double fm = guide.objective(p, a);
      p[s][i] += h;
      EXPECT_NEAR((fp - fm) / (2 * h), 0.0, 1e-3 * (1.0 + F)) << "state " << s << " coord " << i;
    }
}

TEST(GuidingPath, FollowsTheLandmark) {
  Rng rng(6);
  const TaskModel model = landmarkTask(rng);
  testing::FreePlane plane;
  const Landmarks a = testing::landmark(4.0, 4.0), b = testing::landmark(5.0, 4.5);
  GuidingPath ga(model, plane), gb(model, plane);
  ga.optimise(a);
  gb.optimise(b);
  // The landmark-relative block dominates (small variance), so the path shifts with the landmark.
  Vec shift = Vec::Zero(2);
  for (int s = 0; s < model.states(); ++s) shift += (gb.path()[s] - ga.path()[s]) / model.states();
  EXPECT_NEAR(shift[0], 1.0, 0.35);
  EXPECT_NEAR(shift[1], 0.5, 0.35);
}

TEST(GuidingPath, AMovedLandmarkGetsTheFullOptimisationNotAWarmStep) {
  Rng rng(7);
  const TaskModel model = landmarkTask(rng);
  testing::FreePlane plane;
  const Landmarks a = testing::landmark(4.0, 4.0), b = testing::landmark(6.0, 5.5);
  GuidingPathSettings settings;
  settings.warm_iterations = 1;
  GuidingPath moved(model, plane, settings), cold(model, plane, settings);
  moved.optimise(a);
  moved.optimise(a);
  EXPECT_LE(moved.iterationsRun(), 1);  // same landmarks: a warm step
  const double f_moved = moved.optimise(b);
  EXPECT_GT(moved.iterationsRun(), 1);  // moved: up to max_iterations
  const double f_cold = cold.optimise(b);
  // Both reach the same optimum; one warm iteration from the old path would not.
  EXPECT_NEAR(f_moved, f_cold, 1e-4 * (1.0 + f_cold));
  GuidingPathSettings capped = settings;
  capped.max_iterations = 1;
  GuidingPath capped_guide(model, plane, capped);
  capped_guide.optimise(a);
  EXPECT_GT(capped_guide.optimise(b), f_cold + 1e-3);
}

}  // namespace
}  // namespace strm::core
