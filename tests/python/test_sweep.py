"""strm.sweep: the rows `strm sweep` writes, its progress callback, and Ctrl-C as in the CLI."""
import os
import signal

import pandas as pd
import pytest

import strm
from conftest import SMALL_SPEC, WALL_TIME_COLUMNS, strm_cli


def _without_wall_times(df):
    return df.drop(columns=[c for c in df.columns if c in WALL_TIME_COLUMNS])


def test_sweep_writes_the_rows_of_strm_sweep(tmp_path, small_spec):
    seen = []
    result = strm.sweep(small_spec, output=tmp_path / "py", progress=seen.append)
    assert result.report["trials_run"] == 2 and result.report["stopped_by"] == ""
    # The DataFrames are the folder's rows.
    pd.testing.assert_frame_equal(result.trials, pd.read_csv(tmp_path / "py" / "trials.csv"))
    pd.testing.assert_frame_equal(result.cycles, pd.read_csv(tmp_path / "py" / "cycles.csv"))
    # And the rows the CLI writes for the same spec (a fixed clock: all but the wall times).
    strm_cli("sweep", small_spec, "--output", tmp_path / "cli", "--quiet")
    for name in ("trials.csv", "cycles.csv"):
        pd.testing.assert_frame_equal(_without_wall_times(pd.read_csv(tmp_path / "py" / name)),
                                      _without_wall_times(pd.read_csv(tmp_path / "cli" / name)))
    assert [d["done"] for d in seen] == [1, 2] and all(d["total"] == 2 for d in seen)
    assert seen[0]["trial"].startswith("serial seed 1")
    # A dict spec runs the same grid.
    again = strm.sweep(dict(SMALL_SPEC, output=str(tmp_path / "dict")))
    assert len(again.trials) == 2 and again.folder == str(tmp_path / "dict")


def test_the_callback_can_stop_and_the_sweep_resumes(tmp_path, small_spec):
    out = tmp_path / "run"
    first = strm.sweep(small_spec, output=out, progress=lambda d: False)
    assert first.report["stopped_by"] == "callback" and first.report["trials_run"] == 1
    second = strm.sweep(small_spec, output=out)
    assert second.report["trials_skipped"] == 1 and second.report["trials_run"] == 1
    assert len(second.trials) == 2


def test_an_exception_in_the_callback_propagates_after_the_trial_is_written(tmp_path, small_spec):
    def boom(d):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        strm.sweep(small_spec, output=tmp_path / "run", progress=boom)
    assert len(pd.read_csv(tmp_path / "run" / "trials.csv")) == 1


def test_ctrl_c_stops_after_the_trial_in_progress(tmp_path, small_spec):
    def interrupt(d):
        os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C would, while the sweep runs

    before = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt, match="stopped by SIGINT"):
        strm.sweep(small_spec, output=tmp_path / "run", progress=interrupt)
    assert signal.getsignal(signal.SIGINT) is before  # Python's handler is back
    assert len(pd.read_csv(tmp_path / "run" / "trials.csv")) == 1
    resumed = strm.sweep(small_spec, output=tmp_path / "run")
    assert resumed.report["trials_skipped"] == 1 and len(resumed.trials) == 2


def test_jobs_and_bad_input(tmp_path, small_spec):
    two = strm.sweep(small_spec, output=tmp_path / "j2", jobs=2)
    one = strm.sweep(small_spec, output=tmp_path / "j1")
    pd.testing.assert_frame_equal(_without_wall_times(two.trials), _without_wall_times(one.trials))
    with pytest.raises(strm.InputError, match="^strm sweep: --jobs must be at least 1$"):
        strm.sweep(small_spec, output=tmp_path / "bad", jobs=0)
    with pytest.raises(strm.InputError, match="unknown variant 'fastest'"):
        strm.sweep(dict(SMALL_SPEC, variants=["fastest"]), output=tmp_path / "bad")
    p = strm_cli("sweep", tmp_path / "missing.json", check=False)
    with pytest.raises(strm.InputError) as e:
        strm.sweep(tmp_path / "missing.json")
    assert str(e.value) == p.stderr.strip()
