#include "experiments/run_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <tuple>

#include "core/json_io.hpp"
#include "experiments/build_info.hpp"
#include "experiments/families.hpp"
#include "experiments/schema.hpp"
#include "experiments/trial.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

std::vector<GridTrial> expandGrid(const Spec& spec) {
  const std::vector<int> n0s =
      spec.n0_sweep.empty() ? std::vector<int>{spec.planner.initial_samples} : spec.n0_sweep;
  const bool swept = !spec.slowdown_sweep.empty();
  const std::vector<double> xs =
      swept ? spec.slowdown_sweep : std::vector<double>{spec.executor.slowdown};
  const std::vector<std::vector<double>> points = paramPoints(spec);
  std::vector<GridTrial> grid;
  for (const auto& v : spec.variants)
    for (std::size_t p = 0; p < points.size(); ++p) {
      const std::string name = v.name + pointLabel(spec, points[p]);
      for (int n0 : n0s)
        for (double x : xs)
          for (long seed : spec.seeds)
            grid.push_back({grid.size(), &v, p, name, n0, x, swept, seed});
    }
  return grid;
}

std::string trialName(const GridTrial& t) {
  return t.name + " seed " + std::to_string(t.seed) + " n0 " + std::to_string(t.n0) +
         (t.slowdown_swept ? " slowdown " + csvNumber(t.slowdown) : "");
}

int threadsPerTrial(const Spec& spec) {
  int threads = 1;
  for (const auto& v : spec.variants) threads = std::max(threads, variants::registry().threads(v));
  return threads;
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = [&] {
    return InputError("--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
  };
  if (slash == std::string::npos) throw bad();
  const auto num = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad();
    return std::stoi(s);
  };
  Shard sh{num(text.substr(0, slash)), num(text.substr(slash + 1))};
  if (sh.count < 1 || sh.index >= sh.count) throw bad();
  return sh;
}

