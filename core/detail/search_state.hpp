#pragma once
// Per-direction search state reused across searches: the frontier queues and the labels every
// search policy settles (core/search.hpp, core/detail/search_step.hpp).
#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include "core/detail/huge_pages.hpp"
#include "core/detail/worker.hpp"
#include "core/product_view.hpp"
#include "core/roadmap_costs.hpp"

namespace strm::core::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct HeapEntry {
  double key;
  ProductVertex id;
  int step;
};

/// Storage aligned to 64-byte cache lines (for QuaternaryHeap's child groups).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{64}));
  }
  void deallocate(T* p, std::size_t) { ::operator delete (p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
};

/// A 4-ary min-heap on key with lazy deletion (stale entries are skipped by the caller). Entry i
/// is stored at a_[kPad + i]: with 16-byte entries and 64-byte aligned storage the four children
/// 4i+1..4i+4 of every entry then share one cache line, so a pop reads one line per level.
class QuaternaryHeap {
  static constexpr std::size_t kPad = 3;
  static_assert(sizeof(HeapEntry) == 16);

 public:
  QuaternaryHeap() : a_(kPad) {}
  bool empty() const { return a_.size() == kPad; }
  std::size_t size() const { return a_.size() - kPad; }
  const HeapEntry& top() const { return a_[kPad]; }
  /// Entry i of the heap array (0 = top; 1..4 its children, the next top among them).
  const HeapEntry& at(std::size_t i) const { return a_[kPad + i]; }
  void clear() { a_.resize(kPad); }
  /// Prefetch hints (as RadixHeap::hints): the top, then its children (the next top among them).
  template <class F>
  void hints(F&& f) const {
    for (std::size_t c = 0; c <= 4 && c < size(); ++c) f(at(c).id);
  }
  void push(const HeapEntry& e) {
    std::size_t i = size();
    a_.push_back(e);
    HeapEntry* h = a_.data() + kPad;
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!(e.key < h[p].key)) break;
      h[i] = h[p];
      i = p;
    }
    h[i] = e;
  }
  void pop() {
    const HeapEntry last = a_.back();
    a_.pop_back();
    const std::size_t n = size();
    if (n == 0) return;
    HeapEntry* h = a_.data() + kPad;
    std::size_t i = 0;
    for (;;) {
      const std::size_t c0 = 4 * i + 1;
      if (c0 >= n) break;
      std::size_t best;
      if (c0 + 4 <= n) [[likely]] {
        best = minOfFour(h, c0);
      } else {
        best = c0;
        for (std::size_t c = c0 + 1; c < n; ++c)
          if (h[c].key < h[best].key) best = c;
      }
      if (!(h[best].key < last.key)) break;
      h[i] = h[best];
      i = best;
    }
    h[i] = last;
  }

 private:
  /// The first entry of least key among h[c0..c0+3], without branches: a search's keys are in
  /// no order the predictor learns, and a branch per child mispredicted about once a level.
  [[gnu::always_inline]] static std::size_t minOfFour(const HeapEntry* h, std::size_t c0) {
    const std::size_t a = c0 + std::size_t(h[c0 + 1].key < h[c0].key);
    const std::size_t b = c0 + 2 + std::size_t(h[c0 + 3].key < h[c0 + 2].key);
    return a + (b - a) * std::size_t(h[b].key < h[a].key);  // no branch (a ternary got one)
  }
  std::vector<HeapEntry, CacheLineAllocator<HeapEntry>> a_;
};

