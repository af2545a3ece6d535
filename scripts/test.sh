#!/usr/bin/env bash
# The test suite from a fresh Debian 12 machine: install, build, and run every test through ctest
# on the release build, a bounded run of each libFuzzer target (clang-14; fails on any crash),
# then under AddressSanitizer+UBSan (a second full build) and the threaded tests under
# ThreadSanitizer. STRM_SKIP_FUZZ=1, STRM_SKIP_ASAN=1 and STRM_SKIP_TSAN=1 skip those passes;
# STRM_FUZZ_SECONDS sets each fuzz target's time (default 20).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$SECONDS
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
if [ "${STRM_SKIP_FUZZ:-0}" != 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
  for target in spec demos task_model args; do
    corpus=$(mktemp -d)
    cp tests/fuzz/"$target"/* "$corpus"/
    # A crash, leak or sanitizer report makes the fuzzer exit non-zero (and set -e stops here).
    build/fuzz/fuzz_"$target" -max_total_time="${STRM_FUZZ_SECONDS:-20}" -max_len=4096 \
      -artifact_prefix="build/fuzz/crash-$target-" "$corpus" 2>&1 | tail -n 3
    rm -rf "$corpus"
  done
fi
if [ "${STRM_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  ctest --preset asan
fi
if [ "${STRM_SKIP_TSAN:-0}" != 1 ]; then
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  ctest --preset tsan
fi
echo "test.sh: finished in $((SECONDS - start)) s" >&2
