"""crazyflow 0.4 side (JAX on CPU): `Sim` with its defaults (cf21B_500 drone, first-principles
dynamics, Euler, 500 Hz = 2 ms) in two modes:

- ``attitude``: its default onboard controller (Mellinger attitude → force/torque → rotor speeds),
  commanded a level attitude at hover thrust;
- ``rotor_vel``: uncontrolled rollout, rotor speeds held at hover.

Timed as its fastest CPU path: one fused `sim.step(n)` (jit-compiled `lax.scan`), after a first call
that compiles (reported separately). Commands are put on the device first: plain numpy commands
make crazyflow retrace/recompile.
"""

from __future__ import annotations

import time
from importlib.metadata import version as _v
from typing import Any

import numpy as np


def version() -> str:
    return _v("crazyflow")


def bench(n: int, seconds: float, mode: str = "attitude", fused: bool = True) -> dict[str, Any]:
    import jax
    import jax.numpy as jnp
    from crazyflow.control import Control
    from crazyflow.sim import Sim

    t0 = time.perf_counter()
    control = Control.attitude if mode == "attitude" else Control.rotor_vel
    sim = Sim(n_worlds=n, n_drones=1, control=control, device="cpu")
    mass = float(np.asarray(sim.data.params.mass).reshape(-1)[0])
    g = float(-np.asarray(sim.data.params.gravity_vec).reshape(-1)[2])
    from crazyflow.control.transform import motor_force2rotor_vel

    # start hovering at 1 m with the rotors already at hover speed (crazyflow starts them at 0)
    w_hover = motor_force2rotor_vel(jnp.full((n, 1, 4), mass * g / 4.0), sim.data.params.rpm2thrust)
    st = sim.data.states.replace(pos=sim.data.states.pos.at[..., 2].set(1.0), rotor_vel=w_hover)
    sim.data = sim.data.replace(states=st)
    if control == Control.attitude:
        sim.attitude_control(jax.device_put(jnp.zeros((n, 1, 4)).at[..., 3].set(mass * g), sim.device))
    else:
        sim.rotor_vel_control(jax.device_put(w_hover, sim.device))
    startup = time.perf_counter() - t0
    steps = int(round(seconds * sim.freq))
    chunk = steps if fused else 1
    t_c = time.perf_counter()
    sim.step(chunk)  # compile (+ one run)
    jax.block_until_ready(sim.data.states.pos)
    compile_s = time.perf_counter() - t_c
    t1 = time.perf_counter()
    for _ in range(steps // chunk):
        sim.step(chunk)
    jax.block_until_ready(sim.data.states.pos)
    wall = time.perf_counter() - t1
    p = np.asarray(sim.data.states.pos).reshape(n, 3)
    err = float(np.max(np.abs(p[:, 2] - 1.0)))
    sim.close()
    return {"sim": "crazyflow", "version": version(), "n": n, "steps": steps, "wall_s": wall,
            "startup_s": startup, "compile_s": compile_s, "sim_time_s": steps / sim.freq,
            "dt_s": 1.0 / sim.freq, "integrator": "euler (default)", "mode": mode, "fused": fused,
            "controller": ("Mellinger attitude @ 500 Hz" if mode == "attitude" else "none (rotor_vel held)"),
            "hover_error_m": err, "ok": bool(np.isfinite(err) and err < 0.5)}
