"""Conditions, loops and places in everyday order and words: a condition said after its
command ("Close the pantry if it is open."), other words for "if" and "while" ("In case
...", "Provided that ...", "Unless ...", "As long as ..."), going to see an unseen
condition as the agent's own action, "here" and "there" ("Wait right here.", "Go there."
after "Where is the stapler?"), and a lesson ended in other words ("That finishes the
task.", "The cleaning is finished.")."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent, Event
from teachable.language.frames import ConditionFrame, LoopFrame
from teachable.language.parser import parse
from teachable.world.atoms import parse_atom


def holds(agent: Agent, atom: str) -> bool:
    return parse_atom(atom) in agent.state


def said(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type in ("message", "question", "error")]


def _heard(line: str) -> object:
    """The frame the agent reads from a line, after its polite and short forms."""
    from teachable.language.commas import comma_after_condition
    from teachable.language.requests import plain_request

    return parse(comma_after_condition(plain_request(line)))


def _same(frame: object, other: object) -> bool:
    """Two condition frames that mean the same, whatever their texts."""
    assert isinstance(frame, ConditionFrame | LoopFrame) and isinstance(other, type(frame))
    return frame.clauses == other.clauses and type(frame.body) is type(other.body)


# -- 1. a condition after its command ---------------------------------------------------------


@pytest.mark.parametrize(
    ("after", "first"),
    [
        ("Close the pantry if it is open.", "If the pantry is open, close the pantry."),
        ("Open the fridge if it's closed.", "If the fridge is closed, open the fridge."),
        (
            "Pick up the stapler if it is in the copy room.",
            "If the stapler is in the copy room, pick up the stapler.",
        ),
        (
            "Put the mug in the fridge if the fridge is open.",
            "If the fridge is open, put the mug in the fridge.",
        ),
        ("Close the fridge if it isn't closed.", "If the fridge is not closed, close the fridge."),
        ("Put the soda down if you're holding it.", "If you are holding the soda, put it down."),
        ("Open the fridge only if it is closed.", "If the fridge is closed, open the fridge."),
    ],
)
def test_a_condition_after_its_command_reads_as_said_first(after: str, first: str) -> None:
    frame, other = _heard(after), _heard(first)
    assert _same(frame, other)
    assert isinstance(frame, ConditionFrame) and isinstance(other, ConditionFrame)
    assert frame.body.verb == other.body.verb  # type: ignore[union-attr]


def test_a_condition_after_its_command_is_tested_outside_a_lesson() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen."])
    opened = agent.tell("Open the fridge if it's closed.")
    assert errors(opened) == [] and actions(opened)[-1] == "open(fridge)"
    again = agent.tell("Open the fridge if it is closed.")  # it is open now: nothing to do
    assert errors(again) == [] and actions(again) == []
    closed = agent.tell("Close the fridge if the fridge is open.")
    assert actions(closed) == ["close(fridge)"] and holds(agent, "closed(fridge)")


def test_a_condition_after_its_command_is_a_conditional_step_of_a_lesson(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Tidy the kitchen.", "Go to the kitchen."])
    step = agent.tell("Open the fridge if it is closed.")
    assert errors(step) == [] and actions(step)[-1] == "open(fridge)"
    tell_all(agent, ["Close the pantry if it is open.", "You are done."])
    assert agent.stack == []
    again = Agent(memory=memory)  # after a restart, with the fridge open: the step is skipped
    tell_all(again, ["! The fridge is open."])
    run = again.tell("Tidy the kitchen.")
    assert questions(run) == [] and errors(run) == []
    assert "open(fridge)" not in actions(run)
    closed = Agent(memory=memory)  # with the fridge closed: it is opened
    run = closed.tell("Tidy the kitchen.")
    assert questions(run) == [] and actions(run)[-1] == "open(fridge)"


@pytest.mark.parametrize(
    "line",
    [
        "Check if the fridge is open.",
        "Tell me if the fridge is open.",
        "Find out if the fridge is open.",
        "Let me know if the fridge is open.",
        "See if the pantry is closed.",
    ],
)
def test_an_if_that_asks_whether_is_no_condition(line: str) -> None:
    agent = Agent()
    heard = agent.tell(line)
    assert errors(heard) and "don't understand" in errors(heard)[0]
    assert agent.stack == [] and actions(heard) == []


def test_a_said_text_may_have_a_condition_after_it() -> None:
    agent = Agent()
    heard = agent.tell("Say 'Hello.' if the soda is in the kitchen.")
    assert errors(heard) == [] and actions(heard) == ["say(Hello.)"]


def test_a_comma_before_the_condition_after_its_command() -> None:
    assert _same(
        _heard("Close the fridge, if it is open."), _heard("If the fridge is open, close it.")
    )


def test_there_in_the_condition_is_the_place_the_command_names() -> None:
    frame = _heard("Go to the copy room if the stapler is there.")
    assert _same(frame, _heard("If the stapler is in the copy room, go to the copy room."))
    agent = Agent()
    went = agent.tell("Go to the copy room if the stapler is there.")
    assert errors(went) == [] and holds(agent, "at(self, copy-room)")


def test_a_condition_on_nothing_held() -> None:
    agent = Agent()
    first = agent.tell("If you are not holding anything, pick up the soda.")
    assert errors(first) == [] and actions(first) == ["pick-up(soda)"]
    held = agent.tell("Pick up the mug if you aren't holding anything.")
    assert errors(held) == [] and actions(held) == []
    tell_all(agent, ["Put down the soda."])
    free = agent.tell("Pick up the mug if you aren't holding anything.")
    assert actions(free) == ["pick-up(mug)"]


def test_a_condition_after_a_command_in_the_tabletop_world() -> None:
    agent = Agent(world="tabletop")
    picked = agent.tell("Pick up the red block if it is on the table.")
    assert errors(picked) == [] and actions(picked)[-1] == "pick-up(red-block)"
    put = agent.tell("Put it down if you are holding it.")
    assert actions(put) == ["put-down(red-block)"]


# -- 2. other condition words ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("said_so", "first"),
    [
        ("In case the pantry is closed, open it.", "If the pantry is closed, open it."),
        (
            "Provided that the fridge is open, put the soda in it.",
            "If the fridge is open, put the soda in it.",
        ),
        ("Provided the fridge is open, close it.", "If the fridge is open, close it."),
        ("Assuming the fridge is open, close it.", "If the fridge is open, close it."),
        ("If you're holding the mug, put it down.", "If you are holding the mug, put it down."),
        ("Unless the fridge is closed, close it.", "If the fridge is not closed, close it."),
        ("Close the fridge unless it is closed.", "If the fridge is not closed, close the fridge."),
        ("In case the pantry is closed open it.", "If the pantry is closed, open it."),
    ],
)
def test_other_words_for_if(said_so: str, first: str) -> None:
    assert _same(_heard(said_so), _heard(first))


@pytest.mark.parametrize(
    ("said_so", "first"),
    [
        (
            "As long as there is something on the table, pick it up.",
            "While there is something on the table, pick it up.",
        ),
        (
            "So long as the soda is in the kitchen, pick it up and put it in the garbage.",
            "While the soda is in the kitchen, pick it up and put it in the garbage.",
        ),
    ],
)
def test_other_words_for_while(said_so: str, first: str) -> None:
    frame, other = _heard(said_so), _heard(first)
    assert _same(frame, other)
    assert isinstance(frame, LoopFrame) and not frame.until and frame.first


def test_unless_is_done_only_when_the_condition_fails() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen."])
    kept = agent.tell("Unless the fridge is closed, close it.")  # closed: nothing
    assert errors(kept) == [] and actions(kept) == []
    opened = agent.tell("Open the fridge unless it's open.")
    assert actions(opened)[-1] == "open(fridge)"
    closed = agent.tell("Unless the fridge is closed, close it.")
    assert actions(closed) == ["close(fridge)"]


def test_so_long_as_keeps_its_so_and_loops() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen."])
    looped = agent.tell("So long as the fridge is closed, open it.")
    assert errors(looped) == [] and actions(looped) == ["approach(fridge)", "open(fridge)"]


def test_you_as_the_robot_in_a_condition() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "Pick up the soda."])
    put = agent.tell("If you're holding the soda, put it down.")
    assert errors(put) == [] and actions(put) == ["put-down(soda)"]


# -- 3. going to see is acting -------------------------------------------------------------------


def test_going_to_see_a_condition_is_reported_done_and_recounted() -> None:
    agent = Agent()
    heard = agent.tell("If the stapler is in the copy room, pick it up.")
    assert "I don't know yet whether the stapler is in the copy room: I go and see." in said(heard)
    assert actions(heard) == ["go-to(copy-room)", "pick-up(stapler)"]
    assert holds(agent, "at(self, copy-room)")
    did = said(agent.tell("What did you do?"))[0]
    assert "go to the copy room" in did and "pick up the stapler" in did
    why = said(agent.tell("Why did you go to the copy room?"))[0]
    assert why == "To see whether the stapler is in the copy room."


def test_going_to_see_in_a_lesson_and_when_the_task_runs_again(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Fetch the stapler."])
    step = agent.tell("Pick up the stapler if it is in the copy room.")
    assert actions(step) == ["go-to(copy-room)", "pick-up(stapler)"]
    tell_all(agent, ["Go to the kitchen.", "You are done."])
    again = Agent(memory=memory)
    run = again.tell("Fetch the stapler.")
    assert questions(run) == [] and "go-to(copy-room)" in actions(run)
    assert holds(again, "at(self, kitchen)") and holds(again, "grabbed(stapler)")


# -- 4. here and there ---------------------------------------------------------------------------


@pytest.mark.parametrize("line", ["Wait right here.", "Stay right here.", "Wait just here."])
def test_right_here_is_here(line: str) -> None:
    agent = Agent()
    heard = agent.tell(line)
    assert errors(heard) == [] and questions(heard) == [] and agent.stack == []
    assert [a.split("(")[0] for a in actions(heard)] == ["wait"]


@pytest.mark.parametrize(
    "line",
    [
        "Put the soda down here.",
        "Leave it here.",
        "Put it down right here.",
        "Put the soda down over here.",
        "Drop it right here.",
    ],
)
def test_putting_down_here_is_where_the_robot_is(line: str) -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "Pick up the soda."])
    heard = agent.tell(line)
    assert errors(heard) == [] and actions(heard) == ["put-down(soda)"]
    assert not holds(agent, "grabbed(soda)")


def test_there_after_an_answer_is_the_place_it_named() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the copy room.", "Go to the kitchen."])
    answer = said(agent.tell("Where is the stapler?"))[0]
    assert "copy room" in answer
    went = agent.tell("Go there.")
    assert actions(went) == ["go-to(copy-room)"] and holds(agent, "at(self, copy-room)")


def test_there_after_an_answer_in_a_lesson() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the copy room.", "Go to the kitchen.", "Fetch the stapler."])
    tell_all(agent, ["Where is the stapler?"])
    went = agent.tell("Go there.")
    assert actions(went) == ["go-to(copy-room)"]


# -- 5. lesson endings in other words ------------------------------------------------------------


@pytest.mark.parametrize(
    "end",
    [
        "That finishes the task.",
        "That's everything.",
        "That's the whole task.",
        "That was the final step.",
        "That's the last step.",
        "That's it, we're done.",
        "That's it and we're done.",
        "That completes the lesson.",
        "That concludes the task.",
        "That wraps up the task.",
        "That's all for the task.",
        "The cleaning is finished.",
        "The cleaning is over.",
        "The cleaning is complete.",
        "The cleaning is done.",
        "Cleaning is done.",
        "The kitchen cleaning is done.",
        "Our task is done.",
        "Okay, that's it, you're done.",
        "That is all, we are done.",
    ],
)
def test_a_lesson_ended_in_other_words(tmp_path: Path, end: str) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Clean the kitchen.", "Go to the kitchen.", "Pick up the soda."])
    ended = agent.tell(end)
    assert said(ended) == ["I am ready for a new task."] and agent.stack == []
    again = Agent(memory=memory)
    run = again.tell("Clean the kitchen.")
    assert questions(run) == [] and actions(run) == ["pick-up(soda)"]


def test_the_tasks_noun_by_a_word_it_was_given() -> None:
    agent = Agent()
    tell_all(agent, ["Lead a tour.", "Go to the main office."])
    assert said(agent.tell("The tour is over.")) == ["I am ready for a new task."]


def test_another_things_noun_ends_no_lesson() -> None:
    agent = Agent()
    tell_all(agent, ["Clean the kitchen.", "Go to the kitchen."])
    heard = agent.tell("The cleaning is not finished.")
    assert agent.stack and "I am ready for a new task." not in said(heard)
    heard = agent.tell("The soda is finished.")
    assert agent.stack and "I am ready for a new task." not in said(heard)


def test_a_modifier_that_is_not_the_tasks_ends_no_lesson() -> None:
    agent = Agent()
    tell_all(agent, ["Clean the kitchen.", "Go to the kitchen."])
    heard = agent.tell("The fridge cleaning is done.")
    assert agent.stack and "I am ready for a new task." not in said(heard)


def test_it_in_a_condition_after_a_command_of_two_things_is_asked_about() -> None:
    agent = Agent()
    tell_all(agent, ["Pick up the soda."])
    heard = agent.tell("Put the soda in the fridge if it is open.")
    assert errors(heard) == [
        "'it' may be the soda or the fridge: please name it in the condition ('if the fridge"
        " is ...')."
    ]
    assert actions(heard) == [] and holds(agent, "grabbed(soda)")
    tell_all(agent, ["Teach the soda.", "Go to the kitchen."])
    inside = agent.tell("Put the soda in the fridge unless it is closed.")
    assert errors(inside) and agent.stack  # in a lesson too: asked, nothing taught


def test_a_wait_that_goes_and_looks_reports_its_walk() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Patrol the office until David is in the hallway.",
            "Go to the main office.",
            "Go to the copy room.",
            "You are done.",
        ],
    )
    ended = agent.tell("! David is in the hallway.")
    assert actions(ended) == ["go-to(hallway)"] and not agent.stack
    why = said(agent.tell("Why did you go to the hallway?"))[0]
    assert why == "To see whether David is in the hallway."