namespace {

json buildJson() {
  const BuildInfo& b = buildInfo();
  return {{"git_sha", b.git_sha},
          {"compiler", b.compiler},
          {"build_type", b.build_type},
          {"cxx_flags", b.cxx_flags},
          {"libraries",
           {{"eigen", b.eigen},
            {"fcl", b.fcl},
            {"ompl", b.ompl},
            {"box2d", b.box2d},
            {"nlohmann_json", b.nlohmann_json}}}};
}

void flatten(const json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    out[prefix] = j.dump();
  }
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string isoDate() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

std::string fingerprint(const Spec& spec) {
  json s = core::json_io::parse(spec.source_json, "the resolved spec");
  s.erase("output");
  json fp = buildJson();
  fp["schema_version"] = kSchemaVersion;
  fp["spec"] = s;
  return fp.dump();
}

std::vector<std::string> fingerprintDifferences(const std::string& recorded,
                                                const std::string& current) {
  std::map<std::string, std::string> a, b;
  flatten(core::json_io::parse(recorded, "the recorded fingerprint"), "", a);
  flatten(core::json_io::parse(current, "the fingerprint"), "", b);
  std::vector<std::string> out;
  std::set<std::string> keys;
  for (const auto& [k, v] : a) keys.insert(k);
  for (const auto& [k, v] : b) keys.insert(k);
  for (const std::string& k : keys) {
    const auto ia = a.find(k), ib = b.find(k);
    const std::string va = ia == a.end() ? "(none)" : ia->second;
    const std::string vb = ib == b.end() ? "(none)" : ib->second;
    if (va == vb) continue;
    out.push_back(va.size() + vb.size() <= 60 ? k + ": " + va + " -> " + vb : k);
  }
  return out;
}

std::optional<RunMeta> readMeta(const std::string& folder) {
  const std::string path = folder + "/meta.json";
  if (!fs::exists(path)) return std::nullopt;
  const std::string text = core::json_io::readFile(path);
  const json j = core::json_io::parse(text, path);
  if (!j.is_object() || !j.contains("fingerprint") || !j.contains("spec") || !j.contains("shard"))
    throw InputError(path + ": has no fingerprint (written by an older strm); use a fresh folder");
  RunMeta m;
  try {
    m.fingerprint = j["fingerprint"].dump();
    m.spec_json = j["spec"].dump();
    m.shard.index = j["shard"].at("index").get<int>();
    m.shard.count = j["shard"].at("count").get<int>();
  } catch (const json::exception&) {
    throw InputError(path + ": fingerprint, spec or shard malformed (damaged?)");
  }
  if (m.shard.count < 1 || m.shard.index < 0 || m.shard.index >= m.shard.count)
    throw InputError(path + ": shard malformed (damaged?)");
  m.json = text;
  return m;
}

std::string metaJson(const Spec& spec, const Shard& shard, double learn_ms,
                     const std::string& extra) {
  json j = buildJson();
  j["schema_version"] = kSchemaVersion;
  j["cpu"] = cpuModel();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["date"] = isoDate();
  j["learn_ms"] = learn_ms;
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  j["fingerprint"] = core::json_io::parse(fingerprint(spec), "the fingerprint");
  j["spec"] = core::json_io::parse(spec.source_json, "the resolved spec");
  if (!extra.empty()) j.update(core::json_io::parse(extra, "meta.json's extra fields"));
  return j.dump(1) + "\n";
}

// --- lock ---------------------------------------------------------------------------------------

namespace {
long readPid(int fd) {
  char buf[32] = {0};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::strtol(buf, nullptr, 10) : 0;
}
}  // namespace

RunFolderLock::RunFolderLock(const std::string& folder, bool verbose) {
  const std::string path = folder + "/lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(sysError(path, "opening the lock"));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const long pid = readPid(fd_);
    ::close(fd_);
    if (err == EWOULDBLOCK)
      throw InputError(folder + ": in use by another sweep (pid " + std::to_string(pid) +
                       " holds " + path + ")");
    errno = err;
    throw InputError(sysError(path, "locking"));
  }
  const long old = readPid(fd_);
  if (verbose && old > 0 && old != static_cast<long>(::getpid()))
    std::fprintf(stderr, "sweep: %s: taking over the lock of pid %ld (no longer running)\n",
                 folder.c_str(), old);
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const std::string msg = sysError(path, "writing the pid to the lock");
    ::close(fd_);
    throw InputError(msg);
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ < 0) return;
  // Emptied on a clean release: a pid found in the file later is one of a process that died.
  [[maybe_unused]] const int rc = ::ftruncate(fd_, 0);
  ::close(fd_);  // releases the flock
}

long lockHolder(const std::string& folder) {
  const std::string path = folder + "/lock";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  long holder = 0;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0)
    holder = readPid(fd);
  else
    ::flock(fd, LOCK_UN);
  ::close(fd);
  return holder;
}

void appendTrialDurably(const std::string& folder, const std::string& cycles,
                        const std::string& trial) {
  // Cycles first, then the trial row: a trial is finished exactly when its row is there.
  appendDurably({{folder + "/cycles.csv", cycles}, {folder + "/trials.csv", trial}});
}

// --- reading ------------------------------------------------------------------------------------

