"""The web API and websocket, through FastAPI's TestClient: what the page reads, how an utterance
travels to every open page, and what happens to frames that are not utterances."""

from __future__ import annotations

import asyncio
import json
import re
import socket
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from starlette.testclient import WebSocketDenialResponse, WebSocketTestSession
from starlette.websockets import WebSocketDisconnect

from teachable import Agent
from teachable.tasks.tcn import END, OPEN, TCN, Condition, Subgoal
from teachable.web import views
from teachable.web.goalgraph import nodes_out
from teachable.web.guard import BODY_LIMIT, SECURITY_HEADERS, host_name
from teachable.web.hosts import LOOPBACK_NAMES, normal_host, protection
from teachable.web.protocol import MAX_FRAME
from teachable.web.schema import MAX_TEXT
from teachable.web.server import address, app_for, create_app, warning
from teachable.web.session import Page, Session
from teachable.world.atoms import Atom, Literal, atom
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import SELF

DISCARD = ["Discard the soda.", "The goal is that the soda is in the garbage."]
TIDY = [
    "Go to the kitchen.",
    "Tidy the kitchen.",
    "If the fridge is closed then open the fridge.",
    "Otherwise close the fridge.",
    "Say 'Done.'",
    "You are done.",
]
PATROL = [
    "Patrol the office.",
    "Repeat the following tasks two times.",
    "Go to the copy room.",
    "Go to the kitchen.",
    "Repeat.",
    "You are done.",
]
XSS = "Say '<script>alert(1)</script>'"
STATIC = Path(__file__).resolve().parent.parent / "src" / "teachable" / "web" / "static"
DOC = Path(__file__).resolve().parent.parent / "docs" / "web.md"


@pytest.fixture
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Agent())) as c:
        yield c


def hello(ws: WebSocketTestSession) -> tuple[dict[str, Any], dict[str, Any]]:
    """The two messages a page gets on connecting: the transcript so far, the state."""
    first, second = ws.receive_json(), ws.receive_json()
    assert first["type"] == "transcript" and second["type"] == "state"
    return first, second


def say(ws: WebSocketTestSession, text: str) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Send one utterance; its events, and the state message that ends them."""
    ws.send_text(json.dumps({"text": text}))
    return until_state(ws)


def until_state(ws: WebSocketTestSession) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The events of an utterance, and the final state message that ends it."""
    events = []
    while True:
        m = ws.receive_json()
        if m["type"] == "state":
            if m["final"]:
                return events, m
            continue
        assert m["type"] == "event", m
        events.append(m)


def texts(messages: list[dict[str, Any]]) -> list[tuple[str, str]]:
    return [(m["event"]["type"], m["event"]["text"]) for m in messages]


# -- reading -------------------------------------------------------------------------------------


def test_state_has_the_world_the_views_and_the_robot(client: TestClient) -> None:
    s = client.get("/api/state").json()
    assert s["world"] == "office" and s["robot_room"] == "kitchen"
    assert s["trail"] == ["kitchen"]
    assert s["pose"] == {"x": 0.0, "y": 0.0, "heading": 0.0}
    rooms = {r["id"]: (r["x"], r["y"]) for r in s["rooms"]}
    assert rooms["kitchen"] == (0.0, 0.0) and rooms["main-office"] == (4.0, 4.0)
    assert ["hallway", "kitchen"] in s["connections"]
    kinds = {e["id"]: e["kind"] for e in s["entities"]}
    assert kinds["soda"] == "object" and kinds["david"] == "person" and kinds[SELF] == "robot"
    david = next(e for e in s["entities"] if e["id"] == "david")
    assert david["label"] == "David" and david["names"] == ["David"]
    assert "at(self,kitchen)" in s["truth"]["atoms"]
    assert "in(milk,fridge)" in s["truth"]["atoms"]
    placed = {p["entity"]: p for p in s["truth"]["placements"]}
    assert placed["milk"] == {
        "entity": "milk",
        "relation": "in",
        "parent": "fridge",
        "room": "kitchen",
    }
    assert placed["book"]["relation"] == "on" and placed["book"]["room"] == "main-office"
    assert s["truth"]["closed"] == ["fridge", "pantry"]
    # the robot cannot see into the closed fridge, nor into rooms it has not been in
    believed = {p["entity"] for p in s["beliefs"]["placements"]}
    assert "milk" not in believed and "soda" in believed
    assert "milk" in s["beliefs"]["unplaced"] and s["truth"]["unplaced"] == []


