"""The web page in a real browser (Debian's headless Chromium, driven by Playwright) against a
real `teachable web` server: teach discard through the page, see the map and the TCN, reload,
open a second page, and check that a text with markup is shown, never run."""

from __future__ import annotations

import json
import re
import signal
import socket
import subprocess
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import httpx
import pytest
import uvicorn
from conftest import DISCARD, run_cli
from playwright.sync_api import BrowserContext, Page, expect, sync_playwright
from websockets.sync.client import connect

from teachable import Agent
from teachable.web.server import WS_MAX_BYTES, create_app

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
ARTIFACTS = Path(__file__).resolve().parent.parent / "test-artifacts"
XSS = "Say '<script>alert(1)</script>'"
WAIT = 30_000  # ms: the longest a step may take


def start(tmp_path: Path) -> tuple[subprocess.Popen[str], str]:
    """`teachable web --port 0` in a new process with a fresh memory, and its address. SIGINT
    is left as a terminal leaves it, so that it is the user's Ctrl-C."""
    memory = str(tmp_path / "memory.sqlite")
    proc = subprocess.Popen(
        [sys.executable, "-m", "teachable", "web", "--port", "0", "--memory", memory],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    assert proc.stdout is not None
    first = proc.stdout.readline()
    found = re.search(r"http://127\.0\.0\.1:\d+/", first)
    if not found:
        proc.kill()
        raise AssertionError(f"no address in {first!r}: {proc.communicate()[1]}")
    return proc, found.group(0)


def stop(proc: subprocess.Popen[str], how: int = signal.SIGTERM) -> tuple[int, str]:
    """Stop the server; its exit status and what it wrote on stderr."""
    proc.send_signal(how)
    try:
        _, err = proc.communicate(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
        raise AssertionError(f"the server did not stop: {err}") from None
    return proc.returncode, err


@pytest.fixture
def server(tmp_path: Path) -> Iterator[str]:
    proc, url = start(tmp_path)
    try:
        yield url
    finally:
        if proc.poll() is None:
            stop(proc)


def test_ctrl_c_stops_the_server_quietly_even_with_a_page_open(tmp_path: Path) -> None:
    proc, url = start(tmp_path)
    try:
        with connect(url.replace("http", "ws") + "ws") as ws:
            assert json.loads(ws.recv(timeout=10))["type"] == "transcript"
            status, err = stop(proc, signal.SIGINT)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert status == 0 and "Traceback" not in err, err


def test_the_command_serves_on_loopback_and_a_busy_port_is_an_error(server: str) -> None:
    assert server.startswith("http://127.0.0.1:")
    state = httpx.get(server + "api/state", timeout=10).json()
    assert state["robot_room"] == "kitchen"
    port = int(server.rsplit(":", 1)[1].strip("/"))
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        busy = s.getsockname()[1]
        done = run_cli("web", "--port", str(busy), "--memory", ":memory:", check=False)
    assert done.returncode == 2 and f"cannot listen on 127.0.0.1:{busy}" in done.stderr
    assert port != busy


@pytest.fixture
def browser(tmp_path: Path) -> Iterator[BrowserContext]:
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is absent (Debian packages chromium and chromium-driver)")
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            str(tmp_path / "profile"),  # a new, empty user-data-dir
            executable_path=str(CHROMIUM),
            args=FLAGS,
            headless=True,
            viewport={"width": 1600, "height": 900},
        )
        try:
            yield context
        finally:
            context.close()


def test_teaching_discard_through_the_page(server: str, browser: BrowserContext) -> None:
    expect.set_options(timeout=WAIT)
    problems: list[str] = []
    dialogs: list[str] = []
    elsewhere: list[str] = []

    def watch(page: Page) -> Page:
        page.on("dialog", lambda d: (dialogs.append(d.message), d.dismiss()))
        page.on("pageerror", lambda e: problems.append(str(e)))
        page.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
        page.on(
            "request",
            lambda r: (
                None if r.url.startswith((server, "ws://127.0.0.1")) else elsewhere.append(r.url)
            ),
        )
        page.goto(server)
        expect(page.locator("#connection")).to_have_attribute("data-state", "open")
        return page

    page = watch(browser.new_page())
    log = page.get_by_role("log")
    instruction = page.get_by_label("Instruction")

    instruction.fill(DISCARD[0])
    page.get_by_role("button", name="Send").click()
    expect(log).to_contain_text("What is the goal or first subtask?")
    expect(instruction).to_have_value("")
    instruction.fill(DISCARD[1])
    instruction.press("Enter")
    expect(log).to_contain_text("I put the soda in the garbage.")
    expect(log.locator(".event-action")).to_have_count(3)
    expect(log.locator(".event-instructor")).to_have_count(2)
    expect(log.locator(".event-question")).to_have_count(1)

    # the map: the soda drawn inside the garbage, the robot near it
    soda = page.locator('#map [data-entity="garbage"] [data-entity="soda"][data-inside="garbage"]')
    expect(soda).to_have_count(1)
    expect(page.locator('#map [data-entity="self"]')).to_have_attribute("data-room", "kitchen")
    expect(page.locator('#map [data-entity="fridge"]')).to_have_attribute("data-open", "false")
    expect(page.locator('#map [data-entity="milk"][data-inside="fridge"]')).to_have_count(1)
    page.get_by_label("Robot's beliefs").check()
    expect(page.locator("#map")).to_have_attribute("data-view", "beliefs")
    expect(page.locator('#map [data-entity="milk"]')).to_have_count(0)  # unseen in the fridge
    expect(soda).to_have_count(1)
    page.get_by_label("World's truth").check()

    # the learned task, its TCN drawn and its rules beside it
    expect(page.locator('#task-list [data-task="discard"]')).to_be_visible()

    def shows_the_tcn(p: Page) -> None:
        tcn = p.locator("#tcn")
        expect(tcn.locator('[data-node="task"]')).to_contain_text("discard(arg1)")
        expect(tcn.locator('[data-node="slot"][data-slot="arg1"]')).to_have_count(1)
        expect(tcn.locator('[data-node="slot"][data-slot="arg2"]')).to_have_count(1)
        expect(tcn.locator('[data-node="subgoal"]')).to_have_count(1)
        expect(tcn.locator('[data-node="subgoal"]')).to_contain_text("in(arg1, arg2)")
        expect(tcn.locator('[data-node="subtask"]')).to_have_count(3)
        expect(p.locator("#rules")).to_contain_text(
            "if task=discard(e1) and garbage(e2) then goal=in(e1, e2)"
        )

    shows_the_tcn(page)
    lines = log.locator(".event .text").all_inner_texts()

    # a reload keeps the transcript and the tasks
    page.reload()
    expect(page.locator("#connection")).to_have_attribute("data-state", "open")
    expect(log.locator(".event")).to_have_count(len(lines))
    assert log.locator(".event .text").all_inner_texts() == lines
    shows_the_tcn(page)

    # a second page sees the same transcript, and what is said on it reaches the first
    other = watch(browser.new_page())
    other_log = other.get_by_role("log")
    expect(other_log.locator(".event")).to_have_count(len(lines))
    assert other_log.locator(".event .text").all_inner_texts() == lines
    other.get_by_label("Instruction").fill(XSS)
    other.get_by_role("button", name="Send").click()
    said = "I say '<script>alert(1)</script>'"
    for p in (other, page):
        expect(p.get_by_role("log")).to_contain_text(said)
        expect(p.get_by_role("log").locator(".event-instructor").last).to_have_text(
            re.compile(re.escape(XSS))
        )
        assert p.locator("#transcript script").count() == 0
    page.wait_for_timeout(300)
    assert dialogs == [], "a text was run as script"
    assert problems == [], problems
    assert elsewhere == [], f"the page reached out to {elsewhere}"

    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "web.png"))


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


