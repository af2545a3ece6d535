#include "experiments/params.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <type_traits>

#include "experiments/families.hpp"
#include "variants/registry.hpp"

namespace strm::experiments {

using core::InputError;
using core::json_io::Json;
namespace jio = core::json_io;

namespace {

/// Shortest text of a bound or default: 1500, 0.5, 1e+06.
std::string num(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::ostringstream o;
  o << v;
  return o.str();
}

/// A value as JSON text for an error message; invalid UTF-8 (from the command line) is replaced,
/// not thrown on (found by tests/fuzz/fuzz_args).
std::string shown(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// One declaration: the member path Ms... from TrialSettings to the setting (a fold over .*),
/// and `per_unit` = shown value / stored value (1000 for a setting stored in s and shown in ms).
template <auto... Ms>
Param bind(Param p, double per_unit = 1.0) {
  // Only real-valued settings are scaled; an enum, bool or integer setting ignores per_unit
  // (the casts keep clang from calling the capture unused in those instantiations).
  p.get = [per_unit](const TrialSettings& s) {
    static_cast<void>(per_unit);
    const auto& m = (s.*....*Ms);
    using T = std::remove_cvref_t<decltype(m)>;
    if constexpr (std::is_enum_v<T>)
      return static_cast<double>(static_cast<int>(m));
    else
      return static_cast<double>(m) * per_unit;
  };
  p.set = [per_unit](TrialSettings& s, double v) {
    static_cast<void>(per_unit);
    auto& m = (s.*....*Ms);
    using T = std::remove_cvref_t<decltype(m)>;
    if constexpr (std::is_enum_v<T>)
      m = static_cast<T>(static_cast<int>(v));
    else if constexpr (std::is_same_v<T, bool>)
      m = v != 0.0;
    else if constexpr (std::is_integral_v<T>)
      m = static_cast<T>(v);
    else
      m = v / per_unit;
  };
  return p;
}

Param make(std::string name, std::string flag, ParamKind kind, ParamGroup g, std::string unit,
           std::string doc) {
  Param p;
  p.name = std::move(name);
  p.flag = std::move(flag);
  p.kind = kind;
  p.group = g;
  p.unit = std::move(unit);
  p.doc = std::move(doc);
  return p;
}

Param integer(std::string name, std::string flag, ParamGroup g, double lo, double hi,
              std::string doc) {
  Param p = make(std::move(name), std::move(flag), ParamKind::integer, g, "", std::move(doc));
  p.lo = lo;
  p.hi = hi;
  return p;
}

Param number(std::string name, std::string flag, ParamGroup g, std::string unit, double lo,
             bool lo_open, double hi, std::string doc) {
  Param p =
      make(std::move(name), std::move(flag), ParamKind::number, g, std::move(unit), std::move(doc));
  p.lo = lo;
  p.lo_open = lo_open;
  p.hi = hi;
  return p;
}

Param boolean(std::string name, std::string flag, ParamGroup g, std::string doc) {
  Param p = make(std::move(name), std::move(flag), ParamKind::boolean, g, "", std::move(doc));
  p.hi = 1;
  return p;
}

Param choice(std::string name, std::string flag, ParamGroup g, std::vector<std::string> choices,
             std::string doc) {
  Param p = make(std::move(name), std::move(flag), ParamKind::choice, g, "", std::move(doc));
  p.choices = std::move(choices);
  p.hi = static_cast<double>(p.choices.size()) - 1;
  return p;
}

using TS = TrialSettings;
using PS = variants::PlannerSettings;
using LS = core::LearnSettings;
using ES = core::ExecutorSettings;
using BS = variants::BiasedSamplingSettings;
using GS = core::GuidingPathSettings;
using IS = variants::IncrementalSettings;
using SS = ScenarioSettings;
using SenS = core::SensingSettings;
using PrS = core::PredictionSettings;
constexpr ParamGroup kLearn = ParamGroup::learn, kPlanner = ParamGroup::planner,
                     kExecutor = ParamGroup::executor, kScenario = ParamGroup::scenario;

Param only(Param p, std::string family) {
  p.family = std::move(family);
  return p;
}

static_assert(static_cast<int>(core::ClockKind::real) == 0 &&
                  static_cast<int>(core::ClockKind::fixed) == 1 &&
                  static_cast<int>(core::ClockKind::scaled) == 2,
              "the clock parameter's choices are listed in ClockKind's order");
static_assert(static_cast<int>(Nav2dPlacement::paper) == 0 &&
                  static_cast<int>(Nav2dPlacement::clear_loop) == 1,
              "the placement parameter's choices are listed in Nav2dPlacement's order");
static_assert(static_cast<int>(core::MotionKind::kJump) == 0 &&
                  static_cast<int>(core::MotionKind::kConstantVelocity) == 1 &&
                  static_cast<int>(core::MotionKind::kRandomWalk) == 2 &&
                  static_cast<int>(core::MotionKind::kSinusoid) == 3 &&
                  static_cast<int>(core::MotionKind::kCrossing) == 4,
              "the landmark_motion parameter's choices are listed in MotionKind's order");
static_assert(static_cast<int>(core::StepTiming::kPlan) == 0 &&
                  static_cast<int>(core::StepTiming::kPace) == 1,
              "the prediction_timing parameter's choices are listed in StepTiming's order");
static_assert(static_cast<int>(core::ModelKind::kHmm) == 0 &&
                  static_cast<int>(core::ModelKind::kTpGmm) == 1,
              "the model parameter's choices are listed in ModelKind's order");
static_assert(static_cast<int>(core::Connection::kRadius) == 0 &&
                  static_cast<int>(core::Connection::kKNearest) == 1 &&
                  static_cast<int>(core::Connection::kPrmStar) == 2,
              "the connection parameter's choices are listed in Connection's order");

std::vector<Param> makeParams() {
  return {
      bind<&TS::learn, &LS::states>(
          integer("states", "states", kLearn, 2, 10000, "S, task model states (HMM time steps)")),
      bind<&TS::learn, &LS::shrinkage>(number("shrinkage", "shrinkage", kLearn, "feature units^2",
                                              0, true, 1e6,
                                              "lambda added to every covariance diagonal")),
      bind<&TS::learn, &LS::max_iterations>(integer("learn_iterations", "max-iterations", kLearn, 1,
                                                    1e6, "cap on segmental k-means rounds")),
      bind<&TS::learn, &LS::clearance_factor>(
          number("clearance_factor", "clearance-factor", kLearn, "", 0, false, 1e3,
                 "landmark keep-out: factor x the smallest demonstrated distance (0: off)")),
      bind<&TS::learn, &LS::model>(choice("model", "task-model", kLearn, {"hmm", "tp-gmm"},
                                          "the task model learned: the paper's HMM or a "
                                          "task-parameterized GMM (docs/models.md)")),
      bind<&TS::learn, &LS::demonstrations>(
          integer("demonstrations", "demonstrations", kLearn, 0, 10000,
                  "demonstrations learned from (the family's demonstrator makes this many; 0: "
                  "all in the file)")),
      bind<&TS::planner, &PS::initial_samples>(
          integer("n0", "n0", kPlanner, 1, 1e7,
                  "N0, valid samples in the initial roadmap (at most max_vertices)")),
      bind<&TS::planner, &PS::samples_per_cycle>(
          integer("k", "k", kPlanner, 0, 1e6, "K, valid samples added every cycle")),
      bind<&TS::planner, &PS::connection_radius>(number("eps", "eps", kPlanner,
                                                        "configuration units", 0, true, 1e6,
                                                        "connection radius of the roadmap")),
      bind<&TS::planner, &PS::max_neighbors>(
          integer("max_neighbors", "max-neighbors", kPlanner, 0, 1e6,
                  "a new vertex joins at most its N nearest within eps (0: all)")),
      bind<&TS::planner, &PS::connection>(
          choice("connection", "connection", kPlanner, {"radius", "knearest", "prmstar"},
                 "a new vertex joins: every vertex within eps (max_neighbors), its connect_k "
                 "nearest, or its ceil(e (1 + 1/d) ln n) nearest (k-nearest PRM*)")),
      bind<&TS::planner, &PS::connect_k>(
          integer("connect_k", "connect-k", kPlanner, 1, 1e5,
                  "connection knearest: the nearest vertices a new vertex joins, at any distance")),
      bind<&TS::planner, &PS::max_vertices>(
          integer("max_vertices", "max-vertices", kPlanner, 1, 1e7,
                  "expansion stops at this roadmap size (the initial build included)")),
      bind<&TS::planner, &PS::move_samples>(
          integer("move_samples", "move-samples", kPlanner, 0, 1e7,
                  "extra samples around the guiding path after a landmark move")),
      bind<&TS::planner, &PS::move_samples_per_cycle>(
          integer("move_samples_per_cycle", "move-samples-per-cycle", kPlanner, 1, 1e6,
                  "at most this many of the move's samples per cycle")),
      bind<&TS::planner, &PS::guide_vertices>(
          boolean("guide_vertices", "guide-vertices", kPlanner,
                  "the guiding path joins the roadmap at the start and after a landmark move")),
      bind<&TS::planner, &PS::quadrature_points>(integer("quadrature_points", "quadrature-points",
                                                         kPlanner, 1, 32,
                                                         "Gauss-Legendre nodes per spatial edge")),
      bind<&TS::planner, &PS::biased, &BS::gamma>(number("gamma", "gamma", kPlanner, "", 0, true,
                                                         1e6, "biased sampling: covariance scale")),
      bind<&TS::planner, &PS::biased, &BS::uniform_fraction>(
          number("uniform_fraction", "uniform-fraction", kPlanner, "", 0, false, 1,
                 "biased sampling: fraction of draws taken uniformly")),
      bind<&TS::planner, &PS::biased, &BS::guiding, &GS::smoothness>(
          number("smoothness", "smoothness", kPlanner, "", 0, false, 1e6,
                 "guiding path: beta = smoothness x w^2")),
      bind<&TS::planner, &PS::biased, &BS::guiding, &GS::max_iterations>(
          integer("guiding_iterations", "guiding-iterations", kPlanner, 0, 1e6,
                  "guiding path: Levenberg-Marquardt iterations for new landmarks")),
      bind<&TS::planner, &PS::biased, &BS::guiding, &GS::warm_iterations>(
          integer("guiding_warm_iterations", "guiding-warm-iterations", kPlanner, 0, 1e6,
                  "guiding path: iterations when the landmarks are those of the last call")),
      bind<&TS::planner, &PS::biased, &BS::guiding, &GS::initial_damping>(
          number("guiding_damping", "guiding-damping", kPlanner, "", 0, true, 1e6,
                 "guiding path: initial Levenberg-Marquardt damping, relative to the diagonal")),
      bind<&TS::planner, &PS::biased, &BS::guiding, &GS::tolerance>(
          number("guiding_tolerance", "guiding-tolerance", kPlanner, "", 0, false, 1,
                 "guiding path: stop when the objective falls by less than this share")),
      bind<&TS::planner, &PS::move_distance>(
          number("move_distance", "move-distance", kPlanner, "m", 0, false, 1e6,
                 "a landmark moves (move_samples, guide vertices) when farther than this from "
                 "where the last move left it (0: on any change)")),
      bind<&TS::planner, &PS::landmark_tolerance>(
          number("landmark_tolerance", "landmark-tolerance", kPlanner, "m", 0, false, 1e6,
                 "costs are kept while every forecast landmark is within this of the one they "
                 "were computed for (0: re-evaluate on any change, the paper's)")),
      bind<&TS::planner, &PS::guide_vertices_per_cycle>(
          integer("guide_vertices_per_cycle", "guide-vertices-per-cycle", kPlanner, 0, 1e6,
                  "guide_vertices: at most this many guide points join per cycle after a move")),
      bind<&TS::planner, &PS::max_attempts_per_sample>(
          integer("max_attempts_per_sample", "max-attempts-per-sample", kPlanner, 1, 1e6,
                  "rejection sampling: draws per wanted valid sample before giving up")),
      bind<&TS::planner, &PS::best_final_goal>(
          boolean("best_final_goal", "best-final-goal", kPlanner,
                  "plans end at the vertex of least last-state cost (off: at any vertex of the "
                  "last step)")),
      bind<&TS::planner, &PS::final_cost_slack>(
          number("final_cost_slack", "final-cost-slack", kPlanner, "nats", 0, false, 1e9,
                 "best_final_goal: a plan to another last-step vertex is taken only if it ends at "
                 "most this above the best")),
      bind<&TS::planner, &PS::explore_samples>(
          integer("explore_samples", "explore-samples", kPlanner, 0, 1e7,
                  "uniform samples added after a cycle whose best final vertex was out of reach")),
      bind<&TS::planner, &PS::incremental, &IS::rebuild_budget>(
          integer("rebuild_budget", "rebuild-budget", kPlanner, 0, 1e12,
                  "incremental search: rebuild work per search while its labels are rebuilt")),
      bind<&TS::planner, &PS::incremental, &IS::rebuild_share>(
          number("rebuild_share", "rebuild-share", kPlanner, "", 0, false, 1e6,
                 "incremental search: rebuild work per search, at least this share of the last "
                 "from-scratch answer's arcs")),
      bind<&TS::planner, &PS::incremental, &IS::rebuild_cap>(
          integer("rebuild_cap", "rebuild-cap", kPlanner, 0, 1e12,
                  "incremental search: at most this much rebuild work per search (0: no cap)")),
      bind<&TS::planner, &PS::incremental, &IS::evaluation_weight>(
          number("evaluation_weight", "evaluation-weight", kPlanner, "", 0, false, 1e6,
                 "incremental search: a cost evaluation counts as this many arcs of rebuild work")),
      bind<&TS::planner, &PS::incremental, &IS::batch_share>(
          number("batch_share", "batch-share", kPlanner, "", 0, false, 1e6,
                 "incremental search: on new landmarks fill every cost at once if the last reset "
                 "relaxed this many arcs per cost (0: never)")),
      bind<&TS::planner, &PS::incremental, &IS::volatile_batch_share>(
          number("volatile_batch_share", "volatile-batch-share", kPlanner, "", 0, false, 1e6,
                 "incremental search: the same when the landmarks move every cycle (a search "
                 "answered from scratch alone; 0: never)")),
      bind<&TS::executor, &ES::deadline>(number("deadline_ms", "deadline-ms", kExecutor, "ms", 0,
                                                true, 1e7, "replanning deadline"),
                                         1000.0),
      bind<&TS::executor, &ES::clock>(
          choice("clock", "clock", kExecutor, {"real", "fixed", "scaled"},
                 "simulated time per cycle: measured wall time, fixed_period_ms, or slowdown x "
                 "measured wall time (a machine slowdown times slower)")),
      bind<&TS::executor, &ES::slowdown>(
          number("slowdown", "slowdown", kExecutor, "", 0, true, 1e4,
                 "scaled clock: simulated s per measured wall s (1 = the real clock)")),
      bind<&TS::executor, &ES::fixed_period>(
          number("fixed_period_ms", "fixed-period-ms", kExecutor, "ms", 0, true, 1e7,
                 "cycle period under the fixed clock"),
          1000.0),
      bind<&TS::executor, &ES::time_cap>(number("time_cap_s", "time-cap", kExecutor, "s", 0, true,
                                                1e7, "simulated time before the trial is cut off")),
      bind<&TS::executor, &ES::max_cycles>(
          integer("max_cycles", "max-cycles", kExecutor, 1, 1e8, "cap on replanning cycles")),
      bind<&TS::executor, &ES::min_period>(
          number("min_period_ms", "min-period-ms", kExecutor, "ms", 0, false, 1e7,
                 "real/scaled clock: a cycle starts no sooner than this after the previous one "
                 "started "
                 "(a sensor rate; 0 = back to back, the paper's)"),
          1000.0),
      bind<&TS::planner, &PS::goal_hysteresis>(
          number("goal_hysteresis", "goal-hysteresis", kPlanner, "nats", 0, false, 1e9,
                 "incremental search: keep the last goal vertex while within this of the best")),
      bind<&TS::planner, &PS::join_committed>(
          boolean("join_committed", "join-committed", kPlanner,
                  "the robot's vertex also joins the last plan's vertices within eps (beyond "
                  "max_neighbors), so a new plan can finish the edge the robot is on")),
      bind<&TS::scenario, &SS::nav2d_placement>(only(
          choice("placement", "placement", kScenario, {"paper", "clear-loop"},
                 "nav2d obstacles: anywhere but over start, goal and beacon disc (paper §V-A), "
                 "or none within ~2.1 m of the beacon (the loop kept clear)"),
          "nav2d")),
      bind<&TS::scenario, &SS::extrapolation_margin>(only(
          number("extrapolation_margin", "extrapolation-margin", kScenario, "m", 0, false, 2,
                 "nav2d test beacons outside the demonstrated region: 0, drawn from it; m > 0, "
                 "from it moved +x by its width plus m (docs/models.md)"),
          "nav2d")),
      bind<&TS::scenario, &SS::landmark_motion>(choice(
          "landmark_motion", "landmark-motion", kScenario, core::motionNames(),
          "how the landmark moves from its trigger on: the task's scripted jump (the paper's), "
          "or on and on inside its region (docs/design.md §17)")),
      bind<&TS::scenario, &SS::landmark_speed>(
          number("landmark_speed", "landmark-speed", kScenario,
                 "x the demonstrations' mean task-point speed", 0, false, 100,
                 "speed of a moving landmark (not of a jump)")),
      bind<&TS::scenario, &SS::moving_obstacles>(
          integer("moving_obstacles", "moving-obstacles", kScenario, 0, 64,
                  "obstacles that move on their own from the start (nav2d discs, Baxter hands; "
                  "0: none, the paper's; docs/design.md §18)")),
      bind<&TS::scenario, &SS::obstacle_motion>(
          choice("obstacle_motion", "obstacle-motion", kScenario, core::motionNames(),
                 "how a moving obstacle moves: constant-velocity (bouncing), random-walk, "
                 "sinusoid or crossing (to and fro across the task's corridor; Baxter: crossing "
                 "only); not jump")),
      bind<&TS::scenario, &SS::obstacle_speed>(number("obstacle_speed", "obstacle-speed", kScenario,
                                                      "x the demonstrations' mean task-point speed",
                                                      0, false, 100, "speed of a moving obstacle")),
      bind<&TS::planner, &PS::obstacle_margin>(
          number("obstacle_margin", "obstacle-margin", kPlanner, "m", 0, false, 100,
                 "revalidation: added to a moving obstacle's radius for the roadmap's edges")),
      bind<&TS::planner, &PS::cell_size>(number("cell_size", "cell-size", kPlanner, "m", 0, true,
                                                1e6, "revalidation cell-map: side of a cell")),
      bind<&TS::planner, &PS::obstacle_tolerance>(
          number("obstacle_tolerance", "obstacle-tolerance", kPlanner, "m", 0, false, 100,
                 "revalidation: a sensed obstacle this near the ball the edges were judged "
                 "against is not revisited (at most obstacle_margin)")),
      bind<&TS::executor, &ES::sensing, &SenS::reading_period>(
          number("reading_period_ms", "reading-period-ms", kExecutor, "ms", 0, false, 1e7,
                 "a landmark is read at most this often (0: every cycle, the paper's)"),
          1000.0),
      bind<&TS::executor, &ES::sensing, &SenS::noise>(
          number("sensor_noise", "sensor-noise", kExecutor, "m", 0, false, 1e3,
                 "standard deviation of Gaussian noise on each coordinate of a reading")),
      bind<&TS::executor, &ES::sensing, &SenS::occlusion_rate>(
          number("occlusion_rate", "occlusion-rate", kExecutor, "", 0, false, 1,
                 "share of time each landmark is hidden from the sensor (0: never)")),
      bind<&TS::executor, &ES::sensing, &SenS::occlusion_s>(
          number("occlusion_s", "occlusion-s", kExecutor, "s", 0, true, 1e6,
                 "mean length of an interval in which a landmark is hidden")),
      bind<&TS::executor, &ES::prediction, &PrS::accel_density>(
          number("kalman_accel", "kalman-accel", kExecutor, "m^2/s^3", 0, false, 1e6,
                 "prediction kalman: spectral density of the landmark's random acceleration")),
      bind<&TS::executor, &ES::prediction, &PrS::timing>(
          choice("prediction_timing", "prediction-timing", kExecutor, core::stepTimingNames(),
                 "prediction kalman/oracle: when each task step is expected: when the executed "
                 "plan reaches it (plan) or at the demonstrations' pace (pace)")),
      bind<&TS::executor, &ES::prediction, &PrS::initial_speed>(
          number("kalman_initial_speed", "kalman-initial-speed", kExecutor, "m/s", 0, false, 1e6,
                 "prediction kalman: prior standard deviation of each velocity coordinate")),
      bind<&TS::executor, &ES::prediction, &PrS::widen>(
          boolean("kalman_widen", "kalman-widen", kExecutor,
                  "prediction kalman: the prediction variance widens each step's Gaussian "
                  "(false: plan for the predicted means alone)")),
      bind<&TS::executor, &ES::prediction, &PrS::walls>(
          boolean("kalman_walls", "kalman-walls", kExecutor,
                  "prediction kalman: predicted landmarks bounce off the walls of their region "
                  "(false: straight on)")),
  };
}

}  // namespace

const std::vector<Param>& params() {
  static const std::vector<Param> kParams = makeParams();
  return kParams;
}

const Param* findParam(std::string_view name) {
  for (const Param& p : params())
    if (p.name == name) return &p;
  return nullptr;
}

std::string rangeText(const Param& p) {
  switch (p.kind) {
    case ParamKind::integer:
      return "integer in [" + num(p.lo) + ", " + num(p.hi) + "]";
    case ParamKind::number:
      return "number in " + std::string(p.lo_open ? "(" : "[") + num(p.lo) + ", " + num(p.hi) + "]";
    case ParamKind::boolean:
      return "true | false";
    case ParamKind::choice: {
      std::string s;
      for (const std::string& c : p.choices) s += (s.empty() ? "" : " | ") + c;
      return s;
    }
  }
  return "";
}

double readParam(const Param& p, const Json& value, const std::string& where) {
  switch (p.kind) {
    case ParamKind::integer:
      return static_cast<double>(
          jio::integer(value, where, static_cast<long long>(p.lo), static_cast<long long>(p.hi)));
    case ParamKind::number: {
      const double v = jio::number(value, where);
      if (v < p.lo || (p.lo_open && v == p.lo) || v > p.hi)
        throw InputError(where + ": must be a " + rangeText(p) + ", got " + shown(value));
      return v;
    }
    case ParamKind::boolean:
      if (!value.is_boolean()) throw InputError(where + ": expected true or false");
      return value.get<bool>() ? 1.0 : 0.0;
    case ParamKind::choice:
      if (value.is_string())
        for (std::size_t i = 0; i < p.choices.size(); ++i)
          if (value.get_ref<const std::string&>() == p.choices[i]) return static_cast<double>(i);
      throw InputError(where + ": must be one of " + rangeText(p) + ", got " + shown(value));
  }
  return 0.0;
}

double parseParamText(const Param& p, const std::string& text, const std::string& where) {
  switch (p.kind) {
    case ParamKind::boolean:
      if (text == "on" || text == "true") return 1.0;
      if (text == "off" || text == "false") return 0.0;
      throw InputError(where + ": must be on or off, got '" + text + "'");
    case ParamKind::choice:
      return readParam(p, Json(text), where);
    default: {
      // The text is read as a JSON number, so the command line and specs share one range check.
      Json value;
      try {
        value = Json::parse(text);
      } catch (const Json::exception&) {
        value = Json(text);  // not a number: refused below, with the text quoted
      }
      if (!value.is_number())
        throw InputError(where + ": must be a " + rangeText(p) + ", got '" + text + "'");
      return readParam(p, value, where);
    }
  }
}

Json paramToJson(const Param& p, const TrialSettings& s) {
  const double v = p.get(s);
  switch (p.kind) {
    case ParamKind::integer:
      return Json(static_cast<std::int64_t>(v));
    case ParamKind::number:
      return Json(v);
    case ParamKind::boolean:
      return Json(v != 0.0);
    case ParamKind::choice:
      return Json(p.choices.at(static_cast<std::size_t>(v)));
  }
  return Json();
}

bool appliesTo(const Param& p, const std::string& family) {
  return p.family.empty() || p.family == family;
}

std::string familyDefaults(const Param& p) {
  std::vector<std::pair<std::string, std::string>> values;
  for (const Family& f : families()) {
    if (!appliesTo(p, f.name)) continue;
    const TrialSettings s{f.planner, f.learn, f.executor, f.scenario_settings};
    values.emplace_back(f.name, paramToJson(p, s).dump());
  }
  bool same = true;
  for (const auto& v : values) same = same && v.second == values.front().second;
  if (same && values.size() == 1 && !p.family.empty())
    return p.family + " " + values.front().second;
  if (same) return values.front().second;
  std::string out;
  for (const auto& [family, value] : values)
    out += (out.empty() ? "" : ", ") + family + " " + value;
  return out;
}

void checkParams(const TrialSettings& s, const std::string& where) {
  const auto& pl = s.planner;
  if (pl.initial_samples > pl.max_vertices)
    throw InputError(where + ": n0 (" + std::to_string(pl.initial_samples) +
                     ") exceeds max_vertices (" + std::to_string(pl.max_vertices) +
                     "); the initial roadmap would stop at max_vertices");
  const auto product =
      static_cast<std::uint64_t>(pl.max_vertices) * static_cast<std::uint64_t>(s.learn.states);
  if (product > std::uint64_t{0xFFFFFFFFu})
    throw InputError(where + ": max_vertices x states = " + std::to_string(product) +
                     " product vertices, more than 32-bit ids hold (4294967295)");
  // A setting its mode ignores would be recorded in trials.csv but never applied.
  if (s.executor.clock != core::ClockKind::scaled && s.executor.slowdown != 1.0)
    throw InputError(where +
                     ": slowdown is the scaled clock's (set clock to scaled, or leave "
                     "slowdown at 1)");
  if (s.scenario.landmark_motion == core::MotionKind::kJump &&
      s.scenario.landmark_speed != ScenarioSettings{}.landmark_speed)
    throw InputError(where +
                     ": landmark_speed is a moving landmark's (set landmark_motion, or leave "
                     "landmark_speed at its default)");
  if (s.scenario.obstacle_motion == core::MotionKind::kJump)
    throw InputError(where +
                     ": obstacle_motion jump is the landmark's scripted move; a moving obstacle "
                     "is constant-velocity, random-walk, sinusoid or crossing");
  if (s.scenario.moving_obstacles == 0 &&
      (s.scenario.obstacle_speed != ScenarioSettings{}.obstacle_speed ||
       s.scenario.obstacle_motion != ScenarioSettings{}.obstacle_motion))
    throw InputError(where +
                     ": obstacle_speed and obstacle_motion are the moving obstacles' (set "
                     "moving_obstacles, or leave them at their defaults)");
  if (pl.obstacle_tolerance > pl.obstacle_margin)
    throw InputError(where +
                     ": obstacle_tolerance must not exceed obstacle_margin (edges judged "
                     "with the margin keep clear of an obstacle by the difference)");
  if (pl.connection != core::Connection::kKNearest &&
      pl.connect_k != variants::PlannerSettings{}.connect_k)
    throw InputError(where +
                     ": connect_k is the knearest connection's (set connection to "
                     "knearest, or leave connect_k at its default)");
}

std::string paramsMarkdown() {
  std::string o = "| parameter | flag | accepted | default | meaning |\n|---|---|---|---|---|\n";
  for (const Param& p : params()) {
    const std::string unit = p.unit.empty() ? "" : ", " + p.unit;
    std::string range = rangeText(p);  // "a | b" would split the cell
    for (std::size_t at; (at = range.find(" | ")) != std::string::npos;)
      range.replace(at, 3, " or ");
    o += "| `" + p.name + "` | `--" + p.flag + "` | " + range + unit + " | " + familyDefaults(p) +
         " | " + p.doc + " |\n";
  }
  return o;
}

std::string paramsHelp() {
  std::string o;
  for (const Param& p : params()) {
    const std::string unit = p.unit.empty() ? "" : ", " + p.unit;
    o += "  " + p.name + ": " + rangeText(p) + unit + " (default: " + familyDefaults(p) +
         ")\n      " + p.doc + "\n";
  }
  return o;
}

}  // namespace strm::experiments
