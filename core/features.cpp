#include "core/features.hpp"

#include <algorithm>

namespace strm::core {

int FeatureSpec::dim() const {
  return (use_config ? config_dim : 0) + point_dim * static_cast<int>(landmarks.size());
}

int FeatureSpec::landmarksRequired() const {
  int required = 0;
  for (int l : landmarks) required = std::max(required, l + 1);
  return required;
}

void FeatureSpec::validate(const std::string& where) const {
  if (config_dim <= 0) throw InputError(where + ": config_dim must be positive");
  if (point_dim <= 0) throw InputError(where + ": point_dim must be positive");
  for (int l : landmarks)
    if (l < 0) throw InputError(where + ": landmark index " + std::to_string(l) + " is negative");
  if (dim() == 0) throw InputError(where + ": the feature spec selects no feature block");
}

Vec FeatureSpec::phi(const Vec& q, const Vec& p, const Landmarks& a) const {
  if (q.size() != config_dim || p.size() != point_dim)
    throw InputError("features: configuration or task point has the wrong dimension");
  if (a.rows() != point_dim || a.cols() < landmarksRequired())
    throw InputError("features: annotation has the wrong landmark dimension or count");
  Vec out(dim());
  int row = 0;
  if (use_config) {
    out.head(config_dim) = q;
    row = config_dim;
  }
  for (int l : landmarks) {
    out.segment(row, point_dim) = p - a.col(l);
    row += point_dim;
  }
  return out;
}

Mat FeatureSpec::selection() const {
  Mat A = Mat::Zero(dim(), liftedDim());
  int row = 0;
  if (use_config) {
    A.topLeftCorner(config_dim, config_dim).setIdentity();
    row = config_dim;
  }
  for (std::size_t i = 0; i < landmarks.size(); ++i, row += point_dim)
    A.block(row, config_dim, point_dim, point_dim).setIdentity();
  return A;
}

Vec FeatureSpec::offset(const Landmarks& a) const {
  if (a.rows() != point_dim || a.cols() < landmarksRequired())
    throw InputError("features: annotation has the wrong landmark dimension or count");
  Vec b = Vec::Zero(dim());
  int row = use_config ? config_dim : 0;
  for (int l : landmarks) {
    b.segment(row, point_dim) = a.col(l);
    row += point_dim;
  }
  return b;
}

}  // namespace strm::core
