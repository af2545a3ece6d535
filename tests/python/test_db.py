"""strm db: a run folder into a SQLite database and back, appends, refusals, cycles.csv.gz."""
import gzip
import shutil
import sqlite3

import pandas as pd
import pytest

import strm
import strm_results as sr
from conftest import SMALL_SPEC, strm_cli


@pytest.fixture
def folder(tmp_path, small_spec):
    strm_cli("sweep", small_spec, "--output", tmp_path / "run", "--quiet")
    return tmp_path / "run"


def test_a_run_folder_round_trips(tmp_path, folder):
    db = tmp_path / "r.sqlite"
    out = strm_cli("db", db, folder).stdout
    assert "run 1, 2 trials" in out
    a, b = sr.load_run(folder), sr.load_run(db)
    pd.testing.assert_frame_equal(a.trials, b.trials, check_exact=True)
    pd.testing.assert_frame_equal(a.cycles, b.cycles, check_exact=True)
    assert a.meta == b.meta
    # strm.load reads both as well; the database's runs table keeps meta.json and the fingerprint.
    t1, c1 = strm.load(folder)
    t2, c2 = strm.load(db, run=1)
    pd.testing.assert_frame_equal(t1, t2, check_dtype=False)
    assert len(c1) == len(c2)
    runs = strm.list_runs(db)
    assert list(runs["name"]) == ["py-small"] and runs["fingerprint"][0].startswith("{")
    assert (folder / "meta.json").read_text() == runs["meta_json"][0]


def test_appends_and_refuses_a_folder_already_in_it(tmp_path, folder, small_spec):
    db = tmp_path / "r.sqlite"
    strm_cli("db", db, folder)
    strm_cli("sweep", small_spec, "--output", tmp_path / "second", "--quiet")
    strm_cli("db", db, tmp_path / "second")
    assert list(strm.list_runs(db)["run_id"]) == [1, 2]
    both = sr.load_run(db)
    assert list(both.trials["run_id"]) == [1, 1, 2, 2]
    size = db.stat().st_size
    p = strm_cli("db", db, folder, check=False)
    assert p.returncode == 2 and p.stderr.count("\n") == 1
    assert "already in" in p.stderr
    assert db.stat().st_size == size and len(strm.list_runs(db)) == 2
    with pytest.raises(strm.InputError, match="already in"):
        strm.db(db, folder)


def test_a_gzipped_cycles_file_is_read(tmp_path, folder):
    gz = tmp_path / "gz"
    shutil.copytree(folder, gz)
    with open(gz / "cycles.csv", "rb") as src, gzip.open(gz / "cycles.csv.gz", "wb") as dst:
        shutil.copyfileobj(src, dst)
    (gz / "cycles.csv").unlink()
    strm_cli("db", tmp_path / "plain.sqlite", folder)
    strm_cli("db", tmp_path / "gz.sqlite", gz)
    pd.testing.assert_frame_equal(sr.load_run(tmp_path / "plain.sqlite").cycles,
                                  sr.load_run(tmp_path / "gz.sqlite").cycles, check_exact=True)


def test_columns_come_from_each_header(tmp_path, folder):
    """A folder of a later schema with one more column goes in beside this one's: the new column
    is NULL in the older rows."""
    later = tmp_path / "later"
    shutil.copytree(folder, later)
    trials = (later / "trials.csv").read_text().splitlines()
    trials = [trials[0] + ",extra_column"] + [row + ",7.5" for row in trials[1:]]
    (later / "trials.csv").write_text("\n".join(trials) + "\n")
    meta = (later / "meta.json").read_text().replace('"date":', '"copied": 1, "date":', 1)
    (later / "meta.json").write_text(meta)
    db = tmp_path / "r.sqlite"
    strm_cli("db", db, folder, later)
    con = sqlite3.connect(db)
    values = [r[0] for r in con.execute("SELECT extra_column FROM trials ORDER BY rowid")]
    assert values == [None, None, 7.5, 7.5]
    t, _ = strm.load(db, run=2)
    assert list(t["extra_column"]) == [7.5, 7.5]
    t, _ = strm.load(db, run=1)
    assert "extra_column" not in t.columns


def test_the_plotting_script_draws_from_a_database(tmp_path, folder):
    import subprocess
    import sys
    from conftest import SOURCE
    db = tmp_path / "r.sqlite"
    strm_cli("db", db, folder)
    p = subprocess.run([sys.executable, str(SOURCE / "analysis" / "plot_run.py"), str(db),
                        "--run", "py-small"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    tables = (tmp_path / "r-figures" / "tables.md").read_text()
    assert "serial" in tables
