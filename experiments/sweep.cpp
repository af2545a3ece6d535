#include "experiments/sweep.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/json_io.hpp"
#include "experiments/build_info.hpp"
#include "experiments/paper.hpp"
#include "experiments/schema.hpp"
#include "experiments/trial.hpp"

namespace strm::experiments {

namespace fs = std::filesystem;
using core::InputError;

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// Complete lines of a file (a last line without its newline — cut by an interruption — dropped).
std::vector<std::string> completeLines(const std::string& path) {
  std::vector<std::string> lines;
  if (!fs::exists(path)) return lines;
  const std::string text = core::json_io::readFile(path);
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') {
      lines.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  return lines;
}

std::string trialKey(const std::string& variant, const std::string& scenario, long seed, int n0) {
  return variant + "|" + scenario + "|" + std::to_string(seed) + "|" + std::to_string(n0);
}

struct Column {
  std::map<std::string, int> index;
  explicit Column(const std::string& header) {
    const auto names = splitCsv(header);
    for (std::size_t i = 0; i < names.size(); ++i) index[names[i]] = static_cast<int>(i);
  }
  const std::string& get(const std::vector<std::string>& row, const std::string& name) const {
    return row.at(static_cast<std::size_t>(index.at(name)));
  }
};

/// Reads trials.csv, checks its header and drops a cut-off last line; rewrites cycles.csv keeping
/// only the rows of finished trials. Returns the keys of finished trials.
std::set<std::string> prepareFolder(const std::string& folder) {
  const std::string trials = folder + "/trials.csv", cycles = folder + "/cycles.csv";
  std::set<std::string> done;
  std::vector<std::string> lines = completeLines(trials);
  if (lines.empty()) {
    core::json_io::writeFile(trials, trialHeader() + "\n");
    core::json_io::writeFile(cycles, cycleHeader() + "\n");
    return done;
  }
  if (lines[0] != trialHeader())
    throw InputError(trials + ": written with another schema (header differs from schema version " +
                     std::to_string(kSchemaVersion) + "); use a fresh output folder");
  const Column col(lines[0]);
  std::string kept = lines[0] + "\n";
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto row = splitCsv(lines[i]);
    if (row.size() != kTrialColumns.size()) continue;  // damaged row: run that trial again
    done.insert(trialKey(col.get(row, "variant"), col.get(row, "scenario"),
                         std::stol(col.get(row, "seed")), std::stoi(col.get(row, "n0"))));
    kept += lines[i] + "\n";
  }
  core::json_io::writeFile(trials, kept);
  std::vector<std::string> clines = completeLines(cycles);
  std::string ckept = cycleHeader() + "\n";
  if (!clines.empty() && clines[0] != cycleHeader())
    throw InputError(cycles + ": written with another schema; use a fresh output folder");
  if (!clines.empty()) {
    const Column ccol(clines[0]);
    for (std::size_t i = 1; i < clines.size(); ++i) {
      const auto row = splitCsv(clines[i]);
      if (row.size() != kCycleColumns.size()) continue;
      if (done.count(trialKey(ccol.get(row, "variant"), ccol.get(row, "scenario"),
                              std::stol(ccol.get(row, "seed")), std::stoi(ccol.get(row, "n0")))))
        ckept += clines[i] + "\n";
    }
  }
  core::json_io::writeFile(cycles, ckept);
  return done;
}

void appendAndSync(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw InputError(path + ": cannot append");
  std::fwrite(text.data(), 1, text.size(), f);
  std::fflush(f);
  std::fclose(f);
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

void writeMeta(const std::string& folder, const Spec& spec, double learn_ms) {
  const BuildInfo& b = buildInfo();
  nlohmann::json j;
  j["schema_version"] = kSchemaVersion;
  j["git_sha"] = b.git_sha;
  j["compiler"] = b.compiler;
  j["build_type"] = b.build_type;
  j["cxx_flags"] = b.cxx_flags;
  j["libraries"] = {{"eigen", b.eigen},
                    {"fcl", b.fcl},
                    {"ompl", b.ompl},
                    {"box2d", b.box2d},
                    {"nlohmann_json", b.nlohmann_json}};
  j["cpu"] = cpuModel();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["date"] = isoDate();
  j["learn_ms"] = learn_ms;
  j["spec"] = nlohmann::json::parse(spec.source_json);
  core::json_io::writeFile(folder + "/meta.json", j.dump(1) + "\n");
}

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

}  // namespace

