#pragma once
// The prediction axis (the paper's future work, §VI; docs/design.md §17): what a replanning
// cycle plans for, given the sensor's readings of the landmarks. A prediction policy sets the
// executor's core::PredictionSettings::kind (core/sensing.hpp holds the predictors).
#include <string_view>

#include "core/executor.hpp"

namespace strm::variants {

template <class P>
concept PredictionPolicy = requires(core::ExecutorSettings& s) {
  { P::kName } -> std::convertible_to<std::string_view>;
  { P::kDoc } -> std::convertible_to<std::string_view>;
  {P::apply(s)};
};

/// The paper's: every step planned for the last reading.
struct NoPrediction {
  static constexpr std::string_view kName = "none";
  static constexpr std::string_view kDoc = "plan every step for the last reading (the paper's)";
  static void apply(core::ExecutorSettings& s) { s.prediction.kind = core::PredictionKind::kNone; }
};
static_assert(PredictionPolicy<NoPrediction>);

struct KalmanPrediction {
  static constexpr std::string_view kName = "kalman";
  static constexpr std::string_view kDoc =
      "constant-velocity Kalman filter per landmark: each step planned for the landmark predicted "
      "at its expected time, the prediction's variance widening the step's Gaussian (ours)";
  static void apply(core::ExecutorSettings& s) {
    s.prediction.kind = core::PredictionKind::kKalman;
  }
};
static_assert(PredictionPolicy<KalmanPrediction>);

struct OraclePrediction {
  static constexpr std::string_view kName = "oracle";
  static constexpr std::string_view kDoc =
      "each step planned for the true landmark at its expected time (an upper bound, ours)";
  static void apply(core::ExecutorSettings& s) {
    s.prediction.kind = core::PredictionKind::kOracle;
  }
};
static_assert(PredictionPolicy<OraclePrediction>);

}  // namespace strm::variants
