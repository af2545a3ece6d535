#include "experiments/sweep.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "core/json_io.hpp"
#include "experiments/paper.hpp"
#include "experiments/schema.hpp"
#include "experiments/trial.hpp"

namespace strm::experiments {

namespace fs = std::filesystem;
using core::InputError;

namespace {

// --- signals ------------------------------------------------------------------------------------

volatile std::sig_atomic_t g_stop = 0;

extern "C" void onStopSignal(int sig) {
  if (g_stop != 0) {
    static const char msg[] = "strm sweep: second signal: the trial in progress is dropped\n";
    [[maybe_unused]] const ssize_t n = ::write(2, msg, sizeof msg - 1);
    ::_exit(128 + sig);
  }
  g_stop = sig;
  static const char msg[] =
      "strm sweep: stopping after the trial in progress (a second signal drops it)\n";
  [[maybe_unused]] const ssize_t n = ::write(2, msg, sizeof msg - 1);
}

/// Installs the stop handler for SIGINT and SIGTERM (no SA_RESTART: a waiting poll() wakes up),
/// restoring the previous handlers at the end.
class StopSignals {
 public:
  explicit StopSignals(bool active) : active_(active) {
    if (!active_) return;
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    if (!active_) return;
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  bool active_;
  struct sigaction old_int_ {
  }, old_term_{};
};

// --- one trial ----------------------------------------------------------------------------------

/// What a finished trial leaves: its rows and what the progress line shows.
struct TrialRows {
  std::string trial, cycles, reason;
  bool success = false;
  double update_mean_ms = 0.0;
};

/// The learning parameters of the family in `learn`, as a spec spells them: what tells two
/// models of one spec apart (its other learn settings are the family's, equal for every trial).
nlohmann::json learnParams(const Spec& spec, const core::LearnSettings& learn) {
  TrialSettings s;
  s.learn = learn;
  nlohmann::json j = nlohmann::json::object();
  for (const Param& p : params())
    if (p.group == ParamGroup::learn && appliesTo(p, spec.scenario)) j[p.name] = paramToJson(p, s);
  return j;
}

/// The models a sweep's trials plan with: one per distinct learn setting of its trials (the
/// learning parameters at the trial's point, with its variant's model when it sets one), in the
/// order the grid first needs them; learned before any trial (and any worker) starts.
struct Models {
  std::vector<core::TaskModel> model;
  std::vector<core::LearnSettings> learn;  ///< what each was learned with
  std::vector<double> learn_ms;
  std::vector<std::size_t> of_trial;  ///< by GridTrial::index
  std::size_t of(const GridTrial& t) const { return of_trial.at(t.index); }
};

Models learnModels(const Spec& spec, const Family& fam, const std::vector<GridTrial>& grid) {
  Models m;
  const std::vector<std::vector<double>> points = paramPoints(spec);
  std::map<std::string, std::size_t> by_key;
  m.of_trial.resize(grid.size());
  for (const GridTrial& t : grid) {
    const core::LearnSettings learn = settingsAt(spec, *t.variant, points.at(t.point)).learn;
    const auto [it, added] = by_key.emplace(learnParams(spec, learn).dump(), m.model.size());
    m.of_trial.at(t.index) = it->second;
    if (!added) continue;
    const auto t0 = std::chrono::steady_clock::now();
    m.model.push_back(
        core::learnTaskModel(familyDemonstrations(fam, spec.demo_seed, learn), learn));
    m.learn.push_back(learn);
    m.learn_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return m;
}

/// meta.json's "models": every model the sweep learned, its kind, learn time and parameters.
nlohmann::json modelsJson(const Spec& spec, const Models& models) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < models.model.size(); ++i)
    out.push_back({{"model", core::modelKindName(models.learn[i].model)},
                   {"learn_ms", models.learn_ms[i]},
                   {"learn", learnParams(spec, models.learn[i])}});
  return out;
}

TrialRows runOne(const Spec& spec, const Family& fam, const Models& models, const GridTrial& t) {
  const std::vector<double> point = paramPoints(spec).at(t.point);
  const TrialSettings settings = settingsAt(spec, *t.variant, point);
  TrialSetup setup;
  setup.family = &fam;
  setup.model = &models.model.at(models.of(t));
  setup.model_kind = settings.learn.model;
  setup.variant = *t.variant;
  setup.variant.name = t.name;
  setup.planner = settings.planner;
  setup.planner.initial_samples = t.n0;
  setup.executor = settings.executor;
  setup.scenario = settings.scenario;
  setup.executor.slowdown = t.slowdown;
  setup.seed = t.seed;
  setup.learn_ms = models.learn_ms.at(models.of(t));
  const TrialOutcome outcome = runTrial(setup);
  TrialRows rows;
  rows.trial = trialRow(setup, outcome) + "\n";
  rows.cycles = cycleRows(setup, outcome);
  rows.success = outcome.result.verdict.success;
  rows.reason = outcome.result.verdict.reason;
  rows.update_mean_ms = updateStats(outcome.result.cycles).mean;
  return rows;
}

// --- worker processes (--jobs) ------------------------------------------------------------------

bool writeFd(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

/// Reads exactly n bytes; false on end of file or error (EINTR retried unless `stop` is set).
bool readFd(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

bool writeString(int fd, const std::string& s) {
  const std::uint64_t n = s.size();
  return writeFd(fd, &n, sizeof n) && writeFd(fd, s.data(), s.size());
}

bool readString(int fd, std::string& s) {
  std::uint64_t n = 0;
  if (!readFd(fd, &n, sizeof n) || n > (1ull << 34)) return false;
  s.resize(n);
  return readFd(fd, s.data(), n);
}

/// A forked worker: reads grid indices from `cmd`, answers each with 'R' + its rows (or 'E' + a
/// message) on `res`; ends at end of file. Never returns.
[[noreturn]] void workerMain(int cmd, int res, const Spec& spec, const Family& fam,
                             const Models& models, const std::vector<GridTrial>& grid) {
  ::signal(SIGINT, SIG_IGN);  // the parent decides when to stop
  ::signal(SIGTERM, SIG_IGN);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::uint64_t idx = 0;
  while (readFd(cmd, &idx, sizeof idx)) {
    std::string reply;
    char kind = 'R';
    TrialRows rows;
    try {
      rows = runOne(spec, fam, models, grid.at(idx));
    } catch (const std::exception& e) {
      kind = 'E';
      rows.reason = e.what();
    }
    const char ok = rows.success ? 1 : 0;
    if (!writeFd(res, &kind, 1) || !writeFd(res, &idx, sizeof idx) || !writeFd(res, &ok, 1) ||
        !writeString(res, rows.trial) || !writeString(res, rows.cycles) ||
        !writeString(res, rows.reason) ||
        !writeFd(res, &rows.update_mean_ms, sizeof rows.update_mean_ms))
      ::_exit(3);
  }
  ::_exit(0);
}

struct Worker {
  pid_t pid = -1;
  int cmd = -1, res = -1;
  bool busy = false;
};

/// J forked workers; the destructor ends them (closing their input, then SIGKILL if `abort`).
class WorkerPool {
 public:
  WorkerPool(int jobs, int lock_fd, const Spec& spec, const Family& fam, const Models& models,
             const std::vector<GridTrial>& grid) {
    std::fflush(nullptr);
    for (int j = 0; j < jobs; ++j) {
      int c[2], r[2];
      if (::pipe2(c, O_CLOEXEC) != 0 || ::pipe2(r, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        ::close(lock_fd);
        for (const Worker& w : workers_) {
          ::close(w.cmd);
          ::close(w.res);
        }
        ::close(c[1]);
        ::close(r[0]);
        workerMain(c[0], r[1], spec, fam, models, grid);
      }
      ::close(c[0]);
      ::close(r[1]);
      workers_.push_back({pid, c[1], r[0], false});
    }
  }
  ~WorkerPool() {
    for (Worker& w : workers_) {
      ::close(w.cmd);
      ::close(w.res);
      if (abort_) ::kill(w.pid, SIGKILL);
    }
    for (Worker& w : workers_) ::waitpid(w.pid, nullptr, 0);
  }
  std::vector<Worker>& workers() { return workers_; }
  void setAbort(bool a) { abort_ = a; }

 private:
  std::vector<Worker> workers_;
  bool abort_ = true;
};

// --- progress -----------------------------------------------------------------------------------

std::string duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(std::fmod(s, 3600) / 60));
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(std::fmod(s, 60)));
  else
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

void refuseNameWithLineBreak(const Spec& spec) {
  for (const auto& v : spec.variants)
    if (v.name.find_first_of("\n\r") != std::string::npos)
      throw InputError("variant name '" + v.name +
                       "' holds a line break (not allowed in CSV rows)");
}

// --- the steps of a sweep -----------------------------------------------------------------------

/// Refuses, before anything is touched, options the sweep cannot honour.
void checkOptions(const Spec& spec, const SweepOptions& options) {
  if (options.jobs < 1) throw InputError("--jobs must be at least 1");
  if (options.max_trials < -1) throw InputError("max_trials must be >= 0 (or -1 for all)");
  refuseNameWithLineBreak(spec);
  const int threads = threadsPerTrial(spec);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto points = paramPoints(spec);
  const bool wall = std::any_of(points.begin(), points.end(), [&](const std::vector<double>& p) {
    return core::measuresWallTime(settingsAt(spec, p).executor.clock);
  });
  if (options.jobs > 1 && wall && options.jobs * threads > cores)
    throw InputError("--jobs " + std::to_string(options.jobs) + ": a real-clock sweep's timings " +
                     "need a core per search thread (" + std::to_string(threads) +
                     " per trial), and this machine has " + std::to_string(cores) +
                     " cores; use --jobs " + std::to_string(std::max(1, cores / threads)) +
                     " or less, or the fixed clock");
}

/// What a run folder holds for a sweep to resume: its meta.json (none in a new folder) and its
/// finished rows.
struct Resumable {
  std::optional<RunMeta> meta;
  FolderRows rows;
};

/// Reads what the folder holds, read-only; an InputError when the sweep may not resume into it:
/// another spec, build or shard wrote it, its rows are of another schema or damaged, or it has
/// rows but no meta.json.
Resumable readResumable(const std::string& folder, const Spec& spec, const Shard& shard) {
  Resumable r;
  r.meta = readMeta(folder);
  if (r.meta) {
    const auto diff = fingerprintDifferences(r.meta->fingerprint, fingerprint(spec));
    if (!diff.empty()) {
      std::string list;
      for (const std::string& d : diff) list += (list.empty() ? "" : "; ") + d;
      throw InputError(folder + ": written by another spec or build (" + list +
                       "); use a fresh output folder");
    }
    if (r.meta->shard.count != shard.count || r.meta->shard.index != shard.index)
      throw InputError(folder + ": holds shard " + std::to_string(r.meta->shard.index) + "/" +
                       std::to_string(r.meta->shard.count) + ", not " +
                       std::to_string(shard.index) + "/" + std::to_string(shard.count));
  }
  r.rows = readFolderRows(folder, spec, shard);
  if (!r.meta && !r.rows.done.empty())
    throw InputError(folder + ": trials.csv has rows but there is no meta.json; " +
                     "use a fresh output folder");
  return r;
}

/// Rewrites trials.csv and cycles.csv with the finished trials' rows when they are missing or
/// hold cut lines or the cycles of unfinished trials.
void keepFinishedRows(const std::string& folder, const FolderRows& rows) {
  if (rows.has_files && rows.cut_lines == 0 && rows.unfinished_cycle_rows == 0) return;
  std::string trials = trialHeader() + "\n", cycles = cycleHeader() + "\n";
  for (std::size_t idx : rows.done) {
    trials += rows.trial_line.at(idx) + "\n";
    cycles += rows.cycle_lines.count(idx) ? rows.cycle_lines.at(idx) : "";
  }
  writeFileDurably(folder + "/cycles.csv", cycles);
  writeFileDurably(folder + "/trials.csv", trials);
}

/// The grid indices this call runs, in grid order: the shard's trials not done yet, at most
/// max_trials of them. Counts the shard's trials and the skipped ones into `report`.
std::vector<std::size_t> trialsToRun(const std::vector<GridTrial>& grid, const FolderRows& rows,
                                     const SweepOptions& options, SweepReport& report) {
  const std::set<std::size_t> done(rows.done.begin(), rows.done.end());
  std::vector<std::size_t> todo;
  for (const GridTrial& t : grid) {
    if (!options.shard.holds(t.index)) continue;
    ++report.trials_total;
    if (done.count(t.index))
      ++report.trials_skipped;
    else
      todo.push_back(t.index);
  }
  if (options.max_trials >= 0 && todo.size() > static_cast<std::size_t>(options.max_trials))
    todo.resize(static_cast<std::size_t>(options.max_trials));
  return todo;
}

/// Writes each finished trial's rows durably, counts it and prints its progress line.
class TrialRecorder {
 public:
  TrialRecorder(SweepReport& report, const SweepOptions& options,
                const std::vector<GridTrial>& grid, std::size_t todo)
      : report_(report), options_(options), grid_(grid), todo_(todo) {}

  void operator()(std::size_t idx, const TrialRows& r) {
    appendTrialDurably(report_.folder, r.cycles, r.trial);
    ++report_.trials_run;
    if (r.success) ++successes_;
    if (options_.progress) printProgress(idx, r);
    if (options_.on_trial) {
      SweepProgress p;
      p.done = report_.trials_skipped + report_.trials_run;
      p.total = report_.trials_total;
      p.run_now = report_.trials_run;
      p.successes_now = successes_;
      p.trial = trialName(grid_[idx]);
      p.success = r.success;
      p.failure_reason = r.reason;
      p.update_mean_ms = r.update_mean_ms;
      if (!options_.on_trial(p)) report_.stopped_by_callback = true;
    }
  }
  /// A signal (when the sweep handles them) or the callback asked to stop.
  bool stopping() const {
    return (options_.handle_signals && g_stop != 0) || report_.stopped_by_callback;
  }

 private:
  void printProgress(std::size_t idx, const TrialRows& r) const {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = elapsed / report_.trials_run *
                        static_cast<double>(todo_ - static_cast<std::size_t>(report_.trials_run));
    const int width = 24;
    const int done_now = report_.trials_skipped + report_.trials_run;
    const int filled = width * done_now / std::max(1, report_.trials_total);
    std::fprintf(stderr, "[%s%s] %d/%d  %s: %s%s  (%d/%d ok, %.0f ms/update, %s left)\n",
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                 done_now, report_.trials_total, trialName(grid_[idx]).c_str(),
                 r.success ? "success" : "fail", r.success ? "" : (" (" + r.reason + ")").c_str(),
                 successes_, report_.trials_run, r.update_mean_ms, duration(left).c_str());
  }

  SweepReport& report_;
  const SweepOptions& options_;
  const std::vector<GridTrial>& grid_;
  const std::size_t todo_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  int successes_ = 0;
};

/// What every trial of a sweep shares: the spec, its family and the learned model.
struct SweepContext {
  const Spec& spec;
  const Family& fam;
  const Models& models;
  const std::vector<GridTrial>& grid;
};

/// Hands the next trial of `todo` to every idle worker (none once stopping); false when no
/// worker is busy afterwards.
bool dispatch(WorkerPool& pool, const std::vector<std::size_t>& todo, std::size_t& next,
              bool stopping, std::vector<pollfd>& fds, std::vector<Worker*>& polled) {
  fds.clear();
  polled.clear();
  for (Worker& w : pool.workers()) {
    if (!w.busy && !stopping && next < todo.size()) {
      const std::uint64_t idx = todo[next++];
      if (!writeFd(w.cmd, &idx, sizeof idx))
        throw std::runtime_error("sweep worker " + std::to_string(w.pid) + " is gone");
      w.busy = true;
    }
    if (w.busy) {
      fds.push_back({w.res, POLLIN, 0});
      polled.push_back(&w);
    }
  }
  return !fds.empty();
}

/// Reads a worker's answer (its grid index and rows) and marks it idle; a worker that died or
/// whose trial threw ends the sweep.
std::pair<std::size_t, TrialRows> collect(Worker& w, const std::vector<GridTrial>& grid,
                                          const std::map<std::size_t, std::size_t>& position) {
  char kind = 0, ok = 0;
  std::uint64_t idx = 0;
  TrialRows r;
  if (!readFd(w.res, &kind, 1) || !readFd(w.res, &idx, sizeof idx) || !readFd(w.res, &ok, 1) ||
      !readString(w.res, r.trial) || !readString(w.res, r.cycles) || !readString(w.res, r.reason) ||
      !readFd(w.res, &r.update_mean_ms, sizeof r.update_mean_ms) || !position.count(idx))
    throw std::runtime_error("sweep worker " + std::to_string(w.pid) +
                             " ended in the middle of a trial");
  if (kind == 'E') throw std::runtime_error("trial '" + trialName(grid[idx]) + "': " + r.reason);
  r.success = ok != 0;
  w.busy = false;
  return {position.at(idx), std::move(r)};
}

/// Runs `todo` one trial after another in this process.
void runHere(const SweepContext& c, const std::vector<std::size_t>& todo, const SweepOptions&,
             TrialRecorder& record) {
  for (std::size_t idx : todo) {
    if (record.stopping()) break;
    record(idx, runOne(c.spec, c.fam, c.models, c.grid[idx]));
  }
}

/// Runs `todo` in worker processes. They run trials in any order; rows are written in grid order
/// (a finished trial waits for the ones before it), so the files are those a one-process sweep
/// writes.
void runInWorkers(const SweepContext& c, const std::vector<std::size_t>& todo, int lock_fd,
                  const SweepOptions& options, TrialRecorder& record) {
  WorkerPool pool(std::min<int>(options.jobs, static_cast<int>(todo.size())), lock_fd, c.spec,
                  c.fam, c.models, c.grid);
  std::size_t next_dispatch = 0, next_write = 0;
  std::map<std::size_t, TrialRows> finished;  // by position in todo
  std::map<std::size_t, std::size_t> position;
  for (std::size_t p = 0; p < todo.size(); ++p) position[todo[p]] = p;
  std::vector<pollfd> fds;
  std::vector<Worker*> polled;
  while (next_write < todo.size()) {
    const bool stopping = record.stopping();
    if (!dispatch(pool, todo, next_dispatch, stopping, fds, polled))
      break;  // stopping, nothing in progress
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < fds.size(); ++i)
      if (fds[i].revents) finished.insert(collect(*polled[i], c.grid, position));
    while (finished.count(next_write)) {
      record(todo[next_write], finished.at(next_write));
      finished.erase(next_write++);
    }
  }
  pool.setAbort(false);
}

}  // namespace

SweepReport runSweep(const Spec& spec, const SweepOptions& options) {
  SweepReport report;
  report.folder = options.output.empty() ? spec.output : options.output;
  checkOptions(spec, options);
  const StopSignals signals(options.handle_signals);  // from here on no signal kills mid-write
  // A sweep refused for what the folder holds leaves it as it was: checked before the lock is
  // made, then read again under it (another sweep may have written in between).
  (void)readResumable(report.folder, spec, options.shard);
  {
    std::error_code ec;
    fs::create_directories(report.folder, ec);
    if (ec)
      throw InputError(report.folder + ": cannot create the run folder (" + ec.message() + ")");
  }
  const RunFolderLock lock(report.folder, options.progress);
  const Resumable folder = readResumable(report.folder, spec, options.shard);
  keepFinishedRows(report.folder, folder.rows);

  const Family& fam = family(spec.scenario);
  const std::vector<GridTrial> grid = expandGrid(spec);
  const Models models = learnModels(spec, fam, grid);
  if (!folder.meta)
    writeFileDurably(report.folder + "/meta.json",
                     metaJson(spec, options.shard, models.learn_ms.front(),
                              nlohmann::json{{"models", modelsJson(spec, models)}}.dump()));

  const std::vector<std::size_t> todo = trialsToRun(grid, folder.rows, options, report);
  if (report.trials_skipped > 0 && options.progress)
    std::fprintf(stderr, "sweep: resuming %s: %d of %d trials already done\n",
                 report.folder.c_str(), report.trials_skipped, report.trials_total);
  TrialRecorder record(report, options, grid, todo.size());
  const SweepContext context{spec, fam, models, grid};
  if (options.jobs == 1 || todo.size() <= 1)
    runHere(context, todo, options, record);
  else
    runInWorkers(context, todo, lock.fd(), options, record);
  if (options.handle_signals) report.stopped_by = g_stop;
  writeSummary(report.folder, spec);
  return report;
}

namespace {

/// One row of summary.md: the trials of one variant x n0 x slowdown, summed.
struct Aggregate {
  int n = 0, ok = 0, homotopy_known = 0, homotopy_changed = 0;
  double pauses = 0, update = 0, p95 = 0, vertices = 0, settled = 0;
};

/// The finished trials summed per variant x n0 x slowdown, in grid order.
struct Aggregates {
  std::map<std::string, Aggregate> by_key;  // key: variant|n0|slowdown
  std::vector<std::tuple<std::string, int, double>> order;
  static std::string key(const std::string& v, int n0, double x) {
    return v + "|" + std::to_string(n0) + "|" + csvNumber(x);
  }
  const Aggregate& at(const std::string& v, int n0, double x) const {
    return by_key.at(key(v, n0, x));
  }
};

Aggregates aggregate(const std::vector<GridTrial>& grid, const FolderRows& rows) {
  const auto cell = [](const std::vector<std::string>& row,
                       std::string_view name) -> const std::string& {
    for (std::size_t i = 0; i < kTrialColumns.size(); ++i)
      if (kTrialColumns[i] == name) return row.at(i);
    throw std::logic_error("no column " + std::string(name));
  };
  const auto get = [&](const std::vector<std::string>& row, std::string_view name) {
    return std::stod(cell(row, name));
  };
  Aggregates out;
  for (const GridTrial& t : grid) {
    if (!rows.trial_line.count(t.index)) continue;
    const auto row = *splitCsv(rows.trial_line.at(t.index));
    const std::string key = Aggregates::key(t.name, t.n0, t.slowdown);
    if (!out.by_key.count(key)) out.order.emplace_back(t.name, t.n0, t.slowdown);
    Aggregate& a = out.by_key[key];
    ++a.n;
    a.ok += rows.success.at(t.index);
    a.pauses += get(row, "pauses");
    a.update += get(row, "update_mean_ms");
    a.p95 += get(row, "update_p95_ms");
    a.vertices += get(row, "roadmap_vertices");
    a.settled += get(row, "settled_mean");
    const std::string h = cell(row, "homotopy_changed");
    if (!h.empty()) {
      ++a.homotopy_known;
      a.homotopy_changed += h == "1";
    }
  }
  return out;
}

/// What the summary says about the spec before its table: the paper's figure, the seeds, the
/// obstacle placement, the clock.
void summaryPreamble(std::ostringstream& md, const Spec& spec) {
  md << "# " << spec.name << " (" << spec.scenario << ")\n\n";
  md << "Ours beside the paper's (Bowen & Alterovitz 2014"
     << (spec.scenario == "baxter" ? ", Fig. 9" : ", §V-A") << "). Update period = wall time of a "
     << "whole replanning cycle; pauses = cycles past the " << spec.executor.deadline * 1000
     << " ms deadline.\n\n";
  const auto [lo, hi] = std::minmax_element(spec.seeds.begin(), spec.seeds.end());
  const std::string range = std::to_string(*lo) + "-" + std::to_string(*hi) + ", " +
                            std::to_string(spec.seeds.size()) + " seeds";
  if (spec.seed_set == "report")
    md << "Seeds: report seeds (" << range << "), none of which any setting was tuned on "
       << "(docs/design.md §12).\n\n";
  else if (spec.seed_set == "development")
    md << "Seeds: **development seeds** (" << range << ") — settings were tuned on seeds "
       << "0-999; these are not report results (docs/design.md §12).\n\n";
  else
    md << "Seeds: **neither report nor development seeds** (" << range << ").\n\n";
  if (spec.scenario == "nav2d")
    md << "Obstacle placement: "
       << (spec.scenario_settings.nav2d_placement == Nav2dPlacement::paper
               ? "paper (anywhere but over the start, the goal and the beacon disc)"
               : "clear-loop (none within jump + r_b + clearance of the beacon)")
       << ".\n\n";
  md << "Success with its 95% Wilson score interval; the paper's likewise.\n\n";
  if (!spec.slowdown_sweep.empty())
    md << "Scaled clock: a row's variant says its slowdown X; simulated time advanced X x each "
          "cycle's measured wall time, and the update periods shown are the measured ones (the "
          "simulated machine's are X times longer).\n\n";
}

std::string rowLabel(const Spec& spec, const std::string& variant, double slowdown) {
  return spec.slowdown_sweep.empty() ? variant
                                     : variant + " (slowdown " + csvNumber(slowdown) + ")";
}

/// The table: ours beside the paper's, one row per variant x n0 x slowdown.
void summaryTable(std::ostringstream& md, const Spec& spec, const Aggregates& aggs) {
  md << "| variant | n0 | trials | success | paper success | pauses | paper pauses | update ms "
        "(mean) "
        "| paper update ms | update ms (p95) | settled/search | roadmap size |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  char buf[512];
  for (const auto& [variant, n0, x] : aggs.order) {
    const Aggregate& a = aggs.at(variant, n0, x);
    const auto paper = paperRow(spec.scenario, variant);
    const std::string ps =
        paper ? successText(static_cast<int>(std::lround(paper->success_rate * paper->trials)),
                            paper->trials)
              : "";
    const std::string pp = paper && paper->pauses ? csvNumber(*paper->pauses) : (paper ? "–" : "");
    const std::string pu =
        paper && paper->update_ms ? csvNumber(*paper->update_ms) : (paper ? "–" : "");
    std::snprintf(buf, sizeof buf,
                  "| %s | %d | %d | %s | %s | %.1f | %s | %.1f | %s | %.1f | %.0f | %.0f |\n",
                  rowLabel(spec, variant, x).c_str(), n0, a.n, successText(a.ok, a.n).c_str(),
                  ps.c_str(), a.pauses / a.n, pp.c_str(), a.update / a.n, pu.c_str(), a.p95 / a.n,
                  a.settled / a.n, a.vertices / a.n);
    md << buf;
  }
}

/// How often the homotopy class changed after the beacon's jump (nav2d trials that jumped).
void summaryHomotopy(std::ostringstream& md, const Spec& spec, const Aggregates& aggs) {
  bool any_homotopy = false;
  for (const auto& [key, a] : aggs.by_key) any_homotopy = any_homotopy || a.homotopy_known > 0;
  if (!any_homotopy) return;
  md << "\nHomotopy class changed after the beacon's jump (executed path vs the plan followed "
        "at the jump, relative to the obstacles; trials that jumped and reached the end; the "
        "paper: \"most\"):\n\n";
  for (const auto& [variant, n0, x] : aggs.order) {
    const Aggregate& a = aggs.at(variant, n0, x);
    md << "- " << rowLabel(spec, variant, x) << " (n0 " << n0 << "): " << a.homotopy_changed
       << " of " << a.homotopy_known << "\n";
  }
}

}  // namespace

std::string writeSummary(const std::string& folder, const Spec& spec) {
  const std::vector<GridTrial> grid = expandGrid(spec);
  const std::optional<RunMeta> meta = readMeta(folder);
  const FolderRows rows = readFolderRows(folder, spec, meta ? meta->shard : Shard{});
  if (!rows.has_files) throw InputError(folder + "/trials.csv: missing");
  const Aggregates aggs = aggregate(grid, rows);
  std::ostringstream md;
  summaryPreamble(md, spec);
  summaryTable(md, spec, aggs);
  summaryHomotopy(md, spec, aggs);
  md << "\nReproduce: `strm sweep " << spec.name << ".json` (resolved spec in meta.json).\n";
  const std::string text = md.str();
  writeFileDurably(folder + "/summary.md", text);
  return text;
}

// --- merge and status ---------------------------------------------------------------------------

namespace {

Spec specOfMeta(const RunMeta& meta, const std::string& folder) {
  return parseSpec(meta.spec_json, folder + "/meta.json: spec", "merged");
}

std::string nameList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 8; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 8) out += ", and " + std::to_string(names.size() - 8) + " more";
  return out;
}

