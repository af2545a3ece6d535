#include "experiments/paper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace strm::experiments {

Interval wilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), p = static_cast<double>(successes) / nn;
  const double z2 = z * z, denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string successText(int successes, int n) {
  const Interval ci = wilsonInterval(successes, n);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d/%d (%.0f%%, 95%% CI %.0f-%.0f%%)", successes, n,
                n > 0 ? 100.0 * successes / n : 0.0, 100.0 * ci.lo, 100.0 * ci.hi);
  return buf;
}

std::optional<PaperRow> paperRow(const std::string& family, const std::string& variant) {
  if (family == "baxter") {  // Fig. 9, 10 tests each
    if (variant == "full") return PaperRow{"Full Method", 0.8, 0.0, 89.0, 10};
    if (variant == "no-bidirectional")
      return PaperRow{"No Bidirectional Search", 0.5, 16.0, 174.0, 10};
    if (variant == "no-obstacle-avoidance")
      return PaperRow{"No Obstacle Avoidance", 0.1, 0.0, 85.0, 10};
    if (variant == "no-biased-sampling")
      return PaperRow{"No Biased Sampling", 0.0, std::nullopt, std::nullopt, 10};
    if (variant == "no-replanning")
      return PaperRow{"No Replanning", 0.0, std::nullopt, std::nullopt, 10};
  }
  if (family == "nav2d" && variant == "full")  // §V-A: "successfully accomplished ... all 15"
    return PaperRow{"Full Method (2D)", 1.0, std::nullopt, std::nullopt, 15};
  return std::nullopt;
}

}  // namespace strm::experiments
