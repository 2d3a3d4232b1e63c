"""The native vector environment: N environments in one engine batch, stepped by one call.

Gymnasium 1.x autoreset semantics, ``autoreset_mode`` "next_step" (the default) or "same_step":

- NEXT_STEP: a step that ends an environment's episode (terminated or truncated) returns its last
  observation; the *next* ``step`` ignores that environment's action, starts its new episode and
  returns the reset observation with reward 0 and both flags False.
- SAME_STEP: the step that ends an episode starts the next one at once and returns the reset
  observation; the last one is in ``info["final_obs"]`` (rows with ``info["_final_obs"]`` True).
 Environment i draws from its own generator, seeded ``seed + i`` (or ``seed[i]``),
so it gives the same bits as a :class:`~gustlab.envs.single.GustlabEnv` reset with that seed and
reset again after each episode.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, cast

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ..errors import ConfigError
from .core import EpisodeBatch, obs_high
from .single import make_task


class GustlabVectorEnv(VectorEnv):
    """``num_envs`` environments of one task (arguments as :class:`~gustlab.envs.single.GustlabEnv`).

    Arrays in and out are numpy: actions (N, k), observations (N, 18 + k) float32, rewards (N,)
    float64, flags (N,) bool. ``threads``: engine threads (0 = all cores). ``seed``: seeds the
    environments' generators now (``reset(seed=…)`` reseeds them).
    """

    metadata: dict[str, Any] = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int,
        task: str = "HoverInWind",
        *,
        airframe: str = "f450",
        action_mode: str = "attitude",
        action_hz: float = 100.0,
        randomize: bool = True,
        thrust_gain_spread: float = 0.1,
        clip_actions: bool = True,
        task_options: dict[str, Any] | None = None,
        threads: int = 0,
        seed: int | Sequence[int] | None = None,
        autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP,
        render_mode: str | None = None,
    ) -> None:
        modes = {"next_step": AutoresetMode.NEXT_STEP, "same_step": AutoresetMode.SAME_STEP}
        mode = modes.get(autoreset_mode, autoreset_mode) if isinstance(autoreset_mode, str) else autoreset_mode
        if mode not in modes.values():
            raise ConfigError("autoreset_mode", autoreset_mode, "one of: " + ", ".join(modes) + " (or the AutoresetMode)")
        self.metadata = {**self.metadata, "autoreset_mode": mode}
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ConfigError("num_envs", num_envs, "an integer ≥ 1")
        if render_mode is not None:
            raise ConfigError("render_mode", render_mode, "None")
        self.num_envs = int(num_envs)
        self.episodes = EpisodeBatch(
            make_task(task, task_options), self.num_envs, airframe=airframe, action_mode=action_mode,
            action_hz=action_hz, randomize=randomize, thrust_gain_spread=thrust_gain_spread,
            clip_actions=clip_actions, threads=threads,
        )
        k = self.episodes.scaling.size
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, shape=(k,), dtype=np.float32)
        self.single_observation_space = gym.spaces.Box(-obs_high(k), obs_high(k), dtype=np.float32)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.render_mode = None
        self._rngs = self._generators(seed)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._started = False

    def _generators(self, seed: int | Sequence[int] | None) -> list[np.random.Generator]:
        if seed is None:
            return [seeding.np_random(None)[0] for _ in range(self.num_envs)]
        if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(cast(Sequence[int], seed))  # a bool here fails in list() as before
            if len(seeds) != self.num_envs:
                raise ConfigError("seed", f"{len(seeds)} seeds", f"an int or {self.num_envs} seeds (one per environment)")
        for s in seeds:
            if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0:
                raise ConfigError("seed", s, "an integer ≥ 0")
        return [seeding.np_random(int(s))[0] for s in seeds]

    def reset(
        self, *, seed: int | Sequence[int] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        if seed is not None:
            self._rngs = self._generators(seed)
        self.episodes.reset(np.arange(self.num_envs), self._rngs)
        self._autoreset[:] = False
        self._started = True
        obs, _, _, _ = self.episodes.observe(None, None)
        return obs, {}

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        if not self._started:
            raise gym.error.ResetNeeded("call reset() before step()")
        a = self.episodes.check_action(actions, vector=True)
        self.episodes.advance(a)
        if self.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP:
            obs, reward, terminated, truncated = self.episodes.observe(a, None)
            ended = terminated | truncated
            info: dict[str, Any] = {}
            if ended.any():
                restart = np.flatnonzero(ended)
                final = np.full(self.num_envs, None, dtype=object)
                for i in restart:
                    final[i] = obs[i].copy()
                self.episodes.reset(restart, self._rngs)
                obs[restart] = self.episodes.observe(None, None)[0][restart]
                info = {"final_obs": final, "_final_obs": ended}
            return obs, reward, terminated, truncated, info
        restart = np.flatnonzero(self._autoreset)
        if restart.size:  # those vehicles' stepped states are discarded: new episodes start now
            self.episodes.reset(restart, self._rngs)
        obs, reward, terminated, truncated = self.episodes.observe(a, ~self._autoreset)
        self._autoreset = terminated | truncated
        return obs, reward, terminated, truncated, {}

    @property
    def np_random_generators(self) -> list[np.random.Generator]:
        """Each environment's generator (environment i draws its episodes from entry i)."""
        return self._rngs
