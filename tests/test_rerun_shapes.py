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


@pytest.mark.parametrize(
    "taught",
    [
        ["The goal is that the block is in the pantry."],  # the sub-lesson ends at its goal
        ["Pick up the block.", "Put it in the pantry."],  # or at "Repeat."
    ],
)
def test_a_loop_step_naming_a_task_not_known_is_taught_inside_the_loop(
    tmp_path: Path, taught: list[str]
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(world="tabletop", memory=memory)
    opened = tell_all(
        agent,
        [
            "Clean up the table.",
            "Repeat the following tasks until the table is clear.",
            "Move a block from the table into the pantry.",
        ],
    )
    assert questions(opened)[-1] == "What is the goal or first subtask?"
    events = tell_all(agent, [*taught, "Repeat.", "You are done."])
    assert errors(events) == [] and questions(events)[-1] == "What do I do next?"
    assert events[-1].text == "I am ready for a new task."
    blocks = ["red-block", "blue-block", "green-block", "yellow-block"]
    assert all(parse_atom(f"in({b}, pantry)") in agent.state for b in blocks)
    again = Agent(world="tabletop", memory=memory)
    rerun = again.tell("Clean up the table.")
    assert errors(rerun) == [] and questions(rerun) == []
    assert all(parse_atom(f"in({b}, pantry)") in again.state for b in blocks)


def test_repeat_in_a_sub_lesson_taught_nothing_yet_says_what_it_is_learning() -> None:
    agent = Agent(world="tabletop")
    tell_all(
        agent,
        [
            "Clean up the table.",
            "Repeat the following tasks until the table is clear.",
            "Move a block from the table into the pantry.",
        ],
    )
    early = agent.tell("Repeat.")
    assert errors(early)[0].startswith("I am still learning to move the blue block")
    assert questions(early) == ["What is the goal or first subtask?"] and not actions(early)


def test_it_after_a_thing_moved_from_a_place_is_the_thing_not_the_place() -> None:
    agent = Agent(world="tabletop")
    tell_all(agent, ["Move the green block from the table into the pantry."])
    step = agent.tell("Pick up the block.")  # the block the task is about: no "Which one?"
    assert actions(step) == ["pick-up(green-block)"]
    put = agent.tell("Put it in the pantry.")
    assert errors(put) == [] and parse_atom("in(green-block, pantry)") in agent.state


@pytest.mark.parametrize("said", ["Take something off the desk.", "Grab a thing from the desk."])
def test_a_thing_off_or_from_a_place_in_the_office_is_one_there(said: str) -> None:
    agent = Agent()
    agent.tell("Go to the main office.")
    took = agent.tell(said)
    assert errors(took) == [] and actions(took) == ["pick-up(book)"]
