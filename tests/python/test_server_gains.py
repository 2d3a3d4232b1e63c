"""The gains panel's protocol: every controller's gains table from the engine's schema (Hello,
ControlState), PID tables and numbers set live, bad input refused by name, gains persisted."""

from __future__ import annotations

import argparse
import json
import math

import pytest
from websockets.asyncio.client import connect

from gustlab.config import engine_schema, load_preset, load_scenario
from gustlab.errors import ConfigError
from gustlab.server import protocol as P
from gustlab.server.app import create_app
from gustlab.server.serve import starting_scenario
from gustlab.server.session import Session
from server_util import running_server, serving
from test_server import next_of, run, state_after, ws_url


@pytest.fixture(scope="module")
def base():
    with running_server() as url:
        yield url


def _table(key: str) -> list[dict]:
    """The schema's fields of ``control.<key>``."""
    return engine_schema.struct(engine_schema.spec("ControlConfig", key)["struct"])["fields"]


def _flying_se3_session() -> tuple[Session, float]:
    """The f450 without wind, climbed to its 15 m set-point, then switched to se3; the wall clock."""
    s = Session(load_preset("f450").with_updates({"wind": []}))
    wall = 0.0
    for _ in range(10 * 30):
        wall += 1 / 30
        s.tick(wall)
    s.handle(P.SetController(type="controller", controller="se3"))
    return s, wall


def _fly(s: Session, wall: float, seconds: float) -> tuple[P.State, float]:
    state = s.state_message()
    for _ in range(int(seconds * 30)):
        wall += 1 / 30
        state = s.tick(wall)
    return state, wall


def test_hello_describes_each_controllers_gains_table_from_the_schema():
    s = Session(load_preset("thesis-quad"))
    hello = s.hello()
    keys = [c["gains"] for c in engine_schema.controllers() if c["gains"]]
    assert list(hello.gain_fields) == keys == list(hello.control.gains)
    for key in keys:
        table = {f["name"]: f for f in _table(key)}
        fields = hello.gain_fields[key]
        assert [f.name for f in fields] == [n for n, f in table.items() if f["kind"] in ("float", "table")]
        for f in fields:
            entry = table[f.name]
            assert (f.path, f.unit, f.doc) == (f"control.{key}.{f.name}", entry["unit"], entry["doc"])
            value = hello.control.gains[key][f.name]
            if f.kind == "pid":
                assert [t.name for t in f.terms] == ["kp", "ki", "kd"] and isinstance(value, P.Gains)
                assert f.terms[0].max == engine_schema.spec("PidGains", "kp")["range"]["max"]["value"]
            else:
                assert f.terms == [] and isinstance(value, float) and engine_schema.in_range(entry, value)
                assert f.min == entry["range"]["min"]["value"] and f.max == entry["range"]["max"]["value"]
    se3 = {f.name: f for f in hello.gain_fields["se3"]}
    assert se3["rate_kw"].kind == "float" and se3["rate_kw"].unit == "1/s" and se3["position"].kind == "pid"
    assert hello.control.gains["se3"]["rate_kw"] == load_preset("thesis-quad").control.se3.rate_kw


def test_a_scalar_se3_gain_set_live_reaches_the_engine_and_the_vehicle_keeps_flying():
    """Two identical f450s fly se3; one gets a softer rate loop (rate_kw) in flight. Both then fly
    to a new set-point: the scenario and ControlState carry the new gain, the changed vehicle
    moves differently (the engine flies it), and both arrive."""
    changed, wall = _flying_se3_session()
    twin, _ = _flying_se3_session()
    kw = changed.sim.scenario.control.se3.rate_kw * 0.6
    [reply] = changed.handle(P.SetGain(type="gain", controller="se3", field="rate_kw", value=kw))
    assert reply.control.gains["se3"]["rate_kw"] == kw and changed.sim.scenario.control.se3.rate_kw == kw
    assert reply.control.controller == "se3"
    for s in (changed, twin):
        s.handle(P.SetSetpoint(type="setpoint", position_m=(2.0, 0.0, 15.0)))
    a, _ = _fly(changed, wall, 1.0)
    b, _ = _fly(twin, wall, 1.0)
    assert a.w_B != b.w_B and a.p_W != b.p_W  # the engine flies the new gain
    a, _ = _fly(changed, wall + 1.0, 6.0)
    assert a.status == "ok" and abs(a.p_W[0] - 2.0) < 0.1 and abs(a.p_W[2] - 15.0) < 0.1, a.p_W


def test_a_pid_table_of_se3_is_still_set_with_gains():
    s, wall = _flying_se3_session()
    [reply] = s.handle(P.SetGains(type="gains", controller="se3", loop="altitude", kd=3.0))
    got = reply.control.gains["se3"]["altitude"]
    assert isinstance(got, P.Gains) and got.kd == 3.0 and s.sim.scenario.control.se3.altitude.kd == 3.0
    state, _ = _fly(s, wall, 2.0)
    assert state.status == "ok" and abs(state.p_W[2] - 15.0) < 0.2


