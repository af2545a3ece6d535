"""Loading, checking and aggregating strm run folders (docs/design.md §9, results/README.md).

A run folder holds trials.csv (a row per trial), cycles.csv (a row per replanning cycle),
summary.md and meta.json. The column names are fixed by experiments/schema.hpp; this module
knows which schema version it understands and which columns it needs, and refuses anything
else with a one-line error (RunFolderError; command-line tools turn it into exit code 2).

A results database (`strm db OUT.sqlite RUN_FOLDER...`) is read as a folder is: load_run and
load_trials take either, and give the same rows (the database keeps each folder's own columns).

Also here: the paper's numbers (Bowen & Alterovitz, IROS 2014, §V and Fig. 9) as data, the
per-variant aggregation and a small Markdown table writer. Only pandas (and its numpy) is needed.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np
import pandas as pd

# ---------------------------------------------------------------------------------------------
# Schema

#: The schema version (experiments/schema.hpp, kSchemaVersion) this module was written for.
SCHEMA_VERSION = 5

#: Columns of trials.csv the analysis reads. Kept in the order of kTrialColumns.
TRIAL_COLUMNS: tuple[str, ...] = (
    "schema_version", "variant", "scenario", "seed",
    "success", "failure_reason", "end", "pauses",
    "cycles", "no_plan_cycles", "update_mean_ms", "update_median_ms",
    "update_p95_ms", "update_max_ms", "search_mean_ms", "expand_mean_ms",
    "reevaluate_mean_ms", "settled_mean", "relaxed_mean", "cost_evaluations_mean",
    "sim_time_s", "roadmap_vertices", "roadmap_edges", "first_plan_cost",
    "last_plan_cost", "landmarks_moved", "reading_changes", "homotopy_changed", "left_start", "search", "sampling",
    "view", "loop", "collision", "validity", "backend", "prediction", "revalidation", "n0",
    "k", "eps", "connection", "connect_k", "states", "deadline_ms",
    "clock", "fixed_period_ms", "slowdown", "time_cap_s", "initial_roadmap_ms",
    "learn_ms", "trial_wall_s", "landmark_motion", "landmark_speed", "reading_period_ms",
    "sensor_noise", "occlusion_rate", "occlusion_s", "moving_obstacles", "obstacle_motion",
    "obstacle_speed", "moving_clearance_m", "obstacle_checks_mean", "model",
)

#: Columns of cycles.csv the analysis reads. Kept in the order of kCycleColumns.
CYCLE_COLUMNS: tuple[str, ...] = (
    "schema_version", "variant", "scenario", "seed", "n0", "slowdown",
    "cycle", "sim_time_s", "wall_ms", "expand_ms",
    "reevaluate_ms", "search_ms", "settled", "relaxed",
    "cost_evaluations", "roadmap_vertices", "roadmap_edges", "found",
    "plan_cost", "deadline_missed", "step", "landmarks_moved", "reading_changed",
    "edges_invalidated", "obstacle_checks",
)

#: Text columns; everything else is numeric.
_TRIAL_TEXT = {"variant", "scenario", "failure_reason", "end", "search", "sampling", "view",
               "loop", "collision", "validity", "backend", "clock", "connection", "prediction",
               "landmark_motion", "revalidation", "obstacle_motion", "model"}
_CYCLE_TEXT = {"variant", "scenario"}

#: Columns added in schema version 2, with the value every version-1 row implies.
_ADDED_IN_2 = {"validity": "eager", "backend": "reference"}
#: Columns added in schema version 3 (trials.csv; slowdown in cycles.csv too), with the value every
#: version-2 row implies: homotopy_changed and left_start were not recorded (empty; older nav2d
#: runs also used the clear-loop obstacle placement, see meta.json); the clock was real or fixed,
#: so slowdown 1; the radius connection rule.
_ADDED_IN_3 = {"homotopy_changed": "", "left_start": "", "connection": "radius", "connect_k": "15",
               "slowdown": "1"}

#: Columns added in schema version 4, with the value every version-3 row implies: landmarks moved
#: only by the scripted jump, read exactly at every cycle and planned for as read, and no obstacle
#: moved (so nothing was revalidated and no clearance to a moving one measured). How many cycles'
#: readings changed was not recorded (empty).
_ADDED_IN_4 = {"prediction": "none", "reading_changes": "", "landmark_motion": "jump",
               "landmark_speed": "0.2", "reading_period_ms": "0", "sensor_noise": "0",
               "occlusion_rate": "0", "occlusion_s": "0.5", "reading_changed": "",
               "revalidation": "static", "moving_obstacles": "0",
               "obstacle_motion": "constant-velocity", "obstacle_speed": "0.3",
               "moving_clearance_m": "inf", "obstacle_checks_mean": "0",
               "edges_invalidated": "0", "obstacle_checks": "0"}

#: Columns added in schema version 5, with the value every version-4 row implies: the paper's HMM
#: was the only task model.
_ADDED_IN_5 = {"model": "hmm"}

#: Deadline used when a run folder does not say (the paper's 250 ms update deadline).
DEFAULT_DEADLINE_MS = 250.0


class RunFolderError(Exception):
    """A run folder that cannot be analysed; the message is a single line."""


@dataclass
class Run:
    """A loaded run folder."""

    path: Path
    trials: pd.DataFrame
    cycles: pd.DataFrame
    meta: dict
    summary: str

    @property
    def scenarios(self) -> list[str]:
        """Scenario families present, in a stable order (nav2d first, then baxter, then others)."""
        present = set(self.trials["scenario"]) | set(self.cycles["scenario"])
        return sorted(present, key=lambda s: (SCENARIO_ORDER.index(s)
                                              if s in SCENARIO_ORDER else len(SCENARIO_ORDER), s))


def _read_csv(path: Path, columns: Sequence[str], text: set[str]) -> pd.DataFrame:
    if not path.is_file():
        raise RunFolderError(f"{path}: file not found")
    try:
        # keep_default_na=False: an empty failure_reason is an empty string, not NaN.
        df = pd.read_csv(path, dtype=str, keep_default_na=False)
    except pd.errors.EmptyDataError:
        raise RunFolderError(f"{path}: empty file (no header line)") from None
    except (pd.errors.ParserError, UnicodeDecodeError) as e:
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise RunFolderError(f"{path}: cannot parse CSV: {first}") from None
    return _checked(df, path, columns, text)


def _checked(df: pd.DataFrame, path: Path | str, columns: Sequence[str],
             text: set[str]) -> pd.DataFrame:
    """A frame of text cells (as read from a CSV file) checked and converted: older schema
    versions upgraded, the needed columns present, numbers where numbers belong."""
    # Older folders are read as the current version, each added column taking the value the
    # older rows imply. Version 1 had no validity/backend columns: every planner then was eager
    # and used the reference checker; version 2 had no scaled clock nor connection rule.
    for old, added in (("1", _ADDED_IN_2), ("2", _ADDED_IN_3), ("3", _ADDED_IN_4), ("4", _ADDED_IN_5)):
        if "schema_version" in df.columns and set(df["schema_version"]) == {old}:
            for c, v in added.items():
                if c in columns and c not in df.columns:
                    df[c] = v
            df["schema_version"] = str(int(old) + 1)
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise RunFolderError(f"{path}: missing column(s): {', '.join(missing)}")
    versions = sorted(set(df["schema_version"]))
    if versions and versions != [str(SCHEMA_VERSION)]:
        raise RunFolderError(f"{path}: schema_version {', '.join(versions)} but this analysis "
                             f"understands only {SCHEMA_VERSION} (see results/README.md)")
    for c in df.columns:
        if c in text or c not in columns:
            continue
        # "inf" (no plan) parses to float inf; empty cells become NaN.
        converted = pd.to_numeric(df[c], errors="coerce")
        bad = df[c][converted.isna() & (df[c] != "") & ~df[c].str.lower().isin(["nan"])]
        if len(bad):
            raise RunFolderError(f"{path}: column {c}: not a number: {bad.iloc[0]!r} "
                                 f"(row {bad.index[0] + 2})")
        df[c] = converted
    return df


# ---------------------------------------------------------------------------------------------
# Results databases (strm db)

_SQLITE_MAGIC = b"SQLite format 3\x00"


def is_database(path: str | Path) -> bool:
    """True when `path` is a SQLite file (what `strm db` writes)."""
    p = Path(path)
    if not p.is_file():
        return False
    with open(p, "rb") as f:
        return f.read(len(_SQLITE_MAGIC)) == _SQLITE_MAGIC


def _connect(path: Path):
    import sqlite3
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        names = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as e:
        con.close()
        raise RunFolderError(f"{path}: not a readable SQLite database ({e})") from None
    if not {"runs", "trials", "cycles"} <= names:
        con.close()
        raise RunFolderError(f"{path}: not a strm results database (strm db writes one): no "
                             f"{', '.join(sorted({'runs', 'trials', 'cycles'} - names))} table")
    return con


def list_runs(db: str | Path) -> pd.DataFrame:
    """The runs table of a results database: one row per imported folder (run_id, folder, name,
    scenario, shard, schema_version, trials, cycles, imported, fingerprint, meta_json, ...)."""
    path = Path(db)
    con = _connect(path)
    try:
        return pd.read_sql_query("SELECT * FROM runs ORDER BY run_id", con)
    finally:
        con.close()


def _cell_text(v) -> str:
    """A database value as the CSV cell it was: NULL empty, floats in shortest round-trip form."""
    if v is None:
        return ""
    if isinstance(v, float):
        if math.isnan(v):
            return ""
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    return str(v)


def _runs_of(con, path: Path, run: int | str | None) -> list[tuple]:
    rows = con.execute("SELECT run_id, name, meta_json, trials_columns, cycles_columns FROM runs "
                       "ORDER BY run_id").fetchall()
    if run is None:
        chosen = rows
    else:
        chosen = [r for r in rows if r[0] == run or r[1] == run or str(r[0]) == str(run)]
        if not chosen:
            raise RunFolderError(f"{path}: no run {run!r} (its runs: "
                                 f"{', '.join(f'{r[0]} {r[1]}' for r in rows) or 'none'})")
    if not chosen:
        raise RunFolderError(f"{path}: holds no run")
    return chosen


def _db_table(con, path: Path, table: str, runs: list[tuple], column_field: int,
              columns: Sequence[str], text: set[str]) -> pd.DataFrame:
    frames = []
    for r in runs:
        names = [c for c in r[column_field].split(",") if c]
        select = ", ".join(f'"{c}"' for c in names)
        cur = con.execute(f'SELECT {select} FROM "{table}" WHERE run_id = ? ORDER BY rowid',
                          (r[0],))
        data = [[_cell_text(v) for v in row] for row in cur]
        df = pd.DataFrame(data, columns=names, dtype=str)
        frames.append(_checked(df, f"{path} run {r[0]} {table}", columns, text))
    out = pd.concat(frames, ignore_index=True) if len(frames) > 1 else frames[0]
    if len(runs) > 1:
        out.insert(0, "run_id", np.repeat([r[0] for r in runs], [len(f) for f in frames]))
    return out


def _load_db(path: Path, run: int | str | None, with_cycles: bool) -> Run:
    con = _connect(path)
    try:
        runs = _runs_of(con, path, run)
        trials = _db_table(con, path, "trials", runs, 3, TRIAL_COLUMNS, _TRIAL_TEXT)
        cycles = (_db_table(con, path, "cycles", runs, 4, CYCLE_COLUMNS, _CYCLE_TEXT)
                  if with_cycles else pd.DataFrame(columns=list(CYCLE_COLUMNS)))
    finally:
        con.close()
    metas = [json.loads(r[2]) for r in runs]
    meta = metas[0] if len(metas) == 1 else {**metas[0], "runs": metas}
    return Run(path=path, trials=trials, cycles=cycles, meta=meta, summary="")


# ---------------------------------------------------------------------------------------------
# Loading

def load_run(run_dir: str | Path, run: int | str | None = None) -> Run:
    """Loads and checks a run folder, or a results database (`strm db`): there `run` picks one
    imported folder by run_id or spec name; without it every run's rows come back, with a run_id
    column first when there are several (meta is then the first run's, with "runs": every run's
    meta.json). Raises RunFolderError with a one-line message."""
    path = Path(run_dir)
    if is_database(path):
        return _load_db(path, run, with_cycles=True)
    if not path.is_dir():
        raise RunFolderError(f"{path}: not a directory (nor a strm results database)")
    trials = _read_csv(path / "trials.csv", TRIAL_COLUMNS, _TRIAL_TEXT)
    # A committed reference folder may hold its (large) cycles.csv gzipped; pandas reads either.
    cycles_path = path / "cycles.csv"
    if not cycles_path.is_file() and (path / "cycles.csv.gz").is_file():
        cycles_path = path / "cycles.csv.gz"
    cycles = _read_csv(cycles_path, CYCLE_COLUMNS, _CYCLE_TEXT)
    meta: dict = {}
    meta_path = path / "meta.json"
    if meta_path.is_file():
        try:
            meta = json.loads(meta_path.read_text())
        except json.JSONDecodeError as e:
            raise RunFolderError(f"{meta_path}: invalid JSON: {e.msg} at line {e.lineno}") from None
    summary_path = path / "summary.md"
    summary = summary_path.read_text() if summary_path.is_file() else ""
    return Run(path=path, trials=trials, cycles=cycles, meta=meta, summary=summary)


def load_trials(run_dir: str | Path, run: int | str | None = None) -> pd.DataFrame:
    """trials.csv of a run folder (or the trials of a results database, `run` as in load_run),
    checked as load_run checks it, without reading cycles (a reference folder's per-cycle data is
    most of its size). Raises RunFolderError."""
    path = Path(run_dir)
    if is_database(path):
        return _load_db(path, run, with_cycles=False).trials
    if not path.is_dir():
        raise RunFolderError(f"{path}: not a directory (nor a strm results database)")
    return _read_csv(path / "trials.csv", TRIAL_COLUMNS, _TRIAL_TEXT)


# ---------------------------------------------------------------------------------------------
# Variants and the paper's numbers

#: Display order of variants; variants not listed follow alphabetically.
VARIANT_ORDER = ("full", "no-bidirectional", "no-obstacle-avoidance", "no-biased-sampling",
                 "no-replanning", "no-temporal-roadmap", "tensor", "full-astar")

#: Human-readable names (the paper's wording where Fig. 9 has the row).
VARIANT_LABELS = {
    "full": "Full method",
    "no-bidirectional": "No bidirectional search",
    "no-obstacle-avoidance": "No obstacle avoidance",
    "no-biased-sampling": "No biased sampling",
    "no-replanning": "No replanning",
    "no-temporal-roadmap": "No temporal roadmap",
    "tensor": "Tensor product view",
    "full-astar": "Full, bidirectional A*",
}

SCENARIO_ORDER = ("nav2d", "baxter")
SCENARIO_LABELS = {"nav2d": "2D navigation (nav2d)", "baxter": "Powder transfer (baxter)"}


def variant_sort_key(name: str) -> tuple[int, str]:
    return (VARIANT_ORDER.index(name) if name in VARIANT_ORDER else len(VARIANT_ORDER), name)


def order_variants(names: Iterable[str]) -> list[str]:
    return sorted(set(names), key=variant_sort_key)


def variant_label(name: str) -> str:
    return VARIANT_LABELS.get(name, name)


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's results. None where the paper reports no value ("–")."""

    variant: str
    label: str
    success_rate: float | None  # fraction in [0, 1]
    pauses: float | None
    update_ms: float | None
    successes: int | None = None
    trials: int | None = None
    source: str = ""


