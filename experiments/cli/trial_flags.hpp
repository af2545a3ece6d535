#pragma once
// The flags shared by every command that runs one trial (strm run, strm render, strm plan).
#include "core/task_model.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/params.hpp"
#include "experiments/trial.hpp"
#include "variants/registry.hpp"

namespace strm::cli {

/// Declares --scenario, --seed, --variant, the axis overrides (one per axis of `registry`, its
/// policies listed) and a flag per trial parameter (experiments::params()).
void addTrialFlags(Args& args, const variants::Registry& registry = variants::registry());
/// Declares the flag of every trial parameter (only the learning ones when `learn_only`).
void addParamFlags(Args& args, bool learn_only);
/// Stores every parameter flag given into `s`, range-checked (experiments::parseParamText).
void applyParamFlags(const Args& args, experiments::TrialSettings& s, bool learn_only);

/// A trial ready to run: the family, the learned model it points to, the settings.
struct PreparedTrial {
  experiments::TrialSetup setup;
  core::TaskModel model;
};

/// Resolves the flags (family defaults, then overrides), learns the model from the family's
/// demonstrator (or loads --model), and fills `out`; the variant's names refer to `registry`'s
/// policies (out.setup.registry). Throws InputError on bad flags.
void prepareTrial(const Args& args, PreparedTrial& out,
                  const variants::Registry& registry = variants::registry());

}  // namespace strm::cli
