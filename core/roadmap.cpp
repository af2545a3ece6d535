#include "core/roadmap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace strm::core {

int prmStarNeighbors(std::size_t n, int d) {
  if (n < 2) return 1;
  const double k = std::numbers::e * (1.0 + 1.0 / d) * std::log(static_cast<double>(n));
  return std::max(1, static_cast<int>(std::ceil(k)));
}

Roadmap::Roadmap(const Environment& env, RoadmapSettings settings)
    : env_(&env),
      settings_(settings),
      rule_(QuadratureRule::gaussLegendre(settings.quadrature_points)),
      stride_(packedMomentSize(env.dim() + env.pointDim())),
      tree_(env.dim()),
      k_(env.pointDim()) {
  if (!(settings.cell_size > 0.0) || !std::isfinite(settings.cell_size))
    throw InputError("roadmap: cell_size must be a positive number");
  if (!(settings.obstacle_margin >= 0.0) || !std::isfinite(settings.obstacle_margin))
    throw InputError("roadmap: obstacle_margin must be a number >= 0");
  if (!(settings.obstacle_tolerance >= 0.0) ||
      !(settings.obstacle_tolerance <= settings.obstacle_margin))
    throw InputError("roadmap: obstacle_tolerance must be a number in [0, obstacle_margin]");
  if (!(settings.connection_radius > 0.0))
    throw InputError("roadmap: connection_radius must be positive");
  if (settings.connection == Connection::kKNearest && settings.connect_k < 1)
    throw InputError("roadmap: connect_k must be >= 1");
}

Roadmap::~Roadmap() {
  // A pipelined job still reading this roadmap must end first; its failure no longer matters.
  stopPipeline();
}

std::optional<VertexId> Roadmap::addVertex(const Vec& q) {
  if (temporary_) throw std::logic_error("Roadmap::addVertex: remove the temporary vertex first");
  if (q.size() != env_->dim()) throw InputError("roadmap: configuration has the wrong dimension");
  if (settings_.check_validity && !env_->isStateValid(q)) return std::nullopt;
  const VertexId v = insert(q, false);
  tree_.insert(q, v);
  return v;
}

VertexId Roadmap::joinTemporary(const Vec& q, std::span<const VertexId> also,
                                std::span<const VertexId> checked) {
  if (temporary_) throw std::logic_error("Roadmap::joinTemporary: a temporary vertex exists");
  if (q.size() != env_->dim()) throw InputError("roadmap: configuration has the wrong dimension");
  for (const auto& list : {also, checked})
    for (const VertexId v : list)
      if (v >= configs_.size())
        throw InputError("roadmap: joinTemporary was asked to join vertex " + std::to_string(v) +
                         " of " + std::to_string(configs_.size()));
  return insert(q, true, also, checked);
}

bool Roadmap::motionValid(VertexId a, VertexId b) const {
  motion_checks_.fetch_add(1, std::memory_order_relaxed);
  // Regular vertices passed isStateValid when they were added; the robot's vertex did not.
  if (temporary_ && (a == *temporary_ || b == *temporary_))
    return env_->isMotionValid(configs_[a], configs_[b]);
  return env_->isMotionValidBetweenValid(configs_[a], configs_[b]);
}

bool Roadmap::checkEdge(EdgeId e) const {
  std::atomic_ref<std::uint8_t> state(edge_state_[e]);
  const std::uint8_t was = state.load(std::memory_order_acquire);
  if (was == kUnknown && !motionValid(edges_[e].a, edges_[e].b)) {
    state.store(kInvalid, std::memory_order_release);
    return false;
  }
  const bool clear = !revalidates() || clearOfBalls(e);
  state.store(clear ? kValid : kBlocked, std::memory_order_release);
  return clear;
}

