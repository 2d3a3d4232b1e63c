"""The ASGI app: the built web page as static files, one WebSocket (``/ws``) per session, the
recording downloads and the replay upload. The server only drives :class:`gustlab.Simulator` (see
session.py).

Safety: the WebSocket accepts only same-origin pages (``http://127.0.0.1:<port>``,
``http://localhost:<port>`` or the bound host) or clients that send no Origin (not a browser);
a text frame above :data:`MAX_MESSAGE_BYTES` or more than :data:`MAX_MESSAGES_PER_S` messages a
second gets an Error, and no bad message ever ends the session. A replay upload (``POST /replay/<session>``)
passes the same Origin check, is cut off above :data:`~.replay.MAX_REPLAY_BYTES` and answers every
bad file with an Error naming the column.
"""

from __future__ import annotations

import asyncio
import json
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from pydantic import ValidationError
from starlette.applications import Starlette
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket, WebSocketDisconnect

from ..config import Scenario
from ..errors import ConfigError, GustlabError
from . import protocol as P
from .playback import prepare_playback
from .replay import FORMATS, MAX_REPLAY_BYTES, ReplayFileError
from .session import STREAM_HZ, Session
from .settings import model_of

STATIC_DIR = Path(__file__).with_name("static")
MAX_MESSAGE_BYTES = 64 * 1024
"""Largest accepted client message (bigger ones are answered with an Error), bytes."""
MAX_MESSAGES_PER_S = 200
"""Sustained client message rate (token bucket of the same depth), 1/s."""
LOCAL_HOSTS = ("127.0.0.1", "localhost", "[::1]")


def validation_error(err: ValidationError) -> P.Error:
    """The first problem of a pydantic error as {field, message}; the union tag is dropped."""
    e = err.errors()[0]
    loc = [str(x) for x in e["loc"]]
    if e["type"] in ("union_tag_invalid", "union_tag_not_found"):
        return P.Error(field="type", message=e["msg"])
    if loc and loc[0] in P.CLIENT_TAGS:
        loc = loc[1:]
    field = ".".join(loc) or "message"
    got = e.get("input")
    shown = json.dumps(got)[:60] if isinstance(got, (int, float, str, bool)) or got is None else type(got).__name__
    return P.Error(field=field, message=f"{field} = {shown}: {e['msg']}")


def http_error(field: str, message: str, status: int = 400) -> Response:
    """An HTTP answer carrying the same Error message the WebSocket sends."""
    return JSONResponse(P.Error(field=field, message=message).model_dump(), status_code=status)


def config_error(err: ConfigError) -> P.Error:
    return P.Error(field=err.field, message=str(err))


class TokenBucket:
    def __init__(self, rate: float, depth: float) -> None:
        self.rate, self.depth, self.tokens, self.t = rate, depth, depth, time.monotonic()

    def take(self) -> bool:
        t = time.monotonic()
        self.tokens = min(self.depth, self.tokens + (t - self.t) * self.rate)
        self.t = t
        if self.tokens >= 1.0:
            self.tokens -= 1.0
            return True
        return False


def origin_allowed(origin: str | None, server_port: int | None, bind_host: str) -> bool:
    if origin is None:
        return True  # not a browser (browsers always send Origin on WebSockets)
    parts = urlsplit(origin)
    if parts.scheme not in ("http", "https") or parts.port != server_port:
        return False
    host = parts.hostname or ""
    allowed = {h.strip("[]") for h in LOCAL_HOSTS} | {bind_host}
    return host in allowed


