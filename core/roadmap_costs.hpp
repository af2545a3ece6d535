#pragma once
// The spatial roadmap together with its lazily evaluated, epoch-cached task costs (paper §IV-B,
// §IV-C "re-evaluation"; docs/design.md §3, §5). Product views (variants/view/) read costs from
// here.
#include <atomic>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "core/detail/prefetch.hpp"
#include "core/detail/worker.hpp"
#include "core/detail/zeroed_array.hpp"
#include "core/edge_cost.hpp"
#include "core/environment.hpp"
#include "core/roadmap.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"

namespace strm::core {

/// Counts cost evaluations (cache misses) of one search direction. Not shared between threads.
struct CostCounter {
  std::uint64_t evaluations = 0;  ///< vertex costs c_s(q) and edge line integrals computed
};

/// A Roadmap plus the learned task costs of its product graphs for the current landmarks.
///
/// Costs are computed on first request and cached per (edge, s) and (vertex, s), seven ids to a
/// cache line stamped with the landmark epoch; setLandmarks() bumps the epoch when (and only when)
/// a landmark that the features use moved, which invalidates every cached cost in O(1). Cached
/// entries are read and written with atomics (acquire/release on the stamp, relaxed on the
/// values), so any number of threads may query costs concurrently; structural changes
/// (add/join/remove vertices) and setLandmarks must not run concurrently with queries. Every
/// structural change goes through this class so cache slots stay in step with edge and vertex ids.
class CostedRoadmap {
 public:
  /// Throws InputError if the model's feature dimensions do not match the environment.
  CostedRoadmap(const Environment& env, const TaskModel& model, RoadmapSettings settings = {});

  // ---- structure (Roadmap semantics; see core/roadmap.hpp)
  std::optional<VertexId> addVertex(const Vec& q);
  VertexId joinTemporary(const Vec& q, std::span<const VertexId> also = {},
                         std::span<const VertexId> checked = {});
  void removeTemporary();
  /// Room for this many vertices and edges (structure and cost caches) without reallocating.
  void reserve(std::size_t vertices, std::size_t edges);
  /// Roadmap::deferMoments / computeDeferredMoments: no cost of an edge added in between may be
  /// asked before the moments are computed.
  void deferMoments(detail::Worker* pipeline = nullptr) { roadmap_.deferMoments(pipeline); }
  void computeDeferredMoments(detail::Worker* worker = nullptr) {
    roadmap_.computeDeferredMoments(worker);
  }
  const Roadmap& roadmap() const { return roadmap_; }
  /// Roadmap::setMovingObstacles (edge validity only: no cost changes).
  std::size_t setMovingObstacles(const Balls& balls) { return roadmap_.setMovingObstacles(balls); }
  const TaskModel& model() const { return *model_; }
  int states() const { return states_; }

  // ---- landmarks
  /// Sets the landmarks costs are computed for: a sensed set (k x L) for every step, or a
  /// forecast with a set and a prediction variance per step (StateQuadratics::setLandmarks).
  /// Returns true if cached costs were invalidated (the first call, or anything the features use
  /// changed). The learned keep-out is judged against `f.now`. Throws InputError on a bad
  /// annotation.
  bool setLandmarks(const Forecast& f);
  bool hasLandmarks() const { return has_landmarks_; }
  const Landmarks& landmarks() const { return landmarks_; }
  /// Landmark epoch: costs cached under another epoch are stale.
  std::uint32_t epoch() const { return epoch_; }

