#include "core/guiding_path.hpp"

#include <gtest/gtest.h>

#include "tests/support/free_plane.hpp"
#include "tests/support/hmm_data.hpp"

namespace strm::core {
namespace {

/// A 5-state task over x = [q ; q - a]: the configuration block pulls toward the demonstrated
/// positions and the landmark block toward fixed offsets from the landmark.
TaskModel landmarkTask(Rng& rng) {
  DemoSet set;
  set.robot = "plane";
  set.dt = 0.1;
  set.features = FeatureSpec{2, 2, true, {0}};
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> lm(3.0, 7.0);
  for (int i = 0; i < 8; ++i) {
    Demonstration d;
    d.landmarks = Mat(2, 1);
    d.landmarks << lm(rng), lm(rng);
    d.configurations.resize(2, 50);
    for (int t = 0; t < 50; ++t) {
      const double u = t / 49.0;
      d.configurations(0, t) = d.landmarks(0, 0) + 2.0 * std::cos(3.0 * u) + noise(rng);
      d.configurations(1, t) = d.landmarks(1, 0) + 2.0 * std::sin(3.0 * u) + noise(rng);
    }
    d.points = d.configurations;
    set.demos.push_back(d);
  }
  LearnSettings ls;
  ls.states = 5;
  ls.shrinkage = 1e-3;
  return learnTaskModel(set, ls);
}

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
  Landmarks a(2, 1), b(2, 1);
  a << 4.0, 4.0;
  b << 5.0, 4.5;
  GuidingPath ga(model, plane), gb(model, plane);
  ga.optimise(a);
  gb.optimise(b);
  // The landmark-relative block dominates (small variance), so the path shifts with the landmark.
  Vec shift = Vec::Zero(2);
  for (int s = 0; s < model.states(); ++s) shift += (gb.path()[s] - ga.path()[s]) / model.states();
  EXPECT_NEAR(shift[0], 1.0, 0.35);
  EXPECT_NEAR(shift[1], 0.5, 0.35);
}

}  // namespace
}  // namespace strm::core
