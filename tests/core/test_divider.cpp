#include "core/detail/divider.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace strm::core::detail {
namespace {

// Against the hardware division: every divisor a product graph has (states 1..200), divisors near
// powers of two and the largest, each with the numerators where a rounding error would show
// first (multiples of d and their neighbours, the largest 32-bit values) and random ones.
TEST(Divider, AgreesWithDivisionOnEdgeAndRandomNumerators) {
  constexpr std::uint32_t kMax = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> divisors;
  for (std::uint32_t d = 1; d <= 200; ++d) divisors.push_back(d);
  for (int k = 8; k < 32; ++k)
    for (std::int64_t delta : {-1, 0, 1}) divisors.push_back(std::uint32_t((1ll << k) + delta));
  divisors.push_back(kMax);
  divisors.push_back(kMax - 1);
  std::mt19937 rng(20141014);
  std::uniform_int_distribution<std::uint32_t> any(0, kMax);
  std::uint64_t checked = 0;
  for (std::uint32_t d : divisors) {
    const Divider div(d);
    ASSERT_EQ(div.divisor(), d);
    std::vector<std::uint32_t> numerators = {0, 1, d - 1, d, kMax, kMax - 1, kMax - d + 1};
    for (std::uint64_t q : {std::uint64_t{1}, std::uint64_t{2}, std::uint64_t{kMax} / d}) {
      const std::uint64_t n = q * d;
      for (std::int64_t delta : {-1, 0, 1})
        if (std::int64_t(n) + delta >= 0 && n + delta <= kMax)
          numerators.push_back(std::uint32_t(n + delta));
    }
    for (int i = 0; i < 2000; ++i) numerators.push_back(any(rng));
    for (std::uint32_t n : numerators) {
      ASSERT_EQ(div.quotient(n), n / d) << n << " / " << d;
      ASSERT_EQ(div.remainder(n), n % d) << n << " % " << d;
      ++checked;
    }
  }
  EXPECT_GT(checked, 400000u);
}

TEST(Divider, RejectsZero) { EXPECT_THROW(Divider(0), std::invalid_argument); }

}  // namespace
}  // namespace strm::core::detail
