#include "experiments/paper.hpp"

namespace strm::experiments {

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
