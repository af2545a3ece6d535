#pragma once
// The paper's planner composed from policies (§IV): a costed spatial roadmap grown by a sampling
// policy, searched in a product view by a search policy. The sampler is a template parameter
// (static dispatch on the expansion loop); the search policy on its product view is resolved from
// their names once, by the registry (variants/registry_of.hpp), into a plain function.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/replanning_planner.hpp"
#include "core/roadmap_costs.hpp"
#include "core/sampler.hpp"
#include "core/search.hpp"
#include "variants/sampling/uniform.hpp"
#include "variants/search/dispatch.hpp"
#include "variants/variant.hpp"

namespace strm::variants {

/// What the planner takes from the search, view and validity axes, resolved by the registry.
struct Composition {
  SearchFn search = nullptr;  ///< the search policy on the product view
  /// The policy's labels hold for one goal (Incremental::kKeepsGoal): keep the last goal vertex
  /// within PlannerSettings::goal_hysteresis.
  bool keep_goal = false;
  core::EdgeValidity validity = core::EdgeValidity::kEager;  ///< when edges are checked
  /// How edges follow moving obstacles.
  core::Revalidation revalidation = core::Revalidation::kStatic;
  /// The policy's settings into the workspace before the first search (a policy's `configure`,
  /// e.g. Incremental's); nullptr: none.
  void (*configure)(core::SearchWorkspace&, const PlannerSettings&) = nullptr;
};

template <core::Sampler S>
class ComposedPlanner final : public core::ReplanningPlanner {
 public:
  /// `env` is the environment the roadmap validates against (already wrapped for the collision
  /// axis); `owned_env` keeps such a wrapper alive. `env` and `model` must outlive the planner.
  ComposedPlanner(VariantSpec spec, const core::TaskModel& model, const core::Environment& env,
                  std::unique_ptr<core::Environment> owned_env, const PlannerSettings& settings,
                  S sampler, Composition composition)
      : spec_(std::move(spec)),
        composition_(composition),
        owned_env_(std::move(owned_env)),
        env_(env),
        settings_(settings),
        graph_(env, model,
               core::RoadmapSettings{settings.connection_radius, true, settings.quadrature_points,
                                     settings.max_neighbors, composition.validity,
                                     settings.connection, settings.connect_k,
                                     composition.revalidation, settings.obstacle_margin,
                                     settings.cell_size, settings.obstacle_tolerance}),
        sampler_(std::move(sampler)),
        explorer_(env) {
    if (composition_.configure != nullptr) composition_.configure(workspace_, settings_);
  }

  std::string name() const override { return spec_.name; }
  int states() const override { return graph_.states(); }

  void initialize(const core::Vec&, const core::Landmarks& a, core::Rng& rng) override {
    graph_.setLandmarks(a);
    sampler_.update(a);
    const bool bounded = reserveBoundedGrowth();
    // The initial roadmap's edge moments on both cores: the worker's from the first edge on,
    // while this thread samples and inserts, and what is left once the structure is built.
    graph_.deferMoments(&workspace_.worker);
    expand(settings_.initial_samples, rng, true, bounded ? 0.0 : kEstimateShare);
    queueGuideVertices(0);
    insertGuideVertices(guide_queue_.size());
    graph_.computeDeferredMoments(&workspace_.worker);
    reserveForGrowth();
    last_landmarks_ = a;
  }

