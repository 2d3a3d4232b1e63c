"""One study flight batch → its per-run columns (docs/results-contract.md).

The batch is flown with full telemetry in segments (so memory stays at a few channels per sample,
whatever the flight length) and every per-run number is computed here from the recorded channels
with :mod:`gustlab.study.flight_metrics`: the δ summaries of thesis §7.2, their offset/fluctuation
split, the settling check, the loss-of-control status, event-aligned metrics and the frequency
response to a sinusoidal wind.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..results import MEASURES
from ..stats import STAT_NAMES, summarize_rows
from . import flight_metrics as fm

#: Per-measure split columns: ``<measure>_<split>``.
SPLIT_NAMES = ("offset", "fluctuation", "error_rms")
#: Per-measure event columns: ``<measure>_event_<name>``.
EVENT_NAMES = ("level", "peak", "peak_time_s", "recovery_s")
#: Columns of the sinusoidal-wind response.
RESPONSE_COLUMNS = ("gain_m_per_mps", "phase_deg", "wind_amplitude_mps")
#: Per-run columns beside the δ statistics (float64 unless named in BOOL_COLUMNS).
RUN_COLUMNS = ("alt_error_mean_m", "offset_drift_m", "max_distance_m", "saturated_longest_s", "status_time_s")
BOOL_COLUMNS = ("settled",)
#: δ summaries copied into the zero-wind baseline columns ``baseline_<column>``.
BASELINE_STATS = ("mean", "median", "p95", "max", "rms", *SPLIT_NAMES)
#: Other per-run columns copied into baseline columns.
BASELINE_RUN_COLUMNS = ("alt_error_mean_m", "offset_drift_m")

_SEGMENT_S = 5.0  # s of telemetry per engine call (bounds the memory of one batch)


def measure_columns(events: bool, sine: bool, baseline: bool) -> list[tuple[str, str]]:
    """(name, "float"|"bool") of the measure columns after the engine's ones, in table order."""
    cols = [(f"{m}_{s}", "float") for m in MEASURES for s in STAT_NAMES]
    cols += [(f"{m}_{s}", "float") for m in MEASURES for s in SPLIT_NAMES]
    cols += [(c, "float") for c in RUN_COLUMNS] + [(c, "bool") for c in BOOL_COLUMNS]
    if events:
        cols += [("event_s", "float")] + [(f"{m}_event_{e}", "float") for m in MEASURES for e in EVENT_NAMES]
    if sine:
        cols += [("frequency_hz", "float")] + [(c, "float") for c in RESPONSE_COLUMNS]
    if baseline:
        cols += [("baseline_status", "int")]
        cols += [(f"baseline_{m}_{s}", "float") for m in MEASURES for s in BASELINE_STATS]
        cols += [(f"baseline_{c}", "float") for c in BASELINE_RUN_COLUMNS]
    return cols


def _record(sim: Any, duration_s: float, full_channels: list[str], fidelity: str, limits: tuple[float, float]
            ) -> dict[str, np.ndarray]:
    """Fly ``duration_s`` in segments; keep t_s, the signed errors' inputs, δ, status, energy and a
    rotor-at-limit flag. Returns channel → (N, T) (t_s → (T,))."""
    hz = sim.scenario.run.telemetry_hz
    period = 1.0 / hz
    total = int(round(duration_s * hz))
    per_seg = max(1, int(round(_SEGMENT_S * hz)))
    keep = ["x_m", "y_m", "z_m", "wx_rad_s", "wy_rad_s", "roll_rad", "pitch_rad", "wind_x_mps", "wind_y_mps",
            *MEASURES, "status", "energy_j"]
    col = {c: i for i, c in enumerate(full_channels)}
    rotors = [i for c, i in col.items() if c.startswith("rotor") and c.endswith("_speed_rad_s")]
    lo, hi = limits
    margin = fm.ROTOR_LIMIT_FRACTION * (hi - lo)
    parts: dict[str, list[np.ndarray]] = {c: [] for c in ["t_s", *keep, "rotor_at_limit"]}
    done = 0
    while done < total:
        k = min(per_seg, total - done)
        res = sim.run(k * period, record="full", measure_start_s=0.0)
        d = res.data
        parts["t_s"].append(d[0, :, col["t_s"]])
        for c in keep:
            parts[c].append(d[:, :, col[c]])
        w = d[:, :, rotors]
        at_limit = ((w >= hi - margin) | (w <= lo + margin)).any(axis=2) if fidelity == "physical" and rotors \
            else np.zeros(d.shape[:2], bool)
        parts["rotor_at_limit"].append(at_limit)
        done += k
    return {c: np.concatenate(v, axis=-1 if c == "t_s" else 1) for c, v in parts.items()}


