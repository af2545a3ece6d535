#include "core/roadmap_costs.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace strm::core {

CostedRoadmap::CostedRoadmap(const Environment& env, const TaskModel& model,
                             RoadmapSettings settings)
    : roadmap_(env, settings), model_(&model), states_(model.states()) {
  const FeatureSpec& f = model.features();
  if (f.config_dim != env.dim() || f.point_dim != env.pointDim())
    throw InputError("roadmap: the task model's config_dim/point_dim (" +
                     std::to_string(f.config_dim) + ", " + std::to_string(f.point_dim) +
                     ") do not match the environment (" + std::to_string(env.dim()) + ", " +
                     std::to_string(env.pointDim()) + ")");
  if (states_ < 1) throw InputError("roadmap: the task model has no states");
  if (env.pointDim() > 8)  // violatesClearance keeps task points on the stack
    throw InputError("roadmap: task points have at most 8 coordinates, not " +
                     std::to_string(env.pointDim()));
  quadratics_ = StateQuadratics(model);
  for (int s = 0; s < states_; ++s) {
    stay_cost_.push_back(model.stayCost(s));
    advance_cost_.push_back(model.advanceCost(s));
    spatial_weight_.push_back(model.spatialWeight(s));
  }
}

namespace {
/// Re-lays `slots` (rows of `cap` per step, the first `used` of each row in use) with rows of
/// `fresh` >= used; the new tail of every row is zero (never computed).
/// `any` false: no slot was ever filled, so all are zero and nothing is copied (the initial build
/// grows the arrays several times before any search; copying their zeros faulted in every page).
template <class Slots>
void relayout(Slots& slots, std::size_t rows, std::size_t& cap, std::size_t used, std::size_t fresh,
              bool any) {
  Slots grown(rows * fresh);
  for (std::size_t r = 0; r < rows && used > 0 && any; ++r)
    std::copy_n(slots.data() + r * cap, used, grown.data() + r * fresh);
  slots.swap(grown);
  cap = fresh;
}

/// Keeps `slots` (rows of `cap` per step) able to hold `count` ids; ids in [count, old) are reset
/// so a reused id (after removing the temporary vertex) never sees a stale stamp.
template <class Slots>
void fitSlots(Slots& slots, std::size_t rows, std::size_t& cap, std::size_t& old, std::size_t count,
              bool any) {
  if (count > cap)
    relayout(slots, rows, cap, old, std::max({count, 2 * cap, std::size_t{1024}}), any);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t i = count; i < old; ++i) slots[r * cap + i] = {};
  old = count;
}
}  // namespace

void CostedRoadmap::syncSlots() {
  const auto S = static_cast<std::size_t>(states_);
  const bool any = filled_.load(std::memory_order_relaxed);
  std::size_t ecap = edge_cap_, eold = edges_;
  fitSlots(edge_slots_, S, edge_cap_, edges_, roadmap_.edgeCount(), any);
  fitSlots(edge_clear_slots_, 1, ecap, eold, roadmap_.edgeCount(), any);
  std::size_t vcap = vertex_cap_, vold = vertices_;
  fitSlots(vertex_slots_, S, vertex_cap_, vertices_, roadmap_.vertexCount(), any);
  std::size_t vcap2 = vcap, vold2 = vold;
  fitSlots(assign_slots_, 1, vcap, vold, roadmap_.vertexCount(), any);
  fitSlots(vertex_clear_slots_, 1, vcap2, vold2, roadmap_.vertexCount(), any);
}

void CostedRoadmap::reserve(std::size_t vertices, std::size_t edges) {
  roadmap_.reserve(vertices, edges);
  const auto S = static_cast<std::size_t>(states_);
  const bool any = filled_.load(std::memory_order_relaxed);
  if (edges > edge_cap_) {
    std::size_t ecap = edge_cap_;
    relayout(edge_slots_, S, edge_cap_, edges_, edges, any);
    relayout(edge_clear_slots_, 1, ecap, edges_, edges, any);
  }
  if (vertices > vertex_cap_) {
    std::size_t vcap = vertex_cap_, vcap2 = vertex_cap_;
    relayout(vertex_slots_, S, vertex_cap_, vertices_, vertices, any);
    relayout(assign_slots_, 1, vcap, vertices_, vertices, any);
    relayout(vertex_clear_slots_, 1, vcap2, vertices_, vertices, any);
  }
}

std::optional<VertexId> CostedRoadmap::addVertex(const Vec& q) {
  auto v = roadmap_.addVertex(q);
  syncSlots();
  return v;
}

VertexId CostedRoadmap::joinTemporary(const Vec& q, std::span<const VertexId> also,
                                      std::span<const VertexId> checked) {
  const VertexId v = roadmap_.joinTemporary(q, also, checked);
  syncSlots();
  return v;
}

void CostedRoadmap::removeTemporary() {
  roadmap_.removeTemporary();
  syncSlots();
}