  core::Plan replan(const core::Vec& q, int step, const core::Forecast& f, core::Rng& rng,
                    core::CycleStats& stats) override {
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point t0, Clock::time_point t1) {
      return std::chrono::duration<double, std::milli>(t1 - t0).count();
    };
    // Expansion: K samples around the guiding path for the sensed landmarks (paper §IV-C).
    // Revalidation first: the cycle's new edges are then judged against these obstacles too.
    const auto t_moving = Clock::now();
    const std::uint64_t checks_before = graph_.roadmap().obstacleChecks();
    const std::uint32_t validity_before = graph_.roadmap().validityEpoch();
    stats.edges_invalidated = static_cast<std::int64_t>(graph_.setMovingObstacles(f.obstacles));
    const auto t0 = Clock::now();
    const core::Forecast& planned = plannedForecast(f);
    expandForCycle(step, planned.now, rng);
    // Re-evaluation: new landmarks invalidate every landmark-dependent cached cost.
    const auto t1 = Clock::now();
    const bool new_costs =
        graph_.setLandmarks(planned) || graph_.roadmap().validityEpoch() != validity_before;
    costs_volatile_ = new_costs && new_costs_last_;
    new_costs_last_ = new_costs;
    // Search from the robot's (q, s), joined to the roadmap for this cycle.
    const auto t2 = Clock::now();
    const core::VertexId start = joinRobot(q);
    const core::SearchResult r = searchFrom(start, step);
    core::Plan plan = planOf(r);
    if (r.found) commitMotion(r, start);
    graph_.removeTemporary();
    const auto t_searched = Clock::now();
    if (explore_left_ > 0) {  // exploration counts as expansion
      const int n = std::min(explore_left_, settings_.move_samples_per_cycle);
      expandWith(explorer_, n, rng);
      explore_left_ -= n;
    }
    const auto t3 = Clock::now();
    stats.expand_ms = ms(t0, t1) + ms(t_searched, t3);
    stats.reevaluate_ms = ms(t1, t2) + ms(t_moving, t0);
    stats.obstacle_checks =
        static_cast<std::int64_t>(graph_.roadmap().obstacleChecks() - checks_before);
    stats.search_ms = ms(t2, t_searched);
    recordCounts(r, stats);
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

  std::vector<core::Vec> guidingPath() const override {
    if constexpr (requires { sampler_.guidingPath().path(); }) return sampler_.guidingPath().path();
    return {};
  }

  const core::CostedRoadmap& graph() const { return graph_; }
  const S& sampler() const { return sampler_; }

 private:
  /// Rejection sampling with another sampler (exploration), not capped by max_vertices but
  /// stopping at exploreLimit() vertices.
  template <class Other>
  void expandWith(Other& other, int count, core::Rng& rng) {
    const long cap = static_cast<long>(count) * settings_.max_attempts_per_sample;
    int added = 0;
    for (long attempt = 0;
         added < count && attempt < cap && graph_.roadmap().vertexCount() < exploreLimit();
         ++attempt)
      if (graph_.addVertex(other.draw(rng))) ++added;
  }
  /// The roadmap size the arrays are reserved for (reserveBoundedGrowth, reserveForGrowth):
  /// max_vertices plus the move and exploration samples. Exploration, re-armed in every cycle
  /// whose best final vertex is out of reach, and the move bursts, re-armed by a landmark that
  /// keeps moving, stop there: the roadmap would otherwise grow without end, and the arrays'
  /// reallocations would make cycles that miss the deadline.
  std::size_t exploreLimit() const {
    return static_cast<std::size_t>(settings_.max_vertices) +
           static_cast<std::size_t>(settings_.move_samples) +
           static_cast<std::size_t>(settings_.explore_samples);
  }

  /// Rejection sampling: adds up to `count` valid vertices, giving up after
  /// count * max_attempts_per_sample draws (a region with no valid configuration must not hang).
  /// `capped`: stop at max_vertices. `estimate_share` > 0 (the initial build): once that share
  /// of `count` is added, reserveEstimated(count). Draws the same samples either way.
  void expand(int count, core::Rng& rng, bool capped, double estimate_share = 0.0) {
    const long cap = static_cast<long>(count) * settings_.max_attempts_per_sample;
    const int estimate_at = static_cast<int>(estimate_share * count);
    int added = 0;
    for (long attempt = 0;
         added < count && attempt < cap &&
         (!capped || graph_.roadmap().vertexCount() < std::size_t(settings_.max_vertices));
         ++attempt)
      if (graph_.addVertex(sampler_.draw(rng)) && ++added == estimate_at) reserveEstimated(count);
  }

  /// The initial build's share of samples after which reserveEstimated extrapolates.
  static constexpr double kEstimateShare = 0.125;
  /// Below this many initial samples the extrapolation is not worth it (nor reliable).
  static constexpr int kEstimateMinSamples = 512;

