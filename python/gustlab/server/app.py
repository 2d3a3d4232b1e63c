"""The ASGI app: the built web page as static files, one WebSocket (``/ws``) per session, the
recording downloads and the replay upload. The server only drives :class:`gustlab.Simulator` (see
session.py).

Safety (limits in :mod:`.limits`, access in :mod:`.security`): the WebSocket and uploads accept
only same-origin pages or clients that send no Origin (not a browser), and need the access token
when the server is bound beyond loopback. No client message ever ends its session: an oversized
or malformed one, too many a second, or one the engine rejects gets an Error. Engine calls that can
take long (Apply, reset, step, replaying a recording, reading a replay file) run in their own
threads with a time limit, so one session never stalls another's stream; a session whose engine
call overruns is told so (an overrunning Apply keeps the old vehicle; any other overrun closes that
session, as its vehicle is no longer in a known state).
"""

from __future__ import annotations

import asyncio
import json
import time
from collections.abc import MutableMapping
from pathlib import Path
from typing import Any

from pydantic import ValidationError
from starlette.applications import Starlette
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket

from ..config import Scenario
from ..errors import ConfigError, GustlabError
from . import protocol as P
from .engine_calls import EngineCalls, EngineTimeout
from .limits import DEFAULT_LIMITS, ServerLimits
from .playback import prepare_playback
from .replay import FORMATS, MAX_REPLAY_BYTES, ReplayFileError
from .security import Guard, bound_hosts, origin_allowed
from .session import STREAM_HZ, Session
from .settings import model_of

STATIC_DIR = Path(__file__).with_name("static")
MAX_MESSAGE_BYTES = DEFAULT_LIMITS.max_message_bytes
"""Largest accepted client message (bigger ones are answered with an Error), bytes."""
MAX_MESSAGES_PER_S = DEFAULT_LIMITS.messages_per_s
"""Sustained client message rate (token bucket of the same depth), 1/s."""
def is_heavy(msg: Any) -> bool:
    """Messages whose engine work runs off the event loop (rate ``heavy_per_s``): Apply, reset,
    step, replaying the recording."""
    if isinstance(msg, P.SimCommand):
        return msg.action in ("reset", "step")
    return isinstance(msg, (P.ApplySettings, P.ReplayRecording))


CONTROL = (P.SetSetpoint, P.SetGains, P.SetGain, P.SetModes, P.SetController)
"""Messages that rebuild the vehicle model on the loop (fast; rate ``control_per_s``)."""


def safe_text(s: str) -> str:
    """``s`` with lone surrogates escaped, so it can be sent as UTF-8 JSON."""
    return s.encode("utf-8", "backslashreplace").decode("utf-8")


def validation_error(err: ValidationError) -> P.Error:
    """The first problem of a pydantic error as {field, message}; the union tag is dropped."""
    e = err.errors()[0]
    loc = [safe_text(str(x)) for x in e["loc"]]
    if e["type"] in ("union_tag_invalid", "union_tag_not_found"):
        return P.Error(field="type", message=safe_text(e["msg"]))
    if loc and loc[0] in P.CLIENT_TAGS:
        loc = loc[1:]
    field = ".".join(loc) or "message"
    got = e.get("input")
    if isinstance(got, int) and not isinstance(got, bool) and abs(got) > 10**30:
        shown = f"an integer of {len(str(abs(got)))} digits"
    elif isinstance(got, (int, float, str, bool)) or got is None:
        shown = json.dumps(got)[:60]
    else:
        shown = type(got).__name__
    return P.Error(field=field, message=safe_text(f"{field} = {shown}: {e['msg']}"))


def http_error(field: str, message: str, status: int = 400) -> Response:
    """An HTTP answer carrying the same Error message the WebSocket sends."""
    return JSONResponse(P.Error(field=field, message=safe_text(message)).model_dump(), status_code=status)


def config_error(err: ConfigError) -> P.Error:
    return P.Error(field=err.field, message=safe_text(str(err)))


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


class RateLimits:
    """The three token buckets of one session and their Error replies (one a second at most)."""

    def __init__(self, limits: ServerLimits) -> None:
        self.all = TokenBucket(limits.messages_per_s, limits.messages_per_s)
        self.heavy = TokenBucket(limits.heavy_per_s, limits.heavy_per_s)
        self.control = TokenBucket(limits.control_per_s, limits.control_per_s)
        self.limits = limits
        self._last_error = 0.0

    def refusal(self, msg: Any | None) -> P.Error | None:
        """None if ``msg`` (None: not yet parsed) may be handled now, else the Error to send (or a
        silent drop, an Error with an empty message, within a second of the last one)."""
        lim = self.limits
        if msg is None:
            ok, what = self.all.take(), f"more than {lim.messages_per_s} messages/s"
        elif is_heavy(msg):
            ok, what = self.heavy.take(), f"more than {lim.heavy_per_s:g} apply/reset/step/replay_recording messages/s"
        elif isinstance(msg, CONTROL):
            ok, what = self.control.take(), (f"more than {lim.control_per_s:g} setpoint/gains/gain/modes/controller "
                                              "messages/s")
        else:
            return None
        if ok:
            return None
        now = time.monotonic()
        if now - self._last_error < 1.0:
            return P.Error(field="rate", message="")
        self._last_error = now
        return P.Error(field="rate", message=f"{what}; messages are being dropped")


