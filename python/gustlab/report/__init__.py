"""The study report (``gustlab report DIR``): box-whisker figures per measure and axis (as thesis
Figs. 19–24), the tests that fit the design (paired Friedman / Wilcoxon under common random
numbers, else Kruskal–Wallis / Mann–Whitney) with effect sizes, bootstrap CIs of medians, the
zero-wind baseline and offset/fluctuation beside each group, a written finding per measure × axis ×
panel, and the wind envelope and Bode sections when the study calls for them.

    from gustlab.report import build_report
    info = build_report("runs/rotors")      # reads DIR/study.json and DIR/results.parquet
    info["report_html"], info["findings"]

Writes DIR/figures/<measure>__<axis>[__by_<panel axis>].{png,svg}, DIR/report.md, DIR/report.html
(self-contained) and DIR/report.json (every number). Input follows docs/results-contract.md.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from . import stats
from .analysis import Analysis, analyse, orientations
from .extras import draw_extras, extra_numbers
from .findings import finding
from .load import MEASURES, ReportInputError, StudyData, load_study
from .plots import draw_all, statistic_phrase
from .render import write_all

__all__ = ["build_report", "ReportInputError", "MEASURES", "load_study", "stats"]


def _jsonable(x: Any) -> Any:
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, Path):
        return str(x)
    if hasattr(x, "item") and callable(x.item):  # numpy scalars
        return _jsonable(x.item())
    return x


def _header(data: StudyData) -> str:
    m = data.meta
    bits = [f"{data.n_rows} runs"]
    if m.get("seeds_per_cell") is not None:
        bits.append(f"{m['seeds_per_cell']} seeds per cell")
    if m.get("seed") is not None:
        bits.append(f"study seed {m['seed']}")
    if m.get("protocol"):
        bits.append(f"protocol {m['protocol']}")
    w = data.window_s
    if w:
        bits.append(f"window {w[0]:g}–{w[1]:g} s")
    bits.append(f"statistic: per-run {data.statistic}")
    bits.append("design: paired (common random numbers)" if data.design == "paired" else "design: independent")
    axes = "; ".join(f"{a.name} ∈ {{{', '.join(str(v) for v in a.labels)}}}" for a in data.axes)
    if axes:
        bits.append(f"axes: {axes}")
    for key in ("gustlab_version", "git_revision", "created_utc"):
        if m.get(key):
            bits.append(f"{key} {m[key]}")
    return ", ".join(bits) + "."


def build_report(out_dir: str | Path, *, statistic: str | None = None, within_flight: bool = False
                 ) -> dict[str, Any]:
    """Build the report of the study in ``out_dir``; returns paths, findings and all numbers.

    ``statistic`` overrides study.json["statistic"] (one of gustlab.stats.STAT_NAMES);
    ``within_flight`` adds, per group, a box of one flight's samples (thesis style).
    Raises :class:`ReportInputError` (a GustlabError) for a missing/malformed study folder and
    :class:`gustlab.errors.ConfigError` for bad options (statistic, measures).
    """
    folder = Path(out_dir)
    data = load_study(folder, statistic)
    pairs, pooled, notes = orientations(data.axes)

    families: list[list[Analysis]] = []
    for measure in data.measures:
        for axis, panel_axis in pairs:
            fam = analyse(data, measure, axis, panel_axis, pooled)
            for a in fam:
                a.finding = finding(a)
            families.append(fam)
    analyses = [a for fam in families for a in fam]

    figures = draw_all(families, folder / "figures", data.statistic, data.window_s, data, within_flight)
    extra_figures = draw_extras(data, folder / "figures")
    for fig in figures + extra_figures:
        fig["png_rel"] = fig["png"].relative_to(folder).as_posix()
        fig["svg_rel"] = fig["svg"].relative_to(folder).as_posix()

    study = st if isinstance(st := data.meta.get("study"), dict) else {}
    title = str(study.get("name") or study.get("title") or folder.name)
    phrase = {m.column: statistic_phrase(data.statistic, m.symbol, data.window_s) for m in data.measures}
    ctx = {"title": title, "header": _header(data), "notes": notes, "analyses": analyses, "figures": figures,
           "phrase": phrase, "extras": extra_numbers(data), "extra_figures": extra_figures, "folder": folder}
    numbers = {
        "title": title, "folder": str(folder), "statistic": data.statistic, "statistic_phrase": phrase,
        "alpha": stats.ALPHA, "confidence": stats.CONFIDENCE,
        "bootstrap": {"method": "percentile", "resamples": stats.BOOTSTRAP_RESAMPLES, "seed": stats.BOOTSTRAP_SEED},
        "measures": [m.column for m in data.measures],
        "axes": [{"name": a.name, "labels": list(a.labels)} for a in data.axes],
        "runs": data.n_rows, "notes": notes,
        "figures": [{k: v for k, v in f.items() if k not in ("png", "svg")} for f in figures + extra_figures],
        "analyses": [a.to_dict() for a in analyses],
        "design": data.design,
        **extra_numbers(data),
    }
    paths = write_all(folder, ctx, _jsonable(numbers))
    return {**paths, "figures": figures + extra_figures, "findings": [a.finding for a in analyses],
            "analyses": _jsonable([a.to_dict() for a in analyses]), "notes": notes,
            "statistic": data.statistic, "measures": [m.column for m in data.measures]}
