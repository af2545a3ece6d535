#include "core/detail/search_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <vector>

namespace strm::core::detail {
namespace {

/// Drives `queue` and a std::multimap (the reference) with the same sequence of 20000 actions, 6
/// in 10 of them pushes (of key `next_key(last popped key, least held key or none)`) and the
/// others pops. Before each pop every hint must name a held id, and `check(top, least held key)`
/// must hold; the pop removes the entry the queue gave among equal keys. Returns the pops made
/// (stops at the first failed check).
template <class Queue, class NextKey, class Check>
std::uint64_t replay(Queue& queue, std::mt19937& rng, double last, NextKey next_key, Check check) {
  std::uniform_int_distribution<int> action(0, 9);
  std::multimap<double, ProductVertex> ref;
  std::set<ProductVertex> held;  // the ids in ref
  ProductVertex next_id = 0;
  std::uint64_t pops = 0;
  for (int i = 0; i < 20000; ++i) {
    if (ref.empty() || action(rng) < 6) {
      const double key = next_key(last, ref.empty() ? std::optional<double>() : ref.begin()->first);
      queue.push({key, next_id, 0});
      held.insert(next_id);
      ref.emplace(key, next_id++);
    } else {
      queue.hints([&](ProductVertex id) { EXPECT_TRUE(held.count(id)) << id; });
      const HeapEntry top = queue.top();
      if (!check(top, ref.begin()->first)) {
        ADD_FAILURE() << "pop " << pops;
        return pops;
      }
      auto [it, end] = ref.equal_range(top.key);
      while (it != end && it->second != top.id) ++it;
      if (it == end) {
        ADD_FAILURE() << "the queue gave id " << top.id << ", which it does not hold";
        return pops;
      }
      ref.erase(it);
      held.erase(top.id);
      queue.pop();
      last = top.key;
      ++pops;
    }
    if (queue.size() != ref.size()) {
      ADD_FAILURE() << "size " << queue.size() << " against " << ref.size();
      return pops;
    }
  }
  return pops;
}

/// A RadixHeap driven by a monotone sequence: each push at or above the last popped key (with
/// ties, and with keys on both sides of zero). Every pop must give the reference's least key.
void replayMonotone(std::uint32_t seed, double lo, double spread, bool ties) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.0, spread);
  std::uniform_int_distribution<int> tie(0, 9);
  RadixHeap heap;
  const auto next_key = [&](double last, std::optional<double> least) {
    if (ties && tie(rng) < 3) return least.value_or(last);
    return last + step(rng);
  };
  const auto check = [](const HeapEntry& top, double least) {
    EXPECT_EQ(top.key, least);
    return top.key == least;
  };
  EXPECT_GT(replay(heap, rng, lo, next_key, check), 5000u);
  for (double key = -INFINITY; !heap.empty(); heap.pop()) {  // the rest, in order
    EXPECT_LE(key, heap.top().key);
    key = heap.top().key;
  }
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

/// Dijkstra on a random directed graph whose arcs all cost at least `width`, with its frontier in
/// a FrontierQueue of that width (buckets), against the same graph in key order (width 0): the
/// same distance to every vertex. The settle order within a bucket differs; Dinitz's rule makes
/// each settled label final all the same. The arcs mostly lead a little way along the vertex ids,
/// a few anywhere, and cost from `width` to `spread` x width, so that with a large spread the keys
/// run through many windows of buckets (FrontierQueue::kWindow) and wait beyond them.
std::vector<double> bucketDijkstra(double width, double queue_width, std::uint32_t seed,
                                   double spread, std::uint64_t* checks) {
  constexpr int n = 3000, degree = 5;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> anywhere(0, n - 1), ahead(1, 40);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<std::pair<int, double>>> arcs(n);
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < degree; ++k) {
      const int w = k == 0 ? anywhere(rng) : (v + ahead(rng)) % n;
      arcs[v].push_back({w, width * (1.0 + spread * unit(rng))});
    }
  FrontierQueue queue;
  queue.setWidth(queue_width);
  std::vector<double> dist(n, INFINITY);
  std::vector<bool> settled(n, false);
  dist[0] = 0.0;
  queue.push({0.0, 0, 0});
  double last_floor = -INFINITY;
  while (!queue.empty()) {
    const HeapEntry e = queue.top();
    const double floor = queue.floor();
    EXPECT_LE(floor, e.key);
    EXPECT_GE(floor, last_floor);  // the floor never falls
    last_floor = floor;
    queue.pop();
    if (e.key != dist[e.id]) continue;  // stale
    EXPECT_FALSE(settled[e.id]) << "settled twice: " << e.id;
    if (settled[e.id]) continue;  // as a search: never scanned again, so a wrong order shows
    settled[e.id] = true;
    for (auto [w, c] : arcs[e.id]) {
      const double nd = e.key + c;
      if (nd < dist[w]) {
        EXPECT_FALSE(settled[w]) << "a settled label fell: " << w;
        dist[w] = nd;
        queue.push({nd, static_cast<ProductVertex>(w), 0});
        ++*checks;
      }
    }
  }
  return dist;
}

