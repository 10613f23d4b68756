"""Lesson shapes taught once and run again: an indefinite thing with a place as a step
("Pick up something on the table.", "an object on the table", "a block off the table") is one
thing that is there, any one; and after a step names a thing that is not there, "it" is not
the place named inside its phrase."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


@pytest.mark.parametrize(
    "said",
    [
        "Pick up something on the table.",
        "Pick up an object on the table.",
        "Take a block off the table.",
    ],
)
def test_an_indefinite_thing_with_a_place_is_one_thing_there(said: str) -> None:
    agent = Agent(world="tabletop")
    took = agent.tell(said)
    assert errors(took) == [] and questions(took) == []
    held = [a for a in agent.state if a.pred == "grabbed"]
    assert len(held) == 1 and parse_atom(f"on({held[0].args[0]}, table)") not in agent.state
    put = agent.tell("Put it in the garbage.")
    assert errors(put) == [] and parse_atom(f"in({held[0].args[0]}, garbage)") in agent.state


def test_the_step_in_a_loop_is_learned_over_what_is_there_and_runs_after_a_restart(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    lesson = [
        "Clear the table.",
        "Repeat the following until the table is clear.",
        "Pick up something on the table.",
        "Put it in the garbage.",
        "Repeat.",
        "You are done.",
    ]
    events = tell_all(agent, lesson)
    assert errors(events) == [] and parse_atom("in(package, garbage)") in agent.state
    again = Agent(memory=memory)
    tell_all(again, ["! The soda is on the table.", "! The mug is on the table."])
    rerun = again.tell("Clear the table.")
    assert errors(rerun) == [] and questions(rerun) == []
    assert {"pick-up(soda)", "pick-up(mug)"} <= set(actions(rerun))
    assert parse_atom("in(soda, garbage)") in again.state
    assert parse_atom("in(mug, garbage)") in again.state


def test_it_after_a_thing_that_is_not_there_is_not_the_place_of_the_phrase() -> None:
    agent = Agent()
    tell_all(agent, ["Clear the table."])
    missing = agent.tell("Pick up the soda that is on the table.")
    assert errors(missing) == ["I don't see a soda on the table."]
    put = agent.tell("Put it in the garbage.")
    assert "table" not in errors(put)[0] and not actions(put)


def test_the_table_is_clear_at_the_tabletop_only_with_nothing_on_it() -> None:
    agent = Agent(world="tabletop")
    assert agent.tell("Is the table clear?")[-1].text == "No, as far as I can see."
    assert agent.tell("Is the blue block clear?")[-1].text == "Yes: the blue block is clear."
    assert agent.tell("Is the red block free?")[-1].text == "No, as far as I can see."
    stacked = agent.tell("Put the green block on the blue block.")  # stacking is as before
    assert actions(stacked) == ["pick-up(green-block)", "put-down(green-block,blue-block)"]


def test_a_tabletop_loop_until_the_table_is_clear_clears_it_and_again_after_a_restart(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(world="tabletop", memory=memory)
    lesson = [
        "Clean up the table.",
        "Repeat the following until the table is clear.",
        "Pick up something on the table.",
        "Put it in the garbage.",
        "Repeat.",
        "You are done.",
    ]
    events = tell_all(agent, lesson)
    assert errors(events) == [] and not [a for a in agent.state if a.pred == "on"]
    again = Agent(world="tabletop", memory=memory)
    rerun = again.tell("Clean up the table.")
    assert errors(rerun) == [] and questions(rerun) == []
    assert not [a for a in again.state if a.pred == "on" and a.args[1] == "table"]
    assert again.tell("Is the table clear?")[-1].text == "Yes: the table is clear."
