"""Box-whisker figures of the report (thesis Figs. 19–24): one figure per measure and compared
axis; with a second varying axis one panel per label of it, side by side, each with its own y axis
(fidelities differ by 10×). Axis labels come from the config schema's units.

Uses matplotlib's object API with the Agg canvas only (no pyplot, no display, no global backend
switch). Boxes: quartiles and median; whiskers: Tukey, the most extreme runs within 1.5·IQR of the
quartiles; runs beyond are drawn as outliers. Files are written atomically; SVGs carry no date and a
fixed hash salt so the same study gives the same files.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from ..output import atomic_path
from .analysis import Analysis

PNG_DPI = 120
#: Group medians further apart than this ratio get a log y axis.
LOG_RATIO = 8.0


def statistic_phrase(statistic: str, symbol: str, window_s: tuple[float, float] | None) -> str:
    """"per-run mean of δ_pos over the 30 s window (5–35 s)"."""
    if window_s is None:
        return f"per-run {statistic} of {symbol} over the measurement window"
    a, b = window_s
    return f"per-run {statistic} of {symbol} over the {b - a:.3g} s window ({a:.3g}–{b:.3g} s)"


def _tick(g, axis) -> str:
    text = axis.tick(g.label) + f"\nn={g.n}"
    if g.lost:
        text += f"\n{g.lost} lost"
    return text


def figure_name(analyses: list[Analysis]) -> str:
    a = analyses[0]
    name = f"{a.measure.column}__{a.axis.name}"
    return name + (f"__by_{a.panel_axis.name}" if a.panel_axis is not None else "")


def _within_flight(data: Any, an: Analysis, g, measure) -> dict[str, float] | None:
    """Box statistics of one flight (the lowest run index that held): the samples of that flight."""
    if data is None or not measure.per_run_statistic or g.run_index.size == 0:
        return None
    cols = data.columns
    run = int(g.run_index.min())
    mask = (cols["run_index"] == run) & (cols["status"] == 0)
    for ax, lab in ((an.axis, g.label), (an.panel_axis, an.panel)):
        if ax is not None:
            mask &= np.array([v == lab and isinstance(v, bool) == isinstance(lab, bool)
                              for v in cols[ax.column]], dtype=bool)
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return None
    k = idx[0]
    name = measure.column
    try:
        return {"med": cols[f"{name}_median"][k], "q1": cols[f"{name}_q1"][k], "q3": cols[f"{name}_q3"][k],
                "whislo": cols[f"{name}_whisker_low"][k], "whishi": cols[f"{name}_whisker_high"][k],
                "fliers": [], "label": f"run {run}"}
    except KeyError:
        return None


def box_figure(analyses: list[Analysis], statistic: str, window_s: tuple[float, float] | None,
               data: Any = None, within_flight: bool = False) -> Figure:
    """The figure of one measure × axis: one panel per analysis (per label of the panel axis), each
    with its own y axis; per group the box of the per-run values, the median's bootstrap CI (bar to
    the right), the zero-wind baseline (×) and, with ``within_flight``, one flight's samples (grey box)."""
    first = analyses[0]
    m, axis = first.measure, first.axis
    k = len(analyses)
    per_group = 0.55 + (0.35 if within_flight else 0.0)
    width = max(4.2, min(3.4 + per_group * len(first.groups), 8.0)) if k == 1 else \
        min(1.6 + k * (1.2 + per_group * len(first.groups)), 26.0)
    fig = Figure(figsize=(width, 4.6), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, k, sharey=False, squeeze=False)[0]
    shown_baseline = False
    for ax, an in zip(axes, analyses):
        data_v = [g.values for g in an.groups]
        positions = np.arange(1, len(data_v) + 1, dtype=float)
        box_pos = positions - (0.17 if within_flight else 0.0)
        ax.boxplot(data_v, positions=box_pos, whis=1.5, showfliers=True, widths=0.36 if within_flight else 0.5,
                   medianprops={"color": "#c0392b", "linewidth": 1.6},
                   flierprops={"marker": "o", "markersize": 3.0, "markerfacecolor": "none",
                               "markeredgecolor": "#555555"})
        for x, g in zip(box_pos, an.groups):
            med = g.median
            if np.isfinite(med.low) and np.isfinite(med.high):
                ax.errorbar([x + (0.25 if not within_flight else 0.2)], [med.median],
                            yerr=[[med.median - med.low], [med.high - med.median]], fmt="o", color="#1f4e99",
                            markersize=3, capsize=3, linewidth=1.2)
            b = g.parts.get("baseline", float("nan"))
            if np.isfinite(b):
                ax.plot([x], [b], marker="x", color="#2a9d3f", markersize=7, linestyle="none")
                shown_baseline = True
        if within_flight:
            stats_ = [_within_flight(data, an, g, m) for g in an.groups]
            have = [(p + 0.2, st) for p, st in zip(positions, stats_) if st is not None]
            if have:
                ax.bxp([st for _, st in have], positions=[p for p, _ in have], widths=0.22, showfliers=False,
                       boxprops={"color": "#888888"}, whiskerprops={"color": "#888888"},
                       capprops={"color": "#888888"}, medianprops={"color": "#888888"})
        meds = [g.median.median for g in an.groups if g.n and np.isfinite(g.median.median)]
        positive = all(np.all(g.values > 0) for g in an.groups if g.n)
        if meds and positive and min(meds) > 0 and max(meds) / min(meds) > LOG_RATIO:
            ax.set_yscale("log")  # groups an order of magnitude apart: a linear axis flattens the small ones
            ax.yaxis.set_minor_formatter(NullFormatter())
        ax.set_xticks(positions)
        ax.set_xticklabels([_tick(g, axis) for g in an.groups], fontsize=7.5)
        ax.set_xlim(0.4, len(data_v) + 0.6)
        ax.set_xlabel(axis.label)
        ax.grid(axis="y", color="#dddddd", linewidth=0.6)
        ax.set_axisbelow(True)
        if ax is axes[0]:
            ax.set_ylabel(f"{m.tex} [{m.unit}]")  # the same quantity in every panel; each has its own scale
        o = an.omnibus
        verdict = f"{_short(o.test)} p = {_p(o.p)}" if o.status == "ok" else o.status.replace("deterministic",
                                                                                              "deterministic: no test")
        if an.panel_axis is not None:
            ax.set_title(f"{an.panel_axis.label_of(an.panel)}\n{verdict}", fontsize=9)
        else:
            ax.set_title(verdict, fontsize=9)
    note = "box: per-run values; bar: median, 95 % bootstrap CI"
    if shown_baseline:
        note += "; ×: zero-wind baseline"
    if within_flight:
        note += "; grey: one flight's samples"
    fig.suptitle(f"{m.tex} ({m.what}) against {axis.title}: {statistic_phrase(statistic, m.tex, window_s)}"
                 if m.per_run_statistic else f"{m.tex} ({m.what}) against {axis.title}", fontsize=10)
    fig.supxlabel(note, fontsize=7.5, color="#555555")
    return fig


