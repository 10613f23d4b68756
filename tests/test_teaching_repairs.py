"""What a lesson keeps: a loop's condition over the task's slots whatever form the loop was
said in, and never a step the world refused when it was taught."""

from __future__ import annotations

from pathlib import Path

from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


def test_a_loop_of_several_steps_is_over_the_thing_the_task_was_given(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(
        agent,
        [
            "Clear the table.",
            "While there is something on the table, pick it up and put it in the garbage.",
            "You are done.",
        ],
    )
    assert parse_atom("in(package, garbage)") in agent.state
    again = Agent(memory=memory)
    cleared = again.tell("Clear the desk.")  # not the table it was taught with
    assert "pick-up(book)" in actions(cleared) and "pick-up(glass)" in actions(cleared)
    assert parse_atom("in(book, garbage)") in again.state
    assert parse_atom("in(glass, garbage)") in again.state


def test_a_step_the_world_refuses_while_it_is_taught_is_not_learned(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Tidy the kitchen."])
    refused = agent.tell("Open the table.")
    assert errors(refused) and questions(refused) == ["What is the goal or first subtask?"]
    tell_all(agent, ["Pick up the soda.", "You are done."])
    again = Agent(memory=memory)
    tidied = again.tell("Tidy the kitchen.")
    assert errors(tidied) == [] and questions(tidied) == []
    assert actions(tidied) == ["pick-up(soda)"]


def test_a_task_asked_for_again_while_its_rerun_waits_is_the_new_request(tmp_path: Path) -> None:
    """A learned task stuck on a step asks what to do next; the same task asked for then
    (on other things) is a new request, never a step of itself that would spoil it."""
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    lesson = ["Take the mug to David.", "Pick up the mug.", "Find David.", "Give it to him."]
    tell_all(agent, [*lesson, "You are done."])
    stuck = agent.tell("Take the mug to David.")  # David has it already
    assert questions(stuck) == ["What do I do next?"]
    other = agent.tell("Take the soda to Bethany.")
    assert "I have stopped trying to take the mug to David" in " ".join(e.text for e in other)
    assert parse_atom("holding(bethany, soda)") in agent.state and not agent.stack
    again = Agent(memory=memory)
    given = again.tell("Take the package to Bethany.")
    assert questions(given) == [] and errors(given) == []
    assert actions(given)[-1] == "give(package,bethany)"


def test_two_requests_of_a_learned_task_in_one_sentence_are_both_done() -> None:
    """The second of "Bring the milk and the apple ..." while the first waits for help is
    no new request that sets the first aside: both are brought."""
    agent = Agent()
    tell_all(
        agent,
        [
            "Bring the soda to the main office.",
            "The goal is that the soda is in the main office.",
            "Go to the kitchen.",
        ],
    )
    said = tell_all(
        agent,
        ["Bring the milk and the apple to the copy room.", "In the fridge.", "In the pantry."],
    )
    assert not any("stopped trying" in e.text for e in said)
    assert parse_atom("in(milk, copy-room)") in agent.state
    assert parse_atom("in(apple, copy-room)") in agent.state


def test_undo_puts_back_a_room_left_and_a_thing_held_before_the_step() -> None:
    agent = Agent()
    tell_all(agent, ["Approach the garbage.", "Go to the copy room."])
    back = agent.tell("Undo that.")
    assert errors(back) == [] and parse_atom("near(self, garbage)") in agent.state
    other = Agent()
    tell_all(other, ["Pick up the soda.", "Put the package in the fridge."])
    undone = other.tell("Undo that.")
    assert errors(undone) == []
    assert parse_atom("grabbed(soda)") in other.state
    assert parse_atom("closed(fridge)") in other.state


def test_it_is_the_thing_put_somewhere_not_the_place_nor_its_own_source() -> None:
    agent = Agent()
    tell_all(agent, ["Put the soda on the table."])
    assert actions(agent.tell("Pick it up.")) == ["pick-up(soda)"]
    tell_all(agent, ["Put the soda in the fridge."])
    taken = agent.tell("Take it out of the fridge.")
    assert errors(taken) == [] and actions(taken)[-1] == "pick-up(soda)"
    tell_all(agent, ["Put it down.", "Put the mug on the table."])
    assert actions(agent.tell("Go there.")) == ["approach(table)"]  # "there": the table


def test_going_to_see_a_condition_about_some_thing_says_something_not_its_variable() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the copy room."])
    said = agent.tell("If there is something on the desk, pick it up.")
    texts = " ".join(e.text for e in said)
    assert "whether something is on the desk" in texts and "?c" not in texts
