"""strm baseline --ompl-log: OMPL's own ompl_benchmark_statistics (Debian's ompl-demos) reads the
log, and its progress table holds cost against time for strm and for each OMPL planner."""
import shutil
import sqlite3
import subprocess

import pytest

from conftest import strm_cli


def statistics_script():
    for name in ("ompl_benchmark_statistics", "ompl_benchmark_statistics.py"):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail("ompl_benchmark_statistics not found: apt-get install ompl-demos "
                "(scripts/setup.sh installs it)")


def test_the_progress_table_is_filled(tmp_path):
    log = tmp_path / "nav2d.log"
    out = strm_cli("baseline", "--scenario", "nav2d", "--seeds", "1", "--variant", "fast",
                   "--planners", "rrtstar,prmstar,trrt", "--budget", "0.4", "--ompl-log", log,
                   "--ompl-runs", "2", cwd=tmp_path).stdout
    db = tmp_path / "nav2d.db"
    p = subprocess.run([statistics_script(), str(log), "-d", str(db)], capture_output=True,
                       text=True, timeout=300, cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    con = sqlite3.connect(db)
    columns = {r[1] for r in con.execute("PRAGMA table_info(progress)")}
    assert {"time", "best_cost"} <= columns, columns
    rows = dict(con.execute(
        "SELECT plannerConfigs.name, count(progress.time) FROM progress "
        "JOIN runs ON progress.runid = runs.id "
        "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name"))
    for planner in ("geometric_strm", "geometric_RRTstar", "geometric_PRMstar"):
        assert rows.get(planner, 0) >= 2, (planner, rows)
        finite = con.execute(
            "SELECT count(*) FROM progress JOIN runs ON progress.runid = runs.id JOIN "
            "plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE plannerConfigs.name = ? "
            "AND progress.best_cost IS NOT NULL", (planner,)).fetchone()[0]
        assert finite >= 1, planner  # a cost, not only inf (stored as NULL)
    # strm's cycles are a progress property too, and the closing note counts what the log holds.
    assert "cycles" in columns
    for planner in ("geometric_strm", "geometric_RRTstar", "geometric_PRMstar"):
        line = next(l for l in out.splitlines() if l.strip().startswith(planner))
        samples = int(line.split("progress")[1].split()[0])
        assert samples == rows[planner], (line, rows)
    # T-RRT (no progress property of its own in OMPL 1.5) has strm's "best cost": its line says
    # so, and whatever samples its runs lasted for are in the table.
    trrt = next(l for l in out.splitlines() if l.strip().startswith("geometric_TRRT"))
    assert "best cost REAL" in trrt
    assert int(trrt.split("progress")[1].split()[0]) == rows.get("geometric_TRRT", 0)
