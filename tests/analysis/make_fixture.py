"""Writes a small synthetic run folder for the analysis tests.

The column lists and the schema version are parsed from experiments/schema.hpp (the single
source of truth), so this fixture, and the test using it, break when the schema changes.

usage: make_fixture.py SOURCE_DIR OUT_DIR [--drop-column NAME ...] [--cycles N] [--gzip-cycles]
"""
from __future__ import annotations

import argparse
import csv
import gzip
import json
import math
import random
import re
import sys
from pathlib import Path


def parse_schema(schema_hpp: Path) -> tuple[int, list[str], list[str]]:
    text = schema_hpp.read_text()
    version = re.search(r"kSchemaVersion\s*=\s*(\d+)\s*;", text)
    if not version:
        sys.exit(f"{schema_hpp}: kSchemaVersion not found")

    def columns(name: str) -> list[str]:
        m = re.search(name + r"\s*=\s*\{(.*?)\}\s*;", text, re.S)
        if not m:
            sys.exit(f"{schema_hpp}: {name} not found")
        return re.findall(r'"([^"]*)"', m.group(1))

    return int(version.group(1)), columns("kTrialColumns"), columns("kCycleColumns")


# variant -> (mean update ms, spread, success probability, pause chance per cycle)
BAXTER = {
    "full": (90.0, 0.35, 0.8, 0.0),
    "no-bidirectional": (170.0, 0.6, 0.5, 0.15),
    "no-obstacle-avoidance": (85.0, 0.35, 0.1, 0.0),
    "no-biased-sampling": (60.0, 0.5, 0.0, 0.0),
    "no-replanning": (0.0, 0.0, 0.0, 0.0),
}
NAV2D = {
    "full": (8.0, 0.5, 1.0, 0.0),
    "no-bidirectional": (20.0, 0.8, 0.9, 0.0),
    "no-replanning": (0.0, 0.0, 0.2, 0.0),
}
FAILURES = {"baxter": ["spilled: tip left the bowl", "missed-bowl", "collision with obstacle 1",
                       "no-scoop"],
            "nav2d": ["collision with obstacle 3", "no-loop", "missed-goal by 0.4"]}


