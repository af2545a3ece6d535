#include "experiments/spec.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/json_io.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {

using core::InputError;
using core::json_io::Json;
namespace jio = core::json_io;

namespace {

void refuseUnknown(const Json& j, const std::set<std::string>& known, const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key())) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(where + ": unknown field '" + it.key() + "' (known: " + list + ")");
    }
}

std::string shownNumber(double v) { return Json(v).dump(); }

std::string string(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a string");
  return j.get<std::string>();
}

/// A variant: a named variant, or an object whose policy axes not given are those of the named
/// variant "base" ("full" when absent) and whose "model", when given, is read as params.model is.
SpecVariant parseVariant(const Json& j, const std::string& where) {
  SpecVariant v;
  if (j.is_string()) {
    static_cast<variants::VariantSpec&>(v) = variants::namedVariant(j.get<std::string>());
    return v;
  }
  if (!j.is_object()) throw InputError(where + ": expected a variant name or object");
  std::set<std::string> known = {"name", "base", "model"};
  for (const variants::VariantAxis& axis : variants::registry().axes()) known.insert(axis.name);
  refuseUnknown(j, known, where);
  const std::string base = j.contains("base") ? string(j["base"], where + ".base") : "full";
  try {
    static_cast<variants::VariantSpec&>(v) = variants::namedVariant(base);
  } catch (const InputError& e) {
    throw InputError(where + ".base: " + e.what());
  }
  v.name = string(jio::field(j, "name", where), where + ".name");
  // A name is a CSV field (quoted when it holds a comma or a quote) and a resume key.
  if (v.name.empty() || v.name.find_first_of("\n\r") != std::string::npos)
    throw InputError(where + ".name: must be non-empty, without line breaks");
  for (const variants::VariantAxis& axis : variants::registry().axes())
    if (j.contains(axis.name)) v.*axis.member = string(j[axis.name], where + "." + axis.name);
  variants::validate(v, where);
  if (j.contains("model"))
    v.model =
        static_cast<core::ModelKind>(readParam(*findParam("model"), j["model"], where + ".model"));
  return v;
}

/// The "seeds" field: an array of seeds or {"first", "count"}, none listed twice.
std::vector<long> parseSeeds(const Json& j, const std::string& where) {
  std::vector<long> out;
  const Json& seeds = jio::field(j, "seeds", where);
  if (seeds.is_array()) {
    for (std::size_t i = 0; i < seeds.size(); ++i)
      out.push_back(static_cast<long>(
          jio::integer(seeds[i], where + ": seeds[" + std::to_string(i) + "]", 0, kMaxSeed)));
  } else if (seeds.is_object()) {
    refuseUnknown(seeds, {"first", "count"}, where + ": seeds");
    const long long first = jio::integer(jio::field(seeds, "first", where + ": seeds"),
                                         where + ": seeds.first", 0, kMaxSeed);
    const long long count = jio::integer(jio::field(seeds, "count", where + ": seeds"),
                                         where + ": seeds.count", 1, kMaxSeedCount);
    if (first > kMaxSeed - (count - 1))
      throw InputError(where + ": seeds: first + count - 1 = " + std::to_string(first) + " + " +
                       std::to_string(count - 1) + " exceeds the largest seed " +
                       std::to_string(kMaxSeed));
    for (long long i = 0; i < count; ++i) out.push_back(static_cast<long>(first + i));
  } else {
    throw InputError(where + ": seeds: expected an array of integers or {\"first\", \"count\"}");
  }
  if (out.empty()) throw InputError(where + ": seeds: no seed given");
  if (std::set<long>(out.begin(), out.end()).size() != out.size())
    throw InputError(where + ": seeds: a seed is listed twice");
  return out;
}

