#!/usr/bin/python3
"""Renders every figure of a strm run folder, and a Markdown file of tables.

usage: /usr/bin/python3 analysis/plot_run.py RUN_DIR|DB.sqlite [--run ID|NAME] [--out DIR]

For each scenario family in the run (nav2d, baxter):
  <scenario>_variants.{png,svg}      success rate, mean pauses and mean update period per
                                     variant, the paper's values marked (Fig. 9 / §V-A)
  <scenario>_update_periods.{png,svg} distribution of the update period (wall time of a cycle)
                                     per variant, from cycles.csv, with the deadline
  <scenario>_roadmap_size.{png,svg}  only if a variant was run at several roadmap sizes N0:
                                     update period, pauses and success rate against N0
and tables.md (ours beside the paper's). Output goes to RUN_DIR/figures/ unless --out is given.
Exit code 2 (and a one-line message) if the run folder is missing or does not match the schema.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import strm_results as sr  # noqa: E402

# ---------------------------------------------------------------------------------------------
# Style

#: A colour per variant, the same in every figure (Okabe–Ito, readable with colour blindness).
VARIANT_COLOURS = {
    "full": "#0072B2",
    "no-bidirectional": "#E69F00",
    "no-obstacle-avoidance": "#009E73",
    "no-biased-sampling": "#CC79A7",
    "no-replanning": "#D55E00",
    "no-temporal-roadmap": "#56B4E9",
    "tensor": "#8C6D31",
    "full-astar": "#332288",
}
_EXTRA_COLOURS = ["#882255", "#44AA99", "#999933", "#AA4499", "#117733", "#661100", "#6699CC"]
PAPER_STYLE = dict(marker="D", color="black", markersize=7, linestyle="none", zorder=5,
                   markeredgecolor="white", markeredgewidth=0.8)
DEADLINE_STYLE = dict(color="#B22222", linestyle=(0, (5, 3)), linewidth=1.3, zorder=1)


def variant_colour(name: str, _cache: dict[str, str] = {}) -> str:
    if name in VARIANT_COLOURS:
        return VARIANT_COLOURS[name]
    if name not in _cache:
        _cache[name] = _EXTRA_COLOURS[len(_cache) % len(_EXTRA_COLOURS)]
    return _cache[name]


def apply_style() -> None:
    plt.rcParams.update({
        "font.size": 11, "axes.titlesize": 12, "axes.titleweight": "bold",
        "axes.labelsize": 11, "xtick.labelsize": 10, "ytick.labelsize": 10.5,
        "legend.fontsize": 10, "legend.frameon": False,
        "axes.spines.top": False, "axes.spines.right": False,
        "axes.edgecolor": "#444444", "axes.linewidth": 0.8,
        "xtick.color": "#333333", "ytick.color": "#333333",
        "grid.color": "#DDDDDD", "grid.linewidth": 0.7,
        "figure.facecolor": "white", "savefig.facecolor": "white",
        "savefig.dpi": 150, "svg.fonttype": "none",
    })


def save(fig, out_dir: Path, stem: str, written: list[Path]) -> None:
    for ext in ("png", "svg"):
        p = out_dir / f"{stem}.{ext}"
        fig.savefig(p, bbox_inches="tight")
        written.append(p)
    plt.close(fig)


def ms_formatter():
    """Plain numbers on log axes (5, 10, 50, 100, 1000) instead of 10^k."""
    return FuncFormatter(lambda v, _: f"{v:g}")


def use_log(values, span: float = 30.0) -> bool:
    v = np.asarray([x for x in values if x is not None and np.isfinite(x) and x > 0])
    return len(v) >= 2 and v.max() / v.min() > span


def set_log_ms(axis, lo: float, hi: float) -> None:
    """Log axis with plain-number ticks: 1-2-5 per decade for up to two decades, 1-3 beyond."""
    decades = math.log10(hi / lo) if lo > 0 and hi > lo else 1.0
    subs = (1.0, 2.0, 5.0) if decades <= 2.5 else (1.0, 3.0)
    axis.set_major_locator(LogLocator(base=10, subs=subs))
    axis.set_major_formatter(ms_formatter())
    axis.set_minor_formatter(NullFormatter())


def header(fig, title: str, handles: list, top_in: float = 1.05) -> None:
    """Figure title and a one-row legend above the axes, in a fixed top margin (inches)."""
    h = fig.get_figheight()
    fig.subplots_adjust(top=1 - top_in / h)
    fig.suptitle(title, x=0.5, y=1 - 0.05 / h, va="top", fontsize=13.5, fontweight="bold")
    fig.legend(handles=handles, loc="upper center", ncol=len(handles),
               bbox_to_anchor=(0.5, 1 - 0.36 / h), bbox_transform=fig.transFigure,
               handletextpad=0.5, columnspacing=1.6)


# ---------------------------------------------------------------------------------------------
# Configurations: a variant, split by N0 when the variant was run at several roadmap sizes.

def configurations(trials: pd.DataFrame, scenario: str) -> pd.DataFrame:
    t = trials[trials["scenario"] == scenario]
    swept = set(sr.swept_variants(trials, scenario))
    t = t.assign(config_n0=[n0 if v in swept else np.nan for v, n0 in zip(t["variant"], t["n0"])])
    return t


def config_label(variant: str, n0: float) -> str:
    label = sr.variant_label(variant)
    return label if (n0 is None or not np.isfinite(n0)) else f"{label}  (N0 = {n0:,.0f})"


def aggregate_configs(t: pd.DataFrame) -> pd.DataFrame:
    a = sr.aggregate(t.assign(config_n0=t["config_n0"].fillna(-1)),
                     by=("scenario", "variant", "config_n0"))
    a["config_n0"] = a["config_n0"].where(a["config_n0"] >= 0, np.nan)
    a["label"] = [config_label(v, n) for v, n in zip(a["variant"], a["config_n0"])]
    return a


# ---------------------------------------------------------------------------------------------
# (a) Success, pauses, update period per variant

def paper_source(scenario: str) -> str:
    rows = sr.PAPER.get(scenario, {})
    return next(iter(rows.values())).source if rows else ""


def below_above(a: pd.DataFrame, mean: str, interval: str) -> list[np.ndarray]:
    """Error-bar lengths below and above `mean` to its `interval`_lo / _hi (0 where unknown)."""
    m = a[mean].to_numpy(dtype=float)
    below = np.nan_to_num(m - a[f"{interval}_lo"].to_numpy(dtype=float), nan=0.0)
    above = np.nan_to_num(a[f"{interval}_hi"].to_numpy(dtype=float) - m, nan=0.0)
    return [np.maximum(below, 0.0), np.maximum(above, 0.0)]


def plot_variants(run: sr.Run, scenario: str, out_dir: Path, written: list[Path]) -> None:
    t = configurations(run.trials, scenario)
    a = aggregate_configs(t)
    if a.empty:
        return
    n = len(a)
    y = np.arange(n)
    colours = [variant_colour(v) for v in a["variant"]]
    papers = [sr.paper_row(scenario, v) for v in a["variant"]]
    deadline = float(a["deadline_ms"].iloc[0])

    fig, axes = plt.subplots(1, 3, figsize=(13.5, 2.1 + 0.5 * n), sharey=True,
                             gridspec_kw=dict(wspace=0.12))
    bar = dict(height=0.62, edgecolor="none", zorder=2)
    err = dict(fmt="none", ecolor="#333333", elinewidth=1.0, capsize=3, zorder=3)

    # Success rate.
    ax = axes[0]
    rate = 100 * a["success_rate"]
    ax.barh(y, rate, color=colours, **bar)
    lo = 100 * (a["success_rate"] - a["success_lo"])
    hi = 100 * (a["success_hi"] - a["success_rate"])
    ax.errorbar(rate, y, xerr=[lo, hi], **err)
    for yi, r in zip(y, a.itertuples()):
        ax.annotate(f"{r.successes}/{r.trials}", (100, yi), xytext=(9, 0),
                    textcoords="offset points", va="center", fontsize=9.5, color="#333333")
    ax.set_xlim(0, 119)
    ax.set_xticks([0, 25, 50, 75, 100])
    ax.set_xlabel("success rate (%)")
    ax.set_title("Success rate")

    # Pauses.
    ax = axes[1]
    ax.barh(y, a["pauses_mean"].fillna(0), color=colours, **bar)
    ax.errorbar(a["pauses_mean"], y, xerr=below_above(a, "pauses_mean", "pauses"), **err)
    ax.set_xlabel("cycles over the deadline, per trial")
    ax.set_title("Mean pauses")
    top = np.nanmax([*a["pauses_hi"].fillna(a["pauses_mean"]),
                     *[p.pauses for p in papers if p and p.pauses is not None], 1.0])
    ax.set_xlim(0, top * 1.12)

    # Update period.
    ax = axes[2]
    upd = a["update_ms"]
    paper_upd = [p.update_ms for p in papers if p and p.update_ms is not None]
    log = use_log([*upd, *paper_upd, deadline])
    left = 0.0
    if log:
        ax.set_xscale("log")
        left = 10 ** math.floor(math.log10(np.nanmin([*upd[upd > 0], *paper_upd, deadline])))
    ax.barh(y, upd.fillna(0) - left, left=left, color=colours, **bar)
    below, above = below_above(a, "update_ms", "update")
    ax.errorbar(upd, y, xerr=[np.minimum(below, upd - left * 1.0001), above], **err)
    ax.axvline(deadline, **DEADLINE_STYLE)
    ax.annotate(f"deadline {deadline:g} ms", (deadline, 1.0), xycoords=("data", "axes fraction"),
                xytext=(3, -2), textcoords="offset points", ha="left", va="top", fontsize=9,
                color=DEADLINE_STYLE["color"])
    right = np.nanmax([*(upd + above), *paper_upd, deadline])
    if log:
        ax.set_xlim(left, right * 2.0)
        set_log_ms(ax.xaxis, left, right * 2.0)
    else:
        ax.set_xlim(0, right * 1.15)
    for yi, v in zip(y, upd):
        if not np.isfinite(v):
            ax.annotate("no cycles", (left, yi), xytext=(4, 0), textcoords="offset points",
                        va="center", fontsize=9, color="#666666")
    ax.set_xlabel("ms" + (" (log scale)" if log else ""))
    ax.set_title("Mean update period")

    # The paper's values.
    have_paper = False
    for yi, p in zip(y, papers):
        if p is None:
            continue
        if p.success_rate is not None:
            axes[0].plot([100 * p.success_rate], [yi], **PAPER_STYLE)
            have_paper = True
        if p.pauses is not None:
            axes[1].plot([p.pauses], [yi], **PAPER_STYLE)
        if p.update_ms is not None:
            axes[2].plot([p.update_ms], [yi], **PAPER_STYLE)

    for ax in axes:
        ax.grid(axis="x", zorder=0)
        ax.set_axisbelow(True)
        ax.tick_params(axis="y", length=0)
    axes[0].set_yticks(y)
    axes[0].set_yticklabels(a["label"])
    axes[0].invert_yaxis()
    for tick, c in zip(axes[0].get_yticklabels(), colours):
        tick.set_color("#222222")

    handles = [Line2D([], [], color="#333333", marker="|", markersize=9, linestyle="-",
                      linewidth=1.0, label="ours: mean, 95% bootstrap interval")]
    if have_paper:
        handles.append(Line2D([], [], **{**PAPER_STYLE, "zorder": None},
                              label=f"paper ({paper_source(scenario)})"))
    handles.append(Line2D([], [], **{**DEADLINE_STYLE, "zorder": None}, label="deadline"))
    per = (f"{a['trials'].min()}–{a['trials'].max()}" if a["trials"].nunique() > 1
           else f"{a['trials'].iloc[0]}")
    header(fig, f"{sr.SCENARIO_LABELS.get(scenario, scenario)}: success, pauses and update "
                f"period per variant ({per} trial{'' if per == '1' else 's'} each)", handles)
    save(fig, out_dir, f"{scenario}_variants", written)


# ---------------------------------------------------------------------------------------------
# (b) Distribution of update periods

def plot_update_periods(run: sr.Run, scenario: str, out_dir: Path, written: list[Path]) -> bool:
    t = configurations(run.trials, scenario)
    c = run.cycles[run.cycles["scenario"] == scenario]
    c = c.merge(t[["variant", "seed", "n0", "config_n0", "deadline_ms"]],
                on=["variant", "seed", "n0"], how="left")
    c = c[np.isfinite(c["wall_ms"])]
    if c.empty:
        return False
    groups = []
    for (v, n0), g in c.groupby(["variant", c["config_n0"].fillna(-1)], sort=False):
        groups.append((v, n0 if n0 >= 0 else np.nan, g))
    groups.sort(key=lambda x: (sr.variant_sort_key(x[0]), -1 if np.isnan(x[1]) else x[1]))
    deadline = float(c["deadline_ms"].dropna().iloc[0]) if c["deadline_ms"].notna().any() \
        else sr.DEFAULT_DEADLINE_MS
    n = len(groups)
    data = [np.maximum(g["wall_ms"].to_numpy(), 1e-3) for _, _, g in groups]
    allv = np.concatenate(data)
    log = use_log([np.percentile(allv, 1), np.percentile(allv, 99), deadline], span=20)

    fig, ax = plt.subplots(figsize=(11.5, 1.9 + 0.5 * n))
    y = np.arange(n)
    bp = ax.boxplot(data, positions=y, vert=False, widths=0.6, whis=(5, 95), patch_artist=True,
                    showfliers=True, manage_ticks=False,
                    medianprops=dict(color="black", linewidth=1.6),
                    whiskerprops=dict(color="#555555"), capprops=dict(color="#555555"),
                    flierprops=dict(marker="o", markersize=2.5, markerfacecolor="#777777",
                                    markeredgecolor="none", alpha=0.5))
    for patch, (v, _, _) in zip(bp["boxes"], groups):
        patch.set_facecolor(variant_colour(v))
        patch.set_alpha(0.85)
        patch.set_edgecolor("#333333")
    means = [float(np.mean(d)) for d in data]
    ax.plot(means, y, marker="o", markersize=5, markerfacecolor="white",
            markeredgecolor="black", linestyle="none", zorder=4)
    ax.axvline(deadline, **DEADLINE_STYLE)
    if log:
        ax.set_xscale("log")
        lo, hi = ax.get_xlim()
        set_log_ms(ax.xaxis, lo, hi)
    ax.set_yticks(y)
    ax.set_yticklabels([config_label(v, n0) for v, n0, _ in groups])
    ax.invert_yaxis()
    ax.tick_params(axis="y", length=0)
    for text, dx in (("cycles", 52), ("over deadline", 124)):
        ax.annotate(text, (1.0, 1.0), xycoords="axes fraction", xytext=(dx, 2),
                    textcoords="offset points", ha="right", va="bottom", fontsize=9,
                    color="#555555")
    for yi, d in zip(y, data):
        over = 100.0 * np.mean(d > deadline)
        share = "0%" if over == 0 else ("<1%" if over < 1 else f"{over:.0f}%")
        ax.annotate(f"{len(d):,}", (1.0, yi), xycoords=("axes fraction", "data"),
                    xytext=(52, 0), textcoords="offset points", ha="right", va="center",
                    fontsize=9.5, color="#555555")
        ax.annotate(share, (1.0, yi), xycoords=("axes fraction", "data"), xytext=(124, 0),
                    textcoords="offset points", ha="right", va="center", fontsize=9.5,
                    fontweight="bold" if over > 0 else "normal",
                    color=DEADLINE_STYLE["color"] if over > 0 else "#555555")
    ax.grid(axis="x", which="major")
    ax.set_axisbelow(True)
    ax.set_xlabel("update period: wall time of one cycle (ms" + (", log scale)" if log else ")"))
    handles = [
        Line2D([], [], color="black", linewidth=1.6, label="median"),
        Line2D([], [], marker="o", markerfacecolor="white", markeredgecolor="black",
               linestyle="none", label="mean"),
        Line2D([], [], color="#555555", marker="s", markersize=9, markerfacecolor="#BBBBBB",
               linestyle="-", label="box: 25–75%, whiskers: 5–95%"),
        Line2D([], [], **{**DEADLINE_STYLE, "zorder": None}, label=f"deadline {deadline:g} ms"),
    ]
    header(fig, f"{sr.SCENARIO_LABELS.get(scenario, scenario)}: update period of every "
                f"replanning cycle", handles, top_in=0.8)
    save(fig, out_dir, f"{scenario}_update_periods", written)
    return True


# ---------------------------------------------------------------------------------------------
# (c) Against roadmap size

def plot_roadmap_size(run: sr.Run, scenario: str, out_dir: Path, written: list[Path]) -> bool:
    swept = sr.swept_variants(run.trials, scenario)
    if not swept:
        return False
    t = run.trials[(run.trials["scenario"] == scenario) & run.trials["variant"].isin(swept)]
    a = sr.aggregate(t, by=("scenario", "variant", "n0")).sort_values(["variant", "n0"])
    deadline = float(a["deadline_ms"].iloc[0])
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.6), gridspec_kw=dict(wspace=0.28))
    logx = use_log(a["n0"], span=9.9)
    for v in swept:
        g = a[a["variant"] == v]
        col = variant_colour(v)
        kw = dict(color=col, marker="o", markersize=5, linewidth=1.8, capsize=3,
                  label=sr.variant_label(v))
        axes[0].errorbar(g["n0"], g["update_ms"], yerr=below_above(g, "update_ms", "update"), **kw)
        axes[0].plot(g["n0"], g["update_p95_ms"], color=col, linestyle=":", linewidth=1.5,
                     marker="^", markersize=4)
        axes[1].errorbar(g["n0"], g["pauses_mean"], yerr=below_above(g, "pauses_mean", "pauses"),
                         **kw)
        rate = 100 * g["success_rate"]
        axes[2].errorbar(g["n0"], rate, yerr=[100 * (g["success_rate"] - g["success_lo"]),
                                              100 * (g["success_hi"] - g["success_rate"])], **kw)
    axes[0].axhline(deadline, **DEADLINE_STYLE)
    axes[0].annotate(f"deadline {deadline:g} ms", (0.0, deadline), xycoords=("axes fraction", "data"),
                     xytext=(3, 3), textcoords="offset points", fontsize=9,
                     color=DEADLINE_STYLE["color"])
    if use_log([*a["update_ms"], *a["update_p95_ms"], deadline], span=30):
        axes[0].set_yscale("log")
        lo, hi = axes[0].get_ylim()
        set_log_ms(axes[0].yaxis, lo, hi)
    else:
        axes[0].set_ylim(0, max(np.nanmax(a["update_p95_ms"]), deadline) * 1.12)
    axes[1].set_ylim(bottom=0)
    axes[2].set_ylim(-3, 105)
    axes[0].set_ylabel("update period (ms)")
    axes[1].set_ylabel("pauses per trial")
    axes[2].set_ylabel("success rate (%)")
    axes[0].set_title("Update period")
    axes[1].set_title("Mean pauses")
    axes[2].set_title("Success rate")
    for ax in axes:
        if logx:
            ax.set_xscale("log")
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xticks(sorted(a["n0"].unique()))
        ax.set_xlabel("initial roadmap size N0 (samples)")
        ax.grid(axis="both")
        ax.set_axisbelow(True)
        for lbl in ax.get_xticklabels():
            lbl.set_rotation(30 if len(a["n0"].unique()) > 6 else 0)
    handles = [Line2D([], [], color=variant_colour(v), marker="o", linewidth=1.8,
                      label=sr.variant_label(v)) for v in swept]
    handles += [Line2D([], [], color="#555555", marker="o", linewidth=1.8,
                       label="mean, 95% bootstrap interval"),
                Line2D([], [], color="#555555", linestyle=":", marker="^", markersize=4,
                       linewidth=1.5, label="mean of per-trial p95")]
    paper_full = sr.paper_row(scenario, "full")
    if "full" in swept and paper_full is not None:
        if paper_full.update_ms is not None:
            axes[0].axhline(paper_full.update_ms, color="black", linestyle=(0, (1, 2)),
                            linewidth=1.2, zorder=1)
        if paper_full.pauses is not None:
            axes[1].axhline(paper_full.pauses, color="black", linestyle=(0, (1, 2)),
                            linewidth=1.2, zorder=1)
        if paper_full.success_rate is not None:
            axes[2].axhline(100 * paper_full.success_rate, color="black",
                            linestyle=(0, (1, 2)), linewidth=1.2, zorder=1)
        handles.append(Line2D([], [], color="black", linestyle=(0, (1, 2)), linewidth=1.2,
                              label=f"paper, full method ({paper_full.source})"))
    header(fig, f"{sr.SCENARIO_LABELS.get(scenario, scenario)}: against initial roadmap size",
           handles, top_in=1.0)
    save(fig, out_dir, f"{scenario}_roadmap_size", written)
    return True


# ---------------------------------------------------------------------------------------------
# Tables

def write_tables(run: sr.Run, out_dir: Path, figures: dict[str, list[str]]) -> Path:
    lines = [f"# Results of `{run.path.resolve().name}`", ""]
    m = run.meta
    facts = [(k, m.get(k)) for k in ("git_sha", "date", "compiler", "cpu") if m.get(k)]
    if facts:
        lines += ["Run: " + "; ".join(f"{k} `{v}`" for k, v in facts) + ".", ""]
    lines += ["Ours: mean over trials (update: mean of per-trial mean update periods; pauses: "
              "cycles after the first that overran the deadline). Paper: Bowen & Alterovitz, "
              "IROS 2014 — Fig. 9 for the powder transfer task (baxter), §V-A for the 2D "
              "navigation task (nav2d, 15/15 successes; no pauses or update periods reported). "
              "'–' means no value.", ""]
    lines += [sr.seed_set_note(sr.seed_set_of(m)) + " Success: k/n with its 95% Wilson score "
              "interval (the paper's likewise, 10 trials per Fig. 9 row).", ""]
    if run.trials.empty:
        lines += ["No trials in this run folder yet.", ""]
    for scenario in run.scenarios:
        t = configurations(run.trials, scenario)
        lines += [f"## {sr.SCENARIO_LABELS.get(scenario, scenario)}", ""]
        if t.empty:
            lines += ["No trials.", ""]
            continue
        a = aggregate_configs(t)
        a = a.assign(n0=a["config_n0"]) if a["config_n0"].notna().any() else a
        lines += [sr.comparison_table(a, scenario), ""]
        swept = sr.swept_variants(run.trials, scenario)
        if swept:
            s = sr.aggregate(t[t["variant"].isin(swept)], by=("scenario", "variant", "n0"))
            rows = [[sr.variant_label(r.variant), f"{r.n0:,.0f}",
                     f"{r.roadmap_vertices_mean:,.0f}", r.trials,
                     sr.fmt_success(r.successes, r.trials),
                     sr.fmt(r.pauses_mean, 1), sr.fmt(r.update_ms, 1, "ms"),
                     sr.fmt(r.update_p95_ms, 1, "ms")] for r in s.itertuples()]
            lines += ["### Against roadmap size", "",
                      sr.markdown_table(["Variant", "N0", "Final vertices (mean)", "Trials",
                                         "Success", "Avg. pauses", "Avg. update",
                                         "p95 update"], rows), ""]
        if figures.get(scenario):
            lines += ["Figures: " + ", ".join(f"[{f}]({f})" for f in figures[scenario]), ""]
    p = out_dir / "tables.md"
    p.write_text("\n".join(lines))
    return p


# ---------------------------------------------------------------------------------------------

def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Render the figures and tables of a strm run folder.")
    ap.add_argument("run_dir", type=Path, help="run folder (trials.csv, cycles.csv, meta.json), "
                    "or a results database (strm db)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output folder (RUN_DIR/figures; for a database DB-figures beside it)")
    ap.add_argument("--run", default=None,
                    help="in a database: the run (run_id or spec name; default: every run)")
    args = ap.parse_args(argv)
    try:
        run = sr.load_run(args.run_dir, run=int(args.run) if args.run and args.run.isdigit()
                          else args.run)
    except sr.RunFolderError as e:
        print(f"plot_run: error: {e}", file=sys.stderr)
        return 2
    if args.out:
        out_dir = args.out
    elif sr.is_database(args.run_dir):
        out_dir = args.run_dir.parent / (args.run_dir.stem + "-figures")
    else:
        out_dir = args.run_dir / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    apply_style()
    written: list[Path] = []
    figures: dict[str, list[str]] = {}
    for scenario in run.scenarios:
        before = len(written)
        if (run.trials["scenario"] == scenario).any():
            plot_variants(run, scenario, out_dir, written)
            plot_update_periods(run, scenario, out_dir, written)
            plot_roadmap_size(run, scenario, out_dir, written)
        figures[scenario] = [p.name for p in written[before:] if p.suffix == ".png"]
    written.append(write_tables(run, out_dir, figures))
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