bool CostedRoadmap::setLandmarks(const Landmarks& a) {
  const Vec b = model_->features().offset(a);  // validates
  landmarks_ = a;
  if (has_landmarks_ && b.size() == offset_.size() && b == offset_) return false;
  offset_ = b;
  quadratics_.setLandmarks(a);
  if (has_landmarks_) {
    if (++epoch_ == 0) {  // wrapped after 2^32 updates: clear every stamp once
      for (auto* slots :
           {&edge_slots_, &vertex_slots_, &assign_slots_, &edge_clear_slots_, &vertex_clear_slots_})
        slots->clear();
      epoch_ = 1;
    }
  }
  has_landmarks_ = true;
  return true;
}

bool CostedRoadmap::violatesClearance(VertexId a, VertexId b) const {
  // On the chord between the endpoints' task points: exact where p is affine in q (nav2d), an
  // approximation for an arm. Motions from the robot's own (temporary) vertex only may not go
  // deeper than the robot already is, so a robot that a jumping landmark has landed next to can
  // still move away.
  const auto t = roadmap_.temporaryVertex();
  const bool from_robot = t && (a == *t || b == *t);
  const int k = roadmap_.environment().pointDim();
  // Task points have at most 8 coordinates: stack vectors, no allocation per cost-cache miss.
  using Point = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;
  const Point pa = roadmap_.lifted(a).tail(k), pb = roadmap_.lifted(b).tail(k);
  const Point ab = pb - pa;
  const double len2 = ab.squaredNorm();
  for (int l = 0; l < landmarks_.cols(); ++l) {
    double r = model_->landmarkClearance(l);
    if (r <= 0.0) continue;
    const Point c = landmarks_.col(l);
    if (from_robot) r = std::min(r, (roadmap_.lifted(*t).tail(k) - c).norm() - 1e-9);
    if (a == b && from_robot) continue;
    const double u = len2 > 0.0 ? std::clamp((c - pa).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((pa + u * ab - c).squaredNorm() < r * r) return true;
  }
  return false;
}

bool CostedRoadmap::edgeViolatesClearance(EdgeId e) const {
  Slot& slot = edge_clear_slots_[e];
  double c;
  if (!hit(slot, c)) {
    CostCounter uncounted;  // part of the line integral's evaluation, not one of its own
    const RoadmapEdge& edge = roadmap_.edge(e);
    c = fill(slot, violatesClearance(edge.a, edge.b) ? 1.0 : 0.0, uncounted);
  }
  return c != 0.0;
}

bool CostedRoadmap::vertexViolatesClearance(VertexId v) const {
  Slot& slot = vertex_clear_slots_[v];
  double c;
  if (!hit(slot, c)) {
    CostCounter uncounted;
    c = fill(slot, violatesClearance(v, v) ? 1.0 : 0.0, uncounted);
  }
  return c != 0.0;
}

double CostedRoadmap::computeVertexCost(VertexId v, int s) const {
  if (!has_landmarks_) throw std::logic_error("CostedRoadmap: setLandmarks before asking costs");
  if (model_->hasLandmarkClearance() && vertexViolatesClearance(v))
    return std::numeric_limits<double>::infinity();
  return std::max(0.0, quadratics_.evaluate(s, roadmap_.vertexMoments(v)));
}

double CostedRoadmap::computeLineIntegral(EdgeId e, int s) const {
  if (!has_landmarks_) throw std::logic_error("CostedRoadmap: setLandmarks before asking costs");
  if (model_->hasLandmarkClearance() && edgeViolatesClearance(e))
    return std::numeric_limits<double>::infinity();
  // The mean of c_s over the segment is >= 0 exactly; clamp rounding below zero.
  const double mean = std::max(0.0, quadratics_.evaluate(s, roadmap_.edgeMoments(e)));
  return spatial_weight_[s] * roadmap_.edge(e).length * mean;
}

double CostedRoadmap::directLineIntegral(EdgeId e, int s) const {
  const RoadmapEdge& edge = roadmap_.edge(e);
  return referenceLineIntegral(*model_, roadmap_.environment(), roadmap_.configuration(edge.a),
                               roadmap_.configuration(edge.b), landmarks_, s,
                               roadmap_.quadrature());
}

namespace {
/// slot = {value, epoch}, bypassing the cache where the target has streaming stores: a batch
/// writes hundreds of MB that no search reads in order, and an ordinary store first reads each
/// line it writes. Callers end with streamingFence().
template <class Slot>
void storeStreaming(Slot& slot, double value, std::uint32_t epoch) {
#if defined(__SSE2__)
  static_assert(sizeof(Slot) == 16 && alignof(Slot) >= 8);
  if (reinterpret_cast<std::uintptr_t>(&slot) % 16 == 0) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    _mm_stream_si128(reinterpret_cast<__m128i*>(&slot),
                     _mm_set_epi64x(static_cast<long long>(epoch), static_cast<long long>(bits)));
    return;
  }
#endif
  slot = Slot{value, epoch, 0};
}
/// Faults in the pages of [first, first + count) in one system call where the kernel can
/// (MADV_POPULATE_WRITE, Linux 5.14), instead of one fault per page as the stores reach them;
/// the pages hold zero bytes until written either way. A hint: failure changes nothing.
template <class Slot>
void populate(Slot* first, std::size_t count) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  if (count == 0) return;
  const std::uintptr_t page = 4096;
  const auto lo = reinterpret_cast<std::uintptr_t>(first) / page * page;
  const auto hi = reinterpret_cast<std::uintptr_t>(first + count);
  ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE);
