#pragma once
// Edge costs of the spatiotemporal roadmap (paper §IV-B, docs/design.md §3 and the §10 hint).
//
//   spatial  (q_i, s) -> (q_j, s):   w_s * |q_j - q_i| * integral_0^1 c_s(q(t)) dt  - log a_ss
//   temporal (q, s)   -> (q, s+1):   c_{s+1}(q) - log a_{s,s+1}
//
// The line integral is computed by a fixed Gauss–Legendre rule on [0, 1] (RoadmapSettings::
// quadrature_points nodes; exact for integrands that are polynomials of degree <= 2n-1 in t, e.g.
// any quadratic c_s along a segment when p(q) is affine).
//
// Fast path (the §10 hint): phi = A x - b(a) is affine in the lifted point x = [q; p(q)], so
//   c_s(x) = 0.5 x^T G_s x - h_s^T x + k_s,   G_s = A^T P_s A,  h_s = A^T P_s (b + mu_s),
//   k_s = 0.5 (b + mu_s)^T P_s (b + mu_s) + 0.5 log det Sigma_s - k_min,
// and the quadrature sum_k w_k c_s(x_k) = <coef_s, [M2; M1]> + k_s depends on the edge only through
// its moments M1 = sum_k w_k x_k and M2 = sum_k w_k x_k x_k^T, computed once at insertion. A
// landmark update recomputes (coef_s, k_s) for every state in O(S n^2); an edge is then O(m^2).
#include <vector>

#include "core/environment.hpp"
#include "core/sensing.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"

namespace strm::core {

/// A quadrature rule on [0, 1]: sum_k weights[k] f(nodes[k]) ~ integral_0^1 f(t) dt.
struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;  ///< sum to 1
  /// Gauss–Legendre with n nodes (1 <= n <= 32), nodes by Newton's method on P_n.
  static QuadratureRule gaussLegendre(int n);
};

/// Size of a packed moment vector for lifted dimension m: the upper triangle of M2 (row-major,
/// i <= j) followed by M1, m (m + 1) / 2 + m doubles.
constexpr int packedMomentSize(int m) { return m * (m + 1) / 2 + m; }

/// out[0 .. packedMomentSize(m)) += weight * [upper(x x^T); x].
void accumulateMoments(const Vec& x, double weight, double* out);

/// Lifted point x = [q; p(q)] (size d + k).
Vec liftedPoint(const Environment& env, const Vec& q);

/// Packed quadrature moments of the straight segment a -> b (fills packedMomentSize(d + k)
/// doubles at `out`). Calls env.taskPoint once per node.
void segmentMoments(const Environment& env, const Vec& a, const Vec& b, const QuadratureRule& rule,
                    double* out);

/// Per-state quadratic forms of c_s in x for one set of landmarks (the fast evaluator).
class StateQuadratics {
 public:
  StateQuadratics() = default;
  /// The model's feature spec fixes d, k and A.
  explicit StateQuadratics(const TaskModel& model);

  /// Recomputes (coef_s, k_s) for every state for the forecast's landmarks (k x L: one set, or one
  /// per state) and, where it has a prediction variance v for a landmark the features use, the
  /// covariance Sigma_s + v I in that landmark's feature block (k_min stays the model's, so every
  /// cost stays >= 0). Throws InputError if a set lacks a landmark the features use or the
  /// forecast has the wrong number of states. O(S n^2 m), plus O(S n^3) for widened states.
  void setLandmarks(const Forecast& f);

  /// Mean of c_s over the moments: <coef_s, moments> + k_s * (sum of weights = 1). For a vertex's
  /// moments (weight 1 at x) it is c_s(x) itself. Exact algebra; rounding only.
  double evaluate(int s, const double* moments) const {
    const double* c = &coef_[std::size_t(s) * stride_];
    double acc = constant_[s];
    for (int i = 0; i < stride_; ++i) acc += c[i] * moments[i];
    return acc;
  }
  /// evaluate(s, moments) for every state s into out[0 .. states()): the same sums in the same
  /// order (the same bits), vectorised over the states (coefficients kept transposed too).
  void evaluateAll(const double* moments, double* out) const;
  int momentSize() const { return stride_; }
  int states() const { return static_cast<int>(constant_.size()); }

 private:
  /// Whether the forecast widens state s (a positive variance of a landmark the features use).
  bool widened(const Forecast& f, int s) const;

  const TaskModel* model_ = nullptr;
  Mat selection_;       ///< A (n x m)
  std::vector<Mat> g_;  ///< G_s = A^T P_s A, landmark independent
  int m_ = 0, stride_ = 0;
  std::vector<double> coef_;      ///< S x stride_: [0.5 G_ii, G_ij (i<j) ; -h_s]
  std::vector<double> coef_t_;    ///< the same, stride_ x S
  std::vector<double> constant_;  ///< k_s
};

// ---- Reference (direct) evaluators: explicit phi at every quadrature node, for tests and
// ---- the benchmark. They never use moments.

/// c_s(q) = model.stateCost(s, phi(q, p(q), a)).
double referenceStateCost(const TaskModel& model, const Environment& env, const Vec& q,
                          const Landmarks& a, int s);
/// w_s |b - a| sum_k w_k c_s(q(t_k)): the line-integral part of a spatial edge at step s.
double referenceLineIntegral(const TaskModel& model, const Environment& env, const Vec& qa,
                             const Vec& qb, const Landmarks& a, int s, const QuadratureRule& rule);
/// Full spatial edge cost (q_a, s) -> (q_b, s): line integral - log a_ss.
double referenceSpatialCost(const TaskModel& model, const Environment& env, const Vec& qa,
                            const Vec& qb, const Landmarks& a, int s, const QuadratureRule& rule);
/// Temporal edge cost (q, s) -> (q, s+1): c_{s+1}(q) - log a_{s,s+1}; requires s + 1 < S.
double referenceTemporalCost(const TaskModel& model, const Environment& env, const Vec& q,
                             const Landmarks& a, int s);

}  // namespace strm::core
