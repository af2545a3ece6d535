#pragma once
// The collision axis, "No Obstacle Avoidance" (Fig. 9): the planner's roadmap skips obstacle
// checks (bounds are still respected); the scenario's checker still judges the executed motion
// against the real obstacles.
#include <memory>
#include <string_view>

#include "core/environment.hpp"

namespace strm::variants {

/// Wraps an environment and answers validity queries from the bounds alone.
class ObstacleBlindEnvironment final : public core::Environment {
 public:
  explicit ObstacleBlindEnvironment(const core::Environment& inner) : inner_(inner) {}
  int dim() const override { return inner_.dim(); }
  const core::Vec& lowerBounds() const override { return inner_.lowerBounds(); }
  const core::Vec& upperBounds() const override { return inner_.upperBounds(); }
  int pointDim() const override { return inner_.pointDim(); }
  core::Vec taskPoint(const core::Vec& q) const override { return inner_.taskPoint(q); }
  void taskPointTo(const core::Vec& q, double* out) const override { inner_.taskPointTo(q, out); }
  core::Mat taskPointJacobian(const core::Vec& q) const override {
    return inner_.taskPointJacobian(q);
  }
  bool isStateValid(const core::Vec& q) const override {
    return (q.array() >= lowerBounds().array()).all() && (q.array() <= upperBounds().array()).all();
  }
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override {
    return isStateValid(a) && isStateValid(b);  // the bounds are a box: convex
  }
  double motionResolution() const override { return inner_.motionResolution(); }
  double travelTime(const core::Vec& a, const core::Vec& b) const override {
    return inner_.travelTime(a, b);
  }

 private:
  const core::Environment& inner_;
};

/// `ignored`: the roadmap validates against the bounds alone.
struct Ignored {
  static constexpr std::string_view kName = "ignored";
  static constexpr std::string_view kDoc =
      "the roadmap skips obstacle checks (Fig. 9 \"No Obstacle Avoidance\")";
  /// The environment the roadmap validates against: `env` without its obstacles.
  static std::unique_ptr<core::Environment> wrap(const core::Environment& env) {
    return std::make_unique<ObstacleBlindEnvironment>(env);
  }
};

}  // namespace strm::variants
