// strm params: the trial parameters, from their one declaration (experiments/params.hpp).
#include <cstdio>

#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/params.hpp"

namespace strm::cli {

int cmdParams(int argc, char** argv, const variants::Registry&) {
  Args args("params", "[--markdown]",
            "Lists every trial parameter: its key in a spec's \"params\" object, its flag on\n"
            "strm run / render / baseline, the accepted range, each family's default and its\n"
            "meaning. --markdown prints the table docs/specs.md carries (tests check they match).");
  args.flag("markdown", "print docs/specs.md's Markdown table");
  if (!args.parse(argc, argv)) return 0;
  const std::string text =
      args.isSet("markdown") ? experiments::paramsMarkdown() : experiments::paramsHelp();
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace strm::cli