bool Roadmap::clearOfBalls(EdgeId e) const {
  if (balls_.empty()) return true;
  const RoadmapEdge& edge = edges_[e];
  const bool own = temporary_ && (edge.a == *temporary_ || edge.b == *temporary_);
  const double* box = edgeBox(e);
  for (int j = 0; j < balls_.count(); ++j) {
    const double* ball = &ball_boxes_[std::size_t(j) * 2 * k_];
    if (!boxesOverlap(box, box + k_, ball, ball + k_, k_)) continue;
    obstacle_checks_.fetch_add(1, std::memory_order_relaxed);
    const double r =
        own ? own_radii_[std::size_t(j)] : balls_.radii[std::size_t(j)] + settings_.obstacle_margin;
    if (!env_->motionClearOfBall(configs_[edge.a], configs_[edge.b], balls_.centre(j), r))
      return false;
  }
  return true;
}

void Roadmap::setOwnRadii(const Vec& q) {
  own_radii_.clear();
  for (int j = 0; j < balls_.count(); ++j) {
    const double r = balls_.radii[std::size_t(j)];
    double hi = r + settings_.obstacle_margin;
    if (!env_->motionClearOfBall(q, q, balls_.centre(j), hi)) {
      // The robot is inside the margin: the largest radius it clears (bisection), at least
      // the true one, so that it may move away but no nearer.
      double lo = r;
      for (int i = 0; i < 12; ++i) {
        const double mid = 0.5 * (lo + hi);
        (env_->motionClearOfBall(q, q, balls_.centre(j), mid) ? lo : hi) = mid;
      }
      hi = lo;
    }
    own_radii_.push_back(hi);
  }
}

void Roadmap::appendEdgeBox(EdgeId e) {
  const std::size_t at = edge_boxes_.size();
  edge_boxes_.resize(at + 2 * k_);
  double* lo = &edge_boxes_[at];
  cover_.clear();
  const Vec& qa = configs_[edges_[e].a];
  const Vec& qb = configs_[edges_[e].b];
  if (env_->sweptCover(qa, qb, cover_) && !cover_.empty()) {
    // The edge's box: the union of its cover (addToCells then registers the cover's cells).
    for (int i = 0; i < k_; ++i) {
      lo[i] = std::numeric_limits<double>::infinity();
      lo[k_ + i] = -std::numeric_limits<double>::infinity();
    }
    for (std::size_t b = 0; b < cover_.size(); b += 2 * std::size_t(k_))
      for (int i = 0; i < k_; ++i) {
        lo[i] = std::min(lo[i], cover_[b + i]);
        lo[k_ + i] = std::max(lo[k_ + i], cover_[b + k_ + i]);
      }
    return;
  }
  cover_.clear();
  if (!env_->sweptBox(qa, qb, lo, lo + k_))
    for (int i = 0; i < k_; ++i) {
      lo[i] = -std::numeric_limits<double>::infinity();
      lo[k_ + i] = std::numeric_limits<double>::infinity();
    }
}

namespace {

constexpr int kCellBits = 21;
constexpr std::int64_t kCellOffset = std::int64_t{1} << (kCellBits - 1);

std::int64_t cellCoordinate(double x, double size) {
  const double c = std::floor(x / size);
  return static_cast<std::int64_t>(
      std::clamp(c, -static_cast<double>(kCellOffset), static_cast<double>(kCellOffset - 1)));
}

}  // namespace

template <class F>
void Roadmap::forCells(const double* lo, const double* hi, F&& f) const {
  const double size = settings_.cell_size;
  std::int64_t first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
  for (int i = 0; i < k_; ++i) {
    first[i] = cellCoordinate(lo[i], size);
    last[i] = cellCoordinate(hi[i], size);
  }
  std::int64_t c[3] = {first[0], first[1], first[2]};
  for (;;) {
    std::uint64_t key = 0;
    for (int i = 0; i < k_; ++i)
      key |= static_cast<std::uint64_t>(c[i] + kCellOffset) << (kCellBits * i);
    f(key);
    int i = 0;
    while (i < k_ && c[i] == last[i]) c[i] = first[i], ++i;
    if (i == k_) return;
    ++c[i];
  }
}

