#pragma once
// Shared helpers for the roadmap/search tests: small environments, random instances and an
// independent shortest-path oracle (Boost Graph Library Dijkstra on the materialised graph).
#include <atomic>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"
#include "core/search.hpp"
#include "environments/plane/plane.hpp"

namespace strm::testing {

/// Delegates to another environment and counts validity queries.
class CountingEnvironment final : public core::Environment {
 public:
  explicit CountingEnvironment(const core::Environment& inner) : inner_(inner) {}
  int dim() const override { return inner_.dim(); }
  const core::Vec& lowerBounds() const override { return inner_.lowerBounds(); }
  const core::Vec& upperBounds() const override { return inner_.upperBounds(); }
  int pointDim() const override { return inner_.pointDim(); }
  core::Vec taskPoint(const core::Vec& q) const override { return inner_.taskPoint(q); }
  void taskPointTo(const core::Vec& q, double* out) const override { inner_.taskPointTo(q, out); }
  bool isStateValid(const core::Vec& q) const override {
    ++state_checks;
    return inner_.isStateValid(q);
  }
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override {
    ++motion_checks;
    return inner_.isMotionValid(a, b);
  }
  double motionResolution() const override { return inner_.motionResolution(); }
  double travelTime(const core::Vec& a, const core::Vec& b) const override {
    return inner_.travelTime(a, b);
  }
  mutable std::atomic<long> state_checks{0}, motion_checks{0};

 private:
  const core::Environment& inner_;
};

/// A planar two-link arm (unit links, no obstacles): p(q) is nonlinear, for the moments test.
class TwoLinkArm final : public core::Environment {
 public:
  TwoLinkArm() : lo_(core::Vec::Constant(2, -3.0)), hi_(core::Vec::Constant(2, 3.0)) {}
  int dim() const override { return 2; }
  const core::Vec& lowerBounds() const override { return lo_; }
  const core::Vec& upperBounds() const override { return hi_; }
  int pointDim() const override { return 2; }
  core::Vec taskPoint(const core::Vec& q) const override {
    core::Vec p(2);
    p << std::cos(q[0]) + std::cos(q[0] + q[1]), std::sin(q[0]) + std::sin(q[0] + q[1]);
    return p;
  }
  bool isStateValid(const core::Vec& q) const override {
    return (q.array() >= lo_.array()).all() && (q.array() <= hi_.array()).all();
  }
  bool isMotionValid(const core::Vec& a, const core::Vec& b) const override {
    return isStateValid(a) && isStateValid(b);
  }
  double motionResolution() const override { return 1e-2; }
  double travelTime(const core::Vec& a, const core::Vec& b) const override {
    return (b - a).norm();
  }

 private:
  core::Vec lo_, hi_;
};

/// A random plane instance: world, synthetic model, roadmap of `n` uniform samples, landmarks.
struct PlaneInstance {
  std::unique_ptr<environments::plane::PlaneWorld> world;
  std::unique_ptr<core::TaskModel> model;
  std::unique_ptr<core::CostedRoadmap> graph;
};

inline PlaneInstance makePlaneInstance(long seed, int n, int states, double eps, int obstacles,
                                       int quadrature_points = 3,
                                       core::EdgeValidity validity = core::EdgeValidity::kEager) {
  core::Rng rng(static_cast<std::uint64_t>(seed));
  PlaneInstance inst;
  inst.world = std::make_unique<environments::plane::PlaneWorld>(
      environments::plane::randomDiscs(rng, obstacles, 0.03, 0.1));
  inst.model =
      std::make_unique<core::TaskModel>(environments::plane::syntheticTaskModel(states, rng));
  core::RoadmapSettings rs;
  rs.connection_radius = eps;
  rs.quadrature_points = quadrature_points;
  rs.validity = validity;
  inst.graph = std::make_unique<core::CostedRoadmap>(*inst.world, *inst.model, rs);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int added = 0;
  for (int attempt = 0; added < n && attempt < 50 * n; ++attempt) {
    core::Vec q(2);
    q << u(rng), u(rng);
    if (inst.graph->addVertex(q)) ++added;
  }
  core::Landmarks a(2, 2);
  a << 0.5 + 0.1 * (u(rng) - 0.5), 0.2, 0.5 + 0.1 * (u(rng) - 0.5), 0.8;
  inst.graph->setLandmarks(a);
  return inst;
}

/// Minimum start-to-goal cost by BGL Dijkstra on the materialised graph (+inf if none).
inline double bglShortest(const core::MaterialisedGraph& g) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;
  std::unordered_map<core::ProductVertex, int> index;
  for (core::ProductVertex v : g.vertices) index.emplace(v, static_cast<int>(index.size()));
  const int sink = static_cast<int>(index.size());
  Graph bg(sink + 1);
  for (const auto& [u, w, c] : g.arcs) boost::add_edge(index.at(u), index.at(w), c, bg);
  for (core::ProductVertex goal : g.goals) boost::add_edge(index.at(goal), sink, 0.0, bg);
  std::vector<double> dist(boost::num_vertices(bg));
  boost::dijkstra_shortest_paths(
      bg, index.at(g.start),
      boost::distance_map(
          boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, bg)))
          .distance_inf(std::numeric_limits<double>::infinity()));
  return dist[sink];
}

/// Cost of `path` in `g` (min over parallel arcs), or NaN if it is not a path from start to a goal.
inline double pathCost(const core::MaterialisedGraph& g, const std::vector<core::PathPoint>& path,
                       int states) {
  if (path.empty()) return std::nan("");
  std::map<std::pair<core::ProductVertex, core::ProductVertex>, double> arc;
  for (const auto& [u, w, c] : g.arcs) {
    auto [it, fresh] = arc.emplace(std::make_pair(u, w), c);
    if (!fresh) it->second = std::min(it->second, c);
  }
  auto id = [&](const core::PathPoint& p) {
    return p.vertex * static_cast<core::ProductVertex>(states) +
           static_cast<core::ProductVertex>(p.step);
  };
  if (id(path.front()) != g.start) return std::nan("");
  if (std::find(g.goals.begin(), g.goals.end(), id(path.back())) == g.goals.end())
    return std::nan("");
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    auto it = arc.find({id(path[i]), id(path[i + 1])});
    if (it == arc.end()) return std::nan("");
    total += it->second;
  }
  return total;
}

inline bool relClose(double a, double b, double tol = 1e-9) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= tol * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

}  // namespace strm::testing
