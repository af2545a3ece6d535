// The Baxter picture (render.hpp): three orthographic panels of the scene drawn from the scene's
// own primitives, the trial's spoon-tip path and the arm at a few instants.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "environments/baxter/baxter.hpp"
#include "experiments/render.hpp"
#include "experiments/svg.hpp"

namespace strm::experiments {

namespace bx = environments::baxter;
using svg::Canvas;
using svg::fmt;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// One orthographic panel: world axes u (to the right) and v (up) of the base frame.
struct View {
  const char* title;
  int u, v;  ///< axis indices (0 = x, 1 = y, 2 = z)
  Canvas c;
  double width, height;  ///< px
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {p[u], p[v]}; }
};

/// Convex hull (counter-clockwise, Andrew's monotone chain) of 2-D points.
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// Points on the surface of a box or cylinder whose projection's hull is the outline.
std::vector<Eigen::Vector3d> silhouettePoints(const bx::SceneObject& o) {
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d h = 0.5 * o.size;
  if (o.shape == bx::SceneObject::Shape::kBox) {
    for (int i = 0; i < 8; ++i)
      pts.push_back(o.pose * Eigen::Vector3d((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                                             (i & 4 ? 1 : -1) * h.z()));
  } else if (o.shape == bx::SceneObject::Shape::kCylinder) {
    for (int i = 0; i < 48; ++i) {
      const double th = 2.0 * M_PI * i / 48;
      for (double z : {-h.z(), h.z()})
        pts.push_back(o.pose *
                      Eigen::Vector3d(o.size.x() * std::cos(th), o.size.x() * std::sin(th), z));
    }
  } else {
    pts.push_back(o.pose.translation());
  }
  return pts;
}

/// The object's projected outline in `view` with the given attributes (the element has `cls`).
std::string outline(const View& view, const bx::SceneObject& o, const std::string& attrs,
                    const char* cls = "") {
  if (o.shape == bx::SceneObject::Shape::kSphere) {
    const Eigen::Vector2d c = view.project(o.pose.translation());
    return fmt("<circle class='%s' cx='%.1f' cy='%.1f' r='%.1f' %s/>\n", cls, view.c.x(c.x()),
               view.c.y(c.y()), o.size.x() * view.c.scale, attrs.c_str());
  }
  std::vector<Eigen::Vector2d> flat;
  for (const Eigen::Vector3d& p : silhouettePoints(o)) flat.push_back(view.project(p));
  return fmt("<polygon class='%s' points='%s' %s/>\n", cls, svg::points(view.c, hull(flat)).c_str(),
             attrs.c_str());
}

/// Fill and stroke of a fixed scene object by kind.
std::string objectStyle(bx::ObjectKind kind) {
  switch (kind) {
    case bx::ObjectKind::kTable:
      return "fill='#efe4d2' stroke='#b9a27f' stroke-width='1'";
    case bx::ObjectKind::kBody:
      return "fill='#d5d9df' stroke='#8a9099' stroke-width='1'";
    case bx::ObjectKind::kBucket:
      return "fill='#8c6d46' fill-opacity='0.85' stroke='#5c4529' stroke-width='0.6'";
    case bx::ObjectKind::kRoll:
      return "fill='#d64541' fill-opacity='0.8' stroke='#8e2420' stroke-width='1'";
    case bx::ObjectKind::kLamp:
      return "fill='#f2c500' fill-opacity='0.14' stroke='#b08d00' stroke-width='1.2' "
             "stroke-dasharray='6,3'";
    case bx::ObjectKind::kBowl:
      return "fill='#3d85c6' fill-opacity='0.45' stroke='#1c4f80' stroke-width='1.6'";
  }
  return "";
}
constexpr const char* kBowlBeforeStyle =
    "fill='none' stroke='#1c4f80' stroke-width='1.6' stroke-dasharray='5,4'";

/// Marker symbols (centre x, y in px).
std::string diamond(double x, double y, double r, const char* fill) {
  return fmt(
      "<polygon points='%.1f,%.1f %.1f,%.1f %.1f,%.1f %.1f,%.1f' fill='%s' stroke='black' "
      "stroke-width='1.2'/>",
      x, y - r, x + r, y, x, y + r, x - r, y, fill);
}
std::string star(double x, double y, double r, const char* fill) {
  std::string pts;
  for (int i = 0; i < 10; ++i) {
    const double a = -M_PI / 2 + i * M_PI / 5, rr = i % 2 ? 0.45 * r : r;
    pts += fmt("%.1f,%.1f ", x + rr * std::cos(a), y + rr * std::sin(a));
  }
  return fmt("<polygon points='%s' fill='%s' stroke='black' stroke-width='1'/>", pts.c_str(), fill);
}
std::string startDot(double x, double y) {
  return fmt("<circle cx='%.1f' cy='%.1f' r='5' fill='white' stroke='black' stroke-width='2'/>", x,
             y);
}
std::string endSquare(double x, double y) {
  return fmt("<rect x='%.1f' y='%.1f' width='9' height='9' fill='black'/>", x - 4.5, y - 4.5);
}
constexpr const char* kMoveColour = "#ff8c1a";
constexpr const char* kDumpColour = "#e0287d";

/// Grey of the arm at instant i of n: light (start) to dark (end).
std::string armGrey(std::size_t i, std::size_t n) {
  const double f = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 1.0;
  const int g = static_cast<int>(150 - 120 * f);
  return fmt("#%02x%02x%02x", g, g, g);
}

/// An instant at which the arm is drawn.
struct Instant {
  std::size_t sample;
  std::string label;
};

/// A run of trace samples [from, to].
struct Band {
  std::size_t from, to;
};

/// A time chart: value against simulated time, coloured by task step.
struct ChartSpec {
  std::string title;
  double left, top, width, height;                           ///< px
  double t_end;                                              ///< s, right edge
  double lo, hi, tick;                                       ///< value range and tick spacing
  std::vector<std::pair<double, std::string>> thresholds{};  ///< dashed horizontal lines
  std::vector<std::pair<double, double>> bands{};            ///< shaded time spans (s)
  std::vector<std::pair<double, const char*>> events{};      ///< vertical lines (s, colour)
  /// Thin faint curves drawn first (the demonstrations): (time, value) pairs.
  std::vector<std::vector<std::pair<double, double>>> background{};
};

void timeChart(std::ostream& o, const ChartSpec& ch, const std::vector<double>& time,
               const std::vector<double>& value, const std::vector<int>& step, int states) {
  const double sx = ch.width / ch.t_end, sy = ch.height / (ch.hi - ch.lo);
  // Pixel coordinates through a unit-scale canvas whose v grows upwards from the chart's bottom.
  const Canvas c{.scale = 1.0, .left = ch.left, .top = ch.top, .u0 = 0.0, .v1 = ch.height};
  const auto px = [&](double t, double v) { return Eigen::Vector2d(t * sx, (v - ch.lo) * sy); };
  o << fmt("<text x='%.1f' y='%.1f' font-size='13' font-weight='bold' fill='#333'>%s</text>\n",
           ch.left, ch.top - 8, ch.title.c_str());
  o << fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='#fbfbfb' stroke='#333'/>\n",
           ch.left, ch.top, ch.width, ch.height);
  for (const auto& [a, b] : ch.bands)
    o << fmt(
        "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='#8c6d46' "
        "fill-opacity='0.18'/>",
        c.x(a * sx), ch.top, std::max(1.0, (b - a) * sx), ch.height);
  o << "\n<g font-size='10' fill='#666'>";
  for (double v = ch.lo; v <= ch.hi + 1e-9; v += ch.tick)
    o << fmt(
        "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#e6e6e6'/><text x='%.1f' "
        "y='%.1f' text-anchor='end'>%.0f</text>",
        ch.left, c.y(px(0, v).y()), ch.left + ch.width, c.y(px(0, v).y()), ch.left - 4,
        c.y(px(0, v).y()) + 3, v);
  double dt = 0.5;
  for (double cand : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (ch.t_end / cand <= 16) {
      dt = cand;
      break;
    }
  for (double t = 0; t <= ch.t_end + 1e-9; t += dt)
    o << fmt("<text x='%.1f' y='%.1f' text-anchor='middle'>%g</text>", c.x(t * sx),
             ch.top + ch.height + 13, t);
  o << fmt("<text x='%.1f' y='%.1f' text-anchor='end' font-size='11'>t (s)</text></g>\n",
           ch.left + ch.width, ch.top + ch.height + 26);
  for (const auto& [v, label] : ch.thresholds)
    o << fmt(
        "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#888' stroke-dasharray='5,4'/>"
        "<text x='%.1f' y='%.1f' font-size='10' fill='#666'>%s</text>\n",
        ch.left, c.y(px(0, v).y()), ch.left + ch.width, c.y(px(0, v).y()), ch.left + 4,
        c.y(px(0, v).y()) - 3, label.c_str());
  for (const auto& [t, colour] : ch.events)
    o << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='%s' stroke-width='1.5'/>\n",
             c.x(t * sx), ch.top, c.x(t * sx), ch.top + ch.height, colour);
  o << "<g fill='none' stroke='#6f6f9f' stroke-opacity='0.45' stroke-width='0.9'>";
  for (const auto& curve : ch.background) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& [t, v] : curve) pts.push_back(px(t, v));
    o << "<polyline points='" << svg::points(c, pts) << "'/>";
  }
  o << "</g>\n";
  std::vector<Eigen::Vector2d> path;
  for (std::size_t i = 0; i < time.size(); ++i) path.push_back(px(time[i], value[i]));
  svg::stepColouredPath(o, c, path, step, states, 2.2);
}

