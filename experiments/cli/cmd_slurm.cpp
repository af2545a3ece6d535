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

  std::error_code ec;
  const fs::path dir = fs::absolute(args.str("out"));
  fs::create_directories(dir / "logs", ec);
  if (!ec) fs::create_directories(dir / "shards", ec);
  if (ec)
    throw InputError("strm slurm: " + dir.string() + ": cannot create the folder (" + ec.message() +
                     ")");
  const std::string spec_path = (dir / "spec.json").string();
  const std::string resolved = spec.source_json + "\n";
  if (fs::exists(spec_path) && core::json_io::readFile(spec_path) != resolved)
    throw InputError("strm slurm: " + dir.string() +
                     " holds the job of another spec (spec.json differs); use a fresh --out");
  experiments::writeFileDurably(spec_path, resolved);

  const std::string strm = fs::read_symlink("/proc/self/exe").string();
  const bool real = core::measuresWallTime(spec.executor.clock);
  const int cpus = real ? experiments::threadsPerTrial(spec) : 1;
  std::string common = "#SBATCH --ntasks=1\n";
  if (args.given("partition")) common += "#SBATCH --partition=" + args.str("partition") + "\n";
  if (args.given("time")) common += "#SBATCH --time=" + args.str("time") + "\n";
  const std::string n = std::to_string(shards);
  const std::string array =
      "#!/bin/bash\n"
      "# strm sweep of " +
      spec.name + " as " + n +
      " shards, one array task each (strm slurm).\n"
      "#SBATCH --job-name=strm-" +
      spec.name +
      "\n"
      "#SBATCH --array=0-" +
      std::to_string(shards - 1) +
      "\n"
      "#SBATCH --cpus-per-task=" +
      std::to_string(cpus) + "\n" + common + "#SBATCH --output=" + (dir / "logs").string() +
      "/shard-%a.log\n"
      "set -euo pipefail\n"
      "exec " +
      shellQuoted(strm) + " sweep " + shellQuoted(spec_path) + " --shard \"$SLURM_ARRAY_TASK_ID/" +
      n + "\" --output " + shellQuoted((dir / "shards").string()) + "/\"$SLURM_ARRAY_TASK_ID\"\n";
  std::string folders;
  for (long i = 0; i < shards; ++i)
    folders.append(" ").append(shellQuoted((dir / "shards" / std::to_string(i)).string()));
  const std::string merge =
      "#!/bin/bash\n"
      "# Merges the shards of " +
      spec.name +
      " once every array task succeeded (strm slurm).\n"
      "#SBATCH --job-name=strm-" +
      spec.name +
      "-merge\n"
      "#SBATCH --cpus-per-task=1\n" +
      common + "#SBATCH --output=" + (dir / "logs").string() +
      "/merge.log\n"
      "set -euo pipefail\n"
      "exec " +
      shellQuoted(strm) + " merge " + shellQuoted((dir / "merged").string()) + folders + "\n";
  const std::string array_path = (dir / "array.sbatch").string();
  const std::string merge_path = (dir / "merge.sbatch").string();
  const std::string submit =
      "#!/bin/bash\n"
      "# Submits the array, then the merge job that waits for all of it to succeed.\n"
      "set -euo pipefail\n"
      "array=$(sbatch --parsable " +
      shellQuoted(array_path) +
      ")\n"
      "array=${array%%;*}\n"
      "merge=$(sbatch --parsable --dependency=afterok:$array " +
      shellQuoted(merge_path) +
      ")\n"
      "echo \"array job $array, merge job ${merge%%;*}\"\n";
  experiments::writeFileDurably(array_path, array);
  experiments::writeFileDurably(merge_path, merge);
  experiments::writeFileDurably((dir / "submit.sh").string(), submit);
  std::printf("wrote %s, %s and %s (%ld shards, %d CPU%s per task)\n", array_path.c_str(),
              merge_path.c_str(), (dir / "submit.sh").string().c_str(), shards, cpus,
              cpus == 1 ? "" : "s");
  if (!args.isSet("submit")) {
    std::printf("submit with: bash %s\n", shellQuoted((dir / "submit.sh").string()).c_str());
    return 0;
  }
  std::string array_id = runCommand("sbatch --parsable " + shellQuoted(array_path), "sbatch");
  array_id = array_id.substr(0, array_id.find(';'));
  if (array_id.empty() || array_id.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("strm slurm: sbatch printed '" + array_id + "', not a job id");
  std::string merge_id = runCommand(
      "sbatch --parsable --dependency=afterok:" + array_id + " " + shellQuoted(merge_path),
      "sbatch (merge job)");
  merge_id = merge_id.substr(0, merge_id.find(';'));
  std::printf("array job %s (%ld tasks), merge job %s (afterok:%s)\n", array_id.c_str(), shards,
              merge_id.c_str(), array_id.c_str());
  std::printf("logs: %s; progress: strm status %s/*; merged run folder: %s\n",
              (dir / "logs").string().c_str(), (dir / "shards").string().c_str(),
              (dir / "merged").string().c_str());
  return 0;
}

}  // namespace strm::cli
