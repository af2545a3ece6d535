#pragma once
// Synthetic demonstrations drawn from a known left-to-right HMM, for tests that need data with a
// known answer.
#include <Eigen/Cholesky>
#include <random>
#include <vector>

#include "core/demonstration.hpp"

namespace strm::testing {

struct KnownHmm {
  std::vector<core::Vec> means;
  std::vector<core::Mat> covs;
  std::vector<int> durations;  ///< mean frames per state; each demo draws duration +-jitter
  int jitter = 2;
};

/// A demo set whose "configurations" are the features themselves (config_dim = n, point_dim = n,
/// use_config only, points = configurations, one dummy landmark at the origin).
inline core::DemoSet sampleDemos(const KnownHmm& hmm, int count, core::Rng& rng) {
  const int n = static_cast<int>(hmm.means[0].size());
  core::DemoSet set;
  set.robot = "synthetic";
  set.dt = 0.1;
  set.features = core::FeatureSpec{n, n, true, {}};
  std::normal_distribution<double> gauss;
  std::uniform_int_distribution<int> jit(-hmm.jitter, hmm.jitter);
  for (int i = 0; i < count; ++i) {
    std::vector<core::Vec> frames;
    for (std::size_t s = 0; s < hmm.means.size(); ++s) {
      const core::Mat L = hmm.covs[s].llt().matrixL();
      const int dur = std::max(1, hmm.durations[s] + jit(rng));
      for (int t = 0; t < dur; ++t) {
        core::Vec z(n);
        for (int k = 0; k < n; ++k) z[k] = gauss(rng);
        frames.push_back(hmm.means[s] + L * z);
      }
    }
    core::Demonstration demo;
    demo.configurations.resize(n, static_cast<Eigen::Index>(frames.size()));
    for (std::size_t t = 0; t < frames.size(); ++t)
      demo.configurations.col(static_cast<Eigen::Index>(t)) = frames[t];
    demo.points = demo.configurations;
    demo.landmarks = core::Mat::Zero(n, 1);
    set.demos.push_back(std::move(demo));
  }
  return set;
}

}  // namespace strm::testing
