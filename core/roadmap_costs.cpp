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
    : roadmap_(env, settings),
      model_(&model),
      states_(model.states()),
      tile_stride_(std::size_t(std::max(states_, 0)) * kTileLines) {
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
/// Replaces `units` by `fresh` zero units holding a copy of its first `used`. `any` false: no
/// cost was ever cached, so all are zero and nothing is copied (the initial build grows the
/// arrays several times before any search; copying their zeros would fault in every page).
template <class Units>
void grow(Units& units, std::size_t used, std::size_t fresh, bool any) {
  Units grown(fresh);
  if (any && used > 0) std::copy_n(units.data(), used, grown.data());
  units.swap(grown);
}

using detail::roundUp;
}  // namespace

void CostedRoadmap::growTo(std::size_t edge_cap, std::size_t vertex_cap) {
  const bool any = filled_.load(std::memory_order_relaxed);
  const auto tile_lines = [&](std::size_t ids) { return ids / kTileIds * tile_stride_; };
  if (edge_cap > edge_cap_) {
    grow(edge_lines_, tile_lines(roundUp(edges_, kTileIds)), tile_lines(edge_cap), any);
    grow(edge_clear_slots_, edges_, edge_cap, any);
    edge_cap_ = edge_cap;
  }
  if (vertex_cap > vertex_cap_) {
    grow(vertex_lines_, tile_lines(roundUp(vertices_, kTileIds)), tile_lines(vertex_cap), any);
    grow(assign_slots_, vertices_, vertex_cap, any);
    grow(vertex_clear_slots_, vertices_, vertex_cap, any);
    vertex_cap_ = vertex_cap;
  }
}

void CostedRoadmap::syncSlots() {
  const auto S = static_cast<std::size_t>(states_);
  const std::size_t edges = roadmap_.edgeCount(), vertices = roadmap_.vertexCount();
  // Capacities double (amortised O(1)), in whole tiles.
  const auto grown = [](std::size_t count, std::size_t cap) {
    return count > cap ? roundUp(std::max({count, 2 * cap, std::size_t{1024}}), kTileIds) : cap;
  };
  growTo(grown(edges, edge_cap_), grown(vertices, vertex_cap_));
  // Ids in [count, old) are reset, so that a reused id (after removing the temporary vertex)
  // never sees a stale cost.
  for (std::size_t s = 0; s < S; ++s) {
    for (std::size_t e = edges; e < edges_; ++e)
      edge_lines_[lineIndex(e, int(s))].values[e % kPerLine] = kNotComputed;
    for (std::size_t v = vertices; v < vertices_; ++v)
      vertex_lines_[lineIndex(v, int(s))].values[v % kPerLine] = kNotComputed;
  }
  for (std::size_t e = edges; e < edges_; ++e) edge_clear_slots_[e] = {};
  for (std::size_t v = vertices; v < vertices_; ++v) assign_slots_[v] = vertex_clear_slots_[v] = {};
  edges_ = edges;
  vertices_ = vertices;
}

