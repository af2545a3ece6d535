// The sensor and the predictors (core/sensing.hpp): exact by default, noise and occlusion with
// their set statistics, a reading rate, a Kalman filter against a textbook matrix filter, the
// oracle, and the widened step cost against a directly widened model.
#include "core/sensing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/edge_cost.hpp"
#include "core/motion.hpp"
#include "core/task_model.hpp"
#include "environments/plane/plane.hpp"

namespace strm::core {
namespace {

Landmarks at(double x, double y) { return (Landmarks(2, 1) << x, y).finished(); }

TEST(Sensor, ByDefaultReportsTheTruthAndWhetherItChanged) {
  Sensor sensor(SensingSettings{}, 7);
  const Reading& r0 = sensor.read(0.0, at(1, 2));
  EXPECT_EQ(r0.value, at(1, 2));
  EXPECT_TRUE(r0.changed);  // the first reading
  EXPECT_FALSE(sensor.read(0.1, at(1, 2)).changed);
  const Reading& r2 = sensor.read(0.2, at(1.5, 2));
  EXPECT_EQ(r2.value, at(1.5, 2));
  EXPECT_TRUE(r2.changed);
  EXPECT_EQ(r2.time[0], 0.2);
}

TEST(Sensor, NoiseHasTheSetStandardDeviationAndNoBias) {
  SensingSettings s;
  s.noise = 0.05;
  Sensor sensor(s, 3);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double e = sensor.read(0.01 * i, at(1, 2)).value(0, 0) - 1.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.05, 0.05 * 0.03);  // about 6 standard errors of a sample deviation
}

TEST(Sensor, OcclusionHidesTheSetShareOfTimeAndHoldsTheLastReading) {
  SensingSettings s;
  s.occlusion_rate = 0.3;
  s.occlusion_s = 0.5;
  Sensor sensor(s, 5);
  sensor.read(0.0, at(0, 0));
  int hidden = 0, n = 0;
  double held_since = -1.0;
  for (double t = 0.01; t < 5000.0; t += 0.01, ++n) {
    const Reading& r = sensor.read(t, at(t, 0));
    const bool h = sensor.hidden(0, t);
    hidden += h;
    if (h) {
      // Hidden: the value is the truth at the last reading, which was before t.
      EXPECT_LT(r.time[0], t);
      EXPECT_EQ(r.value(0, 0), r.time[0]);
      if (held_since < 0) held_since = r.time[0];
    } else {
      ASSERT_EQ(r.value(0, 0), t);
    }
  }
  // About 10,000 visible/hidden pairs: the share is within a few percent of the set rate.
  EXPECT_NEAR(static_cast<double>(hidden) / n, 0.3, 0.02);
  EXPECT_GT(held_since, 0.0);
  // Rate 1: never seen again after the first reading.
  s.occlusion_rate = 1.0;
  Sensor blind(s, 5);
  blind.read(0.0, at(1, 1));
  EXPECT_EQ(blind.read(3.0, at(2, 2)).value, at(1, 1));
}

TEST(Sensor, ReadsNoMoreOftenThanItsPeriod) {
  SensingSettings s;
  s.reading_period = 0.1;
  Sensor sensor(s, 1);
  sensor.read(0.0, at(0, 0));
  EXPECT_EQ(sensor.read(0.05, at(1, 0)).value, at(0, 0));
  EXPECT_FALSE(sensor.read(0.06, at(1, 0)).changed);
  EXPECT_EQ(sensor.read(0.1, at(1, 0)).value, at(1, 0));
}

TEST(Sensor, RefusesSettingsOutOfRange) {
  for (auto bad : {SensingSettings{-1, 0, 0, 0.5}, SensingSettings{0, -0.1, 0, 0.5},
                   SensingSettings{0, 0, 1.5, 0.5}, SensingSettings{0, 0, -0.1, 0.5},
                   SensingSettings{0, 0, 0.2, 0.0}})
    EXPECT_THROW(Sensor(bad, 1), InputError);
}

// A textbook constant-velocity Kalman filter with explicit 2 x 2 matrices, one coordinate: the
// reference for Predictor's scalar algebra.
struct MatrixKalman {
  Eigen::Vector2d x;
  Eigen::Matrix2d P;
  double t = 0, q, r;
  MatrixKalman(double z, double t0, double q_, double r_, double v0) : t(t0), q(q_), r(r_) {
    x << z, 0;
    P << r, 0, 0, v0 * v0;
  }
  static Eigen::Matrix2d F(double dt) { return (Eigen::Matrix2d() << 1, dt, 0, 1).finished(); }
  Eigen::Matrix2d Q(double dt) const {
    return q * (Eigen::Matrix2d() << dt * dt * dt / 3, dt * dt / 2, dt * dt / 2, dt).finished();
  }
  void update(double z, double t1) {
    const double dt = t1 - t;
    x = F(dt) * x;
    P = F(dt) * P * F(dt).transpose() + Q(dt);
    const Eigen::RowVector2d H(1, 0);
    const double S = (H * P * H.transpose())(0, 0) + r;
    const Eigen::Vector2d K = P * H.transpose() / S;
    x += K * (z - x[0]);
    P = (Eigen::Matrix2d::Identity() - K * H) * P;
    t = t1;
  }
  std::pair<double, double> predict(double t1) const {
    const double dt = t1 - t;
    const Eigen::Matrix2d Pp = F(dt) * P * F(dt).transpose() + Q(dt);
    return {(F(dt) * x)[0], Pp(0, 0)};
  }
};

TEST(Predictor, KalmanAgreesWithATextbookMatrixFilter) {
  PredictionSettings ps;
  ps.kind = PredictionKind::kKalman;
  SensingSettings ss;
  ss.noise = 0.02;
  Sensor sensor(ss, 9);
  Predictor k(ps, ss.noise);
  std::optional<MatrixKalman> ref_x, ref_y;
  for (int i = 0; i <= 300; ++i) {
    const double t = 0.013 * i;
    const Reading& r = sensor.read(t, at(1.0 + 0.3 * t, 2.0 - 0.1 * t));
    k.observe(r);
    if (!ref_x) {
      ref_x.emplace(r.value(0, 0), t, ps.accel_density, ss.noise * ss.noise, ps.initial_speed);
      ref_y.emplace(r.value(1, 0), t, ps.accel_density, ss.noise * ss.noise, ps.initial_speed);
    } else {
      ref_x->update(r.value(0, 0), t);
      ref_y->update(r.value(1, 0), t);
    }
  }
  // Steps 0..3 expected 0.5 s apart from t_from = 4 s (the robot at step 1: step 0 at t_from too).
  const double t_from = 4.0;
  const Forecast f = k.forecast(t_from, stepTimesAtPace(t_from, 1, 4, {0.5, 0.5, 0.5, 0.5}), {});
  ASSERT_EQ(f.steps.size(), 4u);
  const double when[4] = {t_from, t_from, t_from + 0.5, t_from + 1.0};
  for (int s = 0; s < 4; ++s) {
    const auto [mx, vx] = ref_x->predict(when[s]);
    const auto [my, vy] = ref_y->predict(when[s]);
    EXPECT_NEAR(f.steps[s](0, 0), mx, 1e-12) << s;
    EXPECT_NEAR(f.steps[s](1, 0), my, 1e-12) << s;
    EXPECT_NEAR(f.variance(s, 0), vx, 1e-12) << s;
    EXPECT_NEAR(vx, vy, 1e-15);
  }
  // The filter has found the motion: a second ahead the truth lies within three of its standard
  // deviations (mostly the random acceleration's share, q / 3 m^2 after a second).
  const double sd = std::sqrt(f.variance(3, 0));
  EXPECT_LT(sd, std::sqrt(ps.accel_density / 3.0) + 2 * ss.noise);
  EXPECT_NEAR(f.steps[3](0, 0), 1.0 + 0.3 * 5.0, 3 * sd);
  EXPECT_NEAR(f.steps[3](1, 0), 2.0 - 0.1 * 5.0, 3 * sd);
  EXPECT_LT(f.variance(0, 0), f.variance(3, 0));
  EXPECT_EQ(f.now, f.steps[0]);
}

TEST(Predictor, KalmanWithoutWideningPlansForTheSameMeansAndNoVariance) {
  PredictionSettings wide, narrow;
  wide.kind = narrow.kind = PredictionKind::kKalman;
  narrow.widen = false;
  Sensor sensor(SensingSettings{}, 3);
  Predictor a(wide, 0.0), b(narrow, 0.0);
  for (int i = 0; i <= 40; ++i) {
    const Reading& r = sensor.read(0.1 * i, at(1.0 + 0.2 * i * 0.1, 1.0));
    a.observe(r);
    b.observe(r);
  }
  const std::vector<double> when = stepTimesAtPace(4.0, 0, 3, {1.0, 1.0, 1.0});
  const Forecast fa = a.forecast(4.0, when, {}), fb = b.forecast(4.0, when, {});
  ASSERT_EQ(fb.steps.size(), 3u);
  EXPECT_EQ(fb.now, fa.now);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(fb.at(s), fa.at(s)) << s;
    EXPECT_GT(fa.varianceAt(s, 0), 0.0) << s;
    EXPECT_EQ(fb.varianceAt(s, 0), 0.0) << s;
  }
  EXPECT_EQ(fb.variance.size(), 0);
  // Two seconds ahead the filter has the beacon's 0.2 m/s: 1.8 + 0.4 m at 4 + 2 s.
  EXPECT_NEAR(fb.at(2)(0, 0), 2.2, 0.01);
}

