#pragma once
// The paper's reported figures (Bowen & Alterovitz 2014, §V and Fig. 9), for side-by-side tables,
// and the Wilson intervals printed beside them. The figures and the intervals' z are those of
// experiments/paper_figures.json, which analysis/strm_results.py reads too.
#include <optional>
#include <string>
#include <vector>

namespace strm::experiments {

struct PaperRow {
  std::string scenario;             ///< the scenario family ("baxter": Fig. 9, "nav2d": §V-A)
  std::string variant;              ///< our variant the row is compared with
  std::string label;                ///< the paper's row name
  double success_rate;              ///< fraction of trials
  std::optional<double> pauses;     ///< mean pauses ("–" in the paper: none)
  std::optional<double> update_ms;  ///< mean update period, ms
  int trials;                       ///< trials behind the figure
  int successes;                    ///< successful trials among them
  std::string source;               ///< where the paper reports it ("Fig. 9", "§V-A")
};

/// Every row of experiments/paper_figures.json, in its order.
const std::vector<PaperRow>& paperRows();
/// The z of the printed 95% intervals (paper_figures.json's wilson_z).
double wilsonZ();

/// A closed interval of a fraction, [lo, hi] in [0, 1].
struct Interval {
  double lo = 0.0, hi = 0.0;
};

/// The Wilson score interval of a success fraction k / n (z = 1.96: 95%), sensible at k = 0 and
/// k = n: centre (p + z^2 / 2n) / (1 + z^2 / n), half-width
/// z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n), and exactly 0 at k = 0, 1 at k = n. n = 0
/// gives [0, 1]. analysis/strm_results.py computes the same (tests/experiments/test_paper.cpp runs
/// both).
Interval wilsonInterval(int successes, int n);
Interval wilsonInterval(int successes, int n, double z);

/// "8/10 (80%, 95% CI 49-94%)": a success count with its percentage and Wilson interval.
std::string successText(int successes, int n);

/// The paper's row for a variant in a scenario family, if it reports one: Fig. 9 for "baxter",
/// the 2D experiment's 15/15 for "nav2d" (full method only).
std::optional<PaperRow> paperRow(const std::string& family, const std::string& variant);

}  // namespace strm::experiments