def test_the_goal_graph_is_drawn_with_labelled_edges(server: str, browser: BrowserContext) -> None:
    """A branch taught through the page and a loop taught by POST /api/tell: each task's TCN
    shows its goal graph, the edges of conditions, else and again labelled and drawn each in
    its own way, to an end node."""
    expect.set_options(timeout=WAIT)
    problems: list[str] = []
    page = browser.new_page()
    page.on("pageerror", lambda e: problems.append(str(e)))
    page.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
    page.goto(server)
    expect(page.locator("#connection")).to_have_attribute("data-state", "open")
    for line in TIDY:
        page.get_by_label("Instruction").fill(line)
        page.get_by_role("button", name="Send").click()
        expect(page.locator("#transcript .event-instructor .text").last).to_have_text(line)
    expect(page.get_by_role("log")).to_contain_text("I am ready for a new task.")
    tcn = page.locator("#tcn")
    expect(page.locator("#task")).to_have_attribute("data-task", "tidy")
    labels = tcn.locator("[data-edge-label]")
    expect(labels).to_have_text(["else", "if closed(fridge)"])
    expect(tcn.locator('[data-edge-label="condition"][data-from="1"][data-to="3"]')).to_have_text(
        "if closed(fridge)"
    )
    expect(tcn.locator('[data-edge="else"][data-from="1"][data-to="2"]')).to_have_count(1)
    expect(tcn.locator('[data-node="subgoal"][data-id="1"]')).to_have_attribute(
        "data-condition", "if closed(fridge)"
    )
    expect(tcn.locator('[data-node="end"]')).to_have_count(1)

    def style(selector: str, prop: str) -> str:
        found = tcn.locator(selector).first
        return str(found.evaluate(f"e => getComputedStyle(e).{prop}"))

    plain = style('path[data-edge="next"][data-from="2"]', "stroke")
    assert style('path[data-edge="condition"]', "stroke") != plain
    assert style('path[data-edge="else"]', "stroke") != plain
    assert style('path[data-edge="else"]', "strokeDasharray") not in ("", "none")

    for line in PATROL:
        assert httpx.post(server + "api/tell", json={"text": line}, timeout=60).status_code == 200
    expect(page.locator("#task")).to_have_attribute("data-task", "patrol")  # new: selected
    expect(labels).to_have_text(["2 times", "else", "again"])
    again = tcn.locator('path[data-edge="next"][data-from="3"][data-to="1"]')
    expect(again).to_have_attribute("data-back", "true")
    assert style('path[data-back="true"]', "stroke") != plain
    expect(tcn.locator('[data-node="subgoal"][data-kind="loop"]')).to_contain_text("loop")
    expect(tcn.locator('[data-edge-label]:has-text("again")')).to_have_class(
        re.compile(r"\bedge-label-back\b")
    )

    page.locator('#task-list [data-task="tidy"]').click()
    expect(labels).to_have_text(["else", "if closed(fridge)"])
    assert tcn.locator("script, foreignObject").count() == 0
    ARTIFACTS.mkdir(exist_ok=True)
    page.locator("#tcn").screenshot(path=str(ARTIFACTS / "web-goal-graph.png"))
    assert problems == [], problems


