#pragma once
// Independent random streams per purpose, so that the demonstrations and a test case made from the
// same seed draw their beacons and goals independently (paper §V-A).
#include <cstdint>
#include <random>

#include "core/types.hpp"

namespace strm::environments::nav2d::detail {

inline constexpr std::uint32_t kDemonstrationStream = 0x6e617664;  // "navd"
inline constexpr std::uint32_t kScenarioStream = 0x6e617673;       // "navs"
inline constexpr std::uint32_t kMovingStream = 0x6e61766d;         // "navm"

/// A generator seeded from (seed, stream) through std::seed_seq.
inline core::Rng seededRng(long seed, std::uint32_t stream) {
  const auto s = static_cast<std::uint64_t>(seed);
  std::seed_seq seq{static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s >> 32), stream};
  return core::Rng(seq);
}

}  // namespace strm::environments::nav2d::detail