  // ---- lazy costs (thread-safe; each miss adds one to `counter`). The hit path is forced inline:
  // the searches ask once per relaxed arc, and out of line it would be a call per arc.
  /// c_s(q_v) >= 0.
  [[gnu::always_inline]] double vertexCost(VertexId v, int s, CostCounter& counter) const {
    Line& line = vertex_lines_[lineIndex(v, s)];
    double c;
    if (hit(line, v % kPerLine, c)) [[likely]]
      return c;
    return fillVertex(line, v, s, counter);
  }
  /// w_s |q_b - q_a| integral_0^1 c_s(q(t)) dt >= 0 (by the moments fast path); +inf when the
  /// edge's motion is invalid (under lazy validity, the first request checks it).
  [[gnu::always_inline]] double lineIntegral(EdgeId e, int s, CostCounter& counter) const {
    if (!roadmap_.edgeValid(e)) return std::numeric_limits<double>::infinity();
    return lineIntegralUnchecked(e, s, counter);
  }
  /// The line integral edge e has if its motion is valid, without checking that (a search
  /// that compares it first checks only the edges that would improve a label: ArcCost).
  [[gnu::always_inline]] double lineIntegralUnchecked(EdgeId e, int s, CostCounter& counter) const {
    Line& line = edge_lines_[lineIndex(e, s)];
    double c;
    if (hit(line, e % kPerLine, c)) [[likely]]
      return c;
    return fillEdge(line, e, s, counter);
  }
  /// Spatial edge (q_a, s) <-> (q_b, s): line integral - log a_ss (symmetric in direction).
  [[gnu::always_inline]] double spatialCost(EdgeId e, int s, CostCounter& counter) const {
    return lineIntegral(e, s, counter) + stay_cost_[s];
  }
  /// spatialCost if edge e's motion is valid, without checking it.
  [[gnu::always_inline]] double spatialCostUnchecked(EdgeId e, int s, CostCounter& counter) const {
    return lineIntegralUnchecked(e, s, counter) + stay_cost_[s];
  }
  /// spatialCostUnchecked(e, s) if it is cached: true and the cost, else false (nothing computed
  /// or counted). A search reads every arc's cost this way before it knows whether the arc can
  /// improve its target, which takes the branch on that out of the warm arc loop.
  [[gnu::always_inline]] bool cachedSpatialCost(EdgeId e, int s, double& cost) const {
    if (!hit(edge_lines_[lineIndex(e, s)], e % kPerLine, cost)) return false;
    cost += stay_cost_[s];
    return true;
  }
  /// temporalCost(v, s) if it is cached (as cachedSpatialCost).
  [[gnu::always_inline]] bool cachedTemporalCost(VertexId v, int s, double& cost) const {
    if (!hit(vertex_lines_[lineIndex(v, s + 1)], v % kPerLine, cost)) return false;
    cost += advance_cost_[s];
    return true;
  }
  /// Whether edge e's motion is valid (Roadmap::edgeValid: checked on first need, remembered).
  bool edgeValid(EdgeId e) const { return roadmap_.edgeValid(e); }
  /// Temporal edge (q_v, s) -> (q_v, s+1), s + 1 < S: c_{s+1}(q_v) - log a_{s,s+1}.
  [[gnu::always_inline]] double temporalCost(VertexId v, int s, CostCounter& counter) const {
    return vertexCost(v, s + 1, counter) + advance_cost_[s];
  }
  /// argmin_s c_s(q_v) (smallest s on ties): the "temporal alignment" step of spatial-only views.
  int assignedStep(VertexId v, CostCounter& counter) const;

  /// Hints that lineIntegral(e, s) / vertexCost(v, s) will be asked soon (a search about to
  /// relax a vertex's arcs): starts loading the cache slot. No effect on any result.
  void prefetchLineIntegral(EdgeId e, int s) const {
    detail::prefetch(&edge_lines_[lineIndex(e, s)]);
  }
  void prefetchVertexCost(VertexId v, int s) const {
    detail::prefetch(&vertex_lines_[lineIndex(v, s)]);
  }

  /// Batch re-evaluation: computes every cost of the roadmap as it stands (each edge's line
  /// integral and each vertex's cost at every step) into the cache under the current epoch, the
  /// values the lazy path would compute, bit for bit. An edge's validity is not checked (its cost
  /// does not depend on it). Vectorised over the steps and streamed edge by edge, an entry costs
  /// a few ns against tens for a lazy miss (which waits on its moments and its slot); it pays
  /// when a search would ask for a good share of all entries (a search from scratch after a
  /// landmark move). `worker`: fills the second half of the edges on that thread. Must not run
  /// concurrently with queries or structural changes.
  void evaluateAll(detail::Worker* worker = nullptr) const;
  /// Cache entries a batch fills: (edges + vertices) x states.
  std::size_t costEntries() const { return (edges_ + vertices_) * std::size_t(states_); }

  double stayCost(int s) const { return stay_cost_[s]; }
  double advanceCost(int s) const { return advance_cost_[s]; }

