"""Corrections while a task is taught: "No.", "That was wrong.", "Undo that.", "No, put it
on the table.": the last step is taken back in the world where the models say how, it
leaves the lesson, and the step said instead takes its place."""

from __future__ import annotations

from pathlib import Path

from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import atom


def test_no_put_it_on_the_table_replaces_the_wrong_step(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Serve the soda.", "Pick up the soda.", "Put the soda in the garbage."])
    fixed = agent.tell("No, put it on the table.")
    assert actions(fixed) == [
        "pick-up(soda)",  # the soda back in hand, as it was before the wrong step
        "approach(table)",
        "put-down(soda,table)",
    ]
    assert 'taken back "Put the soda in the garbage"' in fixed[2].text
    assert questions(fixed) == ["What do I do next?"]
    agent.tell("You are done.")
    assert atom("on", "soda", "table") in agent.state
    shown = agent.show("serve") or ""
    assert "garbage" not in shown and "put-down(arg1, on: table)" in shown
    again = Agent(memory=memory)  # the lesson without the wrong step, after a restart
    mug = again.tell("Serve the mug.")
    assert questions(mug) == []
    assert actions(mug) == ["pick-up(mug)", "approach(table)", "put-down(mug,table)"]


def test_that_was_wrong_takes_back_a_step_of_a_procedure_and_goes_back() -> None:
    agent = Agent()
    tell_all(agent, ["Lead a tour.", "Go to the main office.", "Go to the kitchen."])
    undone = agent.tell("That was wrong.")
    assert actions(undone) == ["go-to(main-office)"]  # back where it was
    assert questions(undone) == ["What do I do next?"]
    tell_all(agent, ["Go to the copy room.", "Say 'Here is where you can print papers.'"])
    agent.tell("Undo that.")  # a say changes nothing in the world: only the lesson
    tell_all(agent, ["Say 'You can print here.'", "You are done.", "Go to the kitchen."])
    tour = agent.tell("Lead a tour.")
    assert questions(tour) == []
    assert actions(tour) == [
        "go-to(main-office)",
        "go-to(copy-room)",
        "say(You can print here.)",
    ]


def test_two_steps_are_taken_back_one_after_the_other() -> None:
    agent = Agent()
    steps = ["Go to the copy room.", "Go to the kitchen.", "Open the fridge."]
    tell_all(agent, ["Tidy the kitchen.", *steps])
    first = agent.tell("Undo that.")
    assert actions(first) == ["close(fridge)"]
    second = agent.tell("No.")
    assert actions(second) == ["go-to(copy-room)"]
    assert questions(second) == ["What do I do next?"]
    tell_all(agent, ["Say 'Done.'", "You are done.", "Go to the kitchen."])
    tidy = agent.tell("Tidy the kitchen.")
    assert actions(tidy) == ["go-to(copy-room)", "say(Done.)"]


def test_what_cannot_be_put_back_is_said_and_leaves_the_lesson_all_the_same() -> None:
    agent = Agent()
    tell_all(agent, ["Treat the mug.", "Pick up the mug.", "Give the mug to David."])
    undone = agent.tell("Undo that.")
    assert actions(undone) == []
    said = errors(undone)[0]
    assert "can't put things back" in said and "David is not holding the mug" in said
    tell_all(agent, ["You are done."])
    assert "give" not in (agent.show("treat") or "")


def test_nothing_to_take_back_and_a_task_already_learned_say_what_to_do() -> None:
    agent = Agent()
    start = agent.tell("No.")
    assert "nothing to take back" in errors(start)[0]
    tell_all(agent, ["Lead a tour.", "Go to the main office.", "You are done."])
    over = agent.tell("Undo that.")
    assert "finished and learned (lead a tour)" in errors(over)[0]
    assert "'Forget the last step of the tour.'" in errors(over)[0]
    assert questions(agent.tell("Lead a tour.")) == []


def test_a_correction_that_cannot_be_taken_takes_nothing_back() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy the kitchen.", "Pick up the mug.", "Put the mug in the garbage."])
    refused = agent.tell("No, put it on the shelf.")  # no shelf here: the step stands
    assert errors(refused) == ["I don't see a shelf."] and actions(refused) == []
    assert atom("in", "mug", "garbage") in agent.state  # the step stands
