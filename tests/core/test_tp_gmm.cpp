#include "core/tp_gmm.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <random>

namespace strm::core {
namespace {

/// A known TP-GMM over q (2-D, world frame) and p (2-D) relative to one landmark: in state s,
/// q ~ N(world_mean[s], world_cov[s]) and p - a ~ N(landmark_mean[s], landmark_cov[s]), so the
/// frames' product is the joint density and the per-frame Gaussians are the known answer.
struct KnownTpGmm {
  std::vector<Vec> world_mean, landmark_mean;
  std::vector<Mat> world_cov, landmark_cov;
  std::vector<int> durations;
};

KnownTpGmm threeStates() {
  KnownTpGmm k;
  const double wm[3][2] = {{0.0, 0.0}, {1.0, 0.5}, {2.0, 0.0}};
  const double lm[3][2] = {{-1.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}};
  for (int s = 0; s < 3; ++s) {
    k.world_mean.push_back(Vec{{wm[s][0], wm[s][1]}});
    k.landmark_mean.push_back(Vec{{lm[s][0], lm[s][1]}});
    Mat w(2, 2), l(2, 2);
    w << 0.04 * (s + 1), 0.01, 0.01, 0.03;
    l << 0.02, -0.005 * s, -0.005 * s, 0.05 - 0.01 * s;
    k.world_cov.push_back(w);
    k.landmark_cov.push_back(l);
  }
  k.durations = {15, 20, 15};
  return k;
}

Vec draw(const Vec& mean, const Mat& cov, Rng& rng) {
  std::normal_distribution<double> g;
  const Mat L = cov.llt().matrixL();
  Vec z(mean.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = g(rng);
  return mean + L * z;
}

/// Demonstrations of `truth`, the landmark drawn anew for each in [-3, 3]^2 (frames vary).
DemoSet sample(const KnownTpGmm& truth, int count, Rng& rng) {
  DemoSet set;
  set.robot = "synthetic";
  set.dt = 0.1;
  set.features = FeatureSpec{2, 2, true, {0}};
  std::uniform_real_distribution<double> where(-3.0, 3.0);
  std::uniform_int_distribution<int> jitter(-2, 2);
  for (int i = 0; i < count; ++i) {
    const Vec a{{where(rng), where(rng)}};
    std::vector<Vec> q, p;
    for (std::size_t s = 0; s < truth.durations.size(); ++s)
      for (int t = 0, n = truth.durations[s] + jitter(rng); t < n; ++t) {
        q.push_back(draw(truth.world_mean[s], truth.world_cov[s], rng));
        p.push_back(a + draw(truth.landmark_mean[s], truth.landmark_cov[s], rng));
      }
    Demonstration d;
    d.configurations.resize(2, static_cast<Eigen::Index>(q.size()));
    d.points.resize(2, static_cast<Eigen::Index>(q.size()));
    for (std::size_t t = 0; t < q.size(); ++t) {
      d.configurations.col(static_cast<Eigen::Index>(t)) = q[t];
      d.points.col(static_cast<Eigen::Index>(t)) = p[t];
    }
    d.landmarks = a;
    set.demos.push_back(std::move(d));
  }
  return set;
}

LearnSettings threeStateSettings() {
  LearnSettings s;
  s.states = 3;
  s.shrinkage = 1e-8;
  s.model = ModelKind::kTpGmm;
  return s;
}

class TpGmmRecovery : public ::testing::TestWithParam<int> {};

// Tolerances: 5 standard errors of a mean (sqrt(var_max / frames)) and of a covariance entry
// (var_max sqrt(2 / frames)) over the expected frames of a state, so they shrink as 1/sqrt(demos).
TEST_P(TpGmmRecovery, MeansAndCovariancesInEveryFrameWithinShrinkingTolerances) {
  const int demos = GetParam();
  const KnownTpGmm truth = threeStates();
  Rng rng(7u + static_cast<unsigned>(demos));
  const DemoSet set = sample(truth, demos, rng);
  TpGmmReport em;
  const TpGmm model = learnTpGmm(set, threeStateSettings(), nullptr, &em);
  ASSERT_EQ(model.frames(), 2);
  EXPECT_EQ(model.frameName(0), "world");
  EXPECT_EQ(model.frameName(1), "landmark 0");
  for (int s = 0; s < 3; ++s) {
    const double frames = static_cast<double>(demos * truth.durations[s]);
    const Mat* covs[2] = {&truth.world_cov[s], &truth.landmark_cov[s]};
    const Vec* means[2] = {&truth.world_mean[s], &truth.landmark_mean[s]};
    for (int j = 0; j < 2; ++j) {
      const double var = covs[j]->diagonal().maxCoeff();
      const double mean_tol = 5.0 * std::sqrt(var / frames);
      const double cov_tol = 5.0 * var * std::sqrt(2.0 / frames);
      EXPECT_LT((model.mean(s, j) - *means[j]).cwiseAbs().maxCoeff(), mean_tol)
          << "state " << s << " frame " << j << " demos " << demos;
      EXPECT_LT((model.covariance(s, j) - *covs[j]).cwiseAbs().maxCoeff(), cov_tol)
          << "state " << s << " frame " << j << " demos " << demos;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Demonstrations, TpGmmRecovery, ::testing::Values(5, 20, 80));

TEST(TpGmmEm, PenalisedLikelihoodNeverDecreases) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const DemoSet set = sample(threeStates(), 6, rng);
    LearnSettings settings = threeStateSettings();
    settings.shrinkage = 1e-3;
    settings.em_tolerance = 0.0;  // run to the cap: every step is checked
    settings.max_iterations = 30;
    TpGmmReport em;
    learnTpGmm(set, settings, nullptr, &em);
    ASSERT_GE(em.objective.size(), 2u);
    for (std::size_t i = 1; i < em.objective.size(); ++i)
      EXPECT_GE(em.objective[i], em.objective[i - 1] - 1e-9 * std::abs(em.objective[i - 1]))
          << "seed " << seed << " step " << i;
  }
}

TEST(ProductOfGaussians, TwoOneDimensionalGaussiansInClosedForm) {
  // N(1, 4) x N(3, 1): variance 1 / (1/4 + 1) = 0.8, mean 0.8 (1/4 + 3) = 2.6.
  const Gaussian g = productOfGaussians({{Vec{{1.0}}, Mat{{4.0}}}, {Vec{{3.0}}, Mat{{1.0}}}});
  EXPECT_NEAR(g.covariance(0, 0), 0.8, 1e-12);
  EXPECT_NEAR(g.mean[0], 2.6, 1e-12);
  EXPECT_THROW(productOfGaussians({}), InputError);
  EXPECT_THROW(productOfGaussians({{Vec{{0.0}}, Mat{{-1.0}}}}), InputError);
}

/// A TP-GMM over the world frame and two landmark frames, hand-made.
TpGmm twoLandmarkModel() {
  const FeatureSpec f{2, 2, true, {0, 1}};
  std::vector<std::vector<Vec>> means(2);
  std::vector<std::vector<Mat>> covs(2);
  for (int s = 0; s < 2; ++s) {
    means[s] = {Vec{{0.5 * s, 1.0}}, Vec{{-1.0, 0.2 * s}}, Vec{{0.3, -0.5}}};
    Mat a(2, 2), b(2, 2), c(2, 2);
    a << 0.3, 0.05, 0.05, 0.2;
    b << 0.1 + 0.1 * s, 0.02, 0.02, 0.15;
    c << 0.4, -0.1, -0.1, 0.25;
    covs[s] = {a, b, c};
  }
  return TpGmm(f, means, covs, {0.9, 0.8}, {1.0, 1.0});
}

TEST(TpGmmStepGaussians, CostIsTheFusedGaussianAtTheSensedLandmarks) {
  const TpGmm tp = twoLandmarkModel();
  const TaskModel steps = tp.stepGaussians();
  ASSERT_TRUE(steps.landmarkDependent());
  Rng rng(5u);
  std::normal_distribution<double> g;
  double k_min = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 2; ++s) {
    const Gaussian fused = tp.fuse(s, Mat::Zero(2, 2));
    k_min = std::min(k_min, 0.5 * std::log(fused.covariance.determinant()));
  }
  EXPECT_NEAR(steps.kMin(), k_min, 1e-12);
  for (int trial = 0; trial < 20; ++trial) {
    Landmarks a(2, 2);
    a << g(rng), g(rng), g(rng), g(rng);
    const Vec q{{g(rng), g(rng)}}, p{{g(rng), g(rng)}};
    const Vec y{{q[0], q[1], p[0], p[1]}};
    for (int s = 0; s < 2; ++s) {
      const Gaussian fused = tp.fuse(s, a);
      // The fused Gaussian equals the explicit product of the frames' moved Gaussians.
      const Mat pw = tp.covariance(s, 0).inverse(), p0 = tp.covariance(s, 1).inverse(),
                p1 = tp.covariance(s, 2).inverse();
      Mat lambda = Mat::Zero(4, 4);
      lambda.topLeftCorner(2, 2) = pw;
      lambda.bottomRightCorner(2, 2) = p0 + p1;
      Vec eta(4);
      eta << pw * tp.mean(s, 0), p0 * (tp.mean(s, 1) + a.col(0)) + p1 * (tp.mean(s, 2) + a.col(1));
      EXPECT_LT((fused.mean - lambda.inverse() * eta).cwiseAbs().maxCoeff(), 1e-10);
      const Vec r = y - fused.mean;
      const double expected = 0.5 * r.dot(fused.covariance.inverse() * r) +
                              0.5 * std::log(fused.covariance.determinant()) - k_min;
      const double got = steps.stateCost(s, steps.features().phi(q, p, a), a);
      EXPECT_NEAR(got, expected, 1e-9 * (1.0 + std::abs(expected))) << "state " << s;
    }
  }
}

TEST(TpGmmStepGaussians, OneFramePerBlockGivesLandmarkFreeMeans) {
  // With one landmark, p's only frame is that landmark's: phi's landmark block is its own
  // Gaussian wherever the landmark is, so the means do not move (G_s = 0).
  Rng rng(3u);
  const TpGmm tp = learnTpGmm(sample(threeStates(), 4, rng), threeStateSettings());
  const TaskModel steps = tp.stepGaussians();
  const Vec at0 = steps.meanAt(1, Mat::Zero(2, 1));
  const Vec moved = steps.meanAt(1, Mat::Constant(2, 1, 2.5));
  EXPECT_LT((at0 - moved).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((at0.tail(2) - tp.mean(1, 1)).cwiseAbs().maxCoeff(), 1e-12);
}

/// twoLandmarkModel's states with spreads that are a share of each frame's covariance.
TpGmm withSpreads(TpGmm tp, bool point_is_config) {
  std::vector<std::vector<Mat>> spread(2);
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < 3; ++j) spread[s].push_back((0.2 + 0.3 * j) * tp.covariance(s, j));
  tp.setSpread(spread);
  tp.setPointIsConfig(point_is_config);
  return tp;
}

TEST(TpGmmStepGaussians, SpreadsWeighTheFramesAndTheSharedMotionIsAddedOnce) {
  // Closed form of the spread-weighted product: for y = q observed by all three frames (the task
  // point is the configuration), mean (sum_j B_j^-1)^-1 sum_j B_j^-1 (mu_j + o_j) and covariance
  // that plus the frames' mean within-step part (Sigma_j - B_j) / 3; the step cost is that
  // Gaussian's negative log-density.
  const TpGmm tp = withSpreads(twoLandmarkModel(), true);
  ASSERT_EQ(tp.globalDim(), 2);
  const TaskModel steps = tp.stepGaussians();
  Rng rng(9u);
  std::normal_distribution<double> g;
  double k_min = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 2; ++s)
    k_min = std::min(k_min, 0.5 * std::log(tp.fuse(s, Mat::Zero(2, 2)).covariance.determinant()));
  EXPECT_NEAR(steps.kMin(), k_min, 1e-12);
  for (int trial = 0; trial < 10; ++trial) {
    Landmarks a(2, 2);
    a << g(rng), g(rng), g(rng), g(rng);
    const Vec q{{g(rng), g(rng)}};
    for (int s = 0; s < 2; ++s) {
      Mat lambda = Mat::Zero(2, 2), within = Mat::Zero(2, 2);
      Vec eta = Vec::Zero(2);
      for (int j = 0; j < 3; ++j) {
        const Mat b = tp.spreads()[s][j];
        const Vec centre = tp.mean(s, j) + (j == 0 ? Vec::Zero(2) : Vec(a.col(j - 1)));
        lambda += b.inverse();
        eta += b.inverse() * centre;
        within += (tp.covariance(s, j) - b) / 3.0;
      }
      const Vec mean = lambda.inverse() * eta;
      const Mat cov = lambda.inverse() + within;
      const Gaussian fused = tp.fuse(s, a);
      EXPECT_LT((fused.mean - mean).cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_LT((fused.covariance - cov).cwiseAbs().maxCoeff(), 1e-10);
      const Vec r = q - mean;
      const double expected =
          0.5 * r.dot(cov.inverse() * r) + 0.5 * std::log(cov.determinant()) - k_min;
      const double got = steps.stateCost(s, steps.features().phi(q, q, a), a);
      EXPECT_NEAR(got, expected, 1e-9 * (1.0 + std::abs(expected))) << "state " << s;
    }
  }
}

TEST(TpGmmStepGaussians, ARelevantFrameWinsOverIrrelevantOnesThatShareTheMotion) {
  // Demonstrations that end waiting at landmark 1 (a goal) wherever it is: in the last state the
  // goal frame's position hardly varies between demonstrations, the world's and landmark 0's
  // vary with the landmarks; all three see the same approach motion. The learned step must end
  // at a new goal, not at a compromise with where the demonstrations' goals were.
  Rng rng(21u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  DemoSet set;
  set.robot = "synthetic";
  set.features = FeatureSpec{2, 2, true, {0, 1}};
  set.dt = 0.1;
  for (int i = 0; i < 7; ++i) {
    Demonstration d;
    Landmarks a(2, 2);
    a << 4.0 + u(rng), 8.0 + u(rng), 4.0 + u(rng), 8.0 + u(rng);
    d.landmarks = a;
    const int T = 60;
    d.configurations.resize(2, T);
    for (int t = 0; t < T; ++t) {
      const double r = std::min(1.0, static_cast<double>(t) / 40.0);  // then waits there
      const Vec goal = a.col(1);
      d.configurations.col(t) = r * goal;  // from the origin
      d.configurations(0, t) += noise(rng);
      d.configurations(1, t) += noise(rng);
    }
    d.points = d.configurations;
    set.demos.push_back(d);
  }
  LearnSettings settings;
  settings.states = 6;
  settings.model = ModelKind::kTpGmm;
  const TpGmm tp = learnTpGmm(set, settings);
  ASSERT_TRUE(tp.pointIsConfig());
  Landmarks a(2, 2);
  a << 4.0, 9.5, 4.5, 6.5;  // the goal outside every demonstration's
  const Gaussian last = tp.fuse(tp.states() - 1, a);
  EXPECT_LT((last.mean - Vec(a.col(1))).norm(), 0.05) << last.mean.transpose();
  // The frames' product by their covariances alone (no spreads) is pulled towards the
  // demonstrated goals.
  TpGmm plain = tp;
  plain.setSpread({});
  EXPECT_GT((plain.fuse(tp.states() - 1, a).mean - Vec(a.col(1))).norm(),
            2.0 * (last.mean - Vec(a.col(1))).norm());
}

TEST(TpGmmFiles, RoundTripAndEachLoaderRefusesTheOtherKind) {
  const TpGmm tp = twoLandmarkModel();
  const std::string text = tp.toJson();
  const TpGmm back = TpGmm::fromJson(text, "m.json");
  EXPECT_EQ(back.toJson(), text);
  try {
    TaskModel::fromJson(text, "m.json");
    FAIL() << "the HMM loader read a tp-gmm file";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("m.json"), std::string::npos);
    EXPECT_NE(msg.find("tp-gmm"), std::string::npos);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
  Rng rng(1u);
  LearnSettings hmm = threeStateSettings();
  hmm.model = ModelKind::kHmm;
  const std::string hmm_text = learnTaskModel(sample(threeStates(), 3, rng), hmm).toJson();
  EXPECT_NE(hmm_text.find("\"kind\": \"hmm\""), std::string::npos);
  EXPECT_THROW(TpGmm::fromJson(hmm_text, "h.json"), InputError);
  std::string unknown = text;
  unknown.replace(unknown.find("\"tp-gmm\""), 8, "\"gmr\"");
  EXPECT_THROW(TpGmm::fromJson(unknown, "u.json"), InputError);
  EXPECT_THROW(TaskModel::fromJson(unknown, "u.json"), InputError);
  EXPECT_THROW(tp.stepGaussians().toJson(), InputError);
  // Spreads and point_is_config survive a file; a file with some spreads but not all is refused.
  const TpGmm spread = withSpreads(twoLandmarkModel(), true);
  const std::string spread_text = spread.toJson();
  EXPECT_EQ(TpGmm::fromJson(spread_text, "s.json").toJson(), spread_text);
  std::string partial = spread_text;
  const std::size_t at = partial.find("\"spread\"");
  ASSERT_NE(at, std::string::npos);
  partial.replace(at, 8, "\"spreaX\"");
  EXPECT_THROW(TpGmm::fromJson(partial, "p.json"), InputError);
}

TEST(TpGmmSettings, BadDemonstrationCountsAreInputErrors) {
  Rng rng(2u);
  const DemoSet set = sample(threeStates(), 3, rng);
  LearnSettings s = threeStateSettings();
  s.demonstrations = 4;
  EXPECT_THROW(learnTaskModel(set, s), InputError);
  s.demonstrations = -1;
  EXPECT_THROW(learnTaskModel(set, s), InputError);
  s.demonstrations = 2;
  LearnReport report;
  learnTaskModel(set, s, &report);
  EXPECT_EQ(report.segmentation.size(), 2u);
  s.demonstrations = 0;
  s.em_tolerance = -1.0;
  EXPECT_THROW(learnTaskModel(set, s), InputError);
}

}  // namespace
}  // namespace strm::core
