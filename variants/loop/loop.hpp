#pragma once
// The loop axis (Fig. 9 "No Replanning"): closed-loop replanning every cycle, or open loop — one
// plan for the initial landmark positions, then executed to its end. A loop policy sets the
// executor's core::Loop (core/executor.hpp).
#include <string_view>

#include "core/executor.hpp"

namespace strm::variants {

template <class L>
concept LoopPolicy = requires(core::ExecutorSettings& s) {
  { L::kName } -> std::convertible_to<std::string_view>;
  { L::kDoc } -> std::convertible_to<std::string_view>;
  {L::apply(s)};
};

/// The paper's: sense, expand, re-evaluate, search, every cycle.
struct Replan {
  static constexpr std::string_view kName = "replan";
  static constexpr std::string_view kDoc = "sense, expand and search every cycle (the paper's)";
  static void apply(core::ExecutorSettings& s) { s.loop = core::Loop::kReplan; }
};
static_assert(LoopPolicy<Replan>);

/// "No Replanning": plan once, then execute.
struct OpenLoop {
  static constexpr std::string_view kName = "open-loop";
  static constexpr std::string_view kDoc =
      "one plan for the initial landmarks, executed to its end (Fig. 9 \"No Replanning\")";
  static void apply(core::ExecutorSettings& s) { s.loop = core::Loop::kOpenLoop; }
};
static_assert(LoopPolicy<OpenLoop>);

}  // namespace strm::variants
