#include "experiments/render.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "environments/nav2d/nav2d.hpp"

namespace strm::experiments {

namespace nav = environments::nav2d;

namespace {

/// A perceptually ordered colour ramp (dark blue -> teal -> yellow) for task progress in [0, 1].
std::string ramp(double u) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  u = std::clamp(u, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(u));
  const double f = u - i;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])),
                static_cast<int>(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
                static_cast<int>(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])));
  return buf;
}

struct Canvas {
  double scale, margin, width;
  double x(double wx) const { return margin + wx * scale; }
  double y(double wy) const { return margin + (width - wy) * scale; }
};

std::string fmt(const char* f, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

}  // namespace

std::string renderNav2d(const TrialSetup& setup, const TrialOutcome& outcome,
                        const core::DemoSet& demos) {
  const auto* sc = dynamic_cast<const nav::Nav2dScenario*>(outcome.scenario.get());
  if (!sc) throw core::InputError("render: the trial is not a nav2d scenario");
  const nav::Description d = sc->describe();
  const Canvas c{64.0, 24.0, d.width};
  const double side = d.width * c.scale + 2 * c.margin;
  const double legend_h = 92.0;
  std::ostringstream o;
  o << fmt(
      "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' "
      "viewBox='0 0 %.0f %.0f' font-family='Helvetica, Arial, sans-serif'>\n",
      side, side + legend_h, side, side + legend_h);
  o << fmt("<rect x='0' y='0' width='%.0f' height='%.0f' fill='white'/>\n", side, side + legend_h);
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
  // Roadmap, faint.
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
  // Obstacles.
  for (const nav::Circle& ob : d.obstacles)
    o << fmt("<circle cx='%.1f' cy='%.1f' r='%.1f' fill='#d64541' fill-opacity='0.85'/>\n",
             c.x(ob.centre.x()), c.y(ob.centre.y()), ob.radius * c.scale);
  // Demonstrations (each in its own landmark frame, as recorded).
  o << "<g fill='none' stroke='#6f6f9f' stroke-opacity='0.45' stroke-width='1'>\n";
  for (const core::Demonstration& demo : demos.demos) {
    o << "<polyline points='";
    for (int t = 0; t < demo.frames(); t += 2)
      o << fmt("%.1f,%.1f ", c.x(demo.configurations(0, t)), c.y(demo.configurations(1, t)));
    o << "'/>\n";
  }
  o << "</g>\n";
  // Beacon before (dashed) and after, goal with its tolerance.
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
  // A few plans along the way, dashed.
  const int S = setup.model->states();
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
  // The executed path, coloured by task step.
  const core::ExecutedTrace& tr = outcome.result.trace;
  for (std::size_t i = 1; i < tr.q.size(); ++i) {
    if ((tr.q[i] - tr.q[i - 1]).squaredNorm() == 0.0) continue;
    o << fmt(
        "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='%s' stroke-width='3.2' "
        "stroke-linecap='round'/>",
        c.x(tr.q[i - 1][0]), c.y(tr.q[i - 1][1]), c.x(tr.q[i][0]), c.y(tr.q[i][1]),
        ramp(static_cast<double>(tr.step[i]) / std::max(1, S - 1)).c_str());
  }
  o << "\n";
  o << fmt("<circle cx='%.1f' cy='%.1f' r='5' fill='white' stroke='black' stroke-width='2'/>\n",
           c.x(d.start.x()), c.y(d.start.y()));
  // Legend and title.
  const core::TrialResult& r = outcome.result;
  const double ly = side + 8;
  o << fmt(
      "<text x='%.0f' y='%.0f' font-size='15' font-weight='bold'>nav2d seed %ld — %s: %s</text>\n",
      c.margin, ly + 12, setup.seed, setup.variant.name.c_str(),
      r.verdict.success ? "success" : ("failure (" + r.verdict.reason + ")").c_str());
  o << fmt(
      "<text x='%.0f' y='%.0f' font-size='12' fill='#444'>%zu cycles, %d pauses; roadmap "
      "%zu vertices; executed path coloured by task step 0 → %d</text>\n",
      c.margin, ly + 30, r.cycles.size(), r.pauses, outcome.roadmap_vertices.size(), S - 1);
  for (int k = 0; k <= 20; ++k)
    o << fmt("<rect x='%.1f' y='%.0f' width='9' height='10' fill='%s'/>", c.margin + k * 9.0,
             ly + 40, ramp(k / 20.0).c_str());
  const double lx = c.margin + 210;
  o << fmt(
      "<line x1='%.0f' y1='%.0f' x2='%.0f' y2='%.0f' stroke='#1f5fbf' stroke-dasharray='4,3' "
      "stroke-width='1.5'/><text x='%.0f' y='%.0f' font-size='12'>plans</text>",
      lx, ly + 45, lx + 24, ly + 45, lx + 30, ly + 49);
  o << fmt(
      "<line x1='%.0f' y1='%.0f' x2='%.0f' y2='%.0f' stroke='#6f6f9f' stroke-width='1.2'/>"
      "<text x='%.0f' y='%.0f' font-size='12'>demonstrations</text>",
      lx + 80, ly + 45, lx + 104, ly + 45, lx + 110, ly + 49);
  o << fmt(
      "<circle cx='%.0f' cy='%.0f' r='6' fill='#d64541'/><text x='%.0f' y='%.0f' "
      "font-size='12'>obstacles</text>",
      lx + 222, ly + 45, lx + 232, ly + 49);
  o << fmt(
      "<circle cx='%.0f' cy='%.0f' r='6' fill='none' stroke='#b08d00' stroke-dasharray='3,2'/>"
      "<circle cx='%.0f' cy='%.0f' r='6' fill='#f2c500'/><text x='%.0f' y='%.0f' "
      "font-size='12'>beacon before / after the jump</text>",
      c.margin + 6, ly + 68, c.margin + 22, ly + 68, c.margin + 34, ly + 72);
  o << fmt(
      "<rect x='%.0f' y='%.0f' width='12' height='12' fill='#3cb44b' fill-opacity='0.35'/>"
      "<text x='%.0f' y='%.0f' font-size='12'>goal (tolerance) and region</text>",
      lx + 80, ly + 62, lx + 98, ly + 72);
  o << "</svg>\n";
  return o.str();
}

}  // namespace strm::experiments
