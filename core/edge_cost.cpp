#include "core/edge_cost.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace strm::core {

QuadratureRule QuadratureRule::gaussLegendre(int n) {
  if (n < 1 || n > 32) throw std::invalid_argument("gaussLegendre: need 1 <= n <= 32");
  QuadratureRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    // Root i of P_n on [-1, 1] by Newton from the Chebyshev-like initial guess.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // Map [-1, 1] -> [0, 1]: node (1 + x) / 2, weight halved; Gauss weights 2 / ((1-x^2) P_n'^2).
    rule.nodes[n - 1 - i] = 0.5 * (1.0 + x);
    rule.weights[n - 1 - i] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

void accumulateMoments(const Vec& x, double weight, double* out) {
  const int m = static_cast<int>(x.size());
  int k = 0;
  for (int i = 0; i < m; ++i)
    for (int j = i; j < m; ++j) out[k++] += weight * x[i] * x[j];
  for (int i = 0; i < m; ++i) out[k++] += weight * x[i];
}

Vec liftedPoint(const Environment& env, const Vec& q) {
  Vec x(env.dim() + env.pointDim());
  x.head(env.dim()) = q;
  x.tail(env.pointDim()) = env.taskPoint(q);
  return x;
}

void segmentMoments(const Environment& env, const Vec& a, const Vec& b, const QuadratureRule& rule,
                    double* out) {
  const int d = env.dim(), size = packedMomentSize(d + env.pointDim());
  for (int i = 0; i < size; ++i) out[i] = 0.0;
  // One configuration and one lifted point for all nodes.
  Vec q(d), x(d + env.pointDim());
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    q.noalias() = a + rule.nodes[k] * (b - a);
    x.head(d) = q;
    env.taskPointTo(q, x.data() + d);
    accumulateMoments(x, rule.weights[k], out);
  }
}

StateQuadratics::StateQuadratics(const TaskModel& model) : model_(&model) {
  const FeatureSpec& f = model.features();
  selection_ = f.selection();
  m_ = f.liftedDim();
  stride_ = packedMomentSize(m_);
  const int S = model.states();
  g_.resize(S);
  for (int s = 0; s < S; ++s) g_[s] = selection_.transpose() * model.precision(s) * selection_;
  coef_.assign(std::size_t(S) * stride_, 0.0);
  coef_t_.assign(std::size_t(S) * stride_, 0.0);
  constant_.assign(S, 0.0);
}

void StateQuadratics::setLandmarks(const Forecast& f) {
  if (model_ == nullptr) throw std::logic_error("StateQuadratics: no task model");
  const FeatureSpec& spec = model_->features();
  const Vec b_now = spec.offset(f.now);  // throws InputError on a bad annotation
  const int S = model_->states();
  if (!f.steps.empty() && static_cast<int>(f.steps.size()) != S)
    throw InputError("forecast: " + std::to_string(f.steps.size()) + " steps for a model of " +
                     std::to_string(S) + " states");
  if (f.variance.size() > 0 && f.variance.rows() != S)
    throw InputError("forecast: the variance has a row per state");
  Mat precision, g;
  for (int s = 0; s < S; ++s) {
    // b(a) + mu_s(a): a TP-GMM's fused mean moves with the step's landmarks (TaskModel::meanAt).
    const Landmarks& a = f.steps.empty() ? f.now : f.steps[std::size_t(s)];
    const Vec r = (f.steps.empty() ? b_now : spec.offset(a)) + model_->meanAt(s, a);
    // A prediction of variance v per coordinate widens the landmark's feature block (docs/design.md
    // §17): the step's cost is -log of the emission density marginalised over the prediction.
    const Mat* p = &model_->precision(s);
    const Mat* gs = &g_[s];
    double log_det = model_->logDet(s);
    if (widened(f, s)) {
      Mat cov = model_->covariance(s);
      int row = spec.use_config ? spec.config_dim : 0;
      for (int l : spec.landmarks) {
        const double v = f.varianceAt(s, l);
        for (int i = 0; i < spec.point_dim; ++i) cov(row + i, row + i) += v;
        row += spec.point_dim;
      }
      const Eigen::LLT<Mat> llt(cov);
      precision = llt.solve(Mat::Identity(cov.rows(), cov.cols()));
      g = selection_.transpose() * precision * selection_;
      log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
      p = &precision;
      gs = &g;
    }
    const Vec pr = *p * r;
    const Vec h = selection_.transpose() * pr;
    double* c = &coef_[std::size_t(s) * stride_];
    int k = 0;
    for (int i = 0; i < m_; ++i)
      for (int j = i; j < m_; ++j) c[k++] = (i == j ? 0.5 : 1.0) * (*gs)(i, j);
    for (int i = 0; i < m_; ++i) c[k++] = -h[i];
    constant_[s] = 0.5 * r.dot(pr) + 0.5 * log_det - model_->kMin();
    for (int i = 0; i < stride_; ++i) coef_t_[std::size_t(i) * S + s] = c[i];
  }
}

