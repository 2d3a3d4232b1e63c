"""Policies that need no learning library: a saved numpy MLP, and a hand-written position hold.

A saved policy (``.npz``) is a multilayer perceptron with its environment: ``gustlab fly
--policy FILE`` rebuilds the environment and flies it, with numpy alone (a policy trained with
stable-baselines3 is exported to this format by ``examples/04_train_hover_ppo.py``).

File keys: ``format`` ("gustlab-mlp-policy-1"), ``env_id``, ``env_kwargs`` (JSON), ``obs_mean``
and ``obs_std`` (observation normalisation, (d,)), ``clip_obs`` (normalised observations clipped to
±clip_obs), ``activation`` ("tanh" or "relu", between layers), ``layers`` (L) and ``w0``, ``b0`` …
``w{L-1}``, ``b{L-1}`` with ``w_i`` of shape (in, out). The action is the last layer's output (no
squashing; the environment clips it to [−1, 1]).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import ConfigError

POLICY_FORMAT = "gustlab-mlp-policy-1"
_ACTIVATIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {"tanh": np.tanh, "relu": lambda x: np.maximum(x, 0.0)}


@dataclass
class MlpPolicy:
    """action (N, k) = MLP(clip((obs − mean) / std, ±clip_obs)); weights ``w_i`` (in, out)."""

    env_id: str
    env_kwargs: dict[str, Any]
    weights: list[np.ndarray]
    biases: list[np.ndarray]
    obs_mean: np.ndarray
    obs_std: np.ndarray
    clip_obs: float = 10.0
    activation: str = "tanh"
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.activation not in _ACTIVATIONS:
            raise ConfigError("activation", self.activation, "one of: " + ", ".join(_ACTIVATIONS))
        if not self.weights or len(self.weights) != len(self.biases):
            raise ConfigError("layers", len(self.weights), "≥ 1 layer, one bias per weight matrix")
        size = self.obs_mean.shape[0]
        for i, (w, b) in enumerate(zip(self.weights, self.biases)):
            if w.ndim != 2 or w.shape[0] != size or b.shape != (w.shape[1],):
                raise ConfigError(f"w{i}", f"shape {w.shape} with bias {b.shape}", f"(in = {size}, out) and bias (out,)")
            size = w.shape[1]

    @property
    def obs_size(self) -> int:
        return int(self.obs_mean.shape[0])

    @property
    def action_size(self) -> int:
        return int(self.weights[-1].shape[1])

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        x = np.clip((np.asarray(obs, dtype=np.float64) - self.obs_mean) / self.obs_std, -self.clip_obs, self.clip_obs)
        act = _ACTIVATIONS[self.activation]
        for i, (w, b) in enumerate(zip(self.weights, self.biases)):
            x = x @ w + b
            if i < len(self.weights) - 1:
                x = act(x)
        return x

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the policy as ``.npz`` (atomically: temporary file, then rename)."""
        arrays: dict[str, Any] = {
            "format": np.array(POLICY_FORMAT), "env_id": np.array(self.env_id),
            "env_kwargs": np.array(json.dumps(self.env_kwargs)), "meta": np.array(json.dumps(self.meta)),
            "obs_mean": self.obs_mean, "obs_std": self.obs_std, "clip_obs": np.array(self.clip_obs),
            "activation": np.array(self.activation), "layers": np.array(len(self.weights)),
        }
        for i, (w, b) in enumerate(zip(self.weights, self.biases)):
            arrays[f"w{i}"], arrays[f"b{i}"] = w, b
        target = os.fspath(path)
        tmp = target + ".tmp.npz"
        np.savez(tmp, **arrays)
        os.replace(tmp, target)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> MlpPolicy:
        """Read a policy written by :meth:`save`; a file that is not one raises ConfigError."""
        try:
            with np.load(os.fspath(path), allow_pickle=False) as f:
                data = {k: f[k] for k in f.files}
        except (OSError, ValueError) as err:
            raise ConfigError("policy", os.fspath(path), f"a policy file (.npz) written by gustlab ({err})") from None
        if str(data.get("format", "")) != POLICY_FORMAT:
            raise ConfigError("policy.format", str(data.get("format", "<missing>")), f'"{POLICY_FORMAT}"')
        try:
            layers = int(data["layers"])
            return cls(
                env_id=str(data["env_id"]), env_kwargs=json.loads(str(data["env_kwargs"])),
                weights=[data[f"w{i}"].astype(np.float64) for i in range(layers)],
                biases=[data[f"b{i}"].astype(np.float64) for i in range(layers)],
                obs_mean=data["obs_mean"].astype(np.float64), obs_std=data["obs_std"].astype(np.float64),
                clip_obs=float(data["clip_obs"]), activation=str(data["activation"]),
                meta=json.loads(str(data.get("meta", "{}"))),
            )
        except KeyError as err:
            raise ConfigError(f"policy.{err.args[0]}", "<missing>", "present in a gustlab policy file") from None


