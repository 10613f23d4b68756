"""Internal search: from a belief state to a goal with the agent's action models.

A pure function with no I/O: best-first search over belief states, guided by the length of
a relaxed plan (the FF heuristic), bounded by a maximum plan length (`--search-depth`). The
answer is a value (a plan, or why there is none), never an exception.

The package is laid out as pyperplan lays out its search:

- `grounding`: ground steps from the models, compiled to sets over fluents (the atoms some
  model changes); `replay`, a plan grounded again over a state.
- `problem`: groundings shared by the states of a world with the same static facts, and one
  search problem over them.
- `numbered`: a grounding's fluents numbered once, so that the search's states are sets of
  integers and its steps are compiled to them (hashed and compared in C, not through the
  atoms' Python methods).
- `heuristic`: the FF heuristic over integer-indexed relaxed actions, by buckets of costs.
- `best_first`: the one best-first loop and its two strategies, A* and lazy greedy.
- `relevance`: the models that can contribute to the goal (the others are not grounded),
  and the entities that matter, so that a problem over thousands of entities is solved over
  a few of them first.

`strategy="greedy"` runs a lazy greedy best-first search with preferred operators (helpful
actions) instead of A*, for long plans where A* with an inadmissible heuristic drowns in
plateaus (gripper with forty balls); the agent always uses A*."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from teachable.reasoning.limits import AGENT_BUDGET, DEFAULT_DEPTH, NODE_LIMIT
from teachable.reasoning.models import ActionModel
from teachable.reasoning.search.best_first import (
    STRATEGIES,
    SearchResult,
    Status,
    solve,
    uncollected,
)
from teachable.reasoning.search.grounding import (
    fluent_predicates,
    goal_holds,
    ground_reachable,
    replay,
)
from teachable.reasoning.search.problem import forget_groundings
from teachable.reasoning.search.relevance import entity_count, focused, relevant_models
from teachable.world.atoms import Literal, State

__all__ = [
    "AGENT_BUDGET",
    "DEFAULT_DEPTH",
    "NODE_LIMIT",
    "SMALL_PROBLEM",
    "SearchResult",
    "Status",
    "forget_groundings",
    "goal_holds",
    "ground_reachable",
    "replay",
    "search",
]

SMALL_PROBLEM = 48  # entities: a problem this small is searched whole, as it always was

_solve = solve  # the whole problem, never focused (tests compare the two)


def search(
    state: State,
    goal: Sequence[Literal],
    models: Iterable[ActionModel],
    max_depth: int = DEFAULT_DEPTH,
    node_limit: int = NODE_LIMIT,
    *,
    strategy: str = "astar",
) -> SearchResult:
    """A cheapest-first plan from `state` to a state where every goal literal holds, of at
    most `max_depth` steps (a primitive costs 1, a learned task the subtasks it stands for).

    `strategy` is "astar" (the default, and what the agent uses) or "greedy" (see the module
    text)."""
    if strategy not in STRATEGIES:
        raise ValueError(f"unknown search strategy {strategy!r}; use 'astar' or 'greedy'")
    if goal_holds(goal, state):
        return SearchResult(Status.FOUND)
    with uncollected():  # grounding and every search below (see best_first.uncollected)
        return _search(state, goal, models, max_depth, node_limit, strategy)


def _search(
    state: State,
    goal: Sequence[Literal],
    models: Iterable[ActionModel],
    max_depth: int,
    node_limit: int,
    strategy: str,
) -> SearchResult:
    changing = [m for m in models if m.has_effects]
    usable = relevant_models(goal, changing)
    # What the other models change is still no static fact: the state is split as it is for
    # every goal, so that searches to different goals share the universe of the same facts.
    fluent = fluent_predicates(changing)
    everyone = entity_count(state)
    if everyone > SMALL_PROBLEM:
        result = focused(state, goal, usable, everyone, max_depth, node_limit, strategy, fluent)
        if result is not None:
            return result
    outcome = solve(state, goal, usable, max_depth, node_limit, strategy, fluent)
    return SearchResult(
        outcome.status, tuple(step for _, _, step in outcome.plan), outcome.expanded
    )
