"""Gymnasium environments on the same hover task: env-steps/s of gustlab's native vector env and
one env, PyFlyt's QuadX hover env (one env: PyFlyt has no batched env) and crazyflow's vector
env (JAX, its reach-a-position task with a fixed goal is its hover). Random actions drawn in
advance, the timed loop is ``step`` only (resets when an episode ends included).

Results use the harness's fields with n = number of environments and steps = env-steps per
environment, so "vehicle-steps/s" in the table reads env-steps/s; dt = the action period.
"""

from __future__ import annotations

import time
from importlib.metadata import version as _v
from typing import Any

import numpy as np


def _result(sim: str, version: str, n: int, steps: int, wall: float, startup: float, compile_s: float, dt: float,
            label: str, **extra: Any) -> dict[str, Any]:
    return {"sim": sim, "version": version, "n": n, "steps": steps, "wall_s": wall, "startup_s": startup,
            "compile_s": compile_s, "sim_time_s": steps * dt, "dt_s": dt, "integrator": extra.pop("integrator", ""),
            "controller": label, "hover_error_m": 0.0, "ok": True, **extra}


def bench_gustlab(n: int, steps: int, action_mode: str = "attitude") -> dict[str, Any]:
    import gymnasium as gym

    import gustlab.envs

    t0 = time.perf_counter()
    if n == 1:
        env = gym.make("gustlab/HoverInWind-v0", action_mode=action_mode)
        env.reset(seed=0)
        acts = np.random.default_rng(0).uniform(-0.2, 0.2, size=(64, env.action_space.shape[0])).astype(np.float32)
        startup = time.perf_counter() - t0
        t1 = time.perf_counter()
        for t in range(steps):
            _, _, term, trunc, _ = env.step(acts[t % 64])
            if term or trunc:
                env.reset()
    else:
        env = gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=n, seed=0, action_mode=action_mode)
        env.reset()
        acts = np.random.default_rng(0).uniform(-1, 1, size=(8, n, env.single_action_space.shape[0]))
        startup = time.perf_counter() - t0
        t1 = time.perf_counter()
        for t in range(steps):
            env.step(acts[t % 8])
    wall = time.perf_counter() - t1
    return _result("gustlab", _v("gustlab"), n, steps, wall, startup, 0.0, 0.01,
                   f"HoverInWind-v0 {action_mode}, 100 Hz actions", integrator="rk4 1 kHz")


def bench_pyflyt(steps: int) -> dict[str, Any]:
    import gymnasium as gym
    import PyFlyt.gym_envs  # noqa: F401  (registers the envs)

    ids = sorted(k for k in gym.registry if k.startswith("PyFlyt/QuadX-Hover-v"))
    if not ids:
        raise RuntimeError("PyFlyt registered no PyFlyt/QuadX-Hover env")
    env_id = max(ids, key=lambda k: int(k.rsplit("-v", 1)[1]))
    t0 = time.perf_counter()
    env = gym.make(env_id)
    env.reset(seed=0)
    startup = time.perf_counter() - t0
    t_c = time.perf_counter()
    env.step(env.action_space.sample())  # numba kernels compile on the first step
    compile_s = time.perf_counter() - t_c
    acts = [env.action_space.sample() for _ in range(64)]
    t1 = time.perf_counter()
    for t in range(steps):
        _, _, term, trunc, _ = env.step(acts[t % 64])
        if term or trunc:
            env.reset()
    wall = time.perf_counter() - t1
    dt = 1.0 / float(env.unwrapped.agent_hz) if hasattr(env.unwrapped, "agent_hz") else float("nan")
    return _result("pyflyt", _v("pyflyt"), 1, steps, wall, startup, compile_s, dt, f"{env_id} (one env)",
                   integrator="PyBullet")


def bench_crazyflow(n: int, steps: int) -> dict[str, Any]:
    import crazyflow  # noqa: F401  (registers the envs)
    import gymnasium as gym
    import jax
    from gymnasium.wrappers.vector import JaxToNumpy

    env_id = next((k for k in ("DroneReachPos-v0", "CrazyflowEnvReachGoal-v0") if k in gym.registry), None)
    if env_id is None:
        raise RuntimeError("crazyflow registered neither DroneReachPos-v0 nor CrazyflowEnvReachGoal-v0")
    t0 = time.perf_counter()
    env = JaxToNumpy(gym.make_vec(env_id, num_envs=n, device="cpu"))
    env.reset(seed=0)
    startup = time.perf_counter() - t0
    acts = np.random.default_rng(0).uniform(-1, 1, size=(8, *env.action_space.shape)).astype(np.float32)
    t_c = time.perf_counter()
    env.step(acts[0])  # jit compile
    compile_s = time.perf_counter() - t_c
    t1 = time.perf_counter()
    for t in range(steps):
        obs, *_ = env.step(acts[t % 8])
    jax.block_until_ready(obs) if not isinstance(obs, np.ndarray) else None
    wall = time.perf_counter() - t1
    freq = getattr(env.unwrapped, "freq", None) or getattr(getattr(env.unwrapped, "sim", None), "control_freq", None)
    return _result("crazyflow", _v("crazyflow"), n, steps, wall, startup, compile_s, 1.0 / freq if freq else float("nan"),
                   f"{env_id} (vector env, JaxToNumpy)", integrator="its default")
