#include "experiments/spec.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/json_io.hpp"
#include "experiments/families.hpp"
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

std::string string(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a string");
  return j.get<std::string>();
}

int intAtLeast(const Json& j, const std::string& where, int lo, int hi = 1 << 30) {
  const int v = jio::integer(j, where);
  if (v < lo || v > hi)
    throw InputError(where + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got " + std::to_string(v));
  return v;
}

double positive(const Json& j, const std::string& where, bool allow_zero = false) {
  const double v = jio::number(j, where);
  if (allow_zero ? v < 0.0 : v <= 0.0)
    throw InputError(where + (allow_zero ? ": must be >= 0" : ": must be > 0"));
  return v;
}

variants::VariantSpec parseVariant(const Json& j, const std::string& where) {
  if (j.is_string()) return variants::namedVariant(j.get<std::string>());
  if (!j.is_object()) throw InputError(where + ": expected a variant name or object");
  refuseUnknown(j, {"name", "search", "sampling", "view", "loop", "collision", "validity", "backend"},
                where);
  variants::VariantSpec v = variants::namedVariant("full");
  v.name = string(jio::field(j, "name", where), where + ".name");
  if (j.contains("search")) v.search = string(j["search"], where + ".search");
  if (j.contains("sampling")) v.sampling = string(j["sampling"], where + ".sampling");
  if (j.contains("view")) v.view = string(j["view"], where + ".view");
  if (j.contains("loop")) v.loop = string(j["loop"], where + ".loop");
  if (j.contains("collision")) v.collision = string(j["collision"], where + ".collision");
  if (j.contains("validity")) v.validity = string(j["validity"], where + ".validity");
  if (j.contains("backend")) v.backend = string(j["backend"], where + ".backend");
  variants::validate(v, where);
  return v;
}

}  // namespace

Spec parseSpec(const std::string& text, const std::string& where, const std::string& default_name) {
  const Json j = jio::parse(text, where);
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  refuseUnknown(j,
                {"name", "scenario", "seeds", "variants", "demo_seed", "params", "sweep", "output"},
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
  spec.planner = fam.planner;
  spec.learn = fam.learn;
  spec.executor = fam.executor;

  const Json& seeds = jio::field(j, "seeds", where);
  if (seeds.is_array()) {
    for (std::size_t i = 0; i < seeds.size(); ++i)
      spec.seeds.push_back(jio::integer(seeds[i], where + ": seeds[" + std::to_string(i) + "]"));
  } else if (seeds.is_object()) {
    refuseUnknown(seeds, {"first", "count"}, where + ": seeds");
    const int first =
        jio::integer(jio::field(seeds, "first", where + ": seeds"), where + ": seeds.first");
    const int count =
        intAtLeast(jio::field(seeds, "count", where + ": seeds"), where + ": seeds.count", 1);
    for (int i = 0; i < count; ++i) spec.seeds.push_back(first + i);
  } else {
    throw InputError(where + ": seeds: expected an array of integers or {\"first\", \"count\"}");
  }
  if (spec.seeds.empty()) throw InputError(where + ": seeds: no seed given");
  if (std::set<long>(spec.seeds.begin(), spec.seeds.end()).size() != spec.seeds.size())
    throw InputError(where + ": seeds: a seed is listed twice");

  const Json& vars = jio::field(j, "variants", where);
  if (!vars.is_array() || vars.empty())
    throw InputError(where + ": variants: expected a non-empty array");
  std::set<std::string> names;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const std::string at = where + ": variants[" + std::to_string(i) + "]";
    variants::VariantSpec v;
    try {
      v = parseVariant(vars[i], at);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      throw InputError(msg.rfind(where, 0) == 0 ? msg : at + ": " + msg);
    }
    if (!names.insert(v.name).second)
      throw InputError(at + ": variant name '" + v.name + "' repeats");
    spec.variants.push_back(v);
  }
  if (j.contains("demo_seed")) spec.demo_seed = jio::integer(j["demo_seed"], where + ": demo_seed");

  if (j.contains("params")) {
    const Json& p = j["params"];
    const std::string at = where + ": params";
    if (!p.is_object()) throw InputError(at + ": expected an object");
    refuseUnknown(p,
                  {"n0", "k", "eps", "states", "shrinkage", "gamma", "smoothness",
                   "quadrature_points", "deadline_ms", "clock", "fixed_period_ms", "time_cap_s",
                   "max_cycles", "max_neighbors", "guide_vertices", "max_vertices"},
                  at);
    if (p.contains("n0")) spec.planner.initial_samples = intAtLeast(p["n0"], at + ".n0", 1);
    if (p.contains("max_vertices"))
      spec.planner.max_vertices = intAtLeast(p["max_vertices"], at + ".max_vertices", 1);
    if (p.contains("k")) spec.planner.samples_per_cycle = intAtLeast(p["k"], at + ".k", 0);
    if (p.contains("eps")) spec.planner.connection_radius = positive(p["eps"], at + ".eps");
    if (p.contains("max_neighbors"))
      spec.planner.max_neighbors = intAtLeast(p["max_neighbors"], at + ".max_neighbors", 0);
    if (p.contains("guide_vertices")) {
      if (!p["guide_vertices"].is_boolean())
        throw InputError(at + ".guide_vertices: expected true or false");
      spec.planner.guide_vertices = p["guide_vertices"].get<bool>();
    }
    if (p.contains("states")) spec.learn.states = intAtLeast(p["states"], at + ".states", 2);
    if (p.contains("shrinkage")) spec.learn.shrinkage = positive(p["shrinkage"], at + ".shrinkage");
    if (p.contains("gamma")) spec.planner.biased.gamma = positive(p["gamma"], at + ".gamma");
    if (p.contains("smoothness"))
      spec.planner.biased.guiding.smoothness = positive(p["smoothness"], at + ".smoothness", true);
    if (p.contains("quadrature_points"))
      spec.planner.quadrature_points =
          intAtLeast(p["quadrature_points"], at + ".quadrature_points", 1, 32);
    if (p.contains("deadline_ms"))
      spec.executor.deadline = positive(p["deadline_ms"], at + ".deadline_ms") / 1000.0;
    if (p.contains("clock")) {
      const std::string c = string(p["clock"], at + ".clock");
      if (c == "real")
        spec.executor.clock = core::ClockKind::real;
      else if (c == "fixed")
        spec.executor.clock = core::ClockKind::fixed;
      else
        throw InputError(at + ".clock: must be \"real\" or \"fixed\", got \"" + c + "\"");
    }
    if (p.contains("fixed_period_ms"))
      spec.executor.fixed_period = positive(p["fixed_period_ms"], at + ".fixed_period_ms") / 1000.0;
    if (p.contains("time_cap_s"))
      spec.executor.time_cap = positive(p["time_cap_s"], at + ".time_cap_s");
    if (p.contains("max_cycles"))
      spec.executor.max_cycles = intAtLeast(p["max_cycles"], at + ".max_cycles", 1);
  }
  if (j.contains("sweep")) {
    const Json& s = j["sweep"];
    const std::string at = where + ": sweep";
    if (!s.is_object()) throw InputError(at + ": expected an object");
    refuseUnknown(s, {"n0"}, at);
    const Json& n0 = jio::field(s, "n0", at);
    if (!n0.is_array() || n0.empty()) throw InputError(at + ".n0: expected a non-empty array");
    for (std::size_t i = 0; i < n0.size(); ++i) {
      const std::string ati = at + ".n0[" + std::to_string(i) + "]";
      spec.n0_sweep.push_back(intAtLeast(n0[i], ati, 1));
      if (std::count(spec.n0_sweep.begin(), spec.n0_sweep.end(), spec.n0_sweep.back()) > 1)
        throw InputError(ati + ": " + std::to_string(spec.n0_sweep.back()) + " is listed twice");
    }
  }
  // The initial build stops at max_vertices: an n0 above it would silently run at the cap.
  for (int n0 :
       spec.n0_sweep.empty() ? std::vector<int>{spec.planner.initial_samples} : spec.n0_sweep)
    if (n0 > spec.planner.max_vertices)
      throw InputError(where + ": n0 " + std::to_string(n0) + " is above max_vertices " +
                       std::to_string(spec.planner.max_vertices) +
                       " (the roadmap stops growing there); raise params.max_vertices");
  spec.output =
      j.contains("output") ? string(j["output"], where + ": output") : "results/runs/" + spec.name;
  spec.source_json = specToJson(spec);
  return spec;
}

