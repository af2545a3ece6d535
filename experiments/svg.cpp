#include "experiments/svg.hpp"

#include <algorithm>
#include <sstream>

namespace strm::experiments::svg {

std::string ramp(double u) {
  static const double stops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  u = std::clamp(u, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(u));
  const double f = u - i;
  const auto channel = [&](int k) {
    return static_cast<int>(stops[i][k] + f * (stops[i + 1][k] - stops[i][k]));
  };
  return fmt("#%02x%02x%02x", channel(0), channel(1), channel(2));
}

std::string open(double width, double height) {
  return fmt("<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' "
             "viewBox='0 0 %.0f %.0f' font-family='Helvetica, Arial, sans-serif'>\n",
             width, height, width, height) +
         fmt("<rect x='0' y='0' width='%.0f' height='%.0f' fill='white'/>\n", width, height);
}

std::string close() { return "</svg>\n"; }

std::string points(const Canvas& c, const std::vector<Eigen::Vector2d>& path) {
  std::string out;
  out.reserve(path.size() * 12);
  for (const Eigen::Vector2d& p : path) out += fmt("%.1f,%.1f ", c.x(p.x()), c.y(p.y()));
  if (!out.empty()) out.pop_back();
  return out;
}

void stepColouredPath(std::ostream& o, const Canvas& c, const std::vector<Eigen::Vector2d>& path,
                      const std::vector<int>& step, int states, double width) {
  const double denom = std::max(1, states - 1);
  for (std::size_t i = 0; i + 1 < path.size();) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && step[j] == step[i]) ++j;
    // Samples i .. j: the run at step[i] and the first sample of the next run.
    bool moves = false;
    for (std::size_t k = i + 1; k <= j && !moves; ++k) moves = (path[k] - path[i]).norm() > 0.0;
    if (moves) {
      o << fmt(
          "<polyline fill='none' stroke='%s' stroke-width='%.1f' stroke-linecap='round' "
          "stroke-linejoin='round' points='",
          ramp(step[i] / denom).c_str(), width);
      for (std::size_t k = i; k <= j; ++k)
        o << fmt("%.1f,%.1f ", c.x(path[k].x()), c.y(path[k].y()));
      o << "'/>";
    }
    i = j;
  }
  o << "\n";
}

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string verdictText(const core::Verdict& v) {
  return v.success ? "success" : "failure (" + v.reason + ")";
}

void titleLine(std::ostream& o, double x, double y, const std::string& family, long seed,
               const std::string& variant, const std::string& verdict) {
  o << fmt(
      "<text x='%.0f' y='%.0f' font-size='15' font-weight='bold'>%s seed %ld — %s: %s</text>\n", x,
      y, escape(family).c_str(), seed, escape(variant).c_str(), escape(verdict).c_str());
}

void note(std::ostream& o, double x, double y, const std::string& text) {
  o << fmt("<text x='%.0f' y='%.0f' font-size='12' fill='#444'>%s</text>\n", x, y,
           escape(text).c_str());
}

void rampBar(std::ostream& o, double x, double y) {
  for (int k = 0; k <= 20; ++k)
    o << fmt("<rect x='%.1f' y='%.0f' width='9' height='10' fill='%s'/>", x + k * 9.0, y,
             ramp(k / 20.0).c_str());
  o << "\n";
}

void legendLine(std::ostream& o, double x, double y, const std::string& stroke_attrs,
                const std::string& label) {
  o << fmt(
      "<line x1='%.0f' y1='%.0f' x2='%.0f' y2='%.0f' %s/><text x='%.0f' y='%.0f' "
      "font-size='12'>%s</text>\n",
      x, y, x + 24, y, stroke_attrs.c_str(), x + 30, y + 4, escape(label).c_str());
}

void legendSymbol(std::ostream& o, double x, double y, const std::string& symbol,
                  const std::string& label, double label_dx) {
  o << symbol
    << fmt("<text x='%.0f' y='%.0f' font-size='12'>%s</text>\n", x + label_dx, y + 4,
           escape(label).c_str());
}

}  // namespace strm::experiments::svg