/// Axis-aligned bounds of 3-D points.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  void add(const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
};

/// Everything a Baxter picture draws, computed once from the trial: the trace's spoon tips and
/// events, the arm at the drawn instants, the workspace's bounds and the layout of the panels.
struct Picture {
  const TrialSetup& setup;
  const TrialOutcome& outcome;
  const core::DemoSet& demos;
  const bx::BaxterScenario& sc;
  const bx::Scene& scene;
  const bx::Arm& arm;
  const bx::Params& p;
  const core::ExecutedTrace& tr;
  std::size_t n;                               ///< trace samples
  int S;                                       ///< task states
  std::vector<Eigen::Isometry3d> tips{};       ///< the spoon tip at every trace sample
  std::optional<std::size_t> moved{}, dump{};  ///< samples of the bowl's move and of the dump
  std::vector<Instant> instants{};             ///< where the arm is drawn
  std::vector<bx::ArmFrames> poses{};          ///< the arm at the instants
  bx::SceneObject bowl_before{}, bowl_after{};
  Bounds box{};                                  ///< the workspace drawn, with a margin
  double scale = 620.0, pad = 40.0, gap = 56.0;  ///< px per m; outer and inner spacing, px
  std::array<View, 3> views{};                   ///< top, side, front
  double width = 0.0, height = 0.0;              ///< the picture, px
  double chart_h = 120.0, chart_top = 0.0;       ///< the time charts below the panels, px
};

