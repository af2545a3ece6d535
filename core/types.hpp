#pragma once
// Basic value types shared by every part of strm.
#include <Eigen/Core>
#include <random>
#include <stdexcept>
#include <string>

namespace strm::core {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

/// Landmark positions in task space: one column per landmark (point_dim x L).
using Landmarks = Eigen::MatrixXd;

/// An axis-aligned box [lo, hi] (each coordinate lo <= hi), e.g. the region a landmark moves in.
struct Box {
  Vec lo, hi;
};

/// The one random generator type; every trial owns one, seeded explicitly (no global state).
using Rng = std::mt19937_64;

/// An error in the user's input (a spec, a demonstrations file, a model file, a flag). The message
/// is one line that names the file or field at fault; the CLI prints it and exits non-zero.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace strm::core
