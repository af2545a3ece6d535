// The paper's figures and the success intervals printed beside them (experiments/paper.hpp).
#include "experiments/paper.hpp"

#include <gtest/gtest.h>

namespace strm::experiments {
namespace {

TEST(Wilson, MatchesPublishedValues) {
  // 8/10: [0.490, 0.943] (Wilson 1927; e.g. Newcombe 1998, Table I method 3).
  const Interval a = wilsonInterval(8, 10);
  EXPECT_NEAR(a.lo, 0.4902, 5e-4);
  EXPECT_NEAR(a.hi, 0.9433, 5e-4);
  // 15/15 (the paper's 2D result): [0.796, 1].
  const Interval b = wilsonInterval(15, 15);
  EXPECT_NEAR(b.lo, 0.7961, 5e-4);
  EXPECT_DOUBLE_EQ(b.hi, 1.0);
  // 0/10: [0, 0.278].
  const Interval c = wilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(c.lo, 0.0);
  EXPECT_NEAR(c.hi, 0.2775, 5e-4);
  // 5/10: symmetric about 1/2, [0.237, 0.763].
  const Interval d = wilsonInterval(5, 10);
  EXPECT_NEAR(d.lo, 0.2366, 5e-4);
  EXPECT_NEAR(d.lo + d.hi, 1.0, 1e-12);
  // No trials: no information.
  EXPECT_DOUBLE_EQ(wilsonInterval(0, 0).lo, 0.0);
  EXPECT_DOUBLE_EQ(wilsonInterval(0, 0).hi, 1.0);
}

TEST(Wilson, NarrowsAsTrialsGrow) {
  const Interval small = wilsonInterval(8, 10), large = wilsonInterval(80, 100);
  EXPECT_LT(large.hi - large.lo, small.hi - small.lo);
}

TEST(Wilson, SuccessTextShowsCountRateAndInterval) {
  EXPECT_EQ(successText(8, 10), "8/10 (80%, 95% CI 49-94%)");
  EXPECT_EQ(successText(30, 30), "30/30 (100%, 95% CI 89-100%)");
}

}  // namespace
}  // namespace strm::experiments