void Roadmap::addToCells(EdgeId e) {
  const double* box = edgeBox(e);
  bool bounded = k_ <= 3;
  for (int i = 0; i < k_ && bounded; ++i)
    bounded = std::isfinite(box[i]) && std::isfinite(box[k_ + i]);
  if (!bounded) {
    unbounded_edges_.push_back(e);
    ++cell_entries_;
    return;
  }
  if (cover_.empty()) {
    forCells(box, box + k_, [&](std::uint64_t key) {
      cells_[key].push_back(e);
      ++cell_entries_;
    });
    return;
  }
  // The cells of the environment's finer cover (appendEdgeBox just computed it), each once.
  keys_.clear();
  for (std::size_t b = 0; b < cover_.size(); b += 2 * std::size_t(k_))
    forCells(&cover_[b], &cover_[b + k_], [&](std::uint64_t key) { keys_.push_back(key); });
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  for (const std::uint64_t key : keys_) cells_[key].push_back(e);
  cell_entries_ += keys_.size();
}

std::size_t Roadmap::cellMapBytes() const {
  // An unordered_map node holds the key, the vector header and the next pointer; a bucket a
  // pointer.
  constexpr std::size_t kNode = sizeof(void*) + sizeof(std::uint64_t) + sizeof(std::vector<EdgeId>);
  std::size_t bytes = cells_.bucket_count() * sizeof(void*) + cells_.size() * kNode;
  for (const auto& [key, list] : cells_) bytes += list.capacity() * sizeof(EdgeId);
  return bytes + unbounded_edges_.capacity() * sizeof(EdgeId);
}

std::size_t Roadmap::setMovingObstacles(const Balls& balls) {
  if (!revalidates()) return 0;
  if (temporary_)
    throw std::logic_error("Roadmap::setMovingObstacles: remove the temporary vertex first");
  if (!balls.empty() && balls.centres.rows() != k_)
    throw InputError("roadmap: moving obstacles must have pointDim() coordinates");
  const double margin = settings_.obstacle_margin;
  // The box each changed obstacle swept: its old and new balls, grown by the margin.
  std::vector<double> regions;
  // An obstacle within obstacle_tolerance of the ball the edges were judged against keeps that
  // ball (the edges stay judged against it).
  Balls next = balls;
  const int n = std::max(balls.count(), balls_.count());
  for (int j = 0; j < n; ++j) {
    const bool had = j < balls_.count(), has = j < balls.count();
    if (had && has && balls_.radii[std::size_t(j)] == balls.radii[std::size_t(j)] &&
        (balls_.centres.col(j) == balls.centres.col(j) ||
         (balls_.centres.col(j) - balls.centres.col(j)).norm() <= settings_.obstacle_tolerance)) {
      next.centres.col(j) = balls_.centres.col(j);
      continue;
    }
    const std::size_t at = regions.size();
    regions.resize(at + 2 * k_);
    for (int i = 0; i < k_; ++i) {
      regions[at + i] = std::numeric_limits<double>::infinity();
      regions[at + k_ + i] = -std::numeric_limits<double>::infinity();
    }
    for (const Balls* b : {had ? &balls_ : static_cast<const Balls*>(nullptr),
                           has ? &next : static_cast<const Balls*>(nullptr)}) {
      if (b == nullptr) continue;
      const double r = b->radii[std::size_t(j)] + margin;
      for (int i = 0; i < k_; ++i) {
        regions[at + i] = std::min(regions[at + i], b->centres(i, j) - r);
        regions[at + k_ + i] = std::max(regions[at + k_ + i], b->centres(i, j) + r);
      }
    }
  }
  balls_ = std::move(next);
  ball_boxes_.resize(std::size_t(balls_.count()) * 2 * k_);
  for (int j = 0; j < balls_.count(); ++j)
    for (int i = 0; i < k_; ++i) {
      const double r = balls_.radii[std::size_t(j)] + margin;
      ball_boxes_[std::size_t(j) * 2 * k_ + i] = balls_.centres(i, j) - r;
      ball_boxes_[std::size_t(j) * 2 * k_ + k_ + i] = balls_.centres(i, j) + r;
    }
  if (regions.empty()) return 0;
  ++validity_epoch_;
  changes_.clear();
  const std::size_t m = regions.size() / (2 * k_);
  std::size_t touched = 0;
  // An edge statically invalid stays so; one never checked (lazy validity) is checked in full
  // when first asked anyway.
  const auto take = [&](EdgeId e) {
    std::uint8_t& state = edge_state_[e];
    if (state == kInvalid || state == kUnknown) return;
    const double* box = edgeBox(e);
    bool near = false;
    for (std::size_t r = 0; r < m && !near; ++r)
      near = boxesOverlap(box, box + k_, &regions[r * 2 * k_], &regions[r * 2 * k_ + k_], k_);
    if (!near) return;
    ++touched;
    changes_.push_back({e, state == kValid     ? Before::kValid
                           : state == kBlocked ? Before::kBlocked
                                               : Before::kUnchecked});
    if (settings_.revalidation == Revalidation::kAll)
      state = clearOfBalls(e) ? kValid : kBlocked;
    else
      state = kRecheck;
  };
  if (settings_.revalidation == Revalidation::kCellMap) {
    if (++update_ == 0) {  // wrapped: clear every stamp once
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      update_ = 1;
    }
    stamp_.resize(edges_.size(), 0u);
    const auto once = [&](EdgeId e) {
      if (stamp_[e] == update_) return;
      stamp_[e] = update_;
      take(e);
    };
    for (std::size_t r = 0; r < m; ++r)
      forCells(&regions[r * 2 * k_], &regions[r * 2 * k_ + k_], [&](std::uint64_t key) {
        const auto it = cells_.find(key);
        if (it != cells_.end())
          for (const EdgeId e : it->second) once(e);
      });
    for (const EdgeId e : unbounded_edges_) once(e);
  } else {
    for (std::size_t e = 0; e < edges_.size(); ++e) take(static_cast<EdgeId>(e));
  }
  return touched;
}