#: The paper's figures and the z of the Wilson intervals: experiments/paper_figures.json, the one
#: copy, which strm compiles in (experiments/paper.cpp).
PAPER_FIGURES_PATH = Path(__file__).resolve().parent.parent / "experiments" / "paper_figures.json"
_PAPER_FIGURES = json.loads(PAPER_FIGURES_PATH.read_text(encoding="utf-8"))
WILSON_Z: float = float(_PAPER_FIGURES["wilson_z"])


def _paper_rows(scenario: str) -> tuple[PaperRow, ...]:
    return tuple(PaperRow(r["variant"], r["label"], r["success_rate"], r["pauses"], r["update_ms"],
                          r["successes"], r["trials"], r["source"])
                 for r in _PAPER_FIGURES["rows"] if r["scenario"] == scenario)


#: Fig. 9 (powder transfer with the Baxter robot; 10 trials per row in the paper's text).
PAPER_FIG9: tuple[PaperRow, ...] = _paper_rows("baxter")

#: §V-A, the simulated 2D navigation task: the full method succeeded in all 15 test cases.
PAPER_NAV2D: tuple[PaperRow, ...] = _paper_rows("nav2d")

PAPER: dict[str, dict[str, PaperRow]] = {
    "baxter": {r.variant: r for r in PAPER_FIG9},
    "nav2d": {r.variant: r for r in PAPER_NAV2D},
}


