"""Shared set-up of the Python tests (run by ctest: tests/CMakeLists.txt sets PYTHONPATH to the
build's python/ folder, STRM_BINARY to the strm it built and STRM_SOURCE_DIR to the tree)."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("STRM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
STRM = os.environ.get("STRM_BINARY", str(SOURCE / "build" / "release" / "strm"))
sys.path.insert(0, str(SOURCE / "analysis"))

#: Columns that hold measured wall times: they differ between any two runs, fixed clock or not.
WALL_TIME_COLUMNS = {"update_mean_ms", "update_median_ms", "update_p95_ms", "update_max_ms",
                     "search_mean_ms", "expand_mean_ms", "reevaluate_mean_ms",
                     "initial_roadmap_ms", "learn_ms", "trial_wall_s", "wall_ms", "expand_ms",
                     "reevaluate_ms", "search_ms"}


def strm_cli(*args, cwd=None, check=True):
    """Runs the strm binary; returns the CompletedProcess (text)."""
    p = subprocess.run([STRM, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                       timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"strm {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
    return p


#: A small fixed-clock sweep: two nav2d cases, a small roadmap, and a variant whose searches are
#: sequential (`fast` begins with a parallel search, whose settled counts vary from run to run),
#: so that two sweeps of it write the same rows but for the wall times.
SMALL_SPEC = {"name": "py-small", "scenario": "nav2d", "seeds": [1, 2],
              "variants": [{"name": "serial", "search": "bidijkstra", "validity": "lazy",
                            "backend": "analytic"}],
              "params": {"clock": "fixed", "n0": 400, "max_cycles": 300}}


@pytest.fixture
def small_spec(tmp_path):
    path = tmp_path / "py-small.json"
    path.write_text(json.dumps(SMALL_SPEC))
    return path
