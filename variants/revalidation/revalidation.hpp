#pragma once
// The revalidation axis: how the roadmap's edges keep up with moving obstacles (core/roadmap.hpp,
// docs/design.md §18).
#include <string_view>

#include "core/roadmap.hpp"

namespace strm::variants {

struct StaticRevalidation {
  static constexpr std::string_view kName = "static";
  static constexpr std::string_view kDoc =
      "moving obstacles ignored: every edge checked once, the world taken as still (the paper's)";
  static constexpr core::Revalidation kRevalidation = core::Revalidation::kStatic;
};

struct AllRevalidation {
  static constexpr std::string_view kName = "all";
  static constexpr std::string_view kDoc =
      "every cycle, each edge whose swept box meets a moved obstacle's is re-checked at once (a "
      "scan of every edge; ours)";
  static constexpr core::Revalidation kRevalidation = core::Revalidation::kAll;
};

struct LazyRevalidation {
  static constexpr std::string_view kName = "lazy";
  static constexpr std::string_view kDoc =
      "those edges (found by the same scan) are marked unknown and re-checked when a search "
      "next uses them (ours)";
  static constexpr core::Revalidation kRevalidation = core::Revalidation::kLazy;
};

struct CellMapRevalidation {
  static constexpr std::string_view kName = "cell-map";
  static constexpr std::string_view kDoc =
      "a workspace grid maps cells to the edges whose swept box touches them; a moved obstacle "
      "marks its cells' edges unknown (Leven & Hutchinson 2002)";
  static constexpr core::Revalidation kRevalidation = core::Revalidation::kCellMap;
};

}  // namespace strm::variants