def create_app(scenario: Scenario, *, persist_path: Path | None = None, host: str = "127.0.0.1",
               static_dir: Path = STATIC_DIR, token: str | None = None,
               limits: ServerLimits = DEFAULT_LIMITS, study: Any = None) -> Guard:
    """The app serving ``scenario`` (each session starts from it and the last Apply persists to
    ``persist_path`` as TOML). ``token``: required on every request when set (see security.py)."""
    sessions: dict[str, Session] = {}
    busy: set[str] = set()  # sessions whose engine call runs in a thread (their stream waits)
    reading: set[str] = set()  # sessions with a replay upload being read (one at a time)
    state: dict[str, Any] = {"scenario": scenario, "open": 0}
    hosts = bound_hosts(host)
    engine = EngineCalls(limits.engine_timeout_s, limits.max_stuck_calls)
    uploads = asyncio.Semaphore(limits.concurrent_uploads)

    async def ws_endpoint(ws: WebSocket) -> None:
        port = ws.scope.get("server", (None, None))[1]
        if not origin_allowed(ws.headers.get("origin"), port, hosts):
            await ws.close(code=1008)
            return
        await ws.accept()
        if state["open"] >= limits.max_sessions:
            await ws.send_text(P.Error(field="sessions", message=f"the server already has {state['open']} sessions, "
                                       f"its limit (max_sessions = {limits.max_sessions}); close another tab "
                                       "or try again later").model_dump_json())
            await ws.close(code=1013)
            return
        state["open"] += 1
        try:
            await run_session(ws)
        finally:
            state["open"] -= 1

    async def run_session(ws: WebSocket) -> None:
        try:
            session = await engine.run("new session", Session, state["scenario"], persist_path, study)
        except GustlabError as err:  # e.g. persisted settings the engine rejects
            await ws.send_text(P.Error(field="config", message=safe_text(str(err))).model_dump_json())
            await ws.close(code=1011)
            return
        sessions[session.id] = session
        sid = session.id
        lock = asyncio.Lock()

        async def send(msg: Any) -> None:
            async with lock:
                await ws.send_text(msg.model_dump_json())

        async def stream() -> None:
            period = 1.0 / STREAM_HZ
            next_t = time.perf_counter()
            while True:
                if sid not in busy:
                    await send(session.tick(time.perf_counter()))
                    for msg in session.take_outbox():
                        await send(msg)
                next_t += period
                delay = next_t - time.perf_counter()
                if delay < -0.25:  # far behind (stalled): skip ahead rather than burst
                    next_t = time.perf_counter()
                    delay = 0.0
                await asyncio.sleep(max(delay, 0.0))

        rates = RateLimits(limits)
        await send(session.hello())
        streamer = asyncio.create_task(stream())
        try:
            while True:
                frame = await ws.receive()
                if frame["type"] == "websocket.disconnect":
                    break
                replies, close = await answer(session, frame, rates)
                for reply in replies:
                    if not (isinstance(reply, P.Error) and reply.field == "rate" and not reply.message):
                        await send(reply)
                if any(isinstance(r, (P.Hello, P.ControlUpdate)) for r in replies):
                    state["scenario"] = session.sim.scenario  # a reload starts from the last Apply, gains and holds
                if close:
                    await ws.close(code=1011)
                    break
        except Exception as err:  # noqa: BLE001 — the peer went away mid-send (any transport's error)
            del err  # no traceback kept alive: it would hold this frame, and the session, in a cycle
        finally:
            streamer.cancel()
            try:
                await streamer
            except BaseException:  # noqa: BLE001 — cancelled, or ended by a send to a closed socket
                pass
            streamer = None  # type: ignore[assignment]
            sessions.pop(sid, None)
            busy.discard(sid)

    async def answer(session: Session, frame: MutableMapping[str, Any], rates: RateLimits) -> tuple[list[Any], bool]:
        """The replies to one frame, and whether the session must close."""
        text = frame.get("text")
        if text is None:
            return [P.Error(field="message", message="binary frames are not accepted; send JSON text")], False
        size = len(text.encode("utf-8", "surrogatepass"))
        if size > limits.max_message_bytes:
            return [P.Error(field="message", message=f"message of {size} bytes exceeds the limit of "
                            f"{limits.max_message_bytes} bytes")], False
        refused = rates.refusal(None)
        if refused is not None:
            return [refused], False
        msg = parse_message(text)
        if isinstance(msg, P.Error):
            return [msg], False
        refused = rates.refusal(msg)
        if refused is not None:
            return [refused], False
        if isinstance(msg, P.ApplySettings):  # built off the loop; the old vehicle flies until it is done
            try:
                sim = await engine.run("apply", Session.vehicle_for, session.sim.scenario, msg.settings)
            except ConfigError as err:
                return [config_error(err)], False
            except GustlabError as err:
                return [P.Error(field="apply", message=f"{err}; the vehicle is unchanged")], False
            replies = session.adopt(sim, persist=False)
            try:
                await engine.run("saving the settings", session.persist)  # a file write: off the loop
            except GustlabError:
                pass  # persistence is a convenience (Session.persist)
            return replies, False
        if is_heavy(msg):
            busy.add(session.id)
            try:
                return await engine.run(msg.type, handle_message, session, msg), False
            except EngineTimeout as err:
                return [P.Error(field=msg.type, message=f"{err}; this session is closed (reload the page)")], True
            except GustlabError as err:  # EngineBusy
                return [P.Error(field=msg.type, message=str(err))], False
            finally:
                busy.discard(session.id)
        return handle_message(session, msg), False

    async def recording(request) -> Response:
        sid, fmt = request.path_params["sid"], request.path_params["fmt"]
        session = sessions.get(sid)
        if session is None or fmt not in ("csv", "parquet"):
            return JSONResponse({"error": "no such session or format (csv, parquet)"}, status_code=404)
        try:
            body = await engine.run("recording download", session.recording_bytes, fmt)
        except GustlabError as err:
            return http_error("recording", str(err), 503)
        media = "text/csv" if fmt == "csv" else "application/vnd.apache.parquet"
        return Response(body, media_type=media,
                        headers={"Content-Disposition": f'attachment; filename="gustlab-recording.{fmt}"'})

    async def replay_upload(request) -> Response:
        """Body = the file's bytes; query: name (the file name, shown in the page), run_index (optional)."""
        port = request.scope.get("server", (None, None))[1]
        if not origin_allowed(request.headers.get("origin"), port, hosts):
            return http_error("origin", "cross-origin uploads are not accepted", 403)
        session = sessions.get(request.path_params["sid"])
        if session is None:
            return http_error("session", "no such session (reload the page)", 404)
        name = safe_text(request.query_params.get("name", "upload")[:200])
        run_raw = request.query_params.get("run_index")
        run_index = None
        if run_raw not in (None, ""):
            if not (run_raw.isascii() and run_raw.isdigit() and len(run_raw) <= 18):
                return http_error("run_index", f"run_index = {run_raw[:40]!r}: allowed an integer ≥ 0")
            run_index = int(run_raw)
        declared = request.headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > MAX_REPLAY_BYTES:
            return http_error("file", f"{name}: {declared} bytes exceeds the limit of {MAX_REPLAY_BYTES} bytes", 413)
        if session.id in reading or session.id in busy:
            return http_error("file", "a replay file is already being read for this session; wait for it", 429)
        reading.add(session.id)
        try:
            async with uploads:
                return await read_and_start(request, session, name, run_index)
        finally:
            reading.discard(session.id)

    async def read_and_start(request, session: Session, name: str, run_index: int | None) -> Response:
        body = bytearray()
        async for chunk in request.stream():
            if len(body) + len(chunk) > MAX_REPLAY_BYTES:
                return http_error("file", f"{name}: more than {MAX_REPLAY_BYTES} bytes; allowed up to that size", 413)
            body += chunk
        try:
            playback = await engine.run("replay file", prepare_playback, body, name, run_index,
                                        model_of(session.sim))
        except ReplayFileError as err:
            return http_error(err.field, str(err))
        except GustlabError as err:  # the engine overran or is busy
            return http_error("file", f"{name}: {err}", 503)
        except Exception as err:  # noqa: BLE001 — a file no reader anticipated must not end the session
            return http_error("file", f"{name}: could not be read ({type(err).__name__}: {str(err)[:200]}); "
                         f"allowed: {FORMATS}")
        finally:
            del body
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
    app.state.engine = engine
    guarded = Guard(app, token)
    guarded.state = app.state  # type: ignore[attr-defined]
    return guarded


def parse_message(text: str) -> Any:
    """A validated client message, or the Error naming what is wrong with it."""
    try:
        data = json.loads(text)
    except (ValueError, RecursionError) as err:  # ValueError: bad JSON, an integer over 4,300 digits
        return P.Error(field="message", message=safe_text(f"not valid JSON: {err}"))
    if not isinstance(data, dict):
        return P.Error(field="message", message="a message is a JSON object with a \"type\"")
    try:
        return P.CLIENT_ADAPTER.validate_python(data)
    except ValidationError as err:
        return validation_error(err)
    except RecursionError:
        return P.Error(field="message", message="nested too deeply")


def handle_message(session: Session, msg: Any) -> list[Any]:
    """Apply one validated client message; every failure becomes an Error reply."""
    try:
        return session.handle(msg)
    except ConfigError as err:
        return [config_error(err)]
    except GustlabError as err:
        return [P.Error(field=getattr(msg, "type", "message"), message=safe_text(str(err)))]


def handle_text(session: Session, text: str) -> list[Any]:
    """Parse, validate and apply one client message; every failure becomes an Error reply."""
    msg = parse_message(text)
    return [msg] if isinstance(msg, P.Error) else handle_message(session, msg)