def test_no_tasks_at_first_and_an_unknown_task_is_a_json_404(client: TestClient) -> None:
    assert client.get("/api/tasks").json() == []
    r = client.get("/api/tasks/discard")
    assert r.status_code == 404
    assert r.json() == {"error": "No task 'discard' has been learned."}
    assert client.get("/api/transcript").json() == []
    assert client.get("/api/nothing").json() == {"error": "Not Found"}


def test_openapi_documents_the_models(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    for path in ("/api/state", "/api/tasks", "/api/tasks/{name}", "/api/transcript", "/api/tell"):
        assert path in schema["paths"], path
    models = schema["components"]["schemas"]
    for name in ("StateView", "Scene", "Placement", "TaskDetails", "TaskGraph", "ErrorOut"):
        assert name in models, name
    for name, field in [("GraphNode", "kind"), ("GraphNode", "otherwise"), ("GraphEdge", "to")]:
        assert models[name]["properties"][field]["description"], (name, field)
    assert "nodes" in models["TaskSummary"]["properties"]
    assert "404" in schema["paths"]["/api/tasks/{name}"]["get"]["responses"]


def test_the_page_is_served_with_a_strict_policy(client: TestClient) -> None:
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    page = r.text
    assert '<label for="instruction">Instruction</label>' in page
    assert 'id="instruction"' in page and 'role="log"' in page
    policy = r.headers["content-security-policy"]
    assert "script-src 'self'" in policy and "default-src 'none'" in policy
    assert r.headers["x-content-type-options"] == "nosniff"
    for name in ("app.js", "map.js", "tcn.js", "dom.js", "style.css"):
        got = client.get(f"/static/{name}")
        assert got.status_code == 200, name
    assert not re.search(r"https?://(?!www\.w3\.org/2000/svg)", page), "nothing from the network"


def test_no_docs_page_and_every_response_has_the_page_headers(client: TestClient) -> None:
    """/docs and /redoc would load Swagger from a CDN: they are off; the schema stays."""
    for path in ("/docs", "/redoc", "/docs/oauth2-redirect"):
        r = client.get(path)
        assert r.status_code == 404 and r.json() == {"error": "Not Found"}, path
    assert client.get("/openapi.json").json()["info"]["title"] == "teachable"
    answers = [
        client.get(path) for path in ("/", "/openapi.json", "/api/state", "/nothing", "/docs")
    ]
    answers += [
        client.get("/static/app.js"),
        client.post("/api/tell", json={"say": "hello"}),  # 422
        client.post("/api/tell", content=b"x" * (BODY_LIMIT + 1)),  # 413
        client.put("/api/tell", json={"text": "hello"}),  # 405
    ]
    for r in answers:
        for name, value in SECURITY_HEADERS:
            assert r.headers.get_list(name) == [value], (r.request.url, name)
    assert "frame-ancestors 'none'" in dict(SECURITY_HEADERS)["content-security-policy"]


def test_the_scripts_never_write_markup() -> None:
    """Texts reach the page through textContent only: no innerHTML, no eval, no markup."""
    for path in STATIC.glob("*.js"):
        code = path.read_text(encoding="utf-8")
        for bad in ("innerHTML", "outerHTML", "insertAdjacentHTML", "document.write", "eval("):
            assert bad not in code, f"{path.name} uses {bad}"
        assert not re.search(r"https?://(?!www\.w3\.org/2000/svg)", code), path.name


# -- teaching over the websocket -----------------------------------------------------------------


def test_teaching_discard_over_the_websocket(client: TestClient) -> None:
    with client.websocket_connect("/ws") as ws:
        transcript, state = hello(ws)
        assert transcript["events"] == [] and state["tasks"] == []
        first, _ = say(ws, DISCARD[0])
        assert texts(first) == [
            ("instructor", "Discard the soda."),
            ("question", "What is the goal or first subtask?"),
        ]
        assert [m["index"] for m in first] == [0, 1]
        events, state = say(ws, DISCARD[1])
    acts = [
        (m["event"]["name"], m["event"]["args"]) for m in events if m["event"]["type"] == "action"
    ]
    assert acts == [
        ("pick-up", ["soda"]),
        ("approach", ["garbage"]),
        ("put-down", ["soda", "garbage"]),
    ]
    truth = {p["entity"]: p for p in state["state"]["truth"]["placements"]}
    assert truth["soda"]["parent"] == "garbage" and truth["soda"]["relation"] == "in"
    assert state["state"]["truth"]["near"] == "garbage"
    assert [t["name"] for t in state["tasks"]] == ["discard"]
    assert client.get("/api/tasks").json() == state["tasks"]
    assert len(client.get("/api/transcript").json()) == len(first) + len(events)

    found = client.get("/api/tasks/discard").json()
    assert found["name"] == "discard" and len(found["tasks"]) == 1
    task = found["tasks"][0]
    assert task["summary"]["kind"] == "goal" and task["summary"]["head"] == "discard(arg1)"
    assert task["rules"]["goal"] == "if task=discard(e1) and garbage(e2) then goal=in(e1, e2)"
    assert any("then do put-down(e1, in: e2)" in r for r in task["rules"]["policy"])
    assert task["text"].startswith("task discard(arg1)")
    assert task["tcn"]["goal"] == ["in(?arg1,?arg2)"]
    graph = task["graph"]
    assert [(s["var"], s["explicit"], s["note"]) for s in graph["slots"]] == [
        ("arg1", True, "entity"),
        ("arg2", False, "garbage"),
    ]
    assert [g["label"] for g in graph["subgoals"]] == ["in(arg1, arg2)"]
    assert [t["label"] for t in graph["subtasks"]] == [
        "pick-up(arg1)",
        "approach(arg2)",
        "put-down(arg1, in: arg2)",
    ]


def test_every_page_sees_every_utterance_in_order(client: TestClient) -> None:
    with client.websocket_connect("/ws") as a, client.websocket_connect("/ws") as b:
        hello(a)
        hello(b)
        a.send_text(json.dumps({"text": "Pick up the soda."}))
        b.send_text(json.dumps({"text": XSS}))
        seen = []
        for ws in (a, b):
            first, _ = until_state(ws)
            second, _ = until_state(ws)
            seen.append(texts(first) + texts(second))
    assert seen[0] == seen[1]
    assert seen[0] == [
        ("instructor", "Pick up the soda."),
        ("action", "I pick up the soda."),
        ("instructor", XSS),
        ("action", "I say '<script>alert(1)</script>'"),
    ]


def test_a_new_page_gets_the_transcript_so_far(client: TestClient) -> None:
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        for line in DISCARD:
            say(ws, line)
    with client.websocket_connect("/ws") as again:
        transcript, state = hello(again)
    assert [e["text"] for e in transcript["events"]][:2] == [
        "Discard the soda.",
        "What is the goal or first subtask?",
    ]
    over_http = client.get("/api/transcript").json()
    assert transcript["events"] == [
        {k: v for k, v in e.items() if v is not None} for e in over_http
    ]
    assert [t["name"] for t in state["tasks"]] == ["discard"]


def test_texts_come_back_verbatim(client: TestClient) -> None:
    """What is typed and said is data: the server neither runs nor escapes it."""
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        events, _ = say(ws, XSS)
    assert texts(events) == [
        ("instructor", XSS),
        ("action", "I say '<script>alert(1)</script>'"),
    ]
    assert events[1]["event"]["args"] == ["<script>alert(1)</script>"]
    assert client.get("/api/transcript").json()[0]["text"] == XSS


# -- frames that are not utterances --------------------------------------------------------------


@pytest.mark.parametrize(
    ("frame", "says"),
    [
        ("Discard the soda.", "not JSON"),
        ("{'text': 'single quotes'}", "not JSON"),
        ("[" * 5000, "not JSON"),
        ('["Discard the soda."]', 'no "text"'),
        ('{"say": "Discard the soda."}', 'no "text"'),
        ('{"text": 3}', "not a number"),
        ('{"text": null}', "not null"),
        ('{"text": ["a"]}', "not an array"),
        (json.dumps({"text": "x" * (MAX_TEXT + 1)}), "too long"),
        ("x" * (MAX_FRAME + 1), "too long"),
        ('{"text": "Say \'\\ud800\'."}', "U+D800"),  # a lone surrogate, as a JSON escape
        ('{"text": "\\udfff"}', "cannot be encoded as UTF-8"),
        ('{"text": NaN}', "not a number"),
    ],
)
def test_a_bad_frame_gets_an_error_on_that_socket_and_the_server_goes_on(
    client: TestClient, frame: str, says: str
) -> None:
    with client.websocket_connect("/ws") as ws, client.websocket_connect("/ws") as other:
        hello(ws)
        hello(other)
        ws.send_text(frame)
        reply = ws.receive_json()
        assert reply["type"] == "error" and says in reply["error"], reply
        events, _ = say(ws, "Pick up the soda.")
        assert texts(events)[0] == ("instructor", "Pick up the soda.")
        # the other page saw the utterance, not the error
        assert texts(until_state(other)[0]) == texts(events)
    assert client.get("/api/transcript").json()[0]["text"] == "Pick up the soda."


def test_a_binary_frame_gets_an_error(client: TestClient) -> None:
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        ws.send_bytes(b'{"text": "Discard the soda."}')
        reply = ws.receive_json()
        assert reply["type"] == "error" and "binary" in reply["error"]


def test_the_agent_refuses_an_utterance_longer_than_its_limit(client: TestClient) -> None:
    """Within the frame limit, the text goes to the agent, whose own 1,000-character limit
    answers with an error event that every page sees."""
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        events, _ = say(ws, "a" * 5000)
    assert [t for t, _ in texts(events)] == ["instructor", "error"]
    assert "5000" in events[1]["event"]["text"].replace(",", "")


def test_a_page_of_another_site_may_not_connect(client: TestClient) -> None:
    with (
        pytest.raises(WebSocketDisconnect),
        client.websocket_connect("/ws", headers={"origin": "http://evil.example"}) as ws,
    ):
        ws.receive_json()
    with client.websocket_connect("/ws", headers={"origin": "http://testserver"}) as ws:
        hello(ws)


def test_a_lone_surrogate_over_the_websocket_breaks_nothing(client: TestClient) -> None:
    """The kill frame of issue 14: it is refused, and every page goes on working."""
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        ws.send_text('{"text": "\\ud800"}')
        reply = ws.receive_json()
        assert reply["type"] == "error" and "U+D800" in reply["error"]
        say(ws, "Pick up the soda.")
    assert client.get("/api/transcript").status_code == 200
    with client.websocket_connect("/ws") as again:
        transcript, _ = hello(again)
    assert [e["text"] for e in transcript["events"]] == ["Pick up the soda.", "I pick up the soda."]


def test_no_response_fails_on_a_character_utf8_cannot_carry(client: TestClient) -> None:
    """Should one ever be in what is sent (here put into the transcript by hand), it goes out
    as a JSON escape, over HTTP and the websocket alike."""
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        session: Session = client.app.state.session
        assert client.portal is not None
        client.portal.call(session._publish_event, {"type": "message", "text": "\ud800"}, None)
        assert ws.receive_json()["event"]["text"] == "\ud800"
    r = client.get("/api/transcript")
    assert r.status_code == 200 and r.json()[0]["text"] == "\ud800"
    assert b"\\ud800" in r.content


# -- POST /api/tell ------------------------------------------------------------------------------


def test_post_tell_answers_and_reaches_the_pages(client: TestClient) -> None:
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        r = client.post("/api/tell", json={"text": "Pick up the soda."})
        assert r.status_code == 200
        body = r.json()
        assert [e["type"] for e in body["events"]] == ["instructor", "action"]
        assert body["events"][1]["name"] == "pick-up"
        assert body["state"]["truth"]["grabbed"] == "soda"
        events, _ = until_state(ws)
        assert texts(events) == [(e["type"], e["text"]) for e in body["events"]]


def test_post_tell_refuses_bad_bodies_and_other_sites(client: TestClient) -> None:
    assert client.post("/api/tell", json={"text": "x" * (MAX_TEXT + 1)}).status_code == 422
    assert client.post("/api/tell", json={"say": "hello"}).status_code == 422
    plain = client.post(
        "/api/tell", content='{"text": "Pick up the soda."}', headers={"content-type": "text/plain"}
    )
    assert plain.status_code == 422
    r = client.post(
        "/api/tell", json={"text": "Pick up the soda."}, headers={"origin": "http://evil.example"}
    )
    assert r.status_code == 403 and "other sites" in r.json()["error"]
    assert client.get("/api/transcript").json() == []


@pytest.mark.parametrize(
    ("body", "says"),
    [
        ('{"text": "Say \'\\ud800\'."}', "U+D800"),
        ('{"text": "\\udc80"}', "cannot be encoded as UTF-8"),
        ('{"text": NaN}', "valid string"),
        ('{"text": Infinity}', "valid string"),
        ('{"text": ["\\ud800"]}', "valid string"),
        ('{"text": "' + "\\ud800" * (MAX_TEXT + 1) + '"}', "U+D800"),  # not echoed
        ('{"text": ', "not valid JSON"),
        (b'{"text": "Say \'\xff\'."}', "not UTF-8"),
    ],
)
def test_post_tell_answers_bad_text_with_a_json_error(
    client: TestClient, body: str | bytes, says: str
) -> None:
    """Lone surrogates, NaN and bytes that are not UTF-8 are refused at the boundary, with a
    JSON error that never echoes them, and the server goes on."""
    r = client.post("/api/tell", content=body, headers={"content-type": "application/json"})
    assert 400 <= r.status_code < 500, (r.status_code, r.text[:300])
    assert r.headers["content-type"] == "application/json"
    assert says in r.json()["error"], r.json()
    assert "input" not in r.text
    assert client.get("/api/transcript").json() == []
    assert client.post("/api/tell", json={"text": "Pick up the soda."}).status_code == 200
    assert client.get("/api/transcript").status_code == 200


def test_a_fault_of_the_server_is_a_json_500(monkeypatch: pytest.MonkeyPatch) -> None:
    app = create_app(Agent())

    async def broken(text: str) -> list[Any]:
        raise RuntimeError("a bug")

    monkeypatch.setattr(app.state.session, "tell", broken)
    with TestClient(app, raise_server_exceptions=False) as c:
        r = c.post("/api/tell", json={"text": "Pick up the soda."})
    assert r.status_code == 500 and r.headers["content-type"] == "application/json"
    assert r.json() == {"error": "The web server failed on that request; see its log."}
    assert "frame-ancestors 'none'" in r.headers["content-security-policy"]


def test_on_loopback_only_loopback_names_are_served() -> None:
    app = create_app(Agent(), allowed_hosts=LOOPBACK_NAMES)
    with TestClient(app, base_url="http://rebound.example") as c:
        r = c.get("/api/state")
        assert r.status_code == 400 and "unknown host" in r.json()["error"]
    with TestClient(app, base_url="http://127.0.0.1:8000") as c:
        assert c.get("/api/state").status_code == 200
    assert host_name("[::1]:8000") == "::1" and host_name("localhost:80") == "localhost"
    assert host_name("localhost") == "localhost"


# -- off loopback: --host 0.0.0.0 ------------------------------------------------------------------


def test_off_loopback_a_foreign_host_and_origin_are_refused() -> None:
    """DNS rebinding with `teachable web --host 0.0.0.0`: evil.example may not be answered,
    even with the right token; this machine's own name is."""
    app, guards = app_for(Agent(), "0.0.0.0")
    assert guards.token is not None and not guards.loopback
    assert LOOPBACK_NAMES | {socket.gethostname().lower()} <= guards.hosts
    assert "evil.example" not in guards.hosts and "0.0.0.0" not in guards.hosts
    token = f"?token={guards.token}"
    tell = {"text": "Pick up the soda."}
    with TestClient(app, base_url="http://evil.example:8000") as evil:
        evil_page = {"origin": "http://evil.example:8000"}
        for r in (
            evil.get("/api/state" + token),
            evil.post("/api/tell" + token, json=tell, headers=evil_page),
        ):
            assert r.status_code == 400 and r.json() == {"error": "unknown host 'evil.example'"}
        with pytest.raises(WebSocketDenialResponse) as refused:
            evil.websocket_connect(
                "ws://evil.example:8000/ws" + token, headers=evil_page
            ).__enter__()
        assert refused.value.status_code == 400
    own = f"{socket.gethostname()}:8000"
    with TestClient(app, base_url=f"http://{own}") as c:
        assert c.get("/api/state" + token).status_code == 200
        r = c.post("/api/tell" + token, json=tell, headers={"origin": "http://evil.example"})
        assert r.status_code == 403 and "other sites" in r.json()["error"]
        with (
            pytest.raises(WebSocketDisconnect),
            c.websocket_connect(
                f"ws://{own}/ws{token}", headers={"origin": "http://x.example"}
            ) as ws,
        ):
            ws.receive_json()
        with c.websocket_connect(
            f"ws://{own}/ws{token}", headers={"origin": f"http://{own}"}
        ) as ws:
            hello(ws)
        assert c.get("/api/transcript" + token).json() == []


def test_off_loopback_every_request_needs_the_token() -> None:
    app, guards = app_for(Agent(), "0.0.0.0", ["Robot.Lab."])
    assert guards.hosts == LOOPBACK_NAMES | {"robot.lab"}  # given names replace the default
    assert guards.token is not None
    with TestClient(app, base_url="http://robot.lab:8000", follow_redirects=False) as c:
        for path in ("/", "/api/state", "/api/transcript", "/static/app.js", "/openapi.json"):
            for wrong in ("", "?token=guess", "?token="):
                r = c.get(path + wrong)
                assert r.status_code == 403, (path, wrong)
                assert "needs its token" in r.json()["error"]
                assert ("not this server's" in r.json()["error"]) == (wrong == "?token=guess")
        r = c.post("/api/tell", json={"text": "Pick up the soda."})
        assert r.status_code == 403
        with pytest.raises(WebSocketDenialResponse) as refused:
            c.websocket_connect("ws://robot.lab:8000/ws").__enter__()
        assert refused.value.status_code == 403 and "token" in refused.value.json()["error"]
        assert (
            c.get("/api/transcript", headers={"authorization": "Bearer guess"}).status_code == 403
        )

        # the printed address keeps the token in a cookie and goes to the page without it
        r = c.get(f"/?token={guards.token}")
        assert r.status_code == 303 and r.headers["location"] == "/"
        cookie = r.headers["set-cookie"]
        assert cookie.startswith(f"teachable-token-8000={guards.token};")
        assert "HttpOnly" in cookie and "SameSite=strict" in cookie and "Path=/" in cookie
        assert c.get("/").status_code == 200  # the cookie is sent from now on
        assert c.get("/static/app.js").status_code == 200
        with c.websocket_connect("ws://robot.lab:8000/ws") as ws:
            hello(ws)
            say(ws, "Pick up the soda.")
    with TestClient(app, base_url="http://robot.lab:8000") as script:  # no cookie: a header
        bearer = {"authorization": f"Bearer {guards.token}"}
        assert len(script.get("/api/transcript", headers=bearer).json()) == 2
        assert script.get(f"/api/transcript?token={guards.token}").status_code == 200


def test_off_loopback_the_address_has_the_token_and_the_warning_says_what_is_guarded() -> None:
    guards = protection("0.0.0.0", ["robot.lab"])
    url = address("0.0.0.0", 8000, ["robot.lab"], guards.token)
    assert url == f"http://robot.lab:8000/?token={guards.token}"
    assert address("::", 80, [], "t") == f"http://{socket.gethostname()}:80/?token=t"
    assert address("fd00::2", 80, [], "t") == "http://[fd00::2]:80/?token=t"
    assert address("127.0.0.1", 8000, [], None) == "http://127.0.0.1:8000/"
    said = warning("0.0.0.0", 8000, guards)
    for words in ("0.0.0.0:8000", "robot.lab", "--allow-host", "token", "other sites", "SSH"):
        assert words in said, words


def test_on_loopback_nothing_is_needed_and_names_can_be_added() -> None:
    app, guards = app_for(Agent(), "127.0.0.1", ["robot.lab"])
    assert guards.token is None and guards.loopback
    assert guards.hosts == LOOPBACK_NAMES | {"robot.lab"}
    for base in ("http://127.0.0.1:8000", "http://localhost", "http://robot.lab"):
        with TestClient(app, base_url=base) as c:
            assert c.get("/api/state").status_code == 200, base
    assert protection("::1").token is None and protection("localhost").hosts == LOOPBACK_NAMES
    assert protection("::").token is not None and protection("192.0.2.7").token is not None
    assert "192.0.2.7" in protection("192.0.2.7", ["robot.lab"]).hosts
    assert normal_host("[::0001]") == "::1" and normal_host("LocalHost.") == "localhost"


# -- the views -----------------------------------------------------------------------------------


def test_a_scene_places_what_is_held_and_grabbed() -> None:
    agent = Agent()
    state = agent.state | {atom("holding", "david", "book"), atom("grabbed", "mug")}
    state -= {atom("on", "book", "desk"), atom("in", "mug", "kitchen")}
    placed = {p.entity: p for p in views.scene(state, agent.world).placements}
    assert (placed["book"].relation, placed["book"].parent) == ("holding", "david")
    assert placed["book"].room == "main-office"
    assert (placed["mug"].relation, placed["mug"].parent, placed["mug"].room) == (
        "grabbed",
        SELF,
        "kitchen",
    )


def test_the_graph_of_a_procedure_links_each_subgoal_to_its_subtask() -> None:
    agent = Agent()
    for line in ["Lead a tour.", "Go to the main office.", "Say 'Hello.'", "You are done."]:
        agent.tell(line)
    (tcn,) = agent.learned_tasks()
    g = views.graph(tcn, agent.tcns.keys())
    assert [(s.label, s.procedural) for s in g.subgoals] == [
        ("go-to(main-office)", True),
        ("say('Hello.')", True),
    ]
    assert [g.subtasks[s.subtask].label for s in g.subgoals if s.subtask is not None] == [
        "go-to(main-office)",
        "say('Hello.')",
    ]
    assert views.task_kind(tcn) == "procedural"


def edges(node: dict[str, Any]) -> list[tuple[str, object, str, bool]]:
    """A node's edges as (kind, to, label, back): the next edge, then the otherwise one."""
    found = [node["next"]] + ([node["otherwise"]] if node["otherwise"] else [])
    return [(e["kind"], e["to"], e["label"], e["back"]) for e in found]


def test_the_goal_graph_of_a_branch_and_a_loop_has_labelled_edges(client: TestClient) -> None:
    """Taught over the websocket and POST /api/tell, the tasks come back from /api/tasks and
    /api/tasks/{name} with their goal graphs: nodes, conditions and labelled edges."""
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        for line in TIDY:
            events, state = say(ws, line)
        assert ("message", "I am ready for a new task.") in texts(events)
    for line in PATROL:
        assert client.post("/api/tell", json={"text": line}).status_code == 200
    tasks = {t["name"]: t for t in client.get("/api/tasks").json()}
    assert [t["name"] for t in state["tasks"]] == ["tidy"]
    assert state["tasks"][0] == tasks["tidy"]  # the pages get the same graph

    tidy = tasks["tidy"]["nodes"]
    assert [(n["id"], n["kind"], n["label"], n["condition"]) for n in tidy] == [
        (1, "perform", "open(fridge)", "if closed(fridge)"),
        (2, "perform", "close(fridge)", None),
        (3, "perform", "say('Done.')", None),
    ]
    assert [edges(n) for n in tidy] == [
        [("condition", 3, "if closed(fridge)", False), ("else", 2, "else", False)],
        [("next", 3, "", False)],
        [("next", "end", "", False)],
    ]
    patrol = tasks["patrol"]["nodes"]
    assert [(n["id"], n["kind"], n["label"], n["condition"]) for n in patrol] == [
        (1, "loop", "loop", "2 times"),
        (2, "perform", "go-to(copy-room)", None),
        (3, "perform", "go-to(kitchen)", None),
    ]
    assert [edges(n) for n in patrol] == [
        [("condition", 2, "2 times", False), ("else", "end", "else", False)],
        [("next", 3, "", False)],
        [("next", 1, "again", True)],
    ]

    graph = client.get("/api/tasks/patrol").json()["tasks"][0]["graph"]
    assert graph["structured"] is True
    assert [(g["id"], g["index"], g["kind"], g["procedural"]) for g in graph["subgoals"]] == [
        (1, 1, "loop", False),
        (2, 2, "perform", True),
        (3, 3, "perform", True),
    ]
    assert [edges(g) for g in graph["subgoals"]] == [edges(n) for n in patrol]
    assert graph["subgoals"][0]["text"] == "[1] 2 times: loop, else end"
    assert graph["subgoals"][2]["text"] == "[3] perform go-to(kitchen); then [1]"
    discard = views.graph(learned_tcn(DISCARD), [])
    assert discard.structured is False
    assert [(g.kind, g.label, g.next.to, g.otherwise) for g in discard.subgoals] == [
        ("goal", "in(arg1, arg2)", "end", None)
    ]


def learned_tcn(lines: list[str]) -> TCN:
    """The one task an agent learns from the lines."""
    agent = Agent()
    for line in lines:
        agent.tell(line)
    (tcn,) = agent.learned_tasks()
    return tcn


def test_graph_edges_of_a_set_a_branch_point_and_a_subgoal_that_serves() -> None:
    """Shapes the dialog makes more rarely: a loop over a set, a node that serves a
    conditional node (its else edge is that node's), empty branch points, OPEN as the end."""
    can = Literal(Atom("can", ("?c1",)))
    closed = Literal(Atom("closed", ("fridge",)))
    nodes = (
        Subgoal(id=1, when=Condition((can,), each=True), otherwise=END),
        Subgoal(id=4, perform=TaskCall("approach", (Arg("", "fridge"),)), serves=2),
        Subgoal(
            id=2,
            perform=TaskCall("open", (Arg("", "fridge"),)),
            when=Condition((closed,)),
            otherwise=3,
        ),
        Subgoal(id=3, goto=1),
        Subgoal(id=5, when=Condition((closed,), negated=True), otherwise=OPEN),
    )
    out = nodes_out(nodes)
    assert [(n.kind, n.label, n.condition, n.serves) for n in out] == [
        ("loop", "loop", "for each can(?c1)", None),
        ("perform", "approach(fridge)", None, 2),
        ("perform", "open(fridge)", "if closed(fridge)", None),
        ("branch", "branch", None, None),  # empty, and no edge comes back to it
        ("branch", "branch", "unless closed(fridge)", None),
    ]
    assert [[(e.kind, e.to, e.label, e.back) for e in (n.next, n.otherwise) if e] for n in out] == [
        [("condition", 4, "for each can(?c1)", False), ("else", "end", "else", False)],
        [("condition", 2, "if closed(fridge)", False), ("else", 3, "else", False)],
        [("condition", 3, "if closed(fridge)", False), ("else", 3, "else", False)],
        [("next", 1, "again", True)],
        [("condition", "end", "unless closed(fridge)", False), ("else", "end", "else", False)],
    ]


def test_the_python_examples_in_the_web_doc_run() -> None:
    fence = re.compile(r"^```python\n(.*?)^```", re.MULTILINE | re.DOTALL)
    found = fence.findall(DOC.read_text(encoding="utf-8"))
    assert found, "docs/web.md has no python example"
    for body in found:
        exec(compile(body, str(DOC), "exec"), {})


def test_each_action_is_followed_by_the_state_as_it_happens(client: TestClient) -> None:
    """The map is redrawn after every action, not only after the utterance."""
    with client.websocket_connect("/ws") as ws:
        hello(ws)
        say(ws, DISCARD[0])
        ws.send_text(json.dumps({"text": DISCARD[1]}))
        seen: list[str] = []
        while True:
            m = ws.receive_json()
            if m["type"] == "state" and m["final"]:
                break
            seen.append(m["event"]["type"] if m["type"] == "event" else "state")
    assert seen == [
        "instructor",
        "action",
        "state",
        "action",
        "state",
        "action",
        "state",
        "message",
    ]


# -- resource limits -----------------------------------------------------------------------------


def test_a_body_over_the_limit_is_refused_by_its_length_or_as_it_comes(client: TestClient) -> None:
    big = json.dumps({"text": "x" * BODY_LIMIT})
    r = client.post("/api/tell", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and "too large" in r.json()["error"]
    assert f"{BODY_LIMIT:,}" in r.json()["error"]

    def chunks() -> Iterator[bytes]:  # no Content-Length: sent chunked, counted as it comes
        yield b'{"text": "'
        for _ in range(BODY_LIMIT // 1000 + 1):
            yield b"x" * 1000
        yield b'"}'

    r = client.post("/api/tell", content=chunks(), headers={"content-type": "application/json"})
    assert "content-length" not in r.request.headers
    assert r.status_code == 413 and "more than" in r.json()["error"]
    lying = client.post(
        "/api/tell",
        content=big,
        headers={"content-type": "application/json", "content-length": "x"},
    )
    assert lying.status_code == 400 and "Content-Length" in lying.json()["error"]
    assert client.get("/api/transcript").json() == []
    # under the limit, a body in chunks is read as before
    ok = client.post(
        "/api/tell",
        content=iter([b'{"text": "Pick up ', b'the soda."}']),
        headers={"content-type": "application/json"},
    )
    assert ok.status_code == 200 and ok.json()["events"][0]["text"] == "Pick up the soda."


def test_a_page_that_does_not_read_is_dropped_and_its_queue_freed() -> None:
    """At the session level, without timing: a page that never reads fills its bounded queue
    and is dropped, its messages freed; a page that reads gets every message."""

    async def talk() -> tuple[Session, Page, Page, list[dict[str, Any]]]:
        session = Session(Agent(), queue_limit=10)
        idle, reader = session.join(), session.join()
        got: list[dict[str, Any]] = []
        for _ in range(5):
            await session.tell("Say 'hello'.")
            while not reader.queue.empty():
                got.append(reader.queue.get_nowait())
        return session, idle, reader, got

    session, idle, reader, got = asyncio.run(talk())
    # each utterance is 4 messages (2 events, a state after the action, the final state), so
    # the 2 hello messages and 2 utterances fill the idle page's queue, and the third drops it
    assert idle.dropped.is_set() and idle.queue.empty()
    assert session.pages == {reader} and not reader.dropped.is_set()
    assert [m["type"] for m in got[:2]] == ["transcript", "state"]
    said = [m["event"]["text"] for m in got if m["type"] == "event"]
    assert said == ["Say 'hello'.", "I say 'hello'"] * 5
    with pytest.raises(ValueError, match="at least"):
        Session(Agent(), queue_limit=1)


def test_a_page_that_falls_behind_is_closed_with_a_reason_and_others_go_on() -> None:
    app = create_app(Agent(), queue_limit=5)
    session: Session = app.state.session

    def flood(page: Page) -> None:  # on the event loop, in one go: the page cannot read
        for i in range(session.queue_limit + 1):
            session.send(page, {"type": "event", "index": i, "event": {"type": "message"}})

    with TestClient(app) as client:
        with client.websocket_connect("/ws") as ws:
            hello(ws)
            (page,) = session.pages
            assert client.portal is not None
            client.portal.call(flood, page)
            with pytest.raises(WebSocketDisconnect) as gone:  # not the flood: the close
                for _ in range(session.queue_limit + 1):
                    ws.receive_json()
            assert gone.value.code == 1008 and "5 messages behind" in gone.value.reason
            assert session.pages == frozenset() and page.queue.empty()
        with client.websocket_connect("/ws") as again:
            hello(again)
            events, _ = say(again, "Pick up the soda.")
            assert texts(events)[0] == ("instructor", "Pick up the soda.")
