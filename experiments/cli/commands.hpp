#pragma once
// The strm subcommands. Each takes (argc, argv) with argv[0] = the subcommand name, prints to
// stdout/stderr and returns the process exit code; InputError propagates to run(). Each is given
// the registry the variant names refer to (variants::registry() for strm itself; a test may hand
// run() one extended by its own policy).
#include <string>
#include <vector>

#include "variants/registry.hpp"

namespace strm::cli {

int cmdLearn(int argc, char** argv, const variants::Registry&);
int cmdFk(int argc, char** argv, const variants::Registry&);
int cmdRun(int argc, char** argv, const variants::Registry& registry);
int cmdRender(int argc, char** argv, const variants::Registry& registry);
int cmdSweep(int argc, char** argv, const variants::Registry&);
int cmdMerge(int argc, char** argv, const variants::Registry&);
int cmdStatus(int argc, char** argv, const variants::Registry&);
int cmdSlurm(int argc, char** argv, const variants::Registry&);
int cmdReproduce(int argc, char** argv, const variants::Registry&);
int cmdVariants(int argc, char** argv, const variants::Registry& registry);
int cmdParams(int argc, char** argv, const variants::Registry&);
int cmdPlan(int argc, char** argv, const variants::Registry&);
int cmdBaseline(int argc, char** argv, const variants::Registry&);
int cmdDb(int argc, char** argv, const variants::Registry&);

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv, const variants::Registry& registry);
};

/// Every subcommand, in the order `strm --help` lists them (explicit, no static registration).
const std::vector<Command>& commands();

/// Entry point: dispatches argv[1]; turns InputError (and a filesystem error on a path the user
/// gave) into one line "strm COMMAND: <message>" and exit code 2, anything else into exit 3.
int run(int argc, char** argv, const variants::Registry& registry = variants::registry());
/// The one-line message run() prints: "strm COMMAND: " once, then `message` without any prefix
/// of its own and with line breaks turned into spaces.
std::string errorLine(const std::string& command, std::string message);

}  // namespace strm::cli
