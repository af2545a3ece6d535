#pragma once
// Registry::of<P>(): the run-time registry of a Policies<...> type, every function a dispatch over
// P's lists (variants/policy_list.hpp). Heavy (it instantiates the planner for every sampler and
// the search for every policy x view): included by variants/registry.cpp for the default
// registry, and by a test that builds its own.
#include <memory>
#include <type_traits>

#include "variants/composed_planner.hpp"
#include "variants/policies.hpp"
#include "variants/registry.hpp"
#include "variants/search/dispatch.hpp"

namespace strm::variants {

/// What the planner takes from the search and validity axes of `spec`.
template <class P>
Composition composition(const VariantSpec& spec) {
  Composition c;
  c.search = searchFunction<typename P::search, typename P::view>(spec.search, spec.view);
  c.keep_goal = keepsGoal<typename P::search>(spec.search);
  c.configure = dispatch<typename P::search>(
      "search policy", spec.search, []<class S>(std::type_identity<S>) {
        using Configure = void (*)(core::SearchWorkspace&, const PlannerSettings&);
        if constexpr (requires(core::SearchWorkspace & w, const PlannerSettings& s) {
                        S::configure(w, s);
                      })
          return Configure{
              [](core::SearchWorkspace& w, const PlannerSettings& s) { S::configure(w, s); }};
        else
          return Configure{nullptr};
      });
  c.validity = dispatch<typename P::validity>(
      "validity", spec.validity, []<class V>(std::type_identity<V>) { return V::kValidity; });
  c.revalidation = dispatch<typename P::revalidation>(
      "revalidation", spec.revalidation,
      []<class V>(std::type_identity<V>) { return V::kRevalidation; });
  return c;
}

namespace detail {

template <class L>
VariantAxis axisOf(std::string name, std::string VariantSpec::*member) {
  return VariantAxis{std::move(name), member, infos<L>()};
}

template <class P>
std::unique_ptr<core::ReplanningPlanner> composePlanner(const VariantSpec& spec,
                                                        const core::TaskModel& model,
                                                        const core::Environment& env,
                                                        const PlannerSettings& settings) {
  std::unique_ptr<core::Environment> owned = dispatch<typename P::collision>(
      "collision", spec.collision, [&]<class C>(std::type_identity<C>) { return C::wrap(env); });
  const core::Environment& planning_env = owned ? *owned : env;
  const Composition comp = composition<P>(spec);
  return dispatch<typename P::sampling>(
      "sampling", spec.sampling,
      [&]<class S>(std::type_identity<S>) -> std::unique_ptr<core::ReplanningPlanner> {
        S sampler = S::make(model, planning_env, settings);
        return std::make_unique<ComposedPlanner<S>>(spec, model, planning_env, std::move(owned),
                                                    settings, std::move(sampler), comp);
      });
}

template <class... Ps>
consteval bool allProductViews(PolicyList<Ps...>) {
  return (core::ProductView<Ps> && ...);
}
template <class... Ps>
consteval bool allSamplers(PolicyList<Ps...>) {
  return (core::Sampler<Ps> && ...);
}
template <class... Ps>
consteval bool allLoopPolicies(PolicyList<Ps...>) {
  return (LoopPolicy<Ps> && ...);
}

}  // namespace detail

template <class P>
Registry Registry::of() {
  static_assert(distinctNames(typename P::search{}) && distinctNames(typename P::sampling{}) &&
                    distinctNames(typename P::view{}) && distinctNames(typename P::loop{}) &&
                    distinctNames(typename P::collision{}) &&
                    distinctNames(typename P::validity{}) && distinctNames(typename P::backend{}) &&
                    distinctNames(typename P::prediction{}) &&
                    distinctNames(typename P::revalidation{}),
                "two policies of one axis share a name");
  // Search policies carry static_assert(core::SearchPolicy<...>) next to their declaration (GCC 12
  // mis-evaluates that concept inside this fold).
  static_assert(detail::allProductViews(typename P::view{}), "a view misses the concept");
  static_assert(detail::allSamplers(typename P::sampling{}), "a sampler misses the concept");
  static_assert(detail::allLoopPolicies(typename P::loop{}), "a loop policy misses the concept");
  using VS = VariantSpec;
  Registry r;
  r.axes_ = {
      detail::axisOf<typename P::search>("search", &VS::search),
      detail::axisOf<typename P::sampling>("sampling", &VS::sampling),
      detail::axisOf<typename P::view>("view", &VS::view),
      detail::axisOf<typename P::loop>("loop", &VS::loop),
      detail::axisOf<typename P::collision>("collision", &VS::collision),
      detail::axisOf<typename P::validity>("validity", &VS::validity),
      detail::axisOf<typename P::backend>("backend", &VS::backend),
      detail::axisOf<typename P::prediction>("prediction", &VS::prediction),
      detail::axisOf<typename P::revalidation>("revalidation", &VS::revalidation),
  };
  r.make_planner_ = &detail::composePlanner<P>;
  r.backend_ = [](const VariantSpec& spec) {
    return dispatch<typename P::backend>(
        "backend", spec.backend, []<class B>(std::type_identity<B>) { return B::kBackend; });
  };
  r.apply_loop_ = [](const VariantSpec& spec, core::ExecutorSettings& settings) {
    dispatch<typename P::loop>("loop", spec.loop,
                               [&]<class L>(std::type_identity<L>) { L::apply(settings); });
  };
  r.apply_prediction_ = [](const VariantSpec& spec, core::ExecutorSettings& settings) {
    dispatch<typename P::prediction>("prediction", spec.prediction,
                                     [&]<class L>(std::type_identity<L>) { L::apply(settings); });
  };
  r.search_ = &variants::searchFunction<typename P::search, typename P::view>;
  r.materialise_ = [](std::string_view view, const core::CostedRoadmap& graph,
                      const core::SearchQuery& query, core::CostCounter& counter) {
    return dispatch<typename P::view>("roadmap product view", view,
                                      [&]<class V>(std::type_identity<V>) {
                                        return core::materialise(V(graph), query, counter);
                                      });
  };
  r.threads_ = [](const VariantSpec& spec) {
    return dispatch<typename P::search>("search", spec.search, []<class S>(std::type_identity<S>) {
      if constexpr (requires { S::kThreads; })
        return S::kThreads;
      else
        return 1;
    });
  };
  return r;
}

}  // namespace strm::variants
