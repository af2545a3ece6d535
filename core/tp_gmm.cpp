#include "core/tp_gmm.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace strm::core {

using json_io::Json;

namespace {

const double kLog2Pi = std::log(2.0 * std::numbers::pi);

Mat inverseSpd(const Mat& m, const std::string& what) {
  const Eigen::LLT<Mat> llt(m);
  if (llt.info() != Eigen::Success) throw InputError(what + " is not positive definite");
  return llt.solve(Mat::Identity(m.rows(), m.cols()));
}

}  // namespace

Gaussian productOfGaussians(const std::vector<Gaussian>& factors) {
  if (factors.empty()) throw InputError("product of Gaussians: no factor");
  const Eigen::Index n = factors[0].mean.size();
  Mat precision = Mat::Zero(n, n);
  Vec eta = Vec::Zero(n);
  for (const Gaussian& g : factors) {
    if (g.mean.size() != n || g.covariance.rows() != n || g.covariance.cols() != n)
      throw InputError("product of Gaussians: factors differ in dimension");
    const Mat p = inverseSpd(g.covariance, "product of Gaussians: a covariance");
    precision += p;
    eta += p * g.mean;
  }
  Gaussian out;
  out.covariance = inverseSpd(precision, "product of Gaussians: the summed precision");
  out.mean = out.covariance * eta;
  return out;
}

void checkModelKind(const Json& file, const std::string& expected, const std::string& where) {
  std::string kind = "hmm";
  if (auto it = file.find("kind"); it != file.end()) {
    if (!it->is_string()) throw InputError(where + ": field 'kind' must be \"hmm\" or \"tp-gmm\"");
    kind = it->get<std::string>();
  }
  if (kind != "hmm" && kind != "tp-gmm")
    throw InputError(where + ": unknown model kind '" + kind + "' (known: hmm, tp-gmm)");
  if (kind != expected)
    throw InputError(where + ": a \"" + kind + "\" model where a \"" + expected +
                     "\" model is read");
}

Json modelHeader(const FeatureSpec& features, const std::string& kind) {
  Json j;
  j["format"] = "strm-task-model";
  j["version"] = 1;
  j["kind"] = kind;
  j["config_dim"] = features.config_dim;
  j["point_dim"] = features.point_dim;
  j["features"] = {{"config", features.use_config}, {"landmarks", features.landmarks}};
  return j;
}

FeatureSpec readModelHeader(const Json& j, const std::string& kind, const std::string& where) {
  using namespace json_io;
  const Json& fmt = field(j, "format", where);
  if (!fmt.is_string() || fmt.get<std::string>() != "strm-task-model")
    throw InputError(where + ": field 'format' must be \"strm-task-model\"");
  if (integer(field(j, "version", where), where + ": version", 0, 1000000) != 1)
    throw InputError(where + ": unsupported version (this build reads version 1)");
  checkModelKind(j, kind, where);
  FeatureSpec f;
  f.config_dim = static_cast<int>(integer(field(j, "config_dim", where), where + ": config_dim", 1,
                                          FeatureSpec::kMaxDimension));
  f.point_dim = static_cast<int>(
      integer(field(j, "point_dim", where), where + ": point_dim", 1, FeatureSpec::kMaxDimension));
  const Json& feats = field(j, "features", where);
  const Json& use_config = field(feats, "config", where + ": features");
  if (!use_config.is_boolean()) throw InputError(where + ": features.config must be true or false");
  f.use_config = use_config.get<bool>();
  const Json& lms = field(feats, "landmarks", where + ": features");
  if (!lms.is_array()) throw InputError(where + ": features.landmarks must be an array");
  for (std::size_t i = 0; i < lms.size(); ++i)
    f.landmarks.push_back(
        static_cast<int>(integer(lms[i], where + ": features.landmarks[" + std::to_string(i) + "]",
                                 0, FeatureSpec::kMaxDimension)));
  f.validate(where + ": features");
  return f;
}