void CostedRoadmap::reserve(std::size_t vertices, std::size_t edges) {
  roadmap_.reserve(vertices, edges);
  growTo(roundUp(edges, kTileIds), roundUp(vertices, kTileIds));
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

bool CostedRoadmap::setLandmarks(const Forecast& f) {
  const FeatureSpec& spec = model_->features();
  const Vec b = spec.offset(f.now);  // validates
  std::vector<Vec> step_offsets;
  for (const Landmarks& a : f.steps) step_offsets.push_back(spec.offset(a));
  Mat used_variance;
  if (f.variance.size() > 0) {
    used_variance = Mat::Zero(f.variance.rows(), static_cast<Eigen::Index>(spec.landmarks.size()));
    for (std::size_t j = 0; j < spec.landmarks.size(); ++j)
      if (spec.landmarks[j] < f.variance.cols())
        used_variance.col(static_cast<Eigen::Index>(j)) = f.variance.col(spec.landmarks[j]);
  }
  landmarks_ = f.now;
  step_landmarks_ = f.steps;
  const auto same = [](const Mat& x, const Mat& y) {
    return x.rows() == y.rows() && x.cols() == y.cols() && x == y;
  };
  const bool same_steps =
      step_offsets.size() == step_offsets_.size() &&
      std::equal(step_offsets.begin(), step_offsets.end(), step_offsets_.begin(), same);
  if (has_landmarks_ && same(b, offset_) && same_steps && same(used_variance, used_variance_))
    return false;
  quadratics_.setLandmarks(f);  // validates the forecast's shape before anything is kept
  offset_ = b;
  step_offsets_ = std::move(step_offsets);
  used_variance_ = std::move(used_variance);
  if (has_landmarks_) {
    if (++epoch_ == 0) {  // wrapped after 2^32 updates: clear every stamp once
      edge_lines_.clear();
      vertex_lines_.clear();
      for (auto* slots : {&assign_slots_, &edge_clear_slots_, &vertex_clear_slots_}) slots->clear();
      epoch_ = 1;
    }
  }
  has_landmarks_ = true;
  return true;
}

bool CostedRoadmap::violatesClearance(VertexId a, VertexId b, const Landmarks& at) const {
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
  for (int l = 0; l < at.cols(); ++l) {
    double r = model_->landmarkClearance(l);
    if (r <= 0.0) continue;
    const Point c = at.col(l);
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
  if (model_->hasLandmarkClearance() &&
      (vertexViolatesClearance(v) || stepViolatesClearance(v, v, s)))
    return std::numeric_limits<double>::infinity();
  return std::max(0.0, quadratics_.evaluate(s, roadmap_.vertexMoments(v)));
}

double CostedRoadmap::computeLineIntegral(EdgeId e, int s) const {
  if (!has_landmarks_) throw std::logic_error("CostedRoadmap: setLandmarks before asking costs");
  if (model_->hasLandmarkClearance() &&
      (edgeViolatesClearance(e) ||
       stepViolatesClearance(roadmap_.edge(e).a, roadmap_.edge(e).b, s)))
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
/// line = {epoch, values[i] = column[i * stride] for i < n, else `absent`}, bypassing the cache
/// where the target has streaming stores: a batch writes tens of MB that no search reads in
/// order, and an ordinary store first reads each line it writes. Callers end with
/// streamingFence().
template <std::size_t kPer, class Line>
void storeLine(Line& line, const double* column, std::size_t stride, std::size_t n, double absent,
               std::uint32_t epoch) {
  static_assert(sizeof(Line) == 8 + 8 * kPer && alignof(Line) == 64 && kPer % 2 == 1);
  const auto value = [&](std::size_t i) { return i < n ? column[i * stride] : absent; };
#if defined(__SSE2__)
  auto* out = reinterpret_cast<__m128i*>(&line);
  _mm_stream_si128(out, _mm_unpacklo_epi64(_mm_cvtsi32_si128(static_cast<int>(epoch)),
                                           _mm_castpd_si128(_mm_set_sd(value(0)))));
  for (std::size_t k = 1; k < (kPer + 1) / 2; ++k)
    _mm_stream_si128(out + k, _mm_castpd_si128(_mm_set_pd(value(2 * k), value(2 * k - 1))));
#else
  line.epoch = epoch;
  line.unused = 0;
  for (std::size_t i = 0; i < kPer; ++i) line.values[i] = value(i);
#endif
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
  std::vector<double> buffers(2 * kTileIds * S);  // allocated here: the worker's job never throws
  if (!filled_.load(std::memory_order_relaxed)) filled_.store(true, std::memory_order_relaxed);
  const std::size_t half = edges_ / 2 / kTileIds * kTileIds;  // whole tiles to each thread
  const bool split = worker != nullptr && half >= 8 * kTileIds;
  if (split)
    worker->run([this, half, b = buffers.data() + kTileIds * S] {
      fillRange<true>(half, edges_, b);
      streamingFence();
    });
  fillRange<true>(0, split ? half : edges_, buffers.data());
  fillRange<false>(0, vertices_, buffers.data());
  streamingFence();
  if (split) worker->wait();
}

namespace {
/// Fills ids [lo, hi) (lo a multiple of the tile's kPer * kTileLines ids) of a tiled cache
/// (CostedRoadmap::lineIndex) under `epoch`, a tile at a time: compute(id, out) writes id's cost
/// at every step to out[0 .. states) in `buffer` (a tile's ids x states doubles), which is then
/// stored in the order of the tile's lines, so a fill writes one ascending run of lines. Ids
/// past hi in the last line get `absent`.
template <std::size_t kPer, std::size_t kTileLines, class Line, class Compute>
void fillTiles(Line* lines, std::size_t states, std::size_t lo, std::size_t hi, std::uint32_t epoch,
               double* buffer, double absent, Compute&& compute) {
  constexpr std::size_t kTile = kPer * kTileLines;
  if (lo >= hi) return;
  const std::size_t tile_size = states * kTileLines;  // lines
  Line* out = lines + lo / kTile * tile_size;
  populate(out, (roundUp(hi, kTile) - lo) / kTile * tile_size);
  for (std::size_t first = lo; first < hi; first += kTile) {
    const std::size_t n = std::min(kTile, hi - first), whole = n / kPer;
    for (std::size_t j = 0; j < n; ++j) compute(first + j, buffer + j * states);
    for (std::size_t s = 0; s < states; ++s, out += kTileLines) {
      std::size_t m = 0;
      for (; m < whole; ++m)  // whole lines: n = kPer lets the compiler drop the test
        storeLine<kPer>(out[m], buffer + m * kPer * states + s, states, kPer, absent, epoch);
      if (m * kPer < n)
        storeLine<kPer>(out[m], buffer + m * kPer * states + s, states, n - m * kPer, absent,
                        epoch);
    }
  }
}
}  // namespace

template <bool kEdges>
void CostedRoadmap::fillRange(std::size_t lo, std::size_t hi, double* buffer) const {
  const std::size_t S = static_cast<std::size_t>(states_);
  const bool clearance = model_->hasLandmarkClearance();
  // computeLineIntegral's (edges) or computeVertexCost's arithmetic, every step at once.
  fillTiles<kPerLine, kTileLines>(
      (kEdges ? edge_lines_ : vertex_lines_).data(), S, lo, hi, epoch_, buffer, kNotComputed,
      [&](std::size_t id, double* out) {
        const bool keep_out =
            clearance && (kEdges ? edgeViolatesClearance(static_cast<EdgeId>(id))
                                 : vertexViolatesClearance(static_cast<VertexId>(id)));
        if (keep_out) return std::fill_n(out, S, std::numeric_limits<double>::infinity()), void();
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
        if (clearance && !step_landmarks_.empty()) {
          const auto [a, b] = kEdges
                                  ? std::pair{roadmap_.edge(static_cast<EdgeId>(id)).a,
                                              roadmap_.edge(static_cast<EdgeId>(id)).b}
                                  : std::pair{static_cast<VertexId>(id), static_cast<VertexId>(id)};
          for (std::size_t s = 0; s < S; ++s)
            if (stepViolatesClearance(a, b, static_cast<int>(s)))
              out[s] = std::numeric_limits<double>::infinity();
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
    const auto valid = [&](const Line& line, std::size_t i) {
      return line.epoch == epoch_ && line.values[i] >= 0.0;
    };
    for (std::size_t e = 0; e < edges_; ++e) n += valid(edge_lines_[lineIndex(e, s)], e % kPerLine);
    for (std::size_t v = 0; v < vertices_; ++v)
      n += valid(vertex_lines_[lineIndex(v, s)], v % kPerLine);
  }
  return n;
}

}  // namespace strm::core