constexpr std::array<const char*, 3> kViewIds = {"top", "side", "front"};

/// The trace in the task space, and its events (as the checker finds them).
void traceEvents(Picture& pic) {
  const bx::Arm& arm = pic.arm;
  const bx::Params& p = pic.p;
  const core::ExecutedTrace& tr = pic.tr;
  const std::size_t n = pic.n;
  std::vector<Eigen::Isometry3d>& tips = pic.tips;
  tips.resize(n);
  for (std::size_t i = 0; i < n; ++i) tips[i] = arm.tip(bx::Scene::toJoints(tr.q[i]));
  std::optional<std::size_t>&moved = pic.moved, &dump = pic.dump, scooped;
  for (std::size_t i = 1; i < n && !moved; ++i)
    if (!tr.landmarks[i].isApprox(tr.landmarks[0])) moved = i;
  for (std::size_t i = 0; i < n && !scooped; ++i)
    if (bx::tipInsideBucket(p, tips[i].translation())) scooped = i;
  for (std::size_t i = scooped.value_or(0); i < n && !dump; ++i)
    if (bx::spoonTilt(tips[i]) >= p.dump_tilt_deg * kDeg &&
        !bx::tipInsideBucket(p, tips[i].translation()))
      dump = i;
  if (n > 0) pic.instants.push_back({0, "start"});
  if (moved) pic.instants.push_back({*moved, "bowl moves"});
  if (dump) pic.instants.push_back({*dump, "dump"});
  if (n > 1) pic.instants.push_back({n - 1, "end"});
  for (const Instant& in : pic.instants)
    pic.poses.push_back(arm.forward(bx::Scene::toJoints(tr.q[in.sample])));
}

/// Extent: the workspace — every drawn pose of the arm, the spoon-tip paths, the bucket, the
/// bowls, the roll, the lamp shade and the table's top; the robot's body and the table's far end
/// are cut off at the panels' edges.
void workspace(Picture& pic) {
  const bx::Scene& scene = pic.scene;
  pic.bowl_before = scene.bowlObject(pic.sc.bowlBefore());
  pic.bowl_after = scene.bowlObject(pic.sc.bowlAfter());
  Bounds& box = pic.box;
  double table_bottom = 0.0;
  for (const bx::SceneObject& o : scene.objects()) {
    if (o.kind == bx::ObjectKind::kTable)
      table_bottom = o.pose.translation().z() - 0.5 * o.size.z();
    if (o.kind == bx::ObjectKind::kTable || o.kind == bx::ObjectKind::kBody) continue;
    for (const Eigen::Vector3d& q : silhouettePoints(o)) box.add(q);
  }
  for (const bx::SceneObject* o : {&pic.bowl_before, &pic.bowl_after})
    for (const Eigen::Vector3d& q : silhouettePoints(*o)) box.add(q);
  for (const Eigen::Isometry3d& t : pic.tips) box.add(t.translation());
  for (const core::Demonstration& d : pic.demos.demos)
    for (int t = 0; t < d.frames(); ++t) box.add(d.points.col(t));
  for (const bx::ArmFrames& f : pic.poses)
    for (const bx::Capsule& cap : pic.arm.capsules(f)) box.add(cap.a), box.add(cap.b);
  box.add(Eigen::Vector3d(box.lo.x(), box.lo.y(), table_bottom));
  const double margin_m = 0.04;
  box.lo.array() -= margin_m;
  box.hi.array() += margin_m;
}

