#pragma once
// The sanitizer presets (asan, tsan) set STRM_SANITIZED=1 in the tests' environment. A test whose
// work is a loop over many seeded cases runs fewer of them there: the same code paths, at the
// 3-15x slowdown of instrumented code, without the loop's length (which the release run covers).
#include <cstdlib>

namespace strm::testing {

/// Whether this test runs under a sanitizer preset.
inline bool sanitized() { return std::getenv("STRM_SANITIZED") != nullptr; }

/// n, or n / divisor (at least 1) under a sanitizer preset.
inline int unlessSanitized(int n, int divisor) {
  if (!sanitized()) return n;
  return n / divisor > 0 ? n / divisor : 1;
}

}  // namespace strm::testing