// With walls, a forecast seconds ahead follows a landmark that bounces in its box: the filter's
// straight line folded at the walls lands where the true (reflected) motion is, and without walls
// it runs out of the box.
TEST(Predictor, KalmanWithWallsFoldsItsForecastIntoTheLandmarksRegion) {
  const Box box{(Vec(2) << 0.0, 0.0).finished(), (Vec(2) << 2.0, 1.0).finished()};
  const MovingPoint truth(MotionKind::kConstantVelocity, box.lo, box.hi,
                          (Vec(2) << 0.5, 0.5).finished(), 1.0, 7);
  PredictionSettings straight, walls;
  straight.kind = walls.kind = PredictionKind::kKalman;
  walls.walls = true;
  Predictor a(straight, 0.0), b(walls, 0.0);
  b.setRegions({box});
  Sensor sensor(SensingSettings{}, 5);
  // 0.3 s of readings: the landmark has not reached a wall yet, so the filter sees a straight
  // line at 1 m/s.
  double t = 0.0;
  for (; t <= 0.3 + 1e-9; t += 0.02) {
    const Landmarks l = truth.at(t);
    a.observe(sensor.read(t, l));
    b.observe(sensor.read(t, l));
  }
  const std::vector<double> when{t, t + 1.5, t + 3.0};
  const Forecast fa = a.forecast(t, when, {}), fb = b.forecast(t, when, {});
  for (int s = 0; s < 3; ++s) {
    const Vec x = fb.at(s).col(0), truth_x = truth.at(when[s]);
    EXPECT_LE((x - truth_x).norm(), 0.03) << s;
    EXPECT_TRUE((x.array() >= box.lo.array()).all() && (x.array() <= box.hi.array()).all()) << s;
  }
  // Straight on, 3 s at 1 m/s leaves a box 2 m wide.
  const Vec far = fa.at(2).col(0);
  EXPECT_FALSE((far.array() >= box.lo.array()).all() && (far.array() <= box.hi.array()).all());
  // A hand-folded case: 4.5 in [0, 2] bounces off 2 and off 0 to 0.5; -0.25 off 0 to 0.25.
  EXPECT_EQ(reflectIntoBox((Vec(2) << 4.5, -0.25).finished(), box.lo, box.hi),
            (Vec(2) << 0.5, 0.25).finished());
}

