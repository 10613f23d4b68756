"""A search kept by its grounding is the search made again: the same outcome, expansions
included, as a best-first search run afresh over the same problem; and the grounding a
universe keeps for a start is the one it finds for it again."""

from __future__ import annotations

import pytest

from teachable.agent import Agent
from teachable.domains.worlds import find_world
from teachable.memory.store import Memory
from teachable.reasoning.models import ActionModel
from teachable.reasoning.search import best_first, search
from teachable.reasoning.search.heuristic import FF
from teachable.reasoning.search.problem import Problem, forget_groundings, grounding
from teachable.reasoning.search.relevance import relevant_models
from teachable.world.atoms import State, parse_literal
from teachable.world.worldfile import load_world

GOALS = [
    ("in(soda, garbage)",),
    ("holding(david, package)",),
    ("in(soda, garbage)", "in(mug, garbage)"),
    ("closed(fridge)", "holding(bethany, milk)"),
    ("open(pantry)",),
]


def _searches(
    beliefs: State, models: list[ActionModel]
) -> list[tuple[State, tuple[str, ...], int, int]]:
    """Each goal from the beliefs and from the states along a plan to the first, within
    several bounds."""
    states = [beliefs]
    found = search(beliefs, [parse_literal(t) for t in GOALS[2]], models)
    for step in found.plan:
        states.append(step.apply(states[-1]))
    bounds = ((8, 10_000), (2, 10_000), (8, 5))
    return [(s, g, d, n) for s in states for g in GOALS for d, n in bounds]


@pytest.mark.parametrize("strategy", ["astar", "greedy"])
def test_a_kept_search_is_the_search_made_again(strategy: str) -> None:
    forget_groundings()
    agent = Agent(world=load_world(find_world("office")), memory=Memory())
    models = [m for m in agent.library().models if m.has_effects]
    for state, texts, depth, limit in _searches(agent.beliefs, models):
        goal = tuple(parse_literal(t) for t in texts)
        usable = relevant_models(goal, models)
        first = best_first.solve(state, goal, usable, depth, limit, strategy)
        again = best_first.solve(state, goal, usable, depth, limit, strategy)
        assert again is first
        p = Problem(state, goal, usable)
        fresh = best_first.best_first(p, best_first.STRATEGIES[strategy](p, FF(p)), depth, limit)
        assert fresh == first


def test_a_kept_start_gives_the_grounding_found_again() -> None:
    forget_groundings()
    agent = Agent(world=load_world(find_world("office")), memory=Memory())
    models = [m for m in agent.library().models if m.has_effects]
    state = agent.beliefs
    kept = grounding(state, models)
    assert grounding(state, models) is kept
    forget_groundings()
    made = grounding(state, models)
    assert made is not kept
    assert made.grounded == kept.grounded
    assert made.steps == kept.steps
