"""Replay over a real server: uploading `gustlab fly` telemetry and page recordings, the frames it
streams, its controls, and a clear Error (naming the column or the file) for every bad file."""

from __future__ import annotations

import asyncio
import io
import json
import time
import urllib.request
from urllib.parse import quote

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest
from websockets.asyncio.client import connect

from server_util import fly_telemetry, post
from test_server import next_of, state_after, ws_url


@pytest.fixture(scope="module")
def flight(tmp_path_factory):
    """3 s of the thesis hexacopter: telemetry.parquet (with its scenario) and telemetry.csv."""
    out = tmp_path_factory.mktemp("fly")
    path = fly_telemetry(out, "thesis-hexa", 3.0)
    return {"parquet": path, "csv": out / "telemetry.csv", "table": pq.read_table(path)}


def upload(base: str, sid: str, body: bytes, name: str, **query) -> tuple[int, dict]:
    q = "&".join(f"{k}={quote(str(v))}" for k, v in {"name": name, **query}.items())
    return post(f"{base}/replay/{sid}?{q}", body)


def download(url: str) -> bytes:
    with urllib.request.urlopen(url, timeout=30) as r:
        return r.read()


def parquet_bytes(table: pa.Table) -> bytes:
    buf = io.BytesIO()
    pq.write_table(table, buf)
    return buf.getvalue()


def csv_bytes(table: pa.Table) -> bytes:
    buf = io.BytesIO()
    pacsv.write_csv(table, buf)
    return buf.getvalue()


def row_at(table: pa.Table, t_s: float) -> dict:
    t = table.column("t_s").to_numpy()
    k = int(np.flatnonzero(np.isclose(t, t_s, rtol=0, atol=1e-9))[0])
    return {c: table.column(c)[k].as_py() for c in table.column_names}


def test_fly_parquet_replays_its_path_and_draws_its_airframe(base, flight):
    table = flight["table"]

    async def go():
        async with connect(ws_url(base)) as ws:
            hello = await next_of(ws, "hello")
            status, answer = await asyncio.to_thread(upload, base, hello["session"],
                                                     flight["parquet"].read_bytes(), "telemetry.parquet")
            pushed = await next_of(ws, "replay_status")
            await ws.send(json.dumps({"type": "replay_speed", "value": 2.0}))
            frames = []
            end = time.monotonic() + 1.0
            while time.monotonic() < end:
                frames.append(await next_of(ws, "state"))
            await ws.send(json.dumps({"type": "replay_seek", "t_s": 1.0}))
            seek = await next_of(ws, "replay_status")
            await ws.send(json.dumps({"type": "replay", "action": "stop"}))
            stopped = await next_of(ws, "replay_status")
            live = await next_of(ws, "state")
            return hello, status, answer, pushed, frames, seek, stopped, live

    hello, status, answer, pushed, frames, seek, stopped, live = asyncio.run(go())
    assert status == 200, answer
    assert hello["model"]["rotors"] == 4  # the live vehicle is the quadrotor …
    assert answer["model"]["rotors"] == 6 and "thesis-hexa" in answer["airframe"]  # … the replay draws the hexa
    assert answer["rows"] == table.num_rows and answer["run_index"] == 0 and answer["runs"] == [0]
    assert pushed["active"] and pushed["source"] == "telemetry.parquet"
    replayed = [f for f in frames if f["replay"]]
    assert len(replayed) > 20
    ts = [f["t_s"] for f in replayed]
    assert ts[-1] - ts[0] > 1.0 and all(b >= a for a, b in zip(ts, ts[1:]))  # moving forward at 2×
    for f in replayed[::5]:  # every frame is the file's sample at its time
        r = row_at(table, f["t_s"])
        assert f["p_W"] == [r["x_m"], r["y_m"], r["z_m"]]
        assert f["q_WB_wxyz"] == [r["qw"], r["qx"], r["qy"], r["qz"]]
        assert f["rotor_speed_rad_s"] == [r[f"rotor{k}_speed_rad_s"] for k in range(1, 7)]
    assert seek["t_s"] == pytest.approx(1.0)
    assert stopped["active"] is False
    assert live["replay"] is False and live["paused"] is True and len(live["rotor_thrust_n"]) == 4