/// Layout: top view above the side view (sharing x), front view right of the side view (sharing
/// z), the legend right of the top view; two time charts across the bottom.
void layoutPanels(Picture& pic) {
  const Bounds& box = pic.box;
  const Eigen::Vector3d ext = box.hi - box.lo;
  const double scale = pic.scale, pad = pic.pad, gap = pic.gap;
  const auto makeView = [&](const char* title, int u, int v, double left, double top) {
    View w{title, u, v, {}, ext[u] * scale, ext[v] * scale};
    w.c = Canvas{.scale = scale, .left = left, .top = top, .u0 = box.lo[u], .v1 = box.hi[v]};
    return w;
  };
  const View top_view = makeView("top view (x forward, y to the robot's left)", 0, 1, pad, pad);
  const double legend_h = 330.0;
  const View side_view = makeView("side view, from the robot's right (x-z)", 0, 2, pad,
                                  pad + std::max(top_view.height, legend_h) + gap);
  const View front_view = makeView("front view, facing the robot (y-z)", 1, 2,
                                   pad + side_view.width + gap, side_view.c.top);
  pic.views = {top_view, side_view, front_view};
  pic.width = front_view.c.left + front_view.width + pad;
  pic.chart_top = side_view.c.top + side_view.height + gap;
  pic.height = pic.chart_top + 2 * (pic.chart_h + gap) - gap + pad;
}

/// The chain of link frames of a pose: mount, joints, hand, spoon tip.
std::vector<Eigen::Vector3d> chain(const bx::ArmFrames& f) {
  std::vector<Eigen::Vector3d> c{f.mount.translation()};
  for (const Eigen::Isometry3d& j : f.joint) c.push_back(j.translation());
  c.push_back(f.hand.translation());
  c.push_back(f.tip.translation());
  return c;
}

/// A panel's title, clip, background and 10 cm grid.
void panelGrid(std::ostream& o, const Picture& pic, const View& w, int k) {
  const Bounds& box = pic.box;
  const Canvas& c = w.c;
  o << fmt("<text x='%.1f' y='%.1f' font-size='13' font-weight='bold' fill='#333'>%s</text>\n",
           c.left, c.top - 8, w.title);
  o << fmt("<g clip-path='url(#clip-%s)'>\n", kViewIds[k]);
  o << fmt("<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='#fbfbfb'/>\n", c.left, c.top,
           w.width, w.height);
  // 10 cm grid, labelled every 20 cm on the panel's bottom and left edges.
  o << "<g stroke='#e6e6e6' stroke-width='0.8'>";
  for (double g = std::ceil(box.lo[w.u] * 10) / 10; g <= box.hi[w.u]; g += 0.1)
    o << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f'/>", c.x(g), c.top, c.x(g),
             c.top + w.height);
  for (double g = std::ceil(box.lo[w.v] * 10) / 10; g <= box.hi[w.v]; g += 0.1)
    o << fmt("<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f'/>", c.left, c.y(g), c.left + w.width,
             c.y(g));
  o << "</g>\n";
}

/// The fixed scene (the lamp shade apart), the demonstrations' bowls and the trial's bowl before
/// and after, with its move.
void panelScene(std::ostream& o, const Picture& pic, const View& w, bool is_top) {
  const bx::Scene& scene = pic.scene;
  const bx::Params& p = pic.p;
  const bx::BaxterScenario* sc = &pic.sc;
  const core::DemoSet& demos = pic.demos;
  const Canvas& c = w.c;
  // Fixed scene: table and body first, then the bucket and the roll; the lamp shade last (it
  // hangs above everything in the top view).
  for (bx::ObjectKind kind : {bx::ObjectKind::kTable, bx::ObjectKind::kBody,
                              bx::ObjectKind::kBucket, bx::ObjectKind::kRoll})
    for (const bx::SceneObject& ob : scene.objects())
      if (ob.kind == kind) o << outline(w, ob, objectStyle(kind), ob.name.c_str());
  // Demonstrations' bowls (top view only) and the trial's bowl before and after.
  if (is_top) {
    for (const core::Demonstration& d : demos.demos)
      o << outline(w, scene.bowlObject(d.landmarks.col(0).head<2>()),
                   "fill='none' stroke='#6f6f9f' stroke-opacity='0.35' stroke-width='0.8' "
                   "stroke-dasharray='2,2'",
                   "demo-bowl");
  }
  o << outline(w, pic.bowl_before, kBowlBeforeStyle, "bowl-before");
  if (sc->landmarksMoved()) {
    o << outline(w, pic.bowl_after, objectStyle(bx::ObjectKind::kBowl), "bowl-after");
    if (is_top) {
      const Eigen::Vector2d a = sc->bowlBefore(), b = sc->bowlAfter();
      const Eigen::Vector2d d = (b - a).normalized() * p.bowl_radius * 0.5;
      o << fmt(
          "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#1c4f80' "
          "stroke-width='1.6' marker-end='url(#bx-arrow)'/>\n",
          c.x(a.x() + d.x()), c.y(a.y() + d.y()), c.x(b.x() - d.x()), c.y(b.y() - d.y()));
    }
  }
}