  // ---- uncached evaluation and diagnostics
  /// The moments fast path without the cache (benchmarks).
  double computeLineIntegral(EdgeId e, int s) const;
  double computeVertexCost(VertexId v, int s) const;
  /// The reference path (explicit phi at every quadrature node; re-runs p(q)).
  double directLineIntegral(EdgeId e, int s) const;
  /// Number of cached entries (vertex and edge) valid under the current epoch. O(size).
  std::size_t validCachedCosts() const;

 private:
  struct Slot {  // all-zero bytes = never computed (ZeroedArray)
    double value = 0.0;
    std::uint32_t epoch = 0;  ///< 0 = never computed; epochs start at 1
    std::uint32_t unused = 0;
  };
  /// The costs of kPerLine consecutive ids at one step, in one cache line: 9.1 bytes a cost
  /// against 16 for a stamped slot each, so a batch fill faults in fewer pages and a search
  /// keeps more costs in cache. All-zero bytes = never computed (epoch 0).
  static constexpr std::size_t kPerLine = 7;
  static constexpr double kNotComputed = -1.0;  ///< costs are >= 0 (or +inf), never NaN
  struct alignas(64) Line {
    std::uint32_t epoch = 0;  ///< values[i] >= 0 was computed under it; epochs start at 1
    std::uint32_t unused = 0;
    double values[kPerLine] = {};
  };
  static_assert(sizeof(Line) == 64);
  /// The lines of kTileIds consecutive ids at every step form a tile, stored together (step by
  /// step, kTileLines lines each), tile after tile in id order: the costs of the ids in use are a
  /// dense prefix of the array, which grows by appending tiles.
  static constexpr std::size_t kTileLines = 8;
  static constexpr std::size_t kTileIds = kTileLines * kPerLine;
  /// Index of the line that holds id's cost at step s (of edge_lines_ or vertex_lines_).
  [[gnu::always_inline]] std::size_t lineIndex(std::size_t id, int s) const {
    const std::size_t line = id / kPerLine;
    // The step's offset apart: a search's loop over one vertex's arcs (one step) hoists it.
    return std::size_t(s) * kTileLines + (line / kTileLines * tile_stride_ + line % kTileLines);
  }
  /// The cache's hit path (inlined into the searches' arc loops): true and the value if `slot`
  /// was computed under the current epoch.
  [[gnu::always_inline]] bool hit(Slot& slot, double& value) const {
    if (std::atomic_ref<std::uint32_t>(slot.epoch).load(std::memory_order_acquire) != epoch_)
      return false;
    value = std::atomic_ref<double>(slot.value).load(std::memory_order_relaxed);
    return true;
  }
  [[gnu::always_inline]] bool hit(Line& line, std::size_t i, double& value) const {
    if (std::atomic_ref<std::uint32_t>(line.epoch).load(std::memory_order_acquire) != epoch_)
      return false;
    value = std::atomic_ref<double>(line.values[i]).load(std::memory_order_relaxed);
    return value >= 0.0;
  }
  /// The miss path, kept out of line: computes, stores and counts.
  [[gnu::noinline]] double fillEdge(Line& line, EdgeId e, int s, CostCounter& counter) const {
    return fill(line, e % kPerLine, computeLineIntegral(e, s), counter);
  }
  [[gnu::noinline]] double fillVertex(Line& line, VertexId v, int s, CostCounter& counter) const {
    return fill(line, v % kPerLine, computeVertexCost(v, s), counter);
  }
  double fill(Slot& slot, double v, CostCounter& counter) const {
    ++counter.evaluations;
    // Structural changes (the only readers) never run concurrently with queries: relaxed suffices.
    if (!filled_.load(std::memory_order_relaxed)) filled_.store(true, std::memory_order_relaxed);
    // Two threads may compute the same entry; both store the same bits. The release on the stamp
    // publishes the value to any reader that acquires the stamp.
    std::atomic_ref<double>(slot.value).store(v, std::memory_order_relaxed);
    std::atomic_ref<std::uint32_t>(slot.epoch).store(epoch_, std::memory_order_release);
    return v;
  }
  /// A line stamped with an older epoch is first reset: its other values to kNotComputed, then
  /// the stamp (release), so a reader that acquires the new stamp never sees an old value. Two
  /// threads may reset one line at once; the later reset can then overwrite a value just stored
  /// with kNotComputed, which costs a recomputation, never a wrong cost.
  double fill(Line& line, std::size_t i, double v, CostCounter& counter) const {
    ++counter.evaluations;
    if (!filled_.load(std::memory_order_relaxed)) filled_.store(true, std::memory_order_relaxed);
    std::atomic_ref<std::uint32_t> stamp(line.epoch);
    if (stamp.load(std::memory_order_acquire) != epoch_) {
      for (double& x : line.values)
        std::atomic_ref<double>(x).store(kNotComputed, std::memory_order_relaxed);
      std::atomic_ref<double>(line.values[i]).store(v, std::memory_order_relaxed);
      stamp.store(epoch_, std::memory_order_release);
    } else {
      std::atomic_ref<double>(line.values[i]).store(v, std::memory_order_relaxed);
    }
    return v;
  }
  void syncSlots();
  /// Grows the caches to hold edge_cap edge ids and vertex_cap vertex ids (multiples of
  /// kTileIds), keeping what they hold.
  void growTo(std::size_t edge_cap, std::size_t vertex_cap);
  /// evaluateAll's kernel over edge ids [lo, hi) (kEdges) or vertex ids [lo, hi), lo a multiple
  /// of kTileIds, a tile at a time; `buffer` holds kTileIds x states doubles.
  template <bool kEdges>
  void fillRange(std::size_t lo, std::size_t hi, double* buffer) const;
  /// True when the task-point chord a -> b comes inside a landmark's learned keep-out radius,
  /// the landmarks at `at` (the current ones, or a step's forecast).
  bool violatesClearance(VertexId a, VertexId b, const Landmarks& at) const;
  bool violatesClearance(VertexId a, VertexId b) const {
    return violatesClearance(a, b, landmarks_);
  }
  /// Of a forecast with per-step landmarks: whether a -> b at step s comes inside the keep-out of
  /// the landmarks forecast for s (where the landmark will be when the robot is there; the
  /// current ones are checked for every step by the cached forms below). False without them.
  bool stepViolatesClearance(VertexId a, VertexId b, int s) const {
    return !step_landmarks_.empty() &&
           violatesClearance(a, b, step_landmarks_[static_cast<std::size_t>(s)]);
  }
  /// violatesClearance of edge e / vertex v, cached per epoch: the answer is the same at every
  /// step, and recomputing it for each of the S steps would be a large part of a cost miss.
  bool edgeViolatesClearance(EdgeId e) const;
  bool vertexViolatesClearance(VertexId v) const;

