#pragma once
// The learned task model: a left-to-right HMM of Gaussians over motion features (paper §III-B,
// docs/design.md §3), and its cost c_s.
#include <Eigen/Cholesky>
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/features.hpp"
#include "core/types.hpp"

namespace strm::core {

/// A left-to-right HMM with S states ("time steps"). State s emits features from N(mu_s, Sigma_s)
/// and moves only s -> s (probability a_ss) or s -> s+1 (1 - a_ss).
///
/// Cost of a product state (q, s) (docs/design.md §3):
///   c_s(phi) = 0.5 (phi - mu_s)^T Sigma_s^-1 (phi - mu_s) + 0.5 log det Sigma_s - k_min,
/// with k_min = min_s 0.5 log det Sigma_s, so every cost is >= 0; a path from step 0 to S-1
/// crosses exactly S-1 temporal edges, so the shift changes no optimum.
class TaskModel {
 public:
  TaskModel() = default;
  /// Builds a model from its parameters; covariances must be symmetric positive definite,
  /// 0 < stay < 1. `spatial_weight` is w_s of the spatial edge cost (> 0). Throws InputError.
  TaskModel(FeatureSpec features, std::vector<Vec> means, std::vector<Mat> covariances,
            std::vector<double> stay, std::vector<double> spatial_weight);

  int states() const { return static_cast<int>(means_.size()); }
  int featureDim() const { return features_.dim(); }
  const FeatureSpec& features() const { return features_; }

  /// mu_s at landmarks all zero; meanAt gives it for any landmarks.
  const Vec& mean(int s) const { return means_[s]; }
  /// mu_s(a) = mu_s + G_s [a_l for each used landmark l] (stacked): the step's mean for sensed
  /// landmarks a. An HMM's means do not depend on a (no G_s: this returns mean(s) itself); a
  /// TP-GMM's fused means do (core/tp_gmm.hpp), and the planner's cost reads them from here
  /// whenever the landmarks change (StateQuadratics::setLandmarks).
  Vec meanAt(int s, const Landmarks& a) const;
  /// True when some G_s is set (the means move with the landmarks).
  bool landmarkDependent() const { return !gain_.empty(); }
  /// Sets G_s (n x k|landmarks| each, one per state, finite). Throws InputError otherwise.
  void setLandmarkGain(std::vector<Mat> gain);
  /// Replaces 0.5 log det of every step's normalisation by 0.5 `log_det[s]` (and k_min with it):
  /// a TP-GMM's step density is the fused Gaussian, whose determinant is not the one of the
  /// block covariance the cost's quadratic is written with (core/tp_gmm.hpp).
  void setLogDets(std::vector<double> log_det);
  const Mat& covariance(int s) const { return covs_[s]; }
  /// Lower Cholesky factor L_s of Sigma_s (Sigma_s = L_s L_s^T), computed once.
  const Mat& choleskyL(int s) const { return chol_l_[s]; }
  /// Sigma_s^-1, computed once.
  const Mat& precision(int s) const { return precision_[s]; }
  double logDet(int s) const { return log_det_[s]; }
  /// k_min = min over states of 0.5 log det Sigma_s.
  double kMin() const { return k_min_; }
  /// a_ss, the probability of staying in state s.
  double stayProbability(int s) const { return stay_[s]; }
  /// -log a_ss: the constant part of every spatial edge at step s.
  double stayCost(int s) const { return stay_cost_[s]; }
  /// -log a_{s,s+1}: the constant part of the temporal edge s -> s+1.
  double advanceCost(int s) const { return advance_cost_[s]; }
  /// w_s: weight of the line integral in the spatial edge cost at step s (1 / length).
  double spatialWeight(int s) const { return spatial_weight_[s]; }
  /// Expected number of frames spent in state s: 1 / (1 - a_ss).
  double expectedDuration(int s) const { return 1.0 / (1.0 - stay_[s]); }

  /// Learned keep-out radius around landmark l (task-point distance; 0 = none): the
  /// demonstrations never brought p(q) closer than this to the landmark (see
  /// LearnSettings::clearance_factor). Planning treats motions that come closer as invalid.
  double landmarkClearance(int l) const {
    return l >= 0 && l < static_cast<int>(clearance_.size()) ? clearance_[l] : 0.0;
  }
  bool hasLandmarkClearance() const { return !clearance_.empty(); }
  /// Sets the keep-out radii (one per landmark index, >= 0). Throws InputError otherwise.
  void setLandmarkClearance(std::vector<double> clearance);

  /// Seconds per demonstration frame (the DemoSet's dt; 0 if unknown): expectedDuration(s) x this
  /// is the time the demonstrator spent in state s, which predictions of a step's landmarks use.
  double framePeriod() const { return frame_period_; }
  /// Sets it (>= 0, finite). Throws InputError otherwise.
  void setFramePeriod(double seconds);

  /// Squared Mahalanobis distance (phi - mu_s)^T Sigma_s^-1 (phi - mu_s).
  double mahalanobis2(int s, const Vec& phi) const;
  /// c_s(phi) >= 0 as above.
  double stateCost(int s, const Vec& phi) const {
    return 0.5 * mahalanobis2(s, phi) + 0.5 * log_det_[s] - k_min_;
  }
  /// c_s(phi) for landmarks a: with meanAt(s, a) in place of mean(s).
  double stateCost(int s, const Vec& phi, const Landmarks& a) const;
  /// log N(phi; mu_s, Sigma_s), the emission log-likelihood used by Viterbi.
  double logLikelihood(int s, const Vec& phi) const;
  /// logLikelihood(s, .) of every column of phis (featureDim() x T), without an allocation a
  /// column: the values agree with the one-column form to rounding (the order of the triangular
  /// solve's sums may differ), so learning's segmentation uses it and planning's costs do not.
  Eigen::RowVectorXd logLikelihoods(int s, const Mat& phis) const;

