#pragma once
// A planner variant: one choice per policy axis (docs/design.md §5–§7, Fig. 9), and the planner's
// numeric settings.
#include <string>
#include <vector>

#include "core/roadmap.hpp"
#include "variants/sampling/biased.hpp"
#include "variants/search/incremental_settings.hpp"

namespace strm::variants {

/// One choice per axis, by name. Valid names are listed by the registry (variants/registry.hpp).
struct VariantSpec {
  std::string name = "full";  ///< label in results
  /// dijkstra | bidijkstra | bidijkstra-par | biastar | incremental
  std::string search = "bidijkstra-par";
  std::string sampling = "biased";    ///< biased | uniform
  std::string view = "cartesian";     ///< cartesian | tensor | spatial-only
  std::string loop = "replan";        ///< replan | open-loop
  std::string collision = "checked";  ///< checked | ignored
  std::string validity = "eager";     ///< eager | lazy: when an edge's motion is checked
  /// reference | analytic: the collision checker the planner validates with (the scenario's
  /// reference library — FCL for Baxter, Box2D for nav2d — or its closed-form kernel)
  std::string backend = "reference";
  /// none | kalman | oracle: what a cycle plans for (the executor's; docs/design.md §17)
  std::string prediction = "none";
  /// static | all | lazy | cell-map: how edges keep up with moving obstacles (docs/design.md §18)
  std::string revalidation = "static";
  friend bool operator==(const VariantSpec&, const VariantSpec&) = default;
};

/// The planner's numeric settings (paper §IV; docs/design.md §4, §6).
struct PlannerSettings {
  int initial_samples = 2000;      ///< N0: valid samples in the initial roadmap
  int samples_per_cycle = 30;      ///< K: valid samples added every cycle
  double connection_radius = 1.0;  ///< eps, configuration units
  int quadrature_points = 5;       ///< Gauss-Legendre nodes per spatial edge
  int max_neighbors = 0;           ///< 0: all within eps; n: a new vertex's n nearest within eps
  /// radius (eps, the paper's) | k-nearest (connect_k) | k-nearest PRM* (core/roadmap.hpp)
  core::Connection connection = core::Connection::kRadius;
  int connect_k = 15;                ///< neighbours of a new vertex under the k-nearest rule, >= 1
  int max_attempts_per_sample = 50;  ///< rejection-sampling cap: attempts per wanted sample
  /// Where plans end: false = any roadmap vertex at step S-1 (a virtual sink, docs/design.md §3);
  /// true = the vertex with the lowest last-state cost c_{S-1}(q) (docs/design.md §3's "given
  /// configuration at step S-1", chosen afresh every cycle for the sensed landmarks), falling back
  /// to the sink when that vertex cannot be reached. With the sink, nothing rewards moving once the
  /// last state is entered, so the robot stops where it first enters it.
  bool best_final_goal = true;
  /// When the sensed landmarks move, this many extra valid samples are added around the new
  /// guiding path, at most `move_samples_per_cycle` per cycle (paper §IV-C: expansion matters most
  /// "when the environment changes dramatically"). Not limited by max_vertices.
  int move_samples = 0;
  int move_samples_per_cycle = 100;  ///< cap per cycle on the move burst above
  /// With best_final_goal: a fallback plan to any last-step vertex is accepted only if it ends at
  /// most this much (nats of c_{S-1}) above the best final vertex; otherwise the robot holds.
  double final_cost_slack = 10.0;
  /// Uniform samples added (move_samples_per_cycle per cycle, not capped by max_vertices) after a
  /// cycle in which the best final vertex was unreachable, until the roadmap holds max_vertices +
  /// move_samples + explore_samples vertices (what its arrays are reserved for).
  int explore_samples = 300;
  int max_vertices = 20000;  ///< expansion stops at this roadmap size (bounds cycle time)
  /// With a guiding path (biased sampling): at the start and when the sensed landmarks change,
  /// the guiding path itself joins the roadmap, its states' points and points between them at
  /// most eps/2 apart, the valid ones as vertices (not limited by max_vertices); after a change
  /// only the states from the robot's step on, at most guide_vertices_per_cycle per cycle. Our
  /// addition: the path is the biased mixture's modes, the cheapest configurations the task
  /// model knows for these landmarks, and a few thousand random draws around it in 7-D rarely
  /// land as close to the narrow parts of a task (the dump of the powder, Baxter) as the path.
  bool guide_vertices = false;
  /// With the `incremental` search only: the planner keeps the previous cycle's goal vertex while
  /// its last-state cost is within this many nats of the best final vertex and the landmarks have
  /// not moved, since a new goal resets the search's kept labels (a new best final vertex appears
  /// in about one cycle in seven on nav2d). Never when the best is the robot's own configuration,
  /// nor once the robot is in the last state (there the goal is where the trace ends). Other
  /// searches re-choose the goal every cycle.
  double goal_hysteresis = 1.0;
  /// The robot's vertex joins, besides its neighbours under the connection rule, the vertices of
  /// the last plan within eps of it, so that the plan made from a hand-over point on a plan edge
  /// can finish that edge. With max_neighbors, a point just past a vertex V on the edge V->X
  /// has V among its nearest but often not X; every plan from there would go back through V, and
  /// with short cycles the robot (Baxter, `fast`) could oscillate about V forever.
  bool join_committed = true;
  int guide_vertices_per_cycle = 20;
  /// A landmark "moves" (move_samples, guide vertices) when it is farther than this, m, from
  /// where the last move left it: a landmark that keeps moving then bursts once per this much
  /// travel rather than every cycle. 0: on any change (one jump is one move either way).
  double move_distance = 0.0;
  /// While every landmark of a cycle's forecast (and every prediction standard deviation) is
  /// within this, m, of the forecast the costs were last computed for, the planner keeps those
  /// costs (and its search's labels): a sensor dead band. The searches stay exact for the costs
  /// they are given; how far the plan may be from one for the current forecast is not bounded
  /// by it. 0: every change re-evaluates (the paper's).
  double landmark_tolerance = 0.0;
  /// m added to a moving obstacle's radius for the roadmap's edges under a revalidation policy
  /// (core::RoadmapSettings::obstacle_margin): how far it may move between a plan and the next.
  double obstacle_margin = 0.1;
  double cell_size = 0.25;  ///< m, the cell-map revalidation's grid
  /// m (core::RoadmapSettings::obstacle_tolerance): a sensed obstacle this near the ball the
  /// edges were judged against is not revisited.
  double obstacle_tolerance = 0.0;
  BiasedSamplingSettings biased;    ///< gamma and the guiding-path optimiser
  IncrementalSettings incremental;  ///< the `incremental` search's rebuild
};

}  // namespace strm::variants