TEST(Predictor, NoneIsTheLastReadingAndOracleTheTruthAtEachStepsTime) {
  Sensor sensor(SensingSettings{}, 1);
  Predictor none(PredictionSettings{}, 0.0);
  none.observe(sensor.read(0.0, at(1, 1)));
  const Forecast n = none.forecast(2.0, stepTimesAtPace(2.0, 0, 3, {1.0, 1.0, 1.0}), {});
  EXPECT_TRUE(n.steps.empty());
  EXPECT_EQ(n.at(2), at(1, 1));
  PredictionSettings os;
  os.kind = PredictionKind::kOracle;
  Predictor oracle(os, 0.0);
  oracle.observe(sensor.read(0.5, at(1, 1)));
  const Forecast o = oracle.forecast(2.0, stepTimesAtPace(2.0, 0, 3, {1.0, 1.0, 1.0}),
                                     [](double t) { return at(t, 0); });
  EXPECT_EQ(o.now, at(2.0, 0));
  EXPECT_EQ(o.at(0), at(2.0, 0));
  EXPECT_EQ(o.at(1), at(3.0, 0));
  EXPECT_EQ(o.at(2), at(4.0, 0));
}

// A one-state-pair model over the plane (d = k = 2, features [q; p - a_0]).
TaskModel planeModel() {
  FeatureSpec f;
  f.config_dim = 2;
  f.point_dim = 2;
  f.landmarks = {0};
  std::vector<Vec> means{(Vec(4) << 1, 1, 0.5, 0).finished(), (Vec(4) << 2, 1, 0, 0.5).finished()};
  Mat c0 = Mat::Identity(4, 4) * 0.2;
  c0(0, 2) = c0(2, 0) = 0.05;
  Mat c1 = Mat::Identity(4, 4) * 0.1;
  return TaskModel(f, means, {c0, c1}, {0.9, 0.9}, {1.0, 1.0});
}

