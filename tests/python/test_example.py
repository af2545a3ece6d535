"""docs/examples/fig9_from_python.py runs as documented and draws its chart."""
import os
import subprocess
import sys

from conftest import SOURCE


def test_the_notebook_sized_example(tmp_path):
    out = tmp_path / "fig9"
    p = subprocess.run([sys.executable, str(SOURCE / "docs" / "examples" / "fig9_from_python.py"),
                        "--seeds", "1", "--max-cycles", "60", "--jobs", "2", "--out", str(out)],
                       capture_output=True, text=True, timeout=900, env=dict(os.environ))
    assert p.returncode == 0, p.stdout + p.stderr
    assert (out / "fig9.png").stat().st_size > 10000
    assert (out / "results.sqlite").is_file() and (out / "run" / "trials.csv").is_file()
    assert p.stdout.count("[") >= 5  # a progress line per trial
    assert "no-replanning" in p.stdout
