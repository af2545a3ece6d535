"""strm from Python: trials, sweeps, learned task models and results databases.

The functions run the code the ``strm`` command runs (the same parameter table, the same checks,
the same rows), in this process, with the GIL released while C++ runs. Bad input raises
:class:`InputError` whose message is the one line the command prints. docs/python.md documents
every function, argument and return value.

    >>> import strm
    >>> strm.run("nav2d", 100000, variant="fast")["success"]
    True
"""
from __future__ import annotations

import io
import json
import operator
import os
import sqlite3
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from . import _strm

__all__ = ["InputError", "TaskModel", "Trial", "Sweep", "Plan", "SCHEMA_VERSION", "variants",
           "axes", "families", "params", "run", "plan", "learn", "sweep", "db", "load",
           "list_runs"]

#: Raised on bad input; ``str(e)`` is the one line ``strm COMMAND`` prints (a ValueError).
InputError = _strm.InputError
#: A learned task model (strm learn's JSON): ``states``, ``feature_dim``, ``to_json()``,
#: ``save(path)``, ``TaskModel.load(path)``, ``TaskModel.from_json(text)``.
TaskModel = _strm.TaskModel
#: The results schema version of this build (every row's schema_version column).
SCHEMA_VERSION: int = _strm.SCHEMA_VERSION


def variants() -> list[dict]:
    """The named variants (``strm variants``): name, description and one key per policy axis."""
    return _strm.variants()


def axes() -> list[dict]:
    """The policy axes: name and choices [{name, doc}], in a variant's order."""
    return _strm.axes()


def families() -> list[dict]:
    """The scenario families: name, description, default_seeds."""
    return _strm.families()


def params() -> list[dict]:
    """The trial parameters (``strm params``): name (the spec key and keyword argument), flag,
    kind (integer, number, boolean, choice), group (learn, planner, executor, scenario), unit,
    doc, range, family ("" for every family), choices (choice only) and defaults {family: value}."""
    return _strm.params()


_AXES = None


def _axis_names() -> set[str]:
    global _AXES
    if _AXES is None:
        _AXES = {a["name"] for a in _strm.axes()}
    return _AXES


def _param_table() -> dict[str, dict]:
    return {p["name"]: p for p in _strm.params()}


def _text(value: Any) -> str:
    if isinstance(value, bool):
        return "on" if value else "off"
    return str(value)


def _trial_argv(command: str, scenario: str, seed: int, variant: str, demo_seed: int | None,
                model: Any, overrides: Mapping[str, Any], tmp: list[str]) -> list[str]:
    """The command-line arguments of a trial; keyword arguments are parameters (by spec name) or
    policy-axis overrides. A TaskModel is handed over as a temporary file (``--model``)."""
    try:
        if isinstance(seed, bool):
            raise TypeError
        seed = operator.index(seed)  # int, numpy integers
    except TypeError:
        raise InputError(f"strm {command}: seed must be an integer, got {seed!r}") from None
    argv = ["--scenario", str(scenario), "--seed", str(seed), "--variant", str(variant)]
    if demo_seed is not None:
        argv += ["--demo-seed", str(demo_seed)]
    if model is not None:
        if isinstance(model, TaskModel):
            fd, path = tempfile.mkstemp(prefix="strm-model-", suffix=".json")
            with os.fdopen(fd, "w") as f:
                f.write(model.to_json())
            tmp.append(path)
            model = path
        argv += ["--model", os.fspath(model)]
    table = _param_table()
    for key, value in overrides.items():
        if key in table:
            argv += [table[key]["flag"], _text(value)]
        elif key in _axis_names():
            argv += ["--" + key, _text(value)]
        else:
            raise InputError(f"strm {command}: unknown parameter '{key}' (strm.params() lists "
                             f"the parameters, strm.axes() the policy axes)")
    return argv


def _frame(csv_text: str):
    import pandas as pd
    return pd.read_csv(io.StringIO(csv_text)) if csv_text else None


class Trial(dict):
    """One trial: the dict ``strm run --json`` prints (its keys, its values), and

    - ``cycles``: a pandas DataFrame, the trial's cycles.csv rows (one per replanning cycle);
    - ``trace``: a pandas DataFrame, the executed trajectory (``strm run --trace``'s columns:
      time_s, step, q0.., p0.., a<l>_<i>).
    """

    cycles: Any = None
    trace: Any = None


