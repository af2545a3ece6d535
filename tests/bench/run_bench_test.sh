#!/usr/bin/env bash
# ctest bench.json_compare: scripts/bench.sh on a cheap benchmark (no timing is checked): `run`
# writes Google Benchmark JSON whose context names strm's build, and compare.py (through `compare`)
# reads two such files back and reports the benchmark.
# usage: run_bench_test.sh SOURCE_DIR STRM_BENCH      exit 0 pass, 1 fail, 77 skipped (no compare.py)
set -u
src=${1:?usage: run_bench_test.sh SOURCE_DIR STRM_BENCH} bench=${2:?}
compare_py=${STRM_COMPARE_PY:-/usr/share/benchmark/compare.py}
if [[ ! -f $compare_py ]] || ! /usr/bin/python3 -c 'import scipy' 2>/dev/null; then
  echo "SKIP: $compare_py (libbenchmark-tools) or python3-scipy not installed"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
filter='^BM_EdgeCost/direct:0$'
for run in a b; do
  STRM_BENCH=$bench bash "$src/scripts/bench.sh" run "$tmp/$run.json" --benchmark_filter="$filter" \
    --benchmark_min_time=0.01 >"$tmp/$run.log" 2>&1 || { cat "$tmp/$run.log"; fail "bench.sh run exited $?"; }
  [[ -s $tmp/$run.json && ! -e $tmp/$run.json.partial ]] || fail "bench.sh run wrote no $run.json"
done
/usr/bin/python3 - "$tmp/a.json" <<'PY' || fail "a.json: not the expected Google Benchmark JSON"
import json, sys
d = json.load(open(sys.argv[1]))
ctx = d["context"]
for key in ("date", "num_cpus", "load_avg", "strm_git_sha", "strm_build_type", "strm_compiler"):
    assert key in ctx, key
assert [b["name"] for b in d["benchmarks"]] == ["BM_EdgeCost/direct:0"], d["benchmarks"]
assert d["benchmarks"][0]["iterations"] > 0
PY
bash "$src/scripts/bench.sh" compare "$tmp/a.json" "$tmp/b.json" --no-color >"$tmp/cmp.txt" 2>&1 \
  || { cat "$tmp/cmp.txt"; fail "bench.sh compare exited $?"; }
grep -q '^BM_EdgeCost/direct:0 ' "$tmp/cmp.txt" || { cat "$tmp/cmp.txt"; fail "compare.py did not report the benchmark"; }
bash "$src/scripts/bench.sh" compare "$tmp/a.json" "$tmp/missing.json" >/dev/null 2>&1
[[ $? == 2 ]] || fail "bench.sh compare with a missing file did not exit 2"
echo "PASS"