def create_app(scenario: Scenario, *, persist_path: Path | None = None, host: str = "127.0.0.1",
               static_dir: Path = STATIC_DIR, study: Any = None) -> Starlette:
    """The app serving ``scenario`` (each session starts from it and the last Apply persists to
    ``persist_path`` as TOML)."""
    sessions: dict[str, Session] = {}
    reading: set[str] = set()  # sessions with a replay upload being read (one at a time)
    state = {"scenario": scenario}

    async def ws_endpoint(ws: WebSocket) -> None:
        port = ws.scope.get("server", (None, None))[1]
        if not origin_allowed(ws.headers.get("origin"), port, host):
            await ws.close(code=1008)
            return
        await ws.accept()
        try:
            session = Session(state["scenario"], persist_path, study)
        except GustlabError as err:  # e.g. persisted settings the engine rejects
            await ws.send_text(P.Error(field="config", message=str(err)).model_dump_json())
            await ws.close(code=1011)
            return
        sessions[session.id] = session
        lock = asyncio.Lock()

        async def send(msg: Any) -> None:
            async with lock:
                await ws.send_text(msg.model_dump_json())

        async def stream() -> None:
            period = 1.0 / STREAM_HZ
            next_t = time.perf_counter()
            while True:
                await send(session.tick(time.perf_counter()))
                for msg in session.take_outbox():
                    await send(msg)
                next_t += period
                delay = next_t - time.perf_counter()
                if delay < -0.25:  # far behind (stalled): skip ahead rather than burst
                    next_t = time.perf_counter()
                    delay = 0.0
                await asyncio.sleep(max(delay, 0.0))

        bucket = TokenBucket(MAX_MESSAGES_PER_S, MAX_MESSAGES_PER_S)
        last_rate_error = 0.0
        await send(session.hello())
        streamer = asyncio.create_task(stream())
        try:
            while True:
                frame = await ws.receive()
                if frame["type"] == "websocket.disconnect":
                    break
                text = frame.get("text")
                if text is None:
                    await send(P.Error(field="message", message="binary frames are not accepted; send JSON text"))
                    continue
                if len(text.encode("utf-8", "surrogatepass")) > MAX_MESSAGE_BYTES:
                    await send(P.Error(field="message", message=f"message of {len(text)} characters exceeds "
                                       f"the limit of {MAX_MESSAGE_BYTES} bytes"))
                    continue
                if not bucket.take():
                    now = time.monotonic()
                    if now - last_rate_error > 1.0:
                        last_rate_error = now
                        await send(P.Error(field="rate", message=f"more than {MAX_MESSAGES_PER_S} messages/s; "
                                           "messages are being dropped"))
                    continue
                replies = handle_text(session, text)
                for reply in replies:
                    await send(reply)
                if any(isinstance(r, (P.Hello, P.ControlUpdate)) for r in replies):
                    state["scenario"] = session.sim.scenario  # a reload starts from the last Apply, gains and holds
        except WebSocketDisconnect:
            pass
        finally:
            streamer.cancel()
            try:
                await streamer
            except (asyncio.CancelledError, Exception):
                pass
            sessions.pop(session.id, None)

    async def recording(request) -> Response:
        sid, fmt = request.path_params["sid"], request.path_params["fmt"]
        session = sessions.get(sid)
        if session is None or fmt not in ("csv", "parquet"):
            return JSONResponse({"error": "no such session or format (csv, parquet)"}, status_code=404)
        body = await asyncio.to_thread(session.recording_bytes, fmt)
        media = "text/csv" if fmt == "csv" else "application/vnd.apache.parquet"
        return Response(body, media_type=media,
                        headers={"Content-Disposition": f'attachment; filename="gustlab-recording.{fmt}"'})

    async def replay_upload(request) -> Response:
        """Body = the file's bytes; query: name (the file name, shown in the page), run_index (optional)."""
        port = request.scope.get("server", (None, None))[1]
        if not origin_allowed(request.headers.get("origin"), port, host):
            return http_error("origin", "cross-origin uploads are not accepted", 403)
        session = sessions.get(request.path_params["sid"])
        if session is None:
            return http_error("session", "no such session (reload the page)", 404)
        name = request.query_params.get("name", "upload")[:200]
        run_raw = request.query_params.get("run_index")
        run_index = None
        if run_raw not in (None, ""):
            try:
                run_index = int(run_raw)
            except ValueError:
                return http_error("run_index", f"run_index = {run_raw[:40]!r}: allowed an integer ≥ 0")
        declared = request.headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > MAX_REPLAY_BYTES:
            return http_error("file", f"{name}: {declared} bytes exceeds the limit of {MAX_REPLAY_BYTES} bytes", 413)
        if session.id in reading:
            return http_error("file", "a replay file is already being read for this session; wait for it", 429)
        reading.add(session.id)
        try:
            return await read_and_start(request, session, name, run_index)
        finally:
            reading.discard(session.id)

    async def read_and_start(request, session: Session, name: str, run_index: int | None) -> Response:
        chunks, size = [], 0
        async for chunk in request.stream():
            size += len(chunk)
            if size > MAX_REPLAY_BYTES:
                return http_error("file", f"{name}: more than {MAX_REPLAY_BYTES} bytes; allowed up to that size", 413)
            chunks.append(chunk)
        try:
            playback = await asyncio.to_thread(prepare_playback, b"".join(chunks), name, run_index,
                                               model_of(session.sim))
        except ReplayFileError as err:
            return http_error(err.field, str(err))
        except Exception as err:  # noqa: BLE001 — a file no reader anticipated must not end the session
            return http_error("file", f"{name}: could not be read ({type(err).__name__}: {str(err)[:200]}); "
                         f"allowed: {FORMATS}")
        if sessions.get(session.id) is not session:
            return http_error("session", "the session ended during the upload", 404)
        status = session.start_replay(playback)
        session.outbox.append(status)  # the page's WebSocket hears of it too
        return JSONResponse(status.model_dump())

    async def missing_bundle(request) -> Response:
        return HTMLResponse("<h1>gustlab</h1><p>The web bundle is not built (cd web && npm ci && npm run build).</p>",
                            status_code=503)

    routes = [WebSocketRoute("/ws", ws_endpoint), Route("/recording/{sid}.{fmt}", recording),
              Route("/replay/{sid}", replay_upload, methods=["POST"])]
    if (static_dir / "index.html").exists():
        routes.append(Mount("/", StaticFiles(directory=static_dir, html=True)))
    else:
        routes.append(Route("/", missing_bundle))
    app = Starlette(routes=routes)
    app.state.sessions = sessions
    return app


def handle_text(session: Session, text: str) -> list[Any]:
    """Parse, validate and apply one client message; every failure becomes an Error reply."""
    try:
        data = json.loads(text)
    except (json.JSONDecodeError, RecursionError) as err:
        return [P.Error(field="message", message=f"not valid JSON: {err}")]
    if not isinstance(data, dict):
        return [P.Error(field="message", message="a message is a JSON object with a \"type\"")]
    try:
        msg = P.CLIENT_ADAPTER.validate_python(data)
    except ValidationError as err:
        return [validation_error(err)]
    try:
        return session.handle(msg)
    except ConfigError as err:
        return [config_error(err)]
    except GustlabError as err:
        return [P.Error(field=getattr(msg, "type", "message"), message=str(err))]
