#pragma once
// The trial parameters, each declared once (name, type, range, unit, one-line doc and where it
// lands). The one table drives the spec's "params" object (experiments/spec.cpp), the trial
// command-line flags (experiments/cli/trial_flags.cpp), their --help text, the README's spec table
// (`strm params --markdown`, checked by tests/experiments/test_params.cpp) and the resolved
// params in meta.json. Values are range-checked as they are read, here and nowhere else.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/executor.hpp"
#include "core/json_io.hpp"
#include "core/task_model.hpp"
#include "experiments/families.hpp"
#include "variants/variant.hpp"

namespace strm::experiments {

/// Test-case and demonstration seeds are integers in [0, kMaxSeed] (2^53 - 1: exact as a JSON
/// double, so a seed survives any JSON reader). Read from JSON and the command line alike.
constexpr long long kMaxSeed = (1LL << 53) - 1;
/// At most this many seeds in a spec's {"first", "count"}.
constexpr long long kMaxSeedCount = 1000000;

/// Every setting a trial's parameters land in.
struct TrialSettings {
  variants::PlannerSettings planner;
  core::LearnSettings learn;
  core::ExecutorSettings executor;
  ScenarioSettings scenario;
};

enum class ParamKind {
  integer,  ///< JSON integer / CLI integer text, range-checked before conversion
  number,   ///< finite number
  boolean,  ///< JSON true/false; on the command line on|off (or true|false)
  choice,   ///< one of `choices`, by name
};

/// Which settings a parameter lands in (strm learn takes only the `learn` ones).
enum class ParamGroup { learn, planner, executor, scenario };

struct Param {
  std::string name;  ///< key in a spec's "params" object and in meta.json
  std::string flag;  ///< command-line flag, without "--"
  ParamKind kind = ParamKind::integer;
  ParamGroup group = ParamGroup::planner;
  std::string unit;           ///< shown in docs ("" for counts and choices)
  std::string doc;            ///< one line
  double lo = 0.0, hi = 0.0;  ///< accepted range, inclusive, in the unit shown (integer, number)
  bool lo_open = false;       ///< number: lo itself is refused (> lo)
  std::vector<std::string> choices;  ///< choice: the names; the value is the index
  std::string family;                ///< the one scenario family it applies to ("" = every family)
  /// The value in the unit shown (integer, number; boolean 0/1; choice the index).
  std::function<double(const TrialSettings&)> get;
  /// Stores a value already range-checked by readParam / parseParamText.
  std::function<void(TrialSettings&, double)> set;
};

/// Every parameter, in the order docs list them.
const std::vector<Param>& params();
/// The parameter called `name` (spec key), or nullptr.
const Param* findParam(std::string_view name);

/// Reads `p` from a JSON value, range-checked; InputError names `where` and the accepted range.
double readParam(const Param& p, const core::json_io::Json& value, const std::string& where);
/// Reads `p` from command-line text (same checks as readParam).
double parseParamText(const Param& p, const std::string& text, const std::string& where);
/// The value of `p` in `s` as JSON (the spec's spelling).
core::json_io::Json paramToJson(const Param& p, const TrialSettings& s);
/// "integer in [1, 1000000]", "number > 0", "real | fixed", "true | false".
std::string rangeText(const Param& p);
/// True when `p` applies to the family called `family` (Param::family empty or equal).
bool appliesTo(const Param& p, const std::string& family);
/// The value of `p` in every family's defaults: "nav2d 1500, baxter 1200" (or "1500" if equal).
std::string familyDefaults(const Param& p);

/// Checks that hold between parameters: n0 <= max_vertices (the initial build would stop short
/// of n0 otherwise) and a product graph (max_vertices + move_samples) x states that fits 32-bit
/// ids. InputError names `where` and the parameters.
void checkParams(const TrialSettings& s, const std::string& where);

/// The README's table of parameters (Markdown, one row per parameter, ending in a newline).
std::string paramsMarkdown();
/// A plain-text list for --help: "  name  range  (default ...)  doc" per line.
std::string paramsHelp();

}  // namespace strm::experiments
