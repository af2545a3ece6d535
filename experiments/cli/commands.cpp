#include "experiments/cli/commands.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

#include "core/types.hpp"

namespace strm::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> kCommands = {
      {"learn", "learn a task model from demonstrations", cmdLearn},
      {"run", "one closed-loop trial, summarised", cmdRun},
      {"render", "a Fig. 6-style SVG of one trial", cmdRender},
      {"sweep", "run an experiment spec into a run folder (resumable)", cmdSweep},
      {"merge", "merge the shard folders of a sweep into one run folder", cmdMerge},
      {"status", "finished, failed and remaining trials of run folders", cmdStatus},
      {"db", "run folders into one SQLite database (trials, cycles, runs)", cmdDb},
      {"slurm", "a Slurm job array (one task per shard) and its merge job", cmdSlurm},
      {"reproduce", "the paper's tables, side by side with the paper (the main job)", cmdReproduce},
      {"variants", "list named variants, policy axes and scenario families", cmdVariants},
      {"params", "list the trial parameters (spec keys, flags, ranges, defaults)", cmdParams},
      {"plan", "one search on a scenario roadmap; --dump-graph writes the product graph", cmdPlan},
      {"fk", "forward kinematics of a robot at a configuration", cmdFk},
      {"baseline", "OMPL planners vs strm on the same learned cost, cost against time",
       cmdBaseline},
  };
  return kCommands;
}

namespace {
void printUsage(std::FILE* out) {
  std::fprintf(out,
               "usage: strm COMMAND [options]   (strm COMMAND --help for a command's options)\n\n"
               "strm: closed-loop global motion planning for learned tasks (Bowen & Alterovitz, "
               "IROS 2014),\nas a benchmark and ablation framework.\n\ncommands:\n");
  for (const Command& c : commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
}
}  // namespace

std::string errorLine(const std::string& command, std::string message) {
  // Messages thrown deeper may already carry a prefix; print exactly one.
  for (const std::string& prefix : {"strm " + command + ": ", std::string("strm: ")})
    while (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return "strm " + command + ": " + message;
}

int run(int argc, char** argv, const variants::Registry& registry) {
  if (argc < 2) {
    printUsage(stderr);
    return 2;
  }
  const char* name = argv[1];
  if (!std::strcmp(name, "--help") || !std::strcmp(name, "-h") || !std::strcmp(name, "help")) {
    printUsage(stdout);
    return 0;
  }
  for (const Command& c : commands()) {
    if (std::strcmp(c.name, name) != 0) continue;
    try {
      return c.run(argc - 1, argv + 1, registry);
    } catch (const core::InputError& e) {
      std::fprintf(stderr, "%s\n", errorLine(name, e.what()).c_str());
      return 2;
    } catch (const std::filesystem::filesystem_error& e) {
      // A path the user named cannot be created, read or written: bad input, not a bug.
      std::fprintf(stderr, "%s\n",
                   errorLine(name, e.path1().string() + ": " + e.code().message()).c_str());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n",
                   errorLine(name, std::string("internal error: ") + e.what()).c_str());
      return 3;
    }
  }
  std::fprintf(stderr, "strm: unknown command '%s' (strm --help lists them)\n", name);
  return 2;
}

}  // namespace strm::cli