/// The final roadmap's spoon tips and the demonstrations' spoon-tip paths.
void panelRoadmapAndDemos(std::ostream& o, const Picture& pic, const View& w) {
  const bx::Arm& arm = pic.arm;
  const core::DemoSet& demos = pic.demos;
  const TrialOutcome& outcome = pic.outcome;
  const Canvas& c = w.c;
  // The final roadmap's spoon tips, faint.
  o << "<g fill='#8a8a8a' fill-opacity='0.3'>";
  for (const core::Vec& q : outcome.roadmap_vertices) {
    const Eigen::Vector2d t = w.project(arm.tip(bx::Scene::toJoints(q)).translation());
    o << fmt("<circle cx='%.1f' cy='%.1f' r='0.9'/>", c.x(t.x()), c.y(t.y()));
  }
  o << "</g>\n";
  // Demonstrations' spoon-tip paths, as recorded (each towards its own bowl).
  o << "<g fill='none' stroke='#6f6f9f' stroke-opacity='0.5' stroke-width='0.9'>\n";
  for (const core::Demonstration& d : demos.demos) {
    std::vector<Eigen::Vector2d> path;
    for (int t = 0; t < d.frames(); ++t) path.push_back(w.project(d.points.col(t)));
    o << "<polyline class='demo' points='" << svg::points(c, path) << "'/>\n";
  }
  o << "</g>\n";
}

/// The arm at the instants, and their labels.
void panelArm(std::ostream& o, const Picture& pic, const View& w) {
  const bx::Arm& arm = pic.arm;
  const double scale = pic.scale;
  const std::vector<bx::ArmFrames>& poses = pic.poses;
  const std::vector<Instant>& instants = pic.instants;
  const Canvas& c = w.c;
  // The arm at the instants: its collision capsules as one faint silhouette per instant (group
  // opacity, so overlapping capsules do not darken), the chain of link frames thin and grey.
  for (std::size_t i = 0; i < poses.size(); ++i) {
    o << "<g opacity='0.07'>";
    for (const bx::Capsule& cap : arm.capsules(poses[i])) {
      const Eigen::Vector2d a = w.project(cap.a), b = w.project(cap.b);
      o << fmt(
          "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#6d7885' "
          "stroke-width='%.1f' stroke-linecap='round'/>",
          c.x(a.x()), c.y(a.y()), c.x(b.x()), c.y(b.y()), 2 * cap.radius * scale);
    }
    o << "</g>\n";
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string grey = armGrey(i, poses.size());
    std::vector<Eigen::Vector2d> links;
    for (const Eigen::Vector3d& q : chain(poses[i])) links.push_back(w.project(q));
    o << fmt(
        "<polyline class='arm' fill='none' stroke='%s' stroke-width='1.3' "
        "stroke-linejoin='round' points='%s'/>",
        grey.c_str(), svg::points(c, links).c_str());
    for (const Eigen::Vector2d& q : links)
      o << fmt("<circle cx='%.1f' cy='%.1f' r='1.8' fill='%s'/>", c.x(q.x()), c.y(q.y()),
               grey.c_str());
    o << "\n";
  }
  // Instant labels at the wrist, with a white halo, moved down while they would overlap one
  // already placed.
  std::vector<Eigen::Vector2d> placed;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector2d l = w.project(poses[i].joint[bx::kJoints - 1].translation());
    Eigen::Vector2d at(c.x(l.x()) + 6, c.y(l.y()) - 6);
    const double text_w = 6.0 * static_cast<double>(instants[i].label.size());
    for (bool clash = true; clash;) {
      clash = false;
      for (const Eigen::Vector2d& q : placed)
        if (std::abs(q.y() - at.y()) < 12 && at.x() < q.x() + 70 && q.x() < at.x() + text_w)
          clash = true;
      if (clash) at.y() += 12;
    }
    placed.push_back(at);
    o << fmt(
        "<text x='%.1f' y='%.1f' font-size='11' fill='%s' stroke='white' "
        "stroke-width='3' paint-order='stroke'>%s</text>\n",
        at.x(), at.y(), armGrey(i, poses.size()).c_str(), instants[i].label.c_str());
  }
}

