"""PyFlyt 0.29 side: `Aviary` with `quadx` drones (PyBullet, 240 Hz physics, 120 Hz control),
flight mode 7 (its position-hold cascade: x, y, yaw, z), hovering at its start point.

PyFlyt's motor noise is biased (`np_random.normal(*shape)` draws with mean 4): noise_ratio is set to
0 on every drone so the hover is steady. No batching: N drones share one PyBullet world.
"""

from __future__ import annotations

import time
from importlib.metadata import version as _v
from typing import Any

import numpy as np


def version() -> str:
    return _v("pyflyt")


def bench(n: int, seconds: float) -> dict[str, Any]:
    from PyFlyt.core import Aviary

    t0 = time.perf_counter()
    side = int(np.ceil(np.sqrt(n)))
    start = np.array([[(i % side) * 1.0, (i // side) * 1.0, 1.0] for i in range(n)])
    env = Aviary(start_pos=start, start_orn=np.zeros((n, 3)), drone_type="quadx", render=False, seed=0)
    for d in env.drones:
        d.motors.noise_ratio[:] = 0.0
    env.set_mode(7)  # position hold; set-point = start position, yaw 0
    env.set_all_setpoints(np.column_stack([start[:, 0], start[:, 1], np.zeros(n), start[:, 2]]))
    startup = time.perf_counter() - t0
    t_c = time.perf_counter()
    env.step()  # first step compiles PyFlyt's numba kernels
    compile_s = time.perf_counter() - t_c
    per_call = env.updates_per_step  # physics steps per Aviary.step()
    calls = int(round(seconds * env.physics_hz / per_call))
    s0 = env.physics_steps
    t1 = time.perf_counter()
    for _ in range(calls):
        env.step()
    wall = time.perf_counter() - t1
    steps = env.physics_steps - s0
    pos = np.array([env.state(i)[-1] for i in range(n)])
    err = float(np.max(np.linalg.norm(pos - start, axis=1)))
    env.disconnect()
    return {"sim": "pyflyt", "version": version(), "n": n, "steps": steps, "wall_s": wall,
            "startup_s": startup, "compile_s": compile_s, "sim_time_s": steps / env.physics_hz,
            "dt_s": 1.0 / env.physics_hz, "integrator": "PyBullet (semi-implicit Euler)",
            "controller": f"quadx mode 7 (position hold) @ {env.physics_hz // per_call} Hz",
            "hover_error_m": err, "ok": bool(err < 0.5)}
