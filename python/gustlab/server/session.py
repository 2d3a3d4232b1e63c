"""One interactive session: a Simulator of N = 1, stepped in real time, streamed as State.

No physics here: the session validates messages, maps them onto :class:`gustlab.Simulator`
calls and turns telemetry samples into :class:`~.protocol.State` messages. Everything the
vehicle does is computed by the engine.
"""

from __future__ import annotations

import io
import secrets
import time
from pathlib import Path
from typing import Any

import numpy as np

from ..config import Scenario
from ..errors import ConfigError, GustlabError
from ..sim import STATUS_NAMES, Simulator
from . import protocol as P
from .playback import Playback, inactive_status, prepare_playback
from .settings import apply_settings, model_of, settings_of, wind_types

STREAM_HZ = 60.0
"""State messages per wall-clock second."""
MAX_CATCH_UP_S = 0.1
"""Longest wall-clock gap simulated in one tick (a stalled loop does not cause a burst), s."""
MAX_RECORD_ROWS = 60 * 3600
"""A recording stops growing after an hour of samples at the stream rate."""


def control_state(sc: Scenario) -> P.ControlState:
    c = sc.control.to_dict()
    loops = lambda d: {k: P.Gains(**v) for k, v in d.items() if isinstance(v, dict)}  # noqa: E731
    return P.ControlState(controller=c["controller"], keep_attitude=c["keep_attitude"],
                          keep_altitude=c["keep_altitude"], keep_position=c["keep_position"],
                          setpoint_position_m=tuple(c["setpoint_position_m"]),
                          setpoint_yaw_deg=c["setpoint_yaw_deg"], pid=loops(c["pid"]),
                          thesis_pid=loops(c["thesis_pid"]))


