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
#include <string_view>
#include <vector>

#include "core/detail/search_engine.hpp"
#include "core/search.hpp"

namespace strm::variants {

struct BiAStar {
  static constexpr std::string_view kName = "biastar";
  static constexpr std::string_view kDoc =
      "bidirectional A* with per-step lower bounds as potentials (ours)";

  /// p(s) for s = 0..S-1 as above (zeros if the view is not step-monotone).
  template <core::ProductView V>
  static std::vector<double> potentials(const V& view) {
    const int S = view.states();
    std::vector<double> p(S, 0.0);
    if constexpr (V::kStepMonotone) {
      std::vector<double> before(S, 0.0);  // pi_b
      for (int k = 1; k < S; ++k) before[k] = before[k - 1] + view.stepLowerBound(k);
      for (int s = 0; s < S; ++s) p[s] = 0.5 * ((before[S - 1] - before[s]) - before[s]);
    }
    return p;
  }

  template <core::ProductView V>
  core::SearchResult search(const V& view, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) const {
    const std::vector<double> p = potentials(view);
    return core::detail::runBidirectional(view, query, workspace,
                                          core::detail::StepPotential{p.data(), 1.0});
  }
};
static_assert(core::SearchPolicy<BiAStar>);

}  // namespace strm::variants
