"""Corrections, conditions and loops in everyday words: "That's not right.", "Oops, I meant
the soda.", "Put it back."; "it" after a step taken back; a condition the agent cannot know
yet; "While C, do X."; a patrol that waits for what it cannot see."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import atom


@pytest.mark.parametrize(
    "said",
    [
        "No, that's wrong.",
        "That's not right.",
        "That isn't right!",
        "No, don't do that.",
        "Don't do that.",
        "Cancel that.",
        "Take that back.",
        "Scratch that.",
        "Oops.",
        "Whoops!",
        "My mistake.",
        "That's not what I meant.",
        "Actually, no.",
    ],
)
def test_a_step_is_taken_back_in_everyday_words(said: str) -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the package."])
    undone = agent.tell(said)
    assert errors(undone) == []
    assert actions(undone) == ["approach(table)", "put-down(package,table)"]
    assert 'taken back "Pick up the package"' in undone[-2].text
    tell_all(agent, ["Pick up the soda.", "Put it in the garbage.", "You are done."])
    shown = agent.show("tidy-up") or ""
    assert "package" not in shown  # the wrong step is not in the lesson


def test_a_step_said_in_the_wrong_ones_place_in_other_words(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the soda.", "Put it in the pantry."])
    fixed = agent.tell("Actually, put it in the garbage instead.")
    assert errors(fixed) == []
    assert actions(fixed)[-1] == "put-down(soda,garbage)"
    oops = agent.tell("Oops, that's wrong, put it on the table.")  # several markers, a step
    assert actions(oops)[-1] == "put-down(soda,table)"
    joined = agent.tell("Undo that and put it in the fridge.")
    assert actions(joined)[-1] == "put-down(soda,fridge)"
    wait = agent.tell("No wait, put it on the table.")
    assert actions(wait)[-1] == "put-down(soda,table)"
    tell_all(agent, ["You are done."])
    again = Agent(memory=memory)
    mug = again.tell("Tidy up the kitchen.")
    assert questions(mug) == []
    assert actions(mug)[-1] == "put-down(soda,table)"


def test_it_is_what_the_step_taken_back_acted_on() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the mug."])
    fixed = agent.tell("No, put it on the table.")
    assert errors(fixed) == []
    assert actions(fixed)[-1] == "put-down(mug,table)"
    tell_all(agent, ["Pick up the soda.", "Put it in the garbage."])
    again = agent.tell("No, put it in the fridge.")  # "it" is the soda, not the garbage
    assert errors(again) == []
    assert actions(again)[-1] == "put-down(soda,fridge)"


def test_it_is_what_was_undone_outside_a_lesson_too() -> None:
    agent = Agent()
    tell_all(agent, ["Pick up the mug.", "Undo that."])
    down = agent.tell("Pick it up and put it in the garbage.")
    assert errors(down) == []
    assert actions(down) == ["pick-up(mug)", "approach(garbage)", "put-down(mug,garbage)"]


def test_i_meant_another_thing_says_the_step_again_with_it() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the mug."])
    meant = agent.tell("Oops, I meant the soda.")
    assert errors(meant) == []
    assert actions(meant) == ["put-down(mug)", "pick-up(soda)"]
    tell_all(agent, ["Put it in the garbage."])
    place = agent.tell("No, the table.")  # the place, by what is like it, with its preposition
    assert actions(place)[-1] == "put-down(soda,table)"
    fridge = agent.tell("No, in the fridge.")
    assert errors(fridge) == []
    assert actions(fridge)[-1] == "put-down(soda,fridge)"
    tell_all(agent, ["You are done."])
    assert atom("in", "soda", "fridge") in agent.state


def test_not_one_thing_but_another() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the mug and put it in the garbage."])
    fixed = agent.tell("No, not the mug, the soda.")
    assert errors(fixed) == []
    assert actions(fixed)[-2:] == ["pick-up(soda)", "put-down(soda,garbage)"]
    assert atom("in", "mug", "garbage") not in agent.state
    wrong = agent.tell("Not the package, the mug.")  # the step did not name the package
    assert errors(wrong) and "did not name the package" in errors(wrong)[0]
    assert actions(wrong) == []


def test_put_it_back_takes_back_the_step_that_moved_it() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the package."])
    back = agent.tell("Put it back.")
    assert errors(back) == []
    assert actions(back) == ["approach(table)", "put-down(package,table)"]
    assert questions(back) == ["What is the goal or first subtask?"]  # no lesson "put back"
    tell_all(agent, ["Pick up the mug."])
    assert errors(agent.tell("Put the mug back where it was.")) == []
    tell_all(agent, ["Open the fridge."])
    other = agent.tell("Put the soda back.")  # the last step did not move the soda
    assert "did not move the soda" in errors(other)[0]
    assert questions(other) == ["What do I do next?"]
    assert atom("closed", "fridge") not in agent.state  # the step stands


def test_that_is_not_right_answers_no_to_is_that_right() -> None:
    agent = Agent()
    tell_all(agent, ["Lead a tour.", "Go to the main office.", "Go to the kitchen."])
    tell_all(agent, ["You are done."])
    proposed = agent.tell("In the tour, say 'Welcome.' first.")
    assert "Is that right?" in proposed[-1].text
    answer = agent.tell("That's not right.")
    assert errors(answer) == []
    assert questions(agent.tell("Lead a tour.")) == []


def test_a_condition_about_what_was_not_seen_is_looked_at_not_taken_as_false(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Welcome David."])  # David is in the main office, the robot in the kitchen
    branch = agent.tell("If David is in the main office then say 'Good morning, David.' to David.")
    assert "I don't know yet whether David is in the main office: I go and see." in [
        e.text for e in branch
    ]
    assert actions(branch) == ["go-to(main-office)", "say(Good morning, David.,david)"]
    tell_all(agent, ["Otherwise say 'David is out.'", "You are done."])
    again = Agent(memory=memory)  # nothing seen after a restart: it looks again
    welcome = again.tell("Welcome David.")
    assert questions(welcome) == []
    assert "say(David is out.)" not in actions(welcome)
    assert actions(welcome)[-1] == "say(Good morning, David.,david)"


def test_a_negated_condition_is_looked_at_too() -> None:
    agent = Agent()
    tell_all(agent, ["Check on David."])
    checked = agent.tell("If David is not in the main office then go to the kitchen.")
    assert actions(checked) == ["go-to(main-office)"]  # it went to see; he is there: no step
    assert atom("at", "self", "main-office") in agent.state  # it went to see
    looked = agent.tell("If the stapler is in the copy room then say 'Found it.'")
    assert actions(looked) == ["go-to(copy-room)", "say(Found it.)"]


def test_a_condition_on_a_kind_is_known_without_looking() -> None:
    agent = Agent()
    tell_all(agent, ["Greet David."])
    said = agent.tell("If David is a person then say 'Hello.'")
    assert [e.text for e in said if "go and see" in e.text] == []
    assert actions(said) == ["say(Hello.)"]


def test_a_patrol_waiting_for_what_it_cannot_see_goes_and_looks_when_something_happens() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Patrol the office until David is in the hallway.",
            "Go to the main office.",
            "Go to the copy room.",
            "Go to the conference room.",
        ],
    )
    done = agent.tell("You are done.")
    waiting = done[-1].text
    assert "I can't see that from here" in waiting and "'You are done.'" in waiting
    ended = agent.tell("! David is in the hallway.")
    assert "I am ready for a new task." in [e.text for e in ended]
    assert not agent.stack


def test_while_said_first_loops_over_one_step_or_several(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Empty the table."])
    loop = agent.tell(
        "While the package is on the table, pick up the package and put it in the garbage."
    )
    assert errors(loop) == []
    assert actions(loop) == ["pick-up(package)", "approach(garbage)", "put-down(package,garbage)"]
    tell_all(agent, ["You are done."])
    opened = agent.tell("While the fridge is closed, open it.")  # "it": what the condition names
    assert errors(opened) == [] and actions(opened)[-1] == "open(fridge)"


def test_while_something_is_on_the_table_takes_a_new_thing_each_pass() -> None:
    agent = Agent()
    tell_all(agent, ["Put the mug on the table.", "Put the soda on the table."])
    cleared = agent.tell("While something is on the table, pick it up and put it in the garbage.")
    assert errors(cleared) == []
    assert atom("in", "mug", "garbage") in agent.state
    assert atom("in", "soda", "garbage") in agent.state
    assert atom("in", "package", "garbage") in agent.state  # it was on the table too


def test_until_the_table_is_clear_in_the_office() -> None:
    agent = Agent()
    tell_all(agent, ["Clear the table."])
    loop = agent.tell("Put the package in the garbage until the table is clear.")
    assert errors(loop) == [] and actions(loop)[-1] == "put-down(package,garbage)"
    assert questions(agent.tell("You are done.")) == []
    assert agent.tell("Is the table clear?")[-1].text == "Yes: the table is clear."


@pytest.mark.parametrize(
    "said",
    [
        "If David is not in the main office say 'David is not here.'",
        "If David is not in the main office then say 'David is not here.'",
        "If David is not in the main office, say 'David is not here.'",
    ],
)
def test_a_condition_said_first_needs_no_comma(said: str) -> None:
    agent = Agent()
    tell_all(agent, ["Check on David.", "Go to the kitchen."])
    heard = agent.tell(said)
    assert errors(heard) == []
    assert actions(heard) == ["go-to(main-office)"]  # it went to see: he is there
    tell_all(agent, ["You are done.", "! David is in the kitchen."])
    assert actions(agent.tell("Check on David.")) == ["go-to(kitchen)", "say(David is not here.)"]


def test_no_comma_after_a_condition_with_a_step_of_several_words() -> None:
    agent = Agent()
    opened = agent.tell("If the fridge is closed open the fridge.")
    assert errors(opened) == [] and actions(opened)[-1] == "open(fridge)"
    closed = agent.tell("While the fridge is open close it.")
    assert errors(closed) == [] and actions(closed) == ["close(fridge)"]


@pytest.mark.parametrize(
    "said",
    ["Sorry, I meant the soda.", "Actually, not the mug, the soda.", "No, I said the soda!"],
)
def test_the_thing_meant_after_a_hedge(said: str) -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the mug."])
    meant = agent.tell(said)
    assert errors(meant) == [] and actions(meant) == ["put-down(mug)", "pick-up(soda)"]


def test_words_that_only_look_like_a_correction_are_not_one() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy up the kitchen.", "Pick up the mug."])
    said = agent.tell("Say 'No, that is wrong.'")  # quoted: words to say
    assert actions(said) == ["say(No, that is wrong.)"]
    assert atom("grabbed", "mug") in agent.state


def test_several_steps_under_a_false_condition_said_with_no_task_are_not_done() -> None:
    agent = Agent()
    said = agent.tell("If the soda is on the table, pick it up and put it in the garbage.")
    assert actions(said) == []  # the soda is not on the table
    assert atom("in", "soda", "garbage") not in agent.state
    done = agent.tell("If the soda is in the kitchen, pick it up and put it in the garbage.")
    assert actions(done)[-1] == "put-down(soda,garbage)"
