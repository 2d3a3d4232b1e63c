"""Replay uploads cannot exhaust the server's memory (issue 12, "Server" item 2): sizes are checked
from the Parquet metadata (or the CSV's line count) before anything is decoded, only the columns a
replay uses are read, and a replayed run's decoded size is capped. The server's RSS is sampled
while small files that decode to gigabytes are uploaded."""

from __future__ import annotations

import asyncio
import io
import threading
import time

import numpy as np
import psutil
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from websockets.asyncio.client import connect

from gustlab.server import replay
from server_util import post, running_server
from test_server import next_of, ws_url

RSS_CAP_BYTES = 200 * 2**20
"""Largest growth of the server's RSS while the files below are read (the 4.3 KB file of the issue
took it from 57 MB to 2.2 GB)."""


def parquet(table: pa.Table, **kw) -> bytes:
    buf = io.BytesIO()
    pq.write_table(table, buf, compression="zstd", **kw)
    return buf.getvalue()


def flight_columns(rows: int) -> dict[str, np.ndarray]:
    t = np.arange(rows) * 0.01
    z = np.zeros(rows)
    return {"t_s": t, "x_m": z, "y_m": z, "z_m": z, "qw": np.ones(rows), "qx": z, "qy": z, "qz": z}


def dictionary_bomb(rows: int = 2000) -> bytes:
    """A valid flight plus a dictionary-encoded column whose one 1 MiB string repeats in every row:
    a few kB on disk, rows MiB decoded."""
    cols = flight_columns(rows)
    junk = pa.DictionaryArray.from_arrays(pa.array(np.zeros(rows, dtype=np.int32)), pa.array(["x" * (1 << 20)]))
    return parquet(pa.table({**cols, "junk": junk}))


def string_in_a_used_column(rows: int = 2000) -> bytes:
    cols = flight_columns(rows)
    y = pa.DictionaryArray.from_arrays(pa.array(np.zeros(rows, dtype=np.int32)), pa.array(["y" * (1 << 20)]))
    return parquet(pa.table({**cols, "y_m": y}))


def too_many_rows() -> bytes:
    return parquet(pa.table(flight_columns(replay.MAX_FILE_ROWS + 1)), row_group_size=1 << 20)


def too_much_decoded() -> bytes:
    """Under the row limit, but 2 M samples × 32 used columns decode to 490 MiB."""
    rows = replay.MAX_FILE_ROWS
    cols = flight_columns(rows)
    z = cols["x_m"]
    extra = {f"rotor{k}_speed_rad_s": z for k in range(1, 13)} | {f"rotor{k}_thrust_n": z for k in range(1, 13)}
    return parquet(pa.table({**cols, **extra}), row_group_size=1 << 20)


def too_many_columns() -> bytes:
    cols = flight_columns(10)
    return parquet(pa.table({**cols, **{f"c{k}": cols["x_m"] for k in range(replay.MAX_FILE_COLUMNS + 1)}}))


def csv_of_many_lines() -> bytes:
    return b"t_s,x_m,y_m,z_m,qw,qx,qy,qz\n" + b"0\n" * (replay.MAX_FILE_ROWS + 10)


def csv_with_a_huge_field() -> bytes:
    return b"t_s,x_m,y_m,z_m,qw,qx,qy,qz,junk\n0,0,0,0,1,0,0,0," + b"x" * (48 << 20) + b"\n"


BOMBS = [
    # (case, body, HTTP status, field, a word of the message)
    ("dictionary-encoded 1 MiB string in an unused column", dictionary_bomb, 200, None, None),
    ("dictionary-encoded 1 MiB string in a used column", string_in_a_used_column, 400, "y_m", "numbers"),
    ("rows over the limit (from the metadata)", too_many_rows, 400, "file", "rows exceeds"),
    ("decoded size over the limit", too_much_decoded, 400, "file", "MiB"),
    ("columns over the limit", too_many_columns, 400, "file", "columns"),
    ("CSV lines over the limit", csv_of_many_lines, 400, "file", "rows exceeds"),
    ("CSV with a 48 MiB field", csv_with_a_huge_field, 400, "file", "CSV"),
]


class PeakRss:
    """The largest RSS of this process (the server runs in it) sampled every 10 ms."""

    def __init__(self) -> None:
        self.proc, self.peak, self.stop = psutil.Process(), 0, threading.Event()
        self.thread = threading.Thread(target=self._sample, daemon=True)

    def _sample(self) -> None:
        while not self.stop.is_set():
            self.peak = max(self.peak, self.proc.memory_info().rss)
            time.sleep(0.01)

    def __enter__(self) -> PeakRss:
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop.set()
        self.thread.join()


def test_decompression_bombs_are_refused_before_decoding_and_rss_stays_under_the_cap():
    bodies = [(case, make(), status, field, word) for case, make, status, field, word in BOMBS]
    with running_server() as base:
        async def go():
            async with connect(ws_url(base)) as ws:
                sid = (await next_of(ws, "hello"))["session"]
                out = []
                for _case, body, *_ in bodies:
                    out.append(await asyncio.to_thread(post, f"{base}/replay/{sid}?name=bomb", body))
                await ws.send('{"type": "ping", "id": 9}')
                return out, await next_of(ws, "pong")

        base_rss = psutil.Process().memory_info().rss
        with PeakRss() as rss:
            answers, pong = asyncio.run(go())
    growth = rss.peak - base_rss
    print(f"server RSS growth while reading {len(bodies)} bomb files: {growth / 2**20:.0f} MiB "
          f"(cap {RSS_CAP_BYTES / 2**20:.0f} MiB; sizes {[len(b) for _, b, *_ in bodies]} bytes)")
    for (case, _, status, field, word), (got, answer) in zip(bodies, answers):
        assert got == status, (case, answer)
        if field is not None:
            assert answer["field"] == field and word in answer["message"], (case, answer)
    assert answers[0][1]["rows"] == 2000 and answers[0][1]["active"]  # the bomb's unused column was never read
    assert pong["id"] == 9
    assert growth < RSS_CAP_BYTES


def test_the_decoded_size_of_a_replay_is_checked_before_its_columns_are_read(monkeypatch):
    monkeypatch.setattr(replay, "MAX_REPLAY_DECODED_BYTES", 1000)
    with pytest.raises(replay.ReplayFileError) as info:
        replay.parse_replay(parquet(pa.table(flight_columns(100))), "f.parquet")
    assert info.value.field == "file" and "100 samples × 8 columns" in str(info.value)
