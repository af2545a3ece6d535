#!/usr/bin/python3
"""The compute-speed figure: success and pauses against the scaled clock's slowdown X.

usage: /usr/bin/python3 analysis/plot_compute_speed.py RUN_DIR [--out DIR]

RUN_DIR is a run folder of a spec that sweeps `slowdown` under `"clock": "scaled"`
(experiments/specs/compute-speed.json). Under that clock simulated time advances X times each
cycle's measured wall time: the trials are those of a machine X times slower than the one that ran
them. Per variant and X this writes

  compute_speed.{png,svg}  success rate (Wilson 95% interval) and mean pauses per trial against X,
                           and the mean update period of the simulated machine (X x the measured
                           mean) with the 250 ms deadline and the paper's 89 / 174 ms marked
  compute_speed.md         the same numbers as a table

to RUN_DIR/figures/ unless --out is given. Exit code 2 (one-line message) on a run folder that is
missing, does not match the schema, or was not run under the scaled clock.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import plot_run as pr  # noqa: E402
import strm_results as sr  # noqa: E402


def aggregate(trials: pd.DataFrame) -> pd.DataFrame:
    """One row per (variant, slowdown): trials, successes, Wilson interval, mean pauses, mean
    measured and simulated update period."""
    rows = []
    for (variant, x), g in trials.groupby(["variant", "slowdown"]):
        n, ok = len(g), int(g["success"].sum())
        lo, hi = sr.wilson_interval(ok, n)
        measured = float(g["update_mean_ms"].mean())
        rows.append({"variant": variant, "slowdown": float(x), "trials": n, "successes": ok,
                     "success_rate": ok / n, "success_lo": lo, "success_hi": hi,
                     "pauses_mean": float(g["pauses"].mean()),
                     "update_measured_ms": measured, "update_simulated_ms": x * measured})
    out = pd.DataFrame(rows)
    order = sr.order_variants(out["variant"])
    out["_o"] = out["variant"].map(order.index)
    return out.sort_values(["_o", "slowdown"]).drop(columns="_o").reset_index(drop=True)


def table(agg: pd.DataFrame, deadline_ms: float) -> str:
    header = ["variant", "X", "trials", "success (95% CI)", "pauses/trial",
              "update ms (measured)", "update ms (simulated machine)"]
    rows = []
    for r in agg.itertuples():
        rows.append([r.variant, f"{r.slowdown:g}", r.trials,
                     f"{r.successes}/{r.trials} ({100 * r.success_rate:.0f}%, "
                     f"{100 * r.success_lo:.0f}-{100 * r.success_hi:.0f}%)",
                     f"{r.pauses_mean:.1f}", f"{r.update_measured_ms:.1f}",
                     f"{r.update_simulated_ms:.1f}"])
    paper = ", ".join(f"{p.variant} {p.update_ms:g} ms / {100 * p.success_rate:.0f}% / "
                      f"{p.pauses:g} pauses" for p in sr.PAPER_FIG9
                      if p.variant in ("full", "no-bidirectional"))
    return ("# Compute speed (scaled clock)\n\n"
            f"Simulated time advanced X x each cycle's measured wall time; pauses are cycles past "
            f"the {deadline_ms:g} ms deadline. The simulated machine's update period is X x the "
            f"measured one. Paper (Fig. 9): {paper}.\n\n"
            + sr.markdown_table(header, rows) + "\n")


def plot(agg: pd.DataFrame, deadline_ms: float, out_dir: Path, written: list[Path]) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.2))
    xs = sorted(agg["slowdown"].unique())
    handles = []
    for variant in sr.order_variants(agg["variant"]):
        g = agg[agg["variant"] == variant]
        colour = pr.variant_colour(variant)
        line, = axes[0].plot(g["slowdown"], 100 * g["success_rate"], "o-", color=colour,
                             label=sr.variant_label(variant))
        axes[0].fill_between(g["slowdown"], 100 * g["success_lo"], 100 * g["success_hi"],
                             color=colour, alpha=0.15, linewidth=0)
        axes[1].plot(g["slowdown"], g["pauses_mean"], "o-", color=colour)
        axes[2].plot(g["slowdown"], g["update_simulated_ms"], "o-", color=colour)
        handles.append(line)
    axes[2].axhline(deadline_ms, color="#CC3311", linestyle="--", linewidth=1)
    axes[2].text(xs[0], deadline_ms * 1.08, f"deadline {deadline_ms:g} ms", color="#CC3311",
                 fontsize=9)
    for p in sr.PAPER_FIG9:
        if p.variant in ("full", "no-bidirectional") and p.update_ms:
            axes[2].axhline(p.update_ms, color=pr.variant_colour(p.variant), linestyle=":",
                            linewidth=1)
            axes[2].text(xs[-1], p.update_ms * 0.86, f"paper {p.update_ms:g} ms", ha="right",
                         color=pr.variant_colour(p.variant), fontsize=9)
    titles = ["Success rate (%, Wilson 95%)", "Pauses per trial",
              "Mean update, simulated machine (ms)"]
    for ax, title in zip(axes, titles):
        ax.set_xscale("log", base=2)
        ax.set_xticks(xs)
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.set_xlabel("slowdown X")
        ax.set_title(title)
        ax.grid(True, axis="y")
    axes[0].set_ylim(-3, 103)
    axes[2].set_yscale("log")
    axes[2].yaxis.set_major_formatter(pr.ms_formatter())
    pr.header(fig, "Baxter: success and pauses on a machine X times slower (scaled clock)",
              handles)
    pr.save(fig, out_dir, "compute_speed", written)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Success and pauses against the slowdown X.")
    ap.add_argument("run_dir", type=Path, help="run folder of a scaled-clock slowdown sweep")
    ap.add_argument("--out", type=Path, default=None, help="output folder (RUN_DIR/figures)")
    args = ap.parse_args(argv)
    try:
        run = sr.load_run(args.run_dir)
        t = run.trials
        if t.empty:
            raise sr.RunFolderError(f"{args.run_dir}/trials.csv: no trials")
        if set(t["clock"]) != {"scaled"}:
            raise sr.RunFolderError(f"{args.run_dir}: clock {', '.join(sorted(set(t['clock'])))}, "
                                    "not scaled (run experiments/specs/compute-speed.json)")
    except sr.RunFolderError as e:
        print(f"plot_compute_speed: error: {e}", file=sys.stderr)
        return 2
    deadline_ms = float(t["deadline_ms"].iloc[0])
    agg = aggregate(t)
    out_dir = args.out or args.run_dir / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    pr.apply_style()
    written: list[Path] = []
    plot(agg, deadline_ms, out_dir, written)
    md = out_dir / "compute_speed.md"
    md.write_text(table(agg, deadline_ms))
    written.append(md)
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
