#!/usr/bin/env python3
"""Success against the number of demonstrations, per task model and task, from run folders of the
model specs (experiments/specs/models.json, models-baxter.json, models/*.json; docs/models.md).

usage: plot_models.py RUN_DIR [RUN_DIR ...] --out DIR

A trial's model is its trials.csv `model` column; its demonstrations count is the `demonstrations=N`
of its variant label (a sweep point), or the family's default (nav2d 7, baxter 11) when the label
has none; its extrapolation margin the `extrapolation_margin=M` of its label (0: none). Writes
DIR/models.png (one panel per task: success rate with 95% Wilson intervals against
demonstrations, one line per model, trials without extrapolation), DIR/models.md (the same as a
table with trials per cell, and per task and model the fewest demonstrations whose success
reaches 80%, then the extrapolation cells) and, when some trials extrapolate,
DIR/models-extrapolation.png (success against the margin at the family's default
demonstrations, margin 0 being the demonstrated region). Exits 2 with one line on stderr for a
folder it cannot read.
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
import strm_results as sr  # noqa: E402

DEFAULT_DEMONSTRATIONS = {"nav2d": 7, "baxter": 11}
TARGET = 0.8


def demonstrations_of(row: pd.Series) -> int:
    m = re.search(r"demonstrations=(\d+)", str(row["variant"]))
    return int(m.group(1)) if m else DEFAULT_DEMONSTRATIONS.get(row["scenario"], 0)


def margin_of(row: pd.Series) -> float:
    m = re.search(r"extrapolation_margin=([0-9.]+)", str(row["variant"]))
    return float(m.group(1)) if m else 0.0


def cells(trials: pd.DataFrame) -> pd.DataFrame:
    t = trials.copy()
    t["demonstrations"] = t.apply(demonstrations_of, axis=1)
    t["margin"] = t.apply(margin_of, axis=1)
    rows = []
    for (scenario, model, n, margin), g in t.groupby(
            ["scenario", "model", "demonstrations", "margin"]):
        ok, total = int(g["success"].sum()), len(g)
        lo, hi = sr.wilson_interval(ok, total)
        rows.append({"scenario": scenario, "model": model, "demonstrations": n, "margin": margin,
                     "successes": ok, "trials": total, "rate": ok / total, "lo": lo, "hi": hi})
    return pd.DataFrame(rows).sort_values(["scenario", "model", "margin", "demonstrations"])


def draw(c: pd.DataFrame, scenarios: list[str], x: str, xlabel: str, title: str, path: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(scenarios), figsize=(5.5 * len(scenarios), 4), squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        for model, g in c[c["scenario"] == scenario].groupby("model"):
            ax.errorbar(g[x], 100 * g["rate"],
                        yerr=[100 * (g["rate"] - g["lo"]), 100 * (g["hi"] - g["rate"])],
                        marker="o", capsize=3, label=model)
        ax.axhline(100 * TARGET, color="grey", lw=0.8, ls=":")
        ax.set_title(f"{scenario}: {title}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("success, % (95% Wilson interval)")
        ax.set_ylim(0, 105)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def fewest_for_target(c: pd.DataFrame) -> str:
    reached = c[c["rate"] >= TARGET]
    return str(int(reached["demonstrations"].min())) if len(reached) else "none of those run"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        trials = pd.concat([sr.load_trials(r) for r in a.runs], ignore_index=True)
    except sr.RunFolderError as e:
        print(f"plot_models: {e}", file=sys.stderr)
        return 2
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    every = cells(trials)
    c = every[every["margin"] == 0.0]
    scenarios = [s for s in sr.SCENARIO_ORDER if s in set(c["scenario"])]
    draw(c, scenarios, "demonstrations", "demonstrations learned from",
         "success against demonstrations", out / "models.png")
    lines = ["# Success against demonstrations, per task model", "",
             "Variant `fast`, fixed clock, report seeds; 95% Wilson intervals.", ""]
    lines.append(sr.markdown_table(
        ["task", "model", "demonstrations", "success", "trials"],
        [[r.scenario, r.model, r.demonstrations, sr.fmt_success(r.successes, r.trials), r.trials]
         for r in c.itertuples()]))
    lines += ["", f"Fewest demonstrations with success >= {TARGET:.0%} (among the counts run):", ""]
    for scenario in scenarios:
        for model, g in c[c["scenario"] == scenario].groupby("model"):
            lines.append(f"- {scenario}, {model}: {fewest_for_target(g)}")
    if (every["margin"] > 0).any():
        e = every[every["demonstrations"] == every["scenario"].map(DEFAULT_DEMONSTRATIONS)]
        e = e[e["scenario"].isin(set(every.loc[every["margin"] > 0, "scenario"]))]
        ext_scenarios = [s for s in sr.SCENARIO_ORDER if s in set(e["scenario"])]
        draw(e, ext_scenarios, "margin", "test beacon's margin outside the demonstrated region, m",
             "extrapolation", out / "models-extrapolation.png")
        lines += ["", "## Extrapolation (the family's default demonstrations)", "",
                  sr.markdown_table(
                      ["task", "model", "margin m", "success", "trials"],
                      [[r.scenario, r.model, r.margin, sr.fmt_success(r.successes, r.trials),
                        r.trials] for r in e.itertuples()])]
    (out / "models.md").write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
