#pragma once
// What the robot learns of a moving world (docs/design.md §17): a sensor that reads the true
// landmarks at a rate, with seeded Gaussian noise and occlusion intervals, and the predictors of
// the `prediction` axis, which turn its readings into the landmarks each task step is planned
// for. With the default settings the sensor reports the truth at every cycle and `none` plans for
// it, which is the paper's closed loop.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/obstacles.hpp"
#include "core/types.hpp"

namespace strm::core {

struct SensingSettings {
  double reading_period = 0.0;  ///< s between readings of a landmark; 0: every cycle
  double noise = 0.0;           ///< m, standard deviation of each coordinate of a reading
  double occlusion_rate = 0.0;  ///< long-run share of time each landmark is hidden, in [0, 1]
  double occlusion_s = 0.5;     ///< mean length of an occlusion interval, s (> 0)
  /// Throws InputError naming the setting that is out of range.
  void validate() const;
};

/// What the sensor reported at one cycle.
struct Reading {
  Landmarks value;           ///< each landmark's latest reading (held while it is hidden)
  std::vector<double> time;  ///< when each landmark was last read, s
  bool changed = false;      ///< `value` differs from the previous cycle's
};

/// The robot's landmark sensor. Each landmark is hidden during intervals that alternate with
/// visible ones, both of exponentially distributed length: hidden ones of mean occlusion_s,
/// visible ones of mean occlusion_s (1 - r) / r for occlusion_rate r, so a share r of the time is
/// hidden (r = 1: never seen after the first reading). A visible landmark is read when
/// reading_period has passed since its last reading, as the truth plus independent Gaussian
/// noise on each coordinate. Occlusion and noise come from streams seeded by `seed` alone, so a
/// fixed-clock trial repeats.
class Sensor {
 public:
  /// Throws InputError on invalid settings.
  Sensor(const SensingSettings& settings, std::uint64_t seed);
  /// The reading at simulated time t (non-decreasing between calls) of the landmarks whose truth
  /// is `truth`. The first call reads every landmark: the robot sees the scene before it starts.
  const Reading& read(double t, const Landmarks& truth);
  /// Whether landmark l is hidden at time t (t non-decreasing between calls for one landmark).
  bool hidden(int l, double t);

