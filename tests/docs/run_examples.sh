#!/usr/bin/env bash
# ctest docs.example_policy / docs.example_scenario: the guides' example programs
# (docs/examples/) built and run.
#   run_examples.sh policy EXAMPLE_BIN STRM_BIN   the custom search policy runs by name through
#       strm's command line and, being exact, gives the trial strm's own `dijkstra` gives
#       (fixed clock: every field but the wall times equal)
#   run_examples.sh scenario EXAMPLE_BIN           the custom scenario's closed-loop trials succeed,
#       its open-loop and obstacle-blind ones fail the way its checker says
set -u
fail() { echo "FAIL: $*"; exit 1; }
mode=${1:?usage: run_examples.sh policy|scenario EXAMPLE_BIN [STRM_BIN]}
bin=${2:?example binary}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case $mode in
  policy)
    strm=${3:?strm binary}
    "$bin" variants >"$tmp/variants.txt" || fail "example_search_policy variants"
    grep -q "textbook" "$tmp/variants.txt" || fail "strm variants does not list the example's policy"
    "$bin" run --search nosuch >/dev/null 2>"$tmp/err.txt"
    [[ $? -eq 2 ]] && grep -q "known: .*textbook" "$tmp/err.txt" \
      || { cat "$tmp/err.txt"; fail "an unknown search's error does not list textbook"; }
    trial=(run --scenario nav2d --seed 2 --variant full --clock fixed --n0 400 --max-vertices 800
           --time-cap 30 --json)
    "$bin" "${trial[@]}" --search textbook >"$tmp/textbook.json" || fail "run --search textbook"
    "$strm" "${trial[@]}" --search dijkstra >"$tmp/dijkstra.json" || fail "run --search dijkstra"
    /usr/bin/python3 - "$tmp/textbook.json" "$tmp/dijkstra.json" <<'PY' || fail "textbook and dijkstra trials differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["search"] == "textbook" and b["search"] == "dijkstra", (a["search"], b["search"])
assert a["cycles"] > 1, a["cycles"]
wall = {"search", "update_ms", "initial_roadmap_ms", "learn_ms"}
diff = {k: (a[k], b[k]) for k in a if k not in wall and a[k] != b.get(k)}
assert not diff, diff
print(f"textbook = dijkstra: {a['cycles']} cycles, end {a['end']}, success {a['success']}, "
      f"last plan cost {a['last_plan_cost']}")
PY
    ;;
  scenario)
    # The closed loop succeeds on every seed; the same cases without replanning miss the marker
    # where its jump matters, and without obstacle checks hit the disc: the checker judges.
    "$bin" 1 2 3 4 5 6 >"$tmp/full.txt" || { cat "$tmp/full.txt"; fail "example_scenario: a full trial failed"; }
    cat "$tmp/full.txt"
    [[ $(grep -c ", full: success, .* marker moved yes" "$tmp/full.txt") -eq 6 ]] \
      || fail "expected six successful full trials in which the marker moved"
    "$bin" --variant no-replanning 1 2 3 4 5 6 >"$tmp/open.txt" && fail "no-replanning succeeded on every seed"
    grep -q "failure (no-visit)" "$tmp/open.txt" || { cat "$tmp/open.txt"; fail "no-replanning: no no-visit failure"; }
    "$bin" --variant no-obstacle-avoidance 1 2 3 >"$tmp/blind.txt" && fail "no-obstacle-avoidance succeeded"
    grep -q "failure (collision)" "$tmp/blind.txt" || { cat "$tmp/blind.txt"; fail "no-obstacle-avoidance: no collision"; }
    ;;
  *) fail "unknown mode $mode" ;;
esac
echo "PASS"
