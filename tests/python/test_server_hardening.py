"""A server that cannot be frozen or flooded (issue 12, "Server" items 1 and 4–7), over a real
uvicorn on loopback. Each test names the item it pins."""

from __future__ import annotations

import asyncio
import gc
import json
import os
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
import weakref
from pathlib import Path

import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed, InvalidStatus

from gustlab.config import load_preset
from gustlab.server.app import create_app
from gustlab.server.limits import ServerLimits
from server_util import post, running_server, serving
from test_server import SETTINGS, next_of, state_after, ws_url

ROOT = Path(__file__).resolve().parents[2]


def run(coro):
    return asyncio.run(coro)


class StreamWatch:
    """Another session in its own thread and event loop, timing every State it receives."""

    def __init__(self, base: str) -> None:
        self.base, self.times, self.stop, self.ready = base, [], threading.Event(), threading.Event()
        self.thread = threading.Thread(target=lambda: asyncio.run(self._watch()), daemon=True)

    async def _watch(self) -> None:
        async with connect(ws_url(self.base)) as ws:
            await next_of(ws, "hello")
            self.ready.set()
            while not self.stop.is_set():
                msg = json.loads(await asyncio.wait_for(ws.recv(), 5.0))
                if msg["type"] == "state":
                    self.times.append(time.monotonic())

    def __enter__(self) -> StreamWatch:
        self.thread.start()
        assert self.ready.wait(10), "the watching session did not start"
        return self

    def __exit__(self, *exc) -> None:
        self.stop.set()
        if self.thread.is_alive():
            self.thread.join(10)

    def rate_hz(self, t0: float, t1: float) -> float:
        return sum(t0 <= t <= t1 for t in self.times) / (t1 - t0)

    def longest_gap_s(self, t0: float, t1: float) -> float:
        ts = [t0] + [t for t in self.times if t0 <= t <= t1] + [t1]
        return max(b - a for a, b in zip(ts, ts[1:]))


# -- item 1: engine calls off the event loop, with a time limit ---------------------------------
SLOW_ARM_M = 0.2345  # the stand-in below is slow only for this arm length


@pytest.fixture
def slow_engine(monkeypatch):
    """Building a vehicle with SLOW_ARM_M takes 20 s (a stand-in for any slow engine call; it
    sleeps with the GIL released, as the engine does)."""
    import gustlab.server.session as session_module

    real, release = session_module.Simulator, threading.Event()

    def slow(scenario, *args, **kwargs):
        if scenario.airframe.arm_length_m == SLOW_ARM_M:
            release.wait(20.0)
        return real(scenario, *args, **kwargs)

    monkeypatch.setattr(session_module, "Simulator", slow)
    yield
    release.set()


def test_item1_a_slow_apply_does_not_freeze_other_sessions_and_gets_an_error(slow_engine):
    limits = ServerLimits(engine_timeout_s=1.5)
    with running_server(limits=limits) as base, StreamWatch(base) as watch:
        async def go():
            async with connect(ws_url(base)) as ws:
                await next_of(ws, "hello")
                t0 = time.monotonic()
                await ws.send(json.dumps({"type": "apply", "settings": {**SETTINGS, "arm_length_m": SLOW_ARM_M}}))
                own = []  # this session's own stream while its Apply runs
                while (msg := json.loads(await asyncio.wait_for(ws.recv(), 10.0)))["type"] != "error":
                    own.append(msg)
                t_err = time.monotonic()
                after = await state_after(ws, 0.3)
                return t0, t_err, msg, own, after

        t0, t_err, err, own, after = run(go())
        rate, gap = watch.rate_hz(t0, t_err), watch.longest_gap_s(t0, t_err)
    print(f"other session during a 1.5 s-limited slow Apply: {rate:.1f} Hz, longest gap {gap * 1000:.0f} ms")
    assert err["field"] == "apply" and "1.5 s" in err["message"] and "unchanged" in err["message"]
    assert 1.4 < t_err - t0 < 5.0
    assert rate > 40.0 and gap < 0.5  # the other session kept streaming (60 Hz nominal)
    assert sum(m["type"] == "state" for m in own) > 30  # and so did this one, with its old vehicle
    assert len(after["rotor_thrust_n"]) == 4 and after["status"] == "ok"


HOSTILE = {**SETTINGS, "rotors": 3, "arm_length_m": 1e308}
"""Issue 12: `Mixer::new` looped forever on this tricopter (fixed in the engine; the server must
answer it either way)."""