def paper_row(scenario: str, variant: str) -> PaperRow | None:
    return PAPER.get(scenario, {}).get(variant)


# ---------------------------------------------------------------------------------------------
# Aggregation

def wilson_interval(successes: int, n: int, z: float = WILSON_Z) -> tuple[float, float]:
    """95% Wilson score interval of a success fraction (sensible at 0 and n successes), as strm's
    wilsonInterval (experiments/paper.hpp; tests/experiments/test_paper.cpp compares the two).
    No trials: NaN, where strm prints [0, 1]."""
    if n == 0:
        return (math.nan, math.nan)
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    # At k = 0 and k = n one end is 0 or 1 exactly (rounding would leave it an ulp inside).
    return (0.0 if successes <= 0 else max(0.0, centre - half),
            1.0 if successes >= n else min(1.0, centre + half))


#: Resamples and seed of the bootstrap intervals (fixed: the same run gives the same figure).
BOOTSTRAP_RESAMPLES = 4000
BOOTSTRAP_SEED = 20141014


def mean_interval95(values: pd.Series) -> tuple[float, float]:
    """Percentile-bootstrap 95% interval of the mean of the finite values (NaN under 2 values).

    Per-trial update periods and pauses are positive and skewed (one trial that never finds a
    plan can hold most of a variant's mean): the normal approximation's interval then reached
    below zero, where the bootstrap's stays within the values."""
    v = values.dropna()
    v = v[v.apply(math.isfinite)].to_numpy(dtype=float)
    if len(v) < 2:
        return math.nan, math.nan
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    means = v[rng.integers(0, len(v), size=(BOOTSTRAP_RESAMPLES, len(v)))].mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    return float(lo), float(hi)


