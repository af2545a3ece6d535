#!/usr/bin/env bash
# ctest analysis.plot_run: analysis/plot_run.py on a synthetic run folder built from the real
# schema (experiments/schema.hpp), and its refusal of a folder with a missing column.
# usage: run_analysis_test.sh SOURCE_DIR      exit 0 pass, 1 fail, 77 skipped (no pandas/matplotlib)
set -u
src=${1:?usage: run_analysis_test.sh SOURCE_DIR}
py=/usr/bin/python3
if [[ ! -x $py ]] || ! $py -c 'import pandas, matplotlib' 2>/dev/null; then
  echo "SKIP: $py with pandas and matplotlib not available"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# The module's schema version is the one in experiments/schema.hpp.
want=$(sed -n 's/.*kSchemaVersion *= *\([0-9][0-9]*\) *;.*/\1/p' "$src/experiments/schema.hpp")
have=$($py -c "import sys; sys.path.insert(0, '$src/analysis'); import strm_results; print(strm_results.SCHEMA_VERSION)")
[[ -n $want && $want == "$have" ]] || fail "schema version: schema.hpp says '$want', analysis/strm_results.py '$have'"

# 1. A good run folder: every figure (PNG and SVG) and tables.md, non-empty.
$py "$src/tests/analysis/make_fixture.py" "$src" "$tmp/run" || fail "make_fixture.py"
$py "$src/analysis/plot_run.py" "$tmp/run" >"$tmp/out.txt" 2>"$tmp/err.txt" \
  || { cat "$tmp/err.txt"; fail "plot_run.py exited $?"; }
for stem in nav2d_variants nav2d_update_periods baxter_variants baxter_update_periods \
            baxter_roadmap_size; do
  for ext in png svg; do
    f=$tmp/run/figures/$stem.$ext
    [[ -s $f ]] || fail "missing or empty: figures/$stem.$ext"
    grep -qx "$f" "$tmp/out.txt" || fail "not listed as written: $f"
  done
done
[[ ! -e $tmp/run/figures/nav2d_roadmap_size.png ]] || fail "nav2d has one N0 but got a roadmap-size figure"
t=$tmp/run/figures/tables.md
[[ -s $t ]] || fail "missing or empty: figures/tables.md"
grep -q "| 89 ms |" "$t" || fail "tables.md lacks the paper's 89 ms (Fig. 9, full method)"
grep -q "100% (15/15)" "$t" || fail "tables.md lacks the paper's 15/15 (§V-A)"
grep -q "Against roadmap size" "$t" || fail "tables.md lacks the roadmap-size table"

# --out puts everything elsewhere.
$py "$src/analysis/plot_run.py" "$tmp/run" --out "$tmp/elsewhere" >/dev/null 2>&1 \
  || fail "plot_run.py --out"
[[ -s $tmp/elsewhere/tables.md && -s $tmp/elsewhere/baxter_variants.png ]] || fail "--out ignored"

# 2. A missing column: exit code 2 and a one-line error naming it.
$py "$src/tests/analysis/make_fixture.py" "$src" "$tmp/bad" --drop-column pauses || fail "make_fixture.py --drop-column"
$py "$src/analysis/plot_run.py" "$tmp/bad" >"$tmp/out2.txt" 2>"$tmp/err2.txt"
rc=$?
[[ $rc -eq 2 ]] || { cat "$tmp/err2.txt"; fail "missing column: exit code $rc, expected 2"; }
[[ $(wc -l <"$tmp/err2.txt") -eq 1 ]] || { cat "$tmp/err2.txt"; fail "missing column: error is not one line"; }
grep -q "missing column(s): pauses" "$tmp/err2.txt" || { cat "$tmp/err2.txt"; fail "error does not name the column"; }

# 3. A wrong schema version and a missing folder: exit code 2 too.
sed -i '2s/^[0-9]*,/999,/' "$tmp/run/trials.csv"
$py "$src/analysis/plot_run.py" "$tmp/run" >/dev/null 2>"$tmp/err3.txt"
rc=$?
[[ $rc -eq 2 && $(wc -l <"$tmp/err3.txt") -eq 1 ]] && grep -q "schema_version.*999" "$tmp/err3.txt" \
  || { cat "$tmp/err3.txt"; fail "wrong schema_version: exit code $rc"; }
$py "$src/analysis/plot_run.py" "$tmp/nothing" >/dev/null 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "missing folder: exit code $rc, expected 2"

# 4. An older folder (schema version 2: results/reference/fig9) still loads, the columns added
#    since then taking the values its rows imply.
$py - "$src" <<'PY' || fail "strm_results cannot read the version-2 folder results/reference/fig9"
import sys
sys.path.insert(0, sys.argv[1] + "/analysis")
import strm_results as sr
run = sr.load_run(sys.argv[1] + "/results/reference/fig9")
t = run.trials
assert set(t["schema_version"].astype(int)) == {sr.SCHEMA_VERSION}, set(t["schema_version"])
assert (t["slowdown"] == 1).all() and (t["connection"] == "radius").all()
assert t["left_start"].isna().all()
assert (run.cycles["slowdown"] == 1).all()
PY

echo "PASS"