/// The executed spoon-tip path, with the bowl's move, the dump, the start and the end marked.
void panelPath(std::ostream& o, const Picture& pic, const View& w, int k) {
  const core::ExecutedTrace& tr = pic.tr;
  const std::optional<std::size_t>&moved = pic.moved, &dump = pic.dump;
  const int S = pic.S;
  const Canvas& c = w.c;
  // The executed spoon-tip path: one dark polyline with every trace sample, under the path
  // coloured by task step.
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::Isometry3d& t : pic.tips) path.push_back(w.project(t.translation()));
  o << fmt("<polyline class='spoon-path' id='spoon-path-%s' fill='none' stroke='#222' "
           "stroke-width='4.6' stroke-linejoin='round' stroke-linecap='round' points='",
           kViewIds[k])
    << svg::points(c, path) << "'/>\n";
  svg::stepColouredPath(o, c, path, tr.step, S, 2.8);
  if (moved) o << diamond(c.x(path[*moved].x()), c.y(path[*moved].y()), 7, kMoveColour) << "\n";
  if (dump) o << star(c.x(path[*dump].x()), c.y(path[*dump].y()), 9, kDumpColour) << "\n";
  if (!path.empty()) {
    o << startDot(c.x(path.front().x()), c.y(path.front().y()));
    o << endSquare(c.x(path.back().x()), c.y(path.back().y())) << "\n";
  }
}

/// The lamp shade over everything, the panel's border and its axis labels every 20 cm.
void panelFrame(std::ostream& o, const Picture& pic, const View& w) {
  const bx::Scene& scene = pic.scene;
  const Bounds& box = pic.box;
  const Canvas& c = w.c;
  for (const bx::SceneObject& ob : scene.objects())
    if (ob.kind == bx::ObjectKind::kLamp)
      o << outline(w, ob, objectStyle(ob.kind), ob.name.c_str());
  o << "</g>\n";
  o << fmt(
      "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='none' stroke='#333' "
      "stroke-width='1'/>\n",
      c.left, c.top, w.width, w.height);
  // Axis labels every 20 cm.
  const char* axis = "xyz";
  o << "<g font-size='10' fill='#666'>";
  for (double g = std::ceil(box.lo[w.u] * 5) / 5; g <= box.hi[w.u]; g += 0.2)
    o << fmt("<text x='%.1f' y='%.1f' text-anchor='middle'>%.1f</text>", c.x(g),
             c.top + w.height + 13, std::abs(g) < 1e-9 ? 0.0 : g);
  for (double g = std::ceil(box.lo[w.v] * 5) / 5; g <= box.hi[w.v]; g += 0.2)
    o << fmt("<text x='%.1f' y='%.1f' text-anchor='end'>%.1f</text>", c.left - 4, c.y(g) + 3,
             std::abs(g) < 1e-9 ? 0.0 : g);
  o << fmt("<text x='%.1f' y='%.1f' text-anchor='end' font-size='11'>%c (m)</text>",
           c.left + w.width, c.top + w.height + 26, axis[w.u]);
  o << fmt("<text x='%.1f' y='%.1f' text-anchor='start' font-size='11'>%c (m)</text></g>\n",
           c.left + 4, c.top + 12, axis[w.v]);
}

/// Panel k (kViewIds): grid, scene, bowls, roadmap, demonstrations, the arm, the executed path.
void panel(std::ostream& o, const Picture& pic, int k) {
  const View& w = pic.views[static_cast<std::size_t>(k)];
  panelGrid(o, pic, w, k);
  panelScene(o, pic, w, k == 0);
  panelRoadmapAndDemos(o, pic, w);
  panelArm(o, pic, w);
  panelPath(o, pic, w, k);
  panelFrame(o, pic, w);
}