/// A shard folder being merged.
struct Part {
  std::string folder;
  RunMeta meta;
  FolderRows rows;
};

/// The shard folders and the spec they ran; refused unless every folder is a finished-writing run
/// folder of the first one's spec and build.
std::vector<Part> readParts(const std::vector<std::string>& folders, std::optional<Spec>& spec) {
  std::vector<Part> parts;
  for (const std::string& f : folders) {
    if (!fs::is_directory(f)) throw InputError(f + ": not a folder");
    const std::optional<RunMeta> meta = readMeta(f);
    if (!meta) throw InputError(f + ": no meta.json (not a run folder)");
    if (!spec) spec = specOfMeta(*meta, f);
    const auto diff = fingerprintDifferences(
        parts.empty() ? meta->fingerprint : parts.front().meta.fingerprint, meta->fingerprint);
    if (!diff.empty())
      throw InputError(f + ": another spec or build than " + parts.front().folder + " (" +
                       nameList(diff) + "); refusing to merge");
    if (const long pid = lockHolder(f))
      throw InputError(f + ": still being written (pid " + std::to_string(pid) + ")");
    parts.push_back({f, *meta, readFolderRows(f, *spec, meta->shard)});
  }
  // This build must be the shards' too: the merged meta.json names one build. (The spec part is
  // the shards' own, taken as recorded.)
  std::vector<std::string> diff;
  for (const std::string& d :
       fingerprintDifferences(parts.front().meta.fingerprint, fingerprint(*spec)))
    if (d.rfind("spec.", 0) != 0) diff.push_back(d);
  if (!diff.empty())
    throw InputError(parts.front().folder + ": written by another build than this strm (" +
                     nameList(diff) + "); merge with the strm that ran the shards");
  return parts;
}