SweepReport runSweep(const Spec& spec, const SweepOptions& options) {
  SweepReport report;
  report.folder = options.output.empty() ? spec.output : options.output;
  fs::create_directories(report.folder);
  const std::set<std::string> done = prepareFolder(report.folder);

  const Family& fam = family(spec.scenario);
  const auto t_learn = std::chrono::steady_clock::now();
  const core::TaskModel model =
      core::learnTaskModel(fam.demonstrations(spec.demo_seed), spec.learn);
  const double learn_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_learn).count();
  writeMeta(report.folder, spec, learn_ms);

  const std::vector<int> n0s =
      spec.n0_sweep.empty() ? std::vector<int>{spec.planner.initial_samples} : spec.n0_sweep;
  struct Job {
    const variants::VariantSpec* variant;
    int n0;
    long seed;
  };
  std::vector<Job> todo;
  for (const auto& v : spec.variants)
    for (int n0 : n0s)
      for (long seed : spec.seeds) {
        ++report.trials_total;
        if (done.count(trialKey(v.name, fam.name, seed, n0))) {
          ++report.trials_skipped;
          continue;
        }
        todo.push_back({&v, n0, seed});
      }
  if (report.trials_skipped > 0 && options.progress)
    std::fprintf(stderr, "sweep: resuming %s: %d of %d trials already done\n",
                 report.folder.c_str(), report.trials_skipped, report.trials_total);

  const auto t_start = std::chrono::steady_clock::now();
  int successes = 0;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (options.max_trials >= 0 && report.trials_run >= options.max_trials) break;
    TrialSetup setup;
    setup.family = &fam;
    setup.model = &model;
    setup.variant = *todo[i].variant;
    setup.planner = spec.planner;
    setup.planner.initial_samples = todo[i].n0;
    setup.executor = spec.executor;
    setup.seed = todo[i].seed;
    setup.learn_ms = learn_ms;
    const TrialOutcome outcome = runTrial(setup);
    // Cycles first, then the trial row: a trial is finished exactly when its row is there.
    appendAndSync(report.folder + "/cycles.csv", cycleRows(setup, outcome));
    appendAndSync(report.folder + "/trials.csv", trialRow(setup, outcome) + "\n");
    ++report.trials_run;
    if (outcome.result.verdict.success) ++successes;
    if (options.progress) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      const double left = elapsed / report.trials_run * static_cast<double>(todo.size() - i - 1);
      const int width = 24;
      const int done_now = report.trials_skipped + report.trials_run;
      const int filled = width * done_now / std::max(1, report.trials_total);
      const UpdateStats u = updateStats(outcome.result.cycles);
      std::fprintf(
          stderr, "[%s%s] %d/%d  %s seed %ld n0 %d: %s%s  (%d/%d ok, %.0f ms/update, %s left)\n",
          std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done_now,
          report.trials_total, setup.variant.name.c_str(), setup.seed, todo[i].n0,
          outcome.result.verdict.success ? "success" : "fail",
          outcome.result.verdict.success ? ""
                                         : (" (" + outcome.result.verdict.reason + ")").c_str(),
          successes, report.trials_run, u.mean, duration(left).c_str());
    }
  }
  writeSummary(report.folder, spec);
  return report;
}

std::string writeSummary(const std::string& folder, const Spec& spec) {
  const std::vector<std::string> lines = completeLines(folder + "/trials.csv");
  if (lines.empty()) throw InputError(folder + "/trials.csv: missing or empty");
  const Column col(lines[0]);
  struct Agg {
    int n = 0, ok = 0;
    double pauses = 0, update = 0, p95 = 0, vertices = 0, settled = 0;
  };
  std::map<std::string, Agg> agg;  // key: variant|n0
  std::vector<std::string> order;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto row = splitCsv(lines[i]);
    if (row.size() != kTrialColumns.size()) continue;
    const std::string key = col.get(row, "variant") + "|" + col.get(row, "n0");
    if (!agg.count(key)) order.push_back(key);
    Agg& a = agg[key];
    ++a.n;
    a.ok += col.get(row, "success") == "1";
    a.pauses += std::stod(col.get(row, "pauses"));
    a.update += std::stod(col.get(row, "update_mean_ms"));
    a.p95 += std::stod(col.get(row, "update_p95_ms"));
    a.vertices += std::stod(col.get(row, "roadmap_vertices"));
    a.settled += std::stod(col.get(row, "settled_mean"));
  }
  std::ostringstream md;
  char buf[512];
  md << "# " << spec.name << " (" << spec.scenario << ")\n\n";
  md << "Ours beside the paper's (Bowen & Alterovitz 2014"
     << (spec.scenario == "baxter" ? ", Fig. 9" : ", §V-A") << "). Update period = wall time of a "
     << "whole replanning cycle; pauses = cycles past the " << spec.executor.deadline * 1000
     << " ms deadline.\n\n";
  md << "| variant | n0 | trials | success | paper success | pauses | paper pauses | update ms "
        "(mean) "
        "| paper update ms | update ms (p95) | settled/search | roadmap size |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& key : order) {
    const Agg& a = agg[key];
    const std::string variant = key.substr(0, key.find('|'));
    const std::string n0 = key.substr(key.find('|') + 1);
    const auto paper = paperRow(spec.scenario, variant);
    const std::string ps =
        paper ? std::to_string(int(std::lround(paper->success_rate * 100))) + "%" : "";
    const std::string pp = paper && paper->pauses ? csvNumber(*paper->pauses) : (paper ? "–" : "");
    const std::string pu =
        paper && paper->update_ms ? csvNumber(*paper->update_ms) : (paper ? "–" : "");
    std::snprintf(
        buf, sizeof buf,
        "| %s | %s | %d | %d/%d (%.0f%%) | %s | %.1f | %s | %.1f | %s | %.1f | %.0f | %.0f |\n",
        variant.c_str(), n0.c_str(), a.n, a.ok, a.n, 100.0 * a.ok / a.n, ps.c_str(), a.pauses / a.n,
        pp.c_str(), a.update / a.n, pu.c_str(), a.p95 / a.n, a.settled / a.n, a.vertices / a.n);
    md << buf;
  }
  md << "\nReproduce: `strm sweep " << spec.name << ".json` (resolved spec in meta.json).\n";
  const std::string text = md.str();
  core::json_io::writeFile(folder + "/summary.md", text);
  return text;
}

}  // namespace strm::experiments
