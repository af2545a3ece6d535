#include "experiments/cli/trial_flags.hpp"

#include <chrono>

#include "core/tp_gmm.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"
#include "variants/registry.hpp"

namespace strm::cli {

using core::InputError;

namespace {

std::string joined(const std::vector<variants::PolicyInfo>& choices) {
  std::string s;
  for (const variants::PolicyInfo& p : choices) s += (s.empty() ? "" : " | ") + p.name;
  return s;
}

}  // namespace

void addParamFlags(Args& args, bool learn_only) {
  for (const experiments::Param& p : experiments::params()) {
    if (learn_only && p.group != experiments::ParamGroup::learn) continue;
    const std::string meta = p.kind == experiments::ParamKind::boolean
                                 ? "on|off"
                                 : (p.kind == experiments::ParamKind::choice ? "NAME" : "X");
    const std::string unit = p.unit.empty() ? "" : ", " + p.unit;
    args.option(p.flag, meta,
                p.doc + "; " + experiments::rangeText(p) + unit + " (spec: params." + p.name +
                    "; default: " + experiments::familyDefaults(p) + ")");
  }
}

void applyParamFlags(const Args& args, experiments::TrialSettings& s, bool learn_only) {
  for (const experiments::Param& p : experiments::params()) {
    if (learn_only && p.group != experiments::ParamGroup::learn) continue;
    if (args.given(p.flag))
      p.set(s, experiments::parseParamText(p, args.str(p.flag), "--" + p.flag));
  }
}

void addTrialFlags(Args& args, const variants::Registry& registry) {
  std::string families;
  for (const auto& f : experiments::families())
    families += (families.empty() ? "" : " | ") + f.name;
  args.option("scenario", "FAMILY", "scenario family: " + families, "nav2d")
      .option("seed", "N", "test-case seed, 0.." + std::to_string(experiments::kMaxSeed), "1")
      .option("variant", "NAME", "named variant (strm variants lists them)", "full");
  for (const variants::VariantAxis& axis : registry.axes())
    args.option(axis.name, "POLICY", "override: " + joined(axis.choices));
  addParamFlags(args, false);
  args.option("demo-seed", "N", "seed of the demonstrations the model is learned from", "0")
      .option("model", "FILE",
              "use this learned model (strm learn) instead of learning one; its kind is the "
              "trial's model (a --task-model naming another kind is refused)");
}

void prepareTrial(const Args& args, PreparedTrial& out, const variants::Registry& registry) {
  const experiments::Family& fam = experiments::family(args.str("scenario"));
  experiments::TrialSetup& s = out.setup;
  s.family = &fam;
  s.seed = static_cast<long>(args.integer("seed", 0, experiments::kMaxSeed));
  const long demo_seed = static_cast<long>(args.integer("demo-seed", 0, experiments::kMaxSeed));
  s.variant = variants::namedVariant(args.str("variant"));
  for (const variants::VariantAxis& axis : registry.axes())
    if (args.given(axis.name)) s.variant.*axis.member = args.str(axis.name);
  registry.validate(s.variant, "variant '" + s.variant.name + "'");
  s.registry = &registry;
  experiments::TrialSettings settings{fam.planner, fam.learn, fam.executor, fam.scenario_settings};
  for (const experiments::Param& p : experiments::params())
    if (args.given(p.flag) && !experiments::appliesTo(p, fam.name))
      throw InputError("--" + p.flag + ": applies to the " + p.family + " family only, not " +
                       fam.name);
  applyParamFlags(args, settings, false);
  experiments::checkParams(settings, "trial settings");
  s.planner = settings.planner;
  s.executor = settings.executor;
  s.scenario = settings.scenario;
  const auto t0 = std::chrono::steady_clock::now();
  if (args.given("model")) {
    out.model = core::loadStepGaussians(args.str("model"), &s.model_kind);
    // The file's kind is the trial's model: a model flag naming another is a contradiction, not
    // a choice to make silently (named variants set no model, so --variant never conflicts).
    const std::string& flag = experiments::findParam("model")->flag;
    if (args.given(flag) && settings.learn.model != s.model_kind)
      throw InputError("--" + flag + " " + args.str(flag) + ": the model file " +
                       args.str("model") + " holds a model of kind " +
                       core::modelKindName(s.model_kind) + "; leave out --" + flag +
                       " or learn one of kind " + args.str(flag) + " (strm learn --model " +
                       args.str(flag) + ")");
  } else {
    s.model_kind = settings.learn.model;
    out.model = core::learnTaskModel(
        experiments::familyDemonstrations(fam, demo_seed, settings.learn), settings.learn);
  }
  s.learn_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  s.model = &out.model;
}

}  // namespace strm::cli
