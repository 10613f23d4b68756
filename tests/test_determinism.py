"""The same dialog gives the same transcript in every process, whatever order Python hashes
strings in: plans never depend on the iteration order of sets."""

from __future__ import annotations

import os
import subprocess
import sys

from teachable import Agent
from teachable.reasoning.search.problem import forget_groundings

DIALOG = """
from teachable import Agent
from teachable.cli import render
for world, lines in [
    ("office", ["Discard the soda.", "The soda should be in the garbage.", "Clear the table.",
                "I want the package and the mug in the garbage."]),
    ("tabletop", ["Stack the red block on the blue block.",
                  "The goal is that the red block is on the blue block.",
                  "Store the green block.", "The green block should be in the pantry."]),
    ("tabletop", ["Put all the blocks on the table."]),  # a set: its members in name order
]:
    agent = Agent(world=world)
    for line in lines:
        for event in agent.tell(line):
            print(render(event))
"""


def test_transcripts_do_not_depend_on_the_hash_seed() -> None:
    seen = set()
    for seed in ("0", "5", "6", "7"):
        done = subprocess.run(
            [sys.executable, "-c", DIALOG],
            capture_output=True,
            text=True,
            timeout=120,
            env={**os.environ, "PYTHONHASHSEED": seed},
        )
        assert done.returncode == 0, done.stderr
        seen.add(done.stdout)
    assert len(seen) == 1


def _actions(agent: Agent, line: str) -> list[str]:
    return [e.text for e in agent.tell(line) if e.type == "action"]


def test_a_plan_does_not_depend_on_what_the_process_searched_before() -> None:
    """The groundings a process keeps are shared by every agent in it (the web server's
    sessions, a test suite), so a task must plan the same whatever was searched before:
    here after another agent's searches grew the shared groundings, and with none kept."""

    def taught_then_run() -> list[str]:
        agent = Agent()
        for line in ("Prepare the kitchen.", "The goal is that the soda is in the garbage."):
            agent.tell(line)
        again = Agent(memory=agent.memory)
        again.tell("! The soda is on the table.")
        return _actions(again, "Prepare the kitchen.")

    forget_groundings()
    alone = taught_then_run()
    forget_groundings()
    other = Agent()
    for line in ("Tidy up the kitchen.", "Pick up the mug and put it in the garbage."):
        other.tell(line)
    assert taught_then_run() == alone
