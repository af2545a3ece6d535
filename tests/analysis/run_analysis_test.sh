#!/usr/bin/env bash
# ctest analysis.plot_run: analysis/plot_run.py on a synthetic run folder built from the real
# schema (experiments/schema.hpp), and its refusal of a folder with a missing column.
# usage: run_analysis_test.sh SOURCE_DIR      exit 0 pass, 1 fail (also when pandas or matplotlib
# is missing: scripts/setup.sh installs them, so their absence is a broken setup, not a skip)
set -u
src=${1:?usage: run_analysis_test.sh SOURCE_DIR}
py=/usr/bin/python3
if [[ ! -x $py ]] || ! $py -c 'import pandas, matplotlib' 2>/dev/null; then
  echo "FAIL: $py with pandas and matplotlib not available (scripts/setup.sh installs them)"
  exit 1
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
grep -q "15/15 (100%, 95% CI 80–100%)" "$t" || fail "tables.md lacks the paper's 15/15 (§V-A) with its Wilson interval"
grep -q "8/10 (80%, 95% CI 49–94%)" "$t" || fail "tables.md lacks the paper's 8/10 (Fig. 9) with its Wilson interval"
grep -q "development seeds" "$t" || fail "tables.md does not label the fixture's development seeds"
grep -q "Against roadmap size" "$t" || fail "tables.md lacks the roadmap-size table"

# --out puts everything elsewhere.
$py "$src/analysis/plot_run.py" "$tmp/run" --out "$tmp/elsewhere" >/dev/null 2>&1 \
  || fail "plot_run.py --out"

# 1b. plot_models.py: the fixture's trials (all `model` hmm, no demonstrations axis) are one cell
#    per task at the family's default demonstrations; a folder it cannot read is a one-line error.
$py "$src/analysis/plot_models.py" "$tmp/run" --out "$tmp/models" >/dev/null 2>"$tmp/errm.txt" \
  || { cat "$tmp/errm.txt"; fail "plot_models.py"; }
[[ -s "$tmp/models/models.png" ]] || fail "plot_models.py drew no figure"
grep -q "| nav2d | hmm | 7 |" "$tmp/models/models.md" || { cat "$tmp/models/models.md"; fail "plot_models.py: no nav2d hmm cell at 7 demonstrations"; }
$py "$src/analysis/plot_models.py" "$tmp/nothing" --out "$tmp/models2" >/dev/null 2>"$tmp/errm2.txt"
rc=$?
[[ $rc -eq 2 && $(wc -l <"$tmp/errm2.txt") -eq 1 ]] || { cat "$tmp/errm2.txt"; fail "plot_models.py on a missing folder: exit code $rc"; }
[[ -s $tmp/elsewhere/tables.md && -s $tmp/elsewhere/baxter_variants.png ]] || fail "--out ignored"

# 1c. plot_moving_landmarks.py: a real-clock folder's changed-reading cycles give a p99 (the
#    fixture's full on nav2d changes its reading once per trial, 3 trials); the same trials under
#    a fixed clock give none, their successes kept.
$py "$src/analysis/plot_moving_landmarks.py" "$tmp/run" --out "$tmp/ml" >/dev/null 2>"$tmp/errml.txt" \
  || { cat "$tmp/errml.txt"; fail "plot_moving_landmarks.py"; }
[[ -s "$tmp/ml/moving-landmarks.png" ]] || fail "plot_moving_landmarks.py drew no figure"
grep -Eq '^\| nav2d \| full \| real \| 0 \| 0.2 \| 3/3 [^|]*\| [0-9.]+ \| [0-9.]+ \[[^|]*\| 3 \|$' "$tmp/ml/moving-landmarks.md" \
  || { cat "$tmp/ml/moving-landmarks.md"; fail "plot_moving_landmarks.py: no real-clock p99 for nav2d full"; }
cp -r "$tmp/run" "$tmp/fixed"
sed -i '2,$s/,real,/,fixed,/' "$tmp/fixed/trials.csv"
$py "$src/analysis/plot_moving_landmarks.py" "$tmp/fixed" --out "$tmp/ml2" >/dev/null 2>&1 \
  || fail "plot_moving_landmarks.py on a fixed-clock folder"
grep -q '^| nav2d | full | fixed | 0 | 0.2 | 3/3 .*| – | – \[–, –\] | 0 |$' "$tmp/ml2/moving-landmarks.md" \
  || { cat "$tmp/ml2/moving-landmarks.md"; fail "plot_moving_landmarks.py: a fixed-clock cell has cycle times"; }

