#pragma once
// Uniform sampling in the configuration bounds ("No Biased Sampling", Fig. 9).
#include <random>

#include "core/environment.hpp"
#include "core/sampler.hpp"
#include "core/task_model.hpp"

namespace strm::variants {

class UniformSampler {
 public:
  static constexpr std::string_view kName = "uniform";
  static constexpr std::string_view kDoc =
      "uniform in the configuration bounds (Fig. 9 \"No Biased Sampling\")";
  explicit UniformSampler(const core::Environment& env) : env_(env) {}
  /// The planner's construction (Settings: PlannerSettings, variants/variant.hpp).
  template <class Settings>
  static UniformSampler make(const core::TaskModel&, const core::Environment& env,
                             const Settings&) {
    return UniformSampler(env);
  }
  void update(const core::Landmarks&) {}
  core::Vec draw(core::Rng& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    core::Vec q(env_.dim());
    for (int i = 0; i < env_.dim(); ++i)
      q[i] = env_.lowerBounds()[i] + u(rng) * (env_.upperBounds()[i] - env_.lowerBounds()[i]);
    return q;
  }

 private:
  const core::Environment& env_;
};
static_assert(core::Sampler<UniformSampler>);

}  // namespace strm::variants
