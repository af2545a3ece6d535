#pragma once
// A task-parameterized left-to-right HMM over the task's feature blocks (docs/models.md): one
// Gaussian per state and frame, learned by EM in every frame at once, fused at run time by a
// product of Gaussians at the sensed landmarks into the per-step Gaussians the planner's cost
// reads (core::TaskModel).
//
// Frames. The features are phi = [q ; p - a_l for each used landmark l] (core/features.hpp), and
// each block is the demonstration seen from one frame: the configuration block from the world's
// (the robot's own coordinates; a joint configuration has no landmark frame), block l from
// landmark l's, which is a point, so its frame is the world's translated to a_l. Frame j observes
// C_j y - o_j of y = [q (if the features use it) ; p (if they use a landmark)], with o_j = 0 for
// the world and a_l for landmark l.
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/features.hpp"
#include "core/json_io.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"

namespace strm::core {

/// A Gaussian N(mean, covariance).
struct Gaussian {
  Vec mean;
  Mat covariance;
};

/// The product of Gaussians over one space, renormalised: covariance (sum_j Sigma_j^-1)^-1 and
/// mean covariance x sum_j Sigma_j^-1 mu_j. Throws InputError on an empty list, mismatched
/// dimensions or a covariance that is not positive definite.
Gaussian productOfGaussians(const std::vector<Gaussian>& factors);

/// Throws InputError naming `where` unless the model file's "kind" is `expected` (a file without
/// "kind" is an "hmm", as every file was before kinds existed).
void checkModelKind(const json_io::Json& file, const std::string& expected,
                    const std::string& where);

/// What every model file begins with, for `kind`: format, version, kind, the feature spec.
json_io::Json modelHeader(const FeatureSpec& features, const std::string& kind);
/// Reads what every model file begins with (format, version, checkModelKind's kind, the feature
/// spec) and returns the features. Throws InputError naming `where` and the field.
FeatureSpec readModelHeader(const json_io::Json& file, const std::string& kind,
                            const std::string& where);

class TpGmm {
 public:
  TpGmm() = default;
  /// `means[s][j]` and `covariances[s][j]` of state s in frame j (frames in feature-block order:
  /// the world's if the features use the configuration, then each used landmark's), symmetric
  /// positive definite; 0 < stay < 1; spatial_weight > 0. Throws InputError.
  TpGmm(FeatureSpec features, std::vector<std::vector<Vec>> means,
        std::vector<std::vector<Mat>> covariances, std::vector<double> stay,
        std::vector<double> spatial_weight);

  int states() const { return static_cast<int>(means_.size()); }
  int frames() const { return static_cast<int>(frame_dims_.size()); }
  const FeatureSpec& features() const { return features_; }
  /// "world" or "landmark L".
  std::string frameName(int j) const;
  const Vec& mean(int s, int j) const { return means_[s][j]; }
  const Mat& covariance(int s, int j) const { return covs_[s][j]; }
  double stayProbability(int s) const { return stay_[s]; }

  /// The spread of state s in frame j: the covariance, between demonstrations, of the state's
  /// mean position in that frame (plus the covariance prior), a part of covariance(s, j).
  /// Empty when the model has none (the product then weighs frames by their covariances).
  const std::vector<std::vector<Mat>>& spreads() const { return spread_; }
  /// Sets the spreads (one per state and frame, symmetric positive definite, covariance(s, j) -
  /// spread[s][j] not negative) or clears them (empty). Throws InputError.
  void setSpread(std::vector<std::vector<Mat>> spread);
  /// True when the task point is the configuration itself (nav2d's point robot): the landmark
  /// frames then observe the same variable as the world frame, and y is q alone.
  bool pointIsConfig() const { return point_is_config_; }
  /// Throws InputError unless the features use the configuration and its dimension is the task
  /// point's.
  void setPointIsConfig(bool shared);

  void setLandmarkClearance(std::vector<double> clearance) { clearance_ = std::move(clearance); }
  void setFramePeriod(double seconds) { frame_period_ = seconds; }

