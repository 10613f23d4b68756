"""Dialogs of the Rosie agent's task-tests and of its comprehension tests (Lucia's
sentences), in this agent's worlds."""

from __future__ import annotations

from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


def test_the_kitchen_dialog_runs_through_with_no_internal_error() -> None:
    """Move things onto the table and into the fridge, store with a storage location kept
    for good, then keep a glass on the table. Each search reuses the universes of the ones
    before (the kept goal's search once met a universe grown from equal models that were
    other objects, and stopped the task)."""
    agent = Agent()
    said = tell_all(
        agent,
        [
            "Move the mug onto the table.",
            "The only goal is that the mug is on the table.",
            "Move the soda into the fridge.",
            "Permanently remember the pantry as the storage location of a mug.",
            "Store the mug.",
            "Recall the storage location of a mug.",
            "The goal is that the mug is in the storage location.",
            "Keep a glass on the table.",
        ],
    )
    assert errors(said) == []
    assert parse_atom("in(soda, fridge)") in agent.state
    assert parse_atom("in(mug, pantry)") in agent.state
    assert questions(said)[-1] == "I don't know how to keep. Do you mean move?"
    kept = agent.tell("The only goal is that a glass is always on the table.")
    assert errors(kept) == [] and "put-down(glass,table)" in actions(kept)
    assert parse_atom("on(glass, table)") in agent.state


def test_pick_alone_is_a_pick_up_as_the_comprehension_tests_say_it() -> None:
    agent = Agent(world="tabletop")
    said = tell_all(agent, ["Pick the green block.", "Put it on the blue block."])
    assert actions(said) == ["pick-up(green-block)", "put-down(green-block,blue-block)"]
    assert questions(said) == []
