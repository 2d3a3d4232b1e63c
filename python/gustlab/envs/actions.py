"""Action modes: how a normalised action a ∈ [−1, 1]^k becomes engine commands.

Every mode maps a = 0 to hover (for the nominal vehicle), so an untrained policy starts near it.
``g`` is the episode's thrust gain (domain randomisation, 1 without it); h is the hover thrust as
a fraction of the largest collective thrust, s = min(h, 1 − h).

``rotor_speeds`` (k = rotor count): ω_k = √g · (ω_hover + a_k·Δω) rad/s, Δω = min(ω_max − ω_hover,
    ω_hover − ω_min); open loop, the engine clips to [ω_min, ω_max].
``rates`` (k = 4, through the ``pid`` rate loop): collective thrust fraction g·(h + a_0·s) of the
    largest thrust; roll, pitch rate a_1, a_2 × ``control.pid.max_rate_rad_s``; yaw rate a_3 ×
    ``control.max_yaw_rate_deg_s`` (body rates, FLU).
``attitude`` (k = 4, through the ``pid`` attitude and rate loops): thrust as ``rates``; roll and
    pitch set-points a_1, a_2 × ``control.max_tilt_deg``; yaw rate a_3 as ``rates`` (the heading
    set-point integrates it, starting at the episode's initial heading).

Actions are checked before anything is stepped: the shape must match, every entry must be finite
(NaN or ±inf raise :class:`ActionError`); entries outside [−1, 1] are clipped to it (``clip=True``,
the default, what policies with Gaussian heads need) or raise (``clip=False``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ConfigError, GustlabError

ACTION_MODES = ("rotor_speeds", "rates", "attitude")


class ActionError(GustlabError, ValueError):
    """An action a Gymnasium environment cannot take (wrong shape, non-finite, out of bounds)."""


def _index(entry: np.ndarray) -> str:
    return ", ".join(str(int(i)) for i in entry)


def check_action_mode(mode: Any) -> str:
    if mode not in ACTION_MODES:
        raise ConfigError("action_mode", mode, "one of: " + ", ".join(ACTION_MODES), reason="unknown action mode")
    return str(mode)


def control_section(mode: str) -> dict[str, Any]:
    """The scenario's ``control`` changes an action mode needs."""
    if mode == "rotor_speeds":
        return {"controller": "open-loop"}
    return {
        "controller": "pid",
        "keep_attitude": mode == "attitude",
        "keep_altitude": False,
        "keep_position": False,
    }


@dataclass(frozen=True)
class ActionScaling:
    """The nominal vehicle's figures the modes scale by."""

    mode: str
    n_rotors: int
    hover_speed_rad_s: float
    speed_step_rad_s: float  # Δω
    hover_thrust_fraction: float  # h

    @classmethod
    def of(cls, mode: str, model_info: dict[str, Any], speed_min_rad_s: float, speed_max_rad_s: float) -> ActionScaling:
        n = int(model_info["rotor_position_B_m"].shape[0])
        w_h = float(model_info["hover_speed_rad_s"])
        h = float(model_info["hover_thrust_per_rotor_n"]) / float(model_info["rotor_thrust_max_n"])
        return cls(mode, n, w_h, min(speed_max_rad_s - w_h, w_h - speed_min_rad_s), h)

    @property
    def size(self) -> int:
        return self.n_rotors if self.mode == "rotor_speeds" else 4

    def check(self, action: Any, n_envs: int | None, clip: bool) -> np.ndarray:
        """The action as float64 (N, k) (or (k,) → (1, k) when ``n_envs`` is None), clipped or refused."""
        want = (self.size,) if n_envs is None else (n_envs, self.size)
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError) as err:
            raise ActionError(f"action: got {type(action).__name__} that is not a numeric array ({err}); allowed an array of shape {want}") from None
        if a.shape != want:
            raise ActionError(f"action: got shape {a.shape}; allowed shape {want} ({self.mode} mode)")
        if not np.isfinite(a).all():
            bad = np.argwhere(~np.isfinite(a))[0]
            raise ActionError(f"action[{_index(bad)}]: got {a[tuple(bad)]}; allowed finite numbers in [-1, 1]")
        if not clip and ((a < -1.0).any() or (a > 1.0).any()):
            bad = np.argwhere((a < -1.0) | (a > 1.0))[0]
            raise ActionError(f"action[{_index(bad)}]: got {float(a[tuple(bad)])!r}; allowed -1 <= a <= 1 (clip_actions=False)")
        # np.minimum/np.maximum: np.clip's wrapper costs more than the work for one env
        return np.minimum(np.maximum(a, -1.0), 1.0).reshape(-1, self.size)

    def rotor_speeds_rad_s(self, a: np.ndarray, gain: np.ndarray) -> np.ndarray:
        """(N, n) rotor speed commands of ``rotor_speeds`` actions (N, n)."""
        return np.sqrt(gain)[:, None] * (self.hover_speed_rad_s + a * self.speed_step_rad_s)

    def manual(self, a: np.ndarray, gain: np.ndarray) -> np.ndarray:
        """(N, 4) engine stick inputs (thrust 0..1, roll, pitch, yaw rate −1..1) of ``rates`` /
        ``attitude`` actions (N, 4)."""
        h = self.hover_thrust_fraction
        out = a.copy()
        out[:, 0] = np.minimum(np.maximum(gain * (h + a[:, 0] * min(h, 1.0 - h)), 0.0), 1.0)
        return out