  Roadmap roadmap_;
  const TaskModel* model_;
  int states_;
  StateQuadratics quadratics_;
  std::vector<double> stay_cost_, advance_cost_, spatial_weight_;
  Landmarks landmarks_;
  std::vector<Landmarks> step_landmarks_;  ///< a forecast's per-step landmarks (empty: none)
  Vec offset_;                             ///< b(a) of the current landmarks (of f.now)
  /// Of a forecast with per-step landmarks: b(a_s) of each step; with prediction variances: the
  /// used landmarks' columns of them (the values the costs depend on, compared for the epoch).
  std::vector<Vec> step_offsets_;
  Mat used_variance_;
  bool has_landmarks_ = false;
  std::uint32_t epoch_ = 1;
  // Tiled lines (lineIndex): the arcs of one vertex at one step (edge ids inserted together are
  // consecutive) share cache lines, and the ids in use fill a prefix of whole tiles, so a batch
  // fill or a search faults in only the pages of the roadmap as it stands (on huge pages:
  // zeroed_array.hpp). Capacities (in ids, a multiple of kTileIds) double (amortised O(1)).
  std::size_t edge_cap_ = 0, vertex_cap_ = 0, edges_ = 0, vertices_ = 0;
  std::size_t tile_stride_;  ///< lines per tile: states x kTileLines
  mutable detail::ZeroedArray<Line> edge_lines_, vertex_lines_;
  mutable detail::ZeroedArray<Slot> assign_slots_;
  /// One row each (value 1: violates): the clearance answers of edges and vertices.
  mutable detail::ZeroedArray<Slot> edge_clear_slots_, vertex_clear_slots_;
  /// False while no slot was ever filled (all zero bytes): growing the slots then copies nothing.
  mutable std::atomic<bool> filled_{false};
};

}  // namespace strm::core
