"""The web server's guards, as one ASGI middleware in front of the app: which Host names are
answered, the token needed off loopback, how large a request body may be, and the headers
every response carries.

A browser is the threat model on loopback: a page of another site, in the same browser as the
instructor, may send requests to the server (a form or fetch to its address, or a DNS name it
rebinds to it). The Origin check of the routes (`same_origin`) refuses those that say where
they come from; the Host check here refuses the rebound names. Off loopback anyone on the
network may connect, so every request must also carry the server's token: in the address it
printed (`?token=`; the page is then redirected to `/` with the token in an HttpOnly,
SameSite=Strict cookie), or as `Authorization: Bearer TOKEN`."""

from __future__ import annotations

import secrets
from collections.abc import Collection
from typing import Any
from urllib.parse import parse_qs, urlsplit

from starlette.datastructures import Headers
from starlette.requests import cookie_parser
from starlette.responses import JSONResponse, RedirectResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from teachable.web.hosts import normal_host
from teachable.web.protocol import encode

BODY_LIMIT = 64 * 1024  # bytes of a request body; more is refused (413)
PAGE_POLICY = (
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'"
)

# the headers of every response (the page's CSP on all: an API answer opened as a page in a
# browser runs nothing either)
SECURITY_HEADERS = (
    ("content-security-policy", PAGE_POLICY),
    ("x-content-type-options", "nosniff"),
    ("x-frame-options", "DENY"),
    ("referrer-policy", "no-referrer"),
    ("cache-control", "no-cache"),
)


def host_name(host_header: str) -> str:
    """The name in a Host header, without the port: "[::1]:8000" -> "::1"."""
    if host_header.startswith("["):
        return host_header[1:].partition("]")[0]
    return host_header.rpartition(":")[0] if host_header.count(":") == 1 else host_header


def same_origin(headers: Headers) -> bool:
    """Whether a browser request comes from this server's own page (non-browser clients
    send no Origin and are let through: they could send any header anyway)."""
    origin = headers.get("origin")
    if origin is None:
        return True
    return urlsplit(origin).netloc.lower() == headers.get("host", "").lower()


class SafeJSONResponse(JSONResponse):
    """JSON that can always be sent: a lone surrogate goes out as a JSON escape and NaN as
    null (`protocol.encode`), where Starlette's JSONResponse would fail with a 500."""

    def render(self, content: Any) -> bytes:
        return encode(content).encode("utf-8")


