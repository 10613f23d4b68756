"""The web server: the page, the JSON API and the websocket, for one agent.

It listens on 127.0.0.1 unless told otherwise, and it guards a local server the way a browser
needs: a page on another site may not drive the robot (the Origin of a websocket or a POST must
be this server), a DNS-rebound name is refused (only this server's own Host names are served),
and every response carries a Content-Security-Policy that allows no inline script and nothing
from the network. Off loopback every request also needs the token printed at start
(`hosts`, `guard`). Request bodies, websocket frames and each page's queue are bounded."""

from __future__ import annotations

import asyncio
import logging
import socket
import sys
from collections.abc import Collection, Sequence
from contextlib import suppress
from pathlib import Path
from typing import Any

import uvicorn
from fastapi import FastAPI, HTTPException, Request, WebSocket
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles
from starlette.exceptions import HTTPException as StarletteHTTPException

from teachable import __version__
from teachable.agent import Agent
from teachable.web import views
from teachable.web.guard import (
    BODY_LIMIT,
    SECURITY_HEADERS,
    Guard,
    SafeJSONResponse,
    same_origin,
)
from teachable.web.hosts import Protection, is_wildcard, protection
from teachable.web.protocol import BadFrame, encode, error, read_frame
from teachable.web.schema import (
    ErrorOut,
    EventOut,
    StateView,
    TaskDetails,
    TaskSummary,
    TellIn,
    TellOut,
    unencodable,
)
from teachable.web.session import QUEUE_LIMIT, Page, Session

log = logging.getLogger(__name__)

STATIC = Path(__file__).with_name("static")
WS_MAX_BYTES = 1 << 20  # bigger websocket frames close the connection (code 1009)
CLOSE_WAIT = 5.0  # seconds a dropped page has to take its close frame

# -- the app -----------------------------------------------------------------------------------


