#include "core/sensing.hpp"

#include <algorithm>
#include <cmath>

#include "core/motion.hpp"

namespace strm::core {

namespace {

bool finiteAtLeast(double v, double lo) { return std::isfinite(v) && v >= lo; }

}  // namespace

void SensingSettings::validate() const {
  if (!finiteAtLeast(reading_period, 0.0))
    throw InputError("sensing: reading_period must be a number >= 0 s");
  if (!finiteAtLeast(noise, 0.0)) throw InputError("sensing: sensor_noise must be a number >= 0 m");
  if (!(occlusion_rate >= 0.0 && occlusion_rate <= 1.0))
    throw InputError("sensing: occlusion_rate must be in [0, 1]");
  if (!(occlusion_s > 0.0) || !std::isfinite(occlusion_s))
    throw InputError("sensing: occlusion_s must be a number > 0 s");
}

Sensor::Sensor(const SensingSettings& settings, std::uint64_t seed)
    : settings_(settings), seed_(seed), noise_(seed * 0x2545F4914F6CDD1Dull + 0x5E45ull) {
  settings_.validate();
}

bool Sensor::hidden(int l, double t) {
  if (settings_.occlusion_rate <= 0.0) return false;
  if (settings_.occlusion_rate >= 1.0) return true;
  const auto i = static_cast<std::size_t>(l);
  while (switches_.size() <= i) {
    occlusion_rng_.emplace_back(seed_ * 0x9E3779B97F4A7C15ull + 0x0CC1ull +
                                static_cast<std::uint64_t>(switches_.size()));
    switches_.emplace_back();
  }
  std::vector<double>& s = switches_[i];
  const double r = settings_.occlusion_rate;
  std::exponential_distribution<double> visible(r / (settings_.occlusion_s * (1.0 - r)));
  std::exponential_distribution<double> hiding(1.0 / settings_.occlusion_s);
  while (s.empty() || s.back() <= t) {
    const double from = s.empty() ? 0.0 : s.back();
    // Even entries start hidden intervals (the landmark is visible from 0 to s[0]).
    s.push_back(from +
                (s.size() % 2 == 0 ? visible(occlusion_rng_[i]) : hiding(occlusion_rng_[i])));
  }
  // The number of switches at or before t: odd means hidden.
  return (std::upper_bound(s.begin(), s.end(), t) - s.begin()) % 2 == 1;
}

const Reading& Sensor::read(double t, const Landmarks& truth) {
  const Landmarks before = reading_.value;
  if (!started_ || reading_.value.rows() != truth.rows() || reading_.value.cols() != truth.cols()) {
    reading_.value = truth;
    reading_.time.assign(static_cast<std::size_t>(truth.cols()), t);
  }
  std::normal_distribution<double> normal(0.0, 1.0);
  for (Eigen::Index l = 0; l < truth.cols(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    const bool due = !started_ || t - reading_.time[i] >= settings_.reading_period;
    if (!due || (started_ && hidden(static_cast<int>(l), t))) continue;
    reading_.value.col(l) = truth.col(l);
    if (settings_.noise > 0.0)
      for (Eigen::Index k = 0; k < truth.rows(); ++k)
        reading_.value(k, l) += settings_.noise * normal(noise_);
    reading_.time[i] = t;
  }
  reading_.changed = !started_ || before.rows() != reading_.value.rows() ||
                     before.cols() != reading_.value.cols() || before != reading_.value;
  started_ = true;
  return reading_;
}

const char* predictionName(PredictionKind kind) {
  switch (kind) {
    case PredictionKind::kNone:
      return "none";
    case PredictionKind::kKalman:
      return "kalman";
    case PredictionKind::kOracle:
      return "oracle";
  }
  return "?";
}

const char* stepTimingName(StepTiming timing) {
  return timing == StepTiming::kPlan ? "plan" : "pace";
}

std::vector<std::string> stepTimingNames() {
  return {stepTimingName(StepTiming::kPlan), stepTimingName(StepTiming::kPace)};
}

std::vector<std::string> predictionNames() {
  return {predictionName(PredictionKind::kNone), predictionName(PredictionKind::kKalman),
          predictionName(PredictionKind::kOracle)};
}

void PredictionSettings::validate() const {
  if (!finiteAtLeast(accel_density, 0.0))
    throw InputError("prediction: kalman_accel must be a number >= 0");
  if (!finiteAtLeast(initial_speed, 0.0))
    throw InputError("prediction: kalman_initial_speed must be a number >= 0");
  if (!(min_noise > 0.0) || !std::isfinite(min_noise))
    throw InputError("prediction: the measurement noise floor must be > 0");
}

Predictor::Predictor(const PredictionSettings& settings, double sensor_noise)
    : settings_(settings) {
  settings_.validate();
  const double sd = std::max(sensor_noise, settings_.min_noise);
  measurement_variance_ = sd * sd;
}

void Predictor::update(Track& k, const Vec& z, double t) const {
  if (!k.started) {
    k.position = z;
    k.velocity = Vec::Zero(z.size());
    k.p11 = measurement_variance_;
    k.p12 = 0.0;
    k.p22 = settings_.initial_speed * settings_.initial_speed;
    k.time = t;
    k.started = true;
    return;
  }
  // Predict to t (constant velocity, white-noise acceleration of density q).
  const double dt = std::max(0.0, t - k.time), q = settings_.accel_density;
  k.position += dt * k.velocity;
  const double p11 = k.p11 + 2.0 * dt * k.p12 + dt * dt * k.p22 + q * dt * dt * dt / 3.0;
  const double p12 = k.p12 + dt * k.p22 + q * dt * dt / 2.0;
  const double p22 = k.p22 + q * dt;
  // Update with the position reading z (the same gain for every coordinate).
  const double s = p11 + measurement_variance_;
  const double k1 = p11 / s, k2 = p12 / s;
  const Vec innovation = z - k.position;
  k.position += k1 * innovation;
  k.velocity += k2 * innovation;
  k.p11 = (1.0 - k1) * p11;
  k.p12 = (1.0 - k1) * p12;
  k.p22 = p22 - k2 * p12;
  k.time = t;
}

double Predictor::predictVariance(const Track& k, double t) const {
  const double dt = std::max(0.0, t - k.time), q = settings_.accel_density;
  return k.p11 + 2.0 * dt * k.p12 + dt * dt * k.p22 + q * dt * dt * dt / 3.0;
}

void Predictor::observe(const Reading& reading) {
  const bool first = last_.time.empty();
  if (settings_.kind == PredictionKind::kKalman) {
    tracks_.resize(static_cast<std::size_t>(reading.value.cols()));
    for (std::size_t l = 0; l < tracks_.size(); ++l)
      if (first || l >= last_.time.size() || reading.time[l] > last_.time[l] || !tracks_[l].started)
        update(tracks_[l], reading.value.col(static_cast<Eigen::Index>(l)), reading.time[l]);
  }
  last_ = reading;
}

std::vector<double> stepTimesAtPace(double t_from, int s_from, int states,
                                    const std::vector<double>& step_seconds) {
  std::vector<double> when(static_cast<std::size_t>(std::max(states, 0)), t_from);
  for (int s = std::max(s_from, 0) + 1; s < states; ++s) {
    const auto i = static_cast<std::size_t>(s);
    when[i] = when[i - 1] + (i - 1 < step_seconds.size() ? step_seconds[i - 1] : 0.0);
  }
  return when;
}

Forecast Predictor::forecast(double t_from, const std::vector<double>& when,
                             const std::function<Landmarks(double)>& truth) const {
  if (settings_.kind == PredictionKind::kNone) return Forecast(last_.value);
  const int states = static_cast<int>(when.size());
  Forecast f;
  if (settings_.kind == PredictionKind::kOracle) {
    f.now = truth(t_from);
    for (int s = 0; s < states; ++s) f.steps.push_back(truth(when[static_cast<std::size_t>(s)]));
    return f;
  }
  const Eigen::Index L = last_.value.cols();
  const auto predict = [&](double t) {
    Landmarks a = last_.value;
    for (Eigen::Index l = 0; l < L; ++l) {
      const Track& k = tracks_[static_cast<std::size_t>(l)];
      a.col(l) = k.position + std::max(0.0, t - k.time) * k.velocity;
      const auto i = static_cast<std::size_t>(l);
      if (settings_.walls && i < regions_.size() && regions_[i])
        a.col(l) = reflectIntoBox(a.col(l), regions_[i]->lo, regions_[i]->hi);
    }
    return a;
  };
  f.now = predict(t_from);
  if (settings_.widen) f.variance = Mat::Zero(states, L);
  for (int s = 0; s < states; ++s) {
    const double t = when[static_cast<std::size_t>(s)];
    f.steps.push_back(predict(t));
    if (!settings_.widen) continue;
    for (Eigen::Index l = 0; l < L; ++l)
      f.variance(s, l) = predictVariance(tracks_[static_cast<std::size_t>(l)], t);
  }
  return f;
}

}  // namespace strm::core
