"""One interactive session: a Simulator of N = 1 (or one per design in compare mode), stepped in
real time, streamed as State.

No physics here: the session validates messages, maps them onto :class:`gustlab.Simulator`
calls and turns telemetry samples into :class:`~.protocol.State` messages. Everything the
vehicle does is computed by the engine.
"""

from __future__ import annotations

import secrets
import time
from pathlib import Path
from typing import Any

import numpy as np

from ..config import Scenario
from ..errors import GustlabError
from ..sim import Simulator
from . import protocol as P
from .compare import Compare
from .flight import hover_thrust_stick, interactive, thrust_stick_for
from .gains import check_flyable, gain_fields, gains_of, loop_update, number_update
from .playback import Playback, inactive_status, prepare_playback
from .recorder import Recorder
from .samples import SampleView
from .settings import apply_settings, controllers, model_of, settings_fields, settings_of, wind_types
from .wind_probe import WindProbe

STREAM_HZ = 60.0
"""State messages per wall-clock second."""
MAX_CATCH_UP_S = 0.1
"""Longest wall-clock gap simulated in one tick (a stalled loop does not cause a burst), s."""


def control_state(sim: Simulator, thrust_trim: float | None = None) -> P.ControlState:
    """``thrust_trim``: the thrust stick the vehicle held when keep altitude went off (the page
    centres its thrust stick there); None: the nominal hover stick."""
    c = sim.scenario.control
    return P.ControlState(controller=c.controller, keep_attitude=c.keep_attitude, keep_altitude=c.keep_altitude,
                          keep_position=c.keep_position, setpoint_position_m=P.as_vec3(c.setpoint_position_m),
                          setpoint_yaw_deg=c.setpoint_yaw_deg, gains=gains_of(c),
                          hover_thrust_stick=hover_thrust_stick(sim) if thrust_trim is None else thrust_trim)


