#!/usr/bin/env python3
"""How a replanning cycle's cost grows with the roadmap: strm_bench's BM_ReplanCycleBySize.

Reads Google Benchmark JSON (strm_bench --benchmark_filter=BM_ReplanCycleBySize
--benchmark_out=FILE --benchmark_out_format=json), draws the median cycle time against the
roadmap's vertex count for `full` and `fast` on nav2d and Baxter (log-log), fits the slope of
log(median) against log(vertices) per line (least squares), and prints a Markdown table of the
points and slopes.

Usage: /usr/bin/python3 analysis/plot_cycle_scaling.py BENCH.json [--out PREFIX]
Writes PREFIX.png and PREFIX.svg (default: beside BENCH.json, cycle_scaling.*).
"""
import argparse
import json
import math
import os
import re
import sys

FAMILIES = {0: "nav2d", 1: "baxter"}
VARIANTS = {0: "full", 1: "fast"}


def fail(message):
    print(f"plot_cycle_scaling: {message}", file=sys.stderr)
    sys.exit(2)


def read_points(path):
    """{(family, variant): [(vertices, median_ms, mean_ms)]} from the benchmark JSON."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{path}: {e}")
    lines = {}
    for b in doc.get("benchmarks", []):
        m = re.match(r"BM_ReplanCycleBySize/family:(\d)/variant:(\d)/vertices:(\d+)", b["name"])
        if not m or b.get("run_type", "iteration") != "iteration":
            continue
        family, variant = FAMILIES[int(m.group(1))], VARIANTS[int(m.group(2))]
        # The counter is the roadmap's size in the last timed cycle (n0 + the cycles' samples).
        vertices = b.get("vertices", int(m.group(3)))
        if "median_ms" not in b:
            fail(f"{path}: {b['name']} has no median_ms counter (an older strm_bench?)")
        lines.setdefault((family, variant), []).append((vertices, b["median_ms"], b["real_time"]))
    if not lines:
        fail(f"{path}: no BM_ReplanCycleBySize results")
    return {k: sorted(v) for k, v in lines.items()}


def slope(points):
    """Least-squares slope of log(median) against log(vertices)."""
    xs = [math.log(v) for v, _, _ in points]
    ys = [math.log(t) for _, t, _ in points]
    n = len(xs)
    if n < 2:
        return float("nan")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bench_json")
    parser.add_argument("--out", help="output prefix (default: beside the JSON, cycle_scaling)")
    args = parser.parse_args()
    lines = read_points(args.bench_json)
    prefix = args.out or os.path.join(os.path.dirname(args.bench_json) or ".", "cycle_scaling")

    print("| task | variant | vertices | median cycle (ms) | mean (ms) |")
    print("|---|---|---:|---:|---:|")
    for (family, variant), pts in sorted(lines.items()):
        for v, med, mean in pts:
            print(f"| {family} | {variant} | {v} | {med:.3g} | {mean:.3g} |")
    print()
    print("| task | variant | slope of log(median) vs log(vertices) |")
    print("|---|---|---:|")
    for (family, variant), pts in sorted(lines.items()):
        print(f"| {family} | {variant} | {slope(pts):.2f} |")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, family in zip(axes, ["nav2d", "baxter"]):
        for variant, style in [("full", "o-"), ("fast", "s-")]:
            pts = lines.get((family, variant))
            if not pts:
                continue
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], style,
                      label=f"{variant} (slope {slope(pts):.2f})")
        ax.set_title(f"{family}: one replanning cycle, landmarks still")
        ax.set_xlabel("roadmap vertices")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    axes[0].set_ylabel("median cycle wall time (ms)")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{prefix}.{ext}", dpi=120)
    print(f"\nwrote {prefix}.png and {prefix}.svg", file=sys.stderr)


if __name__ == "__main__":
    main()