/// The legend, right of the top view.
void legend(std::ostream& o, const Picture& pic) {
  const bx::Scene& scene = pic.scene;
  const core::ExecutedTrace& tr = pic.tr;
  const TrialSetup& setup = pic.setup;
  const core::DemoSet& demos = pic.demos;
  const TrialOutcome& outcome = pic.outcome;
  const std::optional<std::size_t>&moved = pic.moved, &dump = pic.dump;
  const std::size_t n = pic.n;
  const int S = pic.S;
  const double pad = pic.pad;
  const View& front_view = pic.views[2];
  const core::TrialResult& r = outcome.result;
  const double lx = front_view.c.left, ly = pad;
  svg::titleLine(o, lx, ly + 4, "baxter", setup.seed, setup.variant.name,
                 r.verdict.success ? "success" : "failure");
  double y = ly + 24;
  if (!r.verdict.success) {
    // The reason can be long ("collision: link wrist with roll at sample 812"): its own line.
    o << fmt("<text x='%.0f' y='%.0f' font-size='12' fill='#b0201a'>%s</text>\n", lx, y,
             r.verdict.reason.c_str());
    y += 18;
  }
  const variants::VariantSpec& v = setup.variant;
  svg::note(o, lx, y,
            fmt("search %s, view %s, sampling %s, %s, collision %s", v.search.c_str(),
                v.view.c_str(), v.sampling.c_str(), v.loop.c_str(), v.collision.c_str()));
  svg::note(o, lx, y + 16,
            fmt("%zu cycles, %d pauses; roadmap %zu vertices; %zu trace samples", r.cycles.size(),
                r.pauses, outcome.roadmap_vertices.size(), n));
  std::string events;
  if (moved) events += fmt("bowl moved at t = %.1f s", tr.time[*moved]);
  if (dump) events += fmt("%sdump at t = %.1f s", events.empty() ? "" : "; ", tr.time[*dump]);
  if (n > 0) events += fmt("%send at t = %.1f s", events.empty() ? "" : "; ", tr.time.back());
  svg::note(o, lx, y + 32, events);
  y += 52;
  svg::note(o, lx, y, fmt("spoon-tip path coloured by task step 0 → %d", S - 1));
  svg::rampBar(o, lx, y + 8);
  y += 38;
  const double row = 21, dx = 40;
  const auto line = [&](double yy, const char* attrs) {
    return fmt("<line x1='%.0f' y1='%.0f' x2='%.0f' y2='%.0f' %s/>", lx, yy, lx + 28, yy, attrs);
  };
  const auto swatch = [&](double x, double yy, bx::ObjectKind kind) {
    return fmt("<rect x='%.0f' y='%.0f' width='12' height='12' %s/>", x, yy - 6,
               objectStyle(kind).c_str());
  };
  const std::vector<std::pair<std::string, std::string>> entries = {
      {line(y, "stroke='#6f6f9f' stroke-opacity='0.7' stroke-width='1.2'"),
       fmt("demonstrations (%zu) as recorded, each to its own bowl (dotted)", demos.demos.size())},
      {line(y + row, "stroke='#555' stroke-width='1.3'"),
       "arm: link frames (FK) and capsules at the labelled instants"},
      {fmt("<circle cx='%.0f' cy='%.0f' r='7' %s/><circle cx='%.0f' cy='%.0f' r='7' %s/>", lx + 6,
           y + 2 * row, kBowlBeforeStyle, lx + 24, y + 2 * row,
           objectStyle(bx::ObjectKind::kBowl).c_str()),
       "bowl before / after its move"},
      {diamond(lx + 6, y + 3 * row, 6, kMoveColour) + star(lx + 24, y + 3 * row, 8, kDumpColour),
       "spoon tip when the bowl moved / at the dump"},
      {startDot(lx + 6, y + 4 * row) + endSquare(lx + 24, y + 4 * row),
       "start / end of the executed path"},
      {swatch(lx, y + 5 * row, bx::ObjectKind::kRoll) +
           swatch(lx + 18, y + 5 * row, bx::ObjectKind::kLamp),
       scene.layout().roll ? "paper-towel roll / lamp shade (hangs above the table)"
                           : "(no roll in this case) / lamp shade (hangs above the table)"},
      {swatch(lx, y + 6 * row, bx::ObjectKind::kBucket) +
           swatch(lx + 18, y + 6 * row, bx::ObjectKind::kTable),
       "bucket (open: wall panels) / table"},
      {swatch(lx, y + 7 * row, bx::ObjectKind::kBody) +
           fmt("<circle cx='%.0f' cy='%.0f' r='2' fill='#8a8a8a'/>", lx + 24, y + 7 * row),
       "torso, pedestal, head / final roadmap's spoon tips"}};
  for (std::size_t i = 0; i < entries.size(); ++i)
    svg::legendSymbol(o, lx, y + row * static_cast<double>(i), entries[i].first, entries[i].second,
                      dx);
}