TpGmm::TpGmm(FeatureSpec features, std::vector<std::vector<Vec>> means,
             std::vector<std::vector<Mat>> covariances, std::vector<double> stay,
             std::vector<double> spatial_weight)
    : features_(std::move(features)),
      means_(std::move(means)),
      covs_(std::move(covariances)),
      stay_(std::move(stay)),
      spatial_weight_(std::move(spatial_weight)) {
  features_.validate("tp-gmm: features");
  if (features_.use_config) frame_dims_.push_back(features_.config_dim);
  for (std::size_t i = 0; i < features_.landmarks.size(); ++i)
    frame_dims_.push_back(features_.point_dim);
  const std::size_t S = means_.size();
  if (S < 2) throw InputError("tp-gmm: needs at least two states");
  if (covs_.size() != S || stay_.size() != S || spatial_weight_.size() != S)
    throw InputError("tp-gmm: means, covariances, stay and spatial_weight differ in length");
  chol_.resize(S);
  log_det_.resize(S);
  for (std::size_t s = 0; s < S; ++s) {
    const std::string at = "tp-gmm: state " + std::to_string(s);
    if (means_[s].size() != frame_dims_.size() || covs_[s].size() != frame_dims_.size())
      throw InputError(at + ": needs one mean and covariance per frame (" +
                       std::to_string(frame_dims_.size()) + ")");
    if (!(stay_[s] > 0.0 && stay_[s] < 1.0)) throw InputError(at + ": stay must be in (0, 1)");
    if (!(spatial_weight_[s] > 0.0 && std::isfinite(spatial_weight_[s])))
      throw InputError(at + ": spatial_weight must be positive");
    for (int j = 0; j < frames(); ++j) {
      const Vec& mu = means_[s][j];
      const Mat& c = covs_[s][j];
      const int dim = frame_dims_[j];
      const std::string fr = at + ", frame " + frameName(j);
      if (mu.size() != dim || c.rows() != dim || c.cols() != dim)
        throw InputError(fr + ": mean or covariance has the wrong dimension");
      if (!mu.allFinite() || !c.allFinite()) throw InputError(fr + ": non-finite parameter");
      if ((c - c.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + c.cwiseAbs().maxCoeff()))
        throw InputError(fr + ": covariance is not symmetric");
      const Eigen::LLT<Mat> llt(c);
      if (llt.info() != Eigen::Success)
        throw InputError(fr + ": covariance is not positive definite");
      chol_[s].push_back(llt.matrixL());
      log_det_[s].push_back(2.0 * chol_[s].back().diagonal().array().log().sum());
    }
  }
}

std::string TpGmm::frameName(int j) const {
  if (features_.use_config) {
    if (j == 0) return "world";
    --j;
  }
  return "landmark " + std::to_string(features_.landmarks[std::size_t(j)]);
}

int TpGmm::frameOffset(int j) const {
  int row = 0;
  for (int i = 0; i < j; ++i) row += frame_dims_[i];
  return row;
}

int TpGmm::globalDim() const {
  if (point_is_config_) return features_.config_dim;
  return (features_.use_config ? features_.config_dim : 0) +
         (features_.landmarks.empty() ? 0 : features_.point_dim);
}

int TpGmm::frameColumn(int j) const {
  if (point_is_config_ || (features_.use_config && j == 0)) return 0;
  return features_.use_config ? features_.config_dim : 0;
}

void TpGmm::setPointIsConfig(bool shared) {
  if (shared && !(features_.use_config && features_.config_dim == features_.point_dim))
    throw InputError(
        "tp-gmm: point_is_config needs configuration features of the task point's dimension");
  point_is_config_ = shared;
}

void TpGmm::setSpread(std::vector<std::vector<Mat>> spread) {
  if (!spread.empty() && static_cast<int>(spread.size()) != states())
    throw InputError("tp-gmm: spread needs one entry per state");
  for (int s = 0; s < static_cast<int>(spread.size()); ++s) {
    const std::string at = "tp-gmm: state " + std::to_string(s);
    if (static_cast<int>(spread[s].size()) != frames())
      throw InputError(at + ": needs one spread per frame");
    for (int j = 0; j < frames(); ++j) {
      const Mat& b = spread[s][j];
      const std::string fr = at + ", frame " + frameName(j) + ": spread";
      if (b.rows() != frame_dims_[j] || b.cols() != frame_dims_[j] || !b.allFinite())
        throw InputError(fr + " has the wrong dimension or a non-finite entry");
      if ((b - b.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + b.cwiseAbs().maxCoeff()))
        throw InputError(fr + " is not symmetric");
      if (Eigen::LLT<Mat>(b).info() != Eigen::Success)
        throw InputError(fr + " is not positive definite");
      // The within-step part covs - spread must not be negative: the spread is a part of the
      // state's scatter in that frame.
      const Eigen::SelfAdjointEigenSolver<Mat> eig(covs_[s][j] - b, Eigen::EigenvaluesOnly);
      if (eig.eigenvalues().minCoeff() < -1e-9 * (1.0 + covs_[s][j].cwiseAbs().maxCoeff()))
        throw InputError(fr + " exceeds the frame's covariance");
    }
  }
  spread_ = std::move(spread);
}

