#pragma once
// The sweep runner (docs/design.md §9): variants x n0 values x seeds into a run folder that
// survives interruption (results/README.md): one trial after another, or --jobs worker processes
// for fixed-clock sweeps; a shard of the grid for clusters; merge and status of shard folders.
#include <functional>
#include <string>
#include <vector>

#include "experiments/run_folder.hpp"
#include "experiments/spec.hpp"

namespace strm::experiments {

/// A trial the sweep has just written, for SweepOptions::on_trial.
struct SweepProgress {
  int done = 0;   ///< trials of the shard now in the folder (resumed ones included)
  int total = 0;  ///< trials of the shard
  int run_now = 0, successes_now = 0;  ///< trials run by this call, and of those successes
  std::string trial;                   ///< its name, as progress lines say it
  bool success = false;
  std::string failure_reason;
  double update_mean_ms = 0.0;
};

struct SweepOptions {
  bool progress = true;  ///< progress lines on stderr
  std::string output;    ///< overrides spec.output when non-empty
  int max_trials = -1;   ///< stop after this many new trials (-1: all); for tests and slicing
  Shard shard;           ///< run only this shard of the grid (default: all of it)
  /// Worker processes running trials (>= 1). Above cores / threadsPerTrial a real-clock sweep is
  /// refused: its timings would share cores.
  int jobs = 1;
  /// SIGINT/SIGTERM stop the sweep after the trial(s) in progress (a second signal drops them
  /// and exits at once); the report says which signal. For the CLI.
  bool handle_signals = false;
  /// Called after each trial's rows are written (in grid order); returning false stops the sweep
  /// after the trial(s) in progress, as a signal does. For strm's Python module.
  std::function<bool(const SweepProgress&)> on_trial;
};

struct SweepReport {
  int trials_total = 0;              ///< trials in the spec (this shard's)
  int trials_skipped = 0;            ///< already in trials.csv (resumed)
  int trials_run = 0;                ///< run now
  int stopped_by = 0;                ///< the signal that stopped the sweep early, 0 if none
  bool stopped_by_callback = false;  ///< SweepOptions::on_trial returned false
  std::string folder;
};

/// Runs the spec (or a shard of it) into its run folder, holding the folder's lock. A new folder
/// gets meta.json with the fingerprint of spec + build; a folder that has one is resumed only when
/// it matches (else an InputError lists the fields that differ) and its meta.json is kept. Each
/// trial's cycles.csv and trials.csv rows are fsynced before the next trial starts; on resume
/// every trial already in trials.csv is skipped and the cycle rows of unfinished trials dropped
/// (readFolderRows says what is accepted). Ends by rewriting summary.md.
SweepReport runSweep(const Spec& spec, const SweepOptions& options);

/// Rewrites summary.md of a run folder from its trials.csv (the Fig. 9-style table with the
/// paper's figures beside ours). Returns the Markdown.
std::string writeSummary(const std::string& folder, const Spec& spec);

struct MergeReport {
  int trials = 0;
  int shards = 0;
};
/// Merges shard folders of one spec and build into `out` (which must not hold a run yet): the
/// trials.csv and cycles.csv rows in grid order, meta.json and summary.md — what one sweep would
/// have written. Refused (InputError) when a folder's fingerprint differs (naming the fields),
/// a folder is still being written, a trial appears in two folders or a trial is missing (each
/// named, with the shards that would hold them).
MergeReport mergeRuns(const std::string& out, const std::vector<std::string>& folders);

/// One line per folder (shard, finished, failed, remaining, running pid) and a total, as text.
std::string runStatus(const std::vector<std::string>& folders);

}  // namespace strm::experiments