def test_page_recording_csv_replays_on_the_current_vehicle(tmp_path):
    from gustlab.config import load_preset
    from gustlab.server.playback import prepare_playback
    from gustlab.server.session import Session

    s = Session(load_preset("thesis-quad"))
    s.handle(s_msg("record", action="start"))
    for k in range(30):
        s.tick(k * 0.02)
    data = s.recording_bytes("csv")
    pb = prepare_playback(data, "gustlab-recording.csv", None, s.hello().model)
    assert pb.data.rows == 58 and pb.data.run_index == 0  # 0.58 s at run.telemetry_hz = 100, fly schema
    assert pb.model.rotors == 4 and "current vehicle" in pb.airframe
    pb_parquet = prepare_playback(s.recording_bytes("parquet"), "gustlab-recording.parquet", None, s.hello().model)
    assert "from the file: thesis-quad" in pb_parquet.airframe


def s_msg(kind: str, **fields):
    from gustlab.server import protocol as P

    return P.CLIENT_ADAPTER.validate_python({"type": kind, **fields})


def _bad_files(table: pa.Table) -> list[tuple[str, bytes, dict, str, list[str]]]:
    """(case, body, query, field, words the message must contain)."""
    x = table.column("x_m").to_numpy().copy()
    x[5] = np.nan
    t = table.column("t_s").to_numpy().copy()
    t[10] = t[9]
    qw = table.column("qw").to_numpy() * 2.0
    as_text = table.set_column(table.column_names.index("y_m"), "y_m", pa.array(["high"] * table.num_rows))
    return [
        ("missing column", parquet_bytes(table.drop_columns(["qw"])), {}, "qw", ["missing column qw", "t_s, x_m"]),
        ("nan value", parquet_bytes(table.set_column(2, "x_m", pa.array(x))), {}, "x_m", ["nan", "sample 6", "finite"]),
        ("time goes back", csv_bytes(table.set_column(1, "t_s", pa.array(t))), {}, "t_s", ["sample 11", "increasing"]),
        ("not unit quaternion", parquet_bytes(table.set_column(table.column_names.index("qw"), "qw", pa.array(qw))),
         {}, "qw", ["norm", "unit quaternions"]),
        ("text column", csv_bytes(as_text), {}, "y_m", ["y_m", "numbers"]),
        ("not a table", b"\x89PNG\r\n\x1a\n\0\0\0binary", {}, "file", ["Parquet", "CSV"]),
        ("broken parquet", b"PAR1" + b"\0" * 64, {}, "file", ["Parquet"]),
        ("empty", b"", {}, "file", ["empty"]),
        ("unknown run", parquet_bytes(table), {"run_index": 7}, "run_index", ["run_index = 7", "allowed: 0"]),
        ("run not a number", parquet_bytes(table), {"run_index": "two"}, "run_index", ["integer"]),
    ]


def test_bad_replay_files_get_an_error_naming_the_column_and_the_session_stays(base, flight):
    cases = _bad_files(flight["table"])

    async def go():
        async with connect(ws_url(base)) as ws:
            hello = await next_of(ws, "hello")
            out = []
            for case, body, query, field, words in cases:
                out.append((case, await asyncio.to_thread(upload, base, hello["session"], body, "f.bin", **query),
                            field, words))
            await ws.send(json.dumps({"type": "ping", "id": 3}))
            pong = await next_of(ws, "pong")
            state = await next_of(ws, "state")
            return out, pong, state

    out, pong, state = asyncio.run(go())
    for case, (status, answer), field, words in out:
        assert status == 400, (case, answer)
        assert answer["type"] == "error" and answer["field"] == field, (case, answer)
        for w in words:
            assert w in answer["message"], (case, w, answer["message"])
    assert pong["id"] == 3 and state["replay"] is False and state["status"] == "ok"


