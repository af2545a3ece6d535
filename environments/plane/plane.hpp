#pragma once
// `plane`: a minimal world for tests, benchmarks and `strm plan`'s fallback — a point robot in the
// unit square [0, 1]^2 with static disc obstacles; p(q) = q. Motion checks are exact (segment to
// disc distance), so motionResolution() only matters to callers that discretise.
#include <vector>

#include "core/environment.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"

namespace strm::environments::plane {

struct Disc {
  double x, y, r;  ///< centre and radius, world units
};

class PlaneWorld final : public core::Environment {
 public:
  explicit PlaneWorld(std::vector<Disc> obstacles = {}, double speed = 1.0);

  int dim() const override { return 2; }
  const core::Vec& lowerBounds() const override { return lo_; }
  const core::Vec& upperBounds() const override { return hi_; }
  int pointDim() const override { return 2; }
  core::Vec taskPoint(const core::Vec& q) const override { return q; }
  void taskPointTo(const core::Vec& q, double* out) const override {
    out[0] = q[0];
    out[1] = q[1];
  }
  bool isStateValid(const core::Vec& q) const override;
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override;
  /// The segment a -> b keeps farther than r from c (a point robot; exact).
  bool motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                         double r) const override;
  /// The segment's bounding box.
  bool sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const override;
  double motionResolution() const override { return 1e-3; }
  double travelTime(const core::Vec& a, const core::Vec& b) const override {
    return (b - a).norm() / speed_;
  }
  const std::vector<Disc>& obstacles() const { return obstacles_; }

 private:
  std::vector<Disc> obstacles_;
  double speed_;
  core::Vec lo_, hi_;
};

/// `count` discs with radii uniform in [r_min, r_max] and centres uniform in the square.
std::vector<Disc> randomDiscs(core::Rng& rng, int count, double r_min, double r_max);

/// A synthetic task model for the plane: S states along a counter-clockwise loop around (0.5, 0.5)
/// of radius 0.3 (features [q; q - a_0], a_0 = the loop's centre in the demonstrations), with
/// random SPD covariances (standard deviations in [0.03, 0.12]) and stay probabilities in [0.5,
/// 0.95]; w_s = S / loop length. Deterministic in the generator.
core::TaskModel syntheticTaskModel(int states, core::Rng& rng);

}  // namespace strm::environments::plane
