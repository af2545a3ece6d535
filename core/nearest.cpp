#include "core/nearest.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

namespace strm::core {

KdTree::KdTree(int dim, int bucket_size) : dim_(dim), bucket_size_(bucket_size) {
  if (dim < 1) throw std::invalid_argument("KdTree: dim must be >= 1");
  if (bucket_size < 2) throw std::invalid_argument("KdTree: bucket_size must be >= 2");
  nodes_.emplace_back();
}

void KdTree::insert(const Vec& p, std::uint32_t id) {
  if (p.size() != dim_) throw std::invalid_argument("KdTree::insert: wrong point dimension");
  const auto index = static_cast<std::uint32_t>(ids_.size());
  coords_.insert(coords_.end(), p.data(), p.data() + dim_);
  ids_.push_back(id);
  int n = 0;
  while (nodes_[n].axis >= 0)
    n = p[nodes_[n].axis] < nodes_[n].split ? nodes_[n].left : nodes_[n].right;
  nodes_[n].items.push_back(index);
  if (static_cast<int>(nodes_[n].items.size()) > bucket_size_) splitLeaf(n);
}

void KdTree::splitLeaf(int n) {
  std::vector<std::uint32_t> items = nodes_[n].items;
  // Widest coordinate among the leaf's points.
  int axis = 0;
  double widest = -1.0;
  for (int k = 0; k < dim_; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::uint32_t i : items) {
      lo = std::min(lo, point(i)[k]);
      hi = std::max(hi, point(i)[k]);
    }
    if (hi - lo > widest) {
      widest = hi - lo;
      axis = k;
    }
  }
  if (widest <= 0.0) return;  // all points coincide: keep one (larger) leaf
  std::vector<double> values;
  values.reserve(items.size());
  for (std::uint32_t i : items) values.push_back(point(i)[axis]);
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  double split = values[values.size() / 2];
  // Points equal to the maximum would all go right and leave the left empty only if split were the
  // minimum; a median strictly above the minimum guarantees both sides are non-empty.
  const double lo = *std::min_element(values.begin(), values.end());
  if (split <= lo) {
    double next = std::numeric_limits<double>::infinity();
    for (double v : values)
      if (v > lo) next = std::min(next, v);
    split = next;
  }
  Node left, right;
  for (std::uint32_t i : items) (point(i)[axis] < split ? left : right).items.push_back(i);
  const int li = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(left));
  nodes_.push_back(std::move(right));
  Node& node = nodes_[n];
  node.axis = axis;
  node.split = split;
  node.left = li;
  node.right = li + 1;
  node.items.clear();
  node.items.shrink_to_fit();
}

void KdTree::radius(const Vec& q, double r, std::vector<std::uint32_t>& out) const {
  if (q.size() != dim_) throw std::invalid_argument("KdTree::radius: wrong point dimension");
  const double r2 = r * r;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  std::vector<int> overflow;  // only for pathological depths
  while (top > 0 || !overflow.empty()) {
    int n;
    if (!overflow.empty()) {
      n = overflow.back();
      overflow.pop_back();
    } else {
      n = stack[--top];
    }
    const Node& node = nodes_[n];
    if (node.axis < 0) {
      for (std::uint32_t i : node.items) {
        const double* p = point(i);
        double d2 = 0.0;
        for (int k = 0; k < dim_ && d2 <= r2; ++k) d2 += (p[k] - q[k]) * (p[k] - q[k]);
        if (d2 <= r2) out.push_back(ids_[i]);
      }
      continue;
    }
    const double diff = q[node.axis] - node.split;
    const int near = diff < 0.0 ? node.left : node.right;
    const int far = diff < 0.0 ? node.right : node.left;
    for (int child : {far, near}) {
      if (child == far && diff * diff > r2) continue;
      if (top < 128)
        stack[top++] = child;
      else
        overflow.push_back(child);
    }
  }
}

std::optional<std::uint32_t> KdTree::nearest(const Vec& q) const {
  if (q.size() != dim_) throw std::invalid_argument("KdTree::nearest: wrong point dimension");
  if (ids_.empty()) return std::nullopt;
  double best2 = std::numeric_limits<double>::infinity();
  std::uint32_t best = 0;
  // Depth-first, near child first, pruning on the split-plane distance.
  std::vector<std::pair<int, double>> stack{{0, 0.0}};
  while (!stack.empty()) {
    auto [n, plane2] = stack.back();
    stack.pop_back();
    if (plane2 > best2) continue;
    const Node& node = nodes_[n];
    if (node.axis < 0) {
      for (std::uint32_t i : node.items) {
        const double* p = point(i);
        double d2 = 0.0;
        for (int k = 0; k < dim_; ++k) d2 += (p[k] - q[k]) * (p[k] - q[k]);
        if (d2 < best2) {
          best2 = d2;
          best = i;
        }
      }
      continue;
    }
    const double diff = q[node.axis] - node.split;
    const int near = diff < 0.0 ? node.left : node.right;
    const int far = diff < 0.0 ? node.right : node.left;
    stack.emplace_back(far, std::max(plane2, diff * diff));
    stack.emplace_back(near, plane2);
  }
  return ids_[best];
}

void KdTree::nearestK(const Vec& q, int k, std::vector<std::uint32_t>& out) const {
  if (q.size() != dim_) throw std::invalid_argument("KdTree::nearestK: wrong point dimension");
  if (k <= 0 || ids_.empty()) return;
  // Max-heap of the best k so far, keyed by (distance^2, internal index): ties go to the earlier.
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry> best;
  const auto worst2 = [&] {
    return static_cast<int>(best.size()) < k ? std::numeric_limits<double>::infinity()
                                             : best.top().first;
  };
  std::vector<std::pair<int, double>> stack{{0, 0.0}};
  while (!stack.empty()) {
    auto [n, plane2] = stack.back();
    stack.pop_back();
    if (plane2 > worst2()) continue;
    const Node& node = nodes_[n];
    if (node.axis < 0) {
      for (std::uint32_t i : node.items) {
        const double* p = point(i);
        double d2 = 0.0;
        for (int c = 0; c < dim_; ++c) d2 += (p[c] - q[c]) * (p[c] - q[c]);
        const Entry e{d2, i};
        if (static_cast<int>(best.size()) < k) {
          best.push(e);
        } else if (e < best.top()) {
          best.pop();
          best.push(e);
        }
      }
      continue;
    }
    const double diff = q[node.axis] - node.split;
    const int near = diff < 0.0 ? node.left : node.right;
    const int far = diff < 0.0 ? node.right : node.left;
    stack.emplace_back(far, std::max(plane2, diff * diff));
    stack.emplace_back(near, plane2);
  }
  for (; !best.empty(); best.pop()) out.push_back(ids_[best.top().second]);
}

}  // namespace strm::core
