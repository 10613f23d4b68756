"""Everyday corrections that had come to mean something else: "Wrong one." (a correction,
not a task "wrong 1"), "... instead" with no step to replace (just the command), "X
instead of Y" (the step that named Y, with X in its place)."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent


@pytest.mark.parametrize(
    "said",
    ["Wrong one.", "The wrong one.", "Not that one.", "That's the wrong one.", "No, wrong one."],
)
def test_wrong_one_takes_the_step_back_and_asks_which_one(said: str, tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Discard the soda.", "Pick up the mug."])
    undone = agent.tell(said)
    assert errors(undone) == []
    assert actions(undone) == ["put-down(mug)"]
    asked = questions(undone)[-1]
    assert asked.startswith("Which one did you mean instead of the mug")
    assert "the soda" in asked and "the fridge" not in asked  # what can be picked up
    assert "What is the goal" not in " ".join(e.text for e in undone)  # no lesson "wrong 1"
    redone = agent.tell("The soda.")
    assert actions(redone) == ["pick-up(soda)"]
    tell_all(agent, ["Put it in the garbage.", "You are done."])
    again = Agent(memory=memory)
    run = again.tell("Discard the package.")
    assert errors(run) == [] and questions(run) == []
    assert actions(run)[-1] == "put-down(package,garbage)"
    assert again.show("wrong-1") is None


def test_wrong_one_outside_a_lesson_is_a_correction_too() -> None:
    agent = Agent()
    agent.tell("Pick up the mug.")
    undone = agent.tell("Wrong one.")
    assert actions(undone) == ["put-down(mug)"]
    assert questions(undone)[-1].startswith("Which one did you mean")
    assert actions(agent.tell("the glass"))[-1] == "pick-up(glass)"


@pytest.mark.parametrize("first", [[], ["Pick up the mug.", "Undo that."]])
def test_instead_with_no_step_to_replace_is_the_command(first: list[str]) -> None:
    agent = Agent()
    tell_all(agent, first)
    done = agent.tell("Pick up the soda instead.")
    assert errors(done) == []
    assert actions(done) == ["pick-up(soda)"]


def test_nothing_to_take_back_with_no_lesson_says_no_lesson() -> None:
    agent = Agent()
    tell_all(agent, ["Pick up the mug.", "Undo that."])
    said = errors(agent.tell("Undo that."))
    assert said and "nothing to take back" in said[0]
    assert "teaching" not in said[0]


def test_instead_of_replaces_the_step_that_named_it(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Discard the soda.", "Pick up the mug."])
    fixed = agent.tell("Pick up the soda instead of the mug.")
    assert errors(fixed) == []
    assert actions(fixed) == ["put-down(mug)", "pick-up(soda)"]
    put = agent.tell("Put it in the garbage.")
    assert actions(put)[-1] == "put-down(soda,garbage)"
    agent.tell("You are done.")
    again = Agent(memory=memory)
    run = again.tell("Discard the package.")
    assert errors(run) == [] and questions(run) == []
    assert actions(run) == ["pick-up(package)", "approach(garbage)", "put-down(package,garbage)"]


@pytest.mark.parametrize(
    "said", ["Pick up the soda instead of the mug.", "Instead of the mug, pick up the soda."]
)
def test_instead_of_with_no_such_step_is_the_command(said: str) -> None:
    agent = Agent()
    assert actions(agent.tell(said)) == ["pick-up(soda)"]


@pytest.mark.parametrize("said", ["What rooms are there?", "How many rooms are there?"])
def test_the_rooms_are_every_location_of_the_world(said: str) -> None:
    agent = Agent()
    answer = agent.tell(said)[-1].text
    assert answer.startswith("I know of 5 rooms")
    for place in ("the kitchen", "the hallway", "the main office", "the copy room"):
        assert place in answer


def test_a_place_is_a_location_and_a_room_too() -> None:
    agent = Agent()
    assert agent.tell("What places are there?")[-1].text.startswith("I know of 5 places")
    assert agent.tell("Is the kitchen a room?")[-1].text.startswith("Yes")
    assert agent.tell("Is the mug a room?")[-1].text.startswith("No")


def test_a_goal_said_of_a_room_holds_for_every_room(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(
        agent,
        [
            "Deliver the book to the copy room.",
            "If the copy room is a room then the goal is that the book is in the copy room.",
            "You are done.",
        ],
    )
    again = Agent(memory=memory)
    run = again.tell("Deliver the soda to the hallway.")  # a room whose id is no "room"
    assert errors(run) == [] and questions(run) == []
    assert actions(run)[-1].startswith("put-down(soda")
    assert "in the hallway" in again.tell("Where is the soda?")[-1].text


SODA_TAUGHT = ["Discard the soda.", "The goal is that the soda is in the garbage."]


@pytest.mark.parametrize(
    "between",
    [["Thanks."], ["Thank you!", "Where is the mug?"], ["Good job."]],
)
def test_a_goal_with_too_joins_the_lesson_over_friendly_words(
    between: list[str], tmp_path: Path
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, [*SODA_TAUGHT, *between])
    joined = agent.tell("The mug should be in the fridge too.")
    assert "one more goal of discard the soda" in joined[1].text
    again = Agent(memory=memory)
    again.tell("! The soda is on the table.")
    run = again.tell("Discard the soda.")
    assert "put-down(mug,fridge)" in actions(run)


def test_praise_in_the_same_line_does_not_end_the_task_just_taught() -> None:
    agent = Agent()
    tell_all(agent, SODA_TAUGHT)
    said = agent.tell("Great. The mug should be in the fridge too.")
    assert any("one more goal of discard the soda" in e.text for e in said)


def test_more_goal_question_waits_over_thanks_and_says_when_left_aside() -> None:
    agent = Agent()
    tell_all(agent, [*SODA_TAUGHT, "The mug should be in the fridge."])
    thanked = agent.tell("Thanks.")
    assert questions(thanked)[-1].startswith("Is that one more goal of discard the soda?")
    other = agent.tell("Go to the hallway.")
    assert "left aside the goal that the mug is in the fridge" in other[1].text
    assert actions(other) == ["go-to(hallway)"]


@pytest.mark.parametrize("said", ["Could you do me a favor?", "Can you do me a favour, robot?"])
def test_asking_for_a_favor_is_no_lesson(said: str) -> None:
    agent = Agent()
    tell_all(agent, ["Discard the soda."])
    reply = agent.tell(said)
    assert errors(reply) == [] and actions(reply) == []
    assert reply[1].text.startswith("Sure.")
    assert questions(reply)[-1] == "What is the goal or first subtask?"
    assert agent.show("do-me") is None and agent.show("do") is None


@pytest.mark.parametrize("sorry", ["Sorry", "Excuse me", "Pardon me"])
def test_an_apology_before_a_command_or_question_is_only_polite(sorry: str) -> None:
    agent = Agent()
    assert agent.tell(f"{sorry}, where is the mug?")[-1].text == "The mug is in the kitchen."
    tell_all(agent, ["Discard the soda.", f"{sorry}, pick up the soda."])
    put = agent.tell(f"{sorry}, put it in the garbage.")
    assert actions(put)[-1] == "put-down(soda,garbage)"
    assert errors(put) == []


@pytest.mark.parametrize("said", ["Yes, that's it.", "No, that's all.", "Stop, you're done."])
def test_a_lesson_ends_after_a_yes_a_no_or_a_stop(said: str, tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Discard the soda.", "Pick up the soda.", "Put it in the garbage."])
    ended = agent.tell(said)
    assert errors(ended) == [] and questions(ended) == []
    again = Agent(memory=memory)
    run = again.tell("Discard the mug.")
    assert errors(run) == [] and questions(run) == []
    assert actions(run)[-1] == "put-down(mug,garbage)"


def test_wrong_one_after_going_somewhere_asks_which_place() -> None:
    agent = Agent()
    agent.tell("Go to the copy room.")
    undone = agent.tell("Wrong one.")
    asked = questions(undone)[-1]
    assert asked.startswith("Which one did you mean instead of the copy room")
    assert "the hallway" in asked and "the soda" not in asked
    assert actions(agent.tell("The hallway.")) == ["go-to(hallway)"]


def test_instead_of_what_it_named_as_it() -> None:
    agent = Agent()
    tell_all(agent, ["Pick up the soda.", "Put it in the pantry."])
    fixed = agent.tell("Put the mug in the pantry instead of the soda.")
    assert 'taken back "Put it in the pantry"' in " ".join(e.text for e in fixed)
    assert actions(fixed)[-1] == "put-down(mug,pantry)"
    assert "soda" not in agent.tell("What is in the pantry?")[-1].text


def test_wrong_place_takes_the_step_back_and_asks_which_place(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Discard the soda.", "Pick up the soda.", "Put it in the fridge."])
    undone = agent.tell("Wrong place.")
    asked = questions(undone)[-1]
    assert asked.startswith("Which one did you mean instead of the fridge")
    assert "the garbage" in asked and "the table" not in asked  # a receptacle, as the fridge
    assert actions(agent.tell("the garbage"))[-1] == "put-down(soda,garbage)"
    agent.tell("You are done.")
    run = Agent(memory=memory).tell("Discard the mug.")
    assert errors(run) == [] and questions(run) == []
    assert actions(run)[-1] == "put-down(mug,garbage)"


def test_wrong_place_after_a_step_that_named_none_only_takes_it_back() -> None:
    agent = Agent()
    agent.tell("Pick up the mug.")
    undone = agent.tell("Wrong place.")
    assert actions(undone) == ["put-down(mug)"] and questions(undone) == []
