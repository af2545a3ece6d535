#pragma once
// Nearest-neighbour search for the spatial roadmap (paper §IV-A, docs/design.md §4): an incremental
// bucket k-d tree over Euclidean configuration space. No OMPL in core/.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types.hpp"

namespace strm::core {

/// An incremental k-d tree with bucket leaves. Points are inserted one at a time (a leaf that
/// overflows splits at the median of its widest coordinate), never removed. Queries are exact.
///
/// Insertion of points in random order keeps the expected depth logarithmic; a leaf whose points
/// all coincide simply grows. Not thread-safe for concurrent insert; const queries are.
class KdTree {
 public:
  /// `dim` >= 1; `bucket_size` >= 2 points per leaf before it splits.
  explicit KdTree(int dim, int bucket_size = 12);

  int dim() const { return dim_; }
  std::size_t size() const { return ids_.size(); }

  /// Inserts a copy of `point` (size dim) under the caller's `id` (ids need not be dense).
  void insert(const Vec& point, std::uint32_t id);

  /// Appends to `out` the ids of every point with |p - q| <= r (Euclidean), in no fixed order.
  void radius(const Vec& q, double r, std::vector<std::uint32_t>& out) const;

  /// Id of a point closest to q (ties broken arbitrarily), or nothing if the tree is empty.
  std::optional<std::uint32_t> nearest(const Vec& q) const;

  /// Appends to `out` the ids of the min(k, size()) points closest to q (Euclidean; among equal
  /// distances the earlier inserted first), in no fixed order. k >= 0.
  void nearestK(const Vec& q, int k, std::vector<std::uint32_t>& out) const;

 private:
  struct Node {
    int axis = -1;       ///< split coordinate; -1 for a leaf
    double split = 0.0;  ///< points with coordinate < split go left
    int left = -1, right = -1;
    std::vector<std::uint32_t> items;  ///< internal point indices (leaves only)
  };
  const double* point(std::uint32_t index) const { return &coords_[std::size_t(index) * dim_]; }
  void splitLeaf(int node);

  int dim_;
  int bucket_size_;
  std::vector<double> coords_;      ///< internal index -> coordinates (dim_ each)
  std::vector<std::uint32_t> ids_;  ///< internal index -> caller's id
  std::vector<Node> nodes_;         ///< nodes_[0] is the root
};

}  // namespace strm::core
