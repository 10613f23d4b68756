"""Internal search: from a belief state to a goal with the agent's action models.

A pure function with no I/O: A* over belief states, guided by the length of a relaxed plan
(the FF heuristic), bounded by a maximum plan length (`--search-depth`). The answer is a
value (a plan, or why there is none), never an exception."""

from __future__ import annotations

import heapq
import itertools
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import Enum

from teachable.reasoning.match import StateIndex
from teachable.reasoning.models import ActionModel, Step, bindings, ground
from teachable.world.atoms import Atom, Literal, State

DEFAULT_DEPTH = 8
NODE_LIMIT = 200_000


class Status(Enum):
    FOUND = "found"
    NO_PLAN = "no plan"  # the goal cannot be reached with the models the agent has
    DEPTH = "depth"  # no plan within the search depth
    LIMIT = "limit"  # gave up after too many states


@dataclass(frozen=True, slots=True)
class SearchResult:
    status: Status
    plan: tuple[Step, ...] = ()
    expanded: int = 0

    @property
    def found(self) -> bool:
        return self.status is Status.FOUND


def goal_holds(goal: Sequence[Literal], state: State) -> bool:
    return all(lit.holds(state) for lit in goal)


def ground_reachable(models: Iterable[ActionModel], state: State) -> list[Step]:
    """Every step reachable when deletes and negative preconditions are ignored: the
    ground actions a search from `state` can ever use."""
    usable = [m for m in models if m.has_effects]
    reachable: set[Atom] = set(state)
    steps: dict[object, Step] = {}
    changed = True
    while changed:
        changed = False
        index = StateIndex(frozenset(reachable))
        for model in usable:
            for binding in bindings(model, index, relaxed=True):
                step = ground(model, binding, index)
                key = step.call, tuple(sorted(binding.items()))
                known = steps.get(key)
                if known is not None and len(known.conditional) == len(step.conditional):
                    continue
                steps[key] = step
                new = set(step.add).union(*(c_add for _, c_add, _ in step.conditional))
                if not new <= reachable:
                    reachable |= new
                    changed = True
    return list(steps.values())


class _Relaxation:
    """The relaxed problem (no deletes) over ground steps, for the FF heuristic."""

    def __init__(self, steps: Sequence[Step]) -> None:
        # Each conditional effect becomes a relaxed action of its own.
        self.pre: list[tuple[Atom, ...]] = []
        self.add: list[frozenset[Atom]] = []
        for st in steps:
            pre = tuple(lit.atom for lit in st.pre if lit.positive)
            self.pre.append(pre)
            self.add.append(st.add)
            for when, c_add, _ in st.conditional:
                self.pre.append(pre + tuple(lit.atom for lit in when if lit.positive))
                self.add.append(c_add)
        self.needs: dict[Atom, list[int]] = defaultdict(list)
        for i, pre in enumerate(self.pre):
            for a in set(pre):
                self.needs[a].append(i)

    def estimate(self, state: State, goal: Sequence[Literal]) -> int | None:
        """Length of a relaxed plan to the goal, or None when the goal is unreachable."""
        positive = {lit.atom for lit in goal if lit.positive}
        negative_unmet = sum(1 for lit in goal if not lit.positive and not lit.holds(state))
        missing = positive - state
        if not missing:
            return negative_unmet
        cost: dict[Atom, int] = {}
        achiever: dict[Atom, int] = {}
        unsat = [len(set(p)) for p in self.pre]
        heap: list[tuple[int, int, Atom, int]] = []
        counter = itertools.count()
        for a in state:
            heap.append((0, next(counter), a, -1))
        for i, n in enumerate(unsat):
            if n == 0:
                for a in self.add[i]:
                    heap.append((1, next(counter), a, i))
        heapq.heapify(heap)
        remaining = set(missing)
        pre_cost = [0] * len(self.pre)
        while heap and remaining:
            c, _, a, by = heapq.heappop(heap)
            if a in cost:
                continue
            cost[a] = c
            if by >= 0:
                achiever[a] = by
            remaining.discard(a)
            for i in self.needs.get(a, ()):
                unsat[i] -= 1
                pre_cost[i] += c
                if unsat[i] == 0:
                    for e in self.add[i]:
                        if e not in cost:
                            heapq.heappush(heap, (pre_cost[i] + 1, next(counter), e, i))
        if remaining:
            return None
        chosen: set[int] = set()
        agenda = [a for a in missing]
        seen: set[Atom] = set()
        while agenda:
            a = agenda.pop()
            if a in seen or a in state:
                continue
            seen.add(a)
            i = achiever[a]
            if i not in chosen:
                chosen.add(i)
                agenda.extend(self.pre[i])
        return len(chosen) + negative_unmet


def search(
    state: State,
    goal: Sequence[Literal],
    models: Iterable[ActionModel],
    max_depth: int = DEFAULT_DEPTH,
    node_limit: int = NODE_LIMIT,
) -> SearchResult:
    """A cheapest-first plan from `state` to a state where every goal literal holds, of at
most `max_depth` steps (a primitive costs 1, a learned task the subtasks it stands for)."""
    if goal_holds(goal, state):
        return SearchResult(Status.FOUND)
    steps = ground_reachable(models, state)
    relaxed = _Relaxation(steps)
    h0 = relaxed.estimate(state, goal)
    if h0 is None:
        return SearchResult(Status.NO_PLAN)
    counter = itertools.count()
    # (cost so far + estimate, estimate, tie-breaker, cost so far, state, plan)
    frontier: list[tuple[int, int, int, int, State, tuple[Step, ...]]] = [
        (h0, h0, next(counter), 0, state, ())
    ]
    best_g: dict[State, int] = {state: 0}
    expanded = 0
    cut_by_depth = False
    while frontier:
        _, h, _, g, current, plan = heapq.heappop(frontier)
        if best_g.get(current, g) < g:
            continue
        if h == 0 and goal_holds(goal, current):
            return SearchResult(Status.FOUND, plan, expanded)
        expanded += 1
        if expanded > node_limit:
            return SearchResult(Status.LIMIT, expanded=expanded)
        if len(plan) >= max_depth:
            cut_by_depth = True
            continue
        for step in steps:
            if not step.applicable(current):
                continue
            nxt = step.apply(current)
            g_next = g + step.cost
            if best_g.get(nxt, g_next + 1) <= g_next:
                continue
            h_next = 0 if goal_holds(goal, nxt) else relaxed.estimate(nxt, goal)
            if h_next is None:
                continue
            best_g[nxt] = g_next
            heapq.heappush(
                frontier, (g_next + h_next, h_next, next(counter), g_next, nxt, (*plan, step))
            )
    return SearchResult(Status.DEPTH if cut_by_depth else Status.NO_PLAN, expanded=expanded)
