#!/usr/bin/env python3
"""Success and cycle times against landmark speed, from run folders of the moving-landmark specs
(experiments/specs/moving-landmarks/, docs/design.md §17).

usage: plot_moving_landmarks.py RUN_DIR [RUN_DIR ...] --out DIR

Writes DIR/moving-landmarks.png (two panels per task: success rate with 95% Wilson intervals, one
line per variant, sensor noise and clock; and the 99th percentile of the cycles whose landmark
reading changed after the landmark began to move, with a 95% bootstrap interval over trials, from
real-clock trials only) and DIR/moving-landmarks.md (the same figures as a table, with the median
of those cycles). A fixed-clock trial's cycle times are not plotted: its simulated time does not
depend on them, so such sweeps run several trials at once beside other work, and their wall times
are not measurements. Exits 2 with one line on stderr for a folder it cannot read.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
import strm_results as sr  # noqa: E402

BOOTSTRAP = 400


def changed_cycles(run: sr.Run) -> pd.DataFrame:
    """Cycles after the landmark began to move whose reading changed."""
    c = run.cycles
    return c[(c["landmarks_moved"] == 1) & (c["reading_changed"] == 1)]


def p99_interval(per_trial: list[np.ndarray], rng: np.random.Generator) -> tuple[float, float, float]:
    """p99 of the pooled cycles, and a bootstrap 95% interval resampling whole trials."""
    per_trial = [w for w in per_trial if len(w)]
    if not per_trial:
        return float("nan"), float("nan"), float("nan")
    pooled = np.concatenate(per_trial)
    stats = []
    for _ in range(BOOTSTRAP):
        pick = rng.integers(0, len(per_trial), len(per_trial))
        stats.append(np.percentile(np.concatenate([per_trial[i] for i in pick]), 99))
    return float(np.percentile(pooled, 99)), float(np.percentile(stats, 2.5)), float(
        np.percentile(stats, 97.5))


def summarise(runs: list[sr.Run]) -> pd.DataFrame:
    rng = np.random.default_rng(20141014)
    rows = []
    for run in runs:
        cyc = changed_cycles(run)
        for (scenario, variant, speed, noise, clock), t in run.trials.groupby(
                ["scenario", "variant", "landmark_speed", "sensor_noise", "clock"]):
            seeds = set(t["seed"])
            c = cyc[(cyc["scenario"] == scenario) & (cyc["variant"] == variant) &
                    cyc["seed"].isin(seeds)]
            if clock != "real":
                c = c.iloc[0:0]  # wall times of a fixed-clock sweep are not measurements
            per_trial = [g["wall_ms"].to_numpy() for _, g in c.groupby("seed")]
            p99, lo, hi = p99_interval(per_trial, rng)
            n, k = len(t), int(t["success"].sum())
            wl, wh = sr.wilson_interval(k, n)
            # A spec's sweep labels each trial "variant landmark_speed=... sensor_noise=...":
            # the speed and noise have their own columns, so a line is the variant's name.
            rows.append({"scenario": scenario, "variant": variant.split(" ")[0], "speed": speed,
                         "noise": noise, "clock": clock,
                         "trials": n, "successes": k, "success": k / n if n else float("nan"),
                         "success_lo": wl, "success_hi": wh,
                         "median_ms": float(np.median(c["wall_ms"])) if len(c) else float("nan"),
                         "p99_ms": p99, "p99_lo": lo, "p99_hi": hi, "cycles": len(c)})
            rows[-1]["run"] = run.path.name
    table = pd.DataFrame(rows)
    # A variant run in several folders at one speed (e.g. with another landmark_tolerance, which
    # is a parameter, not a column) is told apart by its folder's name.
    key = ["scenario", "variant", "speed", "noise", "clock"]
    twice = table.duplicated(key, keep=False)
    table.loc[twice, "variant"] = table.loc[twice, "variant"] + " (" + table.loc[twice, "run"] + ")"
    return table.sort_values(["scenario", "clock", "noise", "variant", "speed"])


def plot(table: pd.DataFrame, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scenarios = [s for s in sr.SCENARIO_ORDER if s in set(table["scenario"])]
    fig, axes = plt.subplots(len(scenarios), 2, figsize=(15, 4.2 * len(scenarios)), squeeze=False)
    colours = plt.get_cmap("tab20").colors
    for row, scenario in enumerate(scenarios):
        t = table[table["scenario"] == scenario]
        # One colour per line in both panels; a real-clock line is drawn with squares.
        for i, ((variant, noise, clock), g) in enumerate(t.groupby(["variant", "noise", "clock"])):
            label = f"{variant}" + (f", noise {noise:g} m" if noise else "") + f", {clock} clock"
            style = dict(ls="--" if noise else "-", marker="s" if clock == "real" else "o",
                         color=colours[i % len(colours)], capsize=3, label=label)
            axes[row][0].errorbar(
                g["speed"], g["success"],
                yerr=[g["success"] - g["success_lo"], g["success_hi"] - g["success"]], **style)
            if clock != "real":
                continue
            axes[row][1].errorbar(g["speed"], g["p99_ms"],
                                  yerr=[g["p99_ms"] - g["p99_lo"], g["p99_hi"] - g["p99_ms"]],
                                  **style)
        axes[row][0].set(title=f"{scenario}: success", xlabel="landmark speed (x demo speed)",
                         ylabel="success rate", ylim=(-0.05, 1.05))
        axes[row][1].set(title=f"{scenario}: p99 of cycles whose reading changed (real clock)",
                         xlabel="landmark speed (x demo speed)", ylabel="ms", yscale="log")
        handles, labels = axes[row][0].get_legend_handles_labels()
        axes[row][1].legend(handles, labels, fontsize=7, loc="center left",
                            bbox_to_anchor=(1.02, 0.5))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def markdown(table: pd.DataFrame) -> str:
    header = ["task", "variant", "clock", "noise (m)", "speed", "success", "median ms", "p99 ms [95% CI]",
              "cycles"]
    rows = []
    for _, r in table.iterrows():
        rows.append([r["scenario"], r["variant"], r["clock"], f"{r['noise']:g}", f"{r['speed']:g}",
                     f"{r['successes']}/{r['trials']} [{r['success_lo']:.2f}, {r['success_hi']:.2f}]",
                     sr.fmt(r["median_ms"], 2), f"{sr.fmt(r['p99_ms'], 1)} "
                     f"[{sr.fmt(r['p99_lo'], 1)}, {sr.fmt(r['p99_hi'], 1)}]", str(r["cycles"])])
    return sr.markdown_table(header, rows)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="run folders (or strm db files)")
    ap.add_argument("--out", required=True, type=Path, help="folder for the figure and table")
    args = ap.parse_args()
    try:
        runs = [sr.load_run(r) for r in args.runs]
    except sr.RunFolderError as e:
        print(f"plot_moving_landmarks.py: {e}", file=sys.stderr)
        return 2
    table = summarise(runs)
    args.out.mkdir(parents=True, exist_ok=True)
    plot(table, args.out / "moving-landmarks.png")
    (args.out / "moving-landmarks.md").write_text(markdown(table))
    print(markdown(table), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