# The Wilson intervals of the tables against published values.
$py -c "
import sys; sys.path.insert(0, '$src/analysis'); import strm_results as sr
lo, hi = sr.wilson_interval(8, 10); assert abs(lo - 0.490) < 5e-4 and abs(hi - 0.943) < 5e-4, (lo, hi)
lo, hi = sr.wilson_interval(15, 15); assert abs(lo - 0.796) < 5e-4 and hi == 1.0, (lo, hi)
assert sr.fmt_success(8, 10) == '8/10 (80%, 95% CI 49–94%)', sr.fmt_success(8, 10)
assert sr.seed_set_of({'spec': {'seed_set': 'report'}}) == 'report'
assert sr.seed_set_of({'spec': {'seeds': [0, 9]}}) == 'development'
assert sr.seed_set_of({'spec': {'seeds': [100000]}}) == 'report'
" || fail "wilson_interval / fmt_success / seed_set_of"

# The bootstrap interval of a mean: within the values, around the mean, the same on every call;
# for one trial that holds most of a mean (a skewed, positive quantity) it stays above zero, where
# the normal approximation's reaches below it (a mean of 3.3 with a half-width of 4.9).
$py -c "
import sys; sys.path.insert(0, '$src/analysis'); import strm_results as sr
import math, pandas as pd
v = pd.Series([0.8] * 29 + [75.3])
lo, hi = sr.mean_interval95(v)
assert 0.8 - 1e-12 <= lo < v.mean() < hi <= 75.3, (lo, hi)
assert lo - (v.mean() - 1.96 * v.std() / math.sqrt(len(v))) > 1.0, lo
assert sr.mean_interval95(v) == (lo, hi)
w = pd.Series(range(1, 101), dtype=float)
lo, hi = sr.mean_interval95(w)
assert abs(lo - 44.9) < 1.0 and abs(hi - 56.1) < 1.0, (lo, hi)  # normal: 50.5 +- 5.66
assert all(math.isnan(x) for x in sr.mean_interval95(pd.Series([3.0, float('nan')])))
" || fail "mean_interval95"
grep -q "Homotopy changed" "$t" || fail "tables.md lacks the nav2d homotopy column"

# 1b. A schema-version-2 folder (none of the columns version 3 added) still loads, each added
#     column taking the value its rows imply; and a folder whose cycles.csv is gzipped.
$py "$src/tests/analysis/make_fixture.py" "$src" "$tmp/v2" --drop-column homotopy_changed \
  --drop-column left_start --drop-column connection --drop-column connect_k \
  --drop-column slowdown || fail "make_fixture.py v2"
sed -i '2,$s/^[0-9]*,/2,/' "$tmp/v2/trials.csv" "$tmp/v2/cycles.csv"
$py "$src/analysis/plot_run.py" "$tmp/v2" >/dev/null 2>"$tmp/errv2.txt" \
  || { cat "$tmp/errv2.txt"; fail "plot_run.py on a version-2 folder"; }
$py - "$src" "$tmp/v2" <<'PY' || fail "strm_results on a version-2 folder: the added columns' values"
import sys
sys.path.insert(0, sys.argv[1] + "/analysis")
import strm_results as sr
run = sr.load_run(sys.argv[2])
t = run.trials
assert set(t["schema_version"].astype(int)) == {sr.SCHEMA_VERSION}, set(t["schema_version"])
assert (t["slowdown"] == 1).all() and (t["connection"] == "radius").all()
assert t["left_start"].isna().all() and t["homotopy_changed"].isna().all()
assert (run.cycles["slowdown"] == 1).all()
PY
$py "$src/tests/analysis/make_fixture.py" "$src" "$tmp/gz" --gzip-cycles || fail "make_fixture.py --gzip-cycles"
[[ -s $tmp/gz/cycles.csv.gz && ! -e $tmp/gz/cycles.csv ]] || fail "fixture: no cycles.csv.gz"
$py "$src/analysis/plot_run.py" "$tmp/gz" >/dev/null 2>"$tmp/errgz.txt" \
  || { cat "$tmp/errgz.txt"; fail "plot_run.py on a folder with cycles.csv.gz"; }
[[ -s $tmp/gz/figures/baxter_update_periods.png ]] || fail "cycles.csv.gz: no update-period figure"

# 2. A missing column: exit code 2 and a one-line error naming it.
$py "$src/tests/analysis/make_fixture.py" "$src" "$tmp/bad" --drop-column pauses || fail "make_fixture.py --drop-column"
$py "$src/analysis/plot_run.py" "$tmp/bad" >"$tmp/out2.txt" 2>"$tmp/err2.txt"
rc=$?
[[ $rc -eq 2 ]] || { cat "$tmp/err2.txt"; fail "missing column: exit code $rc, expected 2"; }
[[ $(wc -l <"$tmp/err2.txt") -eq 1 ]] || { cat "$tmp/err2.txt"; fail "missing column: error is not one line"; }
grep -q "missing column(s): pauses" "$tmp/err2.txt" || { cat "$tmp/err2.txt"; fail "error does not name the column"; }

