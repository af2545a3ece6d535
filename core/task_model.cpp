#include "core/task_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/json_io.hpp"
#include "core/tp_gmm.hpp"

namespace strm::core {

using json_io::Json;

TaskModel::TaskModel(FeatureSpec features, std::vector<Vec> means, std::vector<Mat> covariances,
                     std::vector<double> stay, std::vector<double> spatial_weight)
    : features_(std::move(features)),
      means_(std::move(means)),
      covs_(std::move(covariances)),
      stay_(std::move(stay)),
      spatial_weight_(std::move(spatial_weight)) {
  const std::size_t S = means_.size();
  if (S < 2) throw InputError("task model: needs at least two states");
  if (covs_.size() != S || stay_.size() != S || spatial_weight_.size() != S)
    throw InputError("task model: means, covariances, stay and spatial_weight differ in length");
  const int n = features_.dim();
  k_min_ = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < S; ++s) {
    const std::string at = "task model: state " + std::to_string(s);
    if (means_[s].size() != n || covs_[s].rows() != n || covs_[s].cols() != n)
      throw InputError(at + ": mean or covariance has the wrong dimension");
    if (!means_[s].allFinite() || !covs_[s].allFinite())
      throw InputError(at + ": non-finite parameter");
    if (!(stay_[s] > 0.0 && stay_[s] < 1.0)) throw InputError(at + ": stay must be in (0, 1)");
    if (!(spatial_weight_[s] > 0.0 && std::isfinite(spatial_weight_[s])))
      throw InputError(at + ": spatial_weight must be positive");
    if ((covs_[s] - covs_[s].transpose()).cwiseAbs().maxCoeff() >
        1e-9 * (1.0 + covs_[s].cwiseAbs().maxCoeff()))
      throw InputError(at + ": covariance is not symmetric");
    Eigen::LLT<Mat> llt(covs_[s]);
    if (llt.info() != Eigen::Success)
      throw InputError(at + ": covariance is not positive definite");
    Mat L = llt.matrixL();
    chol_l_.push_back(L);
    precision_.push_back(llt.solve(Mat::Identity(n, n)));
    log_det_.push_back(2.0 * L.diagonal().array().log().sum());
    k_min_ = std::min(k_min_, 0.5 * log_det_.back());
    stay_cost_.push_back(-std::log(stay_[s]));
    advance_cost_.push_back(-std::log1p(-stay_[s]));
  }
}

void TaskModel::setLandmarkClearance(std::vector<double> clearance) {
  for (double c : clearance)
    if (!(c >= 0.0) || !std::isfinite(c))
      throw InputError("task model: landmark_clearance entries must be finite and >= 0");
  clearance_ = std::move(clearance);
}

void TaskModel::setFramePeriod(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds))
    throw InputError("task model: frame_period must be a finite number >= 0");
  frame_period_ = seconds;
}

Vec TaskModel::meanAt(int s, const Landmarks& a) const {
  if (gain_.empty()) return means_[s];
  const int k = features_.point_dim;
  if (a.rows() != k || a.cols() < features_.landmarksRequired())
    throw InputError("features: annotation has the wrong landmark dimension or count");
  Vec stacked(k * static_cast<int>(features_.landmarks.size()));
  for (std::size_t i = 0; i < features_.landmarks.size(); ++i)
    stacked.segment(static_cast<Eigen::Index>(i) * k, k) = a.col(features_.landmarks[i]);
  return means_[s] + gain_[s] * stacked;
}

void TaskModel::setLandmarkGain(std::vector<Mat> gain) {
  const int n = featureDim();
  const int cols = features_.point_dim * static_cast<int>(features_.landmarks.size());
  if (!gain.empty() && static_cast<int>(gain.size()) != states())
    throw InputError("task model: landmark gain needs one matrix per state");
  for (const Mat& g : gain)
    if (g.rows() != n || g.cols() != cols || !g.allFinite())
      throw InputError("task model: landmark gain has the wrong shape or a non-finite entry");
  gain_ = std::move(gain);
}

void TaskModel::setLogDets(std::vector<double> log_det) {
  if (static_cast<int>(log_det.size()) != states())
    throw InputError("task model: needs one log-determinant per state");
  double k_min = std::numeric_limits<double>::infinity();
  for (double v : log_det) {
    if (!std::isfinite(v)) throw InputError("task model: log-determinant is not finite");
    k_min = std::min(k_min, 0.5 * v);
  }
  log_det_ = std::move(log_det);
  k_min_ = k_min;
}