/// A monotone priority queue on key (a radix heap, Ahuja, Mehlhorn, Orlin and Tarjan 1990): the
/// searches from scratch pop keys in non-decreasing order and push none below the last popped, so
/// an entry can wait in the bucket of the highest bit in which its key differs from the last popped
/// key. A push appends to a bucket; when bucket 0 (keys equal to the last popped) runs empty, the
/// lowest non-empty bucket's least key becomes the last popped and its entries move to lower
/// buckets. Each entry moves at most 64 times, in practice a few: no comparisons in an order a
/// predictor could learn, which the 4-ary heap's pops made about one mispredicted branch a level.
///
/// A key below the last popped (a search with potentials, off by rounding) is kept in bucket 0 as
/// if it were equal: it comes out next, as it would from any heap, since it is below every other.
/// Entries of equal key come out last in, first out. top() may refill too, making its entry's key
/// the "last popped" while the entry stays: a push below the current top() is then kept as equal
/// to it and comes out out of order, so no push may go below top() either (the searches push only
/// after popping their top).
class RadixHeap {
  static constexpr int kBuckets = 65;  // bucket b >= 1: keys whose highest differing bit is b - 1

 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  /// The entry of least key (the heap must not be empty). May move entries between buckets.
  const HeapEntry& top() {
    if (b_[0].empty()) refill();
    return b_[0].back();
  }
  void pop() {
    if (b_[0].empty()) refill();
    b_[0].pop_back();
    --size_;
  }
  void push(const HeapEntry& e) {
    place(e, std::max(order(e.key), last_));
    ++size_;
  }
  void clear() {
    for (int b = 0; b < kBuckets; ++b) b_[b].clear();
    nonempty_ = 0;
    last_ = 0;
    size_ = 0;
  }
  /// Prefetch hints: calls f(id) for the entry most likely to be the next top, then for up to
  /// three more likely to follow it (the least entries of the lowest buckets). Reads only.
  template <class F>
  void hints(F&& f) const {
    int given = 0;
    for (auto it = b_[0].rbegin(); it != b_[0].rend() && given < 4; ++it, ++given) f(it->id);
    for (std::uint64_t m = nonempty_; m != 0 && given < 4; m &= m - 1, ++given) {
      const int b = std::countr_zero(m) + 1;
      f(b_[b][least_[b]].id);
    }
  }

  /// Order-preserving map of doubles (not NaN) to unsigned integers.
  static std::uint64_t order(double key) {
    const auto bits = std::bit_cast<std::uint64_t>(key);
    return (bits >> 63) != 0 ? ~bits : bits | (std::uint64_t{1} << 63);
  }

 private:
  int bucketOf(std::uint64_t k) const { return k == last_ ? 0 : 64 - std::countl_zero(k ^ last_); }
  void place(const HeapEntry& e, std::uint64_t k) {
    const int b = bucketOf(k);
    std::vector<HeapEntry>& bucket = b_[b];
    bucket.push_back(e);
    if (b == 0) return;
    const std::uint64_t bit = std::uint64_t{1} << (b - 1);
    if ((nonempty_ & bit) == 0 || k < least_key_[b]) {
      least_key_[b] = k;
      least_[b] = static_cast<std::uint32_t>(bucket.size() - 1);
    }
    nonempty_ |= bit;
  }
  /// Moves the lowest non-empty bucket's entries down, its least key becoming the last popped.
  void refill() {
    const int b = std::countr_zero(nonempty_) + 1;
    nonempty_ &= nonempty_ - 1;
    last_ = least_key_[b];
    std::vector<HeapEntry>& from = b_[b];
    for (const HeapEntry& e : from) place(e, std::max(order(e.key), last_));
    from.clear();
  }

  std::array<std::vector<HeapEntry>, kBuckets> b_;
  std::array<std::uint64_t, kBuckets> least_key_{};  ///< order() of bucket b's least key
  std::array<std::uint32_t, kBuckets> least_{};      ///< its index in bucket b
  std::uint64_t nonempty_ = 0;                       ///< bit b - 1: bucket b >= 1 holds entries
  std::uint64_t last_ = 0;                           ///< order() of the last popped key
  std::size_t size_ = 0;
};

/// The frontier of a search from scratch: a radix heap (RadixHeap) or, when every arc the search
/// may relax costs at least a known `width` > 0 (setWidth), Dial's buckets of that width
/// (Dial 1969) with Dinitz's rule (1978): no entry in the lowest non-empty bucket can lower another
/// entry of it (an arc adds at least `width`), so that bucket's entries may be settled in any
/// order, each with its final label. A push then files the entry in its bucket and a pop takes the
/// last entry of the lowest bucket: no comparisons between keys, where the radix heap moves each
/// entry between buckets about five times (BM_Search dijkstra, N 1000) to keep key order.
///
/// The buckets form a window of kWindow widths above the lowest; entries beyond it wait in a 4-ary
/// heap (pushed in any order: a radix heap would take those below its least for equal to it) and
/// join the window as it moves up. When the window runs empty, its bottom moves to the least
/// waiting key, so bucket numbers stay small whatever the keys. The width is shrunk by a relative
/// 1e-6 so that rounding in an entry's bucket number cannot put an arc's target in its tail's
/// bucket while keys are within 1e9 widths of the window's bottom. Buckets count from the first key
/// pushed (a search's source, whose key is the least a search with consistent potentials can push;
/// keys may be negative). Entries leave in key order only up to a bucket: `floor()` is a lower
/// bound on every key in the queue (the lowest bucket's bottom; in radix mode the least key
/// itself), which is what the searches' stopping rules compare. Width 0 (or not finite): a radix
/// heap only.
class FrontierQueue {
 public:
  static constexpr std::size_t kWindow = 4096;  ///< buckets in the window (a power of two)

