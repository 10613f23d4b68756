"""The last command again, as it was: "Do it again.", "Again.", "Once more.", "Repeat that."
(it was read as a lesson for a task "do", or not understood)."""

from __future__ import annotations

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


@pytest.mark.parametrize(
    "said", ["Do it again.", "Again.", "Once more, please.", "Repeat that.", "One more time!"]
)
def test_the_last_command_is_done_again_as_it_was(said: str) -> None:
    agent = Agent()
    tell_all(agent, ["Pick up the soda.", "Put it down."])
    again = agent.tell(said)
    assert errors(again) == [] and questions(again) == []
    assert actions(again) == ["pick-up(soda)", "put-down(soda)"]


def test_a_task_taught_since_it_was_said_is_done_again_as_learned() -> None:
    agent = Agent()
    tell_all(agent, ["Discard the soda.", "The goal is that the soda is in the garbage."])
    tell_all(agent, ["! The soda is on the table."])
    again = agent.tell("Do it again.")
    assert questions(again) == [] and parse_atom("in(soda, garbage)") in agent.state


def test_again_with_nothing_done_or_inside_its_own_lesson_says_why_not() -> None:
    agent = Agent()
    nothing = agent.tell("Again.")
    assert errors(nothing) == ["I have not done anything yet that I could do the same with."]
    agent.tell("Tidy the kitchen.")
    teaching = agent.tell("Do it again.")
    assert "still learning" in errors(teaching)[0]
    assert questions(teaching) == ["What is the goal or first subtask?"] and not actions(teaching)
