#pragma once
// Demonstrations of a task (paper §III-B): configurations evenly spaced in time plus an
// annotation of landmark positions, constant within a demonstration.
#include <functional>
#include <string>
#include <vector>

#include "core/features.hpp"
#include "core/types.hpp"

namespace strm::core {

/// One demonstration: T frames at a fixed dt.
struct Demonstration {
  Mat configurations;   ///< d x T, column t is q at time t * dt
  Mat points;           ///< k x T, column t is the task point p(q_t)
  Landmarks landmarks;  ///< k x L, the annotation a
  int frames() const { return static_cast<int>(configurations.cols()); }
};

/// A set of demonstrations of one task, with the feature blocks the task uses.
///
/// File format (JSON, `"format": "strm-demos"`, `"version": 1`), every field required unless
/// marked optional:
///   robot          string  robot the configurations belong to ("nav2d", "baxter", or any name)
///   dt             number  seconds between frames (> 0)
///   config_dim     int     d
///   point_dim      int     k
///   features       object  {"config": bool, "landmarks": [int, ...]} — the blocks of phi
///   landmark_names [str]   optional, names of the landmarks, for summaries
///   demonstrations [obj]   each {"landmarks": [[k numbers] x L], "configurations": [[d numbers] x
///   T],
///                          "points": [[k numbers] x T] (optional if the robot's p(q) is known)}
struct DemoSet {
  std::string robot;
  double dt = 0.0;
  FeatureSpec features;
  std::vector<std::string> landmark_names;
  std::vector<Demonstration> demos;

  /// Checks dimensions, finiteness, at least two demonstrations and at least `min_frames` frames
  /// each; throws InputError naming `where` and the offending field.
  void validate(const std::string& where, int min_frames = 1) const;
  /// Feature matrix (n x T) of demonstration i.
  Mat featureMatrix(std::size_t i) const;
};

/// Mean task-point speed of a set: each demonstration's task-point path length over its duration
/// ((frames - 1) x dt), averaged over the demonstrations. The unit of the speed settings of moving
/// objects (core/motion.hpp), the same definition for every task. Throws InputError if dt <= 0 or
/// a demonstration has fewer than two frames.
double meanTaskPointSpeed(const DemoSet& set);

/// p(q) supplied by a robot, for files that omit the task points.
using PointFunction = std::function<Vec(const Vec&)>;

/// Reads and validates a demonstrations file. Missing "points" are computed with `point_fn`;
/// without one they are an error. Throws InputError with the file name and the field.
DemoSet loadDemoSet(const std::string& path, const PointFunction& point_fn = {});
/// Parses from an already-read JSON text (`where` names the source in errors).
DemoSet parseDemoSet(const std::string& text, const std::string& where,
                     const PointFunction& point_fn = {});
/// Writes the file format above (points included).
void saveDemoSet(const DemoSet& set, const std::string& path);
std::string demoSetToJson(const DemoSet& set);

}  // namespace strm::core
