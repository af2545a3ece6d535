#pragma once
// What `strm run` prints and writes for one trial, for the command and for strm's Python module
// (experiments/python/), which returns the same object and trace.
#include <nlohmann/json.hpp>
#include <string>

#include "core/environment.hpp"
#include "core/executor.hpp"
#include "experiments/trial.hpp"

namespace strm::cli {

/// `strm run --json`'s object (the keys `strm run --help` lists).
nlohmann::json trialJson(const experiments::TrialSetup& s, const core::TrialResult& r);

/// The executed trajectory as CSV text (`strm run --trace`): time_s, step, q0.., p0.. (the task
/// point), then every landmark coordinate a<l>_<i>; one row per trace sample.
std::string traceCsv(const core::ExecutedTrace& t, const core::Environment& env);

}  // namespace strm::cli