/// The "seed_set" field, checked against the seeds, or the set the seeds are of when absent.
std::string parseSeedSet(const Json& j, const std::string& where, const std::vector<long>& seeds) {
  std::string set;
  const auto [lo, hi] = std::minmax_element(seeds.begin(), seeds.end());
  const std::string inferred = *lo >= kFirstReportSeed     ? "report"
                               : *hi < kDevelopmentSeedEnd ? "development"
                                                           : "mixed";
  if (j.contains("seed_set")) {
    set = string(j["seed_set"], where + ": seed_set");
    if (set == "report" && *lo < kFirstReportSeed)
      throw InputError(
          where + ": seed_set \"report\" needs every seed >= " + std::to_string(kFirstReportSeed) +
          " (docs/design.md §12), but seed " + std::to_string(*lo) + " is listed");
    if (set == "development" && *hi >= kDevelopmentSeedEnd)
      throw InputError(where + ": seed_set \"development\" needs every seed < " +
                       std::to_string(kDevelopmentSeedEnd) + " (docs/design.md §12), but seed " +
                       std::to_string(*hi) + " is listed");
    if (set != "report" && set != "development")
      throw InputError(where + ": seed_set: must be \"report\" or \"development\", got \"" + set +
                       "\"");
  } else {
    set = inferred;
  }
  return set;
}

/// The "variants" field: named variants or objects, no name twice.
std::vector<SpecVariant> parseVariants(const Json& j, const std::string& where) {
  std::vector<SpecVariant> out;
  const Json& vars = jio::field(j, "variants", where);
  if (!vars.is_array() || vars.empty())
    throw InputError(where + ": variants: expected a non-empty array");
  std::set<std::string> names;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const std::string at = where + ": variants[" + std::to_string(i) + "]";
    SpecVariant v;
    try {
      v = parseVariant(vars[i], at);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      throw InputError(msg.rfind(where, 0) == 0 ? msg : at + ": " + msg);
    }
    if (!names.insert(v.name).second)
      throw InputError(at + ": variant name '" + v.name + "' repeats");
    out.push_back(v);
  }
  return out;
}

/// The "params" object applied over the family's defaults in `settings`.
void applyParams(const Json& p, const std::string& where, const std::string& scenario,
                 TrialSettings& settings) {
  const std::string at = where + ": params";
  if (!p.is_object()) throw InputError(at + ": expected an object");
  for (auto it = p.begin(); it != p.end(); ++it) {
    const Param* param = findParam(it.key());
    if (!param) {
      std::string list;
      for (const Param& q : params()) list += (list.empty() ? "" : ", ") + q.name;
      throw InputError(at + ": unknown field '" + it.key() + "' (known: " + list + ")");
    }
    if (!appliesTo(*param, scenario))
      throw InputError(at + "." + it.key() + ": applies to the " + param->family +
                       " family only, not " + scenario);
    param->set(settings, readParam(*param, it.value(), at + "." + it.key()));
  }
}

/// An axis of "sweep" over any parameter but n0 and slowdown: each value read as in "params",
/// none listed twice.
ParamAxis parseParamAxis(const Json& values, const Param& param, const std::string& at,
                         const std::string& scenario) {
  if (!appliesTo(param, scenario))
    throw InputError(at + ": applies to the " + param.family + " family only, not " + scenario);
  if (!values.is_array() || values.empty()) throw InputError(at + ": expected a non-empty array");
  ParamAxis axis{param.name, {}};
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string at_i = at + "[" + std::to_string(i) + "]";
    const double v = readParam(param, values[i], at_i);
    if (std::find(axis.values.begin(), axis.values.end(), v) != axis.values.end())
      throw InputError(at_i + ": " + values[i].dump() + " is listed twice");
    axis.values.push_back(v);
  }
  return axis;
}

