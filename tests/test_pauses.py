"""A pause to think ("Hmm, let me think.", "One moment.") is talk, never a command: once the
filler before it was dropped, "let me think" started a lesson for a task "let"."""

from __future__ import annotations

import pytest
from conftest import actions, questions, tell_all

from teachable import Agent


@pytest.mark.parametrize(
    "said", ["Hmm, let me think.", "Let me see.", "Um, one moment.", "Well, let me think about it."]
)
def test_a_pause_changes_nothing_and_the_question_waiting_is_asked_again(said: str) -> None:
    agent = Agent()
    replied = agent.tell(said)
    assert actions(replied) == [] and questions(replied) == [] and not agent.stack
    assert [e.text for e in replied if e.type == "message"] == ["Take your time."]
    tell_all(agent, ["Discard the soda."])
    waiting = agent.tell(said)
    assert questions(waiting) == ["What is the goal or first subtask?"]
    assert agent.stack and agent.stack[-1].call.name == "discard"
