"""Box-whisker figures of the report (thesis Figs. 19–24): one figure per measure and compared
axis; with a second varying axis one panel per label of it, side by side, sharing the y axis.

Uses matplotlib's object API with the Agg canvas only (no pyplot, no display, no global backend
switch). Boxes: quartiles and median; whiskers: Tukey, the most extreme runs within 1.5·IQR of the
quartiles; runs beyond are drawn as outliers. Files are written atomically; SVGs carry no date and a
fixed hash salt so the same study gives the same files.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..output import atomic_path
from .analysis import Analysis
from .load import AXIS_UNITS, format_label

PNG_DPI = 120


def statistic_phrase(statistic: str, symbol: str, window_s: tuple[float, float] | None) -> str:
    """"per-run mean of δ_pos over the 30 s window (5–35 s)"."""
    if window_s is None:
        return f"per-run {statistic} of {symbol} over the measurement window"
    a, b = window_s
    return f"per-run {statistic} of {symbol} over the {b - a:.3g} s window ({a:.3g}–{b:.3g} s)"


def _tick(g) -> str:
    text = f"{format_label(g.label)}\nn={g.n}"
    if g.crashed or g.diverged:
        text += f"\n{g.crashed + g.diverged} crashed"
    return text


def figure_name(analyses: list[Analysis]) -> str:
    a = analyses[0]
    name = f"{a.measure.column}__{a.axis.name}"
    return name + (f"__by_{a.panel_axis.name}" if a.panel_axis is not None else "")


def box_figure(analyses: list[Analysis], statistic: str, window_s: tuple[float, float] | None) -> Figure:
    """The figure of one measure × axis: one panel per analysis (per label of the panel axis)."""
    first = analyses[0]
    m, axis = first.measure, first.axis
    k = len(analyses)
    width = max(4.0, min(3.2 + 0.45 * len(first.groups), 7.0)) if k == 1 else \
        min(2.0 + k * (0.9 + 0.42 * len(first.groups)), 26.0)
    fig = Figure(figsize=(width, 4.4), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, k, sharey=True, squeeze=False)[0]
    unit = AXIS_UNITS.get(axis.name)
    xlabel = axis.title + (f" ({unit})" if unit else "")
    for ax, an in zip(axes, analyses):
        data = [g.values for g in an.groups]
        positions = list(range(1, len(data) + 1))
        ax.boxplot(data, positions=positions, whis=1.5, showfliers=True, widths=0.6,
                   medianprops={"color": "#c0392b", "linewidth": 1.6},
                   flierprops={"marker": "o", "markersize": 3.5, "markerfacecolor": "none",
                               "markeredgecolor": "#555555"})
        ax.set_xticks(positions)
        ax.set_xticklabels([_tick(g) for g in an.groups], fontsize=8)
        ax.set_xlabel(xlabel)
        ax.grid(axis="y", color="#dddddd", linewidth=0.6)
        ax.set_axisbelow(True)
        kw = an.kruskal
        verdict = f"KW p = {_p(kw.p)}" if kw.status == "ok" else kw.status
        if an.panel_axis is not None:
            ax.set_title(f"{an.panel_axis.name} = {format_label(an.panel)}\n{verdict}", fontsize=9)
        else:
            ax.set_title(verdict, fontsize=9)
    axes[0].set_ylabel(f"{m.tex} ({m.unit})")
    fig.suptitle(f"{m.symbol} ({m.what}) against {axis.title}: "
                 f"{statistic_phrase(statistic, m.tex, window_s)}", fontsize=10)
    return fig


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
    return out


def draw_all(families: list[list[Analysis]], folder: Path, statistic: str,
             window_s: tuple[float, float] | None) -> list[dict[str, Any]]:
    """Draw and save every figure; returns [{measure, axis, panel_axis, png, svg}] (paths)."""
    folder.mkdir(parents=True, exist_ok=True)
    figures = []
    for fam in families:
        fig = box_figure(fam, statistic, window_s)
        name = figure_name(fam)
        paths = save_figure(fig, folder, name)
        a = fam[0]
        figures.append({"name": name, "measure": a.measure.column, "axis": a.axis.name,
                        "panel_axis": a.panel_axis.name if a.panel_axis else None,
                        "png": paths["png"], "svg": paths["svg"]})
    return figures