  /// Partway through the initial build of a roadmap whose new vertices join every neighbour
  /// within eps (no bound per vertex, so reserveBoundedGrowth reserved nothing): reserves what
  /// reserveForGrowth would for a roadmap of `vertices` vertices with the edges extrapolated from
  /// those so far (a fixed-radius graph over independent samples grows as n^2), with a margin. A
  /// build that outgrows it still grows by doubling; otherwise neither the build nor
  /// reserveForGrowth copies the arrays as they fill (copies, their page faults and pauses of
  /// the pipelined moments). Capacity only: no result changes. The share and margin were set
  /// beforehand, not tuned.
  void reserveEstimated(int vertices) {
    const core::Roadmap& rm = graph_.roadmap();
    if (vertices < kEstimateMinSamples || rm.edgeCount() == 0) return;
    const double scale = static_cast<double>(vertices) / static_cast<double>(rm.vertexCount());
    reserveForGrowth(vertices, 1.25 * static_cast<double>(rm.edgeCount()) * scale * scale);
  }

  /// Reserves the roadmap's arrays for the size it is expected to grow to, so that no cycle pays
  /// for a reallocation: growing the cost caches by doubling mid-run copies and page-faults
  /// hundreds of MB in one cycle, which then misses the deadline. Vertices: max_vertices plus the
  /// uncapped move and exploration samples; edges: the initial density grown quadratically with
  /// the vertex count (every neighbour within eps), or by at most max_neighbors per new vertex.
  /// Both are capped at 16 times the initial roadmap (beyond, the arrays still grow by doubling).
  /// Before the initial build, when a new vertex joins a bounded number of neighbours
  /// (max_neighbors, knearest, PRM*), reserves the whole run's vertices times that bound, so that
  /// neither the build nor reserveForGrowth() copies the arrays as they fill (on Baxter the copies
  /// and their page faults would be a large share of the initial roadmap's time). The
  /// reservation is address space: a page is faulted in when first written.
  /// Returns whether it reserved.
  bool reserveBoundedGrowth() {
    const std::size_t v = exploreLimit();
    std::size_t per_vertex = 0;
    if (settings_.connection == core::Connection::kKNearest)
      per_vertex = static_cast<std::size_t>(settings_.connect_k);
    else if (settings_.connection == core::Connection::kPrmStar)
      per_vertex = static_cast<std::size_t>(core::prmStarNeighbors(v, env_.dim()));
    else if (settings_.max_neighbors > 0)
      per_vertex = static_cast<std::size_t>(settings_.max_neighbors);
    if (per_vertex > 0) graph_.reserve(v, v * per_vertex);
    return per_vertex > 0;
  }

  void reserveForGrowth() {
    const core::Roadmap& rm = graph_.roadmap();
    reserveForGrowth(static_cast<double>(std::max<std::size_t>(1, rm.vertexCount())),
                     static_cast<double>(rm.edgeCount()));
  }
  /// reserveForGrowth for a roadmap of v0 vertices and e0 edges.
  void reserveForGrowth(double v0, double e0) {
    double v = std::clamp(static_cast<double>(exploreLimit()), v0, 16.0 * v0);
    double e = e0 * (v / v0) * (v / v0);
    if (settings_.max_neighbors > 0) e = std::min(e, e0 + (v - v0) * settings_.max_neighbors);
    if (settings_.connection == core::Connection::kKNearest)
      e = e0 + (v - v0) * settings_.connect_k;
    else if (settings_.connection == core::Connection::kPrmStar)
      e = e0 + (v - v0) * core::prmStarNeighbors(static_cast<std::size_t>(v), env_.dim());
    e = std::min(1.1 * e, 16.0 * e0);
    graph_.reserve(static_cast<std::size_t>(v), static_cast<std::size_t>(e));
  }

