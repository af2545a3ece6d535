#pragma once
// Run-time choice of a search policy and a product view by name, over the default lists
// (variants/policies.hpp), for tools and tests that search one roadmap (strm plan, benchmarks).
#include <string>
#include <string_view>
#include <vector>

#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"
#include "core/search.hpp"

namespace strm::variants {

/// The names of SearchPolicies, in order.
const std::vector<std::string>& searchPolicyNames();
/// The names of ProductViews, in order.
const std::vector<std::string>& productViewNames();

/// Runs policy `policy` on view `view` of `graph`. Throws InputError naming an unknown name.
core::SearchResult runSearch(std::string_view policy, std::string_view view,
                             const core::CostedRoadmap& graph, const core::SearchQuery& query,
                             core::SearchWorkspace& workspace);

/// The part of view `view` reachable from the query's start, every cost evaluated.
core::MaterialisedGraph materialiseView(std::string_view view, const core::CostedRoadmap& graph,
                                        const core::SearchQuery& query, core::CostCounter& counter);

}  // namespace strm::variants