TpGmm::Fused TpGmm::fusedAffine(int s) const {
  const int m = globalDim(), k = features_.point_dim;
  const int L = static_cast<int>(features_.landmarks.size());
  const int first_landmark = features_.use_config ? 1 : 0;
  Mat precision = Mat::Zero(m, m), within = Mat::Zero(m, m);
  Vec eta = Vec::Zero(m);
  Mat eta_gain = Mat::Zero(m, k * L);  // d eta / d [a_l]
  std::vector<int> group_frames(static_cast<std::size_t>(m), 0);
  for (int j = 0; j < frames(); ++j) {
    const int col = frameColumn(j), dim = frame_dims_[j];
    // Which Gaussian weighs frame j in the product: its spread when learned (how much the
    // step's position in that frame differs between demonstrations), else its covariance.
    const Mat& weigh = spread_.empty() ? covs_[s][j] : spread_[s][j];
    const Mat p = inverseSpd(weigh, "tp-gmm: a covariance");
    precision.block(col, col, dim, dim) += p;
    eta.segment(col, dim) += p * means_[s][j];
    if (j >= first_landmark) eta_gain.block(col, (j - first_landmark) * k, dim, k) += p;
    if (!spread_.empty()) within.block(col, col, dim, dim) += covs_[s][j] - spread_[s][j];
    ++group_frames[static_cast<std::size_t>(col)];
  }
  const Eigen::LLT<Mat> llt(precision);
  if (llt.info() != Eigen::Success) throw InputError("tp-gmm: a fused precision is singular");
  Fused out;
  out.mean = llt.solve(eta);
  out.gain = llt.solve(eta_gain);
  out.covariance = llt.solve(Mat::Identity(m, m));
  if (!spread_.empty()) {
    // Every frame of a block sees the same motion within the step (the frames differ by the
    // demonstration's fixed landmarks): their mean within-step scatter is added once.
    for (int col = 0; col < m; ++col)
      if (const int count = group_frames[static_cast<std::size_t>(col)]; count > 0) {
        const int dim = col == 0 && features_.use_config ? features_.config_dim : k;
        out.covariance.block(col, col, dim, dim) += within.block(col, col, dim, dim) / count;
      }
    out.covariance = 0.5 * (out.covariance + out.covariance.transpose());
  }
  return out;
}

Gaussian TpGmm::fuse(int s, const Landmarks& a) const {
  if (a.rows() != features_.point_dim || a.cols() < features_.landmarksRequired())
    throw InputError("features: annotation has the wrong landmark dimension or count");
  const int k = features_.point_dim;
  Vec stacked(k * static_cast<int>(features_.landmarks.size()));
  for (std::size_t i = 0; i < features_.landmarks.size(); ++i)
    stacked.segment(static_cast<Eigen::Index>(i) * k, k) = a.col(features_.landmarks[i]);
  const Fused f = fusedAffine(s);
  return Gaussian{f.mean + f.gain * stacked, f.covariance};
}