/// The "sweep" object: its n0 and slowdown axes and any parameter's, each value checked as the
/// params are, and every point of their product checked as a whole.
void parseSweep(const Json& s, const std::string& where, const TrialSettings& settings,
                Spec& spec) {
  const std::string at = where + ": sweep";
  if (!s.is_object()) throw InputError(at + ": expected an object");
  if (s.empty()) throw InputError(at + ": expected an axis (n0, slowdown or a parameter)");
  for (auto it = s.begin(); it != s.end(); ++it) {
    if (it.key() == "n0" || it.key() == "slowdown") continue;
    const Param* param = findParam(it.key());
    if (!param)
      throw InputError(at + ": unknown axis '" + it.key() +
                       "' (an axis is n0, slowdown or a parameter: `strm params` lists them)");
    spec.param_sweep.push_back(
        parseParamAxis(it.value(), *param, at + "." + it.key(), spec.scenario));
  }
  if (s.contains("n0")) {
    const Json& n0 = s["n0"];
    if (!n0.is_array() || n0.empty()) throw InputError(at + ".n0: expected a non-empty array");
    const Param& n0_param = *findParam("n0");
    for (std::size_t i = 0; i < n0.size(); ++i) {
      const std::string at_i = at + ".n0[" + std::to_string(i) + "]";
      TrialSettings point = settings;
      n0_param.set(point, readParam(n0_param, n0[i], at_i));
      checkParams(point, at_i);
      if (std::find(spec.n0_sweep.begin(), spec.n0_sweep.end(), point.planner.initial_samples) !=
          spec.n0_sweep.end())
        throw InputError(at_i + ": n0 " + std::to_string(point.planner.initial_samples) +
                         " is listed twice");
      spec.n0_sweep.push_back(point.planner.initial_samples);
    }
  }
  if (s.contains("slowdown")) {
    const Json& x = s["slowdown"];
    if (!x.is_array() || x.empty()) throw InputError(at + ".slowdown: expected a non-empty array");
    if (spec.executor.clock != core::ClockKind::scaled)
      throw InputError(at + ".slowdown: needs \"clock\": \"scaled\" in params (the clock is " +
                       core::clockName(spec.executor.clock) + ")");
    const Param& x_param = *findParam("slowdown");
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::string at_i = at + ".slowdown[" + std::to_string(i) + "]";
      const double v = readParam(x_param, x[i], at_i);
      if (std::find(spec.slowdown_sweep.begin(), spec.slowdown_sweep.end(), v) !=
          spec.slowdown_sweep.end())
        throw InputError(at_i + ": slowdown " + shownNumber(v) + " is listed twice");
      spec.slowdown_sweep.push_back(v);
    }
  }
  if (spec.param_sweep.empty()) return;
  for (const std::vector<double>& point : paramPoints(spec)) {
    const std::string at_point = at + " at" + pointLabel(spec, point);
    TrialSettings s_point = settingsAt(spec, point);
    if (!spec.slowdown_sweep.empty() && s_point.executor.clock != core::ClockKind::scaled)
      throw InputError(at_point + ": slowdown is an axis but the clock is " +
                       core::clockName(s_point.executor.clock) + " (it needs \"scaled\")");
    for (int n0 : spec.n0_sweep.empty() ? std::vector<int>{s_point.planner.initial_samples}
                                        : spec.n0_sweep) {
      s_point.planner.initial_samples = n0;
      checkParams(s_point, at_point);
    }
  }
}

}  // namespace

Spec parseSpec(const std::string& text, const std::string& where, const std::string& default_name) {
  const Json j = jio::parse(text, where);
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  refuseUnknown(j,
                {"name", "scenario", "seeds", "seed_set", "variants", "demo_seed", "params",
                 "sweep", "output"},
                where);
  Spec spec;
  spec.name = j.contains("name") ? string(j["name"], where + ": name") : default_name;
  spec.scenario = string(jio::field(j, "scenario", where), where + ": scenario");
  const Family& fam = [&]() -> const Family& {
    try {
      return family(spec.scenario);
    } catch (const InputError& e) {
      throw InputError(where + ": scenario: " + e.what());
    }
  }();
  spec.seeds = parseSeeds(j, where);
  spec.seed_set = parseSeedSet(j, where, spec.seeds);
  spec.variants = parseVariants(j, where);
  if (j.contains("demo_seed"))
    spec.demo_seed =
        static_cast<long>(jio::integer(j["demo_seed"], where + ": demo_seed", 0, kMaxSeed));
  TrialSettings settings{fam.planner, fam.learn, fam.executor, fam.scenario_settings};
  if (j.contains("params")) applyParams(j["params"], where, spec.scenario, settings);
  checkParams(settings, where + ": params");
  spec.planner = settings.planner;
  spec.learn = settings.learn;
  spec.executor = settings.executor;
  spec.scenario_settings = settings.scenario;
  if (j.contains("sweep")) parseSweep(j["sweep"], where, settings, spec);
  spec.output =
      j.contains("output") ? string(j["output"], where + ": output") : "results/runs/" + spec.name;
  spec.source_json = specToJson(spec);
  return spec;
}