VertexId Roadmap::insert(const Vec& q, bool temporary, std::span<const VertexId> also,
                         std::span<const VertexId> checked) {
  if (configs_.size() >= std::numeric_limits<VertexId>::max() / 2)
    throw std::length_error("roadmap: too many vertices");
  const auto v = static_cast<VertexId>(configs_.size());
  // The pipelined moments read configurations, edges and their moments: none may move while
  // the job runs. A reallocation pauses it; it resumes once this insertion is done.
  detail::Worker* paused = nullptr;
  if (configs_.size() == configs_.capacity()) {
    ++reallocations_;
    if (pipeline_ != nullptr) paused = pausePipeline();
  }
  if (temporary) temporary_ = v;  // before its edges are checked: its end is rechecked
  if (temporary && revalidates()) setOwnRadii(q);
  configs_.push_back(q);
  lifted_.push_back(liftedPoint(*env_, q));
  adjacency_.emplace_back();
  vertex_moments_.resize(vertex_moments_.size() + stride_, 0.0);
  accumulateMoments(lifted_.back(), 1.0, &vertex_moments_[std::size_t(v) * stride_]);

  scratch_.clear();
  if (settings_.connection == Connection::kKNearest)
    tree_.nearestK(q, settings_.connect_k, scratch_);
  else if (settings_.connection == Connection::kPrmStar)
    tree_.nearestK(q, prmStarNeighbors(tree_.size() + 1, env_->dim()), scratch_);
  else
    tree_.radius(q, settings_.connection_radius, scratch_);
  if (settings_.connection == Connection::kRadius && settings_.max_neighbors > 0 &&
      scratch_.size() > std::size_t(settings_.max_neighbors)) {
    const auto closer = [&](std::uint32_t a, std::uint32_t b) {
      const double da = (configs_[a] - q).squaredNorm(), db = (configs_[b] - q).squaredNorm();
      return da < db || (da == db && a < b);
    };
    std::nth_element(scratch_.begin(), scratch_.begin() + settings_.max_neighbors - 1,
                     scratch_.end(), closer);
    scratch_.resize(std::size_t(settings_.max_neighbors));
  }
  std::sort(scratch_.begin(), scratch_.end());  // deterministic edge ids
  // The temporary vertex's extra neighbours, after the usual ones (so that a call without them
  // makes exactly the edges it always did).
  for (const auto& list : {also, checked})
    for (const VertexId u : list)
      if (std::find(scratch_.begin(), scratch_.end(), u) == scratch_.end()) scratch_.push_back(u);
  const bool lazy = settings_.validity == EdgeValidity::kLazy;
  for (std::uint32_t u : scratch_) {
    std::uint8_t state = kValid;
    if (settings_.check_validity && std::find(checked.begin(), checked.end(), u) == checked.end()) {
      if (lazy)
        state = kUnknown;
      else if (!motionValid(u, v))
        continue;
    }
    const auto e = static_cast<EdgeId>(edges_.size());
    if (edges_.size() == edges_.capacity() ||
        edge_moments_.size() + stride_ > edge_moments_.capacity()) {
      ++reallocations_;
      if (pipeline_ != nullptr) paused = pausePipeline();
    }
    edges_.push_back({u, v, (q - configs_[u]).norm()});
    if (revalidates()) {
      appendEdgeBox(e);
      if (!temporary && settings_.revalidation == Revalidation::kCellMap) addToCells(e);
      // Against the obstacles now sensed: the robot's own edges and kAll's at once, the others
      // when first asked.
      if (state == kValid && !balls_.empty()) {
        if (temporary || settings_.revalidation == Revalidation::kAll) {
          state = clearOfBalls(e) ? kValid : kBlocked;
        } else {
          state = kRecheck;
        }
      }
    }
    edge_state_.push_back(state);
    edge_moments_.resize(edge_moments_.size() + stride_);
    if (!deferred_from_)
      segmentMoments(*env_, configs_[u], q, rule_, &edge_moments_[std::size_t(e) * stride_]);
    adjacency_[u].push_back({v, e});
    adjacency_[v].push_back({u, e});
  }
  // The edges are complete: the pipelined job may read them (acquire in pipelineMoments).
  resumePipeline(paused);
  if (pipeline_ != nullptr) published_.store(edges_.size(), std::memory_order_release);
  return v;
}

