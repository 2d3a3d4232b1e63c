"""Recordings of a live session at a fixed rate (``run.telemetry_hz``), in the schema of
``gustlab fly`` telemetry: ``run_index``, then every telemetry channel, then what the pilot did —
the set-point, the holds, the controller, the stick inputs — and the wind force (thesis wind).
The session steps to each sample time exactly (see ``Session._advance``), so the rows are
evenly spaced whatever the stream's timing."""

from __future__ import annotations

import io

import numpy as np

from ..config import Scenario
from ..errors import ConfigError
from ..sim import Simulator

MAX_RECORD_ROWS = 100 * 3600
"""A recording stops growing after this many rows (an hour at 100 Hz)."""
PILOT_COLUMNS = ("setpoint_x_m", "setpoint_y_m", "setpoint_z_m", "setpoint_yaw_deg", "keep_attitude", "keep_altitude",
                 "keep_position", "manual_thrust", "manual_roll", "manual_pitch", "manual_yaw_rate",
                 "wind_force_x_n", "wind_force_y_n", "wind_force_z_n")
BOOL_COLUMNS = ("keep_attitude", "keep_altitude", "keep_position")


class Recorder:
    """Counts physics steps to the next sample time and keeps the rows while active."""

    def __init__(self, sim: Simulator) -> None:
        hz = sim.scenario.run.telemetry_hz
        per = 1.0 / (hz * sim.dt_s)
        if abs(per - round(per)) > 1e-6 or round(per) < 1:
            raise ConfigError("run.telemetry_hz", hz, f"a rate that divides the physics rate {1 / sim.dt_s:g} Hz")
        self.period_steps = int(round(per))
        self.hz = 1.0 / (self.period_steps * sim.dt_s)
        self.steps_to_next = self.period_steps
        self.channels = sim.channels(True)
        self.active = False
        self.rows: list[np.ndarray] = []
        self.pilot: list[tuple] = []
        self.controllers: list[str] = []
        self.manual = (0.0, 0.0, 0.0, 0.0)

    def stepped(self, k: int) -> bool:
        """``k`` steps were taken; True when that reached a sample time."""
        self.steps_to_next -= k
        if self.steps_to_next <= 0:
            self.steps_to_next = self.period_steps
            return True
        return False

    def skip(self, k: int) -> None:
        """``k`` steps were taken without sampling (not recording): keep the grid's phase."""
        self.steps_to_next = self.period_steps - (k - self.steps_to_next) % self.period_steps \
            if k >= self.steps_to_next else self.steps_to_next - k

    def restart_clock(self) -> None:
        """After a reset the sample grid starts again at t = 0."""
        self.steps_to_next = self.period_steps

    def start(self) -> None:
        self.rows, self.pilot, self.controllers, self.active = [], [], [], True

    def add(self, row: np.ndarray, sc: Scenario, force_W_n: tuple[float, float, float]) -> None:
        if not self.active or len(self.rows) >= MAX_RECORD_ROWS:
            return
        c = sc.control
        self.rows.append(row.copy())
        self.pilot.append((*c.setpoint_position_m, c.setpoint_yaw_deg, c.keep_attitude, c.keep_altitude, c.keep_position,
                           *self.manual, *force_W_n))
        self.controllers.append(c.controller)

    def table(self, scenario_toml: str):
        import pyarrow as pa

        from ..output import with_scenario_metadata

        # A snapshot of equal length: downloads read it off the event loop while rows are added.
        n = min(len(self.rows), len(self.pilot), len(self.controllers))
        rows, pilot_rows, controllers = self.rows[:n], self.pilot[:n], self.controllers[:n]
        data = np.array(rows, dtype=float).reshape(-1, len(self.channels))
        cols = {"run_index": np.zeros(len(data), dtype=np.int64)}
        cols.update({c: (data[:, i].astype(np.uint8) if c == "status" else data[:, i])
                     for i, c in enumerate(self.channels)})
        pilot = np.array(pilot_rows, dtype=float).reshape(-1, len(PILOT_COLUMNS))
        for i, name in enumerate(PILOT_COLUMNS):
            cols[name] = pilot[:, i].astype(bool) if name in BOOL_COLUMNS else pilot[:, i]
        cols["controller"] = pa.array(controllers, type=pa.string())
        return with_scenario_metadata(pa.table(cols), scenario_toml)  # a replay draws this airframe

    def to_bytes(self, fmt: str, scenario_toml: str) -> bytes:
        import pyarrow.csv as pacsv
        import pyarrow.parquet as pq

        buf = io.BytesIO()
        if fmt == "csv":
            pacsv.write_csv(self.table(scenario_toml), buf)
        else:
            pq.write_table(self.table(scenario_toml), buf, compression="zstd")
        return buf.getvalue()
