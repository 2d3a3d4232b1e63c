"""RotorPy 3.0 side: single-vehicle `Multirotor` (scipy solve_ivp RK45 per step) with its
`SE3Control`, the torch `BatchedMultirotor` with `BatchedSE3Control`, and the per-rotor wrench
of its geometry for the cross-check.

The timed loop is RotorPy's own per-step work (trajectory → controller → vehicle.step), as
`rotorpy.simulate.simulate`/`simulate_batch` do it, without their history/IMU bookkeeping.
"""

from __future__ import annotations

import copy
import time
from importlib.metadata import version as _v
from typing import Any

import numpy as np
from rotorpy.vehicles.crazyflie_params import quad_params as CRAZYFLIE
from rotorpy.vehicles.multirotor import Multirotor

DT_S = 0.01  # RotorPy's default t_step (simulate(..., t_step=0.01) in its examples / Environment)


def version() -> str:
    return _v("rotorpy")


def params(**overrides: Any) -> dict[str, Any]:
    p = copy.deepcopy(CRAZYFLIE)
    p.update(overrides)
    return p


def hover_speed(p: dict[str, Any]) -> float:
    return float(np.sqrt(p["mass"] * 9.81 / (p["num_rotors"] * p["k_eta"])))


def initial_state(p: dict[str, Any], x0=(0.0, 0.0, 1.0)) -> dict[str, np.ndarray]:
    w = hover_speed(p)
    return {"x": np.array(x0, float), "v": np.zeros(3), "q": np.array([0.0, 0.0, 0.0, 1.0]),
            "w": np.zeros(3), "wind": np.zeros(3), "rotor_speeds": np.full(p["num_rotors"], w)}


def rotor_wrench_columns(p: dict[str, Any]) -> np.ndarray:
    """(4, n): per rotor, (F_z, τ_x, τ_y, τ_z) on the body per newton of that rotor's thrust,
    from RotorPy's own model: thrust +z at r_k, reaction torque +dir_k·k_m·ω² about +z."""
    cols = []
    for k, key in enumerate(p["rotor_pos"]):
        r = np.asarray(p["rotor_pos"][key], float)
        tau = np.cross(r, [0.0, 0.0, 1.0]) + np.array([0.0, 0.0, p["rotor_directions"][k] * p["k_m"] / p["k_eta"]])
        cols.append([1.0, *tau])
    return np.array(cols).T


# -- benchmarks ----------------------------------------------------------------------------
def bench_single(seconds: float, dt_s: float = DT_S) -> dict[str, Any]:
    from rotorpy.controllers.quadrotor_control import SE3Control
    from rotorpy.trajectories.hover_traj import HoverTraj

    t0 = time.perf_counter()
    p = params()
    vehicle = Multirotor(p, initial_state=initial_state(p))  # defaults: aero on, RK45
    ctrl = SE3Control(p)
    traj = HoverTraj(x0=np.array([0.0, 0.0, 1.0]))
    state = initial_state(p)
    startup = time.perf_counter() - t0
    steps = int(round(seconds / dt_s))
    t = 0.0
    t1 = time.perf_counter()
    for _ in range(steps):
        control = ctrl.update(t, state, traj.update(t))
        state = vehicle.step(state, control, dt_s)
        t += dt_s
    wall = time.perf_counter() - t1
    err = float(np.linalg.norm(state["x"] - np.array([0.0, 0.0, 1.0])))
    return {"sim": "rotorpy", "version": version(), "n": 1, "steps": steps, "wall_s": wall,
            "startup_s": startup, "compile_s": 0.0, "sim_time_s": steps * dt_s, "dt_s": dt_s,
            "integrator": "scipy RK45 (adaptive)", "controller": "SE3Control @ 100 Hz",
            "hover_error_m": err, "ok": bool(np.all(np.isfinite(state["x"])))}


def bench_batched(n: int, seconds: float, dt_s: float = DT_S, integrator: str = "rk4", idx_kind: str = "torch",
                  threads: int = 0) -> dict[str, Any]:
    """``threads``: torch intra-op threads (0 = torch's default, all cores)."""
    import torch
    from rotorpy.controllers.quadrotor_control import BatchedSE3Control
    from rotorpy.trajectories.hover_traj import BatchedHoverTraj
    from rotorpy.vehicles.multirotor import BatchedMultirotor, BatchedMultirotorParams
    from rotorpy.wind.default_winds import BatchedNoWind

    if threads:
        torch.set_num_threads(threads)
    t0 = time.perf_counter()
    dev = torch.device("cpu")
    p = params()
    bp = BatchedMultirotorParams([p] * n, n, dev)
    w = hover_speed(p)
    x0 = np.tile([0.0, 0.0, 1.0], (n, 1))
    state = {"x": torch.tensor(x0, dtype=torch.double), "v": torch.zeros(n, 3, dtype=torch.double),
             "q": torch.tensor([[0.0, 0.0, 0.0, 1.0]] * n, dtype=torch.double),
             "w": torch.zeros(n, 3, dtype=torch.double), "wind": torch.zeros(n, 3, dtype=torch.double),
             "rotor_speeds": torch.full((n, 4), w, dtype=torch.double)}
    vehicle = BatchedMultirotor(bp, n, copy.deepcopy(state), dev, integrator=integrator)
    ctrl = BatchedSE3Control(bp, n, dev)
    traj = BatchedHoverTraj(n, x0=x0)
    wind = BatchedNoWind(n)  # simulate_batch needs an explicit batched no-wind profile
    # running-drone indices: a torch tensor (a numpy index array makes every params[idxs] gather
    # go through torch's slow sequence-indexing path)
    idxs = torch.arange(n) if idx_kind == "torch" else np.arange(n)
    startup = time.perf_counter() - t0
    steps = int(round(seconds / dt_s))
    tt = np.zeros(n)
    t1 = time.perf_counter()
    with torch.no_grad():
        for _ in range(steps):
            state["wind"] = wind.update(tt, state["x"])
            control = ctrl.update(tt, state, traj.update(tt), idxs=idxs)
            state = vehicle.step(state, control, dt_s, idxs=idxs)
            tt = tt + dt_s
    wall = time.perf_counter() - t1
    err = float(torch.max(torch.linalg.norm(state["x"] - torch.tensor(x0), dim=1)))
    return {"sim": "rotorpy-batched", "version": version(), "n": n, "steps": steps, "wall_s": wall,
            "startup_s": startup, "compile_s": 0.0, "sim_time_s": steps * dt_s, "dt_s": dt_s,
            "integrator": f"torchdiffeq {integrator}", "controller": "BatchedSE3Control @ 100 Hz",
            "hover_error_m": err, "ok": bool(np.isfinite(err)),
            "threads": torch.get_num_threads()}