#else
  (void)first, (void)count;
#endif
}

void streamingFence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}
}  // namespace

void CostedRoadmap::evaluateAll(detail::Worker* worker) const {
  if (!has_landmarks_) throw std::logic_error("CostedRoadmap: setLandmarks before asking costs");
  const std::size_t S = static_cast<std::size_t>(states_);
  std::vector<double> buffers(2 * kFillBlock * S);  // allocated here: the worker's job never throws
  if (!filled_.load(std::memory_order_relaxed)) filled_.store(true, std::memory_order_relaxed);
  const std::size_t half = edges_ / 2;
  const bool split = worker != nullptr && half >= 16 * kFillBlock;
  if (split)
    worker->run([this, half, b = buffers.data() + kFillBlock * S] {
      fillRange<true>(half, edges_, b);
      streamingFence();
    });
  fillRange<true>(0, split ? half : edges_, buffers.data());
  fillRange<false>(0, vertices_, buffers.data());
  streamingFence();
  if (split) worker->wait();
}

namespace {
/// Fills ids [lo, hi) of `slots` (rows of `cap` per step) under `epoch`: compute(id, out) writes
/// id's cost at every step to out[0 .. states), a block of ids at a time into `buffer`, which is
/// then stored row by row (a block's slots are consecutive at every step).
template <class Slots, class Compute>
void fillRows(Slots& slots, std::size_t cap, std::size_t states, std::size_t lo, std::size_t hi,
              std::uint32_t epoch, std::size_t block, double* buffer, Compute&& compute) {
  for (std::size_t s = 0; s < states; ++s) populate(&slots[s * cap + lo], hi - lo);
  for (std::size_t first = lo; first < hi; first += block) {
    const std::size_t n = std::min(block, hi - first);
    for (std::size_t j = 0; j < n; ++j) compute(first + j, buffer + j * states);
    for (std::size_t s = 0; s < states; ++s) {
      auto* row = &slots[s * cap + first];
      for (std::size_t j = 0; j < n; ++j) storeStreaming(row[j], buffer[j * states + s], epoch);
    }
  }
}
}  // namespace

template <bool kEdges>
void CostedRoadmap::fillRange(std::size_t lo, std::size_t hi, double* buffer) const {
  const std::size_t S = static_cast<std::size_t>(states_);
  const bool clearance = model_->hasLandmarkClearance();
  // computeLineIntegral's (edges) or computeVertexCost's arithmetic, every step at once.
  fillRows(kEdges ? edge_slots_ : vertex_slots_, kEdges ? edge_cap_ : vertex_cap_, S, lo, hi,
           epoch_, kFillBlock, buffer, [&](std::size_t id, double* out) {
             const bool keep_out =
                 clearance && (kEdges ? edgeViolatesClearance(static_cast<EdgeId>(id))
                                      : vertexViolatesClearance(static_cast<VertexId>(id)));
             if (keep_out)
               return std::fill_n(out, S, std::numeric_limits<double>::infinity()), void();
             quadratics_.evaluateAll(kEdges ? roadmap_.edgeMoments(static_cast<EdgeId>(id))
                                            : roadmap_.vertexMoments(static_cast<VertexId>(id)),
                                     out);
             if constexpr (kEdges) {
               const double length = roadmap_.edge(static_cast<EdgeId>(id)).length;
               for (std::size_t s = 0; s < S; ++s)
                 out[s] = spatial_weight_[s] * length * std::max(0.0, out[s]);
             } else {
               for (std::size_t s = 0; s < S; ++s) out[s] = std::max(0.0, out[s]);
             }
           });
}

int CostedRoadmap::assignedStep(VertexId v, CostCounter& counter) const {
  Slot& slot = assign_slots_[v];
  double known;
  if (hit(slot, known)) return static_cast<int>(known);
  int best = 0;
  double best_cost = vertexCost(v, 0, counter);
  for (int s = 1; s < states_; ++s) {
    const double c = vertexCost(v, s, counter);
    if (c < best_cost) best_cost = c, best = s;
  }
  return static_cast<int>(fill(slot, static_cast<double>(best), counter));
}

std::size_t CostedRoadmap::validCachedCosts() const {
  std::size_t n = 0;
  for (int s = 0; s < states_; ++s) {
    for (std::size_t e = 0; e < edges_; ++e) n += edge_slots_[s * edge_cap_ + e].epoch == epoch_;
    for (std::size_t v = 0; v < vertices_; ++v)
      n += vertex_slots_[s * vertex_cap_ + v].epoch == epoch_;
  }
  return n;
}

}  // namespace strm::core
