#!/usr/bin/env bash
# ctest package.consumer: installs the build to a temporary prefix, then configures, builds and runs
# two projects outside the tree against it: tests/package/consumer (learn a task model from a
# demonstrations file, plan one nav2d query; the cost must be finite and equal the installed `strm
# plan`'s on the same model, case and roadmap) and tests/package/components (strm::core alone,
# without FCL, Box2D or OMPL; the strm CLI from strm::experiments running an OMPL planner).
# usage: run_package_test.sh SOURCE_DIR BUILD_DIR CMAKE GENERATOR CXX_COMPILER [LAUNCHER]
set -u
src=${1:?usage: run_package_test.sh SOURCE_DIR BUILD_DIR CMAKE GENERATOR CXX_COMPILER [LAUNCHER]}
build=${2:?} cmake=${3:?} generator=${4:?} cxx=${5:?} launcher=${6:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() {  # run LOG CMD...: CMD's output goes to LOG, shown when it fails
  local log=$1; shift
  local rc=0
  "$@" >"$log" 2>&1 || rc=$?
  ((rc == 0)) || { tail -n 40 "$log"; fail "exit $rc: $*"; }
}
prefix=$tmp/prefix
configure_args=(-G "$generator" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
                -DCMAKE_CXX_COMPILER="$cxx")
[[ -n $launcher ]] && configure_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")

# 1. Install.
run "$tmp/install.log" "$cmake" --install "$build" --prefix "$prefix"
for f in include/strm/core/task_model.hpp include/strm/environments/nav2d/nav2d.hpp \
         include/strm/experiments/trial.hpp lib/cmake/strm/strmConfig.cmake \
         lib/cmake/strm/strmConfigVersion.cmake lib/libstrm_core.a bin/strm \
         share/strm/specs/fig9.json share/strm/specs/quick-nav2d.json; do
  [[ -e $prefix/$f ]] || fail "not installed: $f"
done
[[ ! -e $prefix/include/strm/experiments/bench ]] || fail "the benchmarks' headers were installed"

# 2. The demonstrations file, from the installed binary (nav2d's demonstrator, demo seed 0).
run "$tmp/learn.log" "$prefix/bin/strm" learn --task nav2d --save-demos "$tmp/demos.json" \
  --out "$tmp/cli-model.json"

# 3. The consumer: configure, build, run.
run "$tmp/consumer-configure.log" "$cmake" -S "$src/tests/package/consumer" -B "$tmp/consumer" \
  "${configure_args[@]}"
run "$tmp/consumer-build.log" "$cmake" --build "$tmp/consumer"
rc=0
"$tmp/consumer/strm_consumer" "$tmp/demos.json" "$tmp/model.json" 1 >"$tmp/consumer.out" 2>&1 \
  || rc=$?
((rc == 0)) || { cat "$tmp/consumer.out"; fail "strm_consumer exited $rc"; }
cat "$tmp/consumer.out"
cost=$(sed -n 's/^plan cost \([0-9.eE+-]*\), .*/\1/p' "$tmp/consumer.out")
[[ -n $cost ]] || fail "strm_consumer printed no plan cost"
/usr/bin/env python3 -c "import math, sys; c = float(sys.argv[1]); sys.exit(0 if math.isfinite(c) and c > 0 else 1)" \
  "$cost" || fail "plan cost '$cost' is not finite and positive"

# 4. The same query through the installed strm binary, on the consumer's model.
run "$tmp/plan.log" "$prefix/bin/strm" plan --scenario nav2d --seed 1 --samples 1000 \
  --policy dijkstra --view cartesian --model "$tmp/model.json"
cli_cost=$(sed -n 's/.*found, cost \([0-9.eE+-]*\), .*/\1/p' "$tmp/plan.log")
[[ $cli_cost == "$cost" ]] || { cat "$tmp/plan.log"; fail "strm plan cost '$cli_cost' != consumer's '$cost'"; }
echo "strm plan on the same model: cost $cli_cost"

# 5. The components (tests/package/components): strm::core alone, without FCL, Box2D or OMPL
# (checked in its CMakeLists.txt), reads the model and the demonstrations; strm_cli, the strm
# command line linked from the installed strm::experiments, runs an OMPL baseline.
run "$tmp/components-configure.log" "$cmake" -S "$src/tests/package/components" \
  -B "$tmp/components" "${configure_args[@]}"
run "$tmp/components-build.log" "$cmake" --build "$tmp/components"
rc=0
out=$("$tmp/components/strm_core_only" "$tmp/model.json" "$tmp/demos.json") || rc=$?
((rc == 0)) || fail "strm_core_only exited $rc"
echo "$out"
states=$(sed -n 's/^learned \([0-9]*\) states.*/\1/p' "$tmp/consumer.out")
[[ $out == "model: $states states, "* ]] || fail "strm_core_only read '$out', the consumer learned $states states"
run "$tmp/baseline.log" "$tmp/components/strm_cli" baseline --scenario nav2d --seeds 1 \
  --planners rrtstar --budget 0.3 --strm-budget 0 --out "$tmp/baseline.csv"
# strm's initial plan has no time limit (--strm-budget 0): it must be solved. RRT* runs for 0.3 s
# of wall time, so only its rows are required, not a solution.
grep -q '^strm,nav2d,1,[^,]*,[^,]*,1,' "$tmp/baseline.csv" \
  || { cat "$tmp/baseline.log"; fail "strm_cli baseline: strm's plan is not solved"; }
grep -q '^rrtstar,nav2d,1,' "$tmp/baseline.csv" \
  || { cat "$tmp/baseline.log"; fail "strm_cli baseline: no rrtstar row"; }
echo "strm_cli baseline: $(($(wc -l <"$tmp/baseline.csv") - 1)) rows (strm, rrtstar)"
echo "PASS"