TEST(FrontierQueue, BucketsOfTheLeastArcCostGiveTheDistancesOfKeyOrder) {
  for (std::uint32_t seed = 1; seed <= 4; ++seed)
    for (double spread : {2.0, 500.0, 50000.0}) {  // 50000: beyond the window, then back in it
      std::uint64_t checks = 0;
      const std::vector<double> exact = bucketDijkstra(0.1, 0.0, seed, spread, &checks);
      const std::vector<double> buckets = bucketDijkstra(0.1, 0.1, seed, spread, &checks);
      for (std::size_t v = 0; v < exact.size(); ++v)
        ASSERT_EQ(buckets[v], exact[v]) << "seed " << seed << " spread " << spread << " v " << v;
      EXPECT_GT(checks, 6000u);
    }
}

TEST(FrontierQueue, APopIsWithinOneWidthOfTheLeastKeyAndHintsNameHeldIds) {
  // A monotone sequence as a search makes it: every push at least one width above the last pop.
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> cost(0.0, 1.0);
    const double width = 0.25;
    FrontierQueue queue;
    queue.setWidth(width);
    const auto next_key = [&](double last, std::optional<double>) {
      const double c = cost(rng);  // a tenth of the pushes far beyond the window
      return last + width + (c < 0.9 ? 4.0 * c : 5000.0 * width * c);
    };
    const auto check = [&](const HeapEntry& top, double least) {
      EXPECT_LT(top.key, least + width);
      EXPECT_LE(queue.floor(), least);
      return top.key < least + width && queue.floor() <= least;
    };
    EXPECT_GT(replay(queue, rng, 0.0, next_key, check), 5000u);
    queue.clear();
    EXPECT_TRUE(queue.empty());
    queue.push({1.0, 7, 0});  // after a clear, from the bottom again: a key below the last
    EXPECT_EQ(queue.top().id, 7u);
    EXPECT_LE(queue.floor(), 1.0);
    EXPECT_GT(queue.floor(), 1.0 - width);
  }
}

// Found in review: entries beyond the window, pushed after the window moved up to the least of
// them and left a larger one behind, below that one and in decreasing order. The queue kept them
// in a radix heap, whose peek at its least entry had fixed the order below which a push is taken
// as equal: they came out last in, first out, and the floor passed a key still queued.
// The `dijkstra` search then stopped at a goal 48.5 above the cheapest (9250 for 9201.5).
TEST(FrontierQueue, EntriesBeyondTheWindowComeOutInOrderWhicheverOrderTheyCameIn) {
  FrontierQueue queue;
  queue.setWidth(1.0);
  queue.push({0.0, 0, 0});
  queue.pop();
  queue.push({5000.5, 1, 0});  // both beyond the window of 4096 buckets
  queue.push({10000.5, 2, 0});
  EXPECT_EQ(queue.top().id, 1u);  // the window moves up to 5000 and takes entry 1 in
  queue.pop();
  for (auto [key, id] : {std::pair{9250.0, 3u}, {9200.5, 4u}, {9300.5, 5u}})
    queue.push({key, id, 0});  // beyond the window again (9096), below entry 2
  for (ProductVertex want : {4u, 3u, 5u, 2u}) {
    ASSERT_FALSE(queue.empty());
    const HeapEntry top = queue.top();
    EXPECT_EQ(top.id, want) << "key " << top.key;
    EXPECT_LE(queue.floor(), top.key);
    queue.pop();
  }
  EXPECT_TRUE(queue.empty());
}

TEST(FrontierQueue, WidthZeroIsKeyOrderAndSoIsAWidthTooSmallForTheKeys) {
  FrontierQueue order;
  order.setWidth(0.0);
  EXPECT_EQ(order.width(), 0.0);
  order.setWidth(NAN);
  EXPECT_EQ(order.width(), 0.0);
  for (double k : {3.0, 1.0, 2.0}) order.push({k, static_cast<ProductVertex>(k), 0});
  for (double k : {1.0, 2.0, 3.0}) {
    EXPECT_EQ(order.top().key, k);
    EXPECT_EQ(order.floor(), k);  // key order: the floor is the least key itself
    order.pop();
  }
  // A width so small that every key but the source's is beyond the window: each comes out of the
  // waiting heap, in key order, as the window's bottom moves to it.
  FrontierQueue tiny;
  tiny.setWidth(1e-300);
  ASSERT_GT(tiny.width(), 0.0);
  ProductVertex id = 0;  // 1e300 has no vertex id of its own: casting it would be undefined
  for (double k : {4.0, 7.0, 6.0, 5.0, 1e300}) tiny.push({k, id++, 0});
  for (double k : {4.0, 5.0, 6.0, 7.0, 1e300}) {
    EXPECT_EQ(tiny.top().key, k);
    EXPECT_LE(tiny.floor(), k);
    tiny.pop();
  }
  EXPECT_TRUE(tiny.empty());
}

TEST(RadixHeap, OrderPreservesTheOrderOfDoubles) {
  const std::vector<double> xs = {-INFINITY, -1e300, -2.5, -1e-300, 0.0,
                                  1e-300,    1.0,    2.5,  1e300,   INFINITY};
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    EXPECT_LT(RadixHeap::order(xs[i]), RadixHeap::order(xs[i + 1])) << xs[i];
}

}  // namespace
}  // namespace strm::core::detail
