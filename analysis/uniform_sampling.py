#!/usr/bin/python3
"""Where uniform sampling starts to succeed: the n0 sweep of experiments/specs/uniform-sampling.json.

usage: /usr/bin/python3 analysis/uniform_sampling.py RUN_DIR [--out DIR]

Per variant (sampling, connection rule) and initial roadmap size n0: trials, successes with a
Wilson 95% interval, pauses per trial, mean and p95 update period, roadmap edges, how many trials
never left their start (left_start = 0; failure reasons roadmap-disconnected /
plan-never-left-start) and the failure reasons. Then, per variant, the smallest n0 at which at
least half the trials succeed, with its update period ("none" if no n0 did). Writes
uniform_sampling.md to RUN_DIR/figures/ (or --out) and prints it. Exit code 2 (one-line message)
on a run folder that is missing or does not match the schema.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
import strm_results as sr  # noqa: E402


def reason_kind(reason: str) -> str:
    return reason.split(":", 1)[0] if reason else ""


def summarise(t: pd.DataFrame) -> str:
    header = ["variant", "connection", "n0", "trials", "success (95% CI)", "pauses/trial",
              "update ms (mean)", "update ms (p95)", "roadmap edges", "never left start",
              "failures"]
    rows, verdicts = [], []
    for variant in sr.order_variants(t["variant"]):
        v = t[t["variant"] == variant]
        first = None
        for n0, g in sorted(v.groupby("n0"), key=lambda kv: kv[0]):
            n, ok = len(g), int(g["success"].sum())
            lo, hi = sr.wilson_interval(ok, n)
            # Folders before schema 3 did not record left_start.
            never = "–" if g["left_start"].isna().all() else int((g["left_start"] == 0).sum())
            fails = sr.fmt_failures(g.loc[g["success"] == 0, "failure_reason"]
                                    .map(reason_kind).value_counts().to_dict())
            update, p95 = float(g["update_mean_ms"].mean()), float(g["update_p95_ms"].mean())
            rows.append([variant, "/".join(sorted(set(g["connection"]))), int(n0), n,
                         f"{ok}/{n} ({100 * ok / n:.0f}%, {100 * lo:.0f}-{100 * hi:.0f}%)",
                         f"{g['pauses'].mean():.1f}", f"{update:.1f}", f"{p95:.1f}",
                         f"{g['roadmap_edges'].mean():.0f}", never, fails])
            if first is None and 2 * ok >= n:
                first = (int(n0), ok, n, update)
        verdicts.append(f"- {variant}: " + (
            f"succeeds in at least half the trials from n0 = {first[0]} on ({first[1]}/{first[2]}),"
            f" mean update period there {first[3]:.1f} ms" if first else
            f"no n0 up to {int(v['n0'].max())} succeeds in half the trials"))
    return ("# Uniform sampling against the initial roadmap size\n\n"
            + sr.markdown_table(header, rows) + "\n" + "\n".join(verdicts) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Uniform sampling against n0: where it succeeds.")
    ap.add_argument("run_dir", type=Path, help="run folder of experiments/specs/uniform-sampling")
    ap.add_argument("--out", type=Path, default=None, help="output folder (RUN_DIR/figures)")
    args = ap.parse_args(argv)
    try:
        run = sr.load_run(args.run_dir)
        if run.trials.empty:
            raise sr.RunFolderError(f"{args.run_dir}/trials.csv: no trials")
    except sr.RunFolderError as e:
        print(f"uniform_sampling: error: {e}", file=sys.stderr)
        return 2
    text = summarise(run.trials)
    out_dir = args.out or args.run_dir / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "uniform_sampling.md").write_text(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