class PositionHold:
    """A hand-written policy for the ``attitude`` action mode: a PD position loop in the task
    frame giving tilt and thrust, on top of gustlab's ``pid`` attitude loop. The reference an
    untrained or learned policy is compared with. ``obs`` (N, 18 + 4) → actions (N, 4)."""

    def __init__(self, hover_thrust_fraction: float, max_tilt_deg: float, gravity_mps2: float = 9.81,
                 kp_xy: float = 1.0, kd_xy: float = 1.6, kp_z: float = 2.0, kd_z: float = 2.4) -> None:
        self.h = hover_thrust_fraction
        self.s = min(self.h, 1.0 - self.h)
        self.max_tilt = math.radians(max_tilt_deg)
        self.g = gravity_mps2
        self.kp_xy, self.kd_xy, self.kp_z, self.kd_z = kp_xy, kd_xy, kp_z, kd_z

    @classmethod
    def for_env(cls, env: Any) -> PositionHold:
        """For a :class:`GustlabEnv` or :class:`GustlabVectorEnv` (unwrapped or not) in attitude mode."""
        episodes = env.unwrapped.episodes if hasattr(env, "unwrapped") else env.episodes
        if episodes.action_mode != "attitude":
            raise ConfigError("action_mode", episodes.action_mode, '"attitude" (PositionHold commands tilt and thrust)')
        sc = episodes.scenario
        return cls(episodes.scaling.hover_thrust_fraction, sc.control.max_tilt_deg, sc.simulation.gravity_mps2)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        o = np.atleast_2d(np.asarray(obs, dtype=np.float64))
        e, v, r = o[:, 0:3], o[:, 3:6], o[:, 6:15]
        a_x = -self.kp_xy * e[:, 0] - self.kd_xy * v[:, 0]
        a_y = -self.kp_xy * e[:, 1] - self.kd_xy * v[:, 1]
        a_z = -self.kp_z * e[:, 2] - self.kd_z * v[:, 2]
        yaw = np.arctan2(r[:, 3], r[:, 0])
        a_fwd = np.cos(yaw) * a_x + np.sin(yaw) * a_y
        a_left = -np.sin(yaw) * a_x + np.cos(yaw) * a_y
        # Positive pitch tilts the thrust forward (+x body), positive roll toward −y (conventions.md).
        pitch, roll = np.arctan(a_fwd / self.g), -np.arctan(a_left / self.g)
        cos_tilt = np.maximum(r[:, 8], 0.5)
        thrust = self.h * (1.0 + a_z / self.g) / cos_tilt
        out = np.stack([(thrust - self.h) / self.s, roll / self.max_tilt, pitch / self.max_tilt, np.zeros(len(o))], axis=1)
        out = np.clip(out, -1.0, 1.0)
        return out[0] if np.ndim(obs) == 1 else out
