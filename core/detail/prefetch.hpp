#pragma once
// A software prefetch that the optimiser keeps. GCC 12 at -O2 deletes a loop whose only effect is
// __builtin_prefetch (-ffinite-loops lets DCE treat it as side-effect free), which is exactly the
// shape of the searches' "prefetch every arc first" loops; a volatile asm cannot be deleted.
namespace strm::core::detail {

/// Starts loading the cache line at `p` into all cache levels; no effect on any result.
inline void prefetch(const void* p) {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#elif defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

}  // namespace strm::core::detail
