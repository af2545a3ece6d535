#pragma once
// Memory for the large, randomly accessed arrays of a search (labels, parents, the cost caches):
// fresh zero bytes from their own mapping, with transparent huge pages where the kernel allows
// them (madvise mode). A search touches these arrays at random, one cache line per arc; with 4 KiB
// pages nearly every touch is also a TLB miss, which under virtualisation (nested page walks)
// costs more than the cache miss itself, and each page's first write is a fault. Small requests
// and other systems use calloc.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace strm::core::detail {

/// Requests from kMappingMin up get their own mapping (4 KiB pages), from kHugeMin up a 2 MiB-
/// aligned one, rounded up to whole huge pages, advised for huge pages: under virtualisation a
/// first write into a 4 KiB page costs microseconds and one into a 2 MiB page (zeroing it) about
/// a hundred times that, so a huge page pays from a few hundred KiB written (docs/history.md has
/// the figures). Below kMappingMin, calloc. Not calloc above it: glibc raises its mmap threshold
/// to the size of each mmapped chunk it frees (up to 32 MiB), so an array grown by doubling comes
/// from the heap after its first growth, and calloc then writes every byte of it (the cost
/// caches' regrowth while the initial roadmap is built would spend most of that build in memset
/// and its page faults).
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
inline constexpr std::size_t kSmallPage = std::size_t{4} << 10;
inline constexpr std::size_t kMappingMin = std::size_t{64} << 10;
inline constexpr std::size_t kHugeMin = std::size_t{256} << 10;

/// `n` rounded up to a multiple of `unit`.
inline constexpr std::size_t roundUp(std::size_t n, std::size_t unit) {
  return (n + unit - 1) / unit * unit;
}

inline std::size_t mappingLength(std::size_t bytes) {
  return roundUp(bytes, bytes >= kHugeMin ? kHugePage : kSmallPage);
}

/// `bytes` of zero bytes aligned to `align` (a power of two, at most a page), pages faulted in on
/// first write; release with freeZeroed(p, bytes).
inline void* allocateZeroed(std::size_t bytes, std::size_t align = alignof(std::max_align_t)) {
  if (bytes == 0) return nullptr;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kMappingMin) {
    const std::size_t len = mappingLength(bytes);
    if (bytes < kHugeMin) {
      void* p = ::mmap(nullptr, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      return p;
    }
    // Map one huge page more than needed, keep the 2 MiB-aligned part, unmap the rest: a huge
    // page needs an aligned virtual range.
    void* raw = ::mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = roundUp(base, kHugePage);
    if (aligned > base) ::munmap(raw, aligned - base);
    const std::uintptr_t end = base + len + kHugePage;
    if (end > aligned + len) ::munmap(reinterpret_cast<void*>(aligned + len), end - aligned - len);
    void* p = reinterpret_cast<void*>(aligned);
    ::madvise(p, len, MADV_HUGEPAGE);  // advice only: without THP the mapping still works
    return p;
  }
#endif
  if (align > alignof(std::max_align_t)) {  // calloc's alignment is max_align_t's
    const std::size_t rounded = roundUp(bytes, align);
    void* p = std::aligned_alloc(align, rounded);
    if (!p) throw std::bad_alloc();
    return std::memset(p, 0, rounded);
  }
  void* p = std::calloc(bytes, 1);
  if (!p) throw std::bad_alloc();
  return p;
}

inline void freeZeroed(void* p, std::size_t bytes) {
  if (p == nullptr) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kMappingMin) {
    ::munmap(p, mappingLength(bytes));
    return;
  }
#endif
  (void)bytes;
  std::free(p);
}

/// A std::allocator replacement that takes its memory from allocateZeroed (for std::vector labels).
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateZeroed(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { freeZeroed(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

}  // namespace strm::core::detail
