"""A real uvicorn serving the gustlab app on 127.0.0.1 (a free port), in a background thread."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import uvicorn

from gustlab.config import load_preset
from gustlab.server.app import create_app


@contextmanager
def running_server(persist_path: Path | None = None, preset: str = "thesis-quad", port: int = 0,
                   **app_options) -> Iterator[str]:
    """Yield ``http://127.0.0.1:<port>`` while a uvicorn serves the app (``port`` 0: a free one;
    ``app_options`` go to ``create_app``: token, limits, host, study)."""
    with serving(create_app(load_preset(preset), persist_path=persist_path, **app_options),
                 app_options.get("limits"), port) as url:
        yield url


@contextmanager
def serving(app, limits=None, port: int = 0) -> Iterator[str]:
    """Yield ``http://127.0.0.1:<port>`` while a uvicorn serves ``app`` in a background thread."""
    from gustlab.server.limits import DEFAULT_LIMITS

    config = uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning", ws="websockets-sansio",
                            ws_max_size=(limits or DEFAULT_LIMITS).max_frame_bytes, lifespan="off")
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 10
    while not server.started:
        if time.monotonic() > deadline or not thread.is_alive():
            raise RuntimeError("uvicorn did not start")
        time.sleep(0.02)
    port = server.servers[0].sockets[0].getsockname()[1]
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        server.should_exit = True
        thread.join(timeout=10)


def fly_telemetry(out_dir: Path, preset: str = "thesis-hexa", seconds: float = 3.0, vehicles: int = 1) -> Path:
    """A short ``gustlab fly --out`` flight (in-process CLI); returns its telemetry.parquet."""
    from gustlab.cli import main

    argv = ["fly", "--preset", preset, "--seconds", str(seconds), "--seed", "1", "--out", str(out_dir),
            "--vehicles", str(vehicles), "--csv", "--threads", "1"]
    assert main(argv) == 0
    return out_dir / "telemetry.parquet"


def post(url: str, body: bytes, headers: dict[str, str] | None = None) -> tuple[int, dict]:
    """POST ``body``; (HTTP status, JSON answer) also for error statuses."""
    import json
    import urllib.error
    import urllib.request

    req = urllib.request.Request(url, data=body, method="POST",
                                 headers={"Content-Type": "application/octet-stream", **(headers or {})})
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as err:
        return err.code, json.loads(err.read())
