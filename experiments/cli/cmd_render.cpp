// strm render: a picture of one trial.
#include <cstdio>

#include "core/json_io.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/render.hpp"

namespace strm::cli {

int cmdRender(int argc, char** argv) {
  Args args(
      "render", "[--scenario nav2d] [--seed N] [--variant NAME] --out FILE.svg [options]",
      "Runs one trial like `strm run` and draws it as a Fig. 6-style SVG: obstacles, beacon\n"
      "before and after its jump, goal and regions, the demonstrations, the roadmap (faint),\n"
      "a few plans along the way (dashed) and the executed path coloured by task step.");
  addTrialFlags(args);
  args.option("out", "FILE", "SVG file to write", std::nullopt, true);
  if (!args.parse(argc, argv)) return 0;
  PreparedTrial prep;
  prepareTrial(args, prep);
  if (prep.setup.family->name != "nav2d")
    throw core::InputError("strm render: only --scenario nav2d can be drawn so far");
  prep.setup.capture_roadmap = true;
  const experiments::TrialOutcome o = experiments::runTrial(prep.setup);
  const core::DemoSet demos = prep.setup.family->demonstrations(args.integer("demo-seed"));
  core::json_io::writeFile(args.str("out"), experiments::renderNav2d(prep.setup, o, demos));
  std::printf("%s: %s%s; wrote %s\n", prep.setup.variant.name.c_str(),
              o.result.verdict.success ? "success" : "failure: ", o.result.verdict.reason.c_str(),
              args.str("out").c_str());
  return 0;
}

}  // namespace strm::cli
