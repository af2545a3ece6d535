#pragma once
// The spatial roadmap (paper §IV-A, docs/design.md §4): a PRM with a fixed connection radius eps
// that grows incrementally and never needs rebuilding. Against the static obstacles every motion
// is validated at most once, through the Environment: at insertion (eager, the paper's PRM) or
// when a search first asks for the edge's cost (lazy; docs/design.md §14), the answer memoised for
// the roadmap's life. Moving obstacles (docs/design.md §18) make a second, revisable judgement per
// edge, kept up by the revalidation policy.
#include <atomic>
#include <cstdint>
#include <exception>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/detail/huge_pages.hpp"
#include "core/detail/prefetch.hpp"
#include "core/detail/worker.hpp"
#include "core/edge_cost.hpp"
#include "core/environment.hpp"
#include "core/nearest.hpp"
#include "core/types.hpp"

namespace strm::core {

using VertexId = std::uint32_t;  ///< index of a spatial roadmap vertex, dense from 0
using EdgeId = std::uint32_t;    ///< index of an (undirected) spatial edge, dense from 0

/// When a new edge's motion is validated (a policy axis; docs/design.md §14).
enum class EdgeValidity {
  kEager,  ///< at insertion: only valid motions become edges (the paper's PRM)
  kLazy,   ///< every pair within eps becomes an edge of unknown validity, checked once when a
           ///< search would first lower a label through it (Roadmap::edgeValid, core::ArcCost),
           ///< then remembered
};

/// How edges keep up with moving obstacles (the revalidation axis; docs/design.md §18). Validity
/// depends on q alone, so one judgement of an edge serves every task step of the product graph.
enum class Revalidation {
  kStatic,  ///< moving obstacles ignored: edges checked once, the world taken as still (the
            ///< paper's assumption)
  kAll,     ///< each update re-checks at once every edge whose swept box meets the box swept by
            ///< a moved obstacle (found by a scan of every edge)
  kLazy,    ///< each update marks those edges (found by the same scan) unknown; a search that
            ///< asks for one re-checks it then
  /// a workspace grid maps each cell to the edges whose swept box touches it, built as edges
  /// are added; an update marks unknown the edges of the cells a moved obstacle swept, without
  /// a scan of every edge (a dynamic roadmap: Leven & Hutchinson, IJRR 2002)
  kCellMap,
};

/// Which existing vertices a new vertex is joined to (a planner setting; docs/design.md §4).
enum class Connection {
  kRadius,    ///< every vertex within eps (at most max_neighbors of them): the paper's PRM
  kKNearest,  ///< its connect_k nearest vertices, at any distance (k-nearest PRM)
  /// its k(n) = ceil(e (1 + 1/d) ln n) nearest of the n vertices so far, at any distance:
  /// k-nearest PRM* (Karaman & Frazzoli, IJRR 2011, §3.3), which connects a uniform roadmap
  /// without knowing the free space's volume
  kPrmStar,
};

/// Settings of the spatial roadmap.
struct RoadmapSettings {
  double connection_radius =
      0.1;                     ///< eps: connect pairs with |q_i - q_j| <= eps (config units), > 0
  bool check_validity = true;  ///< false: never ask isStateValid / isMotionValid (ablation aid)
  int quadrature_points = 5;   ///< Gauss–Legendre nodes per spatial edge (cost moments), 1..32
  /// 0: connect to every neighbour within eps (the paper's PRM). n > 0: a new vertex connects to
  /// at most its n nearest neighbours within eps (older vertices may end with more), which bounds
  /// motion checks and arcs where biased samples crowd together.
  int max_neighbors = 0;
  EdgeValidity validity = EdgeValidity::kEager;       ///< when edges are validated
  Connection connection = Connection::kRadius;        ///< which vertices a new vertex is joined to
  int connect_k = 15;                                 ///< k of Connection::kKNearest, >= 1
  Revalidation revalidation = Revalidation::kStatic;  ///< how edges follow moving obstacles
  /// m added to every moving obstacle's radius (for the robot's own edges, joined each cycle,
  /// less where the robot is already inside the margin: at least the true radius, at most its
  /// distance, so that it may move away but no nearer).
  double obstacle_margin = 0.0;
  double cell_size = 0.25;  ///< m, side of kCellMap's cells, > 0
  /// m, at most obstacle_margin: an obstacle whose sensed centre is within this of the one the
  /// edges were last judged against is not revisited (they keep clear of it by at least
  /// obstacle_margin - obstacle_tolerance). 0: every change is revisited.
  double obstacle_tolerance = 0.0;
};

/// The vertices a new vertex joins when the roadmap holds n: k(n) of Connection::kPrmStar in
/// dimension d, at least 1.
int prmStarNeighbors(std::size_t n, int d);

/// One direction of an edge as seen from a vertex.
struct RoadmapArc {
  VertexId to;
  EdgeId edge;
};

/// An undirected straight edge.
struct RoadmapEdge {
  VertexId a, b;
  double length;  ///< |q_b - q_a|, configuration units
};

/// Fixed-radius PRM over an Environment. Stores per vertex q and the lifted x = [q; p(q)] (and its
/// packed moments), per edge its length and packed quadrature moments of x along the segment
/// (core/edge_cost.hpp), all computed once at insertion.
///
/// A *temporary* vertex (the robot's current configuration, docs/design.md §4) can be joined each
/// cycle with validated edges to its neighbours within eps and removed again; it is always the last
/// vertex and its edges the last edges. Adding a regular vertex while it exists is a logic error.
/// Not thread-safe for mutation; const access is safe from several threads.
class Roadmap {
 public:
  Roadmap(const Environment& env, RoadmapSettings settings = {});
  ~Roadmap();

