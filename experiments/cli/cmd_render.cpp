// strm render: a picture of one trial.
#include <cstdio>

#include "core/json_io.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/render.hpp"

namespace strm::cli {

int cmdRender(int argc, char** argv, const variants::Registry& registry) {
  Args args(
      "render", "[--scenario nav2d|baxter] [--seed N] [--variant NAME] --out FILE.svg [options]",
      "Runs one trial like `strm run` and draws it as an SVG.\n"
      "nav2d (Fig. 6 style): obstacles, beacon before and after its jump, goal and regions, the\n"
      "demonstrations, the roadmap (faint), a few plans along the way (dashed) and the executed\n"
      "path coloured by task step.\n"
      "baxter: top (x-y), side (x-z) and front (y-z) views of the scene (table, bucket, roll,\n"
      "lamp shade, torso; the bowl dashed where it started, solid where it moved), the\n"
      "demonstrations' spoon-tip paths, the executed spoon-tip path coloured by task step with\n"
      "markers where the bowl moved and where the dump happened, and the arm's links at the\n"
      "start, the bowl's move, the dump and the end; below, the spoon's tilt and the tip's\n"
      "distance to the bowl against time, with the demonstrations' for comparison.");
  addTrialFlags(args, registry);
  args.option("out", "FILE", "SVG file to write", std::nullopt, true);
  if (!args.parse(argc, argv)) return 0;
  PreparedTrial prep;
  prepareTrial(args, prep, registry);
  checkWritable(args.str("out"));
  prep.setup.capture_roadmap = true;
  const experiments::TrialOutcome o = experiments::runTrial(prep.setup);
  const core::DemoSet demos = prep.setup.family->demonstrations(
      static_cast<long>(args.integer("demo-seed", 0, experiments::kMaxSeed)));
  core::json_io::writeFile(args.str("out"), experiments::renderTrial(prep.setup, o, demos));
  std::printf("%s: %s%s; wrote %s\n", prep.setup.variant.name.c_str(),
              o.result.verdict.success ? "success" : "failure: ", o.result.verdict.reason.c_str(),
              args.str("out").c_str());
  return 0;
}

}  // namespace strm::cli
