#!/usr/bin/python3
"""The overhead of strm.sweep against `strm sweep`: the same fixed-clock spec, each run into a
fresh folder, alternating, REPEAT times each; prints every wall time and the ratio of the medians.
A measurement, not a test (docs/python.md reports what it printed).

usage: PYTHONPATH=build/release/python /usr/bin/python3 tests/python/measure_sweep_overhead.py \
           STRM_BINARY [SPEC.json] [--repeat 3] [--jobs 1]
"""
import argparse
import json
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import strm

#: Six nav2d cases, fixed clock, a sequential search (one core a trial: less noise from the machine).
DEFAULT_SPEC = {"name": "overhead", "scenario": "nav2d", "seeds": {"first": 1, "count": 6},
                "variants": [{"name": "serial", "search": "bidijkstra", "validity": "lazy",
                              "backend": "analytic"}], "params": {"clock": "fixed"}}

parser = argparse.ArgumentParser()
parser.add_argument("strm_binary")
parser.add_argument("spec", nargs="?")
parser.add_argument("--repeat", type=int, default=3)
parser.add_argument("--jobs", type=int, default=1)
args = parser.parse_args()

with tempfile.TemporaryDirectory() as tmp:
    spec = Path(args.spec) if args.spec else Path(tmp) / "overhead.json"
    if not args.spec:
        spec.write_text(json.dumps(DEFAULT_SPEC))
    cli, py = [], []
    for i in range(args.repeat):
        t0 = time.monotonic()
        subprocess.run([args.strm_binary, "sweep", str(spec), "--output", f"{tmp}/cli{i}",
                        "--quiet", "--jobs", str(args.jobs)], check=True, capture_output=True)
        cli.append(time.monotonic() - t0)
        t0 = time.monotonic()
        strm.sweep(spec, output=f"{tmp}/py{i}", jobs=args.jobs)
        py.append(time.monotonic() - t0)
    print("strm sweep  s:", " ".join(f"{t:.2f}" for t in cli))
    print("strm.sweep  s:", " ".join(f"{t:.2f}" for t in py))
    print(f"median ratio strm.sweep / strm sweep: {statistics.median(py) / statistics.median(cli):.3f}")
