#!/usr/bin/env bash
# The test suite from a fresh Debian 12 machine: install, build, and run every test through ctest
# on the release build, then again under AddressSanitizer+UBSan (a second full build).
# STRM_SKIP_ASAN=1 skips the ASan pass; STRM_TSAN=1 adds the threaded tests under ThreadSanitizer.
# The Slurm test (label slurm: a single-node cluster started as root) runs once, on the release
# build; the asan preset excludes it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$SECONDS
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
if [ "${STRM_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  ctest --preset asan
fi
if [ "${STRM_TSAN:-0}" = 1 ]; then
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  ctest --preset tsan
fi
echo "test.sh: finished in $((SECONDS - start)) s" >&2
