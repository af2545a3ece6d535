// strm learn: demonstrations -> task model (DESIGN §3).
#include <cstdio>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"

namespace strm::cli {

int cmdLearn(int argc, char** argv) {
  Args args("learn", "(--demos FILE | --task NAME) --out MODEL.json [options]",
            "Learns a left-to-right HMM task model by segmental k-means (DESIGN §3) from a\n"
            "demonstrations file (format: core/demonstration.hpp) and writes it as JSON.");
  args.option("demos", "FILE", "demonstrations file (strm-demos JSON)")
      .option("out", "FILE", "where to write the learned model", std::nullopt, true)
      .option("states", "S", "number of HMM states (time steps)", "20")
      .option("shrinkage", "LAMBDA", "added to each covariance diagonal (feature units^2)", "1e-4")
      .option("max-iterations", "N", "cap on segmental k-means rounds", "100");
  if (!args.parse(argc, argv)) return 0;
  if (!args.given("demos")) throw core::InputError("strm learn: give --demos FILE");
  const core::DemoSet demos = core::loadDemoSet(args.str("demos"));
  core::LearnSettings settings;
  settings.states = static_cast<int>(args.integer("states"));
  settings.shrinkage = args.number("shrinkage");
  settings.max_iterations = static_cast<int>(args.integer("max-iterations"));
  core::LearnReport report;
  const core::TaskModel model = core::learnTaskModel(demos, settings, &report);
  model.save(args.str("out"));
  std::printf("learned %d states over %d features from %zu demonstrations (%s)\n", model.states(),
              model.featureDim(), demos.demos.size(), demos.robot.c_str());
  std::printf("segmental k-means: %d rounds, %s, log-likelihood %.3f\n", report.iterations,
              report.converged ? "converged" : "stopped at the cap", report.log_likelihood);
  std::printf("frames per state:");
  for (double d : report.mean_durations) std::printf(" %.1f", d);
  std::printf("\nwrote %s\n", args.str("out").c_str());
  return 0;
}

}  // namespace strm::cli
