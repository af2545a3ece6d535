#include "core/guiding_path.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace strm::core {

GuidingPath::GuidingPath(const TaskModel& model, const Environment& env,
                         GuidingPathSettings settings)
    : model_(model), env_(env), settings_(settings) {
  const double w = model.spatialWeight(0);
  beta_ = settings_.smoothness * w * w;
}

double GuidingPath::objective(const std::vector<Vec>& path, const Landmarks& a) const {
  const FeatureSpec& f = model_.features();
  double F = 0.0;
  for (int s = 0; s < model_.states(); ++s)
    F += model_.stateCost(s, f.phi(path[s], env_.taskPoint(path[s]), a), a);
  for (int s = 0; s + 1 < model_.states(); ++s) F += beta_ * (path[s + 1] - path[s]).squaredNorm();
  return F;
}

double GuidingPath::optimise(const Landmarks& a) {
  const int S = model_.states(), d = env_.dim(), n = model_.featureDim();
  const FeatureSpec& f = model_.features();
  const Vec& lo = env_.lowerBounds();
  const Vec& hi = env_.upperBounds();
  std::vector<Vec> means(S);  // mu_s(a): a TP-GMM's move with the landmarks
  for (int s = 0; s < S; ++s) means[s] = model_.meanAt(s, a);
  if (!warm_) {
    path_.assign(S, 0.5 * (lo + hi));
    if (f.use_config)
      for (int s = 0; s < S; ++s) path_[s] = means[s].head(d).cwiseMax(lo).cwiseMin(hi);
  }
  const Mat A = f.selection();
  const Mat Aq = A.leftCols(d), Ap = A.rightCols(f.point_dim);
  const bool same = warm_ && last_landmarks_.rows() == a.rows() &&
                    last_landmarks_.cols() == a.cols() && last_landmarks_ == a;
  const int iterations = same ? settings_.warm_iterations : settings_.max_iterations;
  warm_ = true;
  last_landmarks_ = a;

  double F = objective(path_, a);
  double lambda = settings_.initial_damping;
  std::vector<Mat> D(S), Lc(S);  // diagonal blocks; Cholesky factors during elimination
  std::vector<Vec> g(S), y(S), step(S);
  iterations_ = 0;
  for (int it = 0; it < iterations; ++it) {
    ++iterations_;
    // Gradient and Gauss-Newton blocks of 0.5 |R|^2.
    for (int s = 0; s < S; ++s) {
      const Vec p = env_.taskPoint(path_[s]);
      const Vec r = model_.choleskyL(s).triangularView<Eigen::Lower>().solve(f.phi(path_[s], p, a) -
                                                                             means[s]);
      const Mat J = model_.choleskyL(s).triangularView<Eigen::Lower>().solve(
          Aq + Ap * env_.taskPointJacobian(path_[s]));  // n x d
      D[s] = J.transpose() * J;
      g[s] = J.transpose() * r;
      (void)n;
    }
    const double c = 2.0 * beta_;  // from the residual sqrt(2 beta)(q_{s+1} - q_s)
    for (int s = 0; s + 1 < S; ++s) {
      const Vec diff = path_[s + 1] - path_[s];
      g[s] -= c * diff;
      g[s + 1] += c * diff;
      D[s].diagonal().array() += c;
      D[s + 1].diagonal().array() += c;
    }
    bool accepted = false;
    for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
      // Solve (H + lambda diag(H)) step = -g, H block tridiagonal with off-diagonal -c I:
      // forward elimination, then back substitution.
      Mat Dk;
      bool factored = true;
      for (int s = 0; s < S && factored; ++s) {
        Dk = D[s];
        Dk.diagonal() *= (1.0 + lambda);
        Dk.diagonal().array() += 1e-12;
        Vec rhs = -g[s];
        if (s > 0) {
          // Schur complement: Dk -= c^2 * inv(L_{s-1})  ;  rhs += c * y_{s-1}
          Dk -= c * c * Lc[s - 1];
          rhs += c * y[s - 1];
        }
        Eigen::LLT<Mat> llt(Dk);
        // A block that is not numerically positive definite (or not finite) gives no step: the
        // attempt is rejected like an uphill one, with more damping.
        factored = llt.info() == Eigen::Success;
        if (!factored) break;
        Lc[s] = llt.solve(Mat::Identity(d, d));  // inverse of the eliminated block
        y[s] = Lc[s] * rhs;
        factored = Lc[s].allFinite() && y[s].allFinite();
      }
      if (!factored) {
        lambda *= 4.0;
        continue;
      }
      step[S - 1] = y[S - 1];
      for (int s = S - 2; s >= 0; --s) step[s] = y[s] + c * Lc[s] * step[s + 1];
      std::vector<Vec> trial(S);
      for (int s = 0; s < S; ++s) trial[s] = (path_[s] + step[s]).cwiseMax(lo).cwiseMin(hi);
      const double Ft = objective(trial, a);
      if (Ft < F) {
        const double decrease = (F - Ft) / std::max(1.0, std::abs(F));
        path_ = std::move(trial);
        F = Ft;
        lambda = std::max(lambda / 3.0, 1e-9);
        accepted = true;
        if (decrease < settings_.tolerance) return F;
      } else {
        lambda *= 4.0;
      }
    }
    if (!accepted) break;
  }
  return F;
}

}  // namespace strm::core