bool StateQuadratics::widened(const Forecast& f, int s) const {
  if (f.variance.size() == 0) return false;
  for (int l : model_->features().landmarks)
    if (l < f.variance.cols() && f.variance(s, l) > 0.0) return true;
  return false;
}

namespace {
/// out[s0 .. s0 + W) of evaluateSteps, the W sums kept in registers across the moments: the
/// sums of W steps are independent chains, so W hides the latency of each addition.
template <int W>
[[gnu::always_inline]] inline void evaluateChunk(const double* coef_t, const double* constant,
                                                 int states, int stride, const double* moments,
                                                 double* out, int s0) {
  double acc[W];
  for (int k = 0; k < W; ++k) acc[k] = constant[s0 + k];
  for (int i = 0; i < stride; ++i) {
    const double m = moments[i];
    const double* c = coef_t + std::size_t(i) * states + s0;
    for (int k = 0; k < W; ++k) acc[k] += c[k] * m;
  }
  for (int k = 0; k < W; ++k) out[s0 + k] = acc[k];
}

// An AVX2 clone beside the baseline one on x86-64, chosen at load time by an ifunc resolver; not
// under the sanitizers, whose instrumented resolver would run before their runtime starts (TSan:
// every test binary crashed at load).
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)  // GCC
#define STRM_SANITIZED_BUILD 1
#elif defined(__has_feature)  // Clang (the fuzz preset) names them otherwise
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define STRM_SANITIZED_BUILD 1
#endif
#endif
#if defined(__x86_64__) && !defined(STRM_SANITIZED_BUILD)
#define STRM_STEP_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define STRM_STEP_CLONES
#endif

// Products and sums in evaluate()'s order for every step (no fused multiply-add: neither clone
// enables FMA), so every clone gives the bits of the scalar evaluate().
STRM_STEP_CLONES void evaluateSteps(const double* coef_t, const double* constant, int states,
                                    int stride, const double* moments, double* out) {
  // The widest chunks first: a chunk's W sums are its independent chains (24 steps, Baxter's
  // model: one chunk of six 4-wide chains, much faster in BM_EvaluateAll than chunks of
  // 16 + 4 + 4).
  int s = 0;
  for (; s + 32 <= states; s += 32)
    evaluateChunk<32>(coef_t, constant, states, stride, moments, out, s);
  if (s + 24 <= states)
    evaluateChunk<24>(coef_t, constant, states, stride, moments, out, s), s += 24;
  if (s + 16 <= states)
    evaluateChunk<16>(coef_t, constant, states, stride, moments, out, s), s += 16;
  if (s + 8 <= states) evaluateChunk<8>(coef_t, constant, states, stride, moments, out, s), s += 8;
  if (s + 4 <= states) evaluateChunk<4>(coef_t, constant, states, stride, moments, out, s), s += 4;
  for (; s < states; ++s) evaluateChunk<1>(coef_t, constant, states, stride, moments, out, s);
}
}  // namespace

void StateQuadratics::evaluateAll(const double* moments, double* out) const {
  evaluateSteps(coef_t_.data(), constant_.data(), states(), stride_, moments, out);
}

double referenceStateCost(const TaskModel& model, const Environment& env, const Vec& q,
                          const Landmarks& a, int s) {
  return model.stateCost(s, model.features().phi(q, env.taskPoint(q), a), a);
}

double referenceLineIntegral(const TaskModel& model, const Environment& env, const Vec& qa,
                             const Vec& qb, const Landmarks& a, int s, const QuadratureRule& rule) {
  double integral = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k)
    integral +=
        rule.weights[k] * referenceStateCost(model, env, qa + rule.nodes[k] * (qb - qa), a, s);
  return model.spatialWeight(s) * (qb - qa).norm() * integral;
}

double referenceSpatialCost(const TaskModel& model, const Environment& env, const Vec& qa,
                            const Vec& qb, const Landmarks& a, int s, const QuadratureRule& rule) {
  return referenceLineIntegral(model, env, qa, qb, a, s, rule) + model.stayCost(s);
}

double referenceTemporalCost(const TaskModel& model, const Environment& env, const Vec& q,
                             const Landmarks& a, int s) {
  return referenceStateCost(model, env, q, a, s + 1) + model.advanceCost(s);
}

}  // namespace strm::core
