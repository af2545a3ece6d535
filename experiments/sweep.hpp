#pragma once
// The sweep runner (DESIGN §9): variants x n0 values x seeds, one trial after another (a trial's
// timing never shares the cores with another trial), into a run folder that survives
// interruption.
#include <string>

#include "experiments/spec.hpp"

namespace strm::experiments {

struct SweepOptions {
  bool progress = true;  ///< progress bar on stderr
  bool quiet = false;    ///< no per-trial lines
  std::string output;    ///< overrides spec.output when non-empty
  int max_trials = -1;   ///< stop after this many new trials (-1: all); for tests and slicing
};

struct SweepReport {
  int trials_total = 0;    ///< trials in the spec
  int trials_skipped = 0;  ///< already in trials.csv (resumed)
  int trials_run = 0;      ///< run now
  std::string folder;
};

/// Runs the spec into its run folder: trials.csv and cycles.csv (appended after each trial, so an
/// interrupted sweep loses at most the trial in progress; run again, it skips every trial already
/// in trials.csv — keyed by variant, scenario, seed, n0 — and drops cycle rows of unfinished
/// trials), then summary.md and meta.json.
SweepReport runSweep(const Spec& spec, const SweepOptions& options);

/// Rewrites summary.md of a run folder from its trials.csv (the Fig. 9-style table with the
/// paper's figures beside ours). Returns the Markdown.
std::string writeSummary(const std::string& folder, const Spec& spec);

}  // namespace strm::experiments
