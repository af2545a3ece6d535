#pragma once
// "No temporal roadmap" (paper Fig. 6b; docs/design.md §4): the spatial roadmap alone, each
// configuration given the time step sigma(q) = argmin_s c_s(q) (our reading of the temporal
// alignment heuristic of the paper's ref. [1]). Product vertex of roadmap vertex v: (v,
// sigma(q_v)).
//
// Arc cost (our choice): an edge q_i <-> q_j costs the mean of its spatial costs at both endpoints'
// steps, 0.5 (spatial(e, sigma_i) + spatial(e, sigma_j)), with spatial(e, s) = w_s |dq| integral
// c_s - log a_ss as in the Cartesian view: symmetric, >= 0, and equal to the Cartesian spatial arc
// where both ends share a step. Steps may decrease along a path (so it can skip part of a
// self-crossing task). Start: (v, sigma(q_v)); goal: the given vertex whatever its step, or every
// vertex with sigma = S-1 (computing sigma for every vertex: N S vertex costs, once per epoch).
#include <string_view>

#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"

namespace strm::variants {

class SpatialOnlyView {
 public:
  static constexpr std::string_view kName = "spatial-only";
  static constexpr std::string_view kDoc =
      "spatial roadmap only, a step per vertex by alignment (Fig. 6b)";
  static constexpr bool kStepMonotone = false;

  explicit SpatialOnlyView(const core::CostedRoadmap& graph)
      : g_(&graph), S_(static_cast<core::ProductVertex>(graph.states())) {}

  int states() const { return static_cast<int>(S_); }
  const core::CostedRoadmap& graph() const { return *g_; }
  std::size_t productSize() const { return g_->roadmap().vertexCount() * S_; }
  /// The query's start_step is ignored: a vertex's step is its assignment.
  core::ProductVertex startVertex(const core::SearchQuery& q, core::CostCounter& c) const {
    return vertexOf(q.start, c);
  }

  template <class F>
  void forEachGoal(const core::SearchQuery& q, core::CostCounter& c, F&& f) const {
    if (q.goal) {
      f(vertexOf(*q.goal, c));
      return;
    }
    const auto n = static_cast<core::VertexId>(g_->roadmap().vertexCount());
    for (core::VertexId v = 0; v < n; ++v)
      if (g_->assignedStep(v, c) == states() - 1) f(v * S_ + (S_ - 1));
  }
  bool isGoal(core::ProductVertex u, const core::SearchQuery& q, core::CostCounter& c) const {
    return q.goal ? u == vertexOf(*q.goal, c) : u % S_ == S_ - 1;
  }
  /// Steps are not monotone: no step-based potential.
  double stepLowerBound(int) const { return 0.0; }

  template <class F>
  void forEachOut(core::ProductVertex u, core::CostCounter& c, F&& f) const {
    arcs(u, c, f);
  }
  template <class F>
  void forEachIn(core::ProductVertex u, core::CostCounter& c, F&& f) const {
    arcs(u, c, f);  // symmetric costs
  }

 private:
  core::ProductVertex vertexOf(core::VertexId v, core::CostCounter& c) const {
    return v * S_ + static_cast<core::ProductVertex>(g_->assignedStep(v, c));
  }
  template <class F>
  void arcs(core::ProductVertex u, core::CostCounter& c, F& f) const {
    const core::VertexId v = u / S_;
    const int s = static_cast<int>(u - v * S_);
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v)) {
      const int t = g_->assignedStep(a.to, c);
      f(a.to * S_ + static_cast<core::ProductVertex>(t), t,
        core::edgeArc(*g_, a.edge, [&, e = a.edge, t] {
          return 0.5 * (g_->spatialCostUnchecked(e, s, c) + g_->spatialCostUnchecked(e, t, c));
        }));
    }
  }

  const core::CostedRoadmap* g_;
  core::ProductVertex S_;
};
static_assert(core::ProductView<SpatialOnlyView>);

}  // namespace strm::variants
