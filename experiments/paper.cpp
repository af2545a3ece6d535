#include "experiments/paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/json_io.hpp"

namespace strm::experiments {

namespace detail {
extern const char* const kPaperFiguresJson;  // paper_figures.cpp, generated from the JSON file
}  // namespace detail

namespace {

namespace jio = core::json_io;

std::optional<double> optionalNumber(const jio::Json& row, const char* key) {
  const jio::Json& v = row.at(key);
  if (v.is_null()) return std::nullopt;
  return v.get<double>();
}

struct PaperFigures {
  double z = 0.0;
  std::vector<PaperRow> rows;
};

const PaperFigures& figures() {
  static const PaperFigures kFigures = [] {
    const jio::Json j = jio::parse(detail::kPaperFiguresJson, "experiments/paper_figures.json");
    PaperFigures f;
    f.z = j.at("wilson_z").get<double>();
    for (const jio::Json& r : j.at("rows"))
      f.rows.push_back(PaperRow{
          r.at("scenario").get<std::string>(), r.at("variant").get<std::string>(),
          r.at("label").get<std::string>(), r.at("success_rate").get<double>(),
          optionalNumber(r, "pauses"), optionalNumber(r, "update_ms"), r.at("trials").get<int>(),
          r.at("successes").get<int>(), r.at("source").get<std::string>()});
    return f;
  }();
  return kFigures;
}

}  // namespace

const std::vector<PaperRow>& paperRows() { return figures().rows; }

double wilsonZ() { return figures().z; }

Interval wilsonInterval(int successes, int n) { return wilsonInterval(successes, n, wilsonZ()); }

Interval wilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), p = static_cast<double>(successes) / nn;
  const double z2 = z * z, denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  // At k = 0 and k = n one end is 0 or 1 exactly (rounding would leave it an ulp inside).
  return {successes <= 0 ? 0.0 : std::max(0.0, centre - half),
          successes >= n ? 1.0 : std::min(1.0, centre + half)};
}

std::string successText(int successes, int n) {
  const Interval ci = wilsonInterval(successes, n);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d/%d (%.0f%%, 95%% CI %.0f-%.0f%%)", successes, n,
                n > 0 ? 100.0 * successes / n : 0.0, 100.0 * ci.lo, 100.0 * ci.hi);
  return buf;
}

std::optional<PaperRow> paperRow(const std::string& family, const std::string& variant) {
  for (const PaperRow& r : paperRows())
    if (r.scenario == family && r.variant == variant) return r;
  return std::nullopt;
}

}  // namespace strm::experiments
