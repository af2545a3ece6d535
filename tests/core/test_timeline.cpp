// The executor's committed motion (core/detail/timeline.hpp): when a followed plan reaches each
// task step, which look-ahead predictions take as the step's time.
#include "core/detail/timeline.hpp"

#include <gtest/gtest.h>

#include "tests/support/free_plane.hpp"

namespace strm::core {
namespace {

Vec xy(double x, double y) { return (Vec(2) << x, y).finished(); }

// A plan from (0, 0) at step 1: 3 m to (3, 0) still at step 1, then a temporal edge to step 2
// there, then 4 m up to (3, 4) entering step 4 (steps 2 -> 4 at once is a plan's view of two
// temporal edges at one vertex).
Plan planAlongTwoLegs() {
  Plan p;
  p.found = true;
  p.q = {xy(0, 0), xy(3, 0), xy(3, 0), xy(3, 4)};
  p.step = {1, 1, 2, 4};
  return p;
}

TEST(Timeline, StepTimesAreWhenTheFollowedPlanEntersEachStepAndThePaceAfterIt) {
  const testing::FreePlane plane(10.0, /*speed=*/2.0);
  detail::Timeline line;
  line.points.push_back({0.0, xy(0, 0), 1});
  // Installed at t = 1 s, held until 1.5 s, then followed at 2 m/s.
  line.install(1.0, 1.5, planAlongTwoLegs(), plane);
  const std::vector<double> pace = {0.25, 0.25, 0.25, 0.25, 0.25, 0.25};
  const std::vector<double> when = line.stepTimes(1.0, 1, 6, pace);
  ASSERT_EQ(when.size(), 6u);
  EXPECT_DOUBLE_EQ(when[0], 1.0);        // behind the robot: the hand-over
  EXPECT_DOUBLE_EQ(when[1], 1.0);        // the step it is in
  EXPECT_DOUBLE_EQ(when[2], 1.5 + 1.5);  // (3, 0) after 3 m at 2 m/s
  EXPECT_DOUBLE_EQ(when[3], 1.5 + 3.5);  // steps 3 and 4 both on arriving at (3, 4)
  EXPECT_DOUBLE_EQ(when[4], 1.5 + 3.5);
  EXPECT_DOUBLE_EQ(when[5], 1.5 + 3.5 + 0.25);  // past the plan: the pace from its last step
  // Asked from later on, steps already entered are at the hand-over time.
  const std::vector<double> later = line.stepTimes(3.5, 2, 6, pace);
  EXPECT_DOUBLE_EQ(later[2], 3.5);
  EXPECT_DOUBLE_EQ(later[3], 5.0);
  EXPECT_DOUBLE_EQ(later[5], 5.25);
}

TEST(Timeline, WithoutStepsAheadOnTheTimelineStepTimesAreThePace) {
  const testing::FreePlane plane;
  detail::Timeline line;
  line.points.push_back({0.0, xy(1, 1), 0});
  const std::vector<double> pace = {1.0, 2.0, 4.0};
  EXPECT_EQ(line.stepTimes(0.5, 0, 4, pace), stepTimesAtPace(0.5, 0, 4, pace));
  EXPECT_EQ(stepTimesAtPace(0.5, 0, 4, pace), (std::vector<double>{0.5, 1.5, 3.5, 7.5}));
  EXPECT_EQ(stepTimesAtPace(0.5, 2, 4, pace), (std::vector<double>{0.5, 0.5, 0.5, 4.5}));
}

}  // namespace
}  // namespace strm::core