double TaskModel::stateCost(int s, const Vec& phi, const Landmarks& a) const {
  if (gain_.empty()) return stateCost(s, phi);
  const Vec z = chol_l_[s].triangularView<Eigen::Lower>().solve(phi - meanAt(s, a));
  return 0.5 * z.squaredNorm() + 0.5 * log_det_[s] - k_min_;
}

const char* modelKindName(ModelKind kind) { return kind == ModelKind::kTpGmm ? "tp-gmm" : "hmm"; }

double TaskModel::mahalanobis2(int s, const Vec& phi) const {
  const Vec z = chol_l_[s].triangularView<Eigen::Lower>().solve(phi - means_[s]);
  return z.squaredNorm();
}

double TaskModel::logLikelihood(int s, const Vec& phi) const {
  return -0.5 *
         (mahalanobis2(s, phi) + log_det_[s] + featureDim() * std::log(2.0 * std::numbers::pi));
}

Eigen::RowVectorXd TaskModel::logLikelihoods(int s, const Mat& phis) const {
  // Forward substitution a row at a time over every column: for a feature dimension of a few and
  // a few hundred columns, the columns' arithmetic runs side by side in vector registers, where
  // one column's chain of divisions would wait on each, and Eigen's blocked matrix solve costs
  // more than the arithmetic. Plain loops over contiguous rows: they also stay fast under the
  // sanitizers, where an expression template's every step is checked.
  const Mat& l = chol_l_[s];
  const Vec& mean = means_[s];
  const int n = featureDim();
  const Eigen::Index cols = phis.cols();
  std::vector<double> z(static_cast<std::size_t>(n) * cols);
  Eigen::RowVectorXd m2 = Eigen::RowVectorXd::Zero(cols);
  double* __restrict sum = m2.data();
  for (int i = 0; i < n; ++i) {
    double* __restrict zi = z.data() + static_cast<std::size_t>(i) * cols;
    const double* __restrict phi = phis.data() + i;
    const double mi = mean[i];
    for (Eigen::Index t = 0; t < cols; ++t) zi[t] = phi[t * n] - mi;
    for (int j = 0; j < i; ++j) {
      const double lij = l(i, j);
      const double* __restrict zj = z.data() + static_cast<std::size_t>(j) * cols;
      for (Eigen::Index t = 0; t < cols; ++t) zi[t] -= lij * zj[t];
    }
    const double inverse = 1.0 / l(i, i);
    for (Eigen::Index t = 0; t < cols; ++t) {
      zi[t] *= inverse;
      sum[t] += zi[t] * zi[t];
    }
  }
  const double constant = log_det_[s] + n * std::log(2.0 * std::numbers::pi);
  return -0.5 * (m2.array() + constant);
}

std::string TaskModel::toJson() const {
  if (landmarkDependent())
    throw InputError("task model: a TP-GMM's step Gaussians are not an HMM file; save the TP-GMM");
  Json j = modelHeader(features_, "hmm");
  Json states = Json::array();
  for (int s = 0; s < this->states(); ++s)
    states.push_back({{"mean", json_io::toJson(means_[s])},
                      {"covariance", json_io::rowsToJson(covs_[s])},
                      {"stay", stay_[s]},
                      {"spatial_weight", spatial_weight_[s]}});
  j["states"] = std::move(states);
  if (!clearance_.empty()) j["landmark_clearance"] = clearance_;
  if (frame_period_ > 0.0) j["frame_period"] = frame_period_;
  return j.dump(1);
}

TaskModel TaskModel::fromJson(const std::string& text, const std::string& where) {
  using namespace json_io;
  const Json j = parse(text, where);
  FeatureSpec f = readModelHeader(j, "hmm", where);
  const int n = f.dim();
  const Json& states = field(j, "states", where);
  if (!states.is_array()) throw InputError(where + ": states must be an array");
  std::vector<Vec> means;
  std::vector<Mat> covs;
  std::vector<double> stay, weight;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const std::string at = where + ": states[" + std::to_string(s) + "]";
    means.push_back(vector(field(states[s], "mean", at), at + ".mean", n));
    covs.push_back(matrix(field(states[s], "covariance", at), at + ".covariance", n, n));
    stay.push_back(number(field(states[s], "stay", at), at + ".stay"));
    weight.push_back(number(field(states[s], "spatial_weight", at), at + ".spatial_weight"));
  }
  try {
    TaskModel m(f, std::move(means), std::move(covs), std::move(stay), std::move(weight));
    if (auto it = j.find("landmark_clearance"); it != j.end()) {
      const Vec c = vector(*it, where + ": landmark_clearance", -1);
      m.setLandmarkClearance(std::vector<double>(c.data(), c.data() + c.size()));
    }
    if (auto it = j.find("frame_period"); it != j.end())
      m.setFramePeriod(number(*it, where + ": frame_period"));
    return m;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    throw InputError(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
  }
}

