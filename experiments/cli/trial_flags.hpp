#pragma once
// The flags shared by every command that runs one trial (strm run, strm render, strm plan).
#include "core/task_model.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/params.hpp"
#include "experiments/trial.hpp"

namespace strm::cli {

/// Declares --scenario, --seed, --variant, the axis overrides (experiments::variantAxes()) and a
/// flag per trial parameter (experiments::params()).
void addTrialFlags(Args& args);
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
/// demonstrator (or loads --model), and fills `out`. Throws InputError on bad flags.
void prepareTrial(const Args& args, PreparedTrial& out);

}  // namespace strm::cli
