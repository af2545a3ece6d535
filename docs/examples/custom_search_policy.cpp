// A search policy of one's own, run by name through strm's own command line: `textbook`, a plain
// Dijkstra with std::priority_queue over any product view. docs/adding-a-policy.md walks through
// it; ctest builds it and runs `example_search_policy run --search textbook` against strm's own
// `dijkstra` (docs.example_policy).
//
// usage: example_search_policy COMMAND [options]   the strm command line, with `textbook` among
//                                                  the search policies
#include <functional>
#include <limits>
#include <queue>
#include <string_view>
#include <utility>
#include <vector>

#include "core/product_view.hpp"
#include "core/search.hpp"
#include "experiments/cli/commands.hpp"
#include "variants/policies.hpp"
#include "variants/registry_of.hpp"

// Step 1: the policy. A name, a one-line description, and search() for any ProductView: the exact
// minimum-cost path from the query's start to a goal product vertex, or found = false.
struct TextbookDijkstra {
  static constexpr std::string_view kName = "textbook";
  static constexpr std::string_view kDoc =
      "Dijkstra with a binary heap (the adding-a-policy guide)";

  template <strm::core::ProductView V>
  strm::core::SearchResult search(const V& view, const strm::core::SearchQuery& query,
                                  strm::core::SearchWorkspace& /*unused*/) const {
    using strm::core::ProductVertex;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    strm::core::SearchResult result;
    strm::core::CostCounter counter;  // the view adds every cost it computes
    std::vector<double> dist(view.productSize(), kInf);
    std::vector<ProductVertex> parent(view.productSize(), strm::core::kNoProductVertex);
    using Entry = std::pair<double, ProductVertex>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;

    const ProductVertex start = view.startVertex(query, counter);
    dist[start] = 0.0;
    heap.push({0.0, start});
    ProductVertex goal = strm::core::kNoProductVertex;
    while (!heap.empty()) {
      // Named copies, not a structured binding: clang 14 cannot capture a binding in a lambda.
      const double d = heap.top().first;
      const ProductVertex u = heap.top().second;
      heap.pop();
      if (d > dist[u]) continue;  // a stale entry
      ++result.settled;
      if (view.isGoal(u, query, counter)) {
        goal = u;
        break;
      }
      view.forEachOut(u, counter, [&](ProductVertex w, int /*step*/, auto&& cost) {
        ++result.relaxed;
        const double c = d + cost();  // +inf for an arc whose motion is invalid
        if (c < dist[w]) {
          dist[w] = c;
          parent[w] = u;
          heap.push({c, w});
        }
      });
    }
    result.cost_evaluations = counter.evaluations;
    if (goal == strm::core::kNoProductVertex) return result;

    // A product vertex is v * S + s (core/product_view.hpp): unpack the path from start to goal.
    const auto states = static_cast<ProductVertex>(view.states());
    for (ProductVertex u = goal; u != strm::core::kNoProductVertex; u = parent[u])
      result.path.insert(result.path.begin(), {static_cast<strm::core::VertexId>(u / states),
                                               static_cast<int>(u % states)});
    result.found = true;
    result.cost = dist[goal];
    return result;
  }
};
static_assert(strm::core::SearchPolicy<TextbookDijkstra>);

// Step 2: a registry whose search axis is strm's list plus this policy. Every command, flag,
// spec variant object, `strm variants` and the "known: ..." of every error then know it by name.
const strm::variants::Registry& registryWithTextbook() {
  using Searches = strm::variants::Append<strm::variants::SearchPolicies, TextbookDijkstra>;
  static const strm::variants::Registry kRegistry =
      strm::variants::Registry::of<strm::variants::Policies<Searches>>();
  return kRegistry;
}

// Step 3: strm's command line, handed that registry.
int main(int argc, char** argv) { return strm::cli::run(argc, argv, registryWithTextbook()); }