# 2b. The compute-speed figure refuses a folder not run under the scaled clock, and draws one that
#     was (the fixture with its seeds relabelled as slowdowns); the uniform-sampling summary
#     names the smallest n0 that succeeds in half the trials.
$py "$src/analysis/plot_compute_speed.py" "$tmp/run" >/dev/null 2>"$tmp/err4.txt"
rc=$?
[[ $rc -eq 2 ]] && grep -q "not scaled" "$tmp/err4.txt" || { cat "$tmp/err4.txt"; fail "compute speed on a real-clock folder: exit code $rc"; }
cp -r "$tmp/run" "$tmp/scaled"
$py - "$tmp/scaled" <<'PY' || fail "relabelling the fixture as a slowdown sweep"
import sys, pandas as pd
for name in ("trials.csv", "cycles.csv"):
    path = f"{sys.argv[1]}/{name}"
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    df["slowdown"] = df["seed"].map({s: str(2 ** i) for i, s in enumerate(sorted(set(df["seed"])))})
    if name == "trials.csv":
        df["clock"] = "scaled"
    df.to_csv(path, index=False)
PY
$py "$src/analysis/plot_compute_speed.py" "$tmp/scaled" >/dev/null 2>"$tmp/err5.txt" \
  || { cat "$tmp/err5.txt"; fail "plot_compute_speed.py on a scaled folder"; }
for f in compute_speed.png compute_speed.svg compute_speed.md; do
  [[ -s $tmp/scaled/figures/$f ]] || fail "missing or empty: figures/$f (compute speed)"
done
grep -q "| full | 4 |" "$tmp/scaled/figures/compute_speed.md" || fail "compute_speed.md lacks the row full, X = 4"
$py "$src/analysis/uniform_sampling.py" "$tmp/run" >"$tmp/us.txt" 2>&1 || { cat "$tmp/us.txt"; fail "uniform_sampling.py"; }
grep -q "^- full: " "$tmp/us.txt" || { cat "$tmp/us.txt"; fail "uniform_sampling.py names no verdict for full"; }

# 3. A wrong schema version and a missing folder: exit code 2 too.
sed -i '2s/^[0-9]*,/999,/' "$tmp/run/trials.csv"
$py "$src/analysis/plot_run.py" "$tmp/run" >/dev/null 2>"$tmp/err3.txt"
rc=$?
[[ $rc -eq 2 && $(wc -l <"$tmp/err3.txt") -eq 1 ]] && grep -q "schema_version.*999" "$tmp/err3.txt" \
  || { cat "$tmp/err3.txt"; fail "wrong schema_version: exit code $rc"; }
$py "$src/analysis/plot_run.py" "$tmp/nothing" >/dev/null 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "missing folder: exit code $rc, expected 2"

# 4. plot_baselines.py: the time each OMPL planner needs to reach strm's initial cost, against a
# hand-made CSV: strm's first plan costs 100 at 0.1 s; RRT* reaches 100 at 2.0 s (20x), BIT*
# never does within the 10 s budget (>= 100x).
cat >"$tmp/baselines.csv" <<'CSV'
planner,scenario,seed,time_s,best_cost,solved,symmetric_cost,rejected_paths
strm,nav2d,1,0.1,100,1,100,0
strm,nav2d,1,5.0,99,1,99,0
rrtstar,nav2d,1,0.5,150,1,150,0
rrtstar,nav2d,1,2.0,100,1,100,0
rrtstar,nav2d,1,10.0,90,1,90,0
bitstar,nav2d,1,1.0,130,1,130,0
bitstar,nav2d,1,10.0,120,1,120,0
CSV
$py "$src/analysis/plot_baselines.py" "$tmp/baselines.csv" --out "$tmp/bl" >"$tmp/bl.txt" 2>&1 \
  || { cat "$tmp/bl.txt"; fail "plot_baselines.py"; }
grep -q "| nav2d | RRT\\* | 1/1 | 20 | 1: 20 |" "$tmp/bl.txt" || { cat "$tmp/bl.txt"; fail "RRT* should reach strm's cost at 20x its time"; }
grep -q "| nav2d | BIT\\* | 0/1 | >= 100 | 1: >= 100 |" "$tmp/bl.txt" || { cat "$tmp/bl.txt"; fail "BIT* never reaches strm's cost: >= 100x"; }


echo "PASS"
