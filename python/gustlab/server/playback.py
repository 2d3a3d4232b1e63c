"""Playing a parsed replay file: a clock over the file's time, play/pause/seek/speed, and the
sample at the clock as the same State message the live simulation streams."""

from __future__ import annotations

from ..config import loads_scenario
from ..errors import GustlabError
from ..sim import STATUS_NAMES, Simulator
from . import protocol as P
from .replay import OPTIONAL_VECTORS, ReplayData, parse_replay
from .settings import model_of


class Playback:
    """One loaded replay. ``t_s`` is replay time (the file's ``t_s``); it advances by wall time ×
    ``speed`` while ``playing`` and stops at the last sample."""

    def __init__(self, data: ReplayData, model: P.ModelInfo, airframe: str) -> None:
        self.data, self.model, self.airframe = data, model, airframe
        self.t_s = float(data.t_s[0])
        self.playing = True
        self.speed = 1.0

    @property
    def t_start_s(self) -> float:
        return float(self.data.t_s[0])

    @property
    def t_end_s(self) -> float:
        return float(self.data.t_s[-1])

    def advance(self, wall_dt_s: float) -> None:
        if self.playing:
            self.t_s = min(self.t_end_s, self.t_s + wall_dt_s * self.speed)
            if self.t_s >= self.t_end_s:
                self.playing = False

    def play(self) -> None:
        if self.t_s >= self.t_end_s:  # play at the end starts over
            self.t_s = self.t_start_s
        self.playing = True

    def seek(self, t_s: float) -> None:
        self.t_s = min(self.t_end_s, max(self.t_start_s, t_s))

    def status(self) -> P.ReplayStatus:
        d = self.data
        return P.ReplayStatus(active=True, playing=self.playing, t_s=self.t_s, t_start_s=self.t_start_s,
                              t_end_s=self.t_end_s, speed=self.speed, source=d.source, rows=d.rows,
                              run_index=d.run_index, runs=d.runs, airframe=self.airframe, model=self.model,
                              missing=d.missing)

    def state(self, *, input_seq: int, recording: bool) -> P.State:
        """The sample at or before the clock, as a State (absent channels are zero)."""
        d, k = self.data, self.data.frame_index(self.t_s)
        c = d.columns
        get = lambda name: float(c[name][k]) if name in c else 0.0  # noqa: E731
        vec = {key: P.as_vec3(get(n) for n in names) for key, names in OPTIONAL_VECTORS.items()}
        return P.State(
            t_s=float(d.t_s[k]), p_W=(get("x_m"), get("y_m"), get("z_m")), v_W=vec["v_W"],
            q_WB_wxyz=(get("qw"), get("qx"), get("qy"), get("qz")), w_B=vec["w_B"],
            rotor_speed_rad_s=[float(x) for x in d.rotor_speed_rad_s[k]],
            rotor_thrust_n=[float(x) for x in d.rotor_thrust_n[k]], wind_v_W=vec["wind_v_W"],
            delta_att_rad_s=get("delta_att_rad_s"), delta_alt_m=get("delta_alt_m"), delta_pos_m=get("delta_pos_m"),
            status=STATUS_NAMES.get(int(get("status")), "diverged"), paused=not self.playing, time_scale=self.speed,
            input_seq=input_seq, recording=recording, replay=True)


def inactive_status() -> P.ReplayStatus:
    return P.ReplayStatus(active=False, playing=False, t_s=0.0, t_start_s=0.0, t_end_s=0.0, speed=1.0, source="",
                          rows=0, run_index=None, runs=[], airframe="", model=None, missing=[])


def prepare_playback(data: bytes | bytearray, name: str, run_index: int | None, current: P.ModelInfo) -> Playback:
    """Parse a replay file and pick the vehicle to draw: the scenario the file carries (Parquet
    written by gustlab), else the current vehicle. Raises ReplayFileError. (CPU work: call it off
    the event loop.)"""
    parsed = parse_replay(data, name, run_index)
    n_file = parsed.rotor_speed_rad_s.shape[1]
    model, airframe = current, "current vehicle (the file does not name its airframe)"
    if parsed.scenario_toml is not None:
        try:
            sc = loads_scenario(parsed.scenario_toml, source=f"{name} (metadata)")
            model = model_of(Simulator(sc, n=1, threads=1))
            airframe = f"from the file: {sc.meta.name}, {sc.airframe.rotors} rotors"
        except GustlabError as err:
            airframe = f"current vehicle (the file's scenario was rejected: {str(err).splitlines()[0]})"
    if n_file and n_file != model.rotors:
        airframe += f"; the file has {n_file} rotor columns, the drawn vehicle {model.rotors} rotors"
    return Playback(parsed, model, airframe)
