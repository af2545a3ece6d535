#include "core/motion.hpp"

#include <cmath>
#include <numbers>

namespace strm::core {

const char* motionName(MotionKind kind) {
  switch (kind) {
    case MotionKind::kJump:
      return "jump";
    case MotionKind::kConstantVelocity:
      return "constant-velocity";
    case MotionKind::kRandomWalk:
      return "random-walk";
    case MotionKind::kSinusoid:
      return "sinusoid";
    case MotionKind::kCrossing:
      return "crossing";
  }
  return "?";
}

std::vector<std::string> motionNames() {
  return {motionName(MotionKind::kJump), motionName(MotionKind::kConstantVelocity),
          motionName(MotionKind::kRandomWalk), motionName(MotionKind::kSinusoid),
          motionName(MotionKind::kCrossing)};
}

namespace {

Vec unitGaussian(Rng& rng, Eigen::Index n) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (;;) {
    Vec v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = normal(rng);
    const double norm = v.norm();
    if (norm > 1e-12) return v / norm;
  }
}

}  // namespace

MovingPoint::MovingPoint(MotionKind kind, Vec lo, Vec hi, Vec start, double speed,
                         std::uint64_t seed)
    : kind_(kind),
      lo_(std::move(lo)),
      hi_(std::move(hi)),
      start_(std::move(start)),
      speed_(speed),
      rng_(seed) {
  if (lo_.size() != hi_.size() || lo_.size() != start_.size() || lo_.size() == 0)
    throw InputError("moving point: the region and the start must have the same dimension");
  if (!(speed >= 0.0) || !std::isfinite(speed))
    throw InputError("moving point: the speed must be a finite number >= 0");
  for (Eigen::Index i = 0; i < lo_.size(); ++i)
    if (!(lo_[i] <= start_[i] && start_[i] <= hi_[i]))
      throw InputError("moving point: the start lies outside its region");
  direction_ = unitGaussian(rng_, lo_.size());
  if (kind_ == MotionKind::kCrossing) {
    Eigen::Index axis = 0;
    (hi_ - lo_).maxCoeff(&axis);
    const double sense = direction_[axis] < 0.0 ? -1.0 : 1.0;
    direction_.setZero();
    direction_[axis] = sense;
  }
  if (kind_ == MotionKind::kSinusoid) {
    amplitude_ = 0.25 * (hi_ - lo_).minCoeff();
    // A sine of amplitude A and angular frequency w covers 4A a period 2 pi / w: mean speed
    // 2 A w / pi.
    omega_ = amplitude_ > 0.0 ? std::numbers::pi * speed_ / (2.0 * amplitude_) : 0.0;
  }
  if (kind_ == MotionKind::kRandomWalk) {
    corners_.push_back(start_);
    headings_.push_back(direction_);
  }
}

Vec MovingPoint::unbounded(double tau) const {
  switch (kind_) {
    case MotionKind::kJump:
      return start_;
    case MotionKind::kConstantVelocity:
    case MotionKind::kCrossing:
      return start_ + speed_ * tau * direction_;
    case MotionKind::kSinusoid:
      return start_ + amplitude_ * std::sin(omega_ * tau) * direction_;
    case MotionKind::kRandomWalk: {
      const auto k = static_cast<std::size_t>(std::floor(tau / kTurnInterval));
      while (corners_.size() <= k) {
        const Vec& h = headings_.back();
        corners_.push_back(corners_.back() + speed_ * kTurnInterval * h);
        Vec next = h;
        if (h.size() == 2) {
          const double a = std::atan2(h[1], h[0]) + turn_(rng_);
          next << std::cos(a), std::sin(a);
        } else {
          for (Eigen::Index i = 0; i < next.size(); ++i) next[i] += turn_(rng_);
          next = next.norm() > 1e-12 ? Vec(next / next.norm()) : h;
        }
        headings_.push_back(next);
      }
      return corners_[k] + speed_ * (tau - static_cast<double>(k) * kTurnInterval) * headings_[k];
    }
  }
  return start_;
}

Vec reflectIntoBox(Vec x, const Vec& lo, const Vec& hi) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double span = hi[i] - lo[i];
    if (!(span > 0.0)) {
      x[i] = lo[i];
      continue;
    }
    double y = std::fmod(x[i] - lo[i], 2.0 * span);
    if (y < 0.0) y += 2.0 * span;
    x[i] = lo[i] + (y <= span ? y : 2.0 * span - y);
  }
  return x;
}

Vec MovingPoint::at(double tau) const {
  if (!(tau > 0.0) || kind_ == MotionKind::kJump) return start_;
  return reflectIntoBox(unbounded(tau), lo_, hi_);
}

}  // namespace strm::core
