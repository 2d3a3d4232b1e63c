"""gustlab side of the peer benchmarks and the RotorPy cross-check.

Scenarios are the `crazyflie` preset with the wind removed and the ground plane off, so every
simulator does the same work: one (or N) quadrotors holding a hover.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

import gustlab


def version() -> str:
    return getattr(gustlab, "__version__", "?")


# -- inertia from parts ------------------------------------------------------------------------
def parts_for_inertia(mass_kg: float, arm_m: float, Ixx: float, Iyy: float, Izz: float,
                      n: int = 4, arm_share_of_Izz: float = 0.5, min_box_m: float = 1e-3) -> dict[str, Any]:
    """centre_mass_kg / arm_mass_kg / body_size_m (rotor_height_m = 0) whose derived inertia equals
    diag(Ixx, Iyy, Izz) of an n-rotor frame with arms at k·360°/n.

    gustlab's parts model: arm point masses m_A at the hubs, a centre box m_Z of size (sx, sy, sz):
        Ixx = Σ m_A·y_k² + m_Z·(sy² + sz²)/12,  Iyy = Σ m_A·x_k² + m_Z·(sx² + sz²)/12,
        Izz = n·m_A·L² + m_Z·(sx² + sy²)/12,    Σ x_k² = Σ y_k² = n·L²/2 (n ≥ 3).
    A rigid body needs Ixx + Iyy ≥ Izz; a (near) planar one is at equality. If the target breaks
    it, sz is held at ``min_box_m`` and the result reports the residual (not an exact match).
    """
    m_A = arm_share_of_Izz * Izz / (n * arm_m**2)
    m_Z = mass_kg - n * m_A
    if m_Z <= 0:
        raise ValueError("arm masses exceed the total mass; lower arm_share_of_Izz")
    a = n * m_A * arm_m**2 / 2  # point-mass part of Ixx and of Iyy
    # m_Z/12 · (sy² + sz²) = Ixx − a ; m_Z/12 · (sx² + sz²) = Iyy − a ; m_Z/12 · (sx² + sy²) = Izz − 2a
    X, Y, Z = (Ixx - a) * 12 / m_Z, (Iyy - a) * 12 / m_Z, (Izz - 2 * a) * 12 / m_Z
    sz2 = (X + Y - Z) / 2
    sx2, sy2 = Y - sz2, X - sz2
    exact = sz2 >= min_box_m**2 and sx2 > 0 and sy2 > 0
    if not exact:  # infeasible target: keep Izz and Ixx − Iyy, lift sz to the minimum
        sz2 = min_box_m**2
        sx2 = max((Z + (Y - X)) / 2, 1e-12)
        sy2 = max((Z - (Y - X)) / 2, 1e-12)
    return {
        "center_mass_kg": m_Z,
        "arm_mass_kg": m_A,
        "body_size_m": [math.sqrt(sx2), math.sqrt(sy2), math.sqrt(sz2)],
        "rotor_height_m": 0.0,
        "exact": exact,
    }


def base_updates(dt_s: float = 0.001, integrator: str = "rk4", controller: str = "pid",
                 rate_hz: float | None = None, hover_z_m: float = 1.0) -> dict[str, Any]:
    """crazyflie preset, no wind, no ground, starting at the hover set-point with rotors at hover."""
    ctrl: dict[str, Any] = {"controller": controller, "setpoint_position_m": [0.0, 0.0, hover_z_m]}
    # the controller period must be a whole number of physics steps
    ctrl["rate_hz"] = rate_hz if rate_hz is not None else min(500.0, 1.0 / dt_s)
    return {
        "run": {"telemetry_hz": 1.0 / dt_s},  # unused by step(); must divide the physics rate
        "wind": [],
        "ground": {"enabled": False},
        "initial": {"position_m": [0.0, 0.0, hover_z_m], "rotors_at_hover": True},
        "control": ctrl,
        "simulation": {"dt_s": dt_s, "integrator": integrator},
    }


def hover_scenario(**kw: Any) -> gustlab.Scenario:
    return gustlab.load_preset("crazyflie").with_updates(base_updates(**kw))


def describe(s: gustlab.Scenario) -> dict[str, Any]:
    return {
        "dt_s": s.simulation.dt_s,
        "integrator": s.simulation.integrator,
        "controller": f"{s.control.controller} @ {s.control.rate_hz:g} Hz",
    }


def bench(n: int, seconds: float, threads: int = 0, **kw: Any) -> dict[str, Any]:
    """Build N hovering vehicles, step them ``seconds`` of simulated time in one engine call
    (``threads`` = 0: all cores)."""
    t0 = time.perf_counter()
    s = hover_scenario(**kw)
    sim = gustlab.Simulator(s, n=n, threads=threads)
    sim.step(1)  # first call: nothing to compile, but keep start-up and run apart like the peers
    startup = time.perf_counter() - t0
    steps = sim.steps_for(seconds)
    t1 = time.perf_counter()
    sim.step(steps)
    wall = time.perf_counter() - t1
    st = sim.state
    err = float(np.max(np.linalg.norm(st["p_W"] - np.array([0.0, 0.0, 1.0]), axis=1)))
    return {
        "sim": "gustlab", "version": version(), "n": n, "steps": steps, "wall_s": wall,
        "startup_s": startup, "compile_s": 0.0, "sim_time_s": steps * s.simulation.dt_s,
        "hover_error_m": err, "ok": bool(np.all(st["status"] == 0)), "threads": threads, **describe(s),
    }
