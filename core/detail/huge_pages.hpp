#pragma once
// Memory for the large, randomly accessed arrays of a search (labels, parents, the cost caches):
// fresh zero bytes, on Linux mapped with transparent huge pages where the kernel allows them
// (madvise mode). A search touches these arrays at random, one cache line per arc; with 4 KiB
// pages nearly every touch is also a TLB miss, which under virtualisation (nested page walks)
// costs more than the cache miss itself. Small requests and other systems use calloc.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace strm::core::detail {

/// Requests from this size up get their own huge-page-advised mapping.
inline constexpr std::size_t kHugeMappingMin = std::size_t{2} << 20;
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

inline std::size_t hugeMappingLength(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

/// `bytes` of zero bytes, pages faulted in on first write; release with freeZeroed(p, bytes).
inline void* allocateZeroed(std::size_t bytes) {
  if (bytes == 0) return nullptr;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kHugeMappingMin) {
    // Map one huge page more than needed, keep the 2 MiB-aligned part, unmap the rest: a huge
    // page needs an aligned virtual range.
    const std::size_t len = hugeMappingLength(bytes);
    void* raw = ::mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > base) ::munmap(raw, aligned - base);
    const std::uintptr_t end = base + len + kHugePage;
    if (end > aligned + len) ::munmap(reinterpret_cast<void*>(aligned + len), end - aligned - len);
    void* p = reinterpret_cast<void*>(aligned);
    ::madvise(p, len, MADV_HUGEPAGE);  // advice only: without THP the mapping still works
    return p;
  }
#endif
  void* p = std::calloc(bytes, 1);
  if (!p) throw std::bad_alloc();
  return p;
}

inline void freeZeroed(void* p, std::size_t bytes) {
  if (p == nullptr) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kHugeMappingMin) {
    ::munmap(p, hugeMappingLength(bytes));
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
