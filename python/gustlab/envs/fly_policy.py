"""``gustlab fly --policy FILE``: fly a saved policy in its environment and summarise the episodes."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from ..errors import ConfigError
from .policies import MlpPolicy


def fly_policy(path: str | os.PathLike[str], episodes: int = 8, seed: int = 0, threads: int = 0) -> dict[str, Any]:
    """Run ``episodes`` episodes (one per environment of a vector env, seeds ``seed + i``) of the
    policy in ``path`` to their end; returns per-episode return, length, outcome and the RMS
    position error (m), and their means."""
    from . import ENV_IDS, make_vec

    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes < 1:
        raise ConfigError("--episodes", episodes, "an integer ≥ 1")
    policy = MlpPolicy.load(path)
    if policy.env_id not in ENV_IDS:
        raise ConfigError("policy.env_id", policy.env_id, "one of: " + ", ".join(ENV_IDS))
    venv = make_vec(policy.env_id, episodes, seed=seed, threads=threads, **policy.env_kwargs)
    if venv.single_observation_space.shape != (policy.obs_size,) or venv.single_action_space.shape != (policy.action_size,):
        raise ConfigError("policy", os.fspath(path), f"a policy for observations {venv.single_observation_space.shape} and "
                          f"actions {venv.single_action_space.shape} (it has {policy.obs_size} → {policy.action_size})")
    obs, _ = venv.reset()
    total, length, sq_err = np.zeros(episodes), np.zeros(episodes, dtype=int), np.zeros(episodes)
    outcome = np.full(episodes, "", dtype=object)
    alive = np.ones(episodes, dtype=bool)
    while alive.any():
        obs, reward, term, trunc, _ = venv.step(policy(obs))
        total += reward * alive
        length += alive
        sq_err += np.sum(obs[:, 0:3].astype(float) ** 2, axis=1) * alive
        status = venv.episodes.batch.kinematics()[1]
        for i in np.flatnonzero(alive & (term | trunc)):
            outcome[i] = "time limit" if trunc[i] else ("crashed" if status[i] else "terminated")
        alive &= ~(term | trunc)
    rms = np.sqrt(sq_err / np.maximum(length, 1))
    return {
        "policy": os.fspath(path), "env_id": policy.env_id, "env_kwargs": policy.env_kwargs, "seed": seed,
        "episodes": [
            {"seed": seed + i, "return": float(total[i]), "steps": int(length[i]), "outcome": str(outcome[i]),
             "rms_position_error_m": float(rms[i])}
            for i in range(episodes)
        ],
        "mean_return": float(total.mean()), "mean_steps": float(length.mean()),
        "mean_rms_position_error_m": float(rms.mean()),
        "time_limit_fraction": float(np.mean(outcome == "time limit")),
    }


def print_policy_summary(summary: dict[str, Any]) -> None:
    print(f"{summary['policy']}: {summary['env_id']} {summary['env_kwargs']}, {len(summary['episodes'])} episode(s), seeds "
          f"{summary['seed']}…")
    print(f"{'seed':>6}{'return':>10}{'steps':>8}{'rms err m':>11}  outcome")
    for e in summary["episodes"]:
        print(f"{e['seed']:>6}{e['return']:>10.1f}{e['steps']:>8}{e['rms_position_error_m']:>11.3f}  {e['outcome']}")
    print(f"mean return {summary['mean_return']:.1f}, mean RMS position error {summary['mean_rms_position_error_m']:.3f} m, "
          f"{100 * summary['time_limit_fraction']:.0f} % reached the time limit")
