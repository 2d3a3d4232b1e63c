"""Report sections beyond the box-plot families: the wind envelope (critical wind speed per
design, with a bootstrap CI) and the frequency response to a sinusoidal wind (Bode plot per design,
rejection bandwidth).

* **Critical wind speed** of a design (one combination of the other axes' labels): the highest level
  w of the envelope axis such that at w and at every lower level at least :data:`HOLD_FRACTION` of the
  runs held station (status ok or saturated: not crashed, diverged or lost-station). CI: percentile
  bootstrap over runs — with common random numbers whole run indices are resampled (a run's wind is
  the same at every level), otherwise each level's runs independently; :data:`ENVELOPE_RESAMPLES`
  resamples, fixed seed.
* **Frequency response**: per design and frequency the median gain (position error along the wind
  per m/s of wind) with its bootstrap CI and the median phase; the peak gain and the band where the
  median gain is within 3 dB of it (≥ peak/√2, edges interpolated linearly in log f – log gain). The
  band's lower edge is the **rejection bandwidth**: below it the controller's integral action holds
  the wind's effect down; above the upper edge the vehicle's inertia filters the wind. An edge the
  sweep does not reach is reported as "not resolved".
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from . import stats
from .load import Axis, StudyData, format_label

HOLD_FRACTION = 0.95
ENVELOPE_RESAMPLES = 2000
ENVELOPE_SEED = 20_261_217
HELD_STATUS = (0, 4)  # ok, saturated


def critical_level(levels: np.ndarray, fraction_held: np.ndarray, need: float = HOLD_FRACTION) -> float:
    """Highest level with fraction_held ≥ need there and at every lower level (NaN if the lowest fails)."""
    order = np.argsort(levels)
    lv, fr = np.asarray(levels, float)[order], np.asarray(fraction_held, float)[order]
    ok = np.cumprod(fr >= need - 1e-12).astype(bool)
    return float(lv[ok][-1]) if ok.any() else float("nan")


def critical_with_ci(levels: np.ndarray, held: np.ndarray, paired: bool, *, need: float = HOLD_FRACTION,
                     resamples: int = ENVELOPE_RESAMPLES, seed: int = ENVELOPE_SEED,
                     confidence: float = stats.CONFIDENCE) -> tuple[float, float, float]:
    """(critical level, CI low, CI high) from ``held`` (runs × levels, bool; NaN-free). ``paired``:
    row r is the same run index at every level (resample rows); else resample each column."""
    h = np.asarray(held, bool)
    crit = critical_level(levels, h.mean(axis=0), need)
    rng = np.random.default_rng(seed)
    n = h.shape[0]
    boots = np.empty(resamples)
    for b in range(resamples):
        if paired:
            sample = h[rng.integers(0, n, n)]
        else:
            sample = np.column_stack([h[rng.integers(0, n, n), j] for j in range(h.shape[1])])
        boots[b] = critical_level(levels, sample.mean(axis=0), need)
    finite = boots[np.isfinite(boots)]
    if finite.size < resamples:  # some resamples fail at the lowest level: the CI reaches below it
        finite = np.concatenate([finite, np.full(resamples - finite.size, -np.inf)])
    lo, hi = np.quantile(finite, [(1 - confidence) / 2, 1 - (1 - confidence) / 2])
    return crit, float(lo), float(hi)


def _settings(data: StudyData) -> dict[str, Any]:
    study = st if isinstance(st := data.meta.get("study"), dict) else {}
    s = study.get("settings")
    return s if isinstance(s, dict) else {}


def _designs(data: StudyData, skip: Axis) -> list[tuple[dict[str, Any], np.ndarray]]:
    """(labels of the other varying axes, row mask) for every combination."""
    others = [a for a in data.axes if a is not skip and len(a.labels) > 1]
    out = []
    for combo in itertools.product(*(a.labels for a in others)):
        mask = np.ones(data.n_rows, bool)
        for a, lab in zip(others, combo):
            mask &= np.array([v == lab and isinstance(v, bool) == isinstance(lab, bool) for v in data.columns[a.column]])
        out.append(({a.name: lab for a, lab in zip(others, combo)}, mask))
    return out


def _design_text(labels: dict[str, Any]) -> str:
    return ", ".join(f"{k} = {format_label(v)}" for k, v in labels.items()) or "all runs"


def envelope(data: StudyData) -> list[dict[str, Any]]:
    """Critical level of the envelope axis per design (empty if the study names none)."""
    name = _settings(data).get("envelope_axis")
    axis = next((a for a in data.axes if a.name == name), None)
    if axis is None:
        return []
    status = data.columns["status"]
    runs = data.columns["run_index"]
    held_all = np.isin(status, HELD_STATUS)
    levels = np.array([float(v) for v in axis.labels])
    out = []
    for labels, mask in _designs(data, axis):
        ids = np.unique(runs[mask])
        held = np.zeros((ids.size, levels.size), bool)
        fraction = []
        for j, lv in enumerate(axis.labels):
            m = mask & np.array([v == lv for v in data.columns[axis.column]])
            pos = np.searchsorted(ids, runs[m])
            held[pos, j] = held_all[m]
            fraction.append(float(held_all[m].mean()) if m.any() else float("nan"))
        crit, lo, hi = critical_with_ci(levels, held, data.design == "paired")
        out.append({"design": labels, "critical": crit, "ci_low": lo, "ci_high": hi, "levels": levels.tolist(),
                    "fraction_held": fraction, "runs": int(ids.size), "axis": axis.name, "unit": axis.unit,
                    "axis_label": axis.label})
    return out


def _crossing(f: np.ndarray, g: np.ndarray, j: int, level: float) -> float:
    """Frequency between sweep points j−1 and j where the gain crosses ``level`` (log-log linear)."""
    x0, x1, y0, y1 = np.log(f[j - 1]), np.log(f[j]), np.log(g[j - 1]), np.log(g[j])
    return float(np.exp(x0 + (np.log(level) - y0) * (x1 - x0) / (y1 - y0)))


def _bandwidth(freqs: np.ndarray, gains: np.ndarray) -> dict[str, Any]:
    """Peak of the gain and the band within 3 dB of it; the band's lower edge is the rejection
    bandwidth (NaN edges, "≤ f_min" / "≥ f_max", when the sweep does not reach the crossing)."""
    g = np.asarray(gains, float)
    f = np.asarray(freqs, float)
    ok = np.isfinite(g) & (g > 0)
    f, g = f[ok], g[ok]
    if f.size < 2:
        return {"peak_hz": float("nan"), "peak_gain": float("nan"), "bandwidth_hz": float("nan"),
                "bandwidth_text": "n/a", "band_high_hz": float("nan"), "band_high_text": "n/a"}
    k = int(np.argmax(g))
    level = g[k] / math.sqrt(2.0)
    below = np.flatnonzero(g[:k] < level)
    if below.size:
        lo = _crossing(f, g, int(below[-1]) + 1, level)
        lo_text = f"{lo:.3g} Hz"
    else:
        lo, lo_text = float("nan"), f"≤ {f[0]:g} Hz (not resolved)"
    above = np.flatnonzero(g[k + 1:] < level)
    if above.size:
        hi = _crossing(f, g, k + 1 + int(above[0]), level)
        hi_text = f"{hi:.3g} Hz"
    else:
        hi, hi_text = float("nan"), f"≥ {f[-1]:g} Hz (not resolved)"
    return {"peak_hz": float(f[k]), "peak_gain": float(g[k]), "bandwidth_hz": lo, "bandwidth_text": lo_text,
            "band_high_hz": hi, "band_high_text": hi_text}


def frequency_response(data: StudyData) -> list[dict[str, Any]]:
    """Gain and phase per frequency per design (empty without a frequency_hz axis and gain column)."""
    axis = next((a for a in data.axes if a.name == "frequency_hz"), None)
    if axis is None or "gain_m_per_mps" not in data.columns:
        return []
    status = data.columns["status"]
    out = []
    for labels, mask in _designs(data, axis):
        rows = []
        for f in axis.labels:
            m = mask & (status == 0) & np.array([v == f for v in data.columns[axis.column]])
            g = data.columns["gain_m_per_mps"][m]
            ph = data.columns["phase_deg"][m]
            ci = stats.median_ci(g)
            rows.append({"frequency_hz": float(f), "n": int(ci.n), "gain": ci.median, "gain_ci_low": ci.low,
                         "gain_ci_high": ci.high, "phase_deg": float(np.median(ph)) if ph.size else float("nan")})
        freqs = np.array([r["frequency_hz"] for r in rows])
        gains = np.array([r["gain"] for r in rows])
        phases = np.degrees(np.unwrap(np.radians([r["phase_deg"] for r in rows])))
        for r, p in zip(rows, phases):
            r["phase_unwrapped_deg"] = float(p)
        out.append({"design": labels, "points": rows, **_bandwidth(freqs, gains)})
    return out


def extra_numbers(data: StudyData) -> dict[str, Any]:
    return {"envelope": envelope(data), "frequency_response": frequency_response(data)}


def _save(fig: Figure, folder: Path, name: str) -> dict[str, Any]:
    from .plots import save_figure

    paths = save_figure(fig, folder, name)
    return {"name": name, "png": paths["png"], "svg": paths["svg"], "extra": True}


def draw_extras(data: StudyData, folder: Path) -> list[dict[str, Any]]:
    """Envelope and Bode figures (the ones the study calls for)."""
    folder.mkdir(parents=True, exist_ok=True)
    figs = []
    env = envelope(data)
    if env:
        fig = Figure(figsize=(6.4, 4.2), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.subplots()
        for e in env:
            line = ax.plot(e["levels"], e["fraction_held"], marker="o", markersize=3,
                           label=f"{_design_text(e['design'])}: {e['critical']:g} [{e['ci_low']:g}, {e['ci_high']:g}]")
            if math.isfinite(e["critical"]):
                ax.axvline(e["critical"], color=line[0].get_color(), linestyle=":", linewidth=0.8)
        ax.axhline(HOLD_FRACTION, color="#888888", linestyle="--", linewidth=0.8)
        ax.set_xlabel(env[0]["axis_label"])
        ax.set_ylabel("fraction of runs holding station")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(color="#dddddd", linewidth=0.6)
        ax.legend(fontsize=6.5, title="critical value [95 % CI]", title_fontsize=7)
        ax.set_title(f"Wind envelope: runs per point n = {env[0]['runs']}", fontsize=9)
        figs.append(_save(fig, folder, "envelope"))
    bode = frequency_response(data)
    if bode:
        fig = Figure(figsize=(6.4, 5.6), layout="constrained")
        FigureCanvasAgg(fig)
        ax_g, ax_p = fig.subplots(2, 1, sharex=True)
        for b in bode:
            f = [p["frequency_hz"] for p in b["points"]]
            g = np.array([p["gain"] for p in b["points"]])
            lo = np.array([p["gain_ci_low"] for p in b["points"]])
            hi = np.array([p["gain_ci_high"] for p in b["points"]])
            line = ax_g.errorbar(f, g, yerr=[np.nan_to_num(g - lo), np.nan_to_num(hi - g)], marker="o", markersize=3,
                                 capsize=2, label=f"{_design_text(b['design'])} (peak {b['peak_hz']:g} Hz, 3 dB band "
                                       f"{b['bandwidth_text'].split(' (')[0]} – {b['band_high_text'].split(' (')[0]})")
            ax_p.plot(f, [p["phase_unwrapped_deg"] for p in b["points"]], marker="o", markersize=3,
                      color=line[0].get_color())
        ax_g.set_xscale("log")
        ax_g.set_yscale("log")
        ax_g.set_ylabel("gain |e_pos / v_wind| [m/(m/s)]")
        ax_p.set_ylabel("phase [°]")
        ax_p.set_xlabel("wind frequency f [Hz]")
        for ax in (ax_g, ax_p):
            ax.grid(which="both", color="#dddddd", linewidth=0.6)
        ax_g.legend(fontsize=6.5)
        ax_g.set_title("Position error per unit sinusoidal wind (median, 95 % bootstrap CI)", fontsize=9)
        figs.append(_save(fig, folder, "bode"))
    return figs