class Session:
    """The state of one WebSocket session. Call :meth:`tick` about :data:`STREAM_HZ` times a
    second with the wall clock; call :meth:`handle` with each validated client message."""

    def __init__(self, scenario: Scenario, persist_path: Path | None = None, study: Any = None) -> None:
        self.id = secrets.token_urlsafe(9)
        self.study = study
        """The :class:`~.study_runs.StudyRuns` of ``gustlab serve --study DIR``, if any."""
        self.persist_path = persist_path
        self.paused = False
        self.time_scale = 1.0
        self.input_seq = 0
        self._wall: float | None = None
        self._debt_s = 0.0
        self.compare: Compare | None = None
        self._build(scenario)
        self.replay: Playback | None = None
        self.outbox: list[Any] = []
        """Messages for the page that arose outside a WebSocket message (a replay upload, compare states)."""

    # -- building ------------------------------------------------------------------------------
    def _build(self, scenario: Scenario) -> None:
        self._use(Simulator(interactive(scenario), n=1, threads=1))  # raises ConfigError; the old vehicle stays

    @staticmethod
    def vehicle_for(scenario: Scenario, settings: P.Settings) -> Simulator:
        """The vehicle an Apply of ``settings`` builds (touches no session: the server runs it in
        another thread, then hands it to :meth:`adopt`). Raises ConfigError."""
        return Simulator(interactive(apply_settings(scenario, settings)), n=1, threads=1)

    def adopt(self, sim: Simulator, persist: bool = True) -> list[Any]:
        """Fly ``sim`` (from :meth:`vehicle_for`) from now on; the replies of the Apply.
        ``persist=False``: the caller calls :meth:`persist` (the server does, off its event loop)."""
        self._use(sim)
        c = sim.scenario.control
        self.sim.set_setpoint(c.setpoint_position_m, c.setpoint_yaw_deg)
        if persist:
            self.persist()
        if self.replay is not None:  # the page now shows the new live vehicle
            self.replay = None
            return [inactive_status(), self.hello()]
        return [self.hello()]

    def _use(self, sim: Simulator) -> None:
        self.sim = sim
        self.thrust_trim: float | None = None
        """The thrust stick the live vehicle held when keep altitude went off (None: hold on, or
        a new vehicle)."""
        self.view = SampleView(sim)
        self.channels = self.view.channels
        self.probe = WindProbe(sim.scenario)
        self.recorder = Recorder(sim)
        self.compare = None
        self._sample = self.view.now(sim, None)

    @property
    def sims(self) -> list[Simulator]:
        """The Simulators the pilot's inputs go to: the live one, or every design."""
        return self.compare.sims if self.compare is not None else [self.sim]

    def hello(self) -> P.Hello:
        sc = self.sim.scenario
        c = sc.thesis_model.linear_damping_per_s
        per_n = 1.0 / (float(self.sim.model_info["mass_kg"]) * c) if sc.fidelity == "thesis" and c > 0 else 0.0
        return P.Hello(session=self.id, scenario_name=sc.meta.name, dt_s=self.sim.dt_s,
                       stream_hz=STREAM_HZ, model=model_of(self.sim), settings=settings_of(sc),
                       control=control_state(self.sim, self.thrust_trim), channels=self.channels, wind_types=wind_types(),
                       wind_force_to_air_mps_per_n=per_n, recording_hz=self.recorder.hz,
                       study=self.study.info() if self.study is not None else None,
                       settings_fields=settings_fields(), controllers=controllers(), gain_fields=gain_fields())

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
                self._advance(steps)
        if self.compare is not None:
            msg = self.compare.message(self.probe.force_W_n(), self.paused, self.time_scale, self.input_seq)
            self.outbox.append(msg)
            return msg.states[0]
        return self.state_message()

    def _advance(self, steps: int) -> None:
        """``steps`` physics steps, cut at the recording grid (every 1/run.telemetry_hz s) so a
        recording has a fixed rate whatever the stream's timing."""
        if not self.recorder.active and self.compare is None:  # nothing samples the grid: one engine call
            self._sample = self.sim.step_sample(steps)[0]
            self.probe.step(steps)
            self.recorder.skip(steps)
            return
        while steps > 0:
            k = min(steps, self.recorder.steps_to_next)
            at_sample = k == self.recorder.steps_to_next
            if self.compare is not None:
                self.compare.step(k, at_sample)
            else:
                self._sample = self.sim.step_sample(k)[0]
            self.probe.step(k)
            steps -= k
            if self.recorder.stepped(k) and self.compare is None:
                self.recorder.add(self._sample, self.sim.scenario, self.probe.force_W_n())

    @property
    def recording(self) -> bool:
        return self.recorder.active

    def state_message(self) -> P.State:
        if self.replay is not None:
            return self.replay.state(input_seq=self.input_seq, recording=self.recording)
        return self.view.state(self._sample, wind_force_W_n=self.probe.force_W_n(), paused=self.paused,
                               time_scale=self.time_scale, input_seq=self.input_seq, recording=self.recording)

    # -- messages ------------------------------------------------------------------------------
    def _control_all(self, upd: dict[str, Any]) -> P.ControlUpdate:
        """A control change for every flown Simulator (validated by the first: the same section)."""
        for sim in self.sims:
            sim.set_control(upd)
        if self.compare is not None:
            self.sim.set_control(upd)  # the live vehicle keeps the pilot's set-point, holds and gains
        return P.ControlUpdate(control=control_state(self.sim, self.thrust_trim))

    def handle(self, msg: Any) -> list[Any]:
        """Apply one validated client message; returns the messages to send back.
        Raises ConfigError (bad value) — the caller turns it into an Error message."""
        sc = self.sim.scenario
        if isinstance(msg, P.SetManual):
            # thrust None: the page thinks keep altitude holds it; should the hold be off already
            # (the page had not heard), each vehicle keeps the thrust it got when it went off
            for sim in self.sims:
                sim.set_manual(self._thrust(sim, msg.thrust), msg.roll, msg.pitch, msg.yaw_rate)
            self.recorder.manual = (self._thrust(self.sim, msg.thrust), msg.roll, msg.pitch, msg.yaw_rate)
            self.input_seq = msg.seq
            return []
        if isinstance(msg, P.SetSetpoint):
            return [self._control_all({"setpoint_position_m": list(msg.position_m), "setpoint_yaw_deg": msg.yaw_deg})]
        if isinstance(msg, P.SetModes):
            upd = {k: v for k, v in msg.model_dump(exclude={"type"}).items() if v is not None}
            reply = self._control_all(upd) if upd else P.ControlUpdate(control=control_state(self.sim, self.thrust_trim))
            if msg.keep_altitude is False and self.thrust_trim is None:
                # the thrust stick takes over at the thrust the hold gave just now (not the
                # nominal hover: in wind or tilted the hold needs more or less), before the
                # page's next stick; the page centres its stick there
                per_rotor_n = float(np.mean(self._sample[self.view.thrust_cols]))
                # (no step taken yet: no thrust in the sample; the nominal hover then)
                self.thrust_trim = thrust_stick_for(self.sim, per_rotor_n) if per_rotor_n > 0 else hover_thrust_stick(self.sim)
                _, roll, pitch, yaw_rate = self.recorder.manual
                for sim in self.sims:
                    sim.set_manual(self._thrust(sim, None), roll, pitch, yaw_rate)
                self.recorder.manual = (self.thrust_trim, roll, pitch, yaw_rate)
                reply = P.ControlUpdate(control=control_state(self.sim, self.thrust_trim))
            elif msg.keep_altitude is True:
                self.thrust_trim = None
                reply = P.ControlUpdate(control=control_state(self.sim, self.thrust_trim))
            self.persist()
            return [reply]
        if isinstance(msg, (P.SetGains, P.SetGain)):
            # checked against the schema first: a refused gain leaves every vehicle's gains as they were
            upd = loop_update(msg) if isinstance(msg, P.SetGains) else number_update(msg)
            reply = self._control_all(upd)
            self.persist()
            return [reply]
        if isinstance(msg, P.SetController):
            check_flyable(msg.controller)
            reply = self._control_all({"controller": msg.controller})
            self.persist()
            return [reply]
        if isinstance(msg, P.CompareStart):
            if self.replay is not None:
                raise GustlabError("leave the replay (Back to live) before comparing designs")
            self.compare = Compare(self.sim.scenario, msg)  # raises ConfigError naming designs[i].<field>
            self.recorder.active = False
            self.recorder.restart_clock()
            self.probe.reset()
            self._debt_s = 0.0
            return [self.compare.status(), self.recording_status()]
        if isinstance(msg, P.CompareStop):
            self.compare = None
            self.probe = WindProbe(self.sim.scenario)  # the live vehicle's wind, from its own clock
            self.probe.step(int(round(self.sim.time_s / self.sim.dt_s)))
            self.recorder.restart_clock()
            return [P.CompareStatus(active=False, ghosts=False, designs=[], seed=sc.run.seed, run_index=0),
                    self.state_message()]
        if isinstance(msg, P.ReplayRecording):
            if not self.recorder.rows:
                raise GustlabError("nothing recorded yet: Record, then Stop, then Replay recording")
            self.recorder.active = False
            playback = prepare_playback(self.recording_bytes("parquet"), "this session's recording", None,
                                        model_of(self.sim))
            return [self.recording_status(), self.start_replay(playback), self.state_message()]
        if isinstance(msg, P.StudyRun):
            if self.study is None:
                raise GustlabError("no study is open: start the server with gustlab serve --study DIR")
            data, name = self.study.telemetry(msg.cell, msg.run_index)
            self.compare = None
            playback = prepare_playback(data, name, None, model_of(self.sim))
            return [self.start_replay(playback), self.state_message()]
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
                self._advance(max(1, round(self.sim.control_dt_s / self.sim.dt_s)))
            if self.compare is not None:
                return [self.compare.message(self.probe.force_W_n(), self.paused, self.time_scale, self.input_seq)]
            return [self.state_message()]
        if isinstance(msg, P.SetTimeScale):
            self.time_scale = msg.value
            return []
        if isinstance(msg, P.ApplySettings):
            return self.adopt(self.vehicle_for(sc, msg.settings))
        if isinstance(msg, P.RecordCommand):
            if msg.action == "start":
                if self.compare is not None:
                    raise GustlabError("recording records the single vehicle: leave compare mode first")
                self.recorder.start()
            else:
                self.recorder.active = False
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

    def _thrust(self, sim: Simulator, stick: float | None) -> float:
        """The thrust stick for ``sim``: ``stick``, or (None) the trim of the live vehicle, the
        nominal hover of the others."""
        if stick is not None:
            return stick
        return self.thrust_trim if sim is self.sim and self.thrust_trim is not None else hover_thrust_stick(sim)

    def _reset_keep_control(self) -> None:
        self.thrust_trim = None
        c = self.sim.scenario.control
        self.sim.reset()  # clears inputs; the set-point comes back from the scenario's control
        self.sim.set_setpoint(c.setpoint_position_m, c.setpoint_yaw_deg)
        if self.compare is not None:
            self.compare.reset()
        self.probe.reset()
        self.recorder.restart_clock()
        self._debt_s = 0.0
        self._sample = self.view.now(self.sim, self._sample)

    # -- recordings ----------------------------------------------------------------------------
    @property
    def rows(self) -> list[np.ndarray]:
        return self.recorder.rows

    def recording_status(self) -> P.RecordingStatus:
        return P.RecordingStatus(active=self.recording, rows=len(self.recorder.rows),
                                 csv_url=f"/recording/{self.id}.csv", parquet_url=f"/recording/{self.id}.parquet")

    def recording_bytes(self, fmt: str) -> bytes:
        return self.recorder.to_bytes(fmt, self.sim.scenario.to_toml())


def now() -> float:
    return time.perf_counter()