/// The part holding each trial of the grid; refused when a trial is in two parts or in none
/// (naming the trials and the shards no folder holds).
std::map<std::size_t, const Part*> ownerOfEachTrial(const std::vector<Part>& parts,
                                                    const std::vector<GridTrial>& grid) {
  std::map<std::size_t, const Part*> owner;
  std::vector<std::string> duplicates, missing;
  for (const Part& p : parts)
    for (std::size_t idx : p.rows.done)
      if (!owner.emplace(idx, &p).second)
        duplicates.push_back(trialName(grid[idx]) + " (" + owner.at(idx)->folder + " and " +
                             p.folder + ")");
  if (!duplicates.empty())
    throw InputError("merge: " + std::to_string(duplicates.size()) +
                     " trials appear in two folders: " + nameList(duplicates));
  std::set<std::string> absent_shards;
  for (const GridTrial& t : grid)
    if (!owner.count(t.index)) {
      missing.push_back(trialName(t));
      bool covered = false;
      for (const Part& p : parts) covered = covered || p.meta.shard.holds(t.index);
      if (!covered) {
        const int n = parts.front().meta.shard.count;
        absent_shards.insert(std::to_string(t.index % static_cast<std::size_t>(n)) + "/" +
                             std::to_string(n));
      }
    }
  if (!missing.empty()) {
    std::string why;
    for (const std::string& s : absent_shards) why += (why.empty() ? "" : ", ") + s;
    throw InputError(
        "merge: " + std::to_string(missing.size()) + " trials missing: " + nameList(missing) +
        (why.empty() ? " (their shards are unfinished)" : " (no folder holds shard " + why + ")"));
  }
  return owner;
}