TaskModel TpGmm::stepGaussians() const {
  const int S = states(), n = features_.dim(), m = globalDim(), k = features_.point_dim;
  const int q_dim = features_.use_config ? features_.config_dim : 0;
  const int L = static_cast<int>(features_.landmarks.size());
  // A_y (n x m): phi = A_y y - b(a); B (n x kL): b(a) = B [a_l]_l.
  Mat A = Mat::Zero(n, m), B = Mat::Zero(n, k * L);
  if (features_.use_config) A.topLeftCorner(q_dim, q_dim).setIdentity();
  const int point_col = point_is_config_ ? 0 : q_dim;
  for (int i = 0; i < L; ++i) {
    A.block(q_dim + i * k, point_col, k, k).setIdentity();
    B.block(q_dim + i * k, i * k, k, k).setIdentity();
  }
  std::vector<int> group_frames(static_cast<std::size_t>(m), 0);
  for (int j = 0; j < frames(); ++j) ++group_frames[static_cast<std::size_t>(frameColumn(j))];
  std::vector<Vec> means;
  std::vector<Mat> covs, gains;
  std::vector<double> log_dets;
  for (int s = 0; s < S; ++s) {
    const Fused f = fusedAffine(s);
    // Block j's covariance: with a product of the frames' covariances, the frame's own (the sum
    // of the blocks' quadratics is then the product's). With spreads, the fused covariance of
    // the frame's part of y, times the frames that share it, so that the blocks' quadratics sum
    // to the fused Gaussian's.
    Mat cov = Mat::Zero(n, n);
    for (int j = 0; j < frames(); ++j) {
      const int row = frameOffset(j), dim = frame_dims_[j], col = frameColumn(j);
      cov.block(row, row, dim, dim) = spread_.empty()
                                          ? covs_[s][j]
                                          : Mat(group_frames[static_cast<std::size_t>(col)] *
                                                f.covariance.block(col, col, dim, dim));
    }
    means.push_back(A * f.mean);
    gains.push_back(A * f.gain - B);
    covs.push_back(cov);
    const Eigen::LLT<Mat> llt(f.covariance);
    if (llt.info() != Eigen::Success) throw InputError("tp-gmm: a fused covariance is singular");
    const Mat l = llt.matrixL();
    log_dets.push_back(2.0 * l.diagonal().array().log().sum());
  }
  TaskModel model(features_, std::move(means), std::move(covs), stay_, spatial_weight_);
  model.setLandmarkGain(std::move(gains));
  model.setLogDets(std::move(log_dets));
  if (!clearance_.empty()) model.setLandmarkClearance(clearance_);
  model.setFramePeriod(frame_period_);
  return model;
}

Eigen::RowVectorXd TpGmm::logEmissions(int s, const Mat& phis) const {
  Eigen::RowVectorXd out = Eigen::RowVectorXd::Zero(phis.cols());
  for (int j = 0; j < frames(); ++j) {
    const int row = frameOffset(j), dim = frame_dims_[j];
    const Mat centred = phis.middleRows(row, dim).colwise() - means_[s][j];
    const Mat z = chol_[s][j].triangularView<Eigen::Lower>().solve(centred);
    out.array() -= 0.5 * (z.colwise().squaredNorm().array() + log_det_[s][j] + dim * kLog2Pi);
  }
  return out;
}

std::string TpGmm::toJson() const {
  Json j = modelHeader(features_, "tp-gmm");
  Json names = Json::array();
  for (int f = 0; f < frames(); ++f) names.push_back(frameName(f));
  j["frames"] = std::move(names);
  Json states = Json::array();
  for (int s = 0; s < this->states(); ++s) {
    Json fr = Json::array();
    for (int f = 0; f < frames(); ++f) {
      Json frame = {{"mean", json_io::toJson(means_[s][f])},
                    {"covariance", json_io::rowsToJson(covs_[s][f])}};
      if (!spread_.empty()) frame["spread"] = json_io::rowsToJson(spread_[s][f]);
      fr.push_back(std::move(frame));
    }
    states.push_back(
        {{"frames", std::move(fr)}, {"stay", stay_[s]}, {"spatial_weight", spatial_weight_[s]}});
  }
  j["states"] = std::move(states);
  if (point_is_config_) j["point_is_config"] = true;
  if (!clearance_.empty()) j["landmark_clearance"] = clearance_;
  if (frame_period_ > 0.0) j["frame_period"] = frame_period_;
  return j.dump(1);
}

