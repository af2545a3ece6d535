#include "variants/search/registry.hpp"

#include "variants/roadmap/cartesian.hpp"
#include "variants/roadmap/spatial_only.hpp"
#include "variants/roadmap/tensor.hpp"
#include "variants/search/biastar.hpp"
#include "variants/search/bidijkstra.hpp"
#include "variants/search/bidijkstra_par.hpp"
#include "variants/search/dijkstra.hpp"
#include "variants/search/incremental.hpp"

namespace strm::variants {

namespace {
template <class F>
decltype(auto) withView(std::string_view name, const core::CostedRoadmap& graph, F&& f) {
  if (name == CartesianView::kName) return f(CartesianView(graph));
  if (name == TensorView::kName) return f(TensorView(graph));
  if (name == SpatialOnlyView::kName) return f(SpatialOnlyView(graph));
  throw core::InputError("unknown roadmap product view '" + std::string(name) +
                         "' (known: cartesian, tensor, spatial-only)");
}

template <class V>
core::SearchResult withPolicy(std::string_view name, const V& view, const core::SearchQuery& q,
                              core::SearchWorkspace& ws) {
  if (name == Dijkstra::kName) return Dijkstra{}.search(view, q, ws);
  if (name == BiDijkstra::kName) return BiDijkstra{}.search(view, q, ws);
  if (name == BiDijkstraParallel::kName) return BiDijkstraParallel{}.search(view, q, ws);
  if (name == BiAStar::kName) return BiAStar{}.search(view, q, ws);
  if (name == Incremental::kName) return Incremental{}.search(view, q, ws);
  throw core::InputError("unknown search policy '" + std::string(name) +
                         "' (known: dijkstra, bidijkstra, bidijkstra-par, biastar, incremental)");
}
}  // namespace

const std::vector<std::string>& searchPolicyNames() {
  static const std::vector<std::string> kNames = {
      std::string(Dijkstra::kName), std::string(BiDijkstra::kName),
      std::string(BiDijkstraParallel::kName), std::string(BiAStar::kName),
      std::string(Incremental::kName)};
  return kNames;
}

const std::vector<std::string>& productViewNames() {
  static const std::vector<std::string> kNames = {std::string(CartesianView::kName),
                                                  std::string(TensorView::kName),
                                                  std::string(SpatialOnlyView::kName)};
  return kNames;
}

core::SearchResult runSearch(std::string_view policy, std::string_view view,
                             const core::CostedRoadmap& graph, const core::SearchQuery& query,
                             core::SearchWorkspace& workspace) {
  return withView(view, graph,
                  [&](const auto& v) { return withPolicy(policy, v, query, workspace); });
}

core::MaterialisedGraph materialiseView(std::string_view view, const core::CostedRoadmap& graph,
                                        const core::SearchQuery& query,
                                        core::CostCounter& counter) {
  return withView(view, graph, [&](const auto& v) { return core::materialise(v, query, counter); });
}

}  // namespace strm::variants
