"""One environment through the plain Gymnasium API (an :class:`EpisodeBatch` of N = 1)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from ..errors import ConfigError
from .core import EpisodeBatch, obs_high
from .tasks import TASKS


def make_task(task: Any, task_options: dict[str, Any] | None) -> Any:
    if task not in TASKS:
        raise ConfigError("task", task, "one of: " + ", ".join(TASKS), reason="unknown task")
    try:
        return TASKS[task](**(task_options or {}))
    except TypeError as err:
        raise ConfigError("task_options", task_options, f"keyword arguments of the {task} task ({err})") from None


class GustlabEnv(gym.Env[np.ndarray, np.ndarray]):
    """A gustlab task for one vehicle.

    ``task``: "HoverInWind", "Waypoints" or "GustRejection" (``task_options``: the task's
    keyword arguments, e.g. ``{"gust_mps": 8.0}``); ``airframe``: any preset name (``gustlab
    presets``), flown in physical fidelity; ``action_mode``: "rotor_speeds", "rates" or
    "attitude" (scaling in :mod:`gustlab.envs.actions`); ``action_hz``: policy rate (physics RK4
    at 1 kHz); ``randomize``: per-episode domain randomisation (:mod:`gustlab.envs.tasks`);
    ``clip_actions``: clip out-of-bounds actions (True) or raise. Observation, reward,
    termination: :mod:`gustlab.envs.core` and :mod:`gustlab.envs.tasks`.
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(
        self,
        task: str = "HoverInWind",
        *,
        airframe: str = "f450",
        action_mode: str = "attitude",
        action_hz: float = 100.0,
        randomize: bool = True,
        thrust_gain_spread: float = 0.1,
        clip_actions: bool = True,
        task_options: dict[str, Any] | None = None,
        render_mode: str | None = None,
    ) -> None:
        if render_mode is not None:
            raise ConfigError("render_mode", render_mode, "None (fly a saved policy with `gustlab fly --policy` or watch it with `gustlab serve`)")
        self.episodes = EpisodeBatch(
            make_task(task, task_options), 1, airframe=airframe, action_mode=action_mode, action_hz=action_hz,
            randomize=randomize, thrust_gain_spread=thrust_gain_spread, clip_actions=clip_actions, threads=1,
        )
        k = self.episodes.scaling.size
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(k,), dtype=np.float32)
        self.observation_space = gym.spaces.Box(-obs_high(k), obs_high(k), dtype=np.float32)
        self._started = False

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self.episodes.reset([0], [self.np_random])
        self._started = True
        obs, _, _, _ = self.episodes.observe(None, None)
        return obs[0], {}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if not self._started:
            raise gym.error.ResetNeeded("call reset() before step()")
        a = self.episodes.check_action(action, vector=False)
        self.episodes.advance(a)
        obs, reward, terminated, truncated = self.episodes.observe(a, None)
        return obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]), {}