/// Time charts: the spoon's tilt, and the tip's horizontal distance to the bowl's current centre
/// — what the checker judges (level until the dump, the dump over the bowl).
void timeCharts(std::ostream& o, const Picture& pic) {
  const bx::Arm& arm = pic.arm;
  const bx::Params& p = pic.p;
  const core::ExecutedTrace& tr = pic.tr;
  const std::vector<Eigen::Isometry3d>& tips = pic.tips;
  const core::DemoSet& demos = pic.demos;
  const std::optional<std::size_t>&moved = pic.moved, &dump = pic.dump;
  const std::size_t n = pic.n;
  const int S = pic.S;
  const double pad = pic.pad, gap = pic.gap, chart_h = pic.chart_h, chart_top = pic.chart_top;
  const double width = pic.width;
  std::vector<double> tilt(n), dist(n);
  for (std::size_t i = 0; i < n; ++i) {
    tilt[i] = bx::spoonTilt(tips[i]) / kDeg;
    dist[i] =
        100.0 * bx::horizontalDistance(tips[i].translation(), tr.landmarks[i].col(0).head<2>());
  }
  std::vector<Band> inside;  // where the tip is inside the bucket
  for (std::size_t i = 0; i < n; ++i) {
    if (!bx::tipInsideBucket(p, tips[i].translation())) continue;
    if (inside.empty() || inside.back().to + 1 < i)
      inside.push_back({i, i});
    else
      inside.back().to = i;
  }
  // The demonstrations on the same axes, each against its own bowl, in their own time.
  std::vector<std::vector<std::pair<double, double>>> demo_tilt, demo_dist;
  double t_end = n > 0 ? tr.time.back() : 0.0, tilt_hi = 90.0, dist_hi = 10.0;
  for (const core::Demonstration& d : demos.demos) {
    std::vector<std::pair<double, double>> dt, dd;
    for (int t = 0; t < d.frames(); ++t) {
      const Eigen::Isometry3d tip = arm.tip(bx::Scene::toJoints(d.configurations.col(t)));
      dt.emplace_back(t * demos.dt, bx::spoonTilt(tip) / kDeg);
      dd.emplace_back(t * demos.dt, 100.0 * bx::horizontalDistance(tip.translation(),
                                                                   d.landmarks.col(0).head<2>()));
      tilt_hi = std::max(tilt_hi, dt.back().second);
      dist_hi = std::max(dist_hi, dd.back().second);
    }
    t_end = std::max(t_end, (d.frames() - 1) * demos.dt);
    demo_tilt.push_back(std::move(dt));
    demo_dist.push_back(std::move(dd));
  }
  for (std::size_t i = 0; i < n; ++i)
    tilt_hi = std::max(tilt_hi, tilt[i]), dist_hi = std::max(dist_hi, dist[i]);
  t_end = std::max(t_end, 1e-3);
  const double chart_w = width - 2 * pad;
  ChartSpec tilt_chart{"spoon tilt (deg)",
                       pad,
                       chart_top,
                       chart_w,
                       chart_h,
                       t_end,
                       0.0,
                       30.0 * std::ceil(tilt_hi / 30.0),
                       30.0};
  tilt_chart.thresholds = {{p.level_tilt_deg, "level"}, {p.dump_tilt_deg, "dump"}};
  tilt_chart.background = std::move(demo_tilt);
  ChartSpec dist_chart{"spoon tip: horizontal distance to the bowl's current centre (cm)",
                       pad,
                       chart_top + chart_h + gap,
                       chart_w,
                       chart_h,
                       t_end,
                       0.0,
                       10.0 * std::ceil(dist_hi / 10.0),
                       10.0};
  dist_chart.thresholds = {{100.0 * p.bowl_radius, "bowl radius"}};
  dist_chart.background = std::move(demo_dist);
  for (ChartSpec* ch : {&tilt_chart, &dist_chart}) {
    for (const Band& b : inside) ch->bands.push_back({tr.time[b.from], tr.time[b.to]});
    if (moved) ch->events.push_back({tr.time[*moved], kMoveColour});
    if (dump) ch->events.push_back({tr.time[*dump], kDumpColour});
  }
  timeChart(o, tilt_chart, tr.time, tilt, tr.step, S);
  timeChart(o, dist_chart, tr.time, dist, tr.step, S);
  o << fmt(
      "<text x='%.1f' y='%.1f' font-size='11' fill='#666' text-anchor='end'>shaded: tip "
      "inside the bucket; lines: bowl moved (orange), dump (pink); thin: the demonstrations"
      "</text>\n",
      pad + chart_w, chart_top - 8);
}

}  // namespace

std::string renderBaxter(const TrialSetup& setup, const TrialOutcome& outcome,
                         const core::DemoSet& demos) {
  const auto* sc = dynamic_cast<const bx::BaxterScenario*>(outcome.scenario.get());
  if (!sc) throw core::InputError("render: the trial is not a Baxter scenario");
  const core::ExecutedTrace& tr = outcome.result.trace;
  Picture pic{setup,        outcome,
              demos,        *sc,
              sc->scene(),  sc->scene().arm(),
              sc->params(), tr,
              tr.q.size(),  setup.model->states()};
  traceEvents(pic);
  workspace(pic);
  layoutPanels(pic);
  std::ostringstream o;
  o << svg::open(pic.width, pic.height);
  o << "<defs><marker id='bx-arrow' viewBox='0 0 10 10' refX='9' refY='5' markerWidth='7' "
       "markerHeight='7' orient='auto'><path d='M0,0 L10,5 L0,10 z' fill='#1c4f80'/></marker>\n";
  for (int k = 0; k < 3; ++k) {
    const View& w = pic.views[static_cast<std::size_t>(k)];
    o << fmt(
        "<clipPath id='clip-%s'><rect x='%.1f' y='%.1f' width='%.1f' height='%.1f'/>"
        "</clipPath>\n",
        kViewIds[k], w.c.left, w.c.top, w.width, w.height);
  }
  o << "</defs>\n";
  for (int k = 0; k < 3; ++k) panel(o, pic, k);
  legend(o, pic);
  timeCharts(o, pic);
  o << svg::close();
  return o.str();
}

}  // namespace strm::experiments
