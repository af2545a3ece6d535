#include "experiments/render.hpp"

#include <algorithm>
#include <sstream>

#include "environments/nav2d/nav2d.hpp"
#include "experiments/svg.hpp"

namespace strm::experiments {

namespace nav = environments::nav2d;

using svg::Canvas;
using svg::fmt;

namespace {

// The steps of the nav2d picture, drawn in this order (later ones on top).

/// The world's square and the beacon and goal regions.
void drawField(std::ostringstream& o, const Canvas& c, const nav::Description& d) {
  o << fmt(
      "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='#fafafa' stroke='#333' "
      "stroke-width='1.2'/>\n",
      c.x(0), c.y(d.width), d.width * c.scale, d.width * c.scale);
  const auto region = [&](const nav::Region& r, const char* fill) {
    o << fmt(
        "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='%s' fill-opacity='0.35' "
        "stroke='%s' stroke-opacity='0.8'/>\n",
        c.x(r.lo.x()), c.y(r.hi.y()), (r.hi.x() - r.lo.x()) * c.scale,
        (r.hi.y() - r.lo.y()) * c.scale, fill, fill);
  };
  region(d.beacon_region, "#f2c500");
  region(d.goal_region, "#3cb44b");
}

/// The final roadmap, faint.
void drawRoadmap(std::ostringstream& o, const Canvas& c, const TrialOutcome& outcome) {
  // At most ~6000 edges (an even subsample) keep the file small; every vertex is a dot.
  o << "<g fill='#8a8a8a' fill-opacity='0.35'>\n";
  for (const core::Vec& p : outcome.roadmap_vertices)
    o << fmt("<circle cx='%.1f' cy='%.1f' r='0.9'/>", c.x(p[0]), c.y(p[1]));
  o << "\n</g>\n";
  o << "<g stroke='#8a8a8a' stroke-opacity='0.18' stroke-width='0.6'>\n";
  const std::size_t stride = std::max<std::size_t>(1, outcome.roadmap_edges.size() / 6000);
  for (std::size_t k = 0; k < outcome.roadmap_edges.size(); k += stride) {
    const auto& [a, b] = outcome.roadmap_edges[k];
    const core::Vec& p = outcome.roadmap_vertices[a];
    const core::Vec& q = outcome.roadmap_vertices[b];
    o << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f'/>", c.x(p[0]), c.y(p[1]), c.x(q[0]),
             c.y(q[1]));
  }
  o << "\n</g>\n";
}

void drawObstacles(std::ostringstream& o, const Canvas& c, const nav::Description& d) {
  for (const nav::Circle& ob : d.obstacles)
    o << fmt("<circle cx='%.1f' cy='%.1f' r='%.1f' fill='#d64541' fill-opacity='0.85'/>\n",
             c.x(ob.centre.x()), c.y(ob.centre.y()), ob.radius * c.scale);
}

/// The demonstrations, each in its own landmark frame, as recorded.
void drawDemonstrations(std::ostringstream& o, const Canvas& c, const core::DemoSet& demos) {
  o << "<g fill='none' stroke='#6f6f9f' stroke-opacity='0.45' stroke-width='1'>\n";
  for (const core::Demonstration& demo : demos.demos) {
    o << "<polyline points='";
    for (int t = 0; t < demo.frames(); t += 2)
      o << fmt("%.1f,%.1f ", c.x(demo.configurations(0, t)), c.y(demo.configurations(1, t)));
    o << "'/>\n";
  }
  o << "</g>\n";
}

/// The beacon before (dashed) and after its jump, the goal with its tolerance.
void drawBeaconAndGoal(std::ostringstream& o, const Canvas& c, const nav::Description& d) {
  o << fmt(
      "<circle cx='%.1f' cy='%.1f' r='%.1f' fill='none' stroke='#b08d00' stroke-width='2' "
      "stroke-dasharray='5,4'/>\n",
      c.x(d.beacon_before.x()), c.y(d.beacon_before.y()), d.beacon_radius * c.scale);
  if (d.moved) {
    o << fmt(
        "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#b08d00' stroke-width='1.5' "
        "marker-end='url(#arrow)'/>\n",
        c.x(d.beacon_before.x()), c.y(d.beacon_before.y()), c.x(d.beacon_after.x()),
        c.y(d.beacon_after.y()));
  }
  o << "<defs><marker id='arrow' viewBox='0 0 10 10' refX='9' refY='5' markerWidth='6' "
       "markerHeight='6' orient='auto'><path d='M0,0 L10,5 L0,10 z' fill='#b08d00'/></marker>"
       "</defs>\n";
  o << fmt(
      "<circle cx='%.1f' cy='%.1f' r='%.1f' fill='#f2c500' stroke='#8a6d00' "
      "stroke-width='1.5'/>\n",
      c.x(d.beacon_after.x()), c.y(d.beacon_after.y()), d.beacon_radius * c.scale);
  o << fmt(
      "<circle cx='%.1f' cy='%.1f' r='%.1f' fill='#3cb44b' fill-opacity='0.25' "
      "stroke='#1e7a2c' stroke-width='1.5'/>\n",
      c.x(d.goal.x()), c.y(d.goal.y()), d.goal_tolerance * c.scale);
  o << fmt("<circle cx='%.1f' cy='%.1f' r='4' fill='#1e7a2c'/>\n", c.x(d.goal.x()),
           c.y(d.goal.y()));
}

/// A few plans along the way (dashed) and the sampler's last guiding trajectory.
void drawPlans(std::ostringstream& o, const Canvas& c, const TrialOutcome& outcome) {
  for (const auto& [t, plan] : outcome.result.plans) {
    o << "<polyline fill='none' stroke='#1f5fbf' stroke-opacity='0.55' stroke-width='1.2' "
         "stroke-dasharray='4,3' points='";
    for (const core::Vec& q : plan.q) o << fmt("%.1f,%.1f ", c.x(q[0]), c.y(q[1]));
    o << "'/>\n";
  }
  // The last guiding trajectory (obstacles ignored), one dot per state.
  if (!outcome.guiding_path.empty()) {
    o << "<polyline fill='none' stroke='#e07b00' stroke-width='1.4' stroke-dasharray='1,3' "
         "stroke-linecap='round' points='";
    for (const core::Vec& q : outcome.guiding_path) o << fmt("%.1f,%.1f ", c.x(q[0]), c.y(q[1]));
    o << "'/>\n";
    for (const core::Vec& q : outcome.guiding_path)
      o << fmt("<circle cx='%.1f' cy='%.1f' r='2' fill='#e07b00'/>", c.x(q[0]), c.y(q[1]));
    o << "\n";
  }
}

/// The executed path, coloured by task step, and the start.
void drawExecuted(std::ostringstream& o, const Canvas& c, const nav::Description& d,
                  const TrialOutcome& outcome, int states) {
  const core::ExecutedTrace& tr = outcome.result.trace;
  std::vector<Eigen::Vector2d> path;
  for (const core::Vec& q : tr.q) path.emplace_back(q[0], q[1]);
  svg::stepColouredPath(o, c, path, tr.step, states, 3.2);
  o << fmt("<circle cx='%.1f' cy='%.1f' r='5' fill='white' stroke='black' stroke-width='2'/>\n",
           c.x(d.start.x()), c.y(d.start.y()));
}

/// The title, the trial's figures and the legend below the world.
void drawNav2dLegend(std::ostringstream& o, double margin, double side, const TrialSetup& setup,
                     const TrialOutcome& outcome) {
  const core::TrialResult& r = outcome.result;
  const double ly = side + 8;
  svg::titleLine(o, margin, ly + 12, "nav2d", setup.seed, setup.variant.name,
                 svg::verdictText(r.verdict));
  svg::note(
      o, margin, ly + 30,
      fmt("%zu cycles, %d pauses; roadmap %zu vertices; executed path coloured by task step "
          "0 → %d",
          r.cycles.size(), r.pauses, outcome.roadmap_vertices.size(), setup.model->states() - 1));
  svg::rampBar(o, margin, ly + 40);
  const double lx = margin + 210;
  svg::legendLine(o, lx, ly + 45, "stroke='#1f5fbf' stroke-dasharray='4,3' stroke-width='1.5'",
                  "plans");
  svg::legendLine(o, lx + 80, ly + 45, "stroke='#6f6f9f' stroke-width='1.2'", "demonstrations");
  svg::legendSymbol(o, lx + 210, ly + 45,
                    fmt("<circle cx='%.0f' cy='%.0f' r='6' fill='#d64541'/>", lx + 222, ly + 45),
                    "obstacles", 22);
  svg::legendSymbol(o, margin, ly + 68,
                    fmt("<circle cx='%.0f' cy='%.0f' r='6' fill='none' stroke='#b08d00' "
                        "stroke-dasharray='3,2'/><circle cx='%.0f' cy='%.0f' r='6' "
                        "fill='#f2c500'/>",
                        margin + 6, ly + 68, margin + 22, ly + 68),
                    "beacon before / after the jump", 34);
  svg::legendSymbol(o, lx + 80, ly + 68,
                    fmt("<rect x='%.0f' y='%.0f' width='12' height='12' fill='#3cb44b' "
                        "fill-opacity='0.35'/>",
                        lx + 80, ly + 62),
                    "goal (tolerance) and region", 18);
}

}  // namespace

