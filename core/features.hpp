#pragma once
// Motion features phi(q, a) = [ q ; p(q) - a_l for each used landmark l ] (paper §III-B,
// docs/design.md §3).
#include <vector>

#include "core/types.hpp"

namespace strm::core {

/// Which feature blocks a task uses. Features are affine in x = [q ; p(q)] (size d + k):
/// phi = A x - b(a), with A a 0/1 selection matrix and b the stacked used landmarks. The planner
/// relies on this to re-evaluate costs for new landmarks without touching configurations again.
struct FeatureSpec {
  /// Largest configuration or task-point dimension, and landmark index, a file may declare.
  static constexpr int kMaxDimension = 1000;
  int config_dim = 0;          ///< d, configuration dimension
  int point_dim = 0;           ///< k, task point dimension
  bool use_config = true;      ///< include the configuration block q
  std::vector<int> landmarks;  ///< indices of the landmarks whose relative point is a block

  /// Feature dimension n = (use_config ? d : 0) + k * |landmarks|.
  int dim() const;
  /// Dimension of x = [q ; p]: d + k.
  int liftedDim() const { return config_dim + point_dim; }
  /// The number of landmarks an annotation must hold (1 + max index used, 0 if none).
  int landmarksRequired() const;

  /// phi(q, a) from q and p = p(q). Throws InputError on dimension mismatch.
  Vec phi(const Vec& q, const Vec& p, const Landmarks& a) const;
  /// The selection matrix A (n x (d+k)).
  Mat selection() const;
  /// The offset b(a) (size n): zeros for the configuration block, a_l for each landmark block.
  Vec offset(const Landmarks& a) const;

  /// Throws InputError naming `where` if dimensions are inconsistent.
  void validate(const std::string& where) const;
};

}  // namespace strm::core
