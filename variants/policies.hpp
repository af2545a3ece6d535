#pragma once
// Every policy on every axis, declared once: a new policy is its own header plus one entry in the
// list of its axis below. Names, --help text, `strm variants`, the README's table of axes and the
// "unknown ... (known: ...)" errors are all derived from these lists (variants/policy_list.hpp).
#include "variants/backend/backend.hpp"
#include "variants/collision/checked.hpp"
#include "variants/collision/ignored.hpp"
#include "variants/loop/loop.hpp"
#include "variants/policy_list.hpp"
#include "variants/prediction/prediction.hpp"
#include "variants/revalidation/revalidation.hpp"
#include "variants/sampling/biased.hpp"
#include "variants/sampling/uniform.hpp"
#include "variants/search/biastar.hpp"
#include "variants/search/bidijkstra.hpp"
#include "variants/search/bidijkstra_par.hpp"
#include "variants/search/dijkstra.hpp"
#include "variants/search/incremental.hpp"
#include "variants/validity/validity.hpp"
#include "variants/view/cartesian.hpp"
#include "variants/view/spatial_only.hpp"
#include "variants/view/tensor.hpp"

namespace strm::variants {

using SearchPolicies = PolicyList<Dijkstra, BiDijkstra, BiDijkstraParallel, BiAStar, Incremental>;
using Samplers = PolicyList<BiasedSampler, UniformSampler>;
using ProductViews = PolicyList<CartesianView, TensorView, SpatialOnlyView>;
using LoopPolicies = PolicyList<Replan, OpenLoop>;
using CollisionPolicies = PolicyList<Checked, Ignored>;
using ValidityPolicies = PolicyList<EagerValidity, LazyValidity>;
using CollisionBackends = PolicyList<ReferenceBackend, AnalyticBackend>;
using PredictionPolicies = PolicyList<NoPrediction, KalmanPrediction, OraclePrediction>;
using RevalidationPolicies =
    PolicyList<StaticRevalidation, AllRevalidation, LazyRevalidation, CellMapRevalidation>;

/// One list per axis, in VariantSpec's order. A registry built from another Policies (say, with a
/// test's search policy appended: Policies<Append<SearchPolicies, Toy>>) runs that policy by name
/// through the same code as the default (variants/registry.hpp).
template <class Search = SearchPolicies, class Sampling = Samplers, class View = ProductViews,
          class Loop = LoopPolicies, class Collision = CollisionPolicies,
          class Validity = ValidityPolicies, class Backend = CollisionBackends,
          class Prediction = PredictionPolicies, class Revalidation = RevalidationPolicies>
struct Policies {
  using search = Search;
  using sampling = Sampling;
  using view = View;
  using loop = Loop;
  using collision = Collision;
  using validity = Validity;
  using backend = Backend;
  using prediction = Prediction;
  using revalidation = Revalidation;
};

using DefaultPolicies = Policies<>;

}  // namespace strm::variants