  /// Bucket width for the next search (call when empty, after clear()): a lower bound on every
  /// arc cost (reduced cost, with potentials) the search will relax; 0 = key order (radix heap).
  void setWidth(double width) {
    width_ = 0.0;
    if (!(width > 0.0) || !std::isfinite(width)) return;
    const double w = width * (1.0 - 1e-6);
    inv_ = 1.0 / w;
    if (!std::isfinite(inv_)) return;
    floor_width_ = w * (1.0 - 1e-12);
    width_ = w;
    if (ring_.empty()) ring_.resize(kWindow);
  }
  /// 0 in radix mode.
  double width() const { return width_; }
  bool empty() const { return near_ == 0 && far_.empty() && order_.empty(); }
  std::size_t size() const { return near_ + far_.size() + order_.size(); }
  /// An entry whose label is final once every entry of lower key has been settled (bucket mode:
  /// one of the lowest bucket's; radix mode: one of least key). The queue must not be empty.
  const HeapEntry& top() {
    if (width_ == 0.0) return order_.top();
    if (ring_[k0_ & kMask].empty()) advance();
    return ring_[k0_ & kMask].back();
  }
  void pop() {
    if (width_ == 0.0) return order_.pop();
    if (ring_[k0_ & kMask].empty()) advance();
    std::vector<HeapEntry>& bucket = ring_[k0_ & kMask];
    bucket.pop_back();
    --near_;
    if (bucket.empty()) bits_[(k0_ & kMask) >> 6] &= ~(std::uint64_t{1} << (k0_ & 63));
  }
  void push(const HeapEntry& e) {
    if (width_ == 0.0) return order_.push(e);
    if (!has_origin_) origin_ = e.key, has_origin_ = true;
    const double x = (e.key - origin_) * inv_;
    if (x < end_)
      place(e, x);
    else
      far_.push(e);  // beyond the window
  }
  /// A lower bound on the key of every entry (the queue must not be empty; call after top()).
  double floor() {
    if (width_ == 0.0) return order_.top().key;
    const double above = static_cast<double>(k0_) * floor_width_;
    // Less a margin for the rounding of the sum and of the keys' differences to the origin.
    return origin_ + above - 1e-12 * (std::abs(origin_) + above);
  }
  void clear() {
    if (near_ > 0)
      for (std::size_t w = 0; w < kWords; ++w)
        for (std::uint64_t m = bits_[w]; m != 0; m &= m - 1)
          ring_[(w << 6) + static_cast<std::size_t>(std::countr_zero(m))].clear();
    bits_.fill(0);
    near_ = 0;
    far_.clear();
    order_.clear();
    k0_ = 0;
    end_ = static_cast<double>(kWindow);
    has_origin_ = false;
  }
  /// Prefetch hints (as RadixHeap::hints): up to four entries likely to be the next tops, from the
  /// lowest non-empty buckets. Reads only.
  template <class F>
  void hints(F&& f) const {
    if (width_ == 0.0) return order_.hints(f);
    int given = 0;
    std::size_t at = k0_ & kMask;
    for (int b = 0; b < 2 && given < 4 && near_ > 0; ++b) {
      if (b > 0 || ring_[at].empty()) at = nextNonEmpty(at);
      const std::vector<HeapEntry>& bucket = ring_[at];
      for (auto it = bucket.rbegin(); it != bucket.rend() && given < 4; ++it, ++given) f(it->id);
    }
  }

 private:
  static constexpr std::size_t kMask = kWindow - 1;
  static constexpr std::size_t kWords = kWindow / 64;
  static_assert((kWindow & kMask) == 0 && kWindow % 64 == 0);