def run(scenario: str = "nav2d", seed: int = 1, variant: str = "full", *,
        demo_seed: int | None = None, model: TaskModel | str | os.PathLike | None = None,
        cycles: bool = True, trace: bool = True, **params: Any) -> Trial:
    """One closed-loop trial, as ``strm run --scenario SCENARIO --seed SEED --variant VARIANT``.

    ``params`` are trial parameters by spec name (``n0=600``, ``clock="fixed"``,
    ``guide_vertices=True``; strm.params() lists them) or policy-axis overrides
    (``search="dijkstra"``). ``model``: a TaskModel or a model file instead of learning one from
    the family's demonstrator (seed ``demo_seed``, default 0). ``cycles`` / ``trace``: build those
    DataFrames (False leaves the attribute None). Returns a Trial (a dict equal to
    ``strm run --json``'s object, with .cycles and .trace)."""
    tmp: list[str] = []
    try:
        argv = _trial_argv("run", scenario, seed, variant, demo_seed, model, params, tmp)
        text, cycles_csv, trace_csv = _strm.run(argv, cycles, trace)
    finally:
        for p in tmp:
            os.unlink(p)
    t = Trial(json.loads(text))
    t.cycles = _frame(cycles_csv) if cycles else None
    t.trace = _frame(trace_csv) if trace else None
    return t


@dataclass
class Plan:
    """One cycle of strm's planner on a trial's initial query (strm baseline's strm side)."""

    found: bool
    cost: float             #: as strm's search reports it
    objective_cost: float   #: the learned cost of its path (the baselines' objective)
    time_s: float           #: cumulative wall time (roadmap build and every cycle so far)
    initialize_s: float     #: wall time of the initial roadmap
    search_s: float         #: wall time of this cycle (expand + search)
    roadmap_vertices: int
    path: Any = field(repr=False, default=None)  #: numpy array, one row (q0.., step) per point


def plan(scenario: str = "nav2d", seed: int = 1, variant: str = "full", *, budget: float = 0.0,
         demo_seed: int | None = None, model: TaskModel | str | os.PathLike | None = None,
         **params: Any) -> list[Plan]:
    """strm's planner on the initial query of test case SEED (start at task step 0, landmarks
    where they start): the roadmap build and first search exactly as a trial's first cycle, then
    further cycles from the same state (each adds K samples and searches again) until ``budget``
    seconds of wall time are spent (0: the first cycle only). Arguments as run(). Returns one Plan
    per cycle, the first first; ``next(p for p in plans if p.found)`` is the first plan found."""
    import numpy as np
    tmp: list[str] = []
    try:
        argv = _trial_argv("plan", scenario, seed, variant, demo_seed, model, params, tmp)
        raw = _strm.plan(argv, float(budget))
    finally:
        for p in tmp:
            os.unlink(p)
    return [Plan(found=r["found"], cost=r["cost"], objective_cost=r["objective_cost"],
                 time_s=r["time_s"], initialize_s=r["initialize_s"], search_s=r["search_s"],
                 roadmap_vertices=r["roadmap_vertices"],
                 path=np.array(r["path"], dtype=float).reshape(len(r["path"]), -1))
            for r in raw]


def learn(demonstrations: str | os.PathLike | Mapping, *, demo_seed: int = 0,
          report: bool = False, **params: Any):
    """Learns a task model (``strm learn``): ``demonstrations`` is a family name ("nav2d",
    "baxter": its demonstrator, seed ``demo_seed``, with the family's learning settings), a
    strm-demos JSON file, or such a document as a dict. ``params``: the learning parameters
    (group "learn" in strm.params(): states, shrinkage, ...). Returns a TaskModel, or
    (TaskModel, report dict: iterations, converged, log_likelihood, mean_durations,
    demonstrations) when ``report``."""
    table = _param_table()
    overrides = []
    for key, value in params.items():
        if key not in table or table[key]["group"] != "learn":
            raise InputError(f"strm learn: unknown learning parameter '{key}' (the params() "
                             f"whose group is \"learn\")")
        overrides.append((key, _text(value)))
    if isinstance(demonstrations, Mapping):
        source, what = "json", json.dumps(demonstrations)
    elif isinstance(demonstrations, str) and demonstrations in {f["name"] for f in families()}:
        source, what = "family", demonstrations
    else:
        source, what = "file", os.fspath(demonstrations)
    model, rep = _strm.learn(source, what, int(demo_seed), overrides)
    return (model, rep) if report else model


@dataclass
class Sweep:
    """A sweep's run folder, loaded: ``trials`` and ``cycles`` (pandas DataFrames, the rows of
    trials.csv and cycles.csv), ``folder`` and ``report`` (trials_total, trials_skipped,
    trials_run, stopped_by: "", "SIGINT", "SIGTERM" or "callback")."""

    folder: str
    trials: Any
    cycles: Any
    report: dict


