"""Teaching a learned task anew: "Let me teach you again how to discard." The new lesson
replaces the old one, rules and all, once it ends; given up with "Stop.", the old one
stays; the replacement is a change that can be undone."""

from __future__ import annotations

from pathlib import Path

from conftest import DISCARD, actions, questions, tell_all

from teachable import Agent
from teachable.world.atoms import atom


def test_the_new_lesson_replaces_the_old_one_when_it_ends(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, DISCARD)
    ready = agent.tell("Let me teach you again how to discard.")
    assert ready[-1].text.startswith("Ok, teach me how to discard as if I had never learned it")
    assert questions(agent.tell("Discard the stapler.")) == ["What is the goal or first subtask?"]
    tell_all(agent, ["The goal is that the stapler is on the table."])
    restarted = Agent(memory=memory)
    shown = restarted.show("discard") or ""
    assert "garbage" not in shown and "on(arg1, arg2)" in shown  # the old rules are gone
    soda = restarted.tell("Discard the soda.")
    assert questions(soda) == [] and atom("on", "soda", "table") in restarted.state
    assert actions(soda)[-1] == "put-down(soda,table)"
    back = restarted.tell("Undo the last change to discard.")
    assert 'I have undone "Let me teach you again how to discard."' in back[-1].text
    assert "in the garbage" in back[-1].text
    assert "garbage" in (Agent(memory=memory).show("discard") or "")


def test_a_lesson_given_up_leaves_the_old_task_as_it_was(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, DISCARD)
    tell_all(agent, ["Let me teach you again how to discard the mug.", "Stop."])
    mug = agent.tell("Discard the mug.")
    assert questions(mug) == [] and "put-down(mug,garbage)" in actions(mug)
    assert "described by garbage(arg2)" in (Agent(memory=memory).show("discard") or "")


def test_a_task_not_learned_is_simply_taught() -> None:
    agent = Agent()
    said = agent.tell("Let me teach you again how to discard.")
    assert "I don't know how to discard yet, so just teach me" in said[-1].text
    assert questions(agent.tell("Discard the soda.")) == ["What is the goal or first subtask?"]
