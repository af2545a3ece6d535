#pragma once
// A run folder's mechanics (results/README.md): the trial grid of a spec, the fingerprint that
// says which spec and build wrote a folder, the lock that keeps a second sweep out, durable
// (checked and fsynced) writes, and the validated reading of trials.csv / cycles.csv that resume,
// merge and status share.
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "experiments/csv.hpp"
#include "experiments/spec.hpp"

namespace strm::experiments {

/// One trial of a spec's grid: variants x parameter points x n0 values x slowdowns x seeds,
/// nested in that order;
/// `index` is the
/// position in that order (what `--shard I/N` takes modulo N).
struct GridTrial {
  std::size_t index = 0;
  const SpecVariant* variant = nullptr;
  std::size_t point = 0;  ///< into paramPoints(spec)
  std::string name;       ///< the variant's label in results: its name and the point's values
  int n0 = 0;
  double slowdown = 1.0;        ///< the scaled clock's (the spec's when it does not sweep it)
  bool slowdown_swept = false;  ///< the spec sweeps slowdown: the trial's name says it
  long seed = 0;
};

/// The expanded grid of a spec (every trial, shard or not).
std::vector<GridTrial> expandGrid(const Spec& spec);
/// "full seed 3 n0 600" (and " slowdown 4" when the spec sweeps it): how messages name a trial.
std::string trialName(const GridTrial& t);
/// Threads one trial keeps busy: 2 when a variant searches with bidijkstra-par, else 1.
int threadsPerTrial(const Spec& spec);

/// Which part of the grid a folder holds: the trials whose index i has i % count == index.
struct Shard {
  int index = 0;
  int count = 1;
  bool holds(std::size_t grid_index) const {
    return static_cast<int>(grid_index % static_cast<std::size_t>(count)) == index;
  }
};
/// Parses "I/N" (0 <= I < N); InputError naming the text otherwise.
Shard parseShard(const std::string& text);

/// The fingerprint of a spec and of this build, as JSON text: the resolved spec without its
/// `output` field, the schema version, git SHA, compiler, build type, flags and library versions.
/// Two folders may be resumed into or merged only when their fingerprints are equal.
std::string fingerprint(const Spec& spec);
/// The dotted names of the fields in which two fingerprints differ, each with both values when
/// they are short ("spec.params.eps: 0.5 -> 0.6"); empty when equal.
std::vector<std::string> fingerprintDifferences(const std::string& recorded,
                                                const std::string& current);

/// What meta.json says about a folder.
struct RunMeta {
  std::string fingerprint;  ///< JSON text, as fingerprint() writes it
  std::string spec_json;    ///< the resolved spec (with its output field)
  Shard shard;
  std::string json;  ///< the whole file
};
/// Reads DIR/meta.json; nullopt when it does not exist; InputError when it is not one strm wrote.
std::optional<RunMeta> readMeta(const std::string& folder);
/// meta.json of a new folder: provenance (build, CPU, date), learn_ms, the fingerprint, the spec
/// and the shard. `extra` (a JSON object as text, may be empty) is merged in.
std::string metaJson(const Spec& spec, const Shard& shard, double learn_ms,
                     const std::string& extra = "");

/// An exclusive lock on a run folder (flock on DIR/lock, which holds the holder's pid). A second
/// sweep on the folder is refused with an InputError naming the pid; the kernel drops the lock
/// when its process ends, so the lock of a process that died is simply taken over.
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::string& folder, bool verbose = false);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;
  /// The fd, so a forked worker can close its copy.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};
/// The pid holding DIR's lock, or 0 when no process holds it.
long lockHolder(const std::string& folder);

/// Appends `cycles` to DIR/cycles.csv, then `trial` to DIR/trials.csv, each fsynced. On any
/// failure both files are cut back to their previous length (no partial row is left) and an
/// InputError names the file and the system's reason. SIGINT/SIGTERM are held meanwhile.
void appendTrialDurably(const std::string& folder, const std::string& cycles,
                        const std::string& trial);

/// The validated rows of a run folder, read-only.
struct FolderRows {
  std::vector<std::size_t> done;  ///< grid indices of finished trials, in file order
  std::map<std::size_t, std::string> trial_line;   ///< trials.csv line of each finished trial
  std::map<std::size_t, std::string> cycle_lines;  ///< its cycles.csv lines (each with '\n')
  std::map<std::size_t, bool> success;
  int cut_lines = 0;              ///< cut-off last lines dropped (an interrupted write)
  int unfinished_cycle_rows = 0;  ///< cycles.csv rows of trials without a trials.csv row
  bool has_files = false;         ///< trials.csv exists
};
/// Reads DIR/trials.csv and DIR/cycles.csv against the spec's grid and the folder's shard. Only
/// a last line without its newline (cut by an interruption) is dropped; every complete line must
/// be a row strm wrote — the right columns, numbers where numbers belong, a trial of this grid
/// and shard, at most once, with as many cycles.csv rows as its `cycles` column says — else an
/// InputError names the file, the line and the problem.
FolderRows readFolderRows(const std::string& folder, const Spec& spec, const Shard& shard);

/// The recorded period of every cycle (s: wall_ms x slowdown) of one trial in a cycles.csv, for
/// the replay clock (`strm run --replay-clock`), in cycle order. An InputError names the file
/// when it is not a cycles.csv of this schema, holds no cycle of that trial, misses a cycle, or
/// recorded no wall time (a fixed-clock run).
std::vector<double> recordedCyclePeriods(const std::string& path, const std::string& variant,
                                         const std::string& scenario, long seed, int n0);

}  // namespace strm::experiments
