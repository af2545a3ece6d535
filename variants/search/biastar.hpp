#pragma once
// `biastar` (beyond the paper; its future work): bidirectional A* with a task-derived heuristic.
//
// Every start-to-goal path in a step-monotone view enters each step k = 1..S-1 exactly once, by an
// arc costing at least lb_k = view.stepLowerBound(k) (Cartesian: 0.5 log det Sigma_k - k_min
// - log a_{k-1,k}; tensor: - log a_{k-1,k}); all other arcs cost >= 0. Hence
//   pi_f(v, s) = sum_{k=s+1}^{S-1} lb_k   (to any goal at S-1)   and
//   pi_b(v, s) = sum_{k=1}^{s} lb_k       (from any start at step 0)
// are consistent, and so is the average potential p(s) = (pi_f - pi_b) / 2 used forward (and -p
// backward); with it the bidirectional stopping rule top_f + top_b >= mu stays exact. For views
// that are not step-monotone the potential is zero (plain bidirectional Dijkstra).
//
// The potential is used scaled by 1 - alpha, alpha = w / min_k lb_k, w the view's least arc cost
// (arcCostLowerBound): an arc into the next step then has a reduced cost of at least
// alpha lb_k >= w (with the full potential, as little as 0), and one within a step its cost, >= w,
// so the frontiers settle in buckets of width w (core/detail/search_state.hpp, FrontierQueue)
// rather than in key order. A scaled consistent potential is consistent. alpha is a few percent on
// the learned tasks (nav2d: 0.052 / 1.93, Baxter: 0.099 / 1.41, for the models of case 1).
#include <algorithm>
#include <limits>
#include <string_view>
#include <vector>

#include "core/search.hpp"
#include "variants/search/bidijkstra.hpp"

namespace strm::variants {

struct BiAStar {
  static constexpr std::string_view kName = "biastar";
  static constexpr std::string_view kDoc =
      "bidirectional A* with per-step lower bounds as potentials, scaled to keep buckets (ours)";

  /// p(s) for s = 0..S-1 as above, times `scale` (zeros if the view is not step-monotone).
  template <core::ProductView V>
  static std::vector<double> potentials(const V& view, double scale = 1.0) {
    const int S = view.states();
    std::vector<double> p(S, 0.0);
    if constexpr (V::kStepMonotone) {
      std::vector<double> before(S, 0.0);  // pi_b
      for (int k = 1; k < S; ++k) before[k] = before[k - 1] + view.stepLowerBound(k);
      for (int s = 0; s < S; ++s) p[s] = scale * 0.5 * ((before[S - 1] - before[s]) - before[s]);
    }
    return p;
  }
  /// alpha as above: the share of the potential given up for buckets of the least arc cost (0 when
  /// the view states no least arc cost, or it is not step-monotone).
  /// `w`: the view's arcCostLowerBound.
  template <core::ProductView V>
  static double bucketShare(const V& view, double w) {
    if (!V::kStepMonotone || !(w > 0.0)) return 0.0;
    double least = std::numeric_limits<double>::infinity();
    for (int k = 1; k < view.states(); ++k) least = std::min(least, view.stepLowerBound(k));
    return least > 0.0 ? std::min(1.0, w / least) : 0.0;
  }

  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    const double least_arc = core::arcCostLowerBound(view);
    const double alpha = bucketShare(view, least_arc);
    const std::vector<double> p = potentials(view, 1.0 - alpha);
    // With alpha 0 (no least arc cost stated) the width is 0 too: key order.
    const double width = alpha > 0.0 ? least_arc : 0.0;
    return engine::runBidirectional(view, query, workspace, engine::StepPotential{p.data(), 1.0},
                                    width);
  }
};
static_assert(core::SearchPolicy<BiAStar>);

}  // namespace strm::variants
