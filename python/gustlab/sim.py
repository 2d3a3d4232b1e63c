"""The Simulator: N vehicles of one scenario, stepped by the Rust core.

Every front (CLI, studies, web server, Gym environments) drives the engine through this class.
No physics lives here: it validates inputs, converts units at the edge (degrees → radians) and
hands numpy arrays to ``gustlab._core``.

Shapes: N = number of vehicles, n = rotors per vehicle, T = telemetry samples.
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Literal, Mapping, Sequence

import numpy as np

from . import _core
from .config import Scenario, load_preset, load_scenario
from .config.control import ControlConfig
from .errors import ConfigError, GustlabError, SimulationError
from .results import RunResult

__all__ = ["Simulator", "STATUS_NAMES"]

#: Vehicle status codes of the engine.
STATUS_NAMES = {0: "ok", 1: "crashed", 2: "diverged"}

Record = Literal["auto", "full", "measures"]
#: Largest N for which ``record="auto"`` keeps full telemetry (beyond it: measures only).
AUTO_FULL_MAX_VEHICLES = 16


def _as_scenario(source: Scenario | str | os.PathLike[str] | Mapping[str, Any]) -> Scenario:
    if isinstance(source, Scenario):
        return source
    if isinstance(source, Mapping):
        return load_scenario(dict(source))
    text = os.fspath(source)
    if text.endswith(".toml") or os.path.sep in text or os.path.exists(text):
        return load_scenario(text)
    return load_preset(text)


def _core_error(err: Exception) -> ConfigError:
    field, message = err.args if len(err.args) == 2 else ("config", str(err))
    return ConfigError(field, None, message, reason="rejected by the engine")


def _int_arg(name: str, value: Any, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise ConfigError(name, value, f"an integer ≥ {low}")
    return int(value)


class Simulator:
    """N vehicles sharing one scenario; vehicle i is run index ``first_run_index + i``.

    ``scenario`` is a :class:`Scenario`, a preset name, a TOML path or a dict. ``seed`` defaults
    to ``scenario.run.seed``. Same scenario + seed + run index ⇒ bit-identical trajectories,
    whatever N or ``threads`` (0 = all cores).
    """

    def __init__(
        self,
        scenario: Scenario | str | os.PathLike[str] | Mapping[str, Any],
        n: int = 1,
        seed: int | None = None,
        *,
        first_run_index: int = 0,
        threads: int = 0,
    ) -> None:
        self.scenario = _as_scenario(scenario)
        self.n = _int_arg("n", n, 1)
        self.seed = _int_arg("seed", self.scenario.run.seed if seed is None else seed, 0)
        self.first_run_index = _int_arg("first_run_index", first_run_index, 0)
        self.threads = _int_arg("threads", threads, 0)
        try:
            self._batch = _core.Batch(self.scenario.to_core_json(), self.n, self.seed, self.first_run_index, self.threads)
        except _core.CoreConfigError as err:
            raise _core_error(err) from None
        self._command_kind: str | None = None

    # -- facts -------------------------------------------------------------------------------
    @property
    def n_rotors(self) -> int:
        return self._batch.n_rotors

    @property
    def dt_s(self) -> float:
        """Physics step, s."""
        return self._batch.dt_s

    @property
    def control_dt_s(self) -> float:
        """Controller period, s."""
        return self._batch.dt_s * self._batch.steps_per_control

    @property
    def time_s(self) -> float:
        """Simulation time, s."""
        return self._batch.time_s

    @property
    def batch(self) -> _core.Batch:
        """The engine batch itself, for callers that check their own arrays and need no unit
        conversion in a tight loop (the Gymnasium environments)."""
        return self._batch

    @property
    def model_info(self) -> dict[str, Any]:
        """Derived quantities: mass_kg, inertia_B_kg_m2 (3, 3), rotor_position_B_m (n, 3),
        rotor_axis_B (n, 3), rotor_spin (n,), hover_speed_rad_s, hover_thrust_per_rotor_n,
        hover_power_w, rotor_thrust_max_n, has_yaw_servo, effectiveness (4, m)."""
        return self._batch.model_info()

    @property
    def state(self) -> dict[str, Any]:
        """Current state (copies): p_W (N, 3) m, v_W (N, 3) m/s, q_WB_wxyz (N, 4), w_B (N, 3) rad/s,
        rotor_speed_rad_s (N, n), servo_rad (N,), wind_v_W (N, 3) m/s, status (N,) uint8,
        status_time_s (N,), on_ground (N,) bool, energy_j (N,) J, t_s."""
        return self._batch.state()

    def channels(self, full: bool = True) -> list[str]:
        """Names (with units) of the telemetry channels."""
        return self._batch.channels(full)

    # -- inputs ------------------------------------------------------------------------------
    def _rows(self, name: str, value: Any, cols: int) -> np.ndarray:
        a = np.asarray(value, dtype=float)
        if a.ndim == 1 and a.shape == (cols,):
            a = np.broadcast_to(a, (self.n, cols))
        if a.shape != (self.n, cols):
            raise ConfigError(name, f"array of shape {a.shape}", f"shape ({cols},) or ({self.n}, {cols})")
        if not np.all(np.isfinite(a)):
            raise ConfigError(name, "non-finite entries", "finite numbers")
        return np.ascontiguousarray(a)

    def set_setpoint(self, position_m: Sequence[float] | np.ndarray, yaw_deg: float | np.ndarray = 0.0) -> None:
        """Hold set-point: position (3,) or (N, 3) in m (world), heading in degrees."""
        p = self._rows("setpoint.position_m", position_m, 3)
        yaw = np.broadcast_to(np.radians(np.asarray(yaw_deg, dtype=float)), (self.n,))
        if not np.all(np.isfinite(yaw)):
            raise ConfigError("setpoint.yaw_deg", yaw_deg, "a finite number")
        self._batch.set_setpoints(np.ascontiguousarray(np.column_stack([p, yaw])))

    def set_manual(self, thrust: float = 0.0, roll: float = 0.0, pitch: float = 0.0, yaw_rate: float = 0.0) -> None:
        """Stick input for what the modes leave free: thrust 0..1, roll/pitch/yaw_rate −1..1."""
        values = {"thrust": thrust, "roll": roll, "pitch": pitch, "yaw_rate": yaw_rate}
        for name, v in values.items():
            lo = 0.0 if name == "thrust" else -1.0
            arr = np.asarray(v, dtype=float)
            if not np.all(np.isfinite(arr)) or np.any(arr < lo) or np.any(arr > 1.0):
                raise ConfigError(f"manual.{name}", v, f"{lo:g} ≤ {name} ≤ 1")
        rows = np.column_stack([np.broadcast_to(np.asarray(v, dtype=float), (self.n,)) for v in values.values()])
        self._batch.set_manual(np.ascontiguousarray(rows))

    def set_rotor_speeds(self, rad_s: Sequence[float] | np.ndarray, servo_rad: float | np.ndarray | None = None) -> None:
        """Open-loop rotor speed commands (n,) or (N, n), rad/s; clipped to the rotor's limits."""
        a = self._rows("rotor_speeds_rad_s", rad_s, self.n_rotors)
        servo = None if servo_rad is None else np.ascontiguousarray(np.broadcast_to(np.asarray(servo_rad, float), (self.n,)))
        self._batch.set_rotor_speeds(a, servo)

    def set_wrench(self, thrust_n: float | np.ndarray, torque_B_nm: Sequence[float] | np.ndarray = (0.0, 0.0, 0.0)) -> None:
        """Open-loop request: collective thrust along body z (N) and body torques (N·m), mixed."""
        t = np.broadcast_to(np.asarray(thrust_n, dtype=float), (self.n,))
        tau = self._rows("torque_B_nm", torque_B_nm, 3)
        self._batch.set_wrench(self._rows("wrench", np.column_stack([t, tau]), 4))

    def clear_commands(self) -> None:
        """Drop open-loop commands: the configured controller flies again."""
        self._batch.clear_commands()

    def set_control(self, updates: Mapping[str, Any] | ControlConfig) -> None:
        """Change gains, modes or set-points of the control section between steps, e.g.
        ``set_control({"pid": {"rate": {"kp": 30}}, "keep_position": False})``. Validated like a
        config file; controller memory (integrators) is kept."""
        data = updates.to_dict() if isinstance(updates, ControlConfig) else dict(updates)
        new = self.scenario.with_updates({"control": data})
        core = json.loads(new.to_core_json())["control"]
        try:
            self._batch.set_control_json(json.dumps(core))
        except _core.CoreConfigError as err:
            raise _core_error(err) from None
        self.scenario = new
        if "setpoint_position_m" in data or "setpoint_yaw_deg" in data:
            c = new.control
            self.set_setpoint(c.setpoint_position_m, c.setpoint_yaw_deg)

    def reset(self) -> None:
        """Back to the initial state with the same seeds (inputs and commands are cleared)."""
        self._batch.reset()

    # -- stepping ----------------------------------------------------------------------------
    def steps_for(self, seconds: float) -> int:
        """Physics steps in ``seconds`` (must be a whole number of steps)."""
        if isinstance(seconds, bool) or not isinstance(seconds, (int, float)) or not np.isfinite(seconds) or seconds < 0:
            raise ConfigError("seconds", seconds, "a finite number ≥ 0")
        steps = seconds / self.dt_s
        if abs(steps - round(steps)) > 1e-6:
            raise ConfigError("seconds", seconds, f"a multiple of the physics step {self.dt_s} s")
        return int(round(steps))

    def step(self, steps: int = 1) -> None:
        """Advance every vehicle by ``steps`` physics steps."""
        self._batch.step(_int_arg("steps", steps, 0))

    def step_sample(self, steps: int = 1) -> np.ndarray:
        """Advance every vehicle by ``steps`` (≥ 1) physics steps and return the telemetry sample
        after them: (N, C) over ``channels(full=True)`` (what the web server streams)."""
        return self._batch.record(1, _int_arg("steps", steps, 1), True)[:, 0, :]

    def run(
        self,
        seconds: float | None = None,
        *,
        telemetry_hz: float | None = None,
        record: Record = "auto",
        measure_start_s: float | None = None,
        controller: Callable[[dict[str, Any]], np.ndarray] | None = None,
        command: Literal["rotor_speeds", "wrench"] = "wrench",
    ) -> RunResult:
        """Run for ``seconds`` (default ``scenario.run.duration_s``), recording telemetry at
        ``telemetry_hz``, and summarise the δ measures over the window from ``measure_start_s``.

        ``record``: "full" (every channel), "measures" (δ measures and status only: large N), or
        "auto" (full up to 16 vehicles). ``controller``: a function of :attr:`state` returning a
        (N, n) rotor-speed array (``command="rotor_speeds"``, rad/s) or a (N, 4) array of
        collective thrust (N) and body torques (N·m) (``command="wrench"``); it runs at the
        control rate and replaces the configured controller for this run.
        """
        seconds = self.scenario.run.duration_s if seconds is None else seconds
        total = self.steps_for(seconds)
        hz = self.scenario.run.telemetry_hz if telemetry_hz is None else telemetry_hz
        if isinstance(hz, bool) or not isinstance(hz, (int, float)) or not np.isfinite(hz) or hz <= 0:
            raise ConfigError("telemetry_hz", hz, "a finite number > 0")
        per = 1.0 / (hz * self.dt_s)
        if not np.isfinite(per) or abs(per - round(per)) > 1e-6 or round(per) < 1:
            raise ConfigError("telemetry_hz", hz, f"a rate that divides the physics rate {1 / self.dt_s:g} Hz")
        per = int(round(per))
        if total % per:
            raise ConfigError("seconds", seconds, f"a multiple of the telemetry period {per * self.dt_s:g} s")
        if record not in ("auto", "full", "measures"):
            raise ConfigError("record", record, 'one of "auto", "full", "measures"')
        full = record == "full" or (record == "auto" and self.n <= AUTO_FULL_MAX_VEHICLES)
        start = self.scenario.run.measure_start_s if measure_start_s is None else measure_start_s
        t0 = self.time_s
        samples = total // per
        if controller is None:
            data = self._batch.record(samples, per, full)
        else:
            data = self._run_with_controller(samples, per, full, controller, command)
        return RunResult(
            data=data,
            channels=self.channels(full),
            n_rotors=self.n_rotors,
            run_indices=np.arange(self.first_run_index, self.first_run_index + self.n),
            measure_start_s=t0 + start,
            hover_power_w=self.model_info["hover_power_w"],
            scenario_name=self.scenario.meta.name,
            seed=self.seed,
        )

    def _run_with_controller(self, samples: int, per: int, full: bool, fn: Callable, command: str) -> np.ndarray:
        if command not in ("rotor_speeds", "wrench"):
            raise ConfigError("command", command, 'one of "rotor_speeds", "wrench"')
        spc = self._batch.steps_per_control
        if per % spc and spc % per:
            raise ConfigError("telemetry_hz", 1.0 / (per * self.dt_s), "a rate that is a multiple or a divisor of the control rate")
        cols = self.n_rotors if command == "rotor_speeds" else 4
        chunks: list[np.ndarray] = []
        try:
            for _ in range(samples if per >= spc else samples * per // spc):
                if per >= spc:
                    for _ in range(per // spc - 1):
                        self._apply_user_command(fn, command, cols)
                        self._batch.step(spc)
                    self._apply_user_command(fn, command, cols)
                    chunks.append(self._batch.record(1, spc, full))
                else:
                    self._apply_user_command(fn, command, cols)
                    chunks.append(self._batch.record(spc // per, per, full))
        finally:
            self._batch.clear_commands()
        return np.concatenate(chunks, axis=1) if chunks else self._batch.record(0, 1, full)

    def _apply_user_command(self, fn: Callable, command: str, cols: int) -> None:
        try:
            out = fn(self.state)
        except GustlabError:
            raise
        except Exception as err:  # the user's controller failed: say so, keep the simulator usable
            raise SimulationError(f"user controller raised {type(err).__name__}: {err}") from err
        a = np.asarray(out, dtype=float)
        if a.shape != (self.n, cols):
            raise SimulationError(f"user controller returned shape {a.shape}; expected ({self.n}, {cols}) for command={command!r}")
        a = np.ascontiguousarray(np.nan_to_num(a, nan=0.0, posinf=0.0, neginf=0.0))
        if command == "rotor_speeds":
            self._batch.set_rotor_speeds(a, None)
        else:
            self._batch.set_wrench(a)
