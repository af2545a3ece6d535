#pragma once
// The collision axis, `checked` (the paper's): the roadmap validates samples and edges against the
// environment as it is.
#include <memory>
#include <string_view>

#include "core/environment.hpp"

namespace strm::variants {

struct Checked {
  static constexpr std::string_view kName = "checked";
  static constexpr std::string_view kDoc = "the roadmap checks samples and edges against obstacles";
  /// The environment the roadmap validates against, if not `env` itself: none.
  static std::unique_ptr<core::Environment> wrap(const core::Environment&) { return nullptr; }
};

}  // namespace strm::variants