  /// PlannerSettings::guide_vertices: queues the guiding path from state `from` on (the robot's
  /// step: the states behind it are never visited again), densified to eps/2, nearest states
  /// first; a queue from an earlier landmark position is dropped.
  void queueGuideVertices(int from) {
    guide_queue_.clear();
    guide_next_ = 0;
    if constexpr (requires { sampler_.guidingPath().path(); }) {
      if (!settings_.guide_vertices) return;
      const std::vector<core::Vec>& path = sampler_.guidingPath().path();
      const double spacing = 0.5 * settings_.connection_radius;
      for (std::size_t s = static_cast<std::size_t>(std::max(from, 0)); s < path.size(); ++s) {
        if (guide_queue_.empty() || guide_queue_.back() != path[s])  // equal states: one vertex
          guide_queue_.push_back(path[s]);
        if (s + 1 == path.size()) break;
        const core::Vec delta = path[s + 1] - path[s];
        const int pieces = static_cast<int>(std::ceil(delta.norm() / spacing));
        for (int i = 1; i < pieces; ++i)
          guide_queue_.push_back(path[s] + delta * (static_cast<double>(i) / pieces));
      }
    }
  }

  /// Adds up to `count` queued guide points as vertices (the invalid ones are dropped).
  void insertGuideVertices(std::size_t count) {
    for (std::size_t n = 0; n < count && guide_next_ < guide_queue_.size(); ++n)
      graph_.addVertex(guide_queue_[guide_next_++]);
  }

  /// Largest distance between corresponding landmarks of two sets (+inf if their shapes differ).
  static double farthest(const core::Landmarks& a, const core::Landmarks& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols())
      return std::numeric_limits<double>::infinity();
    return a.cols() == 0 ? 0.0 : (a - b).colwise().norm().maxCoeff();
  }
  /// Largest distance between two forecasts' landmarks at any step, or between their prediction
  /// standard deviations (+inf if their shapes differ).
  static double farthest(const core::Forecast& a, const core::Forecast& b) {
    if (a.steps.size() != b.steps.size() || a.variance.rows() != b.variance.rows() ||
        a.variance.cols() != b.variance.cols())
      return std::numeric_limits<double>::infinity();
    double d = farthest(a.now, b.now);
    for (std::size_t s = 0; s < a.steps.size(); ++s)
      d = std::max(d, farthest(a.steps[s], b.steps[s]));
    if (a.variance.size() > 0)
      d = std::max(d, (a.variance.cwiseSqrt() - b.variance.cwiseSqrt()).cwiseAbs().maxCoeff());
    return d;
  }
  /// The forecast this cycle's costs are computed for: `f`, or, while every landmark and
  /// prediction deviation of `f` is within landmark_tolerance of the one the costs were last
  /// computed for, that one (PlannerSettings::landmark_tolerance).
  const core::Forecast& plannedForecast(const core::Forecast& f) {
    if (has_planned_ && settings_.landmark_tolerance > 0.0 &&
        farthest(f, planned_) <= settings_.landmark_tolerance)
      return planned_;
    planned_ = f;
    has_planned_ = true;
    return planned_;
  }

  /// The cycle's expansion: the per-cycle samples, and on a landmark move (farther than
  /// move_distance from where the last move left them) the guide vertices from the robot's
  /// `step` on and a burst of move samples spread over the following cycles.
  void expandForCycle(int step, const core::Landmarks& a, core::Rng& rng) {
    sampler_.update(a);
    expand(settings_.samples_per_cycle, rng, true);
    if (last_landmarks_.size() > 0 && farthest(last_landmarks_, a) > settings_.move_distance) {
      burst_left_ = settings_.move_samples;
      queueGuideVertices(step);
      last_landmarks_ = a;
    }
    insertGuideVertices(static_cast<std::size_t>(settings_.guide_vertices_per_cycle));
    if (burst_left_ > 0) {
      // Not past exploreLimit(): a landmark that keeps moving bursts again and again, and the
      // roadmap would outgrow what its arrays are reserved for.
      const std::size_t size = graph_.roadmap().vertexCount(), limit = exploreLimit();
      const int room =
          size < limit ? static_cast<int>(std::min<std::size_t>(limit - size, 1 << 30)) : 0;
      const int n = std::min({burst_left_, settings_.move_samples_per_cycle, room});
      if (n > 0) expand(n, rng, false);
      burst_left_ = n > 0 ? burst_left_ - n : 0;
    }
  }

