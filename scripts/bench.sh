#!/usr/bin/env bash
# strm_bench the way Google Benchmark's users run it: results as JSON (--benchmark_out), compared
# with Google Benchmark's own tools/compare.py (Debian: libbenchmark-tools, installed by setup.sh).
#
#   scripts/bench.sh run [OUT.json] [strm_bench flags...]
#       runs build/release/strm_bench (STRM_BENCH overrides the binary) with --benchmark_out=OUT.json
#       --benchmark_out_format=json; default OUT: results/bench/bench-<UTC date>-<commit>.json. The
#       console table goes to stdout as usual. The JSON's "context" holds the machine (CPUs, MHz,
#       caches, load average), the date and strm's commit, build type, compiler and flags.
#   scripts/bench.sh compare OLD.json NEW.json [compare.py options...]
#       compare.py benchmarks OLD NEW: every benchmark of NEW against the same name in OLD
#       (relative change of Time and CPU; a U test when both have --benchmark_repetitions >= 2).
#   scripts/bench.sh variants FILE.json [compare.py options...]
#       compare.py filters FILE variant:0 variant:1: BM_ReplanCycle's `full` (variant:0) against
#       `fast` (variant:1), case by case (family, moving), within one results file.
# Extra strm_bench flags are Google Benchmark's, e.g. --benchmark_filter=REGEX,
# --benchmark_repetitions=N, --benchmark_min_time=SECONDS.
set -euo pipefail
cd "$(dirname "$0")/.."
compare_py=${STRM_COMPARE_PY:-/usr/share/benchmark/compare.py}
python=/usr/bin/python3

usage() {
  sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
need_compare() {
  [[ -f $compare_py ]] || { echo "bench.sh: $compare_py not found; apt-get install libbenchmark-tools (or run scripts/setup.sh)" >&2; exit 2; }
}
need_json() {
  local f
  for f in "$@"; do
    [[ -f $f ]] || { echo "bench.sh: no such results file: $f" >&2; exit 2; }
  done
}

(($#)) || usage
mode=$1; shift
case $mode in
  run)
    bin=${STRM_BENCH:-build/release/strm_bench}
    [[ -x $bin ]] || { echo "bench.sh: $bin not built; cmake --build --preset release --target strm_bench" >&2; exit 2; }
    out=""
    if (($#)) && [[ $1 != -* ]]; then out=$1; shift; fi
    if [[ -z $out ]]; then
      sha=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
      out=results/bench/bench-$(date -u +%Y%m%dT%H%M%SZ)-$sha.json
    fi
    mkdir -p "$(dirname "$out")"
    # Written to a temporary file first: an interrupted or failed run leaves no results file.
    tmp=$out.partial
    trap 'rm -f "$tmp"' EXIT
    "$bin" --benchmark_out="$tmp" --benchmark_out_format=json "$@"
    mv "$tmp" "$out"
    trap - EXIT
    echo "bench.sh: wrote $out" >&2
    ;;
  compare)
    (($# >= 2)) || usage
    need_compare; need_json "$1" "$2"
    old=$1 new=$2; shift 2
    exec "$python" "$compare_py" "$@" benchmarks "$old" "$new"
    ;;
  variants)
    (($# >= 1)) || usage
    need_compare; need_json "$1"
    file=$1; shift
    exec "$python" "$compare_py" "$@" filters "$file" variant:0 variant:1
    ;;
  *) usage ;;
esac