/// Refuses a merge into a folder that holds a run already.
void refuseARunIn(const std::string& out) {
  for (const char* f : {"trials.csv", "cycles.csv", "meta.json"})
    if (fs::exists(out + "/" + f))
      throw InputError(out + ": holds a run already (" + f + "); merge into a fresh folder");
}

/// The merged folder's meta.json: the first part's, with where every part came from.
std::string mergedMeta(const Spec& spec, const std::vector<Part>& parts) {
  nlohmann::json extra, from = nlohmann::json::array();
  for (const Part& p : parts) {
    const nlohmann::json m = core::json_io::parse(p.meta.json, p.folder + "/meta.json");
    from.push_back({{"folder", fs::absolute(p.folder).string()},
                    {"shard", m["shard"]},
                    {"cpu", m.value("cpu", "")},
                    {"hardware_threads", m.value("hardware_threads", 0)},
                    {"date", m.value("date", "")},
                    {"learn_ms", m.value("learn_ms", 0.0)}});
  }
  extra["merged_from"] = from;
  const std::string first_meta = parts.front().folder + "/meta.json";
  extra["fingerprint"] = core::json_io::parse(parts.front().meta.fingerprint, first_meta);
  extra["spec"] = core::json_io::parse(parts.front().meta.spec_json, first_meta);
  const nlohmann::json first = core::json_io::parse(parts.front().meta.json, first_meta);
  if (first.contains("models")) extra["models"] = first["models"];  // every shard learned them
  return metaJson(spec, Shard{}, first.value("learn_ms", 0.0), extra.dump());
}

}  // namespace

