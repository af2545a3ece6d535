#pragma once
// The guiding trajectory of biased sampling (paper §IV-C "Expansion", docs/design.md §6): the
// locally optimal configuration sequence for the sensed landmarks, obstacles ignored.
#include <vector>

#include "core/environment.hpp"
#include "core/task_model.hpp"

namespace strm::core {

struct GuidingPathSettings {
  double smoothness = 1.0;  ///< beta = smoothness * w^2 (w: the model's spatial weight), >= 0
  int max_iterations = 30;  ///< Levenberg-Marquardt iterations per optimise() call
  /// Iterations when warm-started from the previous solution for the same landmarks; a call with
  /// other landmarks than the last one runs max_iterations (a moved landmark is not a small step).
  int warm_iterations = 5;
  double initial_damping = 1e-3;  ///< LM damping lambda, relative to the normal matrix diagonal
  double tolerance = 1e-9;  ///< stop when the relative decrease of the objective is below this
};

/// Minimises  F(q_0..q_{S-1}) = sum_s c_s(phi(q_s, a)) + beta * sum_s |q_{s+1} - q_s|^2
/// by Levenberg-Marquardt on the whitened residuals L_s^-1 (phi(q_s) - mu_s) and
/// sqrt(2 beta) (q_{s+1} - q_s). The normal matrix is block tridiagonal (S blocks of d x d) and
/// is solved by block Cholesky elimination in O(S d^3). Configurations are clamped to the bounds.
class GuidingPath {
 public:
  GuidingPath(const TaskModel& model, const Environment& env, GuidingPathSettings settings = {});

  /// Optimises for landmarks `a`: from the configuration part of the means the first time (or if
  /// the model has no configuration block, from the bounds' centre), warm-started afterwards
  /// (warm_iterations while `a` stays the same, max_iterations when it changed).
  /// Returns the objective F.
  double optimise(const Landmarks& a);
  /// The current trajectory, one configuration per state.
  const std::vector<Vec>& path() const { return path_; }
  /// F for an arbitrary trajectory (for tests and diagnostics).
  double objective(const std::vector<Vec>& path, const Landmarks& a) const;
  double beta() const { return beta_; }
  int iterationsRun() const { return iterations_; }

 private:
  const TaskModel& model_;
  const Environment& env_;
  GuidingPathSettings settings_;
  double beta_;
  std::vector<Vec> path_;
  bool warm_ = false;
  Landmarks last_landmarks_;
  int iterations_ = 0;
};

}  // namespace strm::core