namespace {

/// Complete lines of a file; `cut` is set when the last line has no newline (it is not returned).
std::vector<std::string> completeLines(const std::string& path, bool& cut) {
  std::vector<std::string> lines;
  cut = false;
  const std::string text = core::json_io::readFile(path);
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') {
      lines.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  cut = start < text.size();
  return lines;
}

constexpr int column(std::string_view name) {
  for (std::size_t i = 0; i < kTrialColumns.size(); ++i)
    if (kTrialColumns[i] == name) return static_cast<int>(i);
  return -1;
}

bool isInteger(const std::string& s) {
  if (s.empty() || s.size() > 19) return false;
  const std::size_t first = s[0] == '-' ? 1 : 0;
  return first < s.size() && s.find_first_not_of("0123456789", first) == std::string::npos;
}

bool isNumber(const std::string& s) {
  if (s == "inf" || s == "-inf" || s == "nan") return true;
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

const std::set<std::string_view> kTrialText = {
    "variant",    "scenario",   "failure_reason",  "end",          "search",          "sampling",
    "view",       "loop",       "collision",       "validity",     "backend",         "clock",
    "connection", "prediction", "landmark_motion", "revalidation", "obstacle_motion", "model"};
/// 0/1 columns that may be empty (not applicable to the trial).
const std::set<std::string_view> kTrialOptionalFlag = {"homotopy_changed"};

/// The grid index of a row's trial, looked up by its key columns; an InputError naming the line
/// for malformed keys or a trial that is not in the spec's grid (or shard).
class GridIndex {
 public:
  GridIndex(const Spec& spec, const Shard& shard, const std::vector<GridTrial>& grid)
      : spec_(spec), shard_(shard) {
    // Slowdowns are matched as written (csvNumber's shortest round-trip text).
    for (const GridTrial& t : grid) index_[{t.name, t.seed, t.n0, csvNumber(t.slowdown)}] = t.index;
  }
  std::size_t of(const std::string& where, const std::string& variant, const std::string& scenario,
                 const std::string& seed, const std::string& n0,
                 const std::string& slowdown) const {
    if (!isInteger(seed)) throw InputError(where + "seed '" + seed + "' is not an integer");
    if (!isInteger(n0)) throw InputError(where + "n0 '" + n0 + "' is not an integer");
    if (!isNumber(slowdown))
      throw InputError(where + "slowdown '" + slowdown + "' is not a number");
    if (scenario != spec_.scenario)
      throw InputError(where + "scenario '" + scenario + "' is not the spec's " + spec_.scenario);
    const auto it = index_.find({variant, std::stol(seed), std::stoi(n0), slowdown});
    if (it == index_.end() || !shard_.holds(it->second))
      throw InputError(where + "trial '" + variant + " seed " + seed + " n0 " + n0 +
                       (spec_.slowdown_sweep.empty() ? "" : " slowdown " + slowdown) +
                       "' is not in this spec" + (shard_.count > 1 ? "'s shard" : ""));
    return it->second;
  }

 private:
  const Spec& spec_;
  const Shard& shard_;
  std::map<std::tuple<std::string, long, int, std::string>, std::size_t> index_;
};

std::string lineOf(const std::string& path, std::size_t line) {
  return path + " line " + std::to_string(line + 1) + ": ";
}

/// Checks one trials.csv row's cells: numbers where numbers belong, the schema version, 0/1
/// flags and an integer cycle count.
void checkTrialRow(const std::vector<std::string>& r, const std::string& where) {
  for (std::size_t c = 0; c < kTrialColumns.size(); ++c) {
    if (kTrialOptionalFlag.count(kTrialColumns[c])) {
      if (!r[c].empty() && r[c] != "0" && r[c] != "1")
        throw InputError(where + std::string(kTrialColumns[c]) + " '" + r[c] +
                         "' is not 0, 1 or empty (damaged row)");
    } else if (!kTrialText.count(kTrialColumns[c]) && !isNumber(r[c])) {
      throw InputError(where + std::string(kTrialColumns[c]) + " '" + r[c] +
                       "' is not a number (damaged row)");
    }
  }
  if (r[0] != std::to_string(kSchemaVersion))
    throw InputError(where + "schema_version " + r[0] + " is not " +
                     std::to_string(kSchemaVersion));
  const std::string& success = r[column("success")];
  if (success != "0" && success != "1")
    throw InputError(where + "success '" + success + "' is not 0 or 1 (damaged row)");
  if (!isInteger(r[column("cycles")]))
    throw InputError(where + "cycles '" + r[column("cycles")] + "' is not an integer");
}

/// Reads trials.csv's finished trials into `out`; returns the cycle count each row says, or
/// nullopt for an empty file (a folder with no rows yet: cycles.csv is not read).
std::optional<std::map<std::size_t, long>> readTrialRows(const std::string& tpath,
                                                         const GridIndex& index,
                                                         const std::vector<GridTrial>& grid,
                                                         FolderRows& out) {
  std::map<std::size_t, long> cycles_expected;
  bool cut = false;
  const std::vector<std::string> lines = completeLines(tpath, cut);
  out.cut_lines += cut;
  if (lines.empty()) {
    if (cut) throw InputError(tpath + ": header cut off (damaged); use a fresh output folder");
    return std::nullopt;
  }
  if (lines[0] != trialHeader())
    throw InputError(tpath + ": written with another schema (header differs from schema version " +
                     std::to_string(kSchemaVersion) + "); use a fresh output folder");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string where = lineOf(tpath, i);
    const auto row = splitCsv(lines[i]);
    if (!row) throw InputError(where + "a quote is left open (damaged row)");
    if (row->size() != kTrialColumns.size())
      throw InputError(where + std::to_string(row->size()) + " columns, the schema has " +
                       std::to_string(kTrialColumns.size()) + " (damaged row)");
    const auto& r = *row;
    checkTrialRow(r, where);
    const std::size_t idx = index.of(where, r[column("variant")], r[column("scenario")],
                                     r[column("seed")], r[column("n0")], r[column("slowdown")]);
    if (out.trial_line.count(idx))
      throw InputError(where + "trial '" + trialName(grid[idx]) + "' appears twice");
    out.done.push_back(idx);
    out.trial_line[idx] = lines[i];
    out.success[idx] = r[column("success")] == "1";
    cycles_expected[idx] = std::stol(r[column("cycles")]);
  }
  return cycles_expected;
}

/// Reads cycles.csv's rows of the finished trials into `out`; returns how many each has.
std::map<std::size_t, long> readCycleRows(const std::string& cpath, const GridIndex& index,
                                          FolderRows& out) {
  bool cut = false;
  const std::vector<std::string> clines = completeLines(cpath, cut);
  out.cut_lines += cut;
  if (clines.empty() || clines[0] != cycleHeader())
    throw InputError(cpath + ": written with another schema (header differs from schema version " +
                     std::to_string(kSchemaVersion) + "); use a fresh output folder");
  std::map<std::size_t, long> cycles_found;
  for (std::size_t i = 1; i < clines.size(); ++i) {
    const std::string where = lineOf(cpath, i);
    const auto row = splitCsv(clines[i]);
    if (!row) throw InputError(where + "a quote is left open (damaged row)");
    if (row->size() != kCycleColumns.size())
      throw InputError(where + std::to_string(row->size()) + " columns, the schema has " +
                       std::to_string(kCycleColumns.size()) + " (damaged row)");
    for (std::size_t c = 5; c < kCycleColumns.size(); ++c)
      if (!isNumber((*row)[c]))
        throw InputError(where + std::string(kCycleColumns[c]) + " '" + (*row)[c] +
                         "' is not a number (damaged row)");
    const std::size_t idx = index.of(where, (*row)[1], (*row)[2], (*row)[3], (*row)[4], (*row)[5]);
    if (!out.trial_line.count(idx)) {
      ++out.unfinished_cycle_rows;  // its trial was cut short: it runs again
      continue;
    }
    out.cycle_lines[idx] += clines[i] + "\n";
    ++cycles_found[idx];
  }
  return cycles_found;
}

}  // namespace

