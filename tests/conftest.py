"""Helpers shared by the dialog tests: run utterances, and read what the agent did."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path

import pytest

from teachable import Agent, Event

# The tests (and the commands they start) never touch the user's own memory file: the
# default memory lives under a data folder of their own for the whole session.
os.environ["XDG_DATA_HOME"] = tempfile.mkdtemp(prefix="teachable-test-data-")

TOUR = [
    "Lead a tour.",
    "Go to the main office.",
    "Say 'This is the main office.'",
    "Go to the copy room.",
    "Say 'Here is where you can print papers.'",
    "You are done.",
]
DELIVER = [
    "Deliver the package to David.",
    "The goal is that David is holding the package.",
    "Pick up the package.",
]
DISCARD = ["Discard the soda.", "The goal is that the soda is in the garbage."]


def tell_all(agent: Agent, lines: Iterable[str]) -> list[Event]:
    events: list[Event] = []
    for line in lines:
        events.extend(agent.tell(line))
    return events


def questions(events: Iterable[Event]) -> list[str]:
    return [e.text for e in events if e.type == "question"]


def actions(events: Iterable[Event]) -> list[str]:
    """Each action as name(args), e.g. put-down(soda,garbage)."""
    return [f"{e.name}({','.join(e.args)})" for e in events if e.type == "action"]


def errors(events: Iterable[Event]) -> list[str]:
    return [e.text for e in events if e.type == "error"]


def run_cli(
    *args: str, stdin: str | None = None, check: bool = True
) -> subprocess.CompletedProcess[str]:
    """`teachable ...` in a new process, as a user would run it."""
    done = subprocess.run(
        [sys.executable, "-m", "teachable", *args],
        capture_output=True,
        text=True,
        input=stdin,
        timeout=300,
    )
    if check and done.returncode != 0:
        raise AssertionError(f"teachable {args} failed ({done.returncode}): {done.stderr}")
    return done


def run_script(tmp_path: Path, lines: list[str], *options: str, name: str = "s.txt") -> dict:
    """`teachable run SCRIPT --json` in a new process; returns the JSON object."""
    script = tmp_path / name
    script.write_text("\n".join(lines) + "\n", encoding="utf-8")
    out = run_cli("run", str(script), "--json", *options)
    return json.loads(out.stdout)


def json_questions(result: dict) -> list[str]:
    return [e["text"] for e in result["events"] if e["type"] == "question"]


def json_actions(result: dict) -> list[str]:
    return [
        f"{e['name']}({','.join(e['args'])})" for e in result["events"] if e["type"] == "action"
    ]


@pytest.fixture
def memory_file(tmp_path: Path) -> Path:
    return tmp_path / "memory.sqlite"
