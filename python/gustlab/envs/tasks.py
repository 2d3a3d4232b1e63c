"""The three tasks: their wind, episode draws, reward and termination.

All positions here are in an episode's task frame T (see :mod:`.frames`), metres, z up; the arena
centre is c_T = (0, 0, ``altitude_m``).

**Reward** per action step (every task), with e = position error to the target (m), v the
velocity (m/s), ω the body rates (rad/s) and R the arena radius (m)::

    r = 1 − ‖e‖/R − 0.02 s/m·‖v‖ − 0.01 s/rad·‖ω‖        (in the arena: r ≤ 1)
      − crash_penalty                                     (on the step that terminates by a crash,
                                                           divergence or leaving the arena)
      + waypoint_bonus                                    (Waypoints: on the step a waypoint is reached)

**Termination**: the engine reports a crash (ground contact too fast or too tilted) or a
divergence; or the vehicle leaves the arena, ‖p_T − c_T‖ > R; or (Waypoints) the last waypoint
is reached. **Truncation**: the episode's time limit ``episode_s``.

**Domain randomisation**, drawn per episode from the environment's seeded ``np_random``: the wind
direction (the task frame's turn ψ ~ U[0, 2π)), the thrust gain g ~ U[1 − ε, 1 + ε] of the action
mapping (ε = ``thrust_gain_spread``), the initial state (position offset, velocity, roll, pitch,
heading), the waypoints; and the engine's random streams (turbulence) by a drawn seed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

#: Reward weights (documented above).
VELOCITY_WEIGHT_S_PER_M = 0.02
RATE_WEIGHT_S_PER_RAD = 0.01


@dataclass(frozen=True)
class Task:
    """What an environment asks of the vehicle. Every length in m, speed in m/s, time in s."""

    name: str
    wind: tuple[dict[str, Any], ...]
    episode_s: float
    arena_radius_m: float = 5.0
    altitude_m: float = 10.0
    start_offset_m: float = 1.0  # initial position offset, per axis, U[−x, x]
    start_speed_mps: float = 0.5  # initial velocity, per axis, U[−x, x]
    start_tilt_deg: float = 10.0  # initial roll and pitch, U[−x, x]
    start_yaw_deg: float = 180.0  # initial heading in the task frame, U[−x, x]
    crash_penalty: float = 10.0
    waypoints: int = 0  # > 0: a sequence of this many targets
    waypoint_spread_m: tuple[float, float, float] = (3.0, 3.0, 1.5)
    waypoint_radius_m: float = 0.5
    waypoint_bonus: float = 10.0

    def __post_init__(self) -> None:
        from ..errors import ConfigError

        for name in ("episode_s", "arena_radius_m", "altitude_m", "waypoint_radius_m"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise ConfigError(f"task_options.{name}", v, "a finite number > 0")
        for name in ("start_offset_m", "start_speed_mps", "start_tilt_deg", "start_yaw_deg", "crash_penalty", "waypoint_bonus"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ConfigError(f"task_options.{name}", v, "a finite number ≥ 0")
        if isinstance(self.waypoints, bool) or not isinstance(self.waypoints, int) or self.waypoints < 0:
            raise ConfigError("task_options.count", self.waypoints, "an integer ≥ 1")

    @property
    def centre_T(self) -> np.ndarray:
        return np.array([0.0, 0.0, self.altitude_m])

    def draw_targets(self, rng: np.random.Generator) -> np.ndarray:
        """(K, 3) targets of one episode, task frame (K = 1 without waypoints)."""
        if self.waypoints == 0:
            return self.centre_T[None, :].copy()
        spread = np.asarray(self.waypoint_spread_m)
        return self.centre_T + rng.uniform(-1.0, 1.0, size=(self.waypoints, 3)) * spread


def hover_in_wind(mean_wind_mps: float = 3.0, turbulence_mps: float = 5.0, gust_mps: float = 3.0, **fields: Any) -> Task:
    """Hold a point 10 m up for 10 s in a steady wind + Dryden turbulence + a 1 − cos gust at 4 s.
    ``fields``: any other :class:`Task` field (``episode_s``, ``start_yaw_deg``, …)."""
    return replace(Task(
        "HoverInWind",
        wind=(
            {"type": "constant", "velocity_mps": [mean_wind_mps, 0.0, 0.0]},
            {"type": "dryden", "wind_speed_20ft_mps": turbulence_mps, "direction_deg": 0.0,
             "altitude_m": -1.0, "min_airspeed_mps": 1.0},
            {"type": "gust", "amplitude_mps": gust_mps, "direction_deg": 90.0, "start_s": 4.0,
             "rise_time_s": 1.0, "hold": False},
        ),
        episode_s=10.0,
    ), **fields)


def waypoints(turbulence_mps: float = 3.0, count: int = 4, **fields: Any) -> Task:
    """Fly through ``count`` waypoints (reach each within 0.5 m) in Dryden turbulence, 20 s."""
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        from ..errors import ConfigError

        raise ConfigError("task_options.count", count, "an integer ≥ 1")
    return replace(Task(
        "Waypoints",
        wind=({"type": "dryden", "wind_speed_20ft_mps": turbulence_mps, "direction_deg": 0.0,
               "altitude_m": -1.0, "min_airspeed_mps": 1.0},),
        episode_s=20.0,
        arena_radius_m=8.0,
        waypoints=count,
    ), **fields)


def gust_rejection(gust_mps: float = 6.0, start_s: float = 1.0, rise_time_s: float = 0.5, **fields: Any) -> Task:
    """Start in hover at the target; a 1 − cos gust (peak ``gust_mps``) hits at 1 s; hold for 5 s."""
    return replace(Task(
        "GustRejection",
        wind=({"type": "gust", "amplitude_mps": gust_mps, "direction_deg": 0.0, "start_s": start_s,
               "rise_time_s": rise_time_s, "hold": False},),
        episode_s=5.0,
        start_offset_m=0.05,
        start_speed_mps=0.05,
        start_tilt_deg=1.0,
    ), **fields)


TASKS: dict[str, Callable[..., Task]] = {"HoverInWind": hover_in_wind, "Waypoints": waypoints, "GustRejection": gust_rejection}


def norm3(v: Sequence[Any], sqrt: Callable[[Any], Any]) -> Any:
    """The norm of a 3-vector given as columns (floats or arrays (N,), see :mod:`.frames`),
    summed in a fixed order; ``sqrt`` is ``math.sqrt`` or ``np.sqrt`` (both correctly rounded)."""
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])


def step_reward(task: Task, e_T: Sequence[Any], v_T: Sequence[Any], w_B: Sequence[Any], sqrt: Callable[[Any], Any]) -> Any:
    """The shaping part of the reward (see the module doc), of columns."""
    return (
        1.0
        - norm3(e_T, sqrt) / task.arena_radius_m
        - VELOCITY_WEIGHT_S_PER_M * norm3(v_T, sqrt)
        - RATE_WEIGHT_S_PER_RAD * norm3(w_B, sqrt)
    )


def out_of_arena(task: Task, p_T: Sequence[Any], sqrt: Callable[[Any], Any]) -> Any:
    """Whether positions (columns) are outside the arena sphere."""
    c = task.centre_T
    return norm3((p_T[0] - c[0], p_T[1] - c[1], p_T[2] - c[2]), sqrt) > task.arena_radius_m