  /// Dimension of y (see the top of this file).
  int globalDim() const;
  /// Step s's Gaussian over y for landmarks a. Without spreads: the product over frames of frame
  /// j's Gaussian moved to the landmark's pose, N(C_j y; mu_sj + o_j(a), Sigma_sj). With them
  /// (docs/models.md): mean the product of N(C_j y; mu_sj + o_j(a), spread_sj), covariance that
  /// product's plus the frames' mean within-step scatter Sigma_sj - spread_sj.
  Gaussian fuse(int s, const Landmarks& a) const;
  /// The per-step Gaussians in feature space (TaskModel): covariance blockdiag(Sigma_sj), mean
  /// affine in the landmarks (TaskModel::meanAt) so that the cost's quadratic is the fused
  /// Gaussian's, and normalisation log det of the fused covariance. Landmarks that move change
  /// only the means, which the planner re-reads when it is given new landmarks.
  TaskModel stepGaussians() const;
  /// Sum over frames of log N(block_j(phi); mu_sj, Sigma_sj) for every column of `phis`.
  Eigen::RowVectorXd logEmissions(int s, const Mat& phis) const;

  /// JSON (`"format": "strm-task-model"`, `"version": 1`, `"kind": "tp-gmm"`): features as the
  /// HMM's, "frames": [names], "states": [{"frames": [{"mean", "covariance"}], "stay",
  /// "spatial_weight"}], optionally a "spread" beside each frame's covariance, "point_is_config",
  /// "landmark_clearance" and "frame_period".
  std::string toJson() const;
  /// Reads a "tp-gmm" file; a file of another kind is refused with a one-line InputError.
  static TpGmm fromJson(const std::string& text, const std::string& where);
  void save(const std::string& path) const;
  static TpGmm load(const std::string& path);

 private:
  /// Step s's fused Gaussian with its mean affine in the stacked used landmarks:
  /// mean + gain [a_l]_l.
  struct Fused {
    Vec mean;
    Mat gain;
    Mat covariance;
  };
  Fused fusedAffine(int s) const;
  int frameOffset(int j) const;  ///< first row of frame j's block in phi
  int frameColumn(int j) const;  ///< first row of y that frame j observes
  FeatureSpec features_;
  std::vector<int> frame_dims_;
  std::vector<std::vector<Vec>> means_;
  std::vector<std::vector<Mat>> covs_, chol_, spread_;
  std::vector<std::vector<double>> log_det_;
  std::vector<double> stay_, spatial_weight_, clearance_;
  double frame_period_ = 0.0;
  bool point_is_config_ = false;
};

/// What EM did.
struct TpGmmReport {
  int iterations = 0;  ///< E-steps run after the initial estimate
  bool converged = false;
  /// The penalised log-likelihood of the alignment after each E-step: sum over demonstrations of
  /// the best alignment's log p(X_i, z_i) plus the covariance prior's log density (docs/models.md).
  /// Hard EM cannot decrease it.
  std::vector<double> objective;
  double log_likelihood = 0.0;  ///< sum_i log p(X_i, z_i) of the last E-step
};

/// Learns a TP-GMM (docs/models.md): initial per-state estimate from the uniform segmentation
/// (the HMM's), then EM in its hard form: the E-step aligns each demonstration with the
/// left-to-right chain that starts in state 0 and ends in state S-1 (Viterbi, emissions the
/// product over frames); the M-step takes per-frame means and covariances under an inverse-
/// Wishart prior of nu = (demonstrations) pseudo-frames at shrinkage x I, the spreads between
/// demonstrations, and the stays from the alignment's transitions clamped to [min_stay,
/// max_stay]. It stops when the alignment repeats or the objective gains no more than
/// em_tolerance x |objective|, or after max_iterations. The last state's stay, which the chain
/// that must end there does not identify, is 1 - 1 / (its frames per demonstration), as the
/// HMM's. Spatial weight, clearance and frame period as the HMM's; the task point is the
/// configuration (TpGmm::pointIsConfig) when every demonstration's points equal its
/// configurations. `report` also gets, per frame, the state and the frames per state.
TpGmm learnTpGmm(const DemoSet& demos, const LearnSettings& settings, LearnReport* report = nullptr,
                 TpGmmReport* em = nullptr);

/// Loads a model file of either kind and returns its per-step Gaussians; `kind`, if given, gets
/// the file's kind.
TaskModel loadStepGaussians(const std::string& path, ModelKind* kind = nullptr);

}  // namespace strm::core
