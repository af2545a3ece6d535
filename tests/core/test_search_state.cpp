#include "core/detail/search_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace strm::core::detail {
namespace {

/// Drives a RadixHeap and a std::multimap (the reference) with the same monotone sequence: each
/// push at or above the last popped key (with ties, and with keys on both sides of zero), pops in
/// between. Every pop must give the reference's least key, and hints only ids the heap holds.
void replayMonotone(std::uint32_t seed, double lo, double spread, bool ties) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.0, spread);
  std::uniform_int_distribution<int> action(0, 9);
  RadixHeap heap;
  std::multimap<double, ProductVertex> ref;
  double last = lo;
  std::set<ProductVertex> held;  // the ids in ref
  ProductVertex next_id = 0;
  std::uint64_t pops = 0;
  for (int i = 0; i < 20000; ++i) {
    if (ref.empty() || action(rng) < 6) {
      double key = last + step(rng);
      if (ties && action(rng) < 3) key = ref.empty() ? last : ref.begin()->first;
      heap.push({key, next_id, 0});
      held.insert(next_id);
      ref.emplace(key, next_id++);
    } else {
      heap.hints([&](ProductVertex id) { EXPECT_TRUE(held.count(id)) << id; });
      const HeapEntry top = heap.top();
      ASSERT_EQ(top.key, ref.begin()->first) << "pop " << pops;
      // Among equal keys any may come first: remove the one the heap gave.
      auto [first, end] = ref.equal_range(top.key);
      bool found = false;
      for (auto it = first; it != end; ++it)
        if (it->second == top.id) {
          ref.erase(it);
          found = true;
          break;
        }
      ASSERT_TRUE(found) << top.id;
      held.erase(top.id);
      heap.pop();
      last = top.key;
      ++pops;
    }
    ASSERT_EQ(heap.size(), ref.size());
  }
  while (!ref.empty()) {
    ASSERT_EQ(heap.top().key, ref.begin()->first);
    heap.pop();
    ref.erase(ref.begin());
  }
  EXPECT_TRUE(heap.empty());
  EXPECT_GT(pops, 5000u);
}

TEST(RadixHeap, PopsInKeyOrderLikeASortedReference) {
  replayMonotone(1, 0.0, 3.0, false);
  replayMonotone(2, 1e6, 1e-3, false);   // close keys: the low bits decide
  replayMonotone(3, -50.0, 0.5, false);  // a search with potentials: keys from below zero
  replayMonotone(4, 0.0, 1.0, true);     // many equal keys
}

TEST(RadixHeap, AKeyJustBelowTheLastPoppedComesOutNext) {
  RadixHeap heap;
  heap.push({10.0, 0, 0});
  heap.push({12.0, 1, 0});
  heap.push({11.0, 2, 0});
  EXPECT_EQ(heap.top().id, 0u);
  heap.pop();                                    // last popped: 10
  heap.push({std::nextafter(10.0, 0.0), 3, 0});  // rounding below it (potentials)
  EXPECT_EQ(heap.top().id, 3u);
  heap.pop();
  EXPECT_EQ(heap.top().id, 2u);
  heap.pop();
  EXPECT_EQ(heap.top().id, 1u);
  heap.pop();
  EXPECT_TRUE(heap.empty());
}

TEST(RadixHeap, ClearEmptiesAndForgetsTheLastPoppedKey) {
  RadixHeap heap;
  heap.push({100.0, 0, 0});
  heap.push({200.0, 1, 0});
  heap.pop();
  heap.clear();
  EXPECT_TRUE(heap.empty());
  heap.push({5.0, 2, 0});  // below the key popped before the clear
  heap.push({1.0, 3, 0});
  EXPECT_EQ(heap.top().id, 3u);
  heap.pop();
  EXPECT_EQ(heap.top().id, 2u);
}

TEST(RadixHeap, OrderPreservesTheOrderOfDoubles) {
  const std::vector<double> xs = {-INFINITY, -1e300, -2.5, -1e-300, 0.0,
                                  1e-300,    1.0,    2.5,  1e300,   INFINITY};
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    EXPECT_LT(RadixHeap::order(xs[i]), RadixHeap::order(xs[i + 1])) << xs[i];
}

}  // namespace
}  // namespace strm::core::detail
