#include "core/detail/zeroed_array.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

namespace strm::core::detail {
namespace {

struct Entry {
  double value = 0.0;
  std::uint32_t epoch = 0;
};

TEST(ZeroedArray, FreshElementsAreZeroAtEveryLength) {
  for (std::size_t n : {std::size_t{1}, std::size_t{1000}, std::size_t{1} << 22}) {
    const ZeroedArray<Entry> a(n);
    ASSERT_EQ(a.size(), n);
    for (std::size_t i : {std::size_t{0}, n / 2, n - 1}) {
      EXPECT_EQ(a[i].value, 0.0) << n;
      EXPECT_EQ(a[i].epoch, 0u) << n;
    }
  }
  const ZeroedArray<Entry> empty;
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(empty.data(), nullptr);
}

// 64 entries come from calloc, 1 << 13 (128 KiB) from their own mapping of 4 KiB pages, 1 << 15
// (512 KiB) from a huge-page one rounded up to a huge page and 1 << 17 (2 MiB) from one of exactly
// a huge page (huge_pages.hpp): the same semantics every way, and every length is released by the
// destructor (ASan: no leak).
class ZeroedArrayCopies : public testing::TestWithParam<std::size_t> {};
INSTANTIATE_TEST_SUITE_P(SmallAndMapped, ZeroedArrayCopies,
                         testing::Values(std::size_t{64}, std::size_t{1} << 13,
                                         std::size_t{1} << 15, std::size_t{1} << 17));

TEST_P(ZeroedArrayCopies, CopiesAreDeepMovesTransferAndClearZeroes) {
  const std::size_t n = GetParam();
  ZeroedArray<Entry> a(n);
  a[n - 1] = {1.5, 3};
  a[3] = {2.5, 7};
  ZeroedArray<Entry> b = a;
  b[3].epoch = 9;
  EXPECT_EQ(a[3].epoch, 7u);
  EXPECT_EQ(b[3].value, 2.5);
  ZeroedArray<Entry> c = std::move(a);
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(c.size(), n);
  EXPECT_EQ(c[3].epoch, 7u);
  EXPECT_EQ(c[n - 1].value, 1.5);
  b = c;
  EXPECT_EQ(b[3].epoch, 7u);
  EXPECT_EQ(b[n - 1].epoch, 3u);
  c.clear();
  EXPECT_EQ(c[3].epoch, 0u);
  EXPECT_EQ(c[3].value, 0.0);
  EXPECT_EQ(b[3].epoch, 7u);
  b.swap(c);
  EXPECT_EQ(c[3].epoch, 7u);
  EXPECT_EQ(b[3].epoch, 0u);
}

}  // namespace
}  // namespace strm::core::detail
