"""Gymnasium environments on the gustlab engine.

Importing this module registers, for Gymnasium 1.x::

    gustlab/HoverInWind-v0     hold a point in steady wind + Dryden turbulence + a 1 − cos gust
    gustlab/Waypoints-v0       fly through a sequence of waypoints in Dryden turbulence
    gustlab/GustRejection-v0   recover from a strong 1 − cos gust

Each takes ``airframe`` (any preset), ``action_mode`` ("rotor_speeds", "rates", "attitude"),
``action_hz``, ``randomize``, ``thrust_gain_spread``, ``clip_actions`` and ``task_options``::

    import gymnasium as gym, gustlab.envs
    env = gym.make("gustlab/HoverInWind-v0", airframe="crazyflie")
    venv = gustlab.envs.make_vec("gustlab/HoverInWind-v0", num_envs=4096, seed=0)

``make_vec`` (or ``gym.make_vec(..., vectorization_mode="vector_entry_point")``) builds the
native :class:`GustlabVectorEnv`: all N environments in one engine batch.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from .actions import ACTION_MODES, ActionError
from .single import GustlabEnv
from .tasks import TASKS
from .vector import GustlabVectorEnv

__all__ = ["ACTION_MODES", "ActionError", "ENV_IDS", "GustlabEnv", "GustlabVectorEnv", "TASKS", "make_vec"]

ENV_IDS = tuple(f"gustlab/{name}-v0" for name in TASKS)

for _name, _id in zip(TASKS, ENV_IDS):
    if _id not in gym.registry:
        gym.register(
            id=_id,
            entry_point="gustlab.envs.single:GustlabEnv",
            vector_entry_point="gustlab.envs.vector:GustlabVectorEnv",
            kwargs={"task": _name},
            disable_env_checker=False,
        )


def make_vec(env_id: str, num_envs: int, seed: int | None = None, **kwargs: Any) -> GustlabVectorEnv:
    """The native vector environment of a registered gustlab id, its generators seeded ``seed + i``."""
    from ..errors import ConfigError

    if env_id not in ENV_IDS:
        raise ConfigError("env_id", env_id, "one of: " + ", ".join(ENV_IDS), reason="not a gustlab environment")
    task = env_id.split("/")[1].rsplit("-v", 1)[0]
    return GustlabVectorEnv(num_envs, task, seed=seed, **kwargs)