void TaskModel::save(const std::string& path) const { json_io::writeFile(path, toJson()); }

TaskModel TaskModel::load(const std::string& path) {
  return fromJson(json_io::readFile(path), path);
}

std::vector<int> viterbiLeftToRight(const Mat& log_emission, const std::vector<double>& log_stay,
                                    const std::vector<double>& log_advance, double* score) {
  const int S = static_cast<int>(log_emission.rows());
  const int T = static_cast<int>(log_emission.cols());
  if (T < S) throw InputError("viterbi: fewer frames than states");
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  // delta(s, t): best log-probability of frames 0..t ending in state s. Only states
  // max(0, S-T+t) <= s <= min(t, S-1) can still reach S-1 at T-1.
  Mat delta = Mat::Constant(S, T, kNegInf);
  Eigen::MatrixXi came_by_advance = Eigen::MatrixXi::Zero(S, T);
  delta(0, 0) = log_emission(0, 0);
  for (int t = 1; t < T; ++t) {
    const int lo = std::max(0, S - T + t), hi = std::min(t, S - 1);
    for (int s = lo; s <= hi; ++s) {
      const double stay = delta(s, t - 1) + log_stay[s];
      const double adv = s > 0 ? delta(s - 1, t - 1) + log_advance[s - 1] : kNegInf;
      came_by_advance(s, t) = adv > stay ? 1 : 0;
      delta(s, t) = std::max(stay, adv) + log_emission(s, t);
    }
  }
  std::vector<int> path(T);
  int s = S - 1;
  for (int t = T - 1; t >= 0; --t) {
    path[t] = s;
    if (t > 0 && came_by_advance(s, t)) --s;
  }
  if (score) *score = delta(S - 1, T - 1);
  return path;
}

namespace {

struct Estimate {
  std::vector<Vec> means;
  std::vector<Mat> covs;
  std::vector<double> stay, durations;
};

Estimate estimate(const std::vector<Mat>& feats, const std::vector<std::vector<int>>& seg, int S,
                  const LearnSettings& settings) {
  const int n = static_cast<int>(feats[0].rows());
  Estimate e;
  e.means.assign(S, Vec::Zero(n));
  e.covs.assign(S, Mat::Zero(n, n));
  std::vector<double> count(S, 0.0);
  for (std::size_t i = 0; i < feats.size(); ++i)
    for (int t = 0; t < feats[i].cols(); ++t) {
      e.means[seg[i][t]] += feats[i].col(t);
      count[seg[i][t]] += 1.0;
    }
  for (int s = 0; s < S; ++s) e.means[s] /= count[s];
  for (std::size_t i = 0; i < feats.size(); ++i)
    for (int t = 0; t < feats[i].cols(); ++t) {
      const Vec r = feats[i].col(t) - e.means[seg[i][t]];
      e.covs[seg[i][t]].noalias() += r * r.transpose();
    }
  const double demos = static_cast<double>(feats.size());
  for (int s = 0; s < S; ++s) {
    e.covs[s] /= count[s];
    e.covs[s].diagonal().array() += settings.shrinkage;
    e.covs[s] = 0.5 * (e.covs[s] + e.covs[s].transpose());
    const double duration = count[s] / demos;
    e.durations.push_back(duration);
    e.stay.push_back(std::clamp(1.0 - 1.0 / duration, settings.min_stay, settings.max_stay));
  }
  return e;
}

}  // namespace

DemoSet firstDemonstrations(const DemoSet& demos, int count) {
  if (count < 0) throw InputError("learn: demonstrations must be >= 0 (0: all)");
  const int available = static_cast<int>(demos.demos.size());
  if (count > available)
    throw InputError("learn: demonstrations " + std::to_string(count) + " but the set holds " +
                     std::to_string(available));
  DemoSet first = demos;
  if (count > 0) first.demos.resize(static_cast<std::size_t>(count));
  return first;
}

double spatialWeightOf(const DemoSet& demos, int states) {
  double total_length = 0.0;
  for (const Demonstration& d : demos.demos) {
    const Mat& q = d.configurations;
    for (int t = 0; t + 1 < d.frames(); ++t) total_length += (q.col(t + 1) - q.col(t)).norm();
  }
  const double mean_length = total_length / static_cast<double>(demos.demos.size());
  return mean_length > 0.0 ? states / mean_length : 1.0;
}

