#pragma once
// Synthetic demonstrations drawn from a known left-to-right HMM, for tests that need data with a
// known answer.
#include <Eigen/Cholesky>
#include <cmath>
#include <random>
#include <vector>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"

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

/// One 2-D landmark at (x, y), as a 2 x 1 Landmarks matrix.
inline core::Landmarks landmark(double x, double y) {
  core::Landmarks l(2, 1);
  l << x, y;
  return l;
}

/// A 5-state task over x = [q ; q - a]: the configuration block pulls toward the demonstrated
/// positions and the landmark block toward fixed offsets from the landmark.
inline core::TaskModel landmarkTask(core::Rng& rng) {
  core::DemoSet set;
  set.robot = "plane";
  set.dt = 0.1;
  set.features = core::FeatureSpec{2, 2, true, {0}};
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> lm(3.0, 7.0);
  for (int i = 0; i < 8; ++i) {
    core::Demonstration d;
    d.landmarks = core::Mat(2, 1);
    d.landmarks << lm(rng), lm(rng);
    d.configurations.resize(2, 50);
    for (int t = 0; t < 50; ++t) {
      const double u = t / 49.0;
      d.configurations(0, t) = d.landmarks(0, 0) + 2.0 * std::cos(3.0 * u) + noise(rng);
      d.configurations(1, t) = d.landmarks(1, 0) + 2.0 * std::sin(3.0 * u) + noise(rng);
    }
    d.points = d.configurations;
    set.demos.push_back(d);
  }
  core::LearnSettings ls;
  ls.states = 5;
  ls.shrinkage = 1e-3;
  return core::learnTaskModel(set, ls);
}

}  // namespace strm::testing
