#pragma once
// What the Cartesian and tensor views share: product vertex (v, s) = v * S + s, starts at the
// query's (vertex, step), goals at step S-1.
#include <algorithm>
#include <cstddef>
#include <limits>

#include "core/detail/divider.hpp"
#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"

namespace strm::variants::detail {

class LayeredView {
 public:
  explicit LayeredView(const core::CostedRoadmap& graph)
      : g_(&graph),
        S_(static_cast<core::ProductVertex>(graph.states())),
        split_(static_cast<core::ProductVertex>(graph.states())) {}

  int states() const { return static_cast<int>(S_); }
  const core::CostedRoadmap& graph() const { return *g_; }
  std::size_t productSize() const { return g_->roadmap().vertexCount() * S_; }
  core::ProductVertex startVertex(const core::SearchQuery& q, core::CostCounter&) const {
    return q.start * S_ + static_cast<core::ProductVertex>(q.start_step);
  }

  template <class F>
  void forEachGoal(const core::SearchQuery& q, core::CostCounter&, F&& f) const {
    if (q.goal) {
      f(*q.goal * S_ + (S_ - 1));
      return;
    }
    const auto n = static_cast<core::VertexId>(g_->roadmap().vertexCount());
    for (core::VertexId v = 0; v < n; ++v) f(v * S_ + (S_ - 1));
  }
  /// PrefetchingView: stage 0 loads where the arcs of u's configuration are kept, 1 the arcs.
  void prefetchVertex(core::ProductVertex u, int stage) const {
    g_->roadmap().prefetchArcs(vertexOf(u), stage > 0);
  }
  bool isGoal(core::ProductVertex u, const core::SearchQuery& q, core::CostCounter&) const {
    return q.goal ? u == *q.goal * S_ + (S_ - 1) : split_.remainder(u) == S_ - 1;
  }

 protected:
  /// The least of min_s -log a_ss (a spatial arc at step s costs its line integral, >= 0, plus
  /// that) and of `step_bound(k)` over 1 <= k < S (a view's stepLowerBound: arcs into step k).
  template <class StepBound>
  double leastArcCost(StepBound&& step_bound) const {
    double least = std::numeric_limits<double>::infinity();
    for (int s = 0; s < states(); ++s) least = std::min(least, g_->stayCost(s));
    for (int k = 1; k < states(); ++k) least = std::min(least, step_bound(k));
    return std::max(0.0, least);
  }
  /// The configuration of product vertex u (u / S, by multiplication: core/detail/divider.hpp).
  core::VertexId vertexOf(core::ProductVertex u) const { return split_.quotient(u); }
  const core::CostedRoadmap* g_;
  core::ProductVertex S_;
  core::detail::Divider split_;
};

}  // namespace strm::variants::detail