TpGmm TpGmm::fromJson(const std::string& text, const std::string& where) {
  using namespace json_io;
  const Json j = parse(text, where);
  FeatureSpec f = readModelHeader(j, "tp-gmm", where);
  std::vector<int> dims;
  if (f.use_config) dims.push_back(f.config_dim);
  for (std::size_t i = 0; i < f.landmarks.size(); ++i) dims.push_back(f.point_dim);
  const Json& states = field(j, "states", where);
  if (!states.is_array()) throw InputError(where + ": states must be an array");
  std::vector<std::vector<Vec>> means(states.size());
  std::vector<std::vector<Mat>> covs(states.size()), spread;
  std::vector<double> stay, weight;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const std::string at = where + ": states[" + std::to_string(s) + "]";
    const Json& fr = field(states[s], "frames", at);
    if (!fr.is_array() || fr.size() != dims.size())
      throw InputError(at + ".frames must be an array of " + std::to_string(dims.size()) +
                       " frames");
    for (std::size_t k = 0; k < dims.size(); ++k) {
      const std::string fa = at + ".frames[" + std::to_string(k) + "]";
      means[s].push_back(vector(field(fr[k], "mean", fa), fa + ".mean", dims[k]));
      covs[s].push_back(
          matrix(field(fr[k], "covariance", fa), fa + ".covariance", dims[k], dims[k]));
      // Spreads come with every frame of every state or with none.
      const bool has_spread = fr[k].is_object() && fr[k].contains("spread");
      if (s == 0 && k == 0 && has_spread) spread.resize(states.size());
      if (has_spread != !spread.empty())
        throw InputError(fa + ": every frame of every state has a spread, or none does");
      if (has_spread)
        spread[s].push_back(matrix(fr[k].at("spread"), fa + ".spread", dims[k], dims[k]));
    }
    stay.push_back(number(field(states[s], "stay", at), at + ".stay"));
    weight.push_back(number(field(states[s], "spatial_weight", at), at + ".spatial_weight"));
  }
  try {
    TpGmm m(f, std::move(means), std::move(covs), std::move(stay), std::move(weight));
    m.setSpread(std::move(spread));
    if (auto it = j.find("point_is_config"); it != j.end()) {
      if (!it->is_boolean()) throw InputError("point_is_config must be true or false");
      m.setPointIsConfig(it->get<bool>());
    }
    if (auto it = j.find("landmark_clearance"); it != j.end()) {
      const Vec c = vector(*it, where + ": landmark_clearance", -1);
      for (Eigen::Index i = 0; i < c.size(); ++i)
        if (!(c[i] >= 0.0) || !std::isfinite(c[i]))
          throw InputError("landmark_clearance entries must be finite and >= 0");
      m.setLandmarkClearance(std::vector<double>(c.data(), c.data() + c.size()));
    }
    if (auto it = j.find("frame_period"); it != j.end()) {
      const double dt = number(*it, where + ": frame_period");
      if (!(dt >= 0.0) || !std::isfinite(dt))
        throw InputError("frame_period must be a finite number >= 0");
      m.setFramePeriod(dt);
    }
    return m;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    throw InputError(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
  }
}

void TpGmm::save(const std::string& path) const { json_io::writeFile(path, toJson()); }

TpGmm TpGmm::load(const std::string& path) { return fromJson(json_io::readFile(path), path); }

TaskModel loadStepGaussians(const std::string& path, ModelKind* kind) {
  const std::string text = json_io::readFile(path);
  const Json j = json_io::parse(text, path);
  const auto it = j.is_object() ? j.find("kind") : j.end();
  const bool tp = it != j.end() && it->is_string() && it->get<std::string>() == "tp-gmm";
  TaskModel model =
      tp ? TpGmm::fromJson(text, path).stepGaussians() : TaskModel::fromJson(text, path);
  if (kind) *kind = tp ? ModelKind::kTpGmm : ModelKind::kHmm;
  return model;
}

