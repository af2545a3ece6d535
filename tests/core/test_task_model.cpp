#include "core/task_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "tests/support/hmm_data.hpp"

namespace strm::core {
namespace {

testing::KnownHmm fourStateHmm() {
  testing::KnownHmm h;
  h.means = {Vec::Zero(2), Vec(2), Vec(2), Vec(2)};
  h.means[1] << 3.0, 0.0;
  h.means[2] << 3.0, 3.0;
  h.means[3] << 0.0, 3.0;
  for (int s = 0; s < 4; ++s) {
    Mat c(2, 2);
    const double a = 0.05 * (s + 1), b = 0.02 * (3 - s), r = 0.3 * (s % 2 ? 1 : -1);
    c << a, r * std::sqrt(a * b), r * std::sqrt(a * b), b + 0.01;
    h.covs.push_back(c);
  }
  h.durations = {10, 15, 8, 12};
  return h;
}

class LearningRecoversAKnownModel : public ::testing::TestWithParam<int> {};

TEST_P(LearningRecoversAKnownModel, MeansCovariancesAndDurationsMatchWithinTolerance) {
  const testing::KnownHmm truth = fourStateHmm();
  Rng rng(static_cast<unsigned>(GetParam()));
  const DemoSet demos = testing::sampleDemos(truth, 40, rng);
  LearnSettings settings;
  settings.states = 4;
  settings.shrinkage = 1e-6;
  LearnReport report;
  const TaskModel model = learnTaskModel(demos, settings, &report);
  EXPECT_TRUE(report.converged);
  ASSERT_EQ(model.states(), 4);
  for (int s = 0; s < 4; ++s) {
    // ~400 frames per state: the standard error of a mean is ~0.01, of a covariance entry ~0.005.
    EXPECT_LT((model.mean(s) - truth.means[s]).norm(), 0.08) << "state " << s;
    EXPECT_LT((model.covariance(s) - truth.covs[s]).cwiseAbs().maxCoeff(), 0.03) << "state " << s;
    EXPECT_NEAR(report.mean_durations[s], truth.durations[s], 0.75) << "state " << s;
    EXPECT_NEAR(model.expectedDuration(s), truth.durations[s], 0.75) << "state " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, LearningRecoversAKnownModel, ::testing::Values(1, 2, 3, 4, 5));

TEST(Learning, SegmentationIsExactOnWellSeparatedStates) {
  testing::KnownHmm truth = fourStateHmm();
  for (Mat& c : truth.covs) c *= 0.01;  // states far apart relative to their spread
  Rng rng(7);
  const DemoSet demos = testing::sampleDemos(truth, 10, rng);
  LearnSettings settings;
  settings.states = 4;
  LearnReport report;
  learnTaskModel(demos, settings, &report);
  for (std::size_t i = 0; i < demos.demos.size(); ++i) {
    const Mat& x = demos.demos[i].configurations;
    for (int t = 0; t < x.cols(); ++t) {
      int nearest = 0;
      for (int s = 1; s < 4; ++s)
        if ((x.col(t) - truth.means[s]).norm() < (x.col(t) - truth.means[nearest]).norm())
          nearest = s;
      EXPECT_EQ(report.segmentation[i][t], nearest) << "demo " << i << " frame " << t;
    }
  }
}

TEST(Learning, SingularDataStillGivesAPositiveDefiniteModel) {
  DemoSet set;
  set.robot = "synthetic";
  set.dt = 0.1;
  set.features = FeatureSpec{2, 2, true, {0}};
  for (int i = 0; i < 3; ++i) {
    Demonstration d;
    // The robot moves along x only: zero variance in y, in its point and in y - landmark.
    d.configurations = Mat::Zero(2, 12);
    d.configurations.row(0) = Eigen::RowVectorXd::LinSpaced(12, 0.0, 1.0);
    d.points = d.configurations;
    d.landmarks = Mat::Ones(2, 1);
    set.demos.push_back(d);
  }
  LearnSettings settings;
  settings.states = 3;
  const TaskModel model = learnTaskModel(set, settings);
  for (int s = 0; s < 3; ++s) {
    EXPECT_TRUE(std::isfinite(model.logDet(s)));
    EXPECT_TRUE(model.precision(s).allFinite());
  }
}

TEST(Learning, RefusesDemonstrationsShorterThanTheNumberOfStates) {
  Rng rng(1);
  const DemoSet demos = testing::sampleDemos(fourStateHmm(), 3, rng);
  LearnSettings settings;
  settings.states = 200;
  EXPECT_THROW(learnTaskModel(demos, settings), InputError);
}

TEST(Learning, RefusesNonPositiveShrinkage) {
  Rng rng(1);
  const DemoSet demos = testing::sampleDemos(fourStateHmm(), 3, rng);
  LearnSettings settings;
  settings.states = 4;
  settings.shrinkage = 0.0;
  EXPECT_THROW(learnTaskModel(demos, settings), InputError);
}

// --- Viterbi against exhaustive enumeration -------------------------------------------------

double sequenceScore(const std::vector<int>& seq, const Mat& em, const std::vector<double>& ls,
                     const std::vector<double>& la) {
  double score = em(seq[0], 0);
  for (std::size_t t = 1; t < seq.size(); ++t)
    score += (seq[t] == seq[t - 1] ? ls[seq[t]] : la[seq[t - 1]]) + em(seq[t], t);
  return score;
}

void enumerate(int S, int T, std::vector<int>& seq, const std::function<void()>& visit) {
  const int t = static_cast<int>(seq.size());
  if (t == T) {
    if (seq.back() == S - 1) visit();
    return;
  }
  for (int step = 0; step <= 1; ++step) {
    const int s = seq.back() + step;
    if (s >= S) continue;
    seq.push_back(s);
    enumerate(S, T, seq, visit);
    seq.pop_back();
  }
}

TEST(Viterbi, MatchesExhaustiveEnumerationOnSmallCases) {
  Rng rng(11);
  std::normal_distribution<double> g(0.0, 2.0);
  std::uniform_real_distribution<double> p(0.05, 0.95);
  for (int trial = 0; trial < 200; ++trial) {
    const int S = 2 + trial % 3, T = S + trial % 5;
    Mat em(S, T);
    for (int s = 0; s < S; ++s)
      for (int t = 0; t < T; ++t) em(s, t) = g(rng);
    std::vector<double> ls(S), la(S);
    for (int s = 0; s < S; ++s) {
      const double a = p(rng);
      ls[s] = std::log(a);
      la[s] = std::log1p(-a);
    }
    double best = -std::numeric_limits<double>::infinity();
    std::vector<int> seq{0};
    enumerate(S, T, seq, [&] { best = std::max(best, sequenceScore(seq, em, ls, la)); });
    double score = 0.0;
    const std::vector<int> path = viterbiLeftToRight(em, ls, la, &score);
    EXPECT_NEAR(score, best, 1e-9) << "S=" << S << " T=" << T;
    EXPECT_NEAR(sequenceScore(path, em, ls, la), best, 1e-9);
    EXPECT_EQ(path.front(), 0);
    EXPECT_EQ(path.back(), S - 1);
  }
}

// --- Cost -----------------------------------------------------------------------------------

TaskModel handModel() {
  Mat c0(2, 2), c1(2, 2);
  c0 << 4.0, 0.0, 0.0, 1.0;
  c1 << 1.0, 0.0, 0.0, 1.0;
  Vec m0(2), m1(2);
  m0 << 1.0, 2.0;
  m1 << -1.0, 0.5;
  return TaskModel(FeatureSpec{2, 2, true, {}}, {m0, m1}, {c0, c1}, {0.8, 0.5}, {1.0, 1.0});
}

TEST(Cost, MatchesHandComputedValues) {
  const TaskModel m = handModel();
  EXPECT_NEAR(m.kMin(), 0.0, 1e-12);  // min(0.5 log 4, 0.5 log 1)
  Vec phi(2);
  phi << 3.0, 2.0;  // (2^2)/4 = 1 Mahalanobis^2 in state 0
  EXPECT_NEAR(m.stateCost(0, phi), 0.5 * 1.0 + 0.5 * std::log(4.0), 1e-12);
  // state 1: diff (4, 1.5) -> 16 + 2.25
  EXPECT_NEAR(m.stateCost(1, phi), 0.5 * 18.25, 1e-12);
  EXPECT_NEAR(m.stateCost(1, m.mean(1)), 0.0, 1e-12);
  EXPECT_NEAR(m.stayCost(0), -std::log(0.8), 1e-12);
  EXPECT_NEAR(m.advanceCost(0), -std::log(0.2), 1e-12);
}

TEST(Cost, TheBatchLogLikelihoodAgreesWithTheOneColumnFormToRounding) {
  // Learning's Viterbi takes every frame's emission from logLikelihoods; it must be the same
  // function as logLikelihood, the one the planner's costs use. Six correlated features, as in
  // nav2d's model, and columns near and far from the means.
  Rng rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec> means;
  std::vector<Mat> covs;
  for (int s = 0; s < 3; ++s) {
    const Mat a = Mat::NullaryExpr(6, 6, [&] { return g(rng); });
    covs.push_back(a * a.transpose() + 0.1 * Mat::Identity(6, 6));
    means.push_back(Vec::NullaryExpr(6, [&] { return 2.0 * g(rng); }));
  }
  const TaskModel m(FeatureSpec{6, 2, true, {}}, means, covs, {0.5, 0.6, 0.7}, {1.0, 1.0, 1.0});
  const Mat phis = Mat::NullaryExpr(6, 301, [&] { return 4.0 * g(rng); });
  for (int s = 0; s < 3; ++s) {
    const Eigen::RowVectorXd batch = m.logLikelihoods(s, phis);
    ASSERT_EQ(batch.size(), phis.cols());
    for (Eigen::Index t = 0; t < phis.cols(); ++t) {
      const double one = m.logLikelihood(s, phis.col(t));
      EXPECT_NEAR(batch[t], one, 1e-12 * (1.0 + std::abs(one))) << "state " << s << " col " << t;
    }
  }
}

TEST(Cost, IsNeverNegative) {
  Rng rng(3);
  const DemoSet demos = testing::sampleDemos(fourStateHmm(), 6, rng);
  LearnSettings settings;
  settings.states = 4;
  const TaskModel m = learnTaskModel(demos, settings);
  std::normal_distribution<double> g(0.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    Vec phi(2);
    phi << g(rng), g(rng);
    for (int s = 0; s < 4; ++s) {
      EXPECT_GE(m.stateCost(s, phi), 0.0);
      EXPECT_GE(m.stateCost(s, m.mean(s)), 0.0);
    }
  }
}

TEST(Cost, TheKMinShiftChangesNoOptimumOverTemporalAlignments) {
  // Along a fixed configuration path x_0..x_{m-1}, every way of placing the S-1 temporal edges
  // (q, s) -> (q, s+1) pays S-1 temporal costs, so shifting every c_s by k_min shifts every
  // alignment's total by (S-1) k_min and leaves the best alignment where it was.
  Rng rng(5);
  const DemoSet demos = testing::sampleDemos(fourStateHmm(), 6, rng);
  LearnSettings settings;
  settings.states = 4;
  const TaskModel m = learnTaskModel(demos, settings);
  ASSERT_GT(std::abs(m.kMin()), 1e-3);  // the shift is not trivially zero
  const Mat& path = demos.demos[0].configurations;
  const int S = 4, len = 9;
  double best_shifted = 1e300, best_raw = 1e300;
  std::vector<int> arg_shifted, arg_raw;
  // choose the frames a_1 <= a_2 <= a_3 at which the temporal edges are taken
  for (int a1 = 0; a1 < len; ++a1)
    for (int a2 = a1; a2 < len; ++a2)
      for (int a3 = a2; a3 < len; ++a3) {
        const int at[3] = {a1, a2, a3};
        double shifted = 0.0, raw = 0.0;
        for (int k = 0; k < S - 1; ++k) {
          const Vec phi = path.col(at[k] * 3);
          shifted += m.stateCost(k + 1, phi) + m.advanceCost(k);
          raw += m.stateCost(k + 1, phi) + m.kMin() + m.advanceCost(k);
        }
        if (shifted < best_shifted) best_shifted = shifted, arg_shifted = {a1, a2, a3};
        if (raw < best_raw) best_raw = raw, arg_raw = {a1, a2, a3};
      }
  EXPECT_EQ(arg_shifted, arg_raw);
  EXPECT_NEAR(best_raw - best_shifted, (S - 1) * m.kMin(), 1e-9);
}

TEST(TaskModelFile, RoundTripsThroughJson) {
  const TaskModel m = handModel();
  const TaskModel back = TaskModel::fromJson(m.toJson(), "memory");
  ASSERT_EQ(back.states(), m.states());
  for (int s = 0; s < m.states(); ++s) {
    EXPECT_LT((back.mean(s) - m.mean(s)).norm(), 1e-12);
    EXPECT_LT((back.covariance(s) - m.covariance(s)).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(back.stayProbability(s), m.stayProbability(s));
    EXPECT_DOUBLE_EQ(back.spatialWeight(s), m.spatialWeight(s));
  }
}

TEST(TaskModelFile, RefusesANonPositiveDefiniteCovariance) {
  std::string text = handModel().toJson();
  const auto pos = text.find("4.0");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 3, "-4.0");
  try {
    TaskModel::fromJson(text, "model.json");
    FAIL() << "accepted a negative variance";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("positive definite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("model.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strm::core