def sweep(spec: str | os.PathLike | Mapping, *, output: str | os.PathLike | None = None,
          jobs: int = 1, max_trials: int | None = None, shard: str | None = None,
          progress: bool | Callable[[dict], Any] = False) -> Sweep:
    """Runs an experiment spec (a spec file, or the spec as a dict) into its run folder, as
    ``strm sweep`` does: the same rows, resumable, refusing a folder of another spec or build.

    ``output``: the run folder (default: the spec's output field); ``jobs``: worker processes;
    ``max_trials``: stop after that many new trials; ``shard``: "I/N". ``progress``: True prints
    the CLI's progress lines on stderr; a callable is called after each trial with a dict (done,
    total, run_now, successes_now, trial, success, failure_reason, update_mean_ms) and may return
    False to stop after the trial(s) in progress. Ctrl-C (in the main thread) stops after the
    trial in progress, as in the CLI (a second one drops it and ends the process), and then raises
    KeyboardInterrupt; the folder resumes on the next call. Returns a Sweep."""
    if isinstance(spec, Mapping):
        text, is_path = json.dumps(spec), False
    else:
        text, is_path = os.fspath(spec), True
    callback = None
    if callable(progress):
        def callback(d: dict) -> bool:
            return progress(d) is not False
    main = threading.current_thread() is threading.main_thread()
    rep = _strm.sweep(text, is_path, os.fspath(output) if output is not None else "", int(jobs),
                      -1 if max_trials is None else int(max_trials), shard or "",
                      progress is True, callback, main)
    if rep["stopped_by"] in ("SIGINT", "SIGTERM"):
        raise KeyboardInterrupt(
            f"strm.sweep: stopped by {rep['stopped_by']}: {rep['trials_run']} trials run now, "
            f"{rep['trials_run'] + rep['trials_skipped']} of {rep['trials_total']} done in "
            f"{rep['folder']}; call strm.sweep again to resume")
    trials, cycles_ = _read_folder(Path(rep["folder"]))
    return Sweep(folder=rep["folder"], trials=trials, cycles=cycles_, report=rep)


def db(out: str | os.PathLike, folders: str | os.PathLike | Iterable[str | os.PathLike]) -> list[dict]:
    """Adds run folders to the SQLite database ``out`` (``strm db OUT FOLDER...``): appends,
    refuses a folder already in it, adds nothing on any error. Returns per folder
    {folder, run_id, trials, cycles}."""
    if isinstance(folders, (str, os.PathLike)):
        folders = [folders]
    return _strm.db(os.fspath(out), [os.fspath(f) for f in folders])


def _read_folder(path: Path):
    import pandas as pd
    trials = pd.read_csv(path / "trials.csv")
    cycles_path = path / "cycles.csv"
    if not cycles_path.is_file() and (path / "cycles.csv.gz").is_file():
        cycles_path = path / "cycles.csv.gz"
    return trials, pd.read_csv(cycles_path)


def _is_database(path: Path) -> bool:
    if not path.is_file():
        return False
    with open(path, "rb") as f:
        return f.read(16) == b"SQLite format 3\x00"


def list_runs(database: str | os.PathLike):
    """The runs table of a results database (one row per folder: run_id, folder, name, scenario,
    shard, schema_version, trials, cycles, imported, fingerprint, meta_json, ...)."""
    import pandas as pd
    con = sqlite3.connect(f"file:{os.fspath(database)}?mode=ro", uri=True)
    try:
        return pd.read_sql_query("SELECT * FROM runs ORDER BY run_id", con)
    finally:
        con.close()


def load(path: str | os.PathLike, run: int | str | None = None):
    """The trials and cycles of a run folder or of a results database, as two pandas DataFrames.
    In a database ``run`` picks one folder (run_id or spec name); without it every run comes back,
    with a run_id column. The columns are each folder's own (its CSV headers)."""
    import pandas as pd
    p = Path(path)
    if not _is_database(p):
        if not p.is_dir():
            raise InputError(f"strm load: {p}: neither a run folder nor a results database")
        return _read_folder(p)
    con = sqlite3.connect(f"file:{p}?mode=ro", uri=True)
    try:
        runs = con.execute("SELECT run_id, name, trials_columns, cycles_columns FROM runs "
                           "ORDER BY run_id").fetchall()
        if run is not None:
            runs = [r for r in runs if r[0] == run or r[1] == run]
            if not runs:
                raise InputError(f"strm load: {p}: no run {run!r}")
        out = []
        for table, cols_at in (("trials", 2), ("cycles", 3)):
            frames = []
            for r in runs:
                cols = ", ".join(f'"{c}"' for c in r[cols_at].split(",") if c)
                df = pd.read_sql_query(f'SELECT {cols} FROM "{table}" WHERE run_id = ? '
                                       f"ORDER BY rowid", con, params=(r[0],))
                if run is None:
                    df.insert(0, "run_id", r[0])
                frames.append(df)
            out.append(pd.concat(frames, ignore_index=True) if frames else pd.DataFrame())
        return out[0], out[1]
    finally:
        con.close()