def create_app(
    agent: Agent,
    allowed_hosts: Collection[str] | None = None,
    token: str | None = None,
    queue_limit: int = QUEUE_LIMIT,
    body_limit: int = BODY_LIMIT,
) -> FastAPI:
    """The app for one agent. `allowed_hosts`: the Host names served (None: any); `token`:
    what every request must carry (None: nothing; `guard.Guard` says how); `queue_limit`: the
    messages a page may fall behind before it is dropped; `body_limit`: the bytes a request
    body may have. The session is `app.state.session`."""
    session = Session(agent, queue_limit)
    app = FastAPI(
        title="teachable",
        summary="Teach a simulated office robot new tasks in plain English.",
        version=__version__,
        telemetry={"tracing": False, "metrics": False, "logs": False},
        default_response_class=SafeJSONResponse,
        docs_url=None,  # Swagger and ReDoc would load their scripts from a CDN
        redoc_url=None,
    )

    @app.exception_handler(StarletteHTTPException)  # FastAPI's and the router's (404, 405)
    async def error_json(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        return SafeJSONResponse({"error": str(exc.detail)}, status_code=exc.status_code)

    @app.exception_handler(RequestValidationError)  # never echoes the input, unlike FastAPI's
    async def invalid_json(request: Request, exc: RequestValidationError) -> JSONResponse:
        return SafeJSONResponse(invalid(exc.errors()), status_code=422)

    @app.exception_handler(Exception)  # a fault of the server: still JSON, still guarded
    async def failed_json(request: Request, exc: Exception) -> JSONResponse:
        return SafeJSONResponse(
            {"error": "The web server failed on that request; see its log."},
            status_code=500,
            headers=dict(SECURITY_HEADERS),
        )

    @app.get("/", include_in_schema=False)
    async def page() -> FileResponse:
        return FileResponse(STATIC / "index.html", media_type="text/html")

    @app.get("/api/state", response_model=StateView, summary="The world, the beliefs, the robot")
    async def state() -> StateView:
        return session.snapshot.state

    @app.get("/api/tasks", response_model=list[TaskSummary], summary="The learned tasks")
    async def tasks() -> list[TaskSummary]:
        return session.snapshot.tasks

    @app.get(
        "/api/tasks/{name}",
        response_model=TaskDetails,
        responses={404: {"model": ErrorOut, "description": "No task of that name"}},
        summary="A learned task: its TCN, its rules, and its graph",
    )
    async def task(name: str) -> TaskDetails:
        found = session.snapshot.details.get(name)
        if found is None:
            raise HTTPException(404, f"No task '{name}' has been learned.")
        return found

    @app.get("/api/transcript", response_model=list[EventOut], summary="Everything said so far")
    async def transcript() -> list[EventOut]:
        return views.events_out(session.transcript)

    @app.post(
        "/api/tell",
        response_model=TellOut,
        responses={403: {"model": ErrorOut, "description": "Sent by another site's page"}},
        summary="Say one utterance to the agent; its events are also sent to every page",
    )
    async def tell(body: TellIn, request: Request) -> TellOut:
        if not same_origin(request.headers):
            raise HTTPException(403, "Requests from other sites' pages are not accepted.")
        events = await session.tell(body.text)
        return TellOut(
            events=views.events_out(e.to_json() for e in events), state=session.snapshot.state
        )

    @app.websocket("/ws")
    async def ws(websocket: WebSocket) -> None:
        if not same_origin(websocket.headers):
            await websocket.close(code=1008)
            return
        await websocket.accept()
        await _serve_page(websocket, session)

    app.mount("/static", StaticFiles(directory=STATIC), name="static")
    app.add_middleware(Guard, allowed_hosts=allowed_hosts, token=token, body_limit=body_limit)
    app.state.session = session
    return app


async def _serve_page(websocket: WebSocket, session: Session) -> None:
    """Hear one page and send it every message, until it goes or falls too far behind; then
    forget it. A page that is dropped is closed with code 1008 and a reason."""
    page = session.join()
    sender = asyncio.create_task(_send_all(websocket, page.queue))
    hearer = asyncio.create_task(_hear_all(websocket, session, page))
    dropped = asyncio.create_task(page.dropped.wait())
    try:
        await asyncio.wait({hearer, dropped}, return_when=asyncio.FIRST_COMPLETED)
        if page.dropped.is_set():
            sender.cancel()
            reason = f"This page fell {session.queue_limit:,} messages behind; reconnect."
            with suppress(Exception):  # a page that never reads may never take the close
                await asyncio.wait_for(websocket.close(code=1008, reason=reason), CLOSE_WAIT)
    finally:
        session.leave(page)
        for task in (sender, hearer, dropped):
            task.cancel()
        for task in (sender, hearer, dropped):
            with suppress(asyncio.CancelledError):
                await task


async def _hear_all(websocket: WebSocket, session: Session, page: Page) -> None:
    """Read utterances until the page goes; a bad frame gets an error on this socket only.
    An utterance being handled is finished even if this page is dropped meanwhile: the other
    pages see all of it."""
    while True:
        message = await websocket.receive()
        if message["type"] == "websocket.disconnect":
            return
        utterance = read_frame(message.get("text"))
        if isinstance(utterance, BadFrame):
            session.send(page, utterance.message())
            continue
        telling = asyncio.ensure_future(session.tell(utterance))
        try:
            await asyncio.shield(telling)
        except asyncio.CancelledError:
            telling.add_done_callback(_log_failure)
            raise
        except Exception:  # a fault of the web layer: tell this page, keep serving
            log.exception("could not handle %r", utterance[:200])
            session.send(page, error("The web server failed on that message; see its log."))


def _log_failure(task: asyncio.Future[Any]) -> None:
    if not task.cancelled() and task.exception() is not None:
        log.error("could not handle an utterance", exc_info=task.exception())


async def _send_all(websocket: WebSocket, queue: asyncio.Queue[dict[str, Any]]) -> None:
    while True:
        message = await queue.get()
        try:
            await websocket.send_text(encode(message))
        except Exception:  # the page has gone; its reader sees the disconnect
            log.debug("websocket send failed", exc_info=True)
            return


def invalid(errors: Sequence[Any]) -> dict[str, Any]:
    """A body that does not validate, as `{"error": ..., "detail": [...]}`: the first fault in
    words, then each with its place, words and type. The input is not repeated: it may be
    what cannot be sent (a lone surrogate, NaN, megabytes)."""
    detail = [{"loc": list(e["loc"]), "msg": e["msg"], "type": e["type"]} for e in errors]
    if not detail:
        return {"error": "The request is not valid.", "detail": []}
    first = errors[0]
    if first["type"] == "json_invalid":
        why = str(first.get("ctx", {}).get("error", "")) or first["msg"]
        return {"error": f"The body is not valid JSON: {why}.", "detail": detail}
    where = ".".join(str(part) for part in first["loc"][1:]) or "the body"
    given = first.get("input")
    if isinstance(given, str) and (why := unencodable(given)) is not None:
        return {"error": f"{where}: {why}", "detail": detail}
    return {"error": f"{where}: {first['msg'].rstrip('.')}.", "detail": detail}


# -- serving -----------------------------------------------------------------------------------


def app_for(agent: Agent, host: str, allow_hosts: Sequence[str] = ()) -> tuple[FastAPI, Protection]:
    """The app as `teachable web --host HOST [--allow-host NAME]...` serves it, and its
    guards (the Host names answered; off loopback, the token)."""
    guards = protection(host, allow_hosts)
    return create_app(agent, guards.hosts, token=guards.token), guards


def _listen(host: str, port: int) -> socket.socket:
    family, kind, proto, _, address = socket.getaddrinfo(
        host, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE
    )[0]
    sock = socket.socket(family, kind, proto)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind(address)
        sock.listen(2048)  # connections wait in the backlog from the moment the address is printed
    except OSError:
        sock.close()
        raise
    return sock


def address(host: str, port: int, allow_hosts: Sequence[str], token: str | None) -> str:
    """The address to open, listening on `host`: on a wildcard (0.0.0.0), by the first name
    allowed, or this machine's name; with the token, if there is one."""
    if is_wildcard(host):
        host = allow_hosts[0] if allow_hosts else socket.gethostname()
    shown = f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}/" + (f"?token={token}" if token else "")


