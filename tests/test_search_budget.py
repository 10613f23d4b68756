"""A goal too hard to plan for within the agent's search budget is answered at once with a
question, as when search fails; the budget is the agent's setting, and it binds every search."""

from __future__ import annotations

from typing import Any

import pytest
from conftest import questions

import teachable.reasoning.search as searching
from teachable import Agent
from teachable.reasoning.search import AGENT_BUDGET, SearchResult, Status, search
from teachable.world.atoms import parse_literal

HARD = (
    "The goal is that the papers is on the desk and the mug is in the fridge and the soda is "
    "in the garbage and the package is on the desk."
)


def test_a_hard_goal_ends_in_a_question_within_the_budget(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    agent = Agent()
    agent.tell("Tidy the soda.")
    searched: list[tuple[Status, int]] = []

    def counted(*args: Any, **kwargs: Any) -> SearchResult:
        result = search(*args, **kwargs)
        searched.append((result.status, result.expanded))
        return result

    monkeypatch.setattr(searching, "search", counted)  # the real search, its work counted
    events = agent.tell(HARD)
    assert questions(events) == ["What do I do next?"]
    assert searched and all(expanded <= AGENT_BUDGET + 1 for _, expanded in searched)
    assert searched[0][0] is Status.LIMIT
    # Told the first step, the agent goes on as with any impasse.
    assert agent.tell("Go to the copy room.")[1].text == "I go to the copy room."


def test_the_budget_is_the_agents_setting() -> None:
    roomy = Agent(search_budget=5_000)
    assert roomy.executive.search_budget == 5_000
    goal = [parse_literal("in(soda, garbage)")]
    small = search(Agent().beliefs, goal, Agent().domain.models, 8, node_limit=2)
    assert small.status is Status.LIMIT and small.expanded <= 3
    found = search(Agent().beliefs, goal, Agent().domain.models, 8, node_limit=AGENT_BUDGET)
    assert found.found