Spec loadSpec(const std::string& path) {
  return parseSpec(jio::readFile(path), path, std::filesystem::path(path).stem().string());
}

std::string specToJson(const Spec& spec) {
  Json j;
  j["name"] = spec.name;
  j["scenario"] = spec.scenario;
  j["seeds"] = spec.seeds;
  Json vars = Json::array();
  for (const auto& v : spec.variants)
    vars.push_back({{"name", v.name},
                    {"search", v.search},
                    {"sampling", v.sampling},
                    {"view", v.view},
                    {"loop", v.loop},
                    {"collision", v.collision},
                    {"validity", v.validity},
                    {"backend", v.backend}});
  j["variants"] = vars;
  j["demo_seed"] = spec.demo_seed;
  j["params"] = {{"n0", spec.planner.initial_samples},
                 {"k", spec.planner.samples_per_cycle},
                 {"eps", spec.planner.connection_radius},
                 {"max_neighbors", spec.planner.max_neighbors},
                 {"max_vertices", spec.planner.max_vertices},
                 {"guide_vertices", spec.planner.guide_vertices},
                 {"states", spec.learn.states},
                 {"shrinkage", spec.learn.shrinkage},
                 {"gamma", spec.planner.biased.gamma},
                 {"smoothness", spec.planner.biased.guiding.smoothness},
                 {"quadrature_points", spec.planner.quadrature_points},
                 {"deadline_ms", spec.executor.deadline * 1000.0},
                 {"clock", spec.executor.clock == core::ClockKind::real ? "real" : "fixed"},
                 {"fixed_period_ms", spec.executor.fixed_period * 1000.0},
                 {"time_cap_s", spec.executor.time_cap},
                 {"max_cycles", spec.executor.max_cycles}};
  if (!spec.n0_sweep.empty()) j["sweep"] = {{"n0", spec.n0_sweep}};
  j["output"] = spec.output;
  return j.dump(1);
}

}  // namespace strm::experiments