def warning(host: str, port: int, guards: Protection) -> str:
    """What serving off loopback protects and what not, for stderr."""
    names = ", ".join(sorted(guards.hosts))
    return (
        f"teachable: warning: serving beyond this machine, on {host}:{port}, over plain HTTP.\n"
        f"  Protected: only the Host names {names} are answered (--allow-host sets them); "
        "every request needs the token in the address above (the page keeps it in a cookie); "
        "pages of other sites are refused.\n"
        "  Not protected: whoever has the address can teach and move the robot, and anyone "
        "on the network path can read it, as HTTP is not encrypted. Share it only with "
        "people you trust, or use an SSH tunnel instead (see docs/web.md)."
    )


def serve(
    agent: Agent, host: str = "127.0.0.1", port: int = 8000, allow_hosts: Sequence[str] = ()
) -> int:
    """Serve the page for this agent until Ctrl-C; print the address first. Port 0 picks a
    free port. `allow_hosts`: the Host names answered besides loopback names (off loopback,
    by default this machine's names and addresses). Returns the exit status."""
    try:
        sock = _listen(host, port)
    except OSError as e:
        print(f"teachable: cannot listen on {host}:{port}: {e.strerror or e}", file=sys.stderr)
        return 2
    app, guards = app_for(agent, host, allow_hosts)
    port = sock.getsockname()[1]
    shown = sock.getsockname()[0] if is_wildcard(host) else host  # a name allowed
    config = uvicorn.Config(
        app,
        log_level="warning",
        ws_max_size=WS_MAX_BYTES,
        lifespan="off",
        timeout_graceful_shutdown=5,  # an open page must not hold Ctrl-C up
    )
    print(
        f"teachable: the {agent.world.name} world at "
        f"{address(shown, port, allow_hosts, guards.token)}  "
        f"(memory {agent.memory.path}; Ctrl-C stops)",
        flush=True,
    )
    if not guards.loopback:
        print(warning(shown, port, guards), file=sys.stderr, flush=True)
    with suppress(KeyboardInterrupt):  # uvicorn shuts down on Ctrl-C, then raises it again
        uvicorn.Server(config).run(sockets=[sock])
    return 0
