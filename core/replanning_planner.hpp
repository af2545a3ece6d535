#pragma once
// The planner as the closed-loop executor drives it: the one type-erased boundary between the
// experiment runner (which picks a variant by name at run time) and the statically composed
// policies in variants/.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/sensing.hpp"
#include "core/types.hpp"

namespace strm::core {

/// A plan: product-graph vertices (configuration, time step) from the robot's state to step S-1.
struct Plan {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();
  std::vector<Vec> q;     ///< configurations, q.front() = where the plan starts
  std::vector<int> step;  ///< time step of each point, non-decreasing, step.back() = S-1
};

/// What one replanning cycle did (paper Fig. 5). Times in milliseconds of wall clock.
struct CycleStats {
  double expand_ms = 0.0;      ///< sampling, validation and insertion of new roadmap vertices
  double reevaluate_ms = 0.0;  ///< landmark update: cost-cache invalidation, per-state forms
  double search_ms = 0.0;      ///< joining the robot's configuration and the graph search
  std::int64_t settled = 0;    ///< product vertices settled by the search
  std::int64_t relaxed = 0;    ///< product arcs relaxed
  std::int64_t cost_evaluations = 0;  ///< edge costs computed (cache misses)
  std::int64_t roadmap_vertices = 0;  ///< spatial roadmap size after expansion
  std::int64_t roadmap_edges = 0;
  bool search_from_scratch = false;  ///< SearchResult::from_scratch of the cycle's search
  /// Moving obstacles (docs/design.md §18): edges the revalidation policy re-checked or marked
  /// unknown at the cycle's start, and exact edge-against-obstacle tests in the whole cycle.
  std::int64_t edges_invalidated = 0;
  std::int64_t obstacle_checks = 0;
};

class ReplanningPlanner {
 public:
  virtual ~ReplanningPlanner() = default;
  /// Variant name, e.g. "full".
  virtual std::string name() const = 0;
  /// Number of task-model states S.
  virtual int states() const = 0;
  /// Builds the initial roadmap (N0 samples) for the first sensed landmarks; untimed set-up
  /// before execution starts.
  virtual void initialize(const Vec& start, const Landmarks& a, Rng& rng) = 0;
  /// One cycle: expand (K samples around the current guiding path), re-evaluate for the
  /// forecast `f` (the sensed landmarks, or a prediction per task step: core/sensing.hpp), and
  /// search from (q, step). A plan that does not exist is `found = false`, not an error.
  virtual Plan replan(const Vec& q, int step, const Forecast& f, Rng& rng, CycleStats& stats) = 0;
  /// The spatial roadmap's vertices and edges (for pictures); may be empty.
  /// The current guiding trajectory (one configuration per state), if the sampler has one.
  virtual std::vector<Vec> guidingPath() const { return {}; }
  virtual void roadmapSnapshot(std::vector<Vec>& vertices,
                               std::vector<std::pair<int, int>>& edges) const = 0;
};

}  // namespace strm::core
