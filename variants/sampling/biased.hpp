#pragma once
// Biased sampling around the guiding trajectory (the paper's, §IV-C "Expansion"; docs/design.md
// §6): a mixture over states s of N(q*_s, gamma * Sigma_s[config block]), where q* is the locally
// optimal guiding path for the sensed landmarks.
#include <Eigen/Cholesky>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/guiding_path.hpp"
#include "core/sampler.hpp"

namespace strm::variants {

struct BiasedSamplingSettings {
  double gamma = 1.0;  ///< scale of the state covariances' configuration block (> 0)
  /// Fraction of draws taken uniformly in the bounds instead (our choice, not the paper's: the
  /// guiding path ignores obstacles, and a little uniform exploration connects the roadmap around
  /// obstacles that block it). 0 reproduces the paper's pure mixture.
  double uniform_fraction = 0.1;
  core::GuidingPathSettings guiding;
};

namespace detail {
inline std::string shortNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}
}  // namespace detail

class BiasedSampler {
 public:
  static constexpr std::string_view kName = "biased";
  static constexpr std::string_view kDoc =
      "around the guiding path for the sensed landmarks (the paper's)";
  /// The planner's construction (Settings: PlannerSettings, variants/variant.hpp, which includes
  /// this header).
  template <class Settings>
  static BiasedSampler make(const core::TaskModel& model, const core::Environment& env,
                            const Settings& settings) {
    return BiasedSampler(model, env, settings.biased);
  }
  BiasedSampler(const core::TaskModel& model, const core::Environment& env,
                BiasedSamplingSettings settings = {})
      : env_(env),
        guide_(model, env, settings.guiding),
        uniform_fraction_(settings.uniform_fraction) {
    const int d = env.dim();
    for (int s = 0; s < model.states(); ++s) {
      // Without a configuration block in the features, fall back to an isotropic spread of one
      // state's typical travel (1 / w).
      core::Mat cov = model.features().use_config
                          ? core::Mat(model.covariance(s).topLeftCorner(d, d))
                          : core::Mat(core::Mat::Identity(d, d) /
                                      (model.spatialWeight(s) * model.spatialWeight(s)));
      // The task model's covariances are positive definite, but gamma scales them: a gamma so
      // small (or large) that the product under- or overflows leaves no factor to draw with.
      const Eigen::LLT<core::Mat> llt(settings.gamma * cov);
      const core::Mat factor = llt.matrixL();
      if (llt.info() != Eigen::Success || !factor.allFinite() ||
          factor.diagonal().minCoeff() <= 0.0)
        throw core::InputError("biased sampling: gamma x the covariance of state " +
                               std::to_string(s) + " is not positive definite (gamma " +
                               detail::shortNumber(settings.gamma) + ")");
      factors_.push_back(factor);
    }
  }
  void update(const core::Landmarks& a) { guide_.optimise(a); }
  core::Vec draw(core::Rng& rng) const {
    const int d = env_.dim();
    if (uniform_fraction_ > 0.0 &&
        std::uniform_real_distribution<double>(0.0, 1.0)(rng) < uniform_fraction_) {
      core::Vec q(d);
      for (int i = 0; i < d; ++i)
        q[i] = std::uniform_real_distribution<double>(env_.lowerBounds()[i],
                                                      env_.upperBounds()[i])(rng);
      return q;
    }
    std::uniform_int_distribution<int> pick(0, static_cast<int>(factors_.size()) - 1);
    std::normal_distribution<double> gauss;
    const int s = pick(rng);
    core::Vec z(d);
    for (int i = 0; i < d; ++i) z[i] = gauss(rng);
    // Out-of-bounds draws are rejected by the planner like any invalid sample (clamping would
    // pile samples onto the boundary).
    return guide_.path()[s] + factors_[s] * z;
  }
  const core::GuidingPath& guidingPath() const { return guide_; }

 private:
  const core::Environment& env_;
  core::GuidingPath guide_;
  std::vector<core::Mat> factors_;
  double uniform_fraction_;
};
static_assert(core::Sampler<BiasedSampler>);

}  // namespace strm::variants