def trial(rng: random.Random, version: int, scenario: str, variant: str, seed: int, n0: int,
          model: tuple[float, float, float, float], n_cycles: int) -> tuple[dict, list[dict]]:
    mean_ms, spread, p_success, _ = model
    open_loop = variant == "no-replanning"
    cycles = []
    n = 1 if open_loop else n_cycles
    scale = (n0 / 5000.0) ** 0.7 if scenario == "baxter" else (n0 / 2000.0) ** 0.7
    vertices = n0
    for c in range(n):
        wall = (mean_ms * scale if mean_ms else 2000.0) * math.exp(rng.gauss(0, spread))
        if c == 0:
            wall *= 1.5
        vertices += 0 if open_loop else 50
        found = 0 if (variant == "no-biased-sampling" and rng.random() < 0.6) else 1
        cycles.append({
            "schema_version": version, "variant": variant, "scenario": scenario, "seed": seed,
            "n0": n0, "slowdown": 1, "cycle": c, "sim_time_s": round(0.25 * c, 3), "wall_ms": round(wall, 3),
            "expand_ms": round(0.2 * wall, 3), "reevaluate_ms": round(0.1 * wall, 3),
            "search_ms": round(0.7 * wall, 3), "settled": rng.randint(1000, 50000),
            "relaxed": rng.randint(5000, 200000), "cost_evaluations": rng.randint(100, 5000),
            "roadmap_vertices": vertices, "roadmap_edges": vertices * 12, "found": found,
            "plan_cost": round(rng.uniform(50, 80), 3) if found else "inf",
            "deadline_missed": int(wall > 250.0), "step": min(c, 40),
            "landmarks_moved": int(c >= n // 4), "reading_changed": int(c == n // 4),
            "edges_invalidated": 0, "obstacle_checks": 0,
        })
    walls = sorted(x["wall_ms"] for x in cycles)
    success = int(rng.random() < p_success)
    if open_loop:
        end = "plan-ended"
    else:
        end = "reached-end" if success else rng.choice(["reached-end", "collision", "time-cap"])
    trial_row = {
        "schema_version": version, "variant": variant, "scenario": scenario, "seed": seed,
        "success": success, "failure_reason": "" if success else rng.choice(FAILURES[scenario]),
        "end": end, "pauses": sum(x["deadline_missed"] for x in cycles[1:]), "cycles": n,
        "no_plan_cycles": sum(1 - x["found"] for x in cycles),
        "update_mean_ms": round(sum(walls) / n, 3), "update_median_ms": walls[n // 2],
        "update_p95_ms": walls[min(n - 1, int(0.95 * n))], "update_max_ms": walls[-1],
        "search_mean_ms": round(0.7 * sum(walls) / n, 3),
        "expand_mean_ms": round(0.2 * sum(walls) / n, 3),
        "reevaluate_mean_ms": round(0.1 * sum(walls) / n, 3),
        "settled_mean": 12000.5, "relaxed_mean": 80000.25, "cost_evaluations_mean": 1500.0,
        "sim_time_s": round(0.25 * n, 3), "roadmap_vertices": vertices,
        "roadmap_edges": vertices * 12, "first_plan_cost": round(rng.uniform(60, 90), 3),
        "last_plan_cost": "inf" if variant == "no-biased-sampling" else round(rng.uniform(50, 60), 3),
        "landmarks_moved": 1, "reading_changes": 1,
        "homotopy_changed": (rng.choice([0, 1, 1]) if scenario == "nav2d" and success else ""),
        "left_start": 1,
        "search": "dijkstra" if variant == "no-bidirectional" else "bidijkstra",
        "sampling": "uniform" if variant == "no-biased-sampling" else "biased",
        "view": "cartesian", "loop": "open-loop" if open_loop else "replan",
        "collision": "ignored" if variant == "no-obstacle-avoidance" else "checked",
        "validity": "eager", "backend": "reference", "prediction": "none",
        "n0": n0, "k": 50, "eps": 0.35 if scenario == "baxter" else 0.08,
        "connection": "radius", "connect_k": 15, "states": 40,
        "deadline_ms": 250, "clock": "real", "fixed_period_ms": 0, "slowdown": 1, "time_cap_s": 120,
        "initial_roadmap_ms": round(rng.uniform(500, 3000), 3), "learn_ms": 40.0,
        "trial_wall_s": round(rng.uniform(5, 30), 3),
        "landmark_motion": "jump", "landmark_speed": 0.2, "reading_period_ms": 0,
        "sensor_noise": 0, "occlusion_rate": 0, "occlusion_s": 0.5, "revalidation": "static",
        "moving_obstacles": 0, "obstacle_motion": "constant-velocity", "obstacle_speed": 0.3,
        "moving_clearance_m": "inf", "obstacle_checks_mean": 0, "model": "hmm",
    }
    return trial_row, cycles


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("source_dir", type=Path)
    ap.add_argument("out_dir", type=Path)
    ap.add_argument("--drop-column", action="append", default=[],
                    help="leave this column out of both files (repeatable)")
    ap.add_argument("--gzip-cycles", action="store_true",
                    help="write cycles.csv.gz instead of cycles.csv (a committed reference run)")
    ap.add_argument("--cycles", type=int, default=12, help="cycles per closed-loop trial")
    ap.add_argument("--seeds", type=int, default=3, help="seeds per variant")
    args = ap.parse_args()

    version, trial_cols, cycle_cols = parse_schema(args.source_dir / "experiments/schema.hpp")
    rng = random.Random(20140914)
    trials, cycles = [], []
    plan = [("nav2d", v, m, 2000) for v, m in NAV2D.items()]
    plan += [("baxter", v, m, 5000) for v, m in BAXTER.items()]
    for scenario, variant, model, n0 in plan:
        for seed in range(1, args.seeds + 1):
            t, c = trial(rng, version, scenario, variant, seed, n0, model, args.cycles)
            trials.append(t)
            cycles += c
    # A roadmap-size sweep of the full method (a trial is keyed by variant, scenario, seed, n0).
    for n0 in (1000, 2000, 10000, 20000):
        for seed in range(1, args.seeds + 1):
            t, c = trial(rng, version, "baxter", "full", seed, n0,
                         BAXTER["full"], args.cycles)
            trials.append(t)
            cycles += c

    for rows, cols in ((trials, trial_cols), (cycles, cycle_cols)):
        for r in rows:
            assert set(r) == set(cols), sorted(set(r) ^ set(cols))
    args.out_dir.mkdir(parents=True, exist_ok=True)
    tcols = [c for c in trial_cols if c not in args.drop_column]
    ccols = [c for c in cycle_cols if c not in args.drop_column]
    cycles_name = "cycles.csv.gz" if args.gzip_cycles else "cycles.csv"
    for name, rows, cols in (("trials.csv", trials, tcols), (cycles_name, cycles, ccols)):
        opener = gzip.open if name.endswith(".gz") else open
        with opener(args.out_dir / name, "wt", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore", lineterminator="\n")
            w.writeheader()
            w.writerows(rows)
    (args.out_dir / "summary.md").write_text("# synthetic fixture\n")
    (args.out_dir / "meta.json").write_text(json.dumps({
        "git_sha": "0000000", "compiler": "fixture", "date": "2014-09-14T00:00:00Z",
        "cpu": "synthetic",
        "spec": {"name": "fixture", "seeds": list(range(1, args.seeds + 1))}}, indent=2) + "\n")


if __name__ == "__main__":
    main()