  /// Adds q as a vertex connected to every vertex within eps (up to max_neighbors; or to its
  /// nearest ones under the k-nearest connection rules) whose straight
  /// motion is valid (eager) or of unknown validity (lazy). Returns nothing (and adds nothing) if
  /// validity is checked and q is invalid.
  /// Throws std::logic_error if a temporary vertex exists, InputError on a wrong dimension.
  std::optional<VertexId> addVertex(const Vec& q);

  /// Joins q as the temporary vertex (never rejected: the robot is there; its motions to
  /// neighbours are still validated, under the same policy as other edges, and q itself is
  /// checked as one of their ends). It joins the vertices a new vertex would (its neighbours
  /// within eps up to max_neighbors, or its nearest ones) and, besides them, every vertex in
  /// `also` (at any distance; repeats and vertices already joined are skipped): the planner passes
  /// the vertices of the motion the robot is committed to, which the max_neighbors cap may leave
  /// out. The vertices in `checked` are joined too, and their motions to q are taken as valid
  /// without a check: the planner passes the ends of the checked motion the robot is on (a part
  /// of a valid motion is valid), so that a robot whose own configuration fails the check (a
  /// point between the samples at which its motion was checked, inside the planning margin) can
  /// still finish its motion rather than be left with no valid edge. Throws std::logic_error if
  /// one already exists, InputError on an unknown id in `also` or `checked`.
  VertexId joinTemporary(const Vec& q, std::span<const VertexId> also = {},
                         std::span<const VertexId> checked = {});
  /// Removes the temporary vertex and its edges (no-op if there is none).
  void removeTemporary();
  std::optional<VertexId> temporaryVertex() const { return temporary_; }

  std::size_t vertexCount() const { return configs_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }
  /// Room for this many vertices and edges without reallocating (the edge moments are ~0.5 kB per
  /// edge in 7-D: growing them by doubling mid-run costs one cycle hundreds of milliseconds).
  void reserve(std::size_t vertices, std::size_t edges);
  /// Insertions so far that grew the vertex or the edge arrays (diagnostics: reserve() avoids
  /// them; each copies the arrays and pauses pipelined moments).
  std::uint64_t reallocations() const { return reallocations_; }
  /// Leaves the moments of the edges inserted from now on uncomputed (zero) until
  /// computeDeferredMoments(), which shares them between the calling thread and `worker`: an
  /// initial roadmap's edges on both cores (Baxter: 60 k edges, an FK per quadrature node each,
  /// most of its build). Nothing may read those edges' moments (ask their costs) in between.
  /// With `pipeline`, that worker starts on them at once, in edge order, while the caller goes on
  /// inserting (the build's sampling, nearest-neighbour queries and insertion are serial, and
  /// left the second core idle). It reads only edges whose insertion has finished; an insertion
  /// that would reallocate what it reads (configurations, edges, moments) pauses
  /// it until that insertion is done, and reserve() until it has reserved. The worker must stay
  /// idle otherwise until computeDeferredMoments(), which does what is left.
  void deferMoments(detail::Worker* pipeline = nullptr);
  /// Computes the deferred moments (the values insertion would have, bit for bit), the second
  /// half of the edges on `worker` if given, and ends the deferral.
  void computeDeferredMoments(detail::Worker* worker = nullptr);