def _short(test: str) -> str:
    return {"Kruskal–Wallis": "KW", "Friedman": "Friedman", "Wilcoxon signed-rank": "Wilcoxon"}.get(test, test)


def _p(p: float) -> str:
    return f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"


def save_figure(fig: Figure, folder: Path, name: str) -> dict[str, Path]:
    """Write ``name``.png and ``name``.svg under ``folder`` (atomically) and return the paths."""
    out: dict[str, Path] = {}
    with matplotlib.rc_context({"svg.hashsalt": "gustlab-report", "svg.fonttype": "path"}):
        for fmt, kw in (("png", {"dpi": PNG_DPI, "metadata": {"Software": None}}),
                        ("svg", {"metadata": {"Date": None}})):
            path = folder / f"{name}.{fmt}"
            with atomic_path(path) as tmp:
                fig.savefig(tmp, format=fmt, **kw)
            out[fmt] = path
            # the constrained layout is solved once (it is most of a save's time): the SVG keeps
            # the PNG's axes positions
            fig.set_layout_engine("none")
    return out


def draw_all(families: list[list[Analysis]], folder: Path, statistic: str,
             window_s: tuple[float, float] | None, data: Any = None, within_flight: bool = False
             ) -> list[dict[str, Any]]:
    """Draw and save every figure; returns [{measure, axis, panel_axis, png, svg}] (paths)."""
    folder.mkdir(parents=True, exist_ok=True)
    figures = []
    for fam in families:
        fig = box_figure(fam, statistic, window_s, data, within_flight)
        name = figure_name(fam)
        paths = save_figure(fig, folder, name)
        a = fam[0]
        figures.append({"name": name, "measure": a.measure.column, "axis": a.axis.name,
                        "panel_axis": a.panel_axis.name if a.panel_axis else None,
                        "png": paths["png"], "svg": paths["svg"]})
    return figures