class Session:
    """The state of one WebSocket session. Call :meth:`tick` about :data:`STREAM_HZ` times a
    second with the wall clock; call :meth:`handle` with each validated client message."""

    def __init__(self, scenario: Scenario, persist_path: Path | None = None) -> None:
        self.id = secrets.token_urlsafe(9)
        self.persist_path = persist_path
        self.paused = False
        self.time_scale = 1.0
        self.input_seq = 0
        self._wall: float | None = None
        self._debt_s = 0.0
        self._build(scenario)
        self.recording = False
        self.rows: list[np.ndarray] = []
        self.replay: Playback | None = None
        self.outbox: list[Any] = []
        """Messages for the page that arose outside a WebSocket message (a replay upload)."""

    # -- building ------------------------------------------------------------------------------
    def _build(self, scenario: Scenario) -> None:
        self._use(Simulator(scenario, n=1, threads=1))  # raises ConfigError; the old vehicle stays

    @staticmethod
    def vehicle_for(scenario: Scenario, settings: P.Settings) -> Simulator:
        """The vehicle an Apply of ``settings`` builds (touches no session: the server runs it in
        another thread, then hands it to :meth:`adopt`). Raises ConfigError."""
        return Simulator(apply_settings(scenario, settings), n=1, threads=1)

    def adopt(self, sim: Simulator, persist: bool = True) -> list[Any]:
        """Fly ``sim`` (from :meth:`vehicle_for`) from now on; the replies of the Apply.
        ``persist=False``: the caller calls :meth:`persist` (the server does, off its event loop)."""
        self._use(sim)
        c = sim.scenario.control
        self.sim.set_setpoint(c.setpoint_position_m, c.setpoint_yaw_deg)
        self.rows = []
        if persist:
            self.persist()
        if self.replay is not None:  # the page now shows the new live vehicle
            self.replay = None
            return [inactive_status(), self.hello()]
        return [self.hello()]

    def _use(self, sim: Simulator) -> None:
        self.sim = sim
        self.channels = sim.channels(True)
        col = {c: i for i, c in enumerate(self.channels)}
        n = sim.n_rotors
        self._speed_cols = [col[f"rotor{k + 1}_speed_rad_s"] for k in range(n)]
        self._thrust_cols = [col[f"rotor{k + 1}_thrust_n"] for k in range(n)]
        self._col = col
        self._sample = sim.step_sample(1)[0]
        self.sim.reset()
        self._sample = self._sample_now()

    def _sample_now(self) -> np.ndarray:
        """A sample of the current state without stepping (rotor thrust/δ from the last sample)."""
        st = self.sim.state
        row = self._sample.copy() if hasattr(self, "_sample") else np.zeros(len(self.channels))
        c = self._col
        row[c["t_s"]] = st["t_s"]
        row[[c["x_m"], c["y_m"], c["z_m"]]] = st["p_W"][0]
        row[[c["vx_mps"], c["vy_mps"], c["vz_mps"]]] = st["v_W"][0]
        row[[c["qw"], c["qx"], c["qy"], c["qz"]]] = st["q_WB_wxyz"][0]
        row[[c["wx_rad_s"], c["wy_rad_s"], c["wz_rad_s"]]] = st["w_B"][0]
        row[[c["wind_x_mps"], c["wind_y_mps"], c["wind_z_mps"]]] = st["wind_v_W"][0]
        row[c["status"]] = st["status"][0]
        return row

    def hello(self) -> P.Hello:
        return P.Hello(session=self.id, scenario_name=self.sim.scenario.meta.name, dt_s=self.sim.dt_s,
                       stream_hz=STREAM_HZ, model=model_of(self.sim), settings=settings_of(self.sim.scenario),
                       control=control_state(self.sim.scenario), channels=self.channels, wind_types=wind_types())

    def persist(self) -> None:
        """Write the current scenario (settings, gains, modes) as TOML in the CLI schema."""
        if self.persist_path is None:
            return
        from ..output import atomic_path

        try:
            with atomic_path(self.persist_path) as tmp:
                tmp.write_text(self.sim.scenario.to_toml(), encoding="utf-8")
        except OSError:
            pass  # persistence is a convenience; never fail the session for it

    # -- stepping ------------------------------------------------------------------------------
    def tick(self, wall_s: float) -> P.State:
        """Advance the simulation by the wall time since the last tick × time scale."""
        last, self._wall = self._wall, wall_s
        if self.replay is not None:  # the live simulation waits while a replay is loaded
            if last is not None:
                self.replay.advance(min(wall_s - last, MAX_CATCH_UP_S))
            return self.state_message()
        if last is not None and not self.paused:
            self._debt_s += min(wall_s - last, MAX_CATCH_UP_S) * self.time_scale
            steps = int(self._debt_s / self.sim.dt_s + 1e-9)
            if steps >= 1:
                self._debt_s -= steps * self.sim.dt_s
                self._sample = self.sim.step_sample(steps)[0]
                self._record()
        return self.state_message()

    def _record(self) -> None:
        if self.recording and len(self.rows) < MAX_RECORD_ROWS:
            self.rows.append(self._sample.copy())

    def state_message(self) -> P.State:
        if self.replay is not None:
            return self.replay.state(input_seq=self.input_seq, recording=self.recording)
        r, c = self._sample, self._col
        v = lambda *names: tuple(float(r[c[n]]) for n in names)  # noqa: E731
        return P.State(
            t_s=float(r[c["t_s"]]), p_W=v("x_m", "y_m", "z_m"), v_W=v("vx_mps", "vy_mps", "vz_mps"),
            q_WB_wxyz=v("qw", "qx", "qy", "qz"), w_B=v("wx_rad_s", "wy_rad_s", "wz_rad_s"),
            rotor_speed_rad_s=[float(r[i]) for i in self._speed_cols],
            rotor_thrust_n=[float(r[i]) for i in self._thrust_cols],
            wind_v_W=v("wind_x_mps", "wind_y_mps", "wind_z_mps"),
            delta_att_rad_s=float(r[c["delta_att_rad_s"]]), delta_alt_m=float(r[c["delta_alt_m"]]),
            delta_pos_m=float(r[c["delta_pos_m"]]), status=STATUS_NAMES.get(int(r[c["status"]]), "diverged"),
            paused=self.paused, time_scale=self.time_scale, input_seq=self.input_seq, recording=self.recording,
            replay=False)

    # -- messages ------------------------------------------------------------------------------
    def handle(self, msg: Any) -> list[Any]:
        """Apply one validated client message; returns the messages to send back.
        Raises ConfigError (bad value) — the caller turns it into an Error message."""
        sc = self.sim.scenario
        if isinstance(msg, P.SetManual):
            self.sim.set_manual(msg.thrust, msg.roll, msg.pitch, msg.yaw_rate)
            self.input_seq = msg.seq
            return []
        if isinstance(msg, P.SetSetpoint):
            self.sim.set_control({"setpoint_position_m": list(msg.position_m), "setpoint_yaw_deg": msg.yaw_deg})
            return [P.ControlUpdate(control=control_state(self.sim.scenario))]
        if isinstance(msg, P.SetModes):
            upd = {k: v for k, v in msg.model_dump(exclude={"type"}).items() if v is not None}
            if upd:
                self.sim.set_control(upd)
            self.persist()
            return [P.ControlUpdate(control=control_state(self.sim.scenario))]
        if isinstance(msg, P.SetGains):
            loops = getattr(sc.control, msg.controller)
            if msg.loop not in type(loops).model_fields:
                raise ConfigError("loop", msg.loop, f"one of the {msg.controller} loops: "
                                  + ", ".join(k for k, f in type(loops).model_fields.items()
                                              if f.annotation is type(loops.position)))
            gains = {k: getattr(msg, k) for k in ("kp", "ki", "kd") if getattr(msg, k) is not None}
            self.sim.set_control({msg.controller: {msg.loop: gains}})
            self.persist()
            return [P.ControlUpdate(control=control_state(self.sim.scenario))]
        if isinstance(msg, P.SetController):
            self.sim.set_control({"controller": msg.controller})
            self.persist()
            return [P.ControlUpdate(control=control_state(self.sim.scenario))]
        if isinstance(msg, P.ReplayRecording):
            if not self.rows:
                raise GustlabError("nothing recorded yet: Record, then Stop, then Replay recording")
            self.recording = False
            playback = prepare_playback(self.recording_bytes("parquet"), "this session's recording", None,
                                        model_of(self.sim))
            return [self.recording_status(), self.start_replay(playback), self.state_message()]
        if isinstance(msg, (P.ReplayControl, P.ReplaySeek, P.ReplaySpeed)):
            return self._handle_replay(msg)
        if isinstance(msg, P.SimCommand):
            if msg.action == "pause":
                self.paused = True
            elif msg.action == "resume":
                self.paused, self._debt_s = False, 0.0
            elif msg.action == "reset":
                self._reset_keep_control()
            elif msg.action == "step":
                self.paused = True
                self._sample = self.sim.step_sample(max(1, round(self.sim.control_dt_s / self.sim.dt_s)))[0]
                self._record()
            return [self.state_message()]
        if isinstance(msg, P.SetTimeScale):
            self.time_scale = msg.value
            return []
        if isinstance(msg, P.ApplySettings):
            return self.adopt(self.vehicle_for(sc, msg.settings))
        if isinstance(msg, P.RecordCommand):
            if msg.action == "start":
                self.rows, self.recording = [], True
            else:
                self.recording = False
            return [self.recording_status()]
        if isinstance(msg, P.Ping):
            return [P.Pong(id=msg.id, t_s=self.sim.time_s)]
        raise GustlabError(f"unhandled message {type(msg).__name__}")  # pragma: no cover

    # -- replay --------------------------------------------------------------------------------
    def start_replay(self, playback: Playback) -> P.ReplayStatus:
        """Show ``playback`` instead of the live simulation, which is paused (Resume continues it
        after the replay is stopped)."""
        self.replay = playback
        self.paused = True
        return playback.status()

    def _handle_replay(self, msg: Any) -> list[Any]:
        if self.replay is None:
            raise GustlabError("no replay is loaded: load a telemetry file (Statistics → Replay) first")
        if isinstance(msg, P.ReplaySeek):
            self.replay.seek(msg.t_s)
        elif isinstance(msg, P.ReplaySpeed):
            self.replay.speed = msg.value
        elif msg.action == "play":
            self.replay.play()
        elif msg.action == "pause":
            self.replay.playing = False
        else:
            self.replay = None
            self._debt_s = 0.0
            return [inactive_status(), self.state_message()]
        return [self.replay.status(), self.state_message()]

    def take_outbox(self) -> list[Any]:
        out, self.outbox = self.outbox, []
        return out

    def _reset_keep_control(self) -> None:
        c = self.sim.scenario.control
        self.sim.reset()  # clears inputs; the set-point comes back from the scenario's control
        self.sim.set_setpoint(c.setpoint_position_m, c.setpoint_yaw_deg)
        self._debt_s = 0.0
        self._sample = self._sample_now()

    # -- recordings ----------------------------------------------------------------------------
    def recording_status(self) -> P.RecordingStatus:
        return P.RecordingStatus(active=self.recording, rows=len(self.rows),
                                 csv_url=f"/recording/{self.id}.csv", parquet_url=f"/recording/{self.id}.parquet")

    def recording_table(self):
        import pyarrow as pa

        from ..output import with_scenario_metadata

        data = np.array(list(self.rows), dtype=float).reshape(-1, len(self.channels))  # snapshot: read off the loop
        table = pa.table({c: (data[:, i].astype(np.uint8) if c == "status" else data[:, i])
                          for i, c in enumerate(self.channels)})
        return with_scenario_metadata(table, self.sim.scenario.to_toml())  # a replay draws this airframe

    def recording_bytes(self, fmt: str) -> bytes:
        import pyarrow.csv as pacsv
        import pyarrow.parquet as pq

        buf = io.BytesIO()
        if fmt == "csv":
            pacsv.write_csv(self.recording_table(), buf)
        else:
            pq.write_table(self.recording_table(), buf, compression="zstd")
        return buf.getvalue()


def now() -> float:
    return time.perf_counter()