TEST(StateQuadratics, PerStepLandmarksAndAWidenedCovarianceGiveTheDirectCosts) {
  const TaskModel model = planeModel();
  const environments::plane::PlaneWorld env;
  StateQuadratics quad(model);
  Forecast f;
  f.now = at(0.5, 0.5);
  f.steps = {at(0.5, 0.5), at(0.9, 0.2)};
  f.variance = (Mat(2, 1) << 0.0, 0.04).finished();
  quad.setLandmarks(f);
  // The direct widened model: state 1's landmark block with 0.04 more variance.
  std::vector<Vec> means{model.mean(0), model.mean(1)};
  Mat c1 = model.covariance(1);
  c1(2, 2) += 0.04;
  c1(3, 3) += 0.04;
  const TaskModel widened(model.features(), means, {model.covariance(0), c1}, {0.9, 0.9},
                          {1.0, 1.0});
  for (const Vec& q : {(Vec(2) << 1.2, 0.7).finished(), (Vec(2) << 0.1, 2.0).finished()}) {
    std::vector<double> moments(packedMomentSize(4), 0.0);
    accumulateMoments(liftedPoint(env, q), 1.0, moments.data());
    EXPECT_NEAR(quad.evaluate(0, moments.data()), referenceStateCost(model, env, q, f.steps[0], 0),
                1e-12);
    // k_min stays the model's: the widened model's cost shifted back by the two k_mins.
    const double direct =
        referenceStateCost(widened, env, q, f.steps[1], 1) + widened.kMin() - model.kMin();
    EXPECT_NEAR(quad.evaluate(1, moments.data()), direct, 1e-12);
  }
}

TEST(StateQuadratics, RefusesAForecastWithTheWrongNumberOfSteps) {
  const TaskModel model = planeModel();
  StateQuadratics quad(model);
  Forecast f;
  f.now = at(0, 0);
  f.steps = {at(0, 0)};
  EXPECT_THROW(quad.setLandmarks(f), InputError);
}

}  // namespace
}  // namespace strm::core
