"""The executive's decision cycle: perception happens once per cycle, and reading what the
agent believes has no side effect."""

from __future__ import annotations

from teachable import Agent
from teachable.world.atoms import Atom, parse_atom


def test_reading_the_beliefs_perceives_nothing_and_each_cycle_perceives_once() -> None:
    agent = Agent()
    looks: list[int] = []
    perceive = agent.simulator.perceive

    def counted() -> frozenset[Atom]:
        looks.append(1)
        return perceive()

    agent.simulator.perceive = counted  # type: ignore[method-assign]
    for _ in range(5):
        assert parse_atom("at(self, kitchen)") in agent.beliefs
    assert looks == []
    agent.tell("Discard the soda.")
    looks.clear()
    events = agent.tell("The goal is that the soda is in the garbage.")
    acted = [e for e in events if e.type == "action"]
    assert len(acted) == 3
    assert len(looks) == 1 + len(acted)  # once as the utterance starts, once after each action
