"""The find model: the robot may end in another room, so a plan never counts on where it is
after a find. A task taught with a destination then finds the thing first and goes to the
destination once, in a changed world and after a restart (it went to the destination
first, then found the thing elsewhere and walked back)."""

from __future__ import annotations

from pathlib import Path

from conftest import actions, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


def test_a_taught_delivery_goes_to_its_destination_once(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Take the box to the kitchen.", "The goal is that the box is in the kitchen."])
    assert parse_atom("in(box, kitchen)") in agent.state
    again = Agent(memory=memory)  # in the kitchen; the stapler is in the copy room
    moved = again.tell("Take the stapler to the conference room.")
    assert questions(moved) == []
    assert actions(moved) == [
        "find(stapler)",
        "pick-up(stapler)",
        "go-to(conference-room)",
        "put-down(stapler)",
    ]
    assert parse_atom("in(stapler, conference-room)") in again.state