void Roadmap::reserve(std::size_t vertices, std::size_t edges) {
  // Reserving may move what the pipelined job reads: it pauses, and goes on after.
  detail::Worker* const paused = pausePipeline();
  configs_.reserve(vertices);
  lifted_.reserve(vertices);
  adjacency_.reserve(vertices);
  vertex_moments_.reserve(vertices * stride_);
  edges_.reserve(edges);
  edge_state_.reserve(edges);
  if (revalidates()) edge_boxes_.reserve(edges * 2 * k_);
  edge_moments_.reserve(edges * stride_);
  resumePipeline(paused);
}

detail::Worker* Roadmap::pausePipeline() {
  detail::Worker* const worker = pipeline_;
  stopPipeline();
  return worker;
}

void Roadmap::resumePipeline(detail::Worker* worker) {
  if (worker != nullptr && !pipeline_failed_) startPipeline(*worker);
}

void Roadmap::deferMoments(detail::Worker* pipeline) {
  if (deferred_from_) return;
  deferred_from_ = static_cast<EdgeId>(edges_.size());
  pipelined_.store(edges_.size(), std::memory_order_relaxed);
  if (pipeline != nullptr) startPipeline(*pipeline);
}

void Roadmap::startPipeline(detail::Worker& worker) {
  pipeline_ = &worker;
  published_.store(edges_.size(), std::memory_order_relaxed);
  stop_pipeline_.store(false, std::memory_order_relaxed);
  // run() hands the job over under the worker's mutex: the job sees everything before it.
  pipeline_->run([this] { pipelineMoments(); });
}