 private:
  SensingSettings settings_;
  std::uint64_t seed_;
  Rng noise_;
  Reading reading_;
  bool started_ = false;
  /// Per landmark: the times at which it turns hidden, visible, hidden, ... (visible at 0),
  /// drawn on demand from its own generator.
  std::vector<std::vector<double>> switches_;
  std::vector<Rng> occlusion_rng_;
};

/// The `prediction` axis: what a replanning cycle plans for.
enum class PredictionKind {
  kNone,    ///< "none": the last reading, for every step (the paper)
  kKalman,  ///< "kalman": a constant-velocity Kalman filter per landmark, predicted for the
            ///< expected time of each step, its variance widening the step's Gaussian
  kOracle,  ///< "oracle": the true landmarks at each step's expected time (an upper bound)
};
/// "none" | "kalman" | "oracle".
const char* predictionName(PredictionKind kind);
/// Those names in PredictionKind's order.
std::vector<std::string> predictionNames();

/// When a look-ahead predictor expects each task step (docs/design.md §17).
enum class StepTiming {
  kPlan,  ///< "plan": when the plan being executed reaches the step; later steps, and every step
          ///< before the first plan, at the demonstrations' pace from there
  kPace,  ///< "pace": the demonstrations' pace from the hand-over (each step's expected duration)
};
/// "plan" | "pace".
const char* stepTimingName(StepTiming timing);
/// Those names in StepTiming's order.
std::vector<std::string> stepTimingNames();

struct PredictionSettings {
  PredictionKind kind = PredictionKind::kNone;
  StepTiming timing = StepTiming::kPlan;
  /// kalman: spectral density of the white-noise acceleration of each coordinate, m^2/s^3.
  double accel_density = 1e-4;
  /// kalman: prior standard deviation of each velocity coordinate at the first reading, m/s.
  double initial_speed = 0.3;
  /// kalman: whether the prediction variance widens each step's Gaussian (docs/design.md §17);
  /// false plans for the predicted means alone (certainty equivalence), an ablation of the
  /// variance's share.
  bool widen = true;
  /// kalman: each predicted mean folded into its landmark's region (Scenario::landmarkRegion) as
  /// the motion bounces off the region's walls; false extrapolates in a straight line.
  bool walls = false;
  /// kalman: floor on the measurement standard deviation, m (the sensor's noise when larger):
  /// a filter told that readings are exact would trust one reading's rounding as a velocity.
  double min_noise = 1e-3;
  /// Throws InputError naming the setting that is out of range.
  void validate() const;
};

/// The landmarks a replanning cycle plans for. `now` serves everything that is not per step (the
/// learned keep-out, the biased sampler's guiding path); a look-ahead predictor adds the
/// landmarks of each task step and the variance of each landmark there.
struct Forecast {
  Landmarks now;
  std::vector<Landmarks> steps;  ///< empty, or one per task step
  Mat variance;                  ///< empty, or states x landmarks: m^2 in each coordinate
  /// The moving obstacles as last read (docs/design.md §18; empty without any): the planner's
  /// revalidation axis checks edges against them. Not part of the costs.
  Balls obstacles;
  Forecast() = default;
  // Implicit: a plain reading is a forecast that plans every step for it.
  Forecast(Landmarks a) : now(std::move(a)) {}  // NOLINT(google-explicit-constructor)
  /// The landmarks of task step s.
  const Landmarks& at(int s) const {
    return steps.empty() ? now : steps[static_cast<std::size_t>(s)];
  }
  /// The prediction variance of landmark l at step s (0 without one).
  double varianceAt(int s, int l) const { return variance.size() ? variance(s, l) : 0.0; }
};

/// The times of `states` task steps at the demonstrations' pace from t_from: step s > s_from at
/// t_from + sum of step_seconds[s_from .. s-1], steps up to s_from (and every step when
/// step_seconds is empty) at t_from.
std::vector<double> stepTimesAtPace(double t_from, int s_from, int states,
                                    const std::vector<double>& step_seconds);

/// Turns readings into forecasts (one object per trial).
class Predictor {
 public:
  /// `sensor_noise`: the sensor's noise setting, m (kalman's measurement model).
  Predictor(const PredictionSettings& settings, double sensor_noise);
  /// Takes in a reading: the landmarks read since the last call update the filter.
  void observe(const Reading& reading);
  /// The regions of the landmarks (index l: landmark l's, or nothing), used with `walls`.
  void setRegions(std::vector<std::optional<Box>> regions) { regions_ = std::move(regions); }
  /// The forecast for a plan that takes over at t_from; `step_times[s]` is when task step s is
  /// expected (one per step, e.g. stepTimesAtPace's). `truth(t)`: the true landmarks at time t
  /// (the oracle's; unused otherwise).
  Forecast forecast(double t_from, const std::vector<double>& step_times,
                    const std::function<Landmarks(double)>& truth) const;
  PredictionKind kind() const { return settings_.kind; }

 private:
  struct Track {             // one landmark's filter; each coordinate has the same covariance
    Vec position, velocity;  // per coordinate
    double p11 = 0, p12 = 0, p22 = 0;  // covariance of (position, velocity) of one coordinate
    double time = 0;                   // of the last update, s
    bool started = false;
  };
  void update(Track& track, const Vec& z, double t) const;
  /// The variance of each coordinate of the track's position at time t.
  double predictVariance(const Track& track, double t) const;

  PredictionSettings settings_;
  double measurement_variance_;
  Reading last_;
  std::vector<Track> tracks_;
  std::vector<std::optional<Box>> regions_;
};

}  // namespace strm::core
