#pragma once
// A search policy and a product view chosen by name once, as a plain function the planner calls
// every cycle (the one run-time boundary on the search and view axes; docs/design.md §2).
#include <string_view>
#include <type_traits>

#include "core/roadmap_costs.hpp"
#include "core/search.hpp"
#include "variants/policy_list.hpp"

namespace strm::variants {

/// One search of a policy on a view of the costed roadmap.
using SearchFn = core::SearchResult (*)(const core::CostedRoadmap&, const core::SearchQuery&,
                                        core::SearchWorkspace&);

/// Policy P on view V, statically dispatched.
template <class P, class V>
core::SearchResult searchIn(const core::CostedRoadmap& graph, const core::SearchQuery& query,
                            core::SearchWorkspace& workspace) {
  return P{}.search(V(graph), query, workspace);
}

/// Policy `policy` of `Searches` on view V.
template <class Searches, class V>
SearchFn searchFunctionOn(std::string_view policy) {
  return dispatch<Searches>("search policy", policy, []<class P>(std::type_identity<P>) {
    SearchFn fn = &searchIn<P, V>;
    return fn;
  });
}

/// Policy `policy` of `Searches` on view `view` of `Views`; InputError naming an unknown view
/// (checked first) or policy, with the known names.
template <class Searches, class Views>
SearchFn searchFunction(std::string_view policy, std::string_view view) {
  return dispatch<Views>("roadmap product view", view, [&]<class V>(std::type_identity<V>) {
    return searchFunctionOn<Searches, V>(policy);
  });
}

/// Whether policy `policy` of `Searches` keeps labels for one goal only (`P::kKeepsGoal`).
template <class Searches>
bool keepsGoal(std::string_view policy) {
  return dispatch<Searches>("search policy", policy, []<class P>(std::type_identity<P>) {
    if constexpr (requires { P::kKeepsGoal; })
      return P::kKeepsGoal;
    else
      return false;
  });
}

}  // namespace strm::variants
