"""Tracking figures (measured, not asserted): the RMS and largest distance to the reference and the
RMS attitude tracking error of `se3`, `indi` and `pid` on the f450 preset, for each reference
shape, in still air and in the preset's Table-1 thesis wind, 30 seeds each (the wind differs per
seed); and each controller's response to a wind step (a 1 − cos gust toward +x rising over 0.5 s
and held), hovering.

    python benchmarks/tracking.py          # writes benchmarks/results/tracking.md

Each run: 30 s; the reference leaves the set-point at 8 s (after the climb from the ground);
errors over 12–30 s. Figure-8 and circle: radius 2 m, 10 s a lap, 2 s ramp; waypoints: (3, 0, 0),
(3, 3, 2), (0, 0, 0) m from the set-point at 2 m/s.
"""

from __future__ import annotations

import datetime as dt
import os
import sys
from pathlib import Path

import numpy as np

import gustlab

ROOT = Path(__file__).resolve().parents[1]
SEEDS = 30
SHAPES = {
    "hover": {},
    "circle": {},
    "lemniscate": {},
    "waypoints": {"waypoints": [{"offset_m": [3.0, 0.0, 0.0]}, {"offset_m": [3.0, 3.0, 2.0]},
                                {"offset_m": [0.0, 0.0, 0.0]}]},
}


def errors(controller: str, shape: str, wind: bool) -> tuple[float, float, float]:
    base = gustlab.load_preset("f450")
    ref = {"type": shape, "start_s": 8.0, **SHAPES[shape]}
    sc = base.with_updates({"control": {"controller": controller}, "reference": ref, **({} if wind else {"wind": []})})
    r = gustlab.Simulator(sc, n=SEEDS, seed=1).run(30.0, record="full")
    t = r.channel("t_s")[0]
    keep = t >= 12.0
    d = r.channel("track_pos_m")[:, keep]
    a = r.channel("track_att_rad")[:, keep]
    return float(np.sqrt((d**2).mean())), float(d.max()), float(np.degrees(np.sqrt((a**2).mean())))


CONTROLLERS = ("se3", "indi", "pid")


def wind_step(controller: str, amplitude_mps: float) -> tuple[float, float | None, float]:
    """(peak horizontal error after the step, m; time from the step to the last error above 2 cm, s
    (None: never above); RMS horizontal error over the last 10 s, m) of the f450 hovering in a
    held gust from t = 10 s."""
    gust = {"type": "gust", "amplitude_mps": amplitude_mps, "direction_deg": 0.0, "start_s": 10.0,
            "rise_time_s": 0.5, "hold": True}
    sc = gustlab.load_preset("f450").with_updates({"control": {"controller": controller}, "wind": [gust]})
    r = gustlab.Simulator(sc, n=1, seed=1).run(40.0, record="full")
    t = r.channel("t_s")[0]
    e = np.hypot(r.channel("x_m")[0], r.channel("y_m")[0])
    after = t >= 10.0
    out = t[after & (e > 0.02)]
    recovery = float(out.max() - 10.0) if out.size else None
    return float(e[after].max()), recovery, float(np.sqrt((e[t >= 30.0] ** 2).mean()))


def main() -> None:
    steps = []
    for amp in (3.0, 6.0, 9.0):
        for c in CONTROLLERS:
            peak, rec, rms = wind_step(c, amp)
            rec_text = "never beyond 2 cm" if rec is None else f"{rec:.2f}"
            steps.append(f"| {amp:g} | {c} | {peak:.3f} | {rec_text} | {rms:.4f} |")
            print(steps[-1], flush=True)
    rows = []
    for wind in (False, True):
        for shape in SHAPES:
            for c in CONTROLLERS:
                rms, mx, att = errors(c, shape, wind)
                rows.append(f"| {'thesis Table 1' if wind else 'still air'} | {shape} | {c} | {rms:.3f} | {mx:.3f} | {att:.2f} |")
                print(rows[-1], flush=True)
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    text = "\n".join([
        "# Tracking figures (`python benchmarks/tracking.py`)",
        "",
        f"- date: {dt.datetime.now(dt.UTC).isoformat(timespec='seconds')}; gustlab {gustlab.__version__}; "
        f"load average {load}",
        f"- f450 preset, {SEEDS} seeds per row, 30 s runs; the reference leaves the set-point at 8 s; errors over "
        "12–30 s. Figure-8 and circle: radius 2 m, 10 s a lap (figure-8: peak 1.8 m/s, 1.6 m/s²); waypoints "
        "(3, 0, 0), (3, 3, 2), (0, 0, 0) m at 2 m/s peak.",
        "- distance = |p − p_ref| (m); attitude = angle between the body attitude and the reference's flat "
        "attitude (thrust axis along a_ref + g, reference heading), degrees.",
        "",
        "| wind | reference | controller | RMS distance, m | max distance, m | RMS attitude error, ° |",
        "|---|---|---|---:|---:|---:|",
        *rows,
        "",
        "## Wind step, hovering",
        "",
        "f450 preset at its set-point (0, 0, 15) m; at 10 s a gust toward +x rises over 0.5 s (1 − cos) and holds. "
        "Peak and RMS: horizontal distance to the set-point; recovery: from 10 s to the last time it exceeds 2 cm.",
        "",
        "| step, m/s | controller | peak error, m | recovery to 2 cm, s | RMS error over 30–40 s, m |",
        "|---:|---|---:|---:|---:|",
        *steps,
        "",
    ])
    out = ROOT / "benchmarks" / "results" / "tracking.md"
    out.write_text(text)
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
