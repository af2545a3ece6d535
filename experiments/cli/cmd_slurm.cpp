// strm slurm: a sharded sweep as a Slurm job array, and the merge job that waits for it.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "core/json_io.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/run_folder.hpp"
#include "experiments/spec.hpp"

namespace strm::cli {

namespace fs = std::filesystem;
using core::InputError;

namespace {

/// The text in single quotes for sh (a quote inside becomes '\'').
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs a shell command, returning its stdout+stderr; InputError (naming the command's first
/// word) when it cannot run or exits non-zero.
std::string runCommand(const std::string& command, const std::string& what) {
  std::FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) throw InputError("strm slurm: cannot run " + what);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  for (char& c : out)
    if (c == '\n') c = ' ';
  if (status != 0)
    throw InputError("strm slurm: " + what + " failed (exit " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "): " + out);
  return out;
}

void checkToken(const std::string& value, const std::string& flag, const std::string& allowed) {
  if (value.empty() || value.find_first_not_of(allowed) != std::string::npos)
    throw InputError("strm slurm: --" + flag + " '" + value +
                     "' holds a character Slurm does not " + "take there");
}

/// What the job's scripts say: the spec, the shards, the binary and the Slurm options.
struct Job {
  const experiments::Spec& spec;
  fs::path dir;
  long shards = 0;
  int cpus = 1;
  std::string strm;    ///< this binary
  std::string common;  ///< the #SBATCH lines both jobs share
  std::string specPath() const { return (dir / "spec.json").string(); }
  std::string arrayPath() const { return (dir / "array.sbatch").string(); }
  std::string mergePath() const { return (dir / "merge.sbatch").string(); }
  std::string submitPath() const { return (dir / "submit.sh").string(); }
};

/// Makes DIR/logs and DIR/shards and writes DIR/spec.json; refuses a folder of another spec.
void prepareJobFolder(const Job& job) {
  std::error_code ec;
  fs::create_directories(job.dir / "logs", ec);
  if (!ec) fs::create_directories(job.dir / "shards", ec);
  if (ec)
    throw InputError("strm slurm: " + job.dir.string() + ": cannot create the folder (" +
                     ec.message() + ")");
  const std::string resolved = job.spec.source_json + "\n";
  if (fs::exists(job.specPath()) && core::json_io::readFile(job.specPath()) != resolved)
    throw InputError("strm slurm: " + job.dir.string() +
                     " holds the job of another spec (spec.json differs); use a fresh --out");
  experiments::writeFileDurably(job.specPath(), resolved);
}

/// The array job: one `strm sweep --shard I/N` per task.
std::string arrayScript(const Job& job) {
  const std::string n = std::to_string(job.shards);
  return "#!/bin/bash\n"
         "# strm sweep of " +
         job.spec.name + " as " + n +
         " shards, one array task each (strm slurm).\n"
         "#SBATCH --job-name=strm-" +
         job.spec.name +
         "\n"
         "#SBATCH --array=0-" +
         std::to_string(job.shards - 1) +
         "\n"
         "#SBATCH --cpus-per-task=" +
         std::to_string(job.cpus) + "\n" + job.common +
         "#SBATCH --output=" + (job.dir / "logs").string() +
         "/shard-%a.log\n"
         "set -euo pipefail\n"
         "exec " +
         shellQuoted(job.strm) + " sweep " + shellQuoted(job.specPath()) +
         " --shard \"$SLURM_ARRAY_TASK_ID/" + n + "\" --output " +
         shellQuoted((job.dir / "shards").string()) + "/\"$SLURM_ARRAY_TASK_ID\"\n";
}

/// The merge job: `strm merge` of every shard folder.
std::string mergeScript(const Job& job) {
  std::string folders;
  for (long i = 0; i < job.shards; ++i)
    folders.append(" ").append(shellQuoted((job.dir / "shards" / std::to_string(i)).string()));
  return "#!/bin/bash\n"
         "# Merges the shards of " +
         job.spec.name +
         " once every array task succeeded (strm slurm).\n"
         "#SBATCH --job-name=strm-" +
         job.spec.name +
         "-merge\n"
         "#SBATCH --cpus-per-task=1\n" +
         job.common + "#SBATCH --output=" + (job.dir / "logs").string() +
         "/merge.log\n"
         "set -euo pipefail\n"
         "exec " +
         shellQuoted(job.strm) + " merge " + shellQuoted((job.dir / "merged").string()) + folders +
         "\n";
}

/// submit.sh: the array, then the merge job that waits for all of it to succeed.
std::string submitScript(const Job& job) {
  return "#!/bin/bash\n"
         "# Submits the array, then the merge job that waits for all of it to succeed.\n"
         "set -euo pipefail\n"
         "array=$(sbatch --parsable " +
         shellQuoted(job.arrayPath()) +
         ")\n"
         "array=${array%%;*}\n"
         "merge=$(sbatch --parsable --dependency=afterok:$array " +
         shellQuoted(job.mergePath()) +
         ")\n"
         "echo \"array job $array, merge job ${merge%%;*}\"\n";
}

/// Submits both jobs with sbatch now and prints their ids.
void submit(const Job& job) {
  std::string array_id = runCommand("sbatch --parsable " + shellQuoted(job.arrayPath()), "sbatch");
  array_id = array_id.substr(0, array_id.find(';'));
  if (array_id.empty() || array_id.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("strm slurm: sbatch printed '" + array_id + "', not a job id");
  std::string merge_id = runCommand(
      "sbatch --parsable --dependency=afterok:" + array_id + " " + shellQuoted(job.mergePath()),
      "sbatch (merge job)");
  merge_id = merge_id.substr(0, merge_id.find(';'));
  std::printf("array job %s (%ld tasks), merge job %s (afterok:%s)\n", array_id.c_str(), job.shards,
              merge_id.c_str(), array_id.c_str());
  std::printf("logs: %s; progress: strm status %s/*; merged run folder: %s\n",
              (job.dir / "logs").string().c_str(), (job.dir / "shards").string().c_str(),
              (job.dir / "merged").string().c_str());
}

}  // namespace

int cmdSlurm(int argc, char** argv, const variants::Registry&) {
  Args args(
      "slurm", "SPEC.json --out DIR [--shards N] [--partition P] [--time T] [--submit]",
      "Writes a Slurm job array that runs SPEC as N shards (one array task per shard, each\n"
      "`strm sweep --shard I/N` into DIR/shards/I, logs in DIR/logs/), and a merge job that\n"
      "depends on the array (afterok) and runs `strm merge DIR/merged DIR/shards/*`.\n"
      "Real-clock trials get --cpus-per-task equal to the threads a trial uses, so no two\n"
      "trials share a core; fixed-clock trials get one CPU. DIR/submit.sh submits both;\n"
      "--submit does so now (sbatch) and prints the job ids. Resubmitting resumes the shards.");
  args.positional("SPEC.json", "the experiment spec", 1, 1)
      .option("out", "DIR", "folder of the job: spec, scripts, logs, shards, merged run", {}, true)
      .option("shards", "N", "array tasks (at most the number of trials)", "4")
      .option("partition", "P", "Slurm partition (default: the cluster's default)")
      .option("time", "T", "time limit of each array task, Slurm syntax (e.g. 2:00:00)")
      .flag("submit", "submit with sbatch now and print the job ids");
  if (!args.parse(argc, argv)) return 0;
  const experiments::Spec spec = experiments::loadSpec(args.positionals()[0]);
  const long trials = static_cast<long>(experiments::expandGrid(spec).size());
  const long shards = static_cast<long>(args.integer("shards", 1, 1000000));
  if (shards > trials)
    throw InputError("strm slurm: --shards must be in [1, " + std::to_string(trials) +
                     "] (the spec has " + std::to_string(trials) + " trials), got " +
                     args.str("shards"));
  if (args.given("partition"))
    checkToken(args.str("partition"), "partition",
               "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.,");
  if (args.given("time")) checkToken(args.str("time"), "time", "0123456789:-");

  const int cpus =
      core::measuresWallTime(spec.executor.clock) ? experiments::threadsPerTrial(spec) : 1;
  Job job{spec, fs::absolute(args.str("out")), shards, cpus, "", "#SBATCH --ntasks=1\n"};
  prepareJobFolder(job);
  job.strm = fs::read_symlink("/proc/self/exe").string();
  if (args.given("partition")) job.common += "#SBATCH --partition=" + args.str("partition") + "\n";
  if (args.given("time")) job.common += "#SBATCH --time=" + args.str("time") + "\n";
  experiments::writeFileDurably(job.arrayPath(), arrayScript(job));
  experiments::writeFileDurably(job.mergePath(), mergeScript(job));
  experiments::writeFileDurably(job.submitPath(), submitScript(job));
  std::printf("wrote %s, %s and %s (%ld shards, %d CPU%s per task)\n", job.arrayPath().c_str(),
              job.mergePath().c_str(), job.submitPath().c_str(), shards, job.cpus,
              job.cpus == 1 ? "" : "s");
  if (!args.isSet("submit")) {
    std::printf("submit with: bash %s\n", shellQuoted(job.submitPath()).c_str());
    return 0;
  }
  submit(job);
  return 0;
}

}  // namespace strm::cli