MergeReport mergeRuns(const std::string& out, const std::vector<std::string>& folders) {
  if (folders.empty()) throw InputError("merge: no shard folder given");
  std::optional<Spec> spec;
  const std::vector<Part> parts = readParts(folders, spec);
  const std::vector<GridTrial> grid = expandGrid(*spec);
  const std::map<std::size_t, const Part*> owner = ownerOfEachTrial(parts, grid);
  // Refused before the folder and its lock are made (a refusal changes nothing), and again under
  // the lock.
  refuseARunIn(out);
  {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError(out + ": cannot create the run folder (" + ec.message() + ")");
  }
  const RunFolderLock lock(out);
  refuseARunIn(out);
  std::string trials = trialHeader() + "\n", cycles = cycleHeader() + "\n";
  for (const GridTrial& t : grid) {
    const Part& p = *owner.at(t.index);
    trials += p.rows.trial_line.at(t.index) + "\n";
    if (p.rows.cycle_lines.count(t.index)) cycles += p.rows.cycle_lines.at(t.index);
  }
  const std::string meta = mergedMeta(*spec, parts);
  writeFileDurably(out + "/cycles.csv", cycles);
  writeFileDurably(out + "/trials.csv", trials);
  writeFileDurably(out + "/meta.json", meta);
  writeSummary(out, *spec);
  return {static_cast<int>(grid.size()), static_cast<int>(parts.size())};
}

