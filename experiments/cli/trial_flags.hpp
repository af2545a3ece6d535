#pragma once
// The flags shared by every command that runs one trial (strm run, strm render, strm plan).
#include "core/task_model.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/trial.hpp"

namespace strm::cli {

/// Declares --scenario, --seed, --variant, the axis overrides and the numeric settings.
void addTrialFlags(Args& args);

/// A trial ready to run: the family, the learned model it points to, the settings.
struct PreparedTrial {
  experiments::TrialSetup setup;
  core::TaskModel model;
};

/// Resolves the flags (family defaults, then overrides), learns the model from the family's
/// demonstrator (or loads --model), and fills `out`. Throws InputError on bad flags.
void prepareTrial(const Args& args, PreparedTrial& out);

}  // namespace strm::cli
