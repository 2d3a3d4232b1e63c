"""The engine side of the environments: N episodes in one engine batch.

:class:`EpisodeBatch` is shared by the single environment (N = 1) and the native vector
environment (N = num_envs), so both run the same code: one engine call applies N actions, one
advances N vehicles by ``steps_per_action`` physics steps, one reads N states, and the
observation, reward and termination are element-wise numpy over N rows (:mod:`.frames`).
Environment i's randomness comes only from its own generator (``rngs[i]``), so row i of a vector
environment and a single environment seeded alike give the same bits.

Observation (float32, task frame T, see :mod:`.frames`), ``18 + k`` entries::

    [0:3]    e_T   position − target, m
    [3:6]    v_T   velocity, m/s
    [6:15]   R_TB  attitude, rotation matrix body → task frame, row-major
    [15:18]  w_B   body rates, rad/s (FLU)
    [18:]    the last action (clipped), zeros after a reset

Each entry is clipped to the observation space's bounds :data:`OBS_LIMITS` (±100 m, ±100 m/s,
±1, ±100 rad/s, ±1); within the arena only a tumbling vehicle's body rates can reach them.
The state is the engine's truth (perfect sensing; gustlab has no estimator yet).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .. import _core
from ..config import Scenario, load_preset
from ..config.presets import preset_names
from ..errors import ConfigError
from ..sim import Simulator
from . import frames
from .actions import ActionScaling, check_action_mode, control_section
from .tasks import Task, norm3, out_of_arena, step_reward

#: Physics step and controller rate of every environment (RK4 at 1 kHz, inner loops at 500 Hz).
PHYSICS_DT_S = 0.001
INNER_LOOP_HZ = 500.0
OBS_BASE = 18
#: Bounds of the observation entries: position error m, velocity m/s, R_TB, body rates rad/s.
OBS_LIMITS = (100.0,) * 3 + (100.0,) * 3 + (1.0,) * 9 + (100.0,) * 3


def obs_high(action_size: int) -> np.ndarray:
    """Upper bounds (18 + k,) float32 of the observation (the lower ones are their negatives)."""
    return np.array(OBS_LIMITS + (1.0,) * action_size, dtype=np.float32)


def scenario_for(task: Task, airframe: str, action_mode: str) -> Scenario:
    """The preset ``airframe`` (physical fidelity) with the task's wind and the mode's control."""
    if airframe not in preset_names():
        raise ConfigError("airframe", airframe, "one of the presets: " + ", ".join(preset_names()), reason="unknown airframe")
    return load_preset(airframe).with_updates({
        "fidelity": "physical",
        "wind": [dict(w) for w in task.wind],
        "control": {**control_section(action_mode), "rate_hz": INNER_LOOP_HZ},
        "initial": {"position_m": list(task.centre_T), "velocity_mps": [0.0, 0.0, 0.0],
                    "attitude_deg": [0.0, 0.0, 0.0], "body_rates_rad_s": [0.0, 0.0, 0.0],
                    "rotors_at_hover": True},
        "ground": {"enabled": True},
        "failures": [],
        "simulation": {"dt_s": PHYSICS_DT_S, "integrator": "rk4"},
    })


def _positive(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise ConfigError(name, value, "a finite number > 0")
    return float(value)


class EpisodeBatch:
    """N episodes of one task on one engine batch. Shapes: N envs, k action entries, K targets."""

    def __init__(
        self,
        task: Task,
        n: int,
        *,
        airframe: str = "f450",
        action_mode: str = "attitude",
        action_hz: float = 100.0,
        randomize: bool = True,
        thrust_gain_spread: float = 0.1,
        clip_actions: bool = True,
        threads: int = 1,
    ) -> None:
        self.task = task
        self.action_mode = check_action_mode(action_mode)
        hz = _positive("action_hz", action_hz)
        if not isinstance(randomize, bool):
            raise ConfigError("randomize", randomize, "true or false")
        if not isinstance(clip_actions, bool):
            raise ConfigError("clip_actions", clip_actions, "true or false")
        spread = thrust_gain_spread
        if isinstance(spread, bool) or not isinstance(spread, (int, float)) or not 0.0 <= spread < 0.5:
            raise ConfigError("thrust_gain_spread", spread, "a number 0 ≤ ε < 0.5")
        self.randomize, self.clip_actions, self.thrust_gain_spread = randomize, clip_actions, float(spread)
        self.scenario = scenario_for(task, airframe, self.action_mode)
        self.airframe = airframe
        self.sim = Simulator(self.scenario, n=n, seed=0, threads=threads)
        steps = 1.0 / (hz * PHYSICS_DT_S)
        spc = self.sim.batch.steps_per_control
        if abs(steps - round(steps)) > 1e-9 or round(steps) < 1 or round(steps) % spc:
            raise ConfigError("action_hz", action_hz, f"a rate dividing the inner-loop rate {INNER_LOOP_HZ:g} Hz (e.g. 50, 100, 250)")
        self.steps_per_action = int(round(steps))
        self.max_steps = int(round(task.episode_s * hz))
        self.batch: _core.Batch = self.sim.batch
        rotor = self.scenario.rotor
        self.scaling = ActionScaling.of(self.action_mode, self.sim.model_info, rotor.speed_min_rad_s, rotor.speed_max_rad_s)
        self.n = self.sim.n
        k, targets = self.scaling.size, max(task.waypoints, 1)
        # Per-episode draws, (N, …): the task frame's turn, the thrust gain, the targets.
        self.cos_psi, self.sin_psi = np.ones(self.n), np.zeros(self.n)
        self.gain = np.ones(self.n)
        self.targets_T = np.zeros((self.n, targets, 3))
        self.target_index = np.zeros(self.n, dtype=np.int64)
        self.steps = np.zeros(self.n, dtype=np.int64)
        self.last_action = np.zeros((self.n, k))
        self._rows = np.arange(self.n)
        self._high = obs_high(k).astype(np.float64)

    @property
    def obs_size(self) -> int:
        return OBS_BASE + self.scaling.size

    # -- episodes ----------------------------------------------------------------------------
    def reset(self, indices: Sequence[int] | np.ndarray, rngs: Sequence[np.random.Generator]) -> None:
        """Start new episodes for ``indices``, environment i drawing from ``rngs[i]``."""
        idx = np.asarray(indices, dtype=np.int64)
        task, k = self.task, idx.size
        body, setpoints = np.empty((k, 13)), np.empty((k, 4))
        seeds = np.empty(k, dtype=np.uint64)
        tilt = math.radians(task.start_tilt_deg)
        for r, i in enumerate(idx):
            rng = rngs[i]
            seeds[r] = rng.integers(0, 2**63)
            psi = rng.uniform(0.0, 2.0 * math.pi) if self.randomize else 0.0
            gain = rng.uniform(1.0 - self.thrust_gain_spread, 1.0 + self.thrust_gain_spread) if self.randomize else 1.0
            offset = rng.uniform(-1.0, 1.0, size=3) * task.start_offset_m
            vel = rng.uniform(-1.0, 1.0, size=3) * task.start_speed_mps
            roll, pitch = rng.uniform(-1.0, 1.0, size=2) * tilt
            yaw_T = rng.uniform(-1.0, 1.0) * math.radians(task.start_yaw_deg)
            self.targets_T[i] = task.draw_targets(rng)
            c, s = math.cos(psi), math.sin(psi)
            p_T = task.centre_T + offset
            p_W = (c * p_T[0] - s * p_T[1], s * p_T[0] + c * p_T[1], p_T[2])
            v_W = (c * vel[0] - s * vel[1], s * vel[0] + c * vel[1], vel[2])
            yaw_W = yaw_T + psi
            body[r] = (*p_W, *v_W, *frames.quat_wxyz_from_rpy(roll, pitch, yaw_W), 0.0, 0.0, 0.0)
            setpoints[r] = (*p_W, yaw_W)
            self.cos_psi[i], self.sin_psi[i], self.gain[i] = c, s, gain
        self.target_index[idx] = 0
        self.steps[idx] = 0
        self.last_action[idx] = 0.0
        self.batch.reset_vehicles(idx.astype(np.uint64), seeds, np.zeros(k, dtype=np.uint64), body, setpoints)

    # -- stepping ----------------------------------------------------------------------------
    def check_action(self, action: Any, vector: bool) -> np.ndarray:
        """(N, k) float64 actions, clipped to [−1, 1] (or refused, see :mod:`.actions`)."""
        return self.scaling.check(action, self.n if vector else None, self.clip_actions)

    def advance(self, a: np.ndarray) -> None:
        """Apply checked actions (N, k) and step every vehicle one action period (one engine call)."""
        if self.action_mode == "rotor_speeds":
            self.batch.set_rotor_speeds(self.scaling.rotor_speeds_rad_s(a, self.gain), None)
        else:
            self.batch.set_manual(self.scaling.manual(a, self.gain))
        self.batch.step(self.steps_per_action)

    def observe(self, a: np.ndarray | None, stepped: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Observation (N, 18 + k) float32, reward (N,), terminated (N,), truncated (N,).

        After :meth:`advance` pass its actions and which rows took a step (``stepped``, all when
        None); rows not stepped (just reset) get reward 0 and neither flag. ``a`` None: a reset's
        observation only (reward and flags zero).

        One code for both widths (:mod:`.frames`): with N = 1 every quantity is a Python float or
        bool (a few microseconds), otherwise an array (N,) of the rows."""
        body, status = self.batch.kinematics()
        task, one = self.task, self.n == 1
        sqrt: Callable[[Any], Any]
        c: Any
        s: Any
        if one:
            cols, sqrt = body[0].tolist(), math.sqrt
            c, s = float(self.cos_psi[0]), float(self.sin_psi[0])
            crashed: Any = bool(status[0])
            index: Any = int(self.target_index[0])
            steps: Any = int(self.steps[0])
            live: Any = True if stepped is None else bool(stepped[0])
        else:
            cols, sqrt = list(body.T), np.sqrt
            c, s = self.cos_psi, self.sin_psi
            crashed, index, steps = status != 0, self.target_index, self.steps
            live = np.ones(self.n, dtype=bool) if stepped is None else stepped
        p_T = (*frames.turn_back(c, s, cols[0], cols[1]), cols[2])
        v_T = (*frames.turn_back(c, s, cols[3], cols[4]), cols[5])
        w_B = tuple(cols[10:13])
        e_T = self._error(p_T, index, one)
        reward: Any = 0.0
        terminated: Any = False
        truncated: Any = False
        if a is not None:
            np.copyto(self.last_action, a, where=np.reshape(live, (-1, 1)))
            reward = step_reward(task, e_T, v_T, w_B, sqrt)
            failed = crashed | out_of_arena(task, p_T, sqrt)
            reward = reward - failed * task.crash_penalty
            terminated = failed
            if task.waypoints:
                reached = live & (norm3(e_T, sqrt) < task.waypoint_radius_m)
                reward = reward + reached * task.waypoint_bonus
                index = index + reached
                terminated = terminated | (index >= task.waypoints)
                index = min(index, task.waypoints - 1) if one else np.minimum(index, task.waypoints - 1)
                e_T = self._error(p_T, index, one)
            steps = steps + live
            truncated = (terminated ^ True) & (steps >= self.max_steps)
            reward = (reward if live else 0.0) if one else np.where(live, reward, 0.0)
            terminated = terminated & live
            truncated = truncated & live
            self.target_index[:] = index
            self.steps[:] = steps
        r_TB = frames.rotation_in_task_frame(c, s, frames.rotation_rows(*cols[6:10]))
        if one:
            obs = np.array([[*e_T, *v_T, *r_TB, *w_B, *self.last_action[0].tolist()]])
            flags = np.array([reward]), np.array([terminated]), np.array([truncated])
        else:
            obs = np.concatenate([np.stack([*e_T, *v_T, *r_TB, *w_B], axis=1), self.last_action], axis=1)
            flags = (np.broadcast_to(reward, (self.n,)).astype(float), np.broadcast_to(terminated, (self.n,)).copy(),
                     np.broadcast_to(truncated, (self.n,)).copy())
        np.minimum(np.maximum(obs, -self._high, out=obs), self._high, out=obs)
        return (obs.astype(np.float32), *flags)

    def _error(self, p_T: tuple[Any, ...], index: Any, one: bool) -> tuple[Any, ...]:
        """Position − current target (columns)."""
        if one:
            t = self.targets_T[0, index].tolist()
            return (p_T[0] - t[0], p_T[1] - t[1], p_T[2] - t[2])
        t = self.targets_T[self._rows, index]
        return (p_T[0] - t[:, 0], p_T[1] - t[:, 1], p_T[2] - t[:, 2])