def _finite_mean(values: pd.Series) -> float:
    v = values.dropna()
    v = v[v.apply(math.isfinite)]
    return float(v.mean()) if len(v) else math.nan


def failure_counts(reasons: pd.Series) -> dict[str, int]:
    """Counts of the first word of each non-empty failure_reason, most frequent first."""
    words = [str(r).split()[0].rstrip(":;,.") for r in reasons if str(r).strip()]
    counts = pd.Series(words, dtype=str).value_counts()
    return {k: int(v) for k, v in counts.items()}


def aggregate(trials: pd.DataFrame, by: Sequence[str] = ("scenario", "variant")) -> pd.DataFrame:
    """Per-group aggregation of trials: counts, success rate (with Wilson 95% interval), mean
    pauses and mean of the per-trial mean update period (each with a percentile-bootstrap 95%
    interval, *_lo and *_hi), and a few more means. Rows are ordered by scenario and the variant
    display order."""
    by = list(by)
    rows = []
    for key, g in trials.groupby(by, sort=False):
        key = key if isinstance(key, tuple) else (key,)
        n = len(g)
        s = int(g["success"].sum())
        lo, hi = wilson_interval(s, n)
        row = dict(zip(by, key))
        row.update(
            trials=n, successes=s, success_rate=s / n if n else math.nan,
            success_lo=lo, success_hi=hi,
            pauses_mean=_finite_mean(g["pauses"]),
            update_ms=_finite_mean(g["update_mean_ms"]),
            update_p95_ms=_finite_mean(g["update_p95_ms"]),
            update_max_ms=float(g["update_max_ms"].max()) if n else math.nan,
            cycles_mean=_finite_mean(g["cycles"]),
            no_plan_cycles_mean=_finite_mean(g["no_plan_cycles"]),
            roadmap_vertices_mean=_finite_mean(g["roadmap_vertices"]),
            deadline_ms=float(g["deadline_ms"].dropna().iloc[0])
            if g["deadline_ms"].notna().any() else DEFAULT_DEADLINE_MS,
            failures=failure_counts(g["failure_reason"]),
        )
        row["pauses_lo"], row["pauses_hi"] = mean_interval95(g["pauses"])
        row["update_lo"], row["update_hi"] = mean_interval95(g["update_mean_ms"])
        if "homotopy_changed" in g.columns:
            h = g["homotopy_changed"].dropna()
            row.update(homotopy_known=int(len(h)), homotopy_changed=int((h == 1).sum()))
        rows.append(row)
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    sort_cols, keys = [], []
    if "scenario" in by:
        out["_s"] = out["scenario"].map(
            lambda s: SCENARIO_ORDER.index(s) if s in SCENARIO_ORDER else len(SCENARIO_ORDER))
        sort_cols += ["_s", "scenario"]
    if "variant" in by:
        out["_v"] = out["variant"].map(lambda v: variant_sort_key(v)[0])
        sort_cols += ["_v", "variant"]
    sort_cols += [c for c in by if c not in ("scenario", "variant")]
    out = out.sort_values(sort_cols).drop(columns=[c for c in ("_s", "_v") if c in out.columns])
    return out.reset_index(drop=True)


