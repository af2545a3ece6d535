#pragma once
// The paper's spatiotemporal roadmap (§IV-A, Fig. 4): the Cartesian product of the spatial roadmap
// and the temporal chain 0 -> 1 -> ... -> S-1, walked implicitly.
//   spatial arcs  (q_i, s) -> (q_j, s) for every spatial edge and every s, cost
//                 w_s |q_j - q_i| integral c_s - log a_ss (both directions, same cost);
//   temporal arcs (q, s) -> (q, s+1), cost c_{s+1}(q) - log a_{s,s+1}.
#include <algorithm>
#include <string_view>

#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"
#include "variants/view/detail/layered_view.hpp"

namespace strm::variants {

class CartesianView : public detail::LayeredView {
 public:
  static constexpr std::string_view kName = "cartesian";
  static constexpr std::string_view kDoc =
      "Cartesian product of roadmap and time steps (the paper's)";
  static constexpr bool kStepMonotone = true;

  explicit CartesianView(const core::CostedRoadmap& graph) : LayeredView(graph) {}
  /// Every arc into step k from k-1 is a temporal arc: c_k >= 0.5 log det Sigma_k - k_min.
  double stepLowerBound(int k) const {
    const core::TaskModel& m = g_->model();
    return std::max(0.0, 0.5 * m.logDet(k) - m.kMin()) + m.advanceCost(k - 1);
  }
  /// Spatial arcs cost at least -log a_ss, temporal ones stepLowerBound (ProductView).
  double arcCostLowerBound() const {
    return leastArcCost([this](int k) { return stepLowerBound(k); });
  }

  template <class F>
  void forEachOut(core::ProductVertex u, core::CostCounter& c, F&& f) const {
    const core::VertexId v = vertexOf(u);
    const int s = static_cast<int>(u - v * S_);
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v))
      f(a.to * S_ + s, s, core::spatialArc(*g_, a.edge, s, c));
    if (static_cast<core::ProductVertex>(s) + 1 < S_)
      f(u + 1, s + 1, core::temporalArc(*g_, v, s, c));
  }
  template <class F>
  void prefetchOut(core::ProductVertex u, F&& target) const {
    const core::VertexId v = vertexOf(u);
    const int s = static_cast<int>(u - v * S_);
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v)) {
      g_->prefetchLineIntegral(a.edge, s);
      target(a.to * S_ + s);
    }
    if (static_cast<core::ProductVertex>(s) + 1 < S_) {
      g_->prefetchVertexCost(v, s + 1);
      target(u + 1);
    }
  }
  template <class F>
  void prefetchIn(core::ProductVertex u, F&& target) const {
    const core::VertexId v = vertexOf(u);
    const int s = static_cast<int>(u - v * S_);
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v)) {
      g_->prefetchLineIntegral(a.edge, s);
      target(a.to * S_ + s);
    }
    if (s > 0) {
      g_->prefetchVertexCost(v, s);
      target(u - 1);
    }
  }
  template <class F>
  void forEachIn(core::ProductVertex u, core::CostCounter& c, F&& f) const {
    const core::VertexId v = vertexOf(u);
    const int s = static_cast<int>(u - v * S_);
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v))
      f(a.to * S_ + s, s, core::spatialArc(*g_, a.edge, s, c));
    if (s > 0) f(u - 1, s - 1, core::temporalArc(*g_, v, s - 1, c));
  }
};
static_assert(core::PrefetchingView<CartesianView>);

}  // namespace strm::variants