  /// Files e (bucket number x, below the window's end) in its bucket; a number below the lowest
  /// bucket (rounding, or a key below the origin) goes to the lowest.
  void place(const HeapEntry& e, double x) {
    const std::uint64_t k = x > static_cast<double>(k0_) ? static_cast<std::uint64_t>(x) : k0_;
    const std::size_t i = k & kMask;
    ring_[i].push_back(e);
    bits_[i >> 6] |= std::uint64_t{1} << (i & 63);
    ++near_;
  }
  /// The ring position of the first non-empty bucket after position `at`, in bucket order
  /// (some bucket is non-empty).
  std::size_t nextNonEmpty(std::size_t at) const {
    const std::size_t p = (at + 1) & kMask;
    std::size_t w = p >> 6;
    std::uint64_t word = bits_[w] & (~std::uint64_t{0} << (p & 63));
    for (std::size_t i = 0; word == 0 && i < kWords; ++i) {
      w = (w + 1) & (kWords - 1);
      word = bits_[w];
    }
    return (w << 6) + static_cast<std::size_t>(std::countr_zero(word));
  }
  /// Moves the lowest bucket up to the next non-empty one (the lowest is empty, the queue not):
  /// within the window, or, when the window is empty, to the least waiting key, which becomes
  /// bucket 0's bottom (every key still to come is above it).
  void advance() {
    if (near_ == 0) {
      origin_ = far_.top().key;
      k0_ = 0;
    } else {
      const std::size_t from = k0_ & kMask;
      k0_ += (nextNonEmpty(from) - from) & kMask;
    }
    end_ = static_cast<double>(k0_ + kWindow);
    pull();
  }
  /// Moves the waiting entries that the window now covers into their buckets.
  void pull() {
    while (!far_.empty()) {
      const HeapEntry& e = far_.top();
      const double x = (e.key - origin_) * inv_;
      if (!(x < end_)) return;
      place(e, x);
      far_.pop();
    }
  }

  double width_ = 0.0, inv_ = 0.0, floor_width_ = 0.0;
  double origin_ = 0.0;  ///< bucket 0's bottom: the first key pushed, or the least when moved
  bool has_origin_ = false;
  std::vector<std::vector<HeapEntry>> ring_;   ///< kWindow buckets once a width was set
  std::array<std::uint64_t, kWords> bits_{};   ///< bit i: ring_[i] is not empty
  std::size_t near_ = 0;                       ///< entries in the ring
  std::uint64_t k0_ = 0;                       ///< number of the lowest bucket, from the origin
  double end_ = static_cast<double>(kWindow);  ///< k0_ + kWindow: the window's end
  QuaternaryHeap far_;                         ///< bucket mode: entries beyond the window
  RadixHeap order_;                            ///< radix mode (width 0): every entry
};

/// Labels of one search direction over product vertices. Arrays only grow; between searches only
/// the touched entries are reset, so a search costs O(work), not O(N S). There is no "settled"
/// flag: a heap entry is current iff key == dist + potential (labels only decrease strictly), and
/// a settled vertex always fails the relaxation test dist + potential <= key of the popped vertex.
struct alignas(64) Frontier {
  // Read at random once per relaxed arc: huge pages where available (core/detail/huge_pages.hpp).
  std::vector<double, HugePageAllocator<double>> dist;  ///< tentative distance; +inf = unlabelled
  /// Predecessor in this direction (kNoProductVertex: source).
  std::vector<ProductVertex, HugePageAllocator<ProductVertex>> parent;
  /// Every id whose dist is finite. On its own cache line: the opposite direction reads `dist`
  /// on another thread (bidijkstra-par) while this one appends here.
  alignas(64) std::vector<ProductVertex> touched;
  FrontierQueue heap;
  std::uint64_t settled_count = 0, relaxed_count = 0;
  CostCounter costs;
  /// Whether the last scan computed no cost (settleNext: how it reads costs).
  bool warm = true;

  /// Ready for a search over n product vertices; `width` as FrontierQueue::setWidth.
  void prepare(std::size_t n, double width = 0.0) {
    for (ProductVertex id : touched) dist[id] = kInf;
    touched.clear();
    heap.clear();
    heap.setWidth(width);
    if (dist.size() < n) {
      dist.resize(n, kInf);
      parent.resize(n, kNoProductVertex);
    }
    settled_count = relaxed_count = 0;
    costs = {};
  }
};

/// Label access for a direction that no other thread reads.
struct LocalAccess {
  static double own(const double& x) { return x; }
  static double other(const double& x) { return x; }
  static void store(double& x, double v) { x = v; }
};

/// Label access when the opposite direction reads our labels from another thread: stores and the
/// opposite side's loads are sequentially consistent, so of two threads that label the same vertex
/// at least one sees the other's label (store-then-load on both sides; the meeting check).
struct SharedAccess {
  static double own(const double& x) {
    return std::atomic_ref<double>(const_cast<double&>(x)).load(std::memory_order_relaxed);
  }
  static double other(const double& x) {
    return std::atomic_ref<double>(const_cast<double&>(x)).load(std::memory_order_seq_cst);
  }
  static void store(double& x, double v) {
    std::atomic_ref<double>(x).store(v, std::memory_order_seq_cst);
  }
};

}  // namespace strm::core::detail
