#pragma once
// An obstacle-free square [0, width]^2 for a point robot with task point p(q) = q; optional disc
// obstacles. Small enough to reason about by hand in tests.
#include <vector>

#include "core/environment.hpp"

namespace strm::testing {

class FreePlane : public core::Environment {
 public:
  struct Disc {
    core::Vec centre;
    double radius;
  };
  explicit FreePlane(double width = 10.0, double speed = 1.0, std::vector<Disc> discs = {})
      : lo_(core::Vec::Zero(2)),
        hi_(core::Vec::Constant(2, width)),
        speed_(speed),
        discs_(std::move(discs)) {}
  int dim() const override { return 2; }
  const core::Vec& lowerBounds() const override { return lo_; }
  const core::Vec& upperBounds() const override { return hi_; }
  int pointDim() const override { return 2; }
  core::Vec taskPoint(const core::Vec& q) const override { return q; }
  bool isStateValid(const core::Vec& q) const override {
    if ((q.array() < lo_.array()).any() || (q.array() > hi_.array()).any()) return false;
    for (const Disc& d : discs_)
      if ((q - d.centre).norm() < d.radius) return false;
    return true;
  }
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override {
    if (!isStateValid(a) || !isStateValid(b)) return false;
    for (const Disc& d : discs_) {  // exact segment-disc distance
      const core::Vec ab = b - a;
      const double len2 = ab.squaredNorm();
      const double u = len2 > 0 ? std::clamp((d.centre - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((a + u * ab - d.centre).norm() < d.radius) return false;
    }
    return true;
  }
  double motionResolution() const override { return 0.01; }
  double travelTime(const core::Vec& a, const core::Vec& b) const override {
    return (b - a).norm() / speed_;
  }

 private:
  core::Vec lo_, hi_;
  double speed_;
  std::vector<Disc> discs_;
};

}  // namespace strm::testing
