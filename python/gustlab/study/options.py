"""Per-cell options of the per-run measures (station radius, event time, sine frequency) and the
sinusoidal-wind axis, resolved and checked when the study is loaded.

The sinusoidal wind is built from the engine's existing components: a train of back-to-back
1 − cos gusts (``hold = false``, rise time P/2 for the period P = 1/f) sums to
a·(1 − cos 2πft) with a = amplitude; a constant wind of −a along the same azimuth centres it, so the
cell flies v(t) = −a·cos(2πft) along ``direction_deg`` from t = 0 to the end of the flight.
"""

from __future__ import annotations

import math
from typing import Any

from ..config import GustWind, Scenario
from ..errors import Problem
from .spec import Axis, SineSweep, StudySettings, ZipMember

#: Name of the axis a ``[sine_wind]`` table adds.
SINE_AXIS = "frequency_hz"
#: Most gusts one sinusoidal wind may use (frequency × flight duration).
MAX_SINE_PERIODS = 2000


def default_station_radius_m(arm_length_m: float) -> float:
    """Default station radius from the airframe size: max(2 m, 20 × arm length)."""
    return max(2.0, 20.0 * arm_length_m)


def sine_wind_components(frequency_hz: float, amplitude_mps: float, direction_deg: float, duration_s: float
                         ) -> list[dict[str, Any]]:
    """Wind components whose sum is −amplitude·cos(2πft) along ``direction_deg`` on [0, duration]."""
    period = 1.0 / frequency_hz
    count = math.ceil(duration_s * frequency_hz - 1e-9)
    az = math.radians(direction_deg)
    comps: list[dict[str, Any]] = [{"type": "constant", "velocity_mps": [
        -amplitude_mps * math.cos(az), -amplitude_mps * math.sin(az), 0.0]}]
    comps += [{"type": "gust", "amplitude_mps": 2.0 * amplitude_mps, "direction_deg": direction_deg,
               "start_s": k * period, "rise_time_s": period / 2.0, "hold": False} for k in range(count)]
    return comps


def sine_axis(sine: SineSweep, base: Scenario, s: StudySettings, taken: list[str]) -> tuple[Axis, Any]:
    """The raw and resolved ``frequency_hz`` axis: each value is the base wind plus the sinusoid."""
    from ..errors import ConfigError
    from .cells import ResolvedAxis

    if SINE_AXIS in taken:
        raise ConfigError("sine_wind", SINE_AXIS, f"no [[axis]] named {SINE_AXIS} beside [sine_wind]",
                          reason="the axis name is taken")
    base_wind = [w.to_dict() for w in base.wind]
    problems = []
    winds = []
    for i, f in enumerate(sine.frequencies_hz):
        periods = f * s.duration_s
        if periods > MAX_SINE_PERIODS:
            problems.append(Problem(f"sine_wind.frequencies_hz[{i}]", f, f"at most {MAX_SINE_PERIODS} periods per "
                                    f"flight: f ≤ {MAX_SINE_PERIODS / s.duration_s:g} Hz for {s.duration_s:g} s",
                                    "too many periods"))
            continue
        winds.append(base_wind + sine_wind_components(f, sine.amplitude_mps, sine.direction_deg, s.duration_s))
    if problems:
        raise ConfigError(problems=problems)
    raw = Axis(name=SINE_AXIS, zip=(ZipMember(path="wind", values=tuple(winds)),))
    labels = tuple(float(f) for f in sine.frequencies_hz)
    return raw, ResolvedAxis(SINE_AXIS, ("wind",), (tuple(winds),), labels, "float")


def _first_gust_start(sc: Scenario) -> float | None:
    for w in sc.wind:
        if isinstance(w, GustWind):
            return float(w.start_s)
    return None


def cell_options(sc: Scenario, s: StudySettings, sine: SineSweep | None, frequency_hz: float | None, index: int,
                 cell_text: str) -> tuple[dict[str, Any], list[Problem]]:
    """The JSON-able options :func:`gustlab.study.flight_rows.fly` needs for this cell, and the
    problems (event outside the window, a frequency the controller or the telemetry cannot follow)."""
    problems: list[Problem] = []
    start, end = s.settle, s.duration_s
    radius = s.station_radius_m if s.station_radius_m is not None else \
        default_station_radius_m(sc.airframe.arm_length_m)
    opts: dict[str, Any] = {"window_s": [start, end], "station_radius_m": radius,
                            "saturation_max_s": s.saturation_max_s, "settle_tolerance_m": s.settle_tolerance_m,
                            "events": bool(s.event_metrics), "sine": sine is not None}
    if s.event_metrics:
        ev = _first_gust_start(sc) if s.event_s == "gust" else float(s.event_s)  # type: ignore[arg-type]
        if ev is None:
            problems.append(Problem("study.event_s", "gust", "a gust wind component in every cell (or a time in s)",
                                    f"cell {index} ({cell_text}) has no gust"))
        elif not start + 1.0 <= ev < end:
            problems.append(Problem("study.event_s", ev, f"a time in the window with 1 s before it: "
                                    f"{start + 1.0:g} ≤ event_s < {end:g} s",
                                    f"outside the window (cell {index}: {cell_text})"))
        opts.update(event_s=ev, recovery_fraction=s.recovery_fraction)
    if sine is not None and frequency_hz is not None:
        i = list(sine.frequencies_hz).index(frequency_hz) if frequency_hz in sine.frequencies_hz else 0
        nyquist = min(sc.control.rate_hz, sc.run.telemetry_hz) / 2.0
        if not frequency_hz < nyquist:
            problems.append(Problem(f"sine_wind.frequencies_hz[{i}]", frequency_hz,
                                    f"below the Nyquist frequency of the control and telemetry rates: f < {nyquist:g} Hz "
                                    f"(control.rate_hz = {sc.control.rate_hz:g}, run.telemetry_hz = "
                                    f"{sc.run.telemetry_hz:g})", f"above Nyquist (cell {index}: {cell_text})"))
        if frequency_hz * s.measure_s < 1.0 - 1e-9:
            problems.append(Problem(f"sine_wind.frequencies_hz[{i}]", frequency_hz,
                                    f"at least one period in the window: f ≥ {1.0 / s.measure_s:g} Hz "
                                    f"(study.measure_s = {s.measure_s:g})", "period longer than the window"))
        opts.update(frequency_hz=frequency_hz, sine_direction_deg=sine.direction_deg)
    return opts, problems