class Refused(Exception):
    """A request the guard answers itself, with an HTTP status and a JSON error."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


class Guard:
    """ASGI middleware: refuse unknown Host names (when given a list), requests without the
    token (when given one), and request bodies over `body_limit` bytes or, for JSON, not in
    UTF-8; and give every response the headers that keep a page from running anything but its
    own scripts, or being framed."""

    def __init__(
        self,
        app: ASGIApp,
        allowed_hosts: Collection[str] | None,
        token: str | None = None,
        body_limit: int = BODY_LIMIT,
    ) -> None:
        self.app = app
        self.allowed = None if allowed_hosts is None else {normal_host(h) for h in allowed_hosts}
        self.token = token
        self.body_limit = body_limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        send = _with_headers(send)
        headers = Headers(scope=scope)
        try:
            self._check_host(headers)
            by_address = self._check_token(scope, headers)
            if (
                by_address
                and scope["type"] == "http"
                and scope["path"] == "/"
                and scope["method"] == "GET"
            ):
                return await self._keep_token(scope, receive, send)
            if scope["type"] == "http":
                receive = await self._read_body(scope, receive)
        except Refused as refusal:
            return await _refuse(scope, receive, send, refusal)
        await self.app(scope, receive, send)

    def _check_host(self, headers: Headers) -> None:
        host = normal_host(host_name(headers.get("host", "")))
        if self.allowed is not None and host not in self.allowed:
            raise Refused(400, f"unknown host '{host}'")

    def _check_token(self, scope: Scope, headers: Headers) -> bool:
        """Refuse a request without the token; whether it came in the address (?token=)."""
        if self.token is None:
            return False
        query = parse_qs(scope.get("query_string", b"").decode("latin-1")).get("token", [])
        scheme, _, bearer = headers.get("authorization", "").partition(" ")
        cookie = cookie_parser(headers.get("cookie", "")).get(self._cookie(scope))
        given = [*query, bearer if scheme.lower() == "bearer" else None, cookie]
        if any(t is not None and _same(t, self.token) for t in given):
            return any(_same(t, self.token) for t in query)
        wrong = " The token given is not this server's." if any(given) else ""
        raise Refused(
            403,
            "This server is open beyond its machine, so every request needs its token: open "
            f"the address it printed at start, which ends in ?token=...{wrong}",
        )

    async def _keep_token(self, scope: Scope, receive: Receive, send: Send) -> None:
        """The page's address with the token: keep the token in a cookie for this server
        and go to the page without it, so that it is not left in the address bar."""
        assert self.token is not None
        response = RedirectResponse("/", status_code=303)
        response.set_cookie(
            self._cookie(scope), self.token, httponly=True, samesite="strict", path="/"
        )
        await response(scope, receive, send)

    @staticmethod
    def _cookie(scope: Scope) -> str:
        """The token's cookie, one for each port (cookies do not tell ports apart)."""
        server = scope.get("server") or ("", None)
        return f"teachable-token-{server[1] or 0}"

    async def _read_body(self, scope: Scope, receive: Receive) -> Receive:
        """Read the whole body, up to the limit (by its Content-Length, then as it comes),
        and hand it to the app in one message."""
        headers = Headers(scope=scope)
        length = headers.get("content-length", "0")
        if not length.isdigit():
            raise Refused(400, f"Content-Length '{length[:40]}' is not a number of bytes.")
        if int(length) > self.body_limit:
            raise Refused(413, self._too_large(int(length)))
        chunks: list[bytes] = []
        size = 0
        while True:
            message = await receive()
            if message["type"] != "http.request":  # the client went away
                return _replay([message], receive)
            chunks.append(message.get("body", b""))
            size += len(chunks[-1])
            if size > self.body_limit:
                raise Refused(413, self._too_large(size, more=True))
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        if headers.get("content-type", "").startswith("application/json"):
            try:
                body.decode("utf-8")
            except UnicodeDecodeError as e:
                raise Refused(
                    400,
                    f"The body is not UTF-8: byte {e.start + 1} is 0x{body[e.start]:02x}. "
                    "Send JSON in UTF-8.",
                ) from None
        return _replay([{"type": "http.request", "body": body, "more_body": False}], receive)

    def _too_large(self, size: int, more: bool = False) -> str:
        at_least = "more than " if more else ""
        return (
            f"The body is too large ({at_least}{size:,} bytes); "
            f"the limit is {self.body_limit:,} bytes."
        )


def _replay(messages: list[Message], receive: Receive) -> Receive:
    """A receive that gives these messages first, then the client's."""
    pending = list(messages)

    async def replay() -> Message:
        return pending.pop(0) if pending else await receive()

    return replay


def _same(given: str, token: str) -> bool:
    return secrets.compare_digest(given.encode(), token.encode())


async def _refuse(scope: Scope, receive: Receive, send: Send, refusal: Refused) -> None:
    """Answer with the JSON error; a websocket handshake too, where the server can (else it
    is closed with code 1008, which a browser sees as a refused connection)."""
    if scope["type"] == "websocket" and "websocket.http.response" not in scope.get(
        "extensions", {}
    ):
        return await send({"type": "websocket.close", "code": 1008})
    response = SafeJSONResponse({"error": refusal.message}, status_code=refusal.status)
    await response(scope, receive, send)


def _with_headers(send: Send) -> Send:
    """`send`, giving every response (and a refused websocket handshake) SECURITY_HEADERS,
    in place of any the app set."""
    ours = [(name.encode(), value.encode()) for name, value in SECURITY_HEADERS]
    names = {name for name, _ in ours}

    async def send_with_headers(message: Message) -> None:
        if message["type"] in ("http.response.start", "websocket.http.response.start"):
            headers = [(k, v) for k, v in message.get("headers", []) if k.lower() not in names]
            message = {**message, "headers": headers + ours}
        await send(message)

    return send_with_headers
