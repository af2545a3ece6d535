#!/usr/bin/python3
"""Cost reached against wall time: OMPL baselines beside strm's planner (`strm baseline`).

usage: /usr/bin/python3 analysis/plot_baselines.py CSV [CSV ...] [--out DIR]

Reads the CSV(s) `strm baseline --out` writes (results/baselines/README.md documents the
columns) and writes to DIR (default: the first CSV's folder):
  baselines.{png,svg}  one panel per scenario: each planner's best learned cost so far divided by
                       the cost of strm's initial plan on the same seed, against wall time
                       (log-log); thin lines one per seed, thick line the median over seeds (drawn
                       where every seed has a solution); strm's initial plans are the stars at
                       ratio 1, its further cycles (if any) the black line
  summary.md           per scenario and planner: seeds solved, time to the first valid solution
                       and cost at the budget (medians over the seeds solved; the cost also as a
                       ratio to strm's initial plan on the same seed), paths rejected by the
                       independent check; then, per planner, the time it needs to reach the
                       cost of strm's initial plan on the same seed, as a ratio to the time strm
                       took for that plan (">= budget / strm's time" where it never does)
Exit code 2 (and a one-line message) if a file is missing or lacks a column.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

COLUMNS = ["planner", "scenario", "seed", "time_s", "best_cost", "solved", "symmetric_cost",
           "rejected_paths"]
#: Okabe–Ito colours, one per planner, the same in every panel.
COLOURS = {"strm": "#000000", "prmstar": "#CC79A7", "lazyprmstar": "#56B4E9",
           "bitstar": "#009E73", "rrtstar": "#0072B2", "trrt": "#D55E00"}
LABELS = {"strm": "strm (roadmap + search)", "prmstar": "PRM*", "lazyprmstar": "LazyPRM*",
          "bitstar": "BIT*", "rrtstar": "RRT*", "trrt": "T-RRT"}


def order(planner: str) -> int:
    return list(COLOURS).index(planner) if planner in COLOURS else len(COLOURS)


def load(paths: list[Path]) -> pd.DataFrame:
    frames = []
    for p in paths:
        if not p.is_file():
            raise SystemExit(f"plot_baselines: no such file {p}")
        df = pd.read_csv(p)
        missing = [c for c in COLUMNS if c not in df.columns]
        if missing:
            raise SystemExit(f"plot_baselines: {p} lacks column(s) {', '.join(missing)}")
        frames.append(df)
    df = pd.concat(frames, ignore_index=True)
    for c in ("time_s", "best_cost", "symmetric_cost"):
        df[c] = pd.to_numeric(df[c].replace({"inf": math.inf}), errors="coerce")
    return df


def ratio_curves(df: pd.DataFrame, strm: pd.Series):
    """{planner: {seed: (times, ratios)}} with the last sample carried to the budget."""
    out: dict[str, dict[int, tuple[np.ndarray, np.ndarray]]] = {}
    for (planner, seed), g in df.groupby(["planner", "seed"]):
        if seed not in strm.index or not math.isfinite(strm[seed]):
            continue
        g = g.sort_values("time_s")
        out.setdefault(planner, {})[seed] = (g.time_s.to_numpy(), g.best_cost.to_numpy() / strm[seed])
    return out


def step_value(times: np.ndarray, values: np.ndarray, t: float) -> float:
    i = np.searchsorted(times, t, side="right") - 1
    return values[i] if i >= 0 else math.inf


def plot(df: pd.DataFrame, out: Path) -> None:
    scenarios = list(dict.fromkeys(df.scenario))
    fig, axes = plt.subplots(1, len(scenarios), figsize=(6.2 * len(scenarios), 4.6), squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        d = df[df.scenario == scenario]
        strm_rows = d[d.planner == "strm"].sort_values("time_s").groupby("seed").first()
        strm_cost = strm_rows.best_cost
        curves = ratio_curves(d, strm_cost)
        budget = d.time_s.max()
        for planner, seeds in sorted(curves.items(), key=lambda kv: order(kv[0])):
            colour = COLOURS.get(planner, "#999999")
            for times, ratios in seeds.values():
                t = np.append(times, budget)
                r = np.append(ratios, ratios[-1])
                ax.step(t, r, where="post", color=colour, lw=0.7, alpha=0.35)
            grid = np.geomspace(max(1e-3, d.time_s[d.time_s > 0].min()), budget, 200)
            med = []
            for t in grid:
                vals = [step_value(times, ratios, t) for times, ratios in seeds.values()]
                med.append(np.median(vals) if all(math.isfinite(v) for v in vals) else np.nan)
            solved = sum(math.isfinite(r[-1]) for _, r in seeds.values())
            label = (f"{LABELS.get(planner, planner)} ({solved}/{len(seeds)} solved)"
                     if planner != "strm" else "strm, further cycles (median)")
            ax.plot(grid, med, color=colour, lw=2.2 if planner != "strm" else 1.4, label=label)
        ok = strm_rows[strm_rows.solved == 1]
        ax.scatter(ok.time_s, np.ones(len(ok)), marker="*", s=140, color=COLOURS["strm"],
                   zorder=5, label=f"strm initial plan ({len(ok)}/{len(strm_rows)} solved)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.axhline(1.0, color="#000000", lw=0.6, ls=":")
        ax.set_xlabel("wall time, s (log)")
        ax.set_ylabel("best learned cost / strm's initial plan cost (log)")
        seeds = sorted(d.seed.unique())
        ax.set_title(f"{scenario}: initial query, seed{'s' if len(seeds) > 1 else ''} {', '.join(map(str, seeds))}")
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(out / f"baselines.{ext}", dpi=130)
    plt.close(fig)


def fmt(v: float, digits: int = 3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    return f"{v:.{digits}g}"


def summary(df: pd.DataFrame) -> str:
    lines = ["| scenario | planner | solved | first solution, s (median) | cost at budget (median) "
             "| cost / strm's initial plan (median) | rejected paths (total) |",
             "|---|---|---|---|---|---|---|"]
    for scenario in dict.fromkeys(df.scenario):
        d = df[df.scenario == scenario]
        strm = d[d.planner == "strm"].sort_values("time_s").groupby("seed").first().best_cost
        for planner in sorted(dict.fromkeys(d.planner), key=order):
            g = d[d.planner == planner]
            firsts, finals, ratios, rejected, n, solved = [], [], [], 0, 0, 0
            for seed, s in g.groupby("seed"):
                s = s.sort_values("time_s")
                n += 1
                ok = s[s.solved == 1]
                final = s.best_cost.iloc[-1]
                rejected += int(s.rejected_paths.iloc[-1])
                if len(ok):
                    solved += 1
                    firsts.append(ok.time_s.iloc[0])
                    finals.append(final)
                    if seed in strm.index and math.isfinite(strm[seed]):
                        ratios.append(final / strm[seed])
            med = lambda v: float(np.median(v)) if v else math.inf  # noqa: E731
            lines.append(f"| {scenario} | {LABELS.get(planner, planner)} | {solved}/{n} | "
                         f"{fmt(med(firsts))} | {fmt(med(finals), 5)} | {fmt(med(ratios))} | "
                         f"{rejected} |")
    return "\n".join(lines) + "\n"


def time_to_strm(df: pd.DataFrame) -> str:
    """Per scenario and planner: how much longer than strm's initial plan each planner needs to
    reach that plan's cost (1e-9 relative slack), median over the seeds; a seed where it never
    does counts as the budget (the seed's last poll of any planner) over strm's time, and the
    median is then a lower bound (">=")."""
    lines = ["| scenario | planner | seeds that reach strm's cost | time to it / strm's time "
             "(median) | per seed |", "|---|---|---|---|---|"]
    for scenario in dict.fromkeys(df.scenario):
        d = df[df.scenario == scenario]
        first = d[d.planner == "strm"].sort_values("time_s").groupby("seed").first()
        budget = d.groupby("seed").time_s.max()
        for planner in sorted(dict.fromkeys(d.planner), key=order):
            if planner == "strm":
                continue
            ratios, bounds, cells = [], [], []
            for seed, s in d[d.planner == planner].groupby("seed"):
                if seed not in first.index or not math.isfinite(first.best_cost[seed]):
                    continue
                target, t_strm = first.best_cost[seed], first.time_s[seed]
                s = s.sort_values("time_s")
                hit = s[(s.solved == 1) & (s.best_cost <= target * (1 + 1e-9))]
                if len(hit):
                    ratios.append(hit.time_s.iloc[0] / t_strm)
                    cells.append(f"{seed}: {fmt(ratios[-1])}")
                else:
                    bounds.append(budget[seed] / t_strm)
                    cells.append(f"{seed}: >= {fmt(bounds[-1])}")
            values = ratios + bounds
            if not values:
                continue
            median = fmt(float(np.median(values)))
            lines.append(f"| {scenario} | {LABELS.get(planner, planner)} | {len(ratios)}/"
                         f"{len(values)} | {'>= ' if bounds else ''}{median} | "
                         f"{', '.join(cells)} |")
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", nargs="+", type=Path)
    ap.add_argument("--out", type=Path)
    a = ap.parse_args()
    try:
        df = load(a.csv)
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 2
    out = a.out or a.csv[0].parent
    out.mkdir(parents=True, exist_ok=True)
    plot(df, out)
    table = summary(df) + "\n" + time_to_strm(df)
    (out / "summary.md").write_text(table)
    print(table, end="")
    print(f"wrote {out / 'baselines.png'}, {out / 'baselines.svg'}, {out / 'summary.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