  const Vec& configuration(VertexId v) const { return configs_[v]; }
  /// x = [q; p(q)], size d + k.
  const Vec& lifted(VertexId v) const { return lifted_[v]; }
  std::span<const RoadmapArc> arcs(VertexId v) const { return adjacency_[v]; }
  /// Hints that arcs(v) will be read soon: `list` false starts loading where v's arcs are kept,
  /// true (reads that, so best after a `false` hint) starts loading the arcs themselves.
  void prefetchArcs(VertexId v, bool list) const {
    if (!list) return detail::prefetch(&adjacency_[v]);
    const std::vector<RoadmapArc>& a = adjacency_[v];
    if (a.empty()) return;
    const char* first = reinterpret_cast<const char*>(a.data());
    const char* last = reinterpret_cast<const char*>(a.data() + a.size()) - 1;
    detail::prefetch(first);
    if ((reinterpret_cast<std::uintptr_t>(last) >> 6) !=
        (reinterpret_cast<std::uintptr_t>(first) >> 6))
      detail::prefetch(first + 64);
  }
  const RoadmapEdge& edge(EdgeId e) const { return edges_[e]; }
  /// Whether edge e's motion is valid (always true when validity is not checked). Under the lazy
  /// policy the first call checks it through the Environment and remembers the answer; safe to
  /// call from several threads at once (two may check the same edge; both store the same answer).
  /// Under a revalidation policy an edge is valid only if it also keeps clear of the moving
  /// obstacles of the last setMovingObstacles(); an edge that policy marked unknown is re-checked
  /// against them (not against the static obstacles again) on the first call.
  bool edgeValid(EdgeId e) const {
    const std::uint8_t state =
        std::atomic_ref<std::uint8_t>(edge_state_[e]).load(std::memory_order_acquire);
    if (state == kValid) [[likely]]
      return true;
    if (state == kInvalid || state == kBlocked) return false;
    return checkEdge(e);
  }
  /// Whether edge e's validity is known yet (always, under the eager policy without moving
  /// obstacles).
  bool edgeChecked(EdgeId e) const {
    const std::uint8_t state =
        std::atomic_ref<std::uint8_t>(edge_state_[e]).load(std::memory_order_acquire);
    return state != kUnknown && state != kRecheck;
  }

  /// The moving obstacles as now sensed (docs/design.md §18). Under kStatic: ignored. Otherwise
  /// an obstacle whose centre is within obstacle_tolerance of the ball the edges were judged
  /// against (same radius) keeps that ball, and every other obstacle whose ball differs from the
  /// last call's (a new one, a gone one) has swept
  /// the box holding its old and new balls (grown by obstacle_margin); the edges whose swept
  /// box meets one are re-checked at once (kAll) or marked unknown (kLazy, kCellMap), and
  /// validityEpoch() advances. Returns how many edges were re-checked or marked. Call it with
  /// no temporary vertex; not concurrently with queries.
  std::size_t setMovingObstacles(const Balls& balls);
  /// Advances whenever a setMovingObstacles() may have changed some edge's validity: labels a
  /// search keeps across cycles (the incremental search) are stale under another epoch.
  std::uint32_t validityEpoch() const { return validity_epoch_; }
  /// An edge the update that made validityEpoch() re-checked or marked, and what was known of
  /// it just before. A search that keeps labels repairs them from these: a formerly valid edge
  /// may now be blocked (a cost increase), a blocked one may now be free (a decrease); one still
  /// to be re-checked was never asked for since its last mark, so no label went through it and
  /// a search asks for it (and checks it) before it would use it, as before.
  enum class Before : std::uint8_t { kValid, kBlocked, kUnchecked };
  struct ValidityChange {
    EdgeId edge;
    Before before;
  };
  std::span<const ValidityChange> lastValidityChanges() const { return changes_; }
  /// Exact edge-against-moving-obstacle tests so far (the policy's cost; all threads).
  std::uint64_t obstacleChecks() const { return obstacle_checks_.load(std::memory_order_relaxed); }
  /// kCellMap: (cell, edge) entries and cells in use, and the bytes the map holds (its entries,
  /// buckets and nodes, estimated from their sizes).
  std::size_t cellEntries() const { return cell_entries_; }
  std::size_t cellCount() const { return cells_.size(); }
  std::size_t cellMapBytes() const;

  /// Packed moments (core/edge_cost.hpp) of x along edge e, momentSize() doubles.
  const double* edgeMoments(EdgeId e) const { return &edge_moments_[std::size_t(e) * stride_]; }
  /// Packed moments of the single point x_v (weight 1), so c_s(q_v) uses the same evaluator.
  const double* vertexMoments(VertexId v) const {
    return &vertex_moments_[std::size_t(v) * stride_];
  }
  int momentSize() const { return stride_; }

  /// Ids of the (non-temporary) vertices within r of q.
  std::vector<VertexId> near(const Vec& q, double r) const;
  /// A closest non-temporary vertex, or nothing if the roadmap is empty.
  std::optional<VertexId> nearest(const Vec& q) const { return tree_.nearest(q); }

  const Environment& environment() const { return *env_; }
  const RoadmapSettings& settings() const { return settings_; }
  const QuadratureRule& quadrature() const { return rule_; }
  /// Number of motion checks so far (each edge is checked at most once; all threads).
  std::uint64_t motionChecks() const { return motion_checks_.load(std::memory_order_relaxed); }