  /// JSON (`"format": "strm-task-model"`, `"version": 1`, `"kind": "hmm"`): features as in the
  /// demonstrations file, "states": [{"mean", "covariance" (rows), "stay", "spatial_weight"}], and
  /// optionally "landmark_clearance": [m per landmark index] and "frame_period" (s).
  std::string toJson() const;
  /// Reads an HMM file; a file of another kind (e.g. "tp-gmm") is refused with a one-line
  /// InputError naming it (a file without "kind" is an HMM: files written before kinds existed).
  static TaskModel fromJson(const std::string& text, const std::string& where);
  void save(const std::string& path) const;
  static TaskModel load(const std::string& path);

 private:
  FeatureSpec features_;
  std::vector<Vec> means_;
  std::vector<Mat> covs_, chol_l_, precision_;
  std::vector<double> log_det_, stay_, stay_cost_, advance_cost_, spatial_weight_;
  double k_min_ = 0.0;
  std::vector<double> clearance_;
  double frame_period_ = 0.0;
  std::vector<Mat> gain_;
};

/// Which model learning builds (docs/models.md).
enum class ModelKind {
  kHmm,    ///< "hmm": the paper's left-to-right HMM, segmental k-means
  kTpGmm,  ///< "tp-gmm": a task-parameterized left-to-right HMM, EM over every frame at once
};
/// "hmm" | "tp-gmm".
const char* modelKindName(ModelKind kind);

/// Settings of segmental k-means learning (docs/design.md §3).
struct LearnSettings {
  int states = 20;           ///< S, number of HMM states (time steps); >= 2
  double shrinkage = 1e-4;   ///< lambda added to each covariance diagonal, feature units^2; > 0
  int max_iterations = 100;  ///< cap on segment/re-estimate rounds
  double min_stay = 0.01;    ///< a_ss is clamped to [min_stay, max_stay]
  double max_stay = 0.999;
  /// Learned landmark keep-out (our addition, not the paper's): for every landmark the features
  /// use, clearance = factor x the smallest task-point distance to it in any demonstration frame.
  /// 0 disables it. It turns "the demonstrator never touched the beacon" into a hard constraint
  /// that the soft Gaussian cost alone cannot guarantee when a landmark jumps next to the robot.
  double clearance_factor = 0.0;
  ModelKind model = ModelKind::kHmm;  ///< which model learnTaskModel builds
  /// Learn from the first N demonstrations of the set (0: all of them); a set with fewer is an
  /// InputError. The families' demonstrators make exactly this many (experiments/families.hpp).
  int demonstrations = 0;
  /// tp-gmm: EM also stops when the penalised log-likelihood gains no more than this share of
  /// its magnitude in a round.
  double em_tolerance = 1e-6;
};

/// What learning did.
struct LearnReport {
  int iterations = 0;                          ///< rounds run
  bool converged = false;                      ///< segmentation stopped changing before the cap
  double log_likelihood = 0.0;                 ///< Viterbi log-likelihood of the last segmentation
  std::vector<std::vector<int>> segmentation;  ///< state of every frame of every demonstration
  std::vector<double> mean_durations;          ///< frames per state, averaged over demonstrations
};

/// Learns settings.model from the (first settings.demonstrations) demonstrations: an HMM as below,
/// or a TP-GMM (core/tp_gmm.hpp) whose step Gaussians are returned.
///
/// HMM: learns a left-to-right HMM by segmental k-means: uniform initial segmentation, then repeat
/// {per-state mean and shrunk full covariance; transition probabilities from mean durations;
/// Viterbi re-segmentation} until the segmentation stops changing. The spatial weight is
/// w = S / (mean configuration-space path length of a demonstration), equal for every state:
/// one state's worth of typical motion then costs about one unit of c_s.
/// Throws InputError if the set is invalid or a demonstration has fewer than S frames.
TaskModel learnTaskModel(const DemoSet& demos, const LearnSettings& settings,
                         LearnReport* report = nullptr);

/// Throws InputError naming the setting if `settings` are out of range.
void checkLearnSettings(const LearnSettings& settings);

/// The first `count` demonstrations of the set (all if count is 0). Throws InputError if the set
/// holds fewer or count < 0.
DemoSet firstDemonstrations(const DemoSet& demos, int count);

/// The spatial weight w = S / (mean configuration-space path length of a demonstration), 1 for
/// demonstrations that do not move.
double spatialWeightOf(const DemoSet& demos, int states);
/// Keep-out radii (LearnSettings::clearance_factor) per landmark index, from the demonstrations.
std::vector<double> learnedClearance(const DemoSet& demos, double factor);

/// Most likely left-to-right state sequence s_0 = 0, ..., s_{T-1} = S-1 with s_{t+1} in
/// {s_t, s_t + 1}. `log_emission` is S x T; log_stay[s] = log a_ss, log_advance[s] = log a_{s,s+1}.
/// Returns the states per frame and, in `score`, the maximised log-probability
/// sum_t log_emission(s_t, t) + sum_t log transition(s_t -> s_{t+1}). Requires T >= S.
std::vector<int> viterbiLeftToRight(const Mat& log_emission, const std::vector<double>& log_stay,
                                    const std::vector<double>& log_advance,
                                    double* score = nullptr);

}  // namespace strm::core
