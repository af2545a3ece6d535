#pragma once
// The validity axis: when the roadmap checks an edge's motion (core/roadmap.hpp, docs/design.md
// §14).
#include <string_view>

#include "core/roadmap.hpp"

namespace strm::variants {

struct EagerValidity {
  static constexpr std::string_view kName = "eager";
  static constexpr std::string_view kDoc = "every edge's motion is checked as the edge is added";
  static constexpr core::EdgeValidity kValidity = core::EdgeValidity::kEager;
};

struct LazyValidity {
  static constexpr std::string_view kName = "lazy";
  static constexpr std::string_view kDoc =
      "an edge's motion is checked when a search first uses it";
  static constexpr core::EdgeValidity kValidity = core::EdgeValidity::kLazy;
};

}  // namespace strm::variants
