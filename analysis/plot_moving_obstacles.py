#!/usr/bin/env python3
"""Success, executed collisions and cycle times against moving-obstacle count and speed, from run
folders of the moving-obstacle specs (experiments/specs/moving-obstacles*.json, docs/design.md §18).

usage: plot_moving_obstacles.py RUN_DIR [RUN_DIR ...] --out DIR
       plot_moving_obstacles.py --bench BENCH.json --out DIR

Writes DIR/moving-obstacles.png (per task three panels against the obstacle count, one line per
variant and obstacle speed: success rate with 95% Wilson intervals, the share of trials that
ended in a collision with a moving obstacle, and the 99th percentile of cycle wall times) and
DIR/moving-obstacles.md (the same as a table, with the median cycle, edge checks per cycle and
edges revisited per cycle). Exits 2 with one line on stderr for a folder it cannot read.

With --bench, reads strm_bench's JSON output of BM_RoadmapBuild and BM_ObstacleUpdate
(experiments/bench/bench_cellmap.cpp) and writes DIR/cellmap.png (build time with and without the
cell map, the map's memory, and one update through the map against the scan, all against the
roadmap's vertices) and DIR/cellmap.md (the same numbers).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
import strm_results as sr  # noqa: E402


def summarise(runs: list[sr.Run]) -> pd.DataFrame:
    rows = []
    for run in runs:
        cyc = run.cycles
        key = ["scenario", "variant", "moving_obstacles", "obstacle_speed"]
        for (scenario, variant, count, speed), t in run.trials.groupby(key):
            seeds = set(t["seed"])
            c = cyc[(cyc["scenario"] == scenario) & (cyc["variant"] == variant) &
                    cyc["seed"].isin(seeds)]
            n, k = len(t), int(t["success"].sum())
            hits = int(t["failure_reason"].fillna("").str.startswith("collision-moving").sum())
            wl, wh = sr.wilson_interval(k, n)
            wall = c["wall_ms"].to_numpy()
            rows.append({
                "scenario": scenario, "variant": variant, "count": int(count),
                "speed": float(speed) if count else float("nan"), "trials": n, "successes": k,
                "success": k / n if n else float("nan"), "success_lo": wl, "success_hi": wh,
                "collisions": hits, "collision_rate": hits / n if n else float("nan"),
                "median_ms": float(np.median(wall)) if len(wall) else float("nan"),
                "p99_ms": float(np.percentile(wall, 99)) if len(wall) else float("nan"),
                "checks": float(c["obstacle_checks"].mean()) if len(c) else float("nan"),
                "revisited": float(c["edges_invalidated"].mean()) if len(c) else float("nan"),
                "cycles": len(c), "clock": ",".join(sorted(set(t["clock"].astype(str)))),
                "run": run.path.name,
            })
    table = pd.DataFrame(rows)
    return table.sort_values(["scenario", "variant", "speed", "count"], na_position="first")


def plot(table: pd.DataFrame, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scenarios = [s for s in sr.SCENARIO_ORDER if s in set(table["scenario"])]
    fig, axes = plt.subplots(len(scenarios), 3, figsize=(15, 3.8 * len(scenarios)), squeeze=False)
    for row, scenario in enumerate(scenarios):
        t = table[table["scenario"] == scenario]
        for variant in sr.order_variants(set(t["variant"])):
            v = t[t["variant"] == variant]
            for speed in sorted(set(v["speed"].dropna())):
                # The obstacle-free cell (count 0) belongs to every speed's line.
                g = v[(v["speed"] == speed) | (v["count"] == 0)].sort_values("count")
                label = f"{variant} @ {speed:g}"
                axes[row][0].errorbar(
                    g["count"], g["success"],
                    yerr=[g["success"] - g["success_lo"], g["success_hi"] - g["success"]],
                    marker="o", capsize=3, label=label)
                axes[row][1].plot(g["count"], g["collision_rate"], marker="o", label=label)
                axes[row][2].plot(g["count"], g["p99_ms"], marker="o", label=label)
        axes[row][0].set(title=f"{scenario}: success", xlabel="moving obstacles",
                         ylabel="success rate", ylim=(-0.05, 1.05))
        axes[row][1].set(title=f"{scenario}: trials ended by a moving obstacle",
                         xlabel="moving obstacles", ylabel="share of trials", ylim=(-0.05, 1.05))
        axes[row][2].set(title=f"{scenario}: p99 of cycle wall time", xlabel="moving obstacles",
                         ylabel="ms", yscale="log")
        axes[row][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def markdown(table: pd.DataFrame) -> str:
    header = ["task", "variant", "obstacles", "speed", "success", "collision-moving",
              "median cycle ms", "p99 cycle ms", "edge checks / cycle", "edges revisited / cycle",
              "cycles", "clock", "folder"]
    rows = []
    for _, r in table.iterrows():
        rows.append([
            r["scenario"], r["variant"], str(r["count"]),
            "-" if np.isnan(r["speed"]) else f"{r['speed']:g}",
            f"{r['successes']}/{r['trials']} [{r['success_lo']:.2f}, {r['success_hi']:.2f}]",
            f"{r['collisions']}/{r['trials']}", sr.fmt(r["median_ms"], 2), sr.fmt(r["p99_ms"], 1),
            sr.fmt(r["checks"], 1), sr.fmt(r["revisited"], 1), str(r["cycles"]), r["clock"],
            r["run"]])
    return sr.markdown_table(header, rows)


POLICY = {0: "static", 1: "all", 2: "lazy", 3: "cell-map"}  # core::Revalidation's order


def bench_table(path: Path) -> pd.DataFrame:
    import json
    rows = []
    for b in json.loads(path.read_text())["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        name, policy, vertices = b["name"].split("/")[:3]
        rows.append({"bench": name, "policy": POLICY[int(policy)], "vertices": int(vertices),
                     "time": float(b["real_time"]), "unit": b["time_unit"],
                     "edges": b.get("edges", float("nan")),
                     "cell_map_MB": b.get("cell_map_MB", float("nan")),
                     "cell_entries": b.get("cell_entries", float("nan")),
                     "edges_marked": b.get("edges_marked", float("nan"))})
    return pd.DataFrame(rows).sort_values(["bench", "policy", "vertices"])


def plot_bench(t: pd.DataFrame, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(15, 3.8))
    build = t[t["bench"] == "BM_RoadmapBuild"]
    for policy, g in build.groupby("policy"):
        axes[0].plot(g["vertices"], g["time"], marker="o", label=f"build, {policy}")
    axes[0].set(title="nav2d roadmap build (k-nearest, 15)", xlabel="vertices",
                ylabel=f"{build['unit'].iloc[0]}", xscale="log", yscale="log")
    axes[0].legend(fontsize=8)
    cm = build[build["policy"] == "cell-map"]
    axes[1].plot(cm["vertices"], cm["cell_map_MB"], marker="o", label="cell map (MB)")
    axes[1].set(title="cell-map memory", xlabel="vertices", ylabel="MB", xscale="log",
                yscale="log")
    update = t[t["bench"] == "BM_ObstacleUpdate"]
    for policy, g in update.groupby("policy"):
        label = "scan of every edge (lazy)" if policy == "lazy" else "through the cell map"
        axes[2].plot(g["vertices"], g["time"], marker="o", label=label)
    if len(update):
        axes[2].set(title="one update, 4 discs moved 2 cm", xlabel="vertices",
                    ylabel=f"{update['unit'].iloc[0]}", xscale="log", yscale="log")
        axes[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def bench_markdown(t: pd.DataFrame) -> str:
    header = ["benchmark", "policy", "vertices", "edges", "time", "cell map MB", "cell entries",
              "edges marked"]
    rows = [[r["bench"], r["policy"], str(r["vertices"]), sr.fmt(r["edges"], 0),
             f"{r['time']:.3g} {r['unit']}", sr.fmt(r["cell_map_MB"], 2),
             sr.fmt(r["cell_entries"], 0), sr.fmt(r["edges_marked"], 0)]
            for _, r in t.iterrows()]
    return sr.markdown_table(header, rows)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*", help="run folders (or strm db files)")
    ap.add_argument("--bench", type=Path, help="strm_bench JSON of the cell-map benchmarks")
    ap.add_argument("--out", required=True, type=Path, help="folder for the figure and table")
    args = ap.parse_args()
    if args.bench is not None:
        try:
            t = bench_table(args.bench)
        except (OSError, ValueError, KeyError) as e:
            print(f"plot_moving_obstacles.py: {args.bench}: {e}", file=sys.stderr)
            return 2
        args.out.mkdir(parents=True, exist_ok=True)
        plot_bench(t, args.out / "cellmap.png")
        (args.out / "cellmap.md").write_text(bench_markdown(t) + "\n")
        print(f"wrote {args.out / 'cellmap.png'} and {args.out / 'cellmap.md'}")
        return 0
    if not args.runs:
        print("plot_moving_obstacles.py: give run folders or --bench", file=sys.stderr)
        return 2
    runs = []
    for d in args.runs:
        try:
            runs.append(sr.load_run(d))
        except sr.RunFolderError as e:
            print(f"plot_moving_obstacles.py: {e}", file=sys.stderr)
            return 2
    table = summarise(runs)
    args.out.mkdir(parents=True, exist_ok=True)
    plot(table, args.out / "moving-obstacles.png")
    (args.out / "moving-obstacles.md").write_text(markdown(table) + "\n")
    print(f"wrote {args.out / 'moving-obstacles.png'} and {args.out / 'moving-obstacles.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