namespace {

/// Per-state, per-frame sufficient statistics of one EM round.
struct Moments {
  std::vector<double> count;                    // N_s
  std::vector<std::vector<Vec>> first;          // sum_t gamma x_j
  std::vector<std::vector<Mat>> second;         // sum_t gamma x_j x_j^T
  std::vector<double> stays, advances;          // expected s -> s and s -> s+1 transitions
  std::vector<std::vector<double>> demo_count;  // [demo][s]: sum_t gamma
  std::vector<std::vector<std::vector<Vec>>> demo_first;  // [demo][s][j]: sum_t gamma x_j
};

Moments zeroMoments(int S, const std::vector<int>& dims, std::size_t demos) {
  Moments m;
  m.demo_count.assign(demos, std::vector<double>(S, 0.0));
  m.demo_first.resize(demos);
  for (auto& d : m.demo_first) {
    d.resize(S);
    for (auto& f : d)
      for (int dim : dims) f.push_back(Vec::Zero(dim));
  }
  m.count.assign(S, 0.0);
  m.first.resize(S);
  m.second.resize(S);
  for (int s = 0; s < S; ++s)
    for (int d : dims) {
      m.first[s].push_back(Vec::Zero(d));
      m.second[s].push_back(Mat::Zero(d, d));
    }
  m.stays.assign(S, 0.0);
  m.advances.assign(S, 0.0);
  return m;
}

void addFrame(Moments& m, std::size_t demo, int s, double weight, const Vec& phi,
              const std::vector<int>& dims) {
  m.count[s] += weight;
  m.demo_count[demo][s] += weight;
  int row = 0;
  for (std::size_t j = 0; j < dims.size(); ++j) {
    const auto x = phi.segment(row, dims[j]);
    m.first[s][j] += weight * x;
    m.demo_first[demo][s][j] += weight * x;
    m.second[s][j].noalias() += weight * x * x.transpose();
    row += dims[j];
  }
}

struct Estimated {
  std::vector<std::vector<Vec>> means;
  std::vector<std::vector<Mat>> covs, spread;
  std::vector<double> stay, durations;
};

/// The M-step: maximises the expected complete-data log-likelihood plus the covariance prior
/// -0.5 nu log det Sigma - 0.5 tr(Psi Sigma^-1), Psi = nu lambda I, whose maximiser is
/// (scatter + Psi) / (N_s + nu): a state that few frames visit is shrunk towards lambda I, as
/// the HMM's, rather than widened (a fixed Psi alone widens it, which drives frames away from
/// it and its neighbours until they keep one frame a demonstration). Also the spreads: the
/// between-demonstration part of that scatter, sum_i N_is (mu_isj - mu_sj)(...)^T with mu_isj
/// demonstration i's responsibility-weighted mean, plus Psi, over the same N_s + nu.
Estimated maximise(const Moments& m, const std::vector<int>& dims, double lambda, double nu,
                   double demos, const LearnSettings& settings) {
  const int S = static_cast<int>(m.count.size());
  Estimated e;
  e.means.resize(S);
  e.covs.resize(S);
  e.spread.resize(S);
  for (int s = 0; s < S; ++s) {
    const double n = std::max(m.count[s], 1e-300);
    for (std::size_t j = 0; j < dims.size(); ++j) {
      const Vec mu = m.first[s][j] / n;
      Mat c = (m.second[s][j] - n * mu * mu.transpose()) / (n + nu);
      c.diagonal().array() += nu * lambda / (n + nu);
      Mat b = Mat::Zero(dims[j], dims[j]);
      for (std::size_t i = 0; i < m.demo_count.size(); ++i) {
        const double n_i = m.demo_count[i][s];
        if (!(n_i > 0.0)) continue;
        const Vec d = m.demo_first[i][s][j] / n_i - mu;
        b.noalias() += (n_i / (n + nu)) * d * d.transpose();
      }
      b.diagonal().array() += nu * lambda / (n + nu);
      e.means[s].push_back(mu);
      e.covs[s].push_back(0.5 * (c + c.transpose()));
      e.spread[s].push_back(0.5 * (b + b.transpose()));
    }
    const double duration = m.count[s] / demos;
    e.durations.push_back(duration);
    const double moves = m.stays[s] + m.advances[s];
    const double stay = s + 1 < S && moves > 0.0 ? m.stays[s] / moves : 1.0 - 1.0 / duration;
    e.stay.push_back(std::clamp(stay, settings.min_stay, settings.max_stay));
  }
  return e;
}

}  // namespace

