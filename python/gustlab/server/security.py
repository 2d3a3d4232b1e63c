"""Who may talk to ``gustlab serve``: the Origin rule, the access token of a non-loopback bind,
and the headers that keep the page from running injected script or being framed.

- **Origin** (WebSocket and uploads): absent (not a browser) or ``http(s)://<host>:<port>`` with the
  server's port and a host among the loopback names and the bound addresses (for ``0.0.0.0`` /
  ``::`` every address of this machine's interfaces). A malformed Origin is refused, never an
  HTTP 500.
- **Token**: a server bound to anything but loopback requires ``?token=…`` (the URL printed at
  start) on the first request; the answer sets a same-site cookie, so the page's WebSocket,
  uploads and downloads carry it. Without it every request gets 403.
- **Headers** on every HTTP answer: a Content-Security-Policy allowing only the server's own
  scripts, styles and WebSocket, ``X-Frame-Options: DENY``, ``nosniff``, no referrer (the token
  stays out of other sites' logs).
"""

from __future__ import annotations

import hmac
import ipaddress
import secrets
from http.cookies import SimpleCookie
from urllib.parse import parse_qs, urlsplit

LOOPBACK_HOSTS = frozenset({"127.0.0.1", "localhost", "::1"})
TOKEN_COOKIE = "gustlab_token"
CONTENT_SECURITY_POLICY = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
                           "img-src 'self' data: blob:; connect-src 'self'; worker-src 'self' blob:; "
                           "object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'")
"""Inline styles are allowed because three.js / uPlot set element styles; script never inline."""
SECURITY_HEADERS = [
    (b"content-security-policy", CONTENT_SECURITY_POLICY.encode()),
    (b"x-frame-options", b"DENY"),
    (b"x-content-type-options", b"nosniff"),
    (b"referrer-policy", b"no-referrer"),
]


def is_loopback(host: str) -> bool:
    h = host.strip("[]")
    if h == "localhost":
        return True
    try:
        return ipaddress.ip_address(h).is_loopback
    except ValueError:
        return False


def bound_hosts(bind_host: str) -> frozenset[str]:
    """Host names a page of this server can have in its Origin: loopback, the bound address and,
    for a wildcard bind, every interface address of this machine."""
    hosts = set(LOOPBACK_HOSTS) | {bind_host.strip("[]")}
    if bind_host in ("0.0.0.0", "::", ""):
        import psutil

        for addrs in psutil.net_if_addrs().values():
            for a in addrs:
                if a.family.name in ("AF_INET", "AF_INET6"):
                    hosts.add(a.address.split("%")[0])  # drop an IPv6 zone index
    return frozenset(hosts)


def origin_allowed(origin: str | None, server_port: int | None, hosts: frozenset[str]) -> bool:
    if origin is None:
        return True  # not a browser (browsers always send Origin on WebSockets)
    try:
        parts = urlsplit(origin)
        port = parts.port  # ValueError for a port out of range or not a number
    except ValueError:
        return False
    if parts.scheme not in ("http", "https"):
        return False
    if port is None:
        port = 443 if parts.scheme == "https" else 80
    return port == server_port and (parts.hostname or "") in hosts


def new_token() -> str:
    return secrets.token_urlsafe(16)


def _request_token(scope) -> str | None:
    """The token of the query string, else of the cookie."""
    qs = parse_qs(scope.get("query_string", b"").decode("latin-1"))
    if qs.get("token"):
        return qs["token"][0]
    for name, value in scope.get("headers", []):
        if name == b"cookie":
            morsel = SimpleCookie(value.decode("latin-1")).get(TOKEN_COOKIE)
            if morsel is not None:
                return morsel.value
    return None


class Guard:
    """ASGI middleware: security headers on every HTTP answer and, when ``token`` is set, a 403 for
    any request without it (WebSockets are refused before the handshake)."""

    def __init__(self, app, token: str | None) -> None:
        self.app, self.token = app, token

    def _authorised(self, scope) -> bool:
        if self.token is None:
            return True
        got = _request_token(scope)
        return got is not None and hmac.compare_digest(got.encode(), self.token.encode())

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        if not self._authorised(scope):
            if scope["type"] == "websocket":
                await send({"type": "websocket.close", "code": 1008})
            else:
                await _forbidden(send)
            return
        set_cookie = self.token is not None and scope["type"] == "http"

        async def send_with_headers(message) -> None:
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", [])) + SECURITY_HEADERS
                if set_cookie:
                    headers.append((b"set-cookie", f"{TOKEN_COOKIE}={self.token}; Path=/; HttpOnly; "
                                    "SameSite=Strict".encode()))
                message = {**message, "headers": headers}
            await send(message)

        await self.app(scope, receive, send_with_headers)


async def _forbidden(send) -> None:
    body = (b'{"type":"error","field":"token","message":"this server needs its access token: open the URL '
            b'gustlab serve printed (it ends in ?token=...)"}')
    await send({"type": "http.response.start", "status": 403,
                "headers": [(b"content-type", b"application/json"), *SECURITY_HEADERS]})
    await send({"type": "http.response.body", "body": body})
