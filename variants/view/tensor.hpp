#pragma once
// The paper's "tensor product" ablation (§IV-A, last paragraph): the Cartesian arcs plus, for every
// spatial edge, the diagonal arcs (q_i, s) -> (q_j, s+1) — many more arcs.
//
// Diagonal cost (our choice, following the paper's -log P(q'|s') - log P(s'|s)): the motion is
// scored under the state it enters, w_{s+1} |q_j - q_i| integral c_{s+1}(q(t)) dt - log a_{s,s+1},
// i.e. the spatial line integral at s+1 with the advance transition instead of the stay.
#include <string_view>

#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"
#include "variants/view/detail/layered_view.hpp"

namespace strm::variants {

class TensorView : public detail::LayeredView {
 public:
  static constexpr std::string_view kName = "tensor";
  static constexpr std::string_view kDoc =
      "tensor product: the Cartesian arcs plus diagonal arcs (§IV-A)";
  static constexpr bool kStepMonotone = true;

  explicit TensorView(const core::CostedRoadmap& graph) : LayeredView(graph) {}
  /// A diagonal arc may be arbitrarily short, so only -log a_{k-1,k} bounds an arc into step k.
  double stepLowerBound(int k) const { return g_->model().advanceCost(k - 1); }
  /// Spatial arcs cost at least -log a_ss, diagonal and temporal ones stepLowerBound (ProductView).
  double arcCostLowerBound() const {
    return leastArcCost([this](int k) { return stepLowerBound(k); });
  }

  template <class F>
  void forEachOut(core::ProductVertex u, core::CostCounter& c, F&& f) const {
    const core::VertexId v = vertexOf(u);
    const int s = static_cast<int>(u - v * S_);
    const bool advance = static_cast<core::ProductVertex>(s) + 1 < S_;
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v)) {
      f(a.to * S_ + s, s, core::spatialArc(*g_, a.edge, s, c));
      if (advance)
        f(a.to * S_ + s + 1, s + 1, core::edgeArc(*g_, a.edge, [&, e = a.edge] {
            return g_->lineIntegralUnchecked(e, s + 1, c) + g_->advanceCost(s);
          }));
    }
    if (advance) f(u + 1, s + 1, core::temporalArc(*g_, v, s, c));
  }
  template <class F>
  void forEachIn(core::ProductVertex u, core::CostCounter& c, F&& f) const {
    const core::VertexId v = vertexOf(u);
    const int s = static_cast<int>(u - v * S_);
    for (const core::RoadmapArc& a : g_->roadmap().arcs(v)) {
      f(a.to * S_ + s, s, core::spatialArc(*g_, a.edge, s, c));
      if (s > 0)
        f(a.to * S_ + s - 1, s - 1, core::edgeArc(*g_, a.edge, [&, e = a.edge] {
            return g_->lineIntegralUnchecked(e, s, c) + g_->advanceCost(s - 1);
          }));
    }
    if (s > 0) f(u - 1, s - 1, core::temporalArc(*g_, v, s - 1, c));
  }
};
static_assert(core::ProductView<TensorView>);

}  // namespace strm::variants