FolderRows readFolderRows(const std::string& folder, const Spec& spec, const Shard& shard) {
  FolderRows out;
  const std::string tpath = folder + "/trials.csv", cpath = folder + "/cycles.csv";
  if (!fs::exists(tpath)) return out;
  out.has_files = true;
  const std::vector<GridTrial> grid = expandGrid(spec);
  const GridIndex index(spec, shard, grid);
  const auto cycles_expected = readTrialRows(tpath, index, grid, out);
  if (!cycles_expected) return out;
  if (!fs::exists(cpath)) throw InputError(cpath + ": missing (trials.csv is there)");
  std::map<std::size_t, long> cycles_found = readCycleRows(cpath, index, out);
  for (const auto& [idx, n] : *cycles_expected)
    if (cycles_found[idx] != n)
      throw InputError(cpath + ": " + std::to_string(cycles_found[idx]) + " rows of trial '" +
                       trialName(grid[idx]) + "', its trials.csv row says " + std::to_string(n) +
                       " cycles (damaged)");
  return out;
}

std::vector<double> recordedCyclePeriods(const std::string& path, const std::string& variant,
                                         const std::string& scenario, long seed, int n0) {
  bool cut = false;
  const std::vector<std::string> lines = completeLines(path, cut);
  // Columns by the file's own header: the ones read here are in every schema since version 3.
  const auto header = lines.empty() ? std::nullopt : splitCsv(lines[0]);
  const auto column = [&](std::string_view name) {
    return header ? static_cast<std::size_t>(std::find(header->begin(), header->end(), name) -
                                             header->begin())
                  : 0;
  };
  const bool readable = header && !header->empty() && header->front() == "schema_version" &&
                        std::all_of(kCycleColumns.begin(), kCycleColumns.begin() + 9,
                                    [&](std::string_view c) { return column(c) < header->size(); });
  if (!readable)
    throw InputError(path +
                     ": not a cycles.csv (no header of schema version 3 or later; a .csv.gz "
                     "must be gunzipped first)");
  const std::size_t c_variant = column("variant"), c_scenario = column("scenario"),
                    c_seed = column("seed"), c_n0 = column("n0"), c_slowdown = column("slowdown"),
                    c_cycle = column("cycle"), c_wall = column("wall_ms");
  std::map<long, double> periods;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string where = path + " line " + std::to_string(i + 1) + ": ";
    const auto row = splitCsv(lines[i]);
    if (!row || row->size() != header->size())
      throw InputError(where + "not a row of " + std::to_string(header->size()) +
                       " columns (damaged row)");
    const auto& r = *row;
    if (r[c_variant] != variant || r[c_scenario] != scenario || r[c_seed] != std::to_string(seed) ||
        r[c_n0] != std::to_string(n0))
      continue;
    for (const std::size_t c : {c_slowdown, c_cycle, c_wall})
      if (!isNumber(r[c]))
        throw InputError(where + (*header)[c] + " '" + r[c] + "' is not a number (damaged row)");
    const long cycle = std::stol(r[c_cycle]);
    const double period = std::stod(r[c_wall]) * std::stod(r[c_slowdown]) / 1000.0;
    if (!periods.emplace(cycle, period).second)
      throw InputError(where + "cycle " + std::to_string(cycle) +
                       " appears twice for this trial (several slowdowns?)");
  }
  const std::string trial = "variant " + variant + ", scenario " + scenario + ", seed " +
                            std::to_string(seed) + ", n0 " + std::to_string(n0);
  if (periods.empty()) throw InputError(path + ": no cycles of " + trial);
  std::vector<double> out;
  for (const auto& [cycle, period] : periods) {
    if (cycle != static_cast<long>(out.size()))
      throw InputError(path + ": cycle " + std::to_string(out.size()) + " of " + trial +
                       " is missing");
    out.push_back(period);
  }
  if (std::all_of(out.begin(), out.end(), [](double p) { return p == 0.0; }))
    throw InputError(path + ": the cycles of " + trial +
                     " record no wall time (a fixed-clock run); nothing to replay");
  return out;
}

}  // namespace strm::experiments
