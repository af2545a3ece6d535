#!/usr/bin/env bash
# The test suite from a fresh Debian 12 machine: install, build, and run every test through ctest
# on the release build (GCC; the Slurm test, label slurm, included: a single-node cluster started
# as root), a bounded run of each libFuzzer target (two at a time; fails on any crash), then under
# AddressSanitizer+UBSan (a second full build; the asan preset excludes slurm) and the threaded
# tests (label threads) under ThreadSanitizer (only their targets are built). The fuzz and
# sanitizer builds use clang-14, which compiles sanitized code in far less time than GCC; every
# pass compiles in unity batches; the release and asan passes compile the test files at -O1.
# Under ASan the tests that run the strm binary as a child many times (labels slurm, faults,
# catalogue; the faults file is not even compiled there: STRM_SKIP_TEST_LABELS) and the Python
# analysis test are left out. STRM_SKIP_FUZZ=1, STRM_SKIP_ASAN=1 and STRM_SKIP_TSAN=1 skip those
# passes; STRM_FUZZ_SECONDS sets each fuzz target's time (default 20).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$SECONDS
# Each pass's wall time goes to stderr as it ends, so CI's log shows where the time went.
phase_start=$SECONDS
phase() { echo "test.sh: $1 took $((SECONDS - phase_start)) s" >&2; phase_start=$SECONDS; }
# Unity batches here too (the sanitizer presets' 16 files a batch; strm_bench opts out): a fresh
# build compiles in less time than file by file. The test files at -O1 (the libraries and strm
# keep -O3; tests/CMakeLists.txt) compile in much less time and run the suite about as fast.
# docs/history.md has the timings.
cmake --preset release -DSTRM_TEST_PCH=ON -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 \
  -DSTRM_TEST_COMPILE_OPTIONS=-O1 >/dev/null  # tests/CMakeLists.txt
cmake --build --preset release
phase "release build"
ctest --preset release
phase "release tests"
if [ "${STRM_SKIP_FUZZ:-0}" != 1 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
  # Each fuzzer runs on one core, so two run at a time; a crash, leak or sanitizer report makes a
  # fuzzer exit non-zero, and its wait makes set -e stop here.
  fuzz() {
    local corpus log
    corpus=$(mktemp -d)
    log=build/fuzz/run-$1.log
    cp tests/fuzz/"$1"/* "$corpus"/
    local rc=0
    build/fuzz/fuzz_"$1" -max_total_time="${STRM_FUZZ_SECONDS:-20}" -max_len=4096 \
      -artifact_prefix="build/fuzz/crash-$1-" "$corpus" >"$log" 2>&1 || rc=$?
    echo "fuzz_$1:" && tail -n 3 "$log"
    rm -rf "$corpus"
    return "$rc"
  }
  for pair in "spec demos" "task_model args"; do
    pids=()
    for target in $pair; do
      fuzz "$target" &
      pids+=($!)
    done
    for pid in "${pids[@]}"; do wait "$pid"; done
  done
  phase "fuzz build and runs"
fi
if [ "${STRM_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  phase "asan build"
  ctest --preset asan
  phase "asan tests"
fi
if [ "${STRM_SKIP_TSAN:-0}" != 1 ]; then
  cmake --preset tsan >/dev/null
  # The test files marked "// ctest-labels: ... threads" are what the tsan preset runs.
  targets=()
  for src in $(grep -rl '^// ctest-labels: .*threads' tests --include='test_*.cpp'); do
    targets+=(--target "$(basename "$(dirname "$src")")_$(basename "$src" .cpp)")
  done
  cmake --build --preset tsan "${targets[@]}"
  phase "tsan build"
  ctest --preset tsan
  phase "tsan tests"
fi
echo "test.sh: finished in $((SECONDS - start)) s" >&2