def swept_variants(trials: pd.DataFrame, scenario: str) -> list[str]:
    """Variants of a scenario run at two or more distinct roadmap sizes n0."""
    t = trials[trials["scenario"] == scenario]
    counts = t.groupby("variant")["n0"].nunique()
    return order_variants(counts[counts >= 2].index)


# ---------------------------------------------------------------------------------------------
# Markdown

def markdown_table(header: Sequence[str], rows: Iterable[Sequence[object]],
                   align: Sequence[str] | None = None) -> str:
    """A GitHub-flavoured Markdown table. align: 'l' or 'r' per column (default: first column
    left, the rest right)."""
    header = [str(h) for h in header]
    align = list(align) if align else ["l"] + ["r"] * (len(header) - 1)
    body = [[str(c).replace("|", "\\|") for c in r] for r in rows]
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join(":---" if a == "l" else "---:" for a in align) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(lines) + "\n"


def fmt(x: float | None, digits: int = 1, unit: str = "") -> str:
    """Formats a number for a table: '–' for missing, 'inf' for infinite."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    s = f"{x:.{digits}f}" if digits >= 0 else f"{x:g}"
    return s + (f" {unit}" if unit else "")


def fmt_pct(x: float | None) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:.0f}%"


def fmt_failures(counts: dict[str, int]) -> str:
    return ", ".join(f"{k} ×{v}" for k, v in counts.items()) if counts else "–"


def fmt_success(successes: int, n: int) -> str:
    """'8/10 (80%, 95% CI 49–94%)': a count with its rate and 95% Wilson interval."""
    if not n:
        return "–"
    lo, hi = wilson_interval(successes, n)
    return f"{successes}/{n} ({100 * successes / n:.0f}%, 95% CI {100 * lo:.0f}–{100 * hi:.0f}%)"


def seed_set_of(meta: dict) -> str:
    """The run's seed set (docs/design.md §12) from meta.json: 'report', 'development' or 'mixed';
    older folders, whose specs did not say, are judged by their seeds (report >= 100000,
    development < 1000)."""
    spec = meta.get("spec", {}) if isinstance(meta, dict) else {}
    if isinstance(spec, dict) and spec.get("seed_set") in ("report", "development"):
        return spec["seed_set"]
    seeds = spec.get("seeds") if isinstance(spec, dict) else None
    if isinstance(seeds, list) and seeds and all(isinstance(s, int) for s in seeds):
        if min(seeds) >= 100000:
            return "report"
        if max(seeds) < 1000:
            return "development"
    return "mixed"


def seed_set_note(seed_set: str) -> str:
    """One line saying which seeds a table comes from; development results are labelled."""
    if seed_set == "report":
        return "Seeds: report seeds (100000 on), none of which any setting was tuned on."
    if seed_set == "development":
        return ("Seeds: **development seeds** (0–999, the seeds settings were tuned on) — "
                "not report results.")
    return "Seeds: **neither report nor development seeds** (or unknown)."


def comparison_table(agg: pd.DataFrame, scenario: str) -> str:
    """Fig. 9-style table for one scenario: ours beside the paper's, one row per variant (and
    per n0 when a variant was run at several roadmap sizes). Success is k/n with its 95% Wilson
    interval, the paper's likewise."""
    a = agg[agg["scenario"] == scenario]
    with_n0 = "n0" in a.columns
    header = ["Variant"] + (["N0"] if with_n0 else []) + [
        "Trials", "Success", "Success (paper)", "Avg. pauses", "Avg. pauses (paper)",
        "Avg. update", "Avg. update (paper)", "p95 update", "No-plan cycles"] + (
        ["Homotopy changed"] if "homotopy_known" in a.columns and
        a["homotopy_known"].fillna(0).sum() > 0 else []) + ["Failures"]
    with_h = "Homotopy changed" in header
    rows = []
    for _, r in a.iterrows():
        p = paper_row(scenario, r["variant"])
        paper_success = "–"
        if p is not None and p.success_rate is not None:
            paper_success = fmt_pct(p.success_rate)
            if p.successes is not None:
                paper_success = fmt_success(p.successes, p.trials)
        rows.append([f"{variant_label(r['variant'])} (`{r['variant']}`)"]
                    + ([fmt(r["n0"], -1)] if with_n0 else [])
                    + [r["trials"], fmt_success(r["successes"], r["trials"]),
                       paper_success,
                       fmt(r["pauses_mean"], 1), fmt(None if p is None else p.pauses, 0),
                       fmt(r["update_ms"], 1, "ms"),
                       fmt(None if p is None else p.update_ms, 0, "ms"),
                       fmt(r["update_p95_ms"], 1, "ms"), fmt(r["no_plan_cycles_mean"], 1)]
                    + ([f"{int(r['homotopy_changed'])} of {int(r['homotopy_known'])}"
                        if r.get("homotopy_known", 0) else "–"] if with_h else [])
                    + [fmt_failures(r["failures"])])
    return markdown_table(header, rows, align=["l"] + ["r"] * (len(header) - 2) + ["l"])
