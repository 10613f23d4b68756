"""Forgetting a learned task: "Forget how to discard.", confirmed first, in one transaction."""

from __future__ import annotations

from pathlib import Path

from conftest import DISCARD, questions, tell_all

from teachable import Agent


def test_a_task_forgotten_is_gone_after_a_restart_and_can_be_taught_again(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, DISCARD)
    asked = agent.tell("Forget how to discard.")
    assert questions(asked)[0].startswith("Are you sure? I will forget how to discard")
    assert agent.tell("Yes.")[-1].text == "I have forgotten how to discard."
    again = Agent(memory=memory)
    assert again.learned_tasks() == [] and again.show("discard") is None
    assert questions(again.tell("Discard the mug.")) == ["What is the goal or first subtask?"]


def test_no_keeps_it_and_another_line_is_heard_as_itself() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    agent.tell("Forget how to discard.")
    assert agent.tell("No.")[-1].text == "Ok, I still know how to discard."
    agent.tell("Forget how to discard.")
    moved = agent.tell("Go to the kitchen.")  # no answer: nothing is forgotten
    assert any(e.type == "action" for e in moved)
    assert [t.name for t in agent.learned_tasks()] == ["discard"]
    assert "nothing to forget" in agent.tell("Forget how to fly.")[-1].text
