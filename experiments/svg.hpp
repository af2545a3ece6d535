#pragma once
// Standalone-SVG pieces shared by the trial renderers (render.cpp): formatting, the task-progress
// colour ramp, orthographic panels, step-coloured paths and legend entries.
#include <Eigen/Core>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "core/scenario.hpp"

namespace strm::experiments::svg {

/// printf into a std::string, any length.
template <class... A>
std::string fmt(const char* format, A... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  std::string out(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);
  return out;
}

/// A perceptually ordered colour ramp (dark blue -> teal -> yellow) for task progress u in [0, 1]
/// (clamped), as "#rrggbb".
std::string ramp(double u);

/// Maps world coordinates (u to the right, v up) of one orthographic panel to pixels.
struct Canvas {
  double scale = 1.0;  ///< px per world unit
  double left = 0.0;   ///< px, x of the panel's left edge (where u = u0)
  double top = 0.0;    ///< px, y of the panel's top edge (where v = v1)
  double u0 = 0.0;     ///< world u at the left edge
  double v1 = 0.0;     ///< world v at the top edge
  double x(double u) const { return left + (u - u0) * scale; }
  double y(double v) const { return top + (v1 - v) * scale; }
};

/// "<svg ...>" of width x height px with a white background (end with close()).
std::string open(double width, double height);
/// "</svg>\n".
std::string close();

/// "x,y x,y ..." of a path, one decimal.
std::string points(const Canvas& c, const std::vector<Eigen::Vector2d>& path);

/// The path coloured by task step: each run of samples at one step is a polyline (joined to the
/// next run's first sample) in ramp(step / (states - 1)), `width` px, round caps and joins.
/// `step` has one entry per path point.
void stepColouredPath(std::ostream& o, const Canvas& c, const std::vector<Eigen::Vector2d>& path,
                      const std::vector<int>& step, int states, double width);

/// "success" or "failure (reason)".
/// Text with XML's special characters (< > & ' ") as entities, for element content and
/// attributes. titleLine, note, legendLine and legendSymbol escape their text themselves.
std::string escape(const std::string& text);

std::string verdictText(const core::Verdict& v);

/// A bold title line at (x, y): "<family> seed <seed> — <variant>: <verdict>".
void titleLine(std::ostream& o, double x, double y, const std::string& family, long seed,
               const std::string& variant, const std::string& verdict);
/// A line of small grey text at (x, y).
void note(std::ostream& o, double x, double y, const std::string& text);
/// The ramp as 21 swatches, 9 x 10 px each, from (x, y) (top-left corner).
void rampBar(std::ostream& o, double x, double y);
/// A legend entry: a 24 px line sample from (x, y) drawn with `stroke_attrs` (e.g.
/// "stroke='#333' stroke-width='1.5'"), then `label`.
void legendLine(std::ostream& o, double x, double y, const std::string& stroke_attrs,
                const std::string& label);
/// A legend entry: an SVG element `symbol` the caller placed near (x, y), then `label` starting
/// `label_dx` px right of x (baseline y + 4).
void legendSymbol(std::ostream& o, double x, double y, const std::string& symbol,
                  const std::string& label, double label_dx = 30.0);

}  // namespace strm::experiments::svg
