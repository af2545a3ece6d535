#!/usr/bin/env bash
# The test suite from a fresh Debian 12 machine: install, build, and run every test through ctest
# (release build). STRM_SANITIZERS=1 also runs it under AddressSanitizer+UBSan, and the threaded
# tests under ThreadSanitizer (each a full extra build).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$SECONDS
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
if [ "${STRM_SANITIZERS:-0}" = 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  ctest --preset asan
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  ctest --preset tsan
fi
echo "test.sh: finished in $((SECONDS - start)) s" >&2