TpGmm learnTpGmm(const DemoSet& demos, const LearnSettings& settings, LearnReport* report,
                 TpGmmReport* em) {
  checkLearnSettings(settings);
  demos.validate("demonstrations", settings.states);
  const int S = settings.states;
  const FeatureSpec& f = demos.features;
  std::vector<int> dims;
  if (f.use_config) dims.push_back(f.config_dim);
  for (std::size_t i = 0; i < f.landmarks.size(); ++i) dims.push_back(f.point_dim);
  std::vector<Mat> feats;
  double total_frames = 0.0;
  for (std::size_t i = 0; i < demos.demos.size(); ++i) {
    feats.push_back(demos.featureMatrix(i));
    total_frames += static_cast<double>(feats.back().cols());
  }
  const double n_demos = static_cast<double>(feats.size());
  // One pseudo-frame a demonstration at lambda = shrinkage: the prior weighs as much as one
  // frame of every demonstration in each state.
  const double lambda = settings.shrinkage, nu = n_demos;
  const double w = spatialWeightOf(demos, S);

  // Initial estimate: the HMM's uniform segmentation, hard responsibilities.
  Moments mom = zeroMoments(S, dims, feats.size());
  for (std::size_t i = 0; i < feats.size(); ++i) {
    const Mat& x = feats[i];
    const int T = static_cast<int>(x.cols());
    for (int t = 0; t < T; ++t) {
      const int s = static_cast<int>((static_cast<long>(t) * S) / T);
      addFrame(mom, i, s, 1.0, x.col(t), dims);
      if (t + 1 < T) {
        const int next = static_cast<int>((static_cast<long>(t + 1) * S) / T);
        (next == s ? mom.stays : mom.advances)[s] += 1.0;
      }
    }
  }
  Estimated est = maximise(mom, dims, lambda, nu, n_demos, settings);

  TpGmmReport local_em;
  TpGmmReport& rep = em ? *em : local_em;
  rep = TpGmmReport{};
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<int>> best_states(feats.size());
  double previous = kNegInf;
  for (int iter = 1; iter <= settings.max_iterations; ++iter) {
    // E-step in its hard form: each demonstration's most probable left-to-right alignment under
    // the product of the frames' emissions (the last state absorbs: no transition term).
    const TpGmm model(f, est.means, est.covs, est.stay, std::vector<double>(S, w));
    std::vector<double> log_stay(S), log_adv(S);
    for (int s = 0; s < S; ++s) {
      log_stay[s] = s + 1 < S ? std::log(est.stay[s]) : 0.0;
      log_adv[s] = std::log1p(-est.stay[s]);
    }
    mom = zeroMoments(S, dims, feats.size());
    double ll = 0.0;
    bool changed = false;
    for (std::size_t i = 0; i < feats.size(); ++i) {
      const Mat& x = feats[i];
      const int T = static_cast<int>(x.cols());
      Mat e(S, T);
      for (int s = 0; s < S; ++s) e.row(s) = model.logEmissions(s, x);
      double score = 0.0;
      std::vector<int> path = viterbiLeftToRight(e, log_stay, log_adv, &score);
      ll += score;
      for (int t = 0; t < T; ++t) {
        addFrame(mom, i, path[t], 1.0, x.col(t), dims);
        if (t + 1 < T) (path[t + 1] == path[t] ? mom.stays : mom.advances)[path[t]] += 1.0;
      }
      if (path != best_states[i]) changed = true;
      best_states[i] = std::move(path);
    }
    double penalty = 0.0;
    for (int s = 0; s < S; ++s)
      for (std::size_t j = 0; j < dims.size(); ++j) {
        const Mat& c = est.covs[s][j];
        const Eigen::LLT<Mat> llt(c);
        const double log_det = 2.0 * Mat(llt.matrixL()).diagonal().array().log().sum();
        penalty += 0.5 * nu * (lambda * inverseSpd(c, "tp-gmm: a covariance").trace() + log_det);
      }
    const double objective = ll - penalty;
    if (!std::isfinite(objective))
      throw InputError("learn: tp-gmm EM lost the likelihood (a demonstration has no path)");
    rep.objective.push_back(objective);
    rep.log_likelihood = ll;
    rep.iterations = iter;
    // The alignment repeating itself is a fixed point; a gain below the relative tolerance is
    // as good as one.
    const bool done =
        !changed || objective - previous <= settings.em_tolerance * std::abs(objective);
    previous = objective;
    if (done) {
      rep.converged = true;
      break;
    }
    est = maximise(mom, dims, lambda, nu, n_demos, settings);
  }
  if (report) {
    *report = LearnReport{};
    report->iterations = rep.iterations;
    report->converged = rep.converged;
    report->log_likelihood = rep.log_likelihood;
    report->segmentation = best_states;
    report->mean_durations = est.durations;
  }
  TpGmm model(f, est.means, est.covs, est.stay, std::vector<double>(S, w));
  model.setSpread(est.spread);
  bool point_is_config = f.use_config && f.config_dim == f.point_dim;
  for (const Demonstration& d : demos.demos)
    point_is_config = point_is_config && d.points == d.configurations;
  model.setPointIsConfig(point_is_config);
  if (settings.clearance_factor > 0.0)
    model.setLandmarkClearance(learnedClearance(demos, settings.clearance_factor));
  model.setFramePeriod(demos.dt);
  return model;
}

}  // namespace strm::core
