"""The same dialog gives the same transcript in every process, whatever order Python hashes
strings in: plans never depend on the iteration order of sets."""

from __future__ import annotations

import os
import subprocess
import sys

DIALOG = """
from teachable import Agent
from teachable.cli import render
for world, lines in [
    ("office", ["Discard the soda.", "The soda should be in the garbage.", "Clear the table.",
                "I want the package and the mug in the garbage."]),
    ("tabletop", ["Stack the red block on the blue block.",
                  "The goal is that the red block is on the blue block.",
                  "Store the green block.", "The green block should be in the pantry."]),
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
