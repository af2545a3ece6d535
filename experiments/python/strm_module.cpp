// strm's Python module, the C++ half (`strm._strm`; the Python half is strm/__init__.py, which
// docs/python.md documents). Every entry point goes through the code the command line runs: the
// trial flags and their checks (cli::addTrialFlags, prepareTrial), `strm run --json`'s object
// (cli::trialJson), the sweep runner, the learner, strm's planner on the initial query (the
// baselines' runStrmPlans) and `strm db`. The GIL is released while C++ runs; bad input is raised
// as strm.InputError carrying the line the command line would print.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/task_model.hpp"
#include "core/types.hpp"
#include "experiments/baselines/baseline.hpp"
#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/run_output.hpp"
#include "experiments/cli/trial_flags.hpp"
#include "experiments/families.hpp"
#include "experiments/params.hpp"
#include "experiments/results_db.hpp"
#include "experiments/schema.hpp"
#include "experiments/spec.hpp"
#include "experiments/sweep.hpp"
#include "experiments/trial.hpp"
#include "variants/registry.hpp"

namespace py = pybind11;

namespace strm::python {
namespace {

PyObject* g_input_error = nullptr;

/// Runs `f`; bad input (InputError, or a filesystem error on a path the caller named) becomes
/// strm.InputError with the one line `strm COMMAND` prints for it.
template <class F>
auto guarded(const char* command, F&& f) -> decltype(f()) {
  std::string msg;
  try {
    return f();
  } catch (const core::InputError& e) {
    msg = cli::errorLine(command, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    msg = cli::errorLine(command, e.path1().string() + ": " + e.code().message());
  }
  PyErr_SetString(g_input_error, msg.c_str());
  throw py::error_already_set();
}

/// Parses `argv` (argv[0] the command) as the command line would; false when it held --help.
void parseArgs(cli::Args& args, std::vector<std::string> argv) {
  std::vector<char*> ptrs;
  for (std::string& a : argv) ptrs.push_back(a.data());
  if (!args.parse(static_cast<int>(ptrs.size()), ptrs.data()))
    throw core::InputError("--help is not an argument here (help(strm) documents it)");
}

// --- what the CLI lists --------------------------------------------------------------------------

py::list variantsList() {
  py::list out;
  for (const variants::NamedVariant& v : variants::namedVariants()) {
    py::dict d;
    d["name"] = v.spec.name;
    d["description"] = v.description;
    for (const variants::VariantAxis& axis : variants::registry().axes())
      d[py::str(axis.name)] = v.spec.*axis.member;
    out.append(d);
  }
  return out;
}

py::list axesList() {
  py::list out;
  for (const variants::VariantAxis& axis : variants::registry().axes()) {
    py::list choices;
    for (const variants::PolicyInfo& p : axis.choices)
      choices.append(py::dict(py::arg("name") = p.name, py::arg("doc") = p.doc));
    out.append(py::dict(py::arg("name") = axis.name, py::arg("choices") = choices));
  }
  return out;
}

py::list familiesList() {
  py::list out;
  for (const experiments::Family& f : experiments::families())
    out.append(py::dict(py::arg("name") = f.name, py::arg("description") = f.description,
                        py::arg("default_seeds") = f.default_seeds));
  return out;
}

const char* kindName(experiments::ParamKind k) {
  switch (k) {
    case experiments::ParamKind::integer:
      return "integer";
    case experiments::ParamKind::number:
      return "number";
    case experiments::ParamKind::boolean:
      return "boolean";
    case experiments::ParamKind::choice:
      return "choice";
  }
  return "";
}

const char* groupName(experiments::ParamGroup g) {
  switch (g) {
    case experiments::ParamGroup::learn:
      return "learn";
    case experiments::ParamGroup::planner:
      return "planner";
    case experiments::ParamGroup::executor:
      return "executor";
    case experiments::ParamGroup::scenario:
      return "scenario";
  }
  return "";
}

/// A parameter's value as Python has it: int, float, bool or the choice's name.
py::object paramValue(const experiments::Param& p, double v) {
  switch (p.kind) {
    case experiments::ParamKind::integer:
      return py::int_(static_cast<long long>(v));
    case experiments::ParamKind::number:
      return py::float_(v);
    case experiments::ParamKind::boolean:
      return py::bool_(v != 0.0);
    case experiments::ParamKind::choice:
      return py::str(p.choices.at(static_cast<std::size_t>(v)));
  }
  return py::none();
}

py::list paramsList() {
  py::list out;
  for (const experiments::Param& p : experiments::params()) {
    py::dict d;
    d["name"] = p.name;
    d["flag"] = "--" + p.flag;
    d["kind"] = kindName(p.kind);
    d["group"] = groupName(p.group);
    d["unit"] = p.unit;
    d["doc"] = p.doc;
    d["range"] = experiments::rangeText(p);
    d["family"] = p.family;
    if (p.kind == experiments::ParamKind::choice) d["choices"] = p.choices;
    py::dict defaults;
    for (const experiments::Family& f : experiments::families()) {
      if (!experiments::appliesTo(p, f.name)) continue;
      const experiments::TrialSettings s{f.planner, f.learn, f.executor, f.scenario_settings};
      defaults[py::str(f.name)] = paramValue(p, p.get(s));
    }
    d["defaults"] = defaults;
    out.append(d);
  }
  return out;
}

// --- one trial
// ------------------------------------------------------------------------------------

/// `strm run ARGV`: the --json object's text, and the trial's cycles.csv and trace CSV text.
py::tuple runTrial(const std::vector<std::string>& argv, bool with_cycles, bool with_trace) {
  return guarded("run", [&] {
    std::string json, cycles, trace;
    {
      const py::gil_scoped_release release;
      cli::Args args("run", "", "");
      cli::addTrialFlags(args, variants::registry());
      std::vector<std::string> full = {"run"};
      full.insert(full.end(), argv.begin(), argv.end());
      parseArgs(args, full);
      cli::PreparedTrial prep;
      cli::prepareTrial(args, prep, variants::registry());
      const experiments::TrialOutcome o = experiments::runTrial(prep.setup);
      json = cli::trialJson(prep.setup, o.result).dump();
      if (with_cycles)
        cycles = experiments::cycleHeader() + "\n" + experiments::cycleRows(prep.setup, o);
      if (with_trace) trace = cli::traceCsv(o.result.trace, o.scenario->environment());
    }
    return py::make_tuple(json, cycles, trace);
  });
}

// --- strm's planner on a trial's initial query
// ----------------------------------------------------

py::list planInitialQuery(const std::vector<std::string>& argv, double budget_s) {
  return guarded("plan", [&] {
    std::vector<experiments::baselines::StrmPlan> plans;
    {
      const py::gil_scoped_release release;
      if (!(budget_s >= 0.0) || budget_s > 86400.0)
        throw core::InputError("budget must be in [0, 86400] seconds");
      cli::Args args("plan", "", "");
      cli::addTrialFlags(args, variants::registry());
      std::vector<std::string> full = {"plan"};
      full.insert(full.end(), argv.begin(), argv.end());
      parseArgs(args, full);
      cli::PreparedTrial prep;
      cli::prepareTrial(args, prep, variants::registry());
      const experiments::TrialSetup& s = prep.setup;
      const std::unique_ptr<core::Scenario> sc = s.family->scenario(s.seed, s.scenario);
      plans = experiments::baselines::runStrmPlans(*sc, *s.model, s.variant, s.planner, s.seed,
                                                   budget_s, variants::registry());
    }
    py::list out;
    for (const experiments::baselines::StrmPlan& p : plans) {
      std::vector<std::vector<double>> path;
      for (const experiments::baselines::TimedPoint& x : p.path) {
        std::vector<double> row(x.q.data(), x.q.data() + x.q.size());
        row.push_back(x.tau);
        path.push_back(std::move(row));
      }
      py::dict d;
      d["found"] = p.found;
      d["cost"] = p.cost;
      d["objective_cost"] = p.objective_cost;
      d["time_s"] = p.time_s;
      d["initialize_s"] = p.initialize_s;
      d["search_s"] = p.search_s;
      d["roadmap_vertices"] = p.roadmap_vertices;
      d["path"] = path;
      out.append(d);
    }
    return out;
  });
}

// --- learning ------------------------------------------------------------------------------------

/// Learns from a family's demonstrator (`source` "family"), a demonstrations file ("file") or
/// strm-demos JSON text ("json"); `overrides` are (spec name, text) of learning parameters.
py::tuple learn(const std::string& source, const std::string& what, long long demo_seed,
                const std::vector<std::pair<std::string, std::string>>& overrides) {
  return guarded("learn", [&] {
    auto model = std::make_unique<core::TaskModel>();
    core::LearnReport report;
    std::size_t demos_count = 0;
    {
      const py::gil_scoped_release release;
      if (demo_seed < 0 || demo_seed > experiments::kMaxSeed)
        throw core::InputError("demo_seed must be an integer in [0, " +
                               std::to_string(experiments::kMaxSeed) + "]");
      experiments::TrialSettings settings;
      core::DemoSet demos;
      if (source == "family") {
        const experiments::Family& f = experiments::family(what);
        settings.learn = f.learn;
        demos = f.demonstrations(static_cast<long>(demo_seed));
      } else if (source == "file") {
        demos = core::loadDemoSet(what);
      } else {
        demos = core::parseDemoSet(what, "demonstrations");
      }
      for (const auto& [name, text] : overrides) {
        const experiments::Param* p = experiments::findParam(name);
        if (p == nullptr || p->group != experiments::ParamGroup::learn)
          throw core::InputError("unknown learning parameter '" + name +
                                 "' (the params() whose group is \"learn\")");
        p->set(settings, experiments::parseParamText(*p, text, name));
      }
      *model = core::learnTaskModel(demos, settings.learn, &report);
      demos_count = demos.demos.size();
    }
    py::dict r;
    r["iterations"] = report.iterations;
    r["converged"] = report.converged;
    r["log_likelihood"] = report.log_likelihood;
    r["mean_durations"] = report.mean_durations;
    r["demonstrations"] = demos_count;
    return py::make_tuple(std::move(model), r);
  });
}

// --- sweeps and databases ------------------------------------------------------------------------

py::dict sweep(const std::string& spec_or_path, bool is_path, const std::string& output, int jobs,
               int max_trials, const std::string& shard, bool progress_lines,
               const std::function<bool(py::dict)>& on_trial, bool handle_signals) {
  return guarded("sweep", [&] {
    experiments::SweepReport rep;
    std::optional<py::error_already_set> callback_error;
    {
      const py::gil_scoped_release release;
      const experiments::Spec spec = is_path
                                         ? experiments::loadSpec(spec_or_path)
                                         : experiments::parseSpec(spec_or_path, "spec", "python");
      experiments::SweepOptions opt;
      opt.progress = progress_lines;
      opt.output = output;
      opt.jobs = jobs;
      opt.max_trials = max_trials;
      if (!shard.empty()) opt.shard = experiments::parseShard(shard);
      opt.handle_signals = handle_signals;
      if (on_trial) {
        opt.on_trial = [&](const experiments::SweepProgress& p) {
          const py::gil_scoped_acquire acquire;
          try {
            py::dict d;
            d["done"] = p.done;
            d["total"] = p.total;
            d["run_now"] = p.run_now;
            d["successes_now"] = p.successes_now;
            d["trial"] = p.trial;
            d["success"] = p.success;
            d["failure_reason"] = p.failure_reason;
            d["update_mean_ms"] = p.update_mean_ms;
            return on_trial(d);
          } catch (py::error_already_set& e) {
            callback_error.emplace(std::move(e));
            return false;
          }
        };
      }
      rep = experiments::runSweep(spec, opt);
    }
    if (callback_error) throw std::move(*callback_error);
    py::dict d;
    d["folder"] = rep.folder;
    d["trials_total"] = rep.trials_total;
    d["trials_skipped"] = rep.trials_skipped;
    d["trials_run"] = rep.trials_run;
    d["stopped_by"] = rep.stopped_by == SIGINT    ? "SIGINT"
                      : rep.stopped_by == SIGTERM ? "SIGTERM"
                      : rep.stopped_by_callback   ? "callback"
                                                  : "";
    return d;
  });
}

py::list db(const std::string& out, const std::vector<std::string>& folders) {
  return guarded("db", [&] {
    std::vector<experiments::DbImport> added;
    {
      const py::gil_scoped_release release;
      added = experiments::importRunFolders(out, folders);
    }
    py::list l;
    for (const experiments::DbImport& r : added)
      l.append(py::dict(py::arg("folder") = r.folder, py::arg("run_id") = r.run_id,
                        py::arg("trials") = r.trials, py::arg("cycles") = r.cycles));
    return l;
  });
}

}  // namespace
}  // namespace strm::python

PYBIND11_MODULE(_strm, m) {
  using namespace strm;
  using namespace strm::python;
  m.doc() = "strm's C++ half; use the strm package (docs/python.md).";
  static py::exception<core::InputError> input_error(m, "InputError", PyExc_ValueError);
  g_input_error = input_error.ptr();
  m.attr("SCHEMA_VERSION") = experiments::kSchemaVersion;
  m.def("variants", &variantsList);
  m.def("axes", &axesList);
  m.def("families", &familiesList);
  m.def("params", &paramsList);
  m.def("run", &runTrial, py::arg("argv"), py::arg("with_cycles"), py::arg("with_trace"));
  m.def("plan", &planInitialQuery, py::arg("argv"), py::arg("budget_s"));
  m.def("learn", &learn, py::arg("source"), py::arg("what"), py::arg("demo_seed"),
        py::arg("overrides"));
  m.def("sweep", &sweep, py::arg("spec_or_path"), py::arg("is_path"), py::arg("output"),
        py::arg("jobs"), py::arg("max_trials"), py::arg("shard"), py::arg("progress_lines"),
        py::arg("on_trial"), py::arg("handle_signals"));
  m.def("db", &db, py::arg("out"), py::arg("folders"));
  py::class_<core::TaskModel>(m, "TaskModel")
      .def_property_readonly("states", &core::TaskModel::states)
      .def_property_readonly("feature_dim", &core::TaskModel::featureDim)
      .def("to_json", &core::TaskModel::toJson)
      .def("save", [](const core::TaskModel& t,
                      const std::string& path) { guarded("learn", [&] { t.save(path); }); })
      .def_static("load",
                  [](const std::string& path) {
                    return guarded("learn", [&] { return core::TaskModel::load(path); });
                  })
      .def_static("from_json", [](const std::string& text) {
        return guarded("learn", [&] { return core::TaskModel::fromJson(text, "model"); });
      });
}