std::vector<double> learnedClearance(const DemoSet& demos, double factor) {
  std::vector<double> clearance(demos.features.landmarksRequired(), 0.0);
  for (int l : demos.features.landmarks) {
    double closest = std::numeric_limits<double>::infinity();
    for (const Demonstration& d : demos.demos)
      for (int t = 0; t < d.frames(); ++t)
        closest = std::min(closest, (d.points.col(t) - d.landmarks.col(l)).norm());
    clearance[l] = factor * closest;
  }
  return clearance;
}

namespace {

TaskModel learnHmm(const DemoSet& demos, const LearnSettings& settings, LearnReport* report) {
  const int S = settings.states;
  std::vector<Mat> feats;
  std::vector<std::vector<int>> seg;
  for (std::size_t i = 0; i < demos.demos.size(); ++i) {
    feats.push_back(demos.featureMatrix(i));
    const int T = demos.demos[i].frames();
    std::vector<int> s(T);
    for (int t = 0; t < T; ++t) s[t] = static_cast<int>((static_cast<long>(t) * S) / T);
    seg.push_back(std::move(s));
  }
  const double w = spatialWeightOf(demos, S);
  LearnReport local;
  LearnReport& rep = report ? *report : local;
  rep = LearnReport{};
  Estimate est;
  for (int iter = 1; iter <= settings.max_iterations; ++iter) {
    est = estimate(feats, seg, S, settings);
    TaskModel model(demos.features, est.means, est.covs, est.stay, std::vector<double>(S, w));
    std::vector<double> log_stay(S), log_adv(S);
    for (int s = 0; s < S; ++s) {
      log_stay[s] = std::log(est.stay[s]);
      log_adv[s] = std::log1p(-est.stay[s]);
    }
    bool changed = false;
    double ll = 0.0;
    for (std::size_t i = 0; i < feats.size(); ++i) {
      Mat log_em(S, feats[i].cols());
      for (int s = 0; s < S; ++s) log_em.row(s) = model.logLikelihoods(s, feats[i]);
      double score = 0.0;
      std::vector<int> next = viterbiLeftToRight(log_em, log_stay, log_adv, &score);
      ll += score;
      if (next != seg[i]) changed = true;
      seg[i] = std::move(next);
    }
    rep.iterations = iter;
    rep.log_likelihood = ll;
    if (!changed) {
      rep.converged = true;
      break;
    }
  }
  est = estimate(feats, seg, S, settings);
  rep.segmentation = seg;
  rep.mean_durations = est.durations;
  TaskModel model(demos.features, est.means, est.covs, est.stay, std::vector<double>(S, w));
  if (settings.clearance_factor > 0.0)
    model.setLandmarkClearance(learnedClearance(demos, settings.clearance_factor));
  model.setFramePeriod(demos.dt);
  return model;
}

}  // namespace

void checkLearnSettings(const LearnSettings& settings) {
  if (settings.states < 2) throw InputError("learn: states must be at least 2");
  if (!(settings.shrinkage > 0.0) || !std::isfinite(settings.shrinkage))
    throw InputError("learn: shrinkage must be a positive number");
  if (settings.max_iterations < 1) throw InputError("learn: max_iterations must be at least 1");
  if (!(settings.clearance_factor >= 0.0 && settings.clearance_factor < 1.0))
    throw InputError("learn: clearance_factor must be in [0, 1)");
  if (!(settings.min_stay > 0.0 && settings.min_stay <= settings.max_stay &&
        settings.max_stay < 1.0))
    throw InputError("learn: need 0 < min_stay <= max_stay < 1");
  if (!(settings.em_tolerance >= 0.0) || !std::isfinite(settings.em_tolerance))
    throw InputError("learn: em_tolerance must be a finite number >= 0");
}

TaskModel learnTaskModel(const DemoSet& demos, const LearnSettings& settings, LearnReport* report) {
  checkLearnSettings(settings);
  if (settings.demonstrations != 0 &&
      settings.demonstrations != static_cast<int>(demos.demos.size())) {
    LearnSettings all = settings;
    all.demonstrations = 0;
    return learnTaskModel(firstDemonstrations(demos, settings.demonstrations), all, report);
  }
  demos.validate("demonstrations", settings.states);
  if (settings.model == ModelKind::kTpGmm)
    return learnTpGmm(demos, settings, report).stepGaussians();
  return learnHmm(demos, settings, report);
}

}  // namespace strm::core