def fly(scenario: Any, n: int, seed: int, first_run_index: int, threads: int, opts: dict[str, Any]
        ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """Fly one batch and return its per-run columns (see :func:`measure_columns`) and the
    model's derived quantities (``Simulator.model_info``). ``opts``: window_s, station_radius_m, saturation_max_s, settle_tolerance_m,
    event_s (or None), recovery_fraction, frequency_hz and sine_direction_deg (or None)."""
    from ..sim import Simulator

    sim = Simulator(scenario, n=n, seed=seed, first_run_index=first_run_index, threads=threads)
    sc = sim.scenario
    rec = _record(sim, sc.run.duration_s, sim.channels(True), sc.fidelity,
                  (sc.rotor.speed_min_rad_s, sc.rotor.speed_max_rad_s))
    t = rec["t_s"]
    start, end = (float(x) for x in opts["window_s"])
    win = t >= start - 1e-12
    sp = np.asarray(sc.control.setpoint_position_m, float)
    out: dict[str, np.ndarray] = {}
    for m in MEASURES:
        stats = summarize_rows(rec[m][:, win])
        for s in STAT_NAMES:
            out[f"{m}_{s}"] = stats[s]
    err = {
        "delta_alt_m": (rec["z_m"] - sp[2])[:, :, None],
        "delta_pos_m": np.stack([rec["x_m"] - sp[0], rec["y_m"] - sp[1]], axis=2),
        "delta_att_rad_s": np.stack([rec["wx_rad_s"], rec["wy_rad_s"]], axis=2),
    }
    for m in MEASURES:
        split = fm.offset_fluctuation(err[m][:, win])
        for s in SPLIT_NAMES:
            out[f"{m}_{s}"] = split[s]
    out["alt_error_mean_m"] = err["delta_alt_m"][:, win, 0].mean(axis=1)
    drift = np.maximum(fm.offset_drift(err["delta_alt_m"][:, win]), fm.offset_drift(err["delta_pos_m"][:, win]))
    out["offset_drift_m"] = drift
    out["settled"] = drift <= float(opts["settle_tolerance_m"])

    # status: the engine's (crashed, diverged) first, then lost-station, then saturated
    status = rec["status"][:, -1].astype(np.uint8)
    engine_time = np.asarray(sim.state["status_time_s"], float)
    dist = np.sqrt(((np.stack([rec["x_m"], rec["y_m"], rec["z_m"]], axis=2) - sp) ** 2).sum(axis=2))
    out["max_distance_m"] = dist[:, win].max(axis=1) if win.any() else np.full(n, np.nan)
    lost_at = fm.first_true_time(dist[:, win] > float(opts["station_radius_m"]), t[win])
    tilt = fm.tilt_deg(rec["roll_rad"], rec["pitch_rad"])
    at_limit = (tilt >= sc.control.max_tilt_deg - fm.TILT_LIMIT_MARGIN_DEG) | rec["rotor_at_limit"]
    longest, sat_at = fm.saturation_onset(at_limit[:, win], t[win], float(opts["saturation_max_s"]))
    out["saturated_longest_s"] = longest
    ok = status == fm.STATUS_OK
    lost = ok & np.isfinite(lost_at)
    sat = ok & ~lost & np.isfinite(sat_at)
    status = np.where(lost, fm.STATUS_LOST_STATION, np.where(sat, fm.STATUS_SATURATED, status)).astype(np.uint8)
    out["status"] = status
    out["crashed"] = (status == fm.STATUS_CRASHED) | (status == fm.STATUS_DIVERGED)
    out["crash_time_s"] = np.where(out["crashed"], engine_time, np.nan)
    out["status_time_s"] = np.where(lost, lost_at, np.where(sat, sat_at, out["crash_time_s"]))
    out["energy_j"] = rec["energy_j"][:, -1]

    if opts.get("events"):
        ev = opts.get("event_s")
        out["event_s"] = np.full(n, np.nan if ev is None else float(ev))
        for m in MEASURES:
            em = fm.event_metrics(t, rec[m], float("nan") if ev is None else float(ev), end,
                                  recovery_fraction=float(opts["recovery_fraction"]))
            for e in EVENT_NAMES:
                out[f"{m}_event_{e}"] = em[e]
    if opts.get("sine"):
        f = float(opts["frequency_hz"])
        az = math.radians(float(opts["sine_direction_deg"]))
        ca, sa = math.cos(az), math.sin(az)
        u = rec["wind_x_mps"] * ca + rec["wind_y_mps"] * sa
        y = err["delta_pos_m"][:, :, 0] * ca + err["delta_pos_m"][:, :, 1] * sa
        resp = fm.frequency_response(t, u, y, f, start, end)
        out["frequency_hz"] = np.full(n, f)
        for k in RESPONSE_COLUMNS:
            out[k] = resp[k]
    return out, sim.model_info


def windless(scenario_dict: dict[str, Any]) -> dict[str, Any]:
    """The same scenario with the wind removed (the zero-wind baseline)."""
    return {**scenario_dict, "wind": []}