std::vector<std::vector<double>> paramPoints(const Spec& spec) {
  std::vector<std::vector<double>> points{{}};
  for (const ParamAxis& axis : spec.param_sweep) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& p : points)
      for (double v : axis.values) {
        next.push_back(p);
        next.back().push_back(v);
      }
    points = std::move(next);
  }
  return points;
}

TrialSettings settingsAt(const Spec& spec, const std::vector<double>& point) {
  TrialSettings s{spec.planner, spec.learn, spec.executor, spec.scenario_settings};
  for (std::size_t i = 0; i < point.size(); ++i)
    findParam(spec.param_sweep.at(i).name)->set(s, point[i]);
  return s;
}

TrialSettings settingsAt(const Spec& spec, const SpecVariant& variant,
                         const std::vector<double>& point) {
  TrialSettings s = settingsAt(spec, point);
  if (variant.model) s.learn.model = *variant.model;
  return s;
}

std::string pointLabel(const Spec& spec, const std::vector<double>& point) {
  const TrialSettings s = settingsAt(spec, point);
  std::string label;
  for (std::size_t i = 0; i < point.size(); ++i) {
    const Param& param = *findParam(spec.param_sweep[i].name);
    const Json v = paramToJson(param, s);
    label += " " + param.name + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  }
  return label;
}

bool sweepsLearning(const Spec& spec) {
  return std::any_of(spec.param_sweep.begin(), spec.param_sweep.end(), [](const ParamAxis& a) {
    return findParam(a.name)->group == ParamGroup::learn;
  });
}

Spec loadSpec(const std::string& path) {
  return parseSpec(jio::readFile(path), path, std::filesystem::path(path).stem().string());
}

std::string specToJson(const Spec& spec) {
  Json j;
  j["name"] = spec.name;
  j["scenario"] = spec.scenario;
  j["seeds"] = spec.seeds;
  if (spec.seed_set != "mixed") j["seed_set"] = spec.seed_set;  // "mixed" is re-inferred
  Json vars = Json::array();
  for (const auto& v : spec.variants) {
    Json var = {{"name", v.name}};
    for (const variants::VariantAxis& axis : variants::registry().axes())
      var[axis.name] = v.*axis.member;
    if (v.model) var["model"] = core::modelKindName(*v.model);  // absent: the learn setting's
    vars.push_back(var);
  }
  j["variants"] = vars;
  j["demo_seed"] = spec.demo_seed;
  const TrialSettings settings{spec.planner, spec.learn, spec.executor, spec.scenario_settings};
  Json p = Json::object();
  for (const Param& param : params())
    if (appliesTo(param, spec.scenario)) p[param.name] = paramToJson(param, settings);
  j["params"] = p;
  if (!spec.n0_sweep.empty()) j["sweep"]["n0"] = spec.n0_sweep;
  if (!spec.slowdown_sweep.empty()) j["sweep"]["slowdown"] = spec.slowdown_sweep;
  for (const ParamAxis& axis : spec.param_sweep) {
    const Param& param = *findParam(axis.name);
    Json values = Json::array();
    for (double v : axis.values) {
      TrialSettings at = settings;
      param.set(at, v);
      values.push_back(paramToJson(param, at));
    }
    j["sweep"][axis.name] = values;
  }
  j["output"] = spec.output;
  return j.dump(1);
}

}  // namespace strm::experiments