BAD_INPUT = [
    pytest.param({"type": "gain", "controller": "lqr", "field": "rate_kw", "value": 1.0},
                 "controller", ['"lqr"', "'se3'"], id="unknown-controller-key"),
    pytest.param({"type": "gains", "controller": "lqr", "loop": "position", "kp": 1.0},
                 "controller", ['"lqr"', "'thesis_pid'"], id="unknown-controller-key-of-a-table"),
    pytest.param({"type": "gain", "controller": "se3", "field": "rate_kx", "value": 1.0},
                 "field", ['"rate_kx"', "rate_kw", "attitude_kr"], id="unknown-field"),
    pytest.param({"type": "gains", "controller": "thesis_pid", "loop": "rate", "kp": 1.0},
                 "loop", ['"rate"', "attitude", "altitude", "position", "yaw"], id="unknown-loop"),
    pytest.param({"type": "gain", "controller": "se3", "field": "position", "value": 1.0},
                 "field", ['"position"', "control.se3.position is a PID table", '"gains"', "rate_kw"],
                 id="pid-table-sent-as-a-number"),
    pytest.param({"type": "gains", "controller": "se3", "loop": "rate_kw", "kp": 1.0},
                 "loop", ['"rate_kw"', "control.se3.rate_kw is a number", '"gain"', "position"],
                 id="number-sent-as-a-pid-table"),
    pytest.param({"type": "gain", "controller": "se3", "field": "rate_kw", "value": -1.0},
                 "control.se3.rate_kw", ["-1.0", "allowed 0 ≤ rate_kw ≤ 1000000"], id="number-below-its-range"),
    pytest.param({"type": "gain", "controller": "pid", "field": "integral_limit_fraction", "value": 1.5},
                 "control.pid.integral_limit_fraction", ["1.5", "0 ≤ integral_limit_fraction ≤ 1"],
                 id="number-above-its-range"),
    pytest.param({"type": "gain", "controller": "se3", "field": "max_rate_rad_s", "value": 0.0},
                 "control.se3.max_rate_rad_s", ["0.0", "0 < max_rate_rad_s ≤ 1000"], id="number-at-an-open-bound"),
    pytest.param({"type": "gains", "controller": "se3", "loop": "position", "kp": 2e6},
                 "control.se3.position.kp", ["2000000.0", "0 ≤ kp ≤ 1000000"], id="pid-term-above-its-range"),
    pytest.param({"type": "gain", "controller": "se3", "field": "rate_kw", "value": math.nan},
                 "control.se3.rate_kw", ["nan", "not a finite number", "0 ≤ rate_kw ≤ 1000000"], id="nan"),
    pytest.param({"type": "gains", "controller": "pid", "loop": "rate", "ki": math.inf},
                 "control.pid.rate.ki", ["inf", "not a finite number"], id="inf"),
    pytest.param({"type": "gain", "controller": "se3", "field": "rate_kw", "value": "fast"},
                 "value", ['"fast"', "number"], id="not-a-number"),
]


@pytest.mark.parametrize("message, field, words", BAD_INPUT)
def test_bad_gains_are_refused_naming_field_value_and_what_is_allowed_and_nothing_changes(base, message, field,
                                                                                          words):
    async def go():
        async with connect(ws_url(base)) as ws:
            hello = await next_of(ws, "hello")
            await ws.send(json.dumps(message))  # json writes NaN / Infinity, which Python's parser reads
            err = await next_of(ws, "error")
            await ws.send(json.dumps({"type": "modes"}))  # no change: the control state as it is
            after = await next_of(ws, "control")
            return hello, err, after, await state_after(ws, 0.3)

    hello, err, after, state = run(go())
    assert err["field"] == field, err
    for w in words:
        assert w in err["message"], (w, err["message"])
    assert after["control"]["gains"] == hello["control"]["gains"]  # the vehicle keeps its gains
    assert state["status"] == "ok" and not state["paused"]


def test_a_switch_to_a_controller_without_gains_is_refused():
    s = Session(load_preset("thesis-quad"))
    with pytest.raises(ConfigError) as e:
        s.handle(P.SetController(type="controller", controller="open-loop"))
    assert e.value.field == "controller" and "one of the controllers with gains: thesis-pid, pid, se3" in str(e.value)
    assert s.sim.scenario.control.controller == "thesis-pid"


def test_scalar_gains_persist_across_a_server_restart(tmp_path):
    path = tmp_path / "last.toml"

    async def set_gains(url):
        async with connect(ws_url(url)) as ws:
            await next_of(ws, "hello")
            await ws.send(json.dumps({"type": "gain", "controller": "se3", "field": "rate_kw", "value": 21.5}))
            await ws.send(json.dumps({"type": "gain", "controller": "pid", "field": "derivative_cutoff_hz",
                                      "value": 40.0}))
            await next_of(ws, "control")
            return await next_of(ws, "control")

    async def hello_of(url):
        async with connect(ws_url(url)) as ws:
            return await next_of(ws, "hello")

    with running_server(path) as url:
        ctl = run(set_gains(url))["control"]
        reloaded = run(hello_of(url))  # a page reload: a new session
    assert ctl["gains"]["se3"]["rate_kw"] == 21.5 and ctl["gains"]["pid"]["derivative_cutoff_hz"] == 40.0
    assert reloaded["control"]["gains"]["se3"]["rate_kw"] == 21.5
    sc = load_scenario(path)
    assert sc.control.se3.rate_kw == 21.5 and sc.control.pid.derivative_cutoff_hz == 40.0
    args = argparse.Namespace(config=None, preset=None, fresh=False, overrides=[])
    with serving(create_app(starting_scenario(args, path), persist_path=path)) as url:  # `gustlab serve` again
        restarted = run(hello_of(url))
    assert restarted["control"]["gains"]["se3"]["rate_kw"] == 21.5
    assert restarted["control"]["gains"]["pid"]["derivative_cutoff_hz"] == 40.0