std::string runStatus(const std::vector<std::string>& folders) {
  std::ostringstream o;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-40s %7s %8s %6s %9s  %s\n", "folder", "shard", "finished",
                "failed", "remaining", "state");
  o << buf;
  int total_done = 0, total_failed = 0, total_left = 0;
  for (const std::string& f : folders) {
    if (fs::exists(f) && !fs::is_directory(f)) throw InputError(f + ": not a folder");
    const std::optional<RunMeta> meta = fs::exists(f) ? readMeta(f) : std::nullopt;
    if (!meta) {  // a shard whose sweep has not started (or not learned its model) yet
      std::snprintf(buf, sizeof buf, "%-40s %7s %8s %6s %9s  %s\n", f.c_str(), "?", "0", "0", "?",
                    "not started");
      o << buf;
      continue;
    }
    const Spec spec = specOfMeta(*meta, f);
    const FolderRows rows = readFolderRows(f, spec, meta->shard);
    int expected = 0;
    for (const GridTrial& t : expandGrid(spec)) expected += meta->shard.holds(t.index);
    int failed = 0;
    for (const auto& [idx, ok] : rows.success) failed += !ok;
    const int finished = static_cast<int>(rows.done.size());
    const long pid = lockHolder(f);
    const std::string state = pid ? "running (pid " + std::to_string(pid) + ")"
                                  : (finished == expected ? "complete" : "stopped");
    std::snprintf(
        buf, sizeof buf, "%-40s %7s %8d %6d %9d  %s\n", f.c_str(),
        (std::to_string(meta->shard.index) + "/" + std::to_string(meta->shard.count)).c_str(),
        finished, failed, expected - finished, state.c_str());
    o << buf;
    total_done += finished;
    total_failed += failed;
    total_left += expected - finished;
  }
  std::snprintf(buf, sizeof buf, "%-40s %7s %8d %6d %9d\n", "total", "", total_done, total_failed,
                total_left);
  o << buf;
  return o.str();
}

}  // namespace strm::experiments
