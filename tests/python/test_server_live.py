"""The live session's server side without a browser: the thesis wind force the page shows, the
fixed-rate recording, the yaw hold, and compare mode's common random numbers."""

from __future__ import annotations

import io

import numpy as np
import pyarrow.parquet as pq
import pytest

from gustlab import Simulator
from gustlab.config import load_preset
from gustlab.errors import ConfigError
from gustlab.server import protocol as P
from gustlab.server.flight import THESIS_YAW_HOLD, interactive
from gustlab.server.session import Session
from gustlab.server.wind_probe import WindProbe
from server_util import fly_telemetry


def test_the_probe_reports_the_force_that_moves_the_thesis_vehicle():
    """Independent check: a thesis-fidelity vehicle with no thrust and no ground falls with
    horizontal acceleration F/m − c·v (thesis §4.2.2 model, no air velocity); integrating that
    with the probe's force reproduces the engine's horizontal velocity."""
    sc = load_preset("thesis-quad").with_updates({"ground": {"enabled": False}, "initial": {"position_m": [0, 0, 500]}})
    live = Simulator(sc, n=1, threads=1)
    live.set_wrench(0.0, (0.0, 0.0, 0.0))
    probe = WindProbe(sc)
    assert probe.sim is not None
    m = float(live.model_info["mass_kg"])
    c = sc.thesis_model.linear_damping_per_s
    dt = live.dt_s
    v = np.zeros(2)
    forces = []
    for _ in range(2000):
        probe.step(1)
        f = np.array(probe.force_W_n()[:2])  # the force acting during this step (advanced before integrating)
        forces.append(f)
        v = v + dt * (f / m - c * v)  # semi-implicit enough at 1 ms for a 2 s check
        live.step_sample(1)
    v_engine = live.state["v_W"][0][:2]
    assert np.linalg.norm(v_engine) > 0.1  # the wind did push it
    assert v_engine == pytest.approx(v, rel=0.01, abs=1e-3)
    mean = np.mean(forces, axis=0)
    assert np.degrees(np.arctan2(mean[1], mean[0])) == pytest.approx(-45.0, abs=15)  # Table 1: 45° thesis → −45° ours


def test_no_probe_when_the_wind_acts_as_air_velocity():
    sc = load_preset("thesis-quad").with_updates({"fidelity": "physical"})
    assert WindProbe(sc).sim is None and WindProbe(sc).force_W_n() == (0.0, 0.0, 0.0)


def test_recording_is_at_the_telemetry_rate_in_the_fly_schema(tmp_path):
    s = Session(load_preset("thesis-quad"))
    s.handle(P.RecordCommand(type="record", action="start"))
    wall = 0.0
    rng = np.random.default_rng(1)
    for _ in range(90):  # irregular ticks, as a real event loop gives
        wall += rng.uniform(0.005, 0.03)
        s.tick(wall)
    s.handle(P.SetManual(type="manual", yaw_rate=0.5, seq=3))
    for _ in range(30):
        wall += 0.02
        s.tick(wall)
    s.handle(P.RecordCommand(type="record", action="stop"))
    table = pq.read_table(io.BytesIO(s.recording_bytes("parquet")))
    t = table.column("t_s").to_numpy()
    hz = load_preset("thesis-quad").run.telemetry_hz
    assert np.diff(t) == pytest.approx(np.full(len(t) - 1, 1 / hz), abs=1e-9)
    fly = pq.read_table(fly_telemetry(tmp_path, "thesis-quad", 0.5)).schema
    assert table.schema.names[:len(fly.names)] == fly.names  # gustlab fly's columns first, in order
    for name in fly.names:
        assert table.schema.field(name).type == fly.field(name).type
    extra = table.schema.names[len(fly.names):]
    assert extra == ["setpoint_x_m", "setpoint_y_m", "setpoint_z_m", "setpoint_yaw_deg", "keep_attitude", "keep_altitude",
                     "keep_position", "manual_thrust", "manual_roll", "manual_pitch", "manual_yaw_rate",
                     "wind_force_x_n", "wind_force_y_n", "wind_force_z_n", "controller"]
    assert table.column("controller").to_pylist()[0] == "thesis-pid"
    assert table.column("setpoint_z_m").to_numpy()[0] == 15.0
    yaw = table.column("manual_yaw_rate").to_numpy()
    assert yaw[0] == 0.0 and yaw[-1] == 0.5
    assert np.linalg.norm(table.column("wind_force_x_n").to_numpy()) > 0


def test_live_sessions_get_the_thesis_yaw_hold_and_keep_other_gains():
    base = load_preset("thesis-quad")
    assert base.control.thesis_pid.yaw.kp == 0.0
    sc = interactive(base)
    assert sc.control.thesis_pid.yaw.model_dump() == THESIS_YAW_HOLD
    assert sc.control.thesis_pid.attitude == base.control.thesis_pid.attitude
    custom = base.with_updates({"control": {"thesis_pid": {"yaw": {"kp": 5.0}}}})
    assert interactive(custom).control.thesis_pid.yaw.kp == 5.0  # a chosen yaw gain is kept


def designs(*ds):
    return P.CompareStart(type="compare", designs=[P.Design(**d) for d in ds])


def test_compare_designs_share_one_wind_realisation():
    s = Session(load_preset("thesis-quad").with_updates({"fidelity": "physical"}))
    replies = s.handle(designs({"name": "quad", "rotors": 4}, {"name": "hexa", "rotors": 6}, {"name": "quad again"}))
    status = replies[0]
    assert status.active and [d.rotors for d in status.designs] == [4, 6, 4]
    wall = 0.0
    for _ in range(120):
        wall += 1 / 60
        s.tick(wall)
    msg = s.take_outbox()[-1]
    assert isinstance(msg, P.CompareState) and len(msg.states) == 3
    winds = [st.wind_v_W for st in msg.states]
    assert winds[0] == winds[1] == winds[2] and np.linalg.norm(winds[0]) > 0  # common random numbers
    assert msg.states[0].p_W == msg.states[2].p_W  # the same design flies the same path
    assert msg.states[0].p_W != msg.states[1].p_W
    assert msg.stats[0].samples > 100 and msg.stats[1].delta_pos_rms_m > 0


def test_a_bad_design_names_its_field_and_keeps_the_live_vehicle():
    s = Session(load_preset("thesis-quad"))
    with pytest.raises(ConfigError) as err:
        s.handle(designs({"name": "a"}, {"name": "b", "rotors": 13}))
    assert err.value.field == "designs[1].airframe.rotors"
    assert s.compare is None
