#!/usr/bin/python3
"""Fig. 9 from Python, notebook-sized (docs/python.md): a small sweep of the paper's five Baxter
variants, loaded back through a results database, drawn with matplotlib beside the paper's figures.

usage: PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/fig9_from_python.py \
           [--seeds 2] [--max-cycles 150] [--jobs 1] [--out fig9-python]

Every cell below would be one cell of a notebook. The defaults are a quick look (a fixed clock,
a cycle cap, two cases per row), not the report's counts: `strm reproduce --full` runs those.
"""
import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed; in a notebook, leave this out
import matplotlib.pyplot as plt  # noqa: E402

import strm  # noqa: E402

FIG9 = ["full", "no-bidirectional", "no-obstacle-avoidance", "no-biased-sampling",
        "no-replanning"]
SHORT = {"full": "full", "no-bidirectional": "no bidir.", "no-obstacle-avoidance": "no obst.",
         "no-biased-sampling": "no bias", "no-replanning": "no replan"}
PAPER_FIGURES = Path(__file__).resolve().parents[2] / "experiments" / "paper_figures.json"

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--seeds", type=int, default=2, help="test cases per variant")
parser.add_argument("--max-cycles", type=int, default=150, help="cycle cap of each trial")
parser.add_argument("--jobs", type=int, default=1, help="worker processes")
parser.add_argument("--out", type=Path, default=Path("fig9-python"), help="output folder")
args = parser.parse_args()
args.out.mkdir(parents=True, exist_ok=True)

# --- 1. A small sweep: the spec as a dict, the progress as a callback. ---------------------------
spec = {
    "name": "fig9-python",
    "scenario": "baxter",
    "seeds": {"first": 100000, "count": args.seeds},  # report seeds: none was tuned on
    "variants": FIG9,
    "params": {"clock": "fixed", "max_cycles": args.max_cycles},
}


def report(p):
    print(f"[{p['done']}/{p['total']}] {p['trial']}: "
          f"{'success' if p['success'] else 'fail (' + p['failure_reason'] + ')'}")


result = strm.sweep(spec, output=args.out / "run", jobs=args.jobs, progress=report)

# --- 2. Into a results database, and loaded back from it. ----------------------------------------
database = args.out / "results.sqlite"
if database.exists():
    database.unlink()
strm.db(database, result.folder)
trials, cycles = strm.load(database, run=1)
assert len(trials) == len(result.trials) and len(cycles) == len(result.cycles)

# --- 3. Per variant: success rate, pauses, update period; the paper's beside them. ---------------
ours = trials.groupby("variant").agg(success=("success", "mean"), pauses=("pauses", "mean"),
                                     update_ms=("update_mean_ms", "mean")).reindex(FIG9)
paper = {r["variant"]: r for r in json.loads(PAPER_FIGURES.read_text())["rows"]
         if r["scenario"] == "baxter"}
print(ours.to_string(float_format=lambda x: f"{x:.2f}"))

# --- 4. The chart. ---------------------------------------------------------------------------------
fig, panels = plt.subplots(1, 3, figsize=(12, 3.8), constrained_layout=True)
x = range(len(FIG9))
for ax, (column, title, paper_key) in zip(panels, [
        ("success", "success rate", "success_rate"), ("pauses", "pauses per trial", "pauses"),
        ("update_ms", "update period, ms (mean)", "update_ms")]):
    ax.bar([i - 0.2 for i in x], ours[column], width=0.4, label="strm", color="#0072B2")
    ax.bar([i + 0.2 for i in x], [paper[v][paper_key] if paper[v][paper_key] is not None
                                  else float("nan") for v in FIG9],
           width=0.4, label="paper (Fig. 9)", color="#E69F00")
    ax.set_title(title)
    ax.set_xticks(list(x), [SHORT[v] for v in FIG9], fontsize=8)
panels[0].set_ylim(0, 1)
panels[0].legend(fontsize=8)
fig.suptitle(f"Fig. 9 rows, {args.seeds} report seeds each, fixed clock, at most "
             f"{args.max_cycles} cycles")
out = args.out / "fig9.png"
fig.savefig(out, dpi=100)
print(f"wrote {out}")