def test_replay_upload_checks_origin_session_and_size(base, flight, monkeypatch):
    import gustlab.server.app as app_module

    async def go():
        async with connect(ws_url(base)) as ws:
            sid = (await next_of(ws, "hello"))["session"]
            body = flight["parquet"].read_bytes()
            evil = await asyncio.to_thread(post, f"{base}/replay/{sid}?name=t.parquet", body,
                                           {"Origin": "http://evil.example"})
            nobody = await asyncio.to_thread(post, f"{base}/replay/nosuchsession?name=t.parquet", body)
            monkeypatch.setattr(app_module, "MAX_REPLAY_BYTES", 1000)
            big = await asyncio.to_thread(post, f"{base}/replay/{sid}?name=t.parquet", body)
            return evil, nobody, big

    evil, nobody, big = asyncio.run(go())
    assert evil[0] == 403 and evil[1]["field"] == "origin"
    assert nobody[0] == 404 and nobody[1]["field"] == "session"
    assert big[0] == 413 and big[1]["field"] == "file" and "1000 bytes" in big[1]["message"]


def test_replay_commands_without_a_replay_are_errors(base):
    async def go():
        async with connect(ws_url(base)) as ws:
            await next_of(ws, "hello")
            await ws.send(json.dumps({"type": "replay", "action": "play"}))
            err = await next_of(ws, "error")
            await ws.send(json.dumps({"type": "replay_speed", "value": 100}))
            err2 = await next_of(ws, "error")
            return err, err2, await state_after(ws, 0.2)

    err, err2, s = asyncio.run(go())
    assert err["field"] == "replay" and "no replay is loaded" in err["message"]
    assert err2["field"] == "value"
    assert s["replay"] is False


def test_multi_run_fly_file_replays_the_chosen_run(base, tmp_path):
    path = fly_telemetry(tmp_path, "thesis-quad", 1.0, vehicles=3)
    table = pq.read_table(path)

    async def go():
        async with connect(ws_url(base)) as ws:
            sid = (await next_of(ws, "hello"))["session"]
            status, answer = await asyncio.to_thread(upload, base, sid, path.read_bytes(), "telemetry.parquet",
                                                     run_index=2)
            await next_of(ws, "replay_status")  # pushed by the upload
            await ws.send(json.dumps({"type": "replay", "action": "pause"}))
            await next_of(ws, "replay_status")
            await ws.send(json.dumps({"type": "replay_seek", "t_s": 0.5}))
            await next_of(ws, "replay_status")
            return status, answer, await next_of(ws, "state")

    status, answer, s = asyncio.run(go())
    assert status == 200 and answer["runs"] == [0, 1, 2] and answer["run_index"] == 2
    rows = table.filter(pa.compute.equal(table.column("run_index"), 2))
    r = row_at(rows, s["t_s"])
    assert s["replay"] and s["paused"] and s["t_s"] == pytest.approx(0.5)
    assert s["p_W"] == [r["x_m"], r["y_m"], r["z_m"]]


def test_the_sessions_own_recording_replays_its_samples(base):
    async def go():
        async with connect(ws_url(base)) as ws:
            await next_of(ws, "hello")
            await ws.send(json.dumps({"type": "replay_recording"}))
            nothing = await next_of(ws, "error")
            await ws.send(json.dumps({"type": "record", "action": "start"}))
            await state_after(ws, 0.6)
            await ws.send(json.dumps({"type": "replay_recording"}))  # stops the recording, then replays it
            rec = await next_of(ws, "recording")
            status = await next_of(ws, "replay_status")
            frames = [await next_of(ws, "state") for _ in range(15)]
            body = await asyncio.to_thread(download, base + rec["parquet_url"])
            return nothing, rec, status, frames, pq.read_table(io.BytesIO(body))

    nothing, rec, status, frames, recorded = asyncio.run(go())
    assert nothing["field"] == "replay_recording" and "nothing recorded" in nothing["message"]
    assert rec["active"] is False and status["rows"] == rec["rows"] == recorded.num_rows > 10
    assert status["source"] == "this session's recording" and status["model"]["rotors"] == 4
    for f in frames:
        assert f["replay"]
        r = row_at(recorded, f["t_s"])
        assert f["p_W"] == [r["x_m"], r["y_m"], r["z_m"]]
