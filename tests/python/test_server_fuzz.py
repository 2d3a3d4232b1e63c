"""WebSocket message fuzz against a live server (issue 12, "Done when"): hypothesis sends batches of
arbitrary JSON, messages of every client type with arbitrary fields, and hostile text. Every batch
must leave the session open (a ping is answered), every State streamed must hold only finite
numbers, and another session's stream must stay at 60 Hz throughout. Bounded: 40 batches of at
most 12 messages, paced under the rate limits, about 20 s."""

from __future__ import annotations

import asyncio
import json
import math
import time

from hypothesis import given, settings
from hypothesis import strategies as st
from websockets.asyncio.client import connect

from gustlab.server import protocol as P
from test_server import SETTINGS, next_of, ws_url
from test_server_hardening import StreamWatch, start_cli_server

NUMBERS = st.one_of(st.integers(-(10**6), 10**6), st.floats(allow_nan=True, allow_infinity=True),
                    st.sampled_from([10**300, -(2**64), 1e308, -1e308, 5e-324, 0]))
TEXT = st.one_of(st.text(max_size=20), st.sampled_from(["\ud800", "\udfff", "<script>", "x" * 70_000, ""]))
SCALARS = st.one_of(st.none(), st.booleans(), NUMBERS, TEXT)
JSON = st.recursive(SCALARS, lambda kids: st.one_of(st.lists(kids, max_size=4),
                                                    st.dictionaries(TEXT, kids, max_size=4)), max_leaves=12)
FIELDS = ["position_m", "yaw_deg", "thrust", "roll", "pitch", "yaw_rate", "seq", "keep_attitude", "keep_altitude",
          "keep_position", "controller", "loop", "kp", "ki", "kd", "action", "value", "settings", "t_s", "id"]
SETTING_VALUES = {"rotors": st.integers(-3, 20), "tilt_deg": NUMBERS, "arm_length_m": st.floats(-1.0, 1e6),
                  "center_mass_kg": NUMBERS, "arm_mass_kg": NUMBERS, "payload_kg": NUMBERS,
                  "fidelity": st.sampled_from(["physical", "thesis", "magic"]), "wind": st.just([])}
"""Apply settings near the valid ones (arm lengths up to 1e6 m: the engine's own hang on 1e308 is
pinned by test_server_hardening)."""


@st.composite
def typed_message(draw) -> dict:
    msg = {"type": draw(st.sampled_from(sorted(P.CLIENT_TAGS)))}
    for f in draw(st.lists(st.sampled_from(FIELDS), max_size=4, unique=True)):
        msg[f] = draw(JSON)
    if msg["type"] == "apply" and draw(st.booleans()):
        keys = draw(st.lists(st.sampled_from(sorted(SETTING_VALUES)), max_size=3, unique=True))
        msg["settings"] = {**SETTINGS, **{k: draw(SETTING_VALUES[k]) for k in keys}}
    return msg


def as_text(value) -> str:
    return json.dumps(value, allow_nan=True)  # NaN / Infinity tokens too: Python's json reads them


MESSAGE_TEXT = st.one_of(JSON.map(as_text), typed_message().map(as_text),
                         st.sampled_from(["", "{", "[" * 10_000, '{"type": "ping", "id": 1' + "0" * 5000 + "}"]))


def finite_numbers(value) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(finite_numbers(v) for v in value)
    return value is not None


STATE_NUMBERS = ["t_s", "p_W", "v_W", "q_WB_wxyz", "w_B", "rotor_speed_rad_s", "rotor_thrust_n", "wind_v_W",
                 "delta_att_rad_s", "delta_alt_m", "delta_pos_m", "time_scale"]


def test_fuzzed_messages_never_end_the_session_nor_stall_another(tmp_path):
    stats = {"batches": 0, "messages": 0, "errors": 0, "states": 0}
    # The server runs in its own process (`gustlab serve`): hypothesis generating messages here
    # must not compete with it for this process's GIL.
    proc, url = start_cli_server(tmp_path)
    try:
        fuzz(url.rstrip("/"), stats)
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        proc.stdout.close()
        proc.stderr.close()


def fuzz(base: str, stats: dict) -> None:
    with StreamWatch(base) as watch:
        time.sleep(1.5)
        t0 = time.monotonic()
        before = watch.rate_hz(t0 - 1.2, t0)

        @settings(max_examples=40, database=None)
        @given(batch=st.lists(MESSAGE_TEXT, min_size=1, max_size=12))
        def one_batch(batch: list[str]) -> None:
            async def go():
                async with connect(ws_url(base), max_size=None) as ws:
                    await next_of(ws, "hello")
                    for text in batch:
                        await ws.send(text)
                        await asyncio.sleep(0.02)  # ≈ 50 messages/s: under the rate limits
                    await ws.send(json.dumps({"type": "ping", "id": 77}))
                    seen = []
                    while (msg := json.loads(await asyncio.wait_for(ws.recv(), 15.0)))["type"] != "pong":
                        seen.append(msg)
                    return seen

            seen = asyncio.run(go())
            states = [m for m in seen if m["type"] == "state"]
            bad = [(k, s[k]) for s in states for k in STATE_NUMBERS if not finite_numbers(s[k])]
            assert not bad, bad
            stats["batches"] += 1
            stats["messages"] += len(batch)
            stats["errors"] += sum(m["type"] == "error" for m in seen)
            stats["states"] += len(states)

        one_batch()
        t1 = time.monotonic()
        rate, gap = watch.rate_hz(t0, t1), watch.longest_gap_s(t0, t1)
    print(f"fuzz: {stats} in {t1 - t0:.1f} s; other session {before:.1f} Hz before, {rate:.1f} Hz during, "
          f"longest gap {gap * 1000:.0f} ms")
    assert stats["batches"] == 40 and stats["errors"] > 0
    assert rate > 0.85 * before and rate > 45.0 and gap < 0.5
