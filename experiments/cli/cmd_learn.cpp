// strm learn: demonstrations -> task model (docs/design.md §3).
#include <cstdio>
#include <string>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"
#include "core/tp_gmm.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/families.hpp"

namespace strm::cli {

namespace {

void applyModelFlag(const Args& args, core::LearnSettings& learn) {
  if (!args.given("model")) return;
  const std::string kind = args.str("model");
  if (kind == "hmm")
    learn.model = core::ModelKind::kHmm;
  else if (kind == "tp-gmm")
    learn.model = core::ModelKind::kTpGmm;
  else
    throw core::InputError("--model: '" + kind + "' is not a model kind (hmm | tp-gmm)");
}

}  // namespace

int cmdLearn(int argc, char** argv, const variants::Registry&) {
  Args args(
      "learn", "(--demos FILE | --task NAME) --out MODEL.json [options]",
      "Learns a task model and writes it as JSON: the paper's left-to-right HMM by\n"
      "segmental k-means (docs/design.md §3; --model hmm, the default) or a task-parameterized\n"
      "GMM by EM (--model tp-gmm, docs/models.md), from a demonstrations file (format: "
      "core/demonstration.hpp), or from a\n"
      "scenario family's own demonstrator (--task), with that family's learning settings\n"
      "unless --states / --shrinkage say otherwise. --save-demos writes the demonstrations.");
  args.option("demos", "FILE", "demonstrations file (strm-demos JSON)")
      .option("task", "NAME", "a scenario family's demonstrator: nav2d | baxter")
      .option("demo-seed", "N", "seed of the family's demonstrations (with --task)", "0")
      .option("save-demos", "FILE", "also write the demonstrations used (strm-demos JSON)")
      .option("model", "KIND", "hmm | tp-gmm (as --task-model)")
      .option("out", "FILE", "where to write the learned model", std::nullopt, true);
  addParamFlags(args, true);  // without --task the defaults are core::LearnSettings'
  if (!args.parse(argc, argv)) return 0;
  if (args.given("demos") == args.given("task"))
    throw core::InputError("give exactly one of --demos FILE and --task NAME");
  if (args.given("demo-seed") && !args.given("task"))
    throw core::InputError("--demo-seed needs --task");
  if (args.given("model") && args.given("task-model"))
    throw core::InputError("give one of --model and --task-model");
  const long demo_seed = static_cast<long>(args.integer("demo-seed", 0, experiments::kMaxSeed));
  experiments::TrialSettings settings;
  core::DemoSet demos;
  if (args.given("task")) {
    const experiments::Family& family = experiments::family(args.str("task"));
    settings.learn = family.learn;
    applyParamFlags(args, settings, true);
    applyModelFlag(args, settings.learn);
    demos = experiments::familyDemonstrations(family, demo_seed, settings.learn);
  } else {
    applyParamFlags(args, settings, true);
    applyModelFlag(args, settings.learn);
    demos = core::loadDemoSet(args.str("demos"));
  }
  demos = core::firstDemonstrations(demos, settings.learn.demonstrations);
  // Everything is validated and learned before the first file is written.
  core::LearnReport report;
  const bool tp = settings.learn.model == core::ModelKind::kTpGmm;
  core::TpGmm tp_gmm;
  core::TaskModel model;
  if (tp) {
    tp_gmm = core::learnTpGmm(demos, settings.learn, &report);
    model = tp_gmm.stepGaussians();
  } else {
    model = core::learnTaskModel(demos, settings.learn, &report);
  }
  std::vector<std::string> outputs = {args.str("out")};
  if (args.given("save-demos")) outputs.push_back(args.str("save-demos"));
  if (outputs.size() == 2 && outputs[0] == outputs[1])
    throw core::InputError("--out and --save-demos name the same file");
  for (const std::string& path : outputs) checkWritable(path);
  if (args.given("save-demos")) core::saveDemoSet(demos, args.str("save-demos"));
  if (tp)
    tp_gmm.save(args.str("out"));
  else
    model.save(args.str("out"));
  std::printf("learned %d states over %d features from %zu demonstrations (%s)\n", model.states(),
              model.featureDim(), demos.demos.size(), demos.robot.c_str());
  std::printf("%s: %d rounds, %s, log-likelihood %.3f\n", tp ? "EM" : "segmental k-means",
              report.iterations, report.converged ? "converged" : "stopped at the cap",
              report.log_likelihood);
  std::printf("frames per state:");
  for (double d : report.mean_durations) std::printf(" %.1f", d);
  std::printf("\n");
  if (args.given("save-demos")) std::printf("wrote %s\n", args.str("save-demos").c_str());
  std::printf("wrote %s\n", args.str("out").c_str());
  return 0;
}

}  // namespace strm::cli