  /// Joins the robot's configuration q to the roadmap for this cycle (with the committed
  /// motion's vertices near it, join_committed); returns its temporary vertex.
  core::VertexId joinRobot(const core::Vec& q) {
    joined_.clear();
    if (settings_.join_committed)
      for (const auto& [config, id] : committed_motion_)
        if (id && (config - q).norm() <= settings_.connection_radius &&
            std::find(joined_.begin(), joined_.end(), *id) == joined_.end())
          joined_.push_back(*id);
    checkedEnds(q, checked_);
    return graph_.joinTemporary(q, joined_, checked_);
  }

  /// The cycle's search from (start, step): to the best final vertex (best_final_goal), and when
  /// that finds nothing, to any vertex at the last step.
  core::SearchResult searchFrom(core::VertexId start, int step) {
    core::SearchQuery query;
    query.start = start;
    query.start_step = step;
    query.costs_volatile = costs_volatile_;
    core::SearchResult r;
    double best_final_cost = 0.0;
    if (settings_.best_final_goal) {
      query.goal = chooseGoal(start, step, best_final_cost);
      r = composition_.search(graph_, query, workspace_);
    }
    if (!r.found) {
      // The best final vertex is not reachable (or not asked for): any vertex at step S-1, but
      // with the best-final goal only if the plan ends nearly as well (otherwise the robot would
      // "finish" the task wherever the roadmap happens to end); then explore uniformly so that
      // the roadmap connects.
      const core::SearchResult first = r;
      query.goal.reset();
      r = composition_.search(graph_, query, workspace_);
      r.settled += first.settled;
      r.relaxed += first.relaxed;
      r.cost_evaluations += first.cost_evaluations;
      if (settings_.best_final_goal) {
        explore_left_ = settings_.explore_samples;
        core::CostCounter counter;
        if (r.found && graph_.vertexCost(r.path.back().vertex, graph_.states() - 1, counter) >
                           best_final_cost + settings_.final_cost_slack)
          r.found = false;
      }
    }
    return r;
  }

  /// The goal vertex of the best-final search (its final-state cost into best_final_cost), and
  /// the goal kept for the next cycle.
  core::VertexId chooseGoal(core::VertexId start, int step, double& best_final_cost) {
    core::VertexId goal = bestFinalVertex(start, best_final_cost);
    // The incremental search keeps its labels only for one goal: keep the previous goal while
    // it is within goal_hysteresis nats of the best (and the landmarks have not moved). Not
    // when the best is the robot's own configuration (the plan then ends where the robot
    // stands, as without hysteresis), nor in the last state: there the goal is where the trace
    // ends, and a new goal's labels cover only the final approach. Otherwise the robot can drive
    // past better end points to a kept vertex up to goal_hysteresis worse (where the final
    // state's cost is flat, ending farther from the goal than it had been).
    if (composition_.keep_goal && goal_ && goal_epoch_ == graph_.epoch() && goal != start &&
        step < graph_.states() - 1) {
      core::CostCounter counter;
      if (graph_.vertexCost(*goal_, graph_.states() - 1, counter) <=
          best_final_cost + settings_.goal_hysteresis)
        goal = *goal_;
    }
    goal_ = goal != start ? std::optional(goal) : std::nullopt;  // the robot's vertex goes
    goal_epoch_ = graph_.epoch();
    return goal;
  }

  /// The plan of a search result: its configurations (the robot's temporary vertex still joined)
  /// and steps.
  core::Plan planOf(const core::SearchResult& r) const {
    core::Plan plan;
    plan.found = r.found;
    plan.cost = r.cost;
    for (const core::PathPoint& p : r.path) {
      plan.q.push_back(graph_.roadmap().configuration(p.vertex));
      plan.step.push_back(p.step);
    }
    return plan;
  }

  /// Records a found path as the motion the robot is now committed to (join_committed), the
  /// robot's vertex `start` without a vertex id.
  void commitMotion(const core::SearchResult& r, core::VertexId start) {
    committed_motion_.clear();
    for (const core::PathPoint& p : r.path) {
      const std::optional<core::VertexId> id =
          p.vertex == start ? std::nullopt : std::optional(p.vertex);
      if (committed_motion_.empty() || committed_motion_.back().second != id)
        committed_motion_.emplace_back(graph_.roadmap().configuration(p.vertex), id);
    }
  }

