#pragma once
// Sweep options for tests: no progress lines, a given run folder, optionally a trial cap.
#include <string>

#include "experiments/sweep.hpp"

namespace strm::testing {

inline experiments::SweepOptions quietSweep(const std::string& folder, int max_trials = -1) {
  experiments::SweepOptions o;
  o.progress = false;
  o.output = folder;
  o.max_trials = max_trials;
  return o;
}

}  // namespace strm::testing
