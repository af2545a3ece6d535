// strm learn: demonstrations -> task model (DESIGN §3).
#include <cstdio>
#include <string>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/families.hpp"

namespace strm::cli {

int cmdLearn(int argc, char** argv) {
  Args args("learn", "(--demos FILE | --task NAME) --out MODEL.json [options]",
            "Learns a left-to-right HMM task model by segmental k-means (DESIGN §3) and writes it\n"
            "as JSON: from a demonstrations file (format: core/demonstration.hpp), or from a\n"
            "scenario family's own demonstrator (--task), with that family's learning settings\n"
            "unless --states / --shrinkage say otherwise. --save-demos writes the demonstrations.");
  args.option("demos", "FILE", "demonstrations file (strm-demos JSON)")
      .option("task", "NAME", "a scenario family's demonstrator: nav2d | baxter")
      .option("demo-seed", "N", "seed of the family's demonstrations (with --task)", "0")
      .option("save-demos", "FILE", "also write the demonstrations used (strm-demos JSON)")
      .option("out", "FILE", "where to write the learned model", std::nullopt, true)
      .option("states", "S", "number of HMM states (default: 20, or the family's)")
      .option("shrinkage", "LAMBDA",
              "added to each covariance diagonal, feature units^2 (default: 1e-4, or the family's)")
      .option("max-iterations", "N", "cap on segmental k-means rounds", "100");
  if (!args.parse(argc, argv)) return 0;
  if (args.given("demos") == args.given("task"))
    throw core::InputError("strm learn: give exactly one of --demos FILE and --task NAME");
  core::DemoSet demos;
  core::LearnSettings settings;
  if (args.given("task")) {
    const experiments::Family& family = experiments::family(args.str("task"));
    demos = family.demonstrations(args.integer("demo-seed"));
    settings = family.learn;
  } else {
    demos = core::loadDemoSet(args.str("demos"));
  }
  if (args.given("states")) settings.states = static_cast<int>(args.integer("states"));
  if (args.given("shrinkage")) settings.shrinkage = args.number("shrinkage");
  settings.max_iterations = static_cast<int>(args.integer("max-iterations"));
  if (args.given("save-demos")) core::saveDemoSet(demos, args.str("save-demos"));
  core::LearnReport report;
  const core::TaskModel model = core::learnTaskModel(demos, settings, &report);
  model.save(args.str("out"));
  std::printf("learned %d states over %d features from %zu demonstrations (%s)\n", model.states(),
              model.featureDim(), demos.demos.size(), demos.robot.c_str());
  std::printf("segmental k-means: %d rounds, %s, log-likelihood %.3f\n", report.iterations,
              report.converged ? "converged" : "stopped at the cap", report.log_likelihood);
  std::printf("frames per state:");
  for (double d : report.mean_durations) std::printf(" %.1f", d);
  std::printf("\n");
  if (args.given("save-demos")) std::printf("wrote %s\n", args.str("save-demos").c_str());
  std::printf("wrote %s\n", args.str("out").c_str());
  return 0;
}

}  // namespace strm::cli
