#pragma once
// The paper's planner composed from policies (§IV): a costed spatial roadmap grown by a sampling
// policy, searched in a product view by a search policy. The sampler is a template parameter
// (static dispatch on the expansion loop); search policy and view are chosen by name through
// variants/search/registry.hpp, whose dispatch happens once per search.
#include <chrono>
#include <memory>

#include "core/planner.hpp"
#include "core/roadmap_costs.hpp"
#include "core/sampler.hpp"
#include "core/search.hpp"
#include "variants/search/registry.hpp"
#include "variants/variant.hpp"

namespace strm::variants {

template <core::Sampler S>
class ComposedPlanner final : public core::ReplanningPlanner {
 public:
  /// `env` is the environment the roadmap validates against (already wrapped for the collision
  /// axis); `owned_env` keeps such a wrapper alive. `env` and `model` must outlive the planner.
  ComposedPlanner(VariantSpec spec, const core::TaskModel& model, const core::Environment& env,
                  std::unique_ptr<core::Environment> owned_env, const PlannerSettings& settings,
                  S sampler)
      : spec_(std::move(spec)),
        owned_env_(std::move(owned_env)),
        env_(env),
        settings_(settings),
        graph_(env, model,
               core::RoadmapSettings{settings.connection_radius, true, settings.quadrature_points}),
        sampler_(std::move(sampler)) {}

  std::string name() const override { return spec_.name; }
  int states() const override { return graph_.states(); }

  void initialize(const core::Vec&, const core::Landmarks& a, core::Rng& rng) override {
    graph_.setLandmarks(a);
    sampler_.update(a);
    expand(settings_.initial_samples, rng);
  }

  core::Plan replan(const core::Vec& q, int step, const core::Landmarks& a, core::Rng& rng,
                    core::CycleStats& stats) override {
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point t0, Clock::time_point t1) {
      return std::chrono::duration<double, std::milli>(t1 - t0).count();
    };
    // Expansion: K samples around the guiding path for the sensed landmarks (paper §IV-C).
    const auto t0 = Clock::now();
    sampler_.update(a);
    expand(settings_.samples_per_cycle, rng);
    // Re-evaluation: new landmarks invalidate every landmark-dependent cached cost.
    const auto t1 = Clock::now();
    graph_.setLandmarks(a);
    // Search from the robot's (q, s), joined to the roadmap for this cycle.
    const auto t2 = Clock::now();
    const core::VertexId start = graph_.joinTemporary(q);
    core::SearchQuery query;
    query.start = start;
    query.start_step = step;
    core::SearchResult r;
    if (settings_.best_final_goal) {
      query.goal = bestFinalVertex(start);
      r = runSearch(spec_.search, spec_.view, graph_, query, workspace_);
    }
    if (!r.found) {
      const core::SearchResult first = r;
      query.goal.reset();
      r = runSearch(spec_.search, spec_.view, graph_, query, workspace_);
      r.settled += first.settled;
      r.relaxed += first.relaxed;
      r.cost_evaluations += first.cost_evaluations;
    }
    core::Plan plan;
    plan.found = r.found;
    plan.cost = r.cost;
    for (const core::PathPoint& p : r.path) {
      plan.q.push_back(graph_.roadmap().configuration(p.vertex));
      plan.step.push_back(p.step);
    }
    graph_.removeTemporary();
    const auto t3 = Clock::now();
    stats.expand_ms = ms(t0, t1);
    stats.reevaluate_ms = ms(t1, t2);
    stats.search_ms = ms(t2, t3);
    stats.settled = static_cast<std::int64_t>(r.settled);
    stats.relaxed = static_cast<std::int64_t>(r.relaxed);
    stats.cost_evaluations = static_cast<std::int64_t>(r.cost_evaluations);
    stats.roadmap_vertices = static_cast<std::int64_t>(graph_.roadmap().vertexCount());
    stats.roadmap_edges = static_cast<std::int64_t>(graph_.roadmap().edgeCount());
    return plan;
  }

  void roadmapSnapshot(std::vector<core::Vec>& vertices,
                       std::vector<std::pair<int, int>>& edges) const override {
    const core::Roadmap& rm = graph_.roadmap();
    vertices.clear();
    edges.clear();
    for (std::size_t v = 0; v < rm.vertexCount(); ++v)
      vertices.push_back(rm.configuration(static_cast<core::VertexId>(v)));
    for (std::size_t e = 0; e < rm.edgeCount(); ++e)
      edges.emplace_back(rm.edge(static_cast<core::EdgeId>(e)).a,
                         rm.edge(static_cast<core::EdgeId>(e)).b);
  }

  const core::CostedRoadmap& graph() const { return graph_; }
  const S& sampler() const { return sampler_; }

 private:
  /// Rejection sampling: adds up to `count` valid vertices, giving up after
  /// count * max_attempts_per_sample draws (a region with no valid configuration must not hang).
  void expand(int count, core::Rng& rng) {
    const long cap = static_cast<long>(count) * settings_.max_attempts_per_sample;
    int added = 0;
    for (long attempt = 0; added < count && attempt < cap &&
                           graph_.roadmap().vertexCount() < std::size_t(settings_.max_vertices);
         ++attempt)
      if (graph_.addVertex(sampler_.draw(rng))) ++added;
  }

  /// argmin over roadmap vertices (the robot's temporary one included) of c_{S-1}(q_v).
  core::VertexId bestFinalVertex(core::VertexId fallback) {
    core::CostCounter counter;
    const int last = graph_.states() - 1;
    core::VertexId best = fallback;
    double best_cost = graph_.vertexCost(fallback, last, counter);
    for (std::size_t v = 0; v < graph_.roadmap().vertexCount(); ++v) {
      const double c = graph_.vertexCost(static_cast<core::VertexId>(v), last, counter);
      if (c < best_cost) best_cost = c, best = static_cast<core::VertexId>(v);
    }
    return best;
  }

  VariantSpec spec_;
  std::unique_ptr<core::Environment> owned_env_;
  const core::Environment& env_;
  PlannerSettings settings_;
  core::CostedRoadmap graph_;
  S sampler_;
  core::SearchWorkspace workspace_;
};

}  // namespace strm::variants
