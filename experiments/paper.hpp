#pragma once
// The paper's reported figures (Bowen & Alterovitz 2014, §V and Fig. 9), for side-by-side tables.
#include <optional>
#include <string>

namespace strm::experiments {

struct PaperRow {
  std::string label;                ///< the paper's row name
  double success_rate;              ///< fraction of trials
  std::optional<double> pauses;     ///< mean pauses ("–" in the paper: none)
  std::optional<double> update_ms;  ///< mean update period, ms
  int trials;                       ///< trials behind the figure
};

/// The paper's row for a variant in a scenario family, if it reports one: Fig. 9 for "baxter",
/// the 2D experiment's 15/15 for "nav2d" (full method only).
std::optional<PaperRow> paperRow(const std::string& family, const std::string& variant);

}  // namespace strm::experiments