def test_a_malformed_task_in_the_address_is_ignored(server: str, browser: BrowserContext) -> None:
    """`#task=%E0%A4%A` made decodeURIComponent throw: the page died at "connecting…"."""
    expect.set_options(timeout=WAIT)
    problems: list[str] = []
    page = browser.new_page()
    page.on("pageerror", lambda e: problems.append(str(e)))
    page.goto(server + "#task=%E0%A4%A")
    expect(page.locator("#connection")).to_have_attribute("data-state", "open")
    page.get_by_label("Instruction").fill("Pick up the soda.")
    page.get_by_role("button", name="Send").click()
    expect(page.get_by_role("log")).to_contain_text("I pick up the soda.")
    assert problems == [], problems


@contextmanager
def serving_with_a_token(tmp_path: Path) -> Iterator[tuple[str, str]]:
    """The app as it is served off loopback (Host names and a token), but listening on
    127.0.0.1 only, in this process; its address and token."""
    token = "a-test-token"
    agent = Agent(memory=str(tmp_path / "memory.sqlite"))
    app = create_app(agent, allowed_hosts={"127.0.0.1"}, token=token)
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen()
    config = uvicorn.Config(app, log_level="warning", lifespan="off", ws_max_size=WS_MAX_BYTES)
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{sock.getsockname()[1]}/", token
    finally:
        server.should_exit = True
        thread.join(timeout=15)
        sock.close()


def test_the_page_keeps_the_token_of_the_printed_address(
    tmp_path: Path, browser: BrowserContext
) -> None:
    """Off loopback the printed address holds the token: the page is opened by it, keeps it
    in a cookie, and its API calls and websocket carry it; without it the server says 403."""
    expect.set_options(timeout=WAIT)
    problems: list[str] = []
    with serving_with_a_token(tmp_path) as (url, token):
        page = browser.new_page()
        page.on("pageerror", lambda e: problems.append(str(e)))
        page.goto(f"{url}?token={token}")
        assert page.url == url, "the token is not left in the address bar"
        expect(page.locator("#connection")).to_have_attribute("data-state", "open")
        for line in DISCARD:
            page.get_by_label("Instruction").fill(line)
            page.get_by_role("button", name="Send").click()
        expect(page.get_by_role("log")).to_contain_text("I put the soda in the garbage.")
        expect(page.locator('#tcn [data-node="subtask"]')).to_have_count(3)  # fetch /api/tasks
        assert problems == [], problems
        browser.clear_cookies()
        refused = browser.new_page().goto(url)
        assert refused is not None and refused.status == 403
        assert "token" in refused.json()["error"]
        assert httpx.get(url + "api/state", timeout=10).status_code == 403


def test_the_page_shows_the_clock_kept_goals_triggers_and_tasks_set_aside(
    server: str, browser: BrowserContext
) -> None:
    expect.set_options(timeout=WAIT)
    page = browser.new_page()
    page.goto(server)
    expect(page.locator("#connection")).to_have_attribute("data-state", "open")
    status = page.locator("#robot")
    expect(status.locator('[data-field="clock"]')).to_have_text("8:00")
    instruction = page.get_by_label("Instruction")
    for line in (
        "Never leave the fridge open.",
        "When David arrives, say 'Welcome.'",
        "Lead a tour.",
        "Go to the hallway.",
        "Interrupt the tour.",
        "Wait for two minutes.",
    ):
        instruction.fill(line)
        instruction.press("Enter")
        expect(page.get_by_role("log")).to_contain_text(line)
    expect(status.locator('[data-field="keeping"]')).to_have_text(
        "keep it so that the fridge is closed"
    )
    expect(status.locator('[data-field="watching for"]')).to_have_text(
        "When David arrives, say 'Welcome.'"
    )
    expect(status.locator('[data-field="set aside"]')).to_have_text("lead a tour")
    expect(status.locator('[data-field="clock"]')).to_have_text("8:03")