void Roadmap::pipelineMoments() {
  // Blocks of edges as their insertions finish; the job must not throw (detail::Worker).
  constexpr std::size_t kBlock = 64;
  try {
    std::size_t next = pipelined_.load(std::memory_order_relaxed);
    int idle = 0;  // polls in a row that found nothing new
    // Stopped (the build ends, or a reallocation is coming): the caller does the rest.
    while (!stop_pipeline_.load(std::memory_order_acquire)) {
      const std::size_t ready = published_.load(std::memory_order_acquire);
      if (next < ready) {
        const std::size_t to = std::min(ready, next + kBlock);
        for (; next < to; ++next)
          segmentMoments(*env_, configs_[edges_[next].a], configs_[edges_[next].b], rule_,
                         &edge_moments_[next * stride_]);
        pipelined_.store(next, std::memory_order_release);
        idle = 0;
      } else if (++idle < 64) {
        std::this_thread::yield();  // the build inserts the next vertex
      } else {
        // The build is slower than the moments (eager motion checks): do not hold the core.
        std::this_thread::sleep_for(std::chrono::microseconds(20));
      }
    }
  } catch (...) {
    pipeline_failed_ = std::current_exception();
  }
}

void Roadmap::stopPipeline() {
  if (pipeline_ == nullptr) return;
  stop_pipeline_.store(true, std::memory_order_release);
  pipeline_->wait();
  pipeline_ = nullptr;
  // The worker's moments of [deferred_from_, pipelined_) are visible after wait() (its mutex).
  if (deferred_from_) deferred_from_ = static_cast<EdgeId>(pipelined_.load());
}

void Roadmap::computeDeferredMoments(detail::Worker* worker) {
  stopPipeline();
  if (pipeline_failed_) {
    deferred_from_.reset();
    std::rethrow_exception(std::exchange(pipeline_failed_, nullptr));
  }
  if (!deferred_from_) return;
  const std::size_t first = *deferred_from_, end = edges_.size();
  deferred_from_.reset();
  if (first >= end) return;
  const auto compute = [this](std::size_t from, std::size_t to) {
    for (std::size_t e = from; e < to; ++e)
      segmentMoments(*env_, configs_[edges_[e].a], configs_[edges_[e].b], rule_,
                     &edge_moments_[e * stride_]);
  };
  const std::size_t mid = worker != nullptr ? first + (end - first) / 2 : end;
  std::exception_ptr failed;  // the worker's, rethrown here (a job must not throw)
  if (mid < end)
    worker->run([&] {
      try {
        compute(mid, end);
      } catch (...) {
        failed = std::current_exception();
      }
    });
  try {
    compute(first, mid);
  } catch (...) {
    if (mid < end) worker->wait();
    throw;
  }
  if (mid < end) worker->wait();
  if (failed) std::rethrow_exception(failed);
}

void Roadmap::removeTemporary() {
  if (!temporary_) return;
  stopPipeline();  // the job reads edges, and the temporary's go
  const VertexId t = *temporary_;
  // Its edges are the last ones, and the last arc of each neighbour's list.
  for (const RoadmapArc& arc : adjacency_[t]) adjacency_[arc.to].pop_back();
  const std::size_t first_edge = adjacency_[t].empty() ? edges_.size() : adjacency_[t].front().edge;
  edges_.resize(first_edge);
  edge_state_.resize(first_edge);
  if (revalidates()) edge_boxes_.resize(first_edge * 2 * k_);
  edge_moments_.resize(first_edge * stride_);
  // Ids past first_edge go to the next edges, whose moments are not computed yet.
  if (deferred_from_ && *deferred_from_ > first_edge)
    deferred_from_ = static_cast<EdgeId>(first_edge);
  configs_.pop_back();
  lifted_.pop_back();
  adjacency_.pop_back();
  vertex_moments_.resize(configs_.size() * stride_);
  temporary_.reset();
}

std::vector<VertexId> Roadmap::near(const Vec& q, double r) const {
  std::vector<std::uint32_t> out;
  tree_.radius(q, r, out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace strm::core