 private:
  // kBlocked: valid against the static obstacles, not clear of a moving one; kRecheck: valid
  // against the static obstacles, to be checked against the moving ones.
  static constexpr std::uint8_t kUnknown = 0, kValid = 1, kInvalid = 2, kBlocked = 3, kRecheck = 4;
  bool revalidates() const { return settings_.revalidation != Revalidation::kStatic; }
  /// Whether edge e keeps clear of every moving obstacle whose box meets its swept box (each
  /// exact test counted in obstacle_checks_).
  bool clearOfBalls(EdgeId e) const;
  /// The radii the temporary vertex at q checks its edges with (RoadmapSettings::obstacle_margin).
  void setOwnRadii(const Vec& q);
  std::vector<double> own_radii_;
  /// The swept box of edge e (2 pointDim doubles: lo then hi) into edge_boxes_ at insertion.
  void appendEdgeBox(EdgeId e);
  const double* edgeBox(EdgeId e) const { return &edge_boxes_[std::size_t(e) * 2 * k_]; }
  /// kCellMap: registers regular edge e in the cells its box touches (or, where the environment
  /// gives one, its finer cover's: right after appendEdgeBox(e)).
  void addToCells(EdgeId e);
  /// Calls f(cell key) for every cell the box [lo, hi] touches.
  template <class F>
  void forCells(const double* lo, const double* hi, F&& f) const;
  VertexId insert(const Vec& q, bool temporary, std::span<const VertexId> also = {},
                  std::span<const VertexId> checked = {});
  /// Checks a motion between vertex a and vertex b; only the temporary vertex's end is rechecked.
  bool motionValid(VertexId a, VertexId b) const;
  bool checkEdge(EdgeId e) const;

  const Environment* env_;
  RoadmapSettings settings_;
  QuadratureRule rule_;
  int stride_;
  KdTree tree_;
  std::vector<Vec> configs_, lifted_;
  std::vector<std::vector<RoadmapArc>> adjacency_;
  std::vector<RoadmapEdge> edges_;
  mutable std::vector<std::uint8_t> edge_state_;  ///< kUnknown / kValid / kInvalid, per edge
  // Tens of MB on Baxter, written once per edge as the roadmap grows: huge pages where available
  // cut the page faults of the build, which are most of its time outside collision checking.
  std::vector<double, detail::HugePageAllocator<double>> edge_moments_, vertex_moments_;
  std::optional<VertexId> temporary_;
  std::optional<EdgeId> deferred_from_;  ///< first edge whose moments are deferred, if any
  /// deferMoments(pipeline)'s job: the moments of edges [deferred_from_, published) as they come.
  void pipelineMoments();
  /// Hands that job to `worker`, from edge pipelined_ on.
  void startPipeline(detail::Worker& worker);
  /// Stops that job (if it runs) and waits for it; deferred_from_ then starts after what it did.
  void stopPipeline();
  /// stopPipeline() for a change that may move what the job reads; returns the job's worker
  /// (nullptr: none ran) for resumePipeline() once the change is done.
  detail::Worker* pausePipeline();
  void resumePipeline(detail::Worker* worker);
  detail::Worker* pipeline_ = nullptr;     ///< the worker running pipelineMoments()
  std::atomic<std::size_t> published_{0};  ///< edges whose insertion has finished
  std::atomic<std::size_t> pipelined_{0};  ///< edges [deferred_from_, pipelined_) are done
  std::atomic<bool> stop_pipeline_{false};
  std::exception_ptr pipeline_failed_;  ///< the job's exception, rethrown by the next call
  mutable std::atomic<std::uint64_t> motion_checks_{0};
  // Moving obstacles (revalidation): the last sensed balls, their boxes grown by the margin
  // (2 k each), each edge's swept box (2 k each; +-inf where the environment cannot bound it),
  // kCellMap's cells (key: packed cell coordinates) with the edges of unbounded boxes apart.
  int k_ = 0;
  Balls balls_;
  std::vector<double> ball_boxes_;
  std::vector<double> edge_boxes_;
  std::unordered_map<std::uint64_t, std::vector<EdgeId>> cells_;
  std::vector<EdgeId> unbounded_edges_;
  std::vector<double> cover_;        ///< the last appendEdgeBox's Environment::sweptCover
  std::vector<std::uint64_t> keys_;  ///< addToCells' scratch
  std::size_t cell_entries_ = 0;
  std::vector<std::uint32_t> stamp_;  ///< per edge: the update that last took it (dedupe)
  std::uint32_t update_ = 0;
  std::uint32_t validity_epoch_ = 0;
  std::vector<ValidityChange> changes_;  ///< lastValidityChanges()
  mutable std::atomic<std::uint64_t> obstacle_checks_{0};
  std::uint64_t reallocations_ = 0;
  std::vector<std::uint32_t> scratch_;
};

}  // namespace strm::core
