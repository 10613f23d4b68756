"""A goal corrected while (or right after) a learned task runs: "Stop, the goal is that the
soda is in the fridge." gives the run up and does it again with that goal, for this case (a
branch on the task's arguments) or, "from now on", for the task; the lesson is a change kept
in memory that can be undone, and the task repeats with no questions after a restart."""

from __future__ import annotations

from pathlib import Path

from conftest import DISCARD, actions, errors, questions, tell_all

from teachable import Agent, Event
from teachable.world.atoms import parse_atom


def holds(agent: Agent, atom: str) -> bool:
    return parse_atom(atom) in agent.state


def messages(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type == "message"]


def test_a_goal_for_this_case_is_a_branch_and_the_other_cases_keep_theirs(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, DISCARD)
    corrected = agent.tell("Stop, the goal is that the soda is in the fridge.")
    assert messages(corrected)[0] == (
        "Ok: this time, to discard the soda, the goal is that the soda is in the fridge. I will "
        "learn it for this case."
    )
    assert actions(corrected)[-1] == "put-down(soda,fridge)" and holds(agent, "in(soda, fridge)")
    assert questions(corrected) == []
    goal = messages(agent.tell("What is the goal of discard?"))[0]
    assert goal == (
        "To discard something: if it is the soda, the only goal is that it is in the fridge; "
        "otherwise the only goal is that it is in the garbage."
    )
    mug = agent.tell("Discard the mug.")
    assert actions(mug)[-1] == "put-down(mug,garbage)" and questions(mug) == []

    again = Agent(memory=memory)  # a restart: the soda goes to the fridge, with no questions
    again.tell("! The soda is on the table.")
    soda = again.tell("Discard the soda.")
    assert questions(soda) == [] and holds(again, "in(soda, fridge)")
    undone = again.tell("Undo the last change to discard.")
    assert messages(undone)[0].startswith(
        'Ok, I have undone "Stop, the goal is that the soda is in the fridge."'
    )
    assert messages(again.tell("What is the goal of discard?")) == [
        "To discard something, I make sure that it is in the garbage."
    ]


def test_from_now_on_replaces_the_goal_of_the_task(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, DISCARD)
    said = agent.tell("No, from now on the goal is that the soda is on the table.")
    assert messages(said)[0] == (
        "Ok: to discard the soda, the goal is now that the soda is on the table, and so from "
        "now on."
    )
    assert holds(agent, "on(soda, table)")
    again = Agent(memory=memory)
    events = again.tell("Discard the mug.")
    assert questions(events) == [] and holds(again, "on(mug, table)")
    assert not holds(again, "in(mug, garbage)")
    assert messages(again.tell("What is the goal of discard?")) == [
        "To discard something, I make sure that it is on the table."
    ]


def test_a_kept_goal_corrected_while_it_is_watched() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Keep the soda in the fridge.",
            "The only goal is that the soda is always in the fridge.",
            "You are done.",
            "Keep the mug in the fridge.",
        ],
    )
    assert agent.standing()[0][0] == "keep"
    events = agent.tell("Stop, the goal is that the mug is in the pantry.")
    assert holds(agent, "in(mug, pantry)") and errors(events) == []
    assert agent.standing() == []  # the run was given up: the new goal is reached once


def test_a_goal_that_cannot_be_or_no_task_at_hand() -> None:
    agent = Agent()
    alone = agent.tell("Stop, the goal is that the soda is in the fridge.")  # reached, alone
    assert errors(alone) == [] and holds(agent, "in(soda, fridge)") and not agent.stack
    agent = Agent()
    tell_all(agent, DISCARD)
    refused = agent.tell("Stop, the goal is that the soda is in the sink.")
    assert errors(refused) == ["That can't be: the sink is not a container."]
    assert holds(agent, "in(soda, garbage)") and actions(refused) == []


def test_it_in_a_new_goal_is_the_task_s_thing_and_a_goal_must_say_of_it() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    unrelated = agent.tell("From now on, the goal is that the mug is in the pantry.")
    assert errors(unrelated)[0].startswith("That goal does not say what becomes of the soda")
    said = agent.tell("From now on, the goal is that it is in the pantry.")
    assert holds(agent, "in(soda, pantry)") and errors(said) == []


def test_undo_alone_takes_back_the_last_step() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy the kitchen.", "Pick up the mug."])
    events = agent.tell("Undo.")
    assert questions(events) == ["What is the goal or first subtask?"]  # as before the step
    assert not holds(agent, "grabbed(mug)")