std::string renderNav2d(const TrialSetup& setup, const TrialOutcome& outcome,
                        const core::DemoSet& demos) {
  const auto* sc = dynamic_cast<const nav::Nav2dScenario*>(outcome.scenario.get());
  if (!sc) throw core::InputError("render: the trial is not a nav2d scenario");
  const nav::Description d = sc->describe();
  const double margin = 24.0;
  const Canvas c{.scale = 64.0, .left = margin, .top = margin, .u0 = 0.0, .v1 = d.width};
  const double side = d.width * c.scale + 2 * margin;
  const double legend_h = 92.0;
  std::ostringstream o;
  o << svg::open(side, side + legend_h);
  drawField(o, c, d);
  drawRoadmap(o, c, outcome);
  drawObstacles(o, c, d);
  drawDemonstrations(o, c, demos);
  drawBeaconAndGoal(o, c, d);
  drawPlans(o, c, outcome);
  drawExecuted(o, c, d, outcome, setup.model->states());
  drawNav2dLegend(o, margin, side, setup, outcome);
  o << svg::close();
  return o.str();
}

std::string renderTrial(const TrialSetup& setup, const TrialOutcome& outcome,
                        const core::DemoSet& demos) {
  const std::string family = outcome.scenario ? outcome.scenario->family() : "";
  if (family == "nav2d") return renderNav2d(setup, outcome, demos);
  if (family == "baxter") return renderBaxter(setup, outcome, demos);
  throw core::InputError("render: no picture for scenario family '" + family + "' (nav2d, baxter)");
}

}  // namespace strm::experiments
