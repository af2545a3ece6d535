#include "variants/search/registry.hpp"

#include "variants/policies.hpp"
#include "variants/search/dispatch.hpp"

namespace strm::variants {

const std::vector<std::string>& searchPolicyNames() {
  static const std::vector<std::string> kNames = names<SearchPolicies>();
  return kNames;
}

const std::vector<std::string>& productViewNames() {
  static const std::vector<std::string> kNames = names<ProductViews>();
  return kNames;
}

core::SearchResult runSearch(std::string_view policy, std::string_view view,
                             const core::CostedRoadmap& graph, const core::SearchQuery& query,
                             core::SearchWorkspace& workspace) {
  return searchFunction<SearchPolicies, ProductViews>(policy, view)(graph, query, workspace);
}

core::MaterialisedGraph materialiseView(std::string_view view, const core::CostedRoadmap& graph,
                                        const core::SearchQuery& query,
                                        core::CostCounter& counter) {
  return dispatch<ProductViews>("roadmap product view", view, [&]<class V>(std::type_identity<V>) {
    return core::materialise(V(graph), query, counter);
  });
}

}  // namespace strm::variants