  /// The cycle's search counters and roadmap size into `stats`.
  void recordCounts(const core::SearchResult& r, core::CycleStats& stats) const {
    stats.settled = static_cast<std::int64_t>(r.settled);
    stats.relaxed = static_cast<std::int64_t>(r.relaxed);
    stats.cost_evaluations = static_cast<std::int64_t>(r.cost_evaluations);
    stats.search_from_scratch = r.from_scratch;
    stats.roadmap_vertices = static_cast<std::int64_t>(graph_.roadmap().vertexCount());
    stats.roadmap_edges = static_cast<std::int64_t>(graph_.roadmap().edgeCount());
  }

  /// The regular vertices at the ends of the segment of the committed motion that q lies on
  /// (none when q is on none of them, e.g. after a plan that never moved). Every segment of a
  /// plan is a motion the search found valid (the first one leaves the hand-over point it was
  /// planned from), so q's motions to these ends are parts of a valid motion
  /// (Roadmap::joinTemporary's `checked`). The executor interpolates the same points, so q is on
  /// its segment up to rounding.
  void checkedEnds(const core::Vec& q, std::vector<core::VertexId>& out) const {
    out.clear();
    if (!settings_.join_committed) return;
    for (std::size_t i = 1; i < committed_motion_.size(); ++i) {
      const auto& [a, a_id] = committed_motion_[i - 1];
      const auto& [b, b_id] = committed_motion_[i];
      const core::Vec d = b - a;
      const double len2 = d.squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      if ((a + u * d - q).norm() > 1e-9 * (1.0 + std::sqrt(len2))) continue;
      for (const auto& id : {a_id, b_id})
        if (id) out.push_back(*id);
      return;
    }
  }

  /// argmin over roadmap vertices (the robot's temporary one included) of c_{S-1}(q_v).
  core::VertexId bestFinalVertex(core::VertexId fallback, double& best_cost) {
    core::CostCounter counter;
    const int last = graph_.states() - 1;
    core::VertexId best = fallback;
    best_cost = graph_.vertexCost(fallback, last, counter);
    for (std::size_t v = 0; v < graph_.roadmap().vertexCount(); ++v) {
      const double c = graph_.vertexCost(static_cast<core::VertexId>(v), last, counter);
      if (c < best_cost) best_cost = c, best = static_cast<core::VertexId>(v);
    }
    return best;
  }

  VariantSpec spec_;
  Composition composition_;
  std::unique_ptr<core::Environment> owned_env_;
  const core::Environment& env_;
  PlannerSettings settings_;
  core::CostedRoadmap graph_;
  S sampler_;
  core::SearchWorkspace workspace_;
  UniformSampler explorer_;         ///< exploration when the goal is unreachable
  core::Landmarks last_landmarks_;  ///< where the last move (or the start) left the landmarks
  core::Forecast planned_;          ///< what the cached costs are for (plannedForecast)
  bool has_planned_ = false;
  /// Whether this cycle's and the last cycle's re-evaluation changed the costs or a moved
  /// obstacle the edges' validity (SearchQuery::costs_volatile).
  bool new_costs_last_ = false, costs_volatile_ = false;
  int burst_left_ = 0;
  std::vector<core::Vec> guide_queue_;  ///< guide points still to insert (guide_vertices)
  std::size_t guide_next_ = 0;
  int explore_left_ = 0;
  std::optional<core::VertexId> goal_;  ///< the last cycle's goal vertex (incremental search)
  std::uint32_t goal_epoch_ = 0;
  /// The last found plan's motion (join_committed): its points in order (consecutive repeats
  /// dropped), each with its regular vertex (none: the robot's vertex of that cycle); this
  /// cycle's regular vertices of it within eps of the robot, and its checkedEnds.
  std::vector<std::pair<core::Vec, std::optional<core::VertexId>>> committed_motion_;
  std::vector<core::VertexId> joined_, checked_;
};

}  // namespace strm::variants