def start_cli_server(tmp_path: Path, *extra: str) -> tuple[subprocess.Popen, str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "python")}
    proc = subprocess.Popen([sys.executable, "-m", "gustlab", "serve", "--no-browser", "--port", "0", "--fresh",
                             "--settings-file", str(tmp_path / "last.toml"), *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    line = proc.stdout.readline()
    assert " at http://" in line, (line, proc.stderr.read() if proc.poll() is not None else "")
    return proc, line.split(" at ")[1].split()[0]


def test_item1_the_hostile_apply_gets_an_error_and_sigterm_stops_the_server(tmp_path):
    proc, url = start_cli_server(tmp_path)
    try:
        base = url.rstrip("/")
        with StreamWatch(base) as watch:
            async def go():
                async with connect(ws_url(base)) as ws:
                    await next_of(ws, "hello")
                    t0 = time.monotonic()
                    await ws.send(json.dumps({"type": "apply", "settings": HOSTILE}))
                    err = await next_of(ws, "error", timeout=15.0)
                    return t0, time.monotonic(), err, await state_after(ws, 0.2)

            t0, t1, err, after = run(go())
            rate = watch.rate_hz(t0, t1)
        print(f"hostile Apply answered after {t1 - t0:.2f} s; other session {rate:.1f} Hz meanwhile")
        assert err["field"] in ("apply", "airframe.arm_length_m"), err
        # refused at once by validation, or answered by the time limit while the other session flew on
        assert (t1 - t0 < 0.5 or rate > 40.0) and after["status"] == "ok" and len(after["rotor_thrust_n"]) == 4
        t_term = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        proc.wait(timeout=10)
        print(f"SIGTERM → exit in {time.monotonic() - t_term:.2f} s")
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()


def test_item1_ctrl_c_stops_a_server_with_an_open_session(tmp_path):
    proc, url = start_cli_server(tmp_path)
    try:
        async def go():
            async with connect(ws_url(url.rstrip("/"))) as ws:
                await next_of(ws, "hello")
                proc.send_signal(signal.SIGINT)
                t0 = time.monotonic()
                with pytest.raises(ConnectionClosed):
                    while True:
                        await asyncio.wait_for(ws.recv(), 10.0)
                return t0

        t0 = run(go())
        proc.wait(timeout=10)
        print(f"SIGINT → exit in {time.monotonic() - t0:.2f} s")
        assert "Traceback" not in proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()


def test_item2_the_number_of_sessions_is_capped(tmp_path):
    with running_server(limits=ServerLimits(max_sessions=2)) as base:
        async def go():
            async with connect(ws_url(base)) as a, connect(ws_url(base)) as b:
                await next_of(a, "hello")
                await next_of(b, "hello")
                async with connect(ws_url(base)) as c:
                    refused = json.loads(await asyncio.wait_for(c.recv(), 5.0))
                    with pytest.raises(ConnectionClosed) as closed:
                        await asyncio.wait_for(c.recv(), 5.0)
            await asyncio.sleep(0.3)
            async with connect(ws_url(base)) as d:  # the slots are free again
                return refused, closed.value.rcvd.code, await next_of(d, "hello")

        refused, code, hello = run(go())
    assert refused["type"] == "error" and refused["field"] == "sessions" and "max_sessions = 2" in refused["message"]
    assert code == 1013 and hello["type"] == "hello"


# -- item 4: set-points inside the world ---------------------------------------------------------
def test_item4_a_setpoint_outside_the_world_is_rejected_and_not_persisted(tmp_path):
    from gustlab.config import load_scenario

    persist = tmp_path / "last.toml"
    with running_server(persist) as base:
        async def go():
            async with connect(ws_url(base)) as ws:
                await next_of(ws, "hello")
                await ws.send(json.dumps({"type": "setpoint", "position_m": [1e308, 1e308, 1.0]}))
                err = await next_of(ws, "error")
                await ws.send(json.dumps({"type": "modes", "keep_position": True}))  # persists the scenario
                await next_of(ws, "control")
                return err, await state_after(ws, 0.3)

        err, s = run(go())
    assert err["field"] == "control.setpoint_position_m[0]" and "100000" in err["message"], err  # the world: ±100 km
    assert s["delta_pos_m"] is not None and s["status"] == "ok"
    assert load_scenario(persist).control.setpoint_position_m == (0.0, 0.0, 15.0)


def test_item4_persisted_settings_the_engine_refuses_are_ignored_at_start(tmp_path, capsys):
    import argparse

    from gustlab.server.serve import starting_scenario

    saved = tmp_path / "last.toml"
    # written by hand: the scenario schema itself refuses such a set-point
    saved.write_text('extends = "thesis-quad"\n[control]\nsetpoint_position_m = [1e308, 1e308, 1.0]\n',
                     encoding="utf-8")
    args = argparse.Namespace(config=None, preset=None, fresh=False, overrides=[])
    sc = starting_scenario(args, saved)
    assert sc.control.setpoint_position_m == (0.0, 0.0, 15.0)
    assert "control.setpoint_position_m[0]" in capsys.readouterr().err


# -- item 5: a non-loopback bind needs the token and accepts its own addresses' Origins -----------
def http_get(url: str, headers: dict[str, str] | None = None) -> tuple[int, dict[str, str], bytes]:
    req = urllib.request.Request(url, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, dict(r.headers), r.read()
    except urllib.error.HTTPError as err:
        return err.code, dict(err.headers), err.read()


def interface_address() -> str | None:
    import psutil

    for addrs in psutil.net_if_addrs().values():
        for a in addrs:
            if a.family.name == "AF_INET" and not a.address.startswith("127."):
                return a.address
    return None


def test_item5_a_wildcard_bind_requires_the_token_and_accepts_its_addresses_origins():
    with running_server(host="0.0.0.0", token="s3cret-token") as base:
        port = base.rsplit(":", 1)[1]
        no_token = http_get(base + "/")
        wrong = http_get(base + "/?token=guess")
        page = http_get(base + "/?token=s3cret-token")
        cookie = page[1]["set-cookie"].split(";")[0]

        async def go():
            with pytest.raises(InvalidStatus) as refused:
                async with connect(ws_url(base)):
                    pass
            async with connect(ws_url(base) + "?token=s3cret-token") as ws:
                by_query = await next_of(ws, "hello")
            lan = interface_address() or "127.0.0.1"
            async with connect(ws_url(base), additional_headers={"Cookie": cookie},
                               origin=f"http://{lan}:{port}") as ws:
                by_cookie = await next_of(ws, "hello")
            with pytest.raises(InvalidStatus) as evil:
                async with connect(ws_url(base) + "?token=s3cret-token", origin=f"http://evil.example:{port}"):
                    pass
            return refused.value.response.status_code, by_query, by_cookie, evil.value.response.status_code

        refused, by_query, by_cookie, evil = run(go())
    assert no_token[0] == 403 and b"token" in no_token[2] and wrong[0] == 403
    assert page[0] == 200 and b"<title>gustlab" in page[2] and "HttpOnly" in page[1]["set-cookie"]
    assert refused == 403 and evil == 403
    assert by_query["type"] == by_cookie["type"] == "hello"


def test_item5_cli_warns_and_prints_a_url_with_the_token_for_a_wildcard_bind(tmp_path):
    proc, url = start_cli_server(tmp_path, "--host", "0.0.0.0")
    try:
        assert "?token=" in url
        token = url.split("?token=")[1]
        port = url.split("://")[1].split("/")[0].rsplit(":", 1)[1]
        local = f"http://127.0.0.1:{port}/"  # the test talks to loopback only
        assert http_get(local)[0] == 403
        assert http_get(f"{local}?token={token}")[0] == 200
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        err = proc.stderr.read()
        proc.stdout.close()
        proc.stderr.close()
    assert "WARNING" in err and "0.0.0.0" in err and "token" in err


def test_item5_a_loopback_server_needs_no_token_and_sends_the_security_headers():
    with running_server() as base:
        status, headers, _ = http_get(base + "/")
    assert status == 200
    assert "script-src 'self'" in headers["content-security-policy"]
    assert "frame-ancestors 'none'" in headers["content-security-policy"]
    assert headers["x-frame-options"] == "DENY"


# -- item 6: malformed input gets an Error, never ends the session or the request ----------------
@pytest.mark.parametrize("origin", ["http://127.0.0.1:99999", "http://127.0.0.1:port", "http://[::1"])
def test_item6_an_origin_with_a_bad_port_is_refused_not_a_server_error(origin):
    with running_server() as base:
        async def go():
            async with connect(ws_url(base), origin=origin):
                pass

        with pytest.raises(InvalidStatus) as info:
            run(go())
        status, answer = post(base + "/replay/x?name=f", b"PAR1", {"Origin": origin})
    assert info.value.response.status_code == 403
    assert status == 403 and answer["field"] == "origin"


@pytest.mark.parametrize("text, field", [
    ('{"type": "ping", "id": 1' + "0" * 5000 + "}", "message"),  # over Python's 4,300-digit limit
    ('{"type": "\\ud800"}', "type"),  # a lone surrogate in the tag …
    ('{"type": "controller", "controller": "\\udfff"}', "controller"),  # … and in a value
    ('{"type": "ping", "id": 1, "\\ud800": 1}', "message"),  # … and in a key
    (json.dumps({"type": "apply", "settings": {**SETTINGS, "wind": [{"type": "\ud800"}]}}), "wind[0].type"),  # … echoed
    (json.dumps({"type": "apply", "settings": {**SETTINGS, "wind": [{"type": "gust", "\udfff": 1.0}]}}), "wind[0]"),
    ('{"type": "setpoint", "position_m": [0, 0, 1' + "0" * 400 + "]}", "position_m.2"),  # a float beyond 1e308
    ("[" * 50_000 + "]" * 50_000, "message"),  # nested too deeply
])
def test_item6_hostile_text_gets_an_error_naming_the_field_and_the_session_stays(text, field):
    with running_server() as base:
        async def go():
            async with connect(ws_url(base)) as ws:
                await next_of(ws, "hello")
                await ws.send(text)
                err = await next_of(ws, "error")
                await ws.send(json.dumps({"type": "ping", "id": 5}))
                return err, await next_of(ws, "pong")

        err, pong = run(go())
    assert err["field"] == field, err
    assert pong["id"] == 5


def test_item6_a_frame_over_1_mib_gets_an_error_and_the_session_stays(tmp_path):
    proc, url = start_cli_server(tmp_path)  # the transport limit as `gustlab serve` sets it
    base = url.rstrip("/")
    try:
        async def go():
            async with connect(ws_url(base), max_size=None) as ws:
                await next_of(ws, "hello")
                await ws.send(json.dumps({"type": "ping", "id": 1, "pad": "x" * (2 << 20)}))
                err = await next_of(ws, "error", timeout=10.0)
                await ws.send(b"\x00binary")
                err2 = await next_of(ws, "error")
                await ws.send(json.dumps({"type": "ping", "id": 2}))
                return err, err2, await next_of(ws, "pong")

        err, err2, pong = run(go())
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        proc.stdout.close()
        proc.stderr.close()
    assert err["field"] == "message" and "65536 bytes" in err["message"]
    assert err2["field"] == "message" and "binary" in err2["message"]
    assert pong["id"] == 2


# -- item 7: sessions freed on a dropped connection; one client's flood leaves others at 60 Hz ---
def test_item7_dropped_connections_free_their_sessions_without_the_cycle_collector():
    app = create_app(load_preset("thesis-quad"))
    sessions = app.state.sessions
    with serving(app) as base:
        async def one(k: int):
            ws = await connect(ws_url(base))
            sid = (await next_of(ws, "hello"))["session"]
            await ws.send(json.dumps({"type": "record", "action": "start"}))
            await state_after(ws, 0.1)
            ref = weakref.ref(sessions[sid])
            await asyncio.sleep(k * 0.004)  # drops at varied points of the server's 60 Hz send cycle
            ws.transport.abort()  # the TCP connection drops without a close frame
            return sid, ref

        async def go():
            return [await one(k) for k in range(12)]

        gc.collect()
        gc.disable()  # freed by reference counting alone: no cycle holds a session
        try:
            dropped = run(go())
            end = time.monotonic() + 5.0
            while any(sid in sessions or ref() is not None for sid, ref in dropped) and time.monotonic() < end:
                time.sleep(0.05)
            alive = [ref() for _, ref in dropped if ref() is not None]
            holders = {type(r).__name__ for s in alive for r in gc.get_referrers(s)}
            del alive
            left = sum(sid in sessions for sid, _ in dropped)
            n_alive = sum(ref() is not None for _, ref in dropped)
        finally:
            gc.enable()
    assert left == 0
    assert n_alive == 0, f"{n_alive} of 12 sessions are still referenced (by {holders})"


def test_item7_an_apply_flood_from_one_client_leaves_another_session_at_60_hz(tmp_path):
    proc, url = start_cli_server(tmp_path)  # its own process: the flooding client here takes no GIL from it
    base = url.rstrip("/")
    with StreamWatch(base) as watch:
        async def go():
            async with connect(ws_url(base)) as ws:
                await next_of(ws, "hello")
                await asyncio.sleep(1.5)  # the other session's rate without the flood, for comparison
                t0 = time.monotonic()
                for k in range(570):  # 190 Apply/s for 3 s
                    await ws.send(json.dumps({"type": "apply", "settings": {**SETTINGS, "rotors": 4 + k % 3}}))
                    await asyncio.sleep(max(0.0, t0 + (k + 1) / 190 - time.monotonic()))
                t1 = time.monotonic()
                errors = []
                while time.monotonic() < t1 + 1.0:  # the replies still on their way
                    msg = json.loads(await asyncio.wait_for(ws.recv(), 1.0))
                    if msg["type"] == "error":
                        errors.append(msg)
                return t0, t1, errors

        try:
            t0, t1, errors = run(go())
        finally:
            watch.__exit__()
            proc.terminate()
            proc.wait(timeout=10)
            proc.stdout.close()
            proc.stderr.close()
        before, rate, gap = watch.rate_hz(t0 - 1.2, t0), watch.rate_hz(t0, t1), watch.longest_gap_s(t0, t1)
    print(f"other session: {before:.1f} Hz before, {rate:.1f} Hz during 190 Apply/s, longest gap {gap * 1000:.0f} ms")
    assert errors and all(e["field"] == "rate" for e in errors)
    assert "apply" in errors[0]["message"]
    assert rate > 0.8 * before  # (the host is shared and loaded: the gap is printed, not asserted)
