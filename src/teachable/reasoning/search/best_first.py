"""Best-first search over one compiled problem: one loop, ordered by a strategy.

The loop takes a node, tests the goal, evaluates it, counts it as expanded (bounded by the
node limit), stops at the depth limit, and generates its successors. A strategy is what
differs between searches: the order of the frontier (its priority function), when a state
is evaluated, which duplicates are pruned. Two strategies exist:

- `AStar` (what the agent uses): ordered by (cost + estimate, estimate), a state is opened
  again only when reached more cheaply. It expands the nodes eager evaluation would, in the
  same order, but evaluates a successor only when it reaches the front of the queue: it is
  queued under the least key it can have (its estimate is at least 1 when it is not a goal),
  and queued again under its true key when that is larger. The first node taken whose true
  key is its key is the one an eager search would take, so the siblings of the step that
  reaches the goal are never evaluated.
- `LazyGreedy` (for long plans, where A* with an inadmissible heuristic drowns in plateaus):
  Fast Downward's lazy_greedy([ff()], preferred=[ff()]); a successor is queued with its
  parent's estimate and evaluated when taken, successors by helpful actions also go to a
  second queue, which is taken from as often as the first; a state is expanded once.

Ties are broken first in, first out."""

from __future__ import annotations

import gc
import heapq
import itertools
import threading
from abc import ABC, abstractmethod
from collections import OrderedDict
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from enum import Enum
from typing import Any
from weakref import WeakKeyDictionary

from teachable.reasoning.models import ActionModel, Step
from teachable.reasoning.search.grounding import Grounded
from teachable.reasoning.search.heuristic import FF, Estimate
from teachable.reasoning.search.numbered import Grounding, Numbers
from teachable.reasoning.search.problem import Problem
from teachable.world.atoms import Literal, State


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


@dataclass(frozen=True, slots=True)
class Outcome:
    """The answer over one problem: the plan still carries each step's model and binding."""

    status: Status
    plan: tuple[Grounded, ...] = ()
    expanded: int = 0


@dataclass(frozen=True, slots=True)
class Node:
    """A state taken from the frontier, the steps (indices into the problem) that reach it,
    their cost, and the estimate it is ordered by."""

    state: Numbers
    plan: tuple[int, ...]
    g: int
    h: int


# A successor on the frontier: its key (the strategy's priority, then the count, so that
# ties go first in, first out), its state, the node it was reached from (None: the start)
# and by which step, and the cost of the steps that reach it (g). It becomes a Node only
# when taken, so that the many successors never taken cost no node and no plan.
Entry = tuple[Any, ...]


def _made(state: Numbers, parent: Node | None, step: int, g: int, h: int) -> Node:
    return Node(state, () if parent is None else (*parent.plan, step), g, h)


Successors = list[tuple[int, Numbers, int]]  # step, the state it leads to, its cost


class Strategy(ABC):
    """What the loop asks of a search: open the start, take the next node, test and
    evaluate it, and queue its successors."""

    def __init__(self, problem: Problem, ff: FF) -> None:
        self.problem = problem
        self.ff = ff
        self.counter = itertools.count()

    @abstractmethod
    def begin(self) -> Outcome | None:
        """Queue the start node; an outcome when the start alone gives the answer."""

    @abstractmethod
    def pending(self) -> bool:
        """Whether any node is left to take."""

    @abstractmethod
    def take(self) -> Node | None:
        """The next node, or None when it is stale (its state was dealt with already)."""

    @abstractmethod
    def is_goal(self, node: Node) -> bool: ...

    @abstractmethod
    def evaluate(self, node: Node) -> Estimate | None:
        """The node's estimate, or None when it is a dead end (not expanded)."""

    @abstractmethod
    def generate(self, parent: Node, estimate: Estimate, successors: Successors) -> None:
        """Queue (or prune) each successor of `parent`."""


class AStar(Strategy):
    """A*: ordered by f = g + h, then h, each successor evaluated when it first reaches the
    front of the queue (see the module text). An entry's key is (f, h, count) and it ends
    with whether h is exact (False: only a bound from below, the state not evaluated)."""

    def __init__(self, problem: Problem, ff: FF) -> None:
        super().__init__(problem, ff)
        self.frontier: list[Entry] = []
        self.best_g: dict[Numbers, int] = {}

    def begin(self) -> Outcome | None:
        start = self.problem.start
        first = self.ff(start)
        if first is None:
            return Outcome(Status.NO_PLAN)
        h = first.h
        heapq.heappush(self.frontier, (h, h, next(self.counter), start, None, -1, 0, True))
        self.best_g[start] = 0
        return None

    def pending(self) -> bool:
        return bool(self.frontier)

    def take(self) -> Node | None:
        _, h, count, state, parent, step, g, exact = heapq.heappop(self.frontier)
        if self.best_g.get(state, g) < g:
            return None
        if exact:
            return _made(state, parent, step, g, h)
        e = self.ff(state)
        if e is None:
            return None  # a dead end: eager evaluation would never have queued it
        if e.h == 1:  # its key was its true key: no node left can come before it
            return _made(state, parent, step, g, 1)
        entry = (g + e.h, e.h, count, state, parent, step, g, True)
        heapq.heappush(self.frontier, entry)
        return None

    def is_goal(self, node: Node) -> bool:
        return node.h == 0 and self.problem.holds(node.state)

    def evaluate(self, node: Node) -> Estimate | None:
        return Estimate(node.h, frozenset())  # evaluated when it was taken

    def generate(self, parent: Node, estimate: Estimate, successors: Successors) -> None:
        best_g, frontier, counter, holds = (
            self.best_g,
            self.frontier,
            self.counter,
            self.problem.holds,
        )
        for step, state, cost in successors:
            g = parent.g + cost
            if best_g.get(state, g + 1) <= g:
                continue
            best_g[state] = g
            if holds(state):
                entry = (g, 0, next(counter), state, parent, step, g, True)
            else:  # not a goal: its estimate is at least 1, computed when it is taken
                entry = (g + 1, 1, next(counter), state, parent, step, g, False)
            heapq.heappush(frontier, entry)


class LazyGreedy(Strategy):
    """Lazy greedy best-first search with preferred operators: ordered by the parent's h,
    evaluated when taken, helpful successors also in a preferred queue taken in turn. An
    entry's key is (h, count)."""

    def __init__(self, problem: Problem, ff: FF) -> None:
        super().__init__(problem, ff)
        self.queues: tuple[list[Entry], list[Entry]] = ([], [])  # all, by helpful actions
        self.closed: set[Numbers] = set()
        self.turn = 0

    def begin(self) -> Outcome | None:
        start = self.problem.start
        if self.problem.holds(start):
            return Outcome(Status.FOUND)
        heapq.heappush(self.queues[0], (0, next(self.counter), start, None, -1, 0))
        return None

    def pending(self) -> bool:
        return bool(self.queues[0]) or bool(self.queues[1])

    def take(self) -> Node | None:
        self.turn ^= 1
        queue = self.queues[self.turn] if self.queues[self.turn] else self.queues[1 - self.turn]
        h, _, state, parent, step, g = heapq.heappop(queue)
        if state in self.closed:
            return None
        self.closed.add(state)
        return _made(state, parent, step, g, h)

    def is_goal(self, node: Node) -> bool:
        return self.problem.holds(node.state)

    def evaluate(self, node: Node) -> Estimate | None:
        return self.ff(node.state)

    def generate(self, parent: Node, estimate: Estimate, successors: Successors) -> None:
        h, helpful, closed, counter = estimate.h, estimate.helpful, self.closed, self.counter
        every, preferred = self.queues
        for step, state, cost in successors:
            if state in closed:
                continue
            entry = (h, next(counter), state, parent, step, parent.g + cost)
            if step in helpful:
                heapq.heappush(preferred, entry)
            heapq.heappush(every, entry)


STRATEGIES: dict[str, type[Strategy]] = {"astar": AStar, "greedy": LazyGreedy}


def best_first(problem: Problem, strategy: Strategy, max_depth: int, node_limit: int) -> Outcome:
    """The loop: a plan of at most `max_depth` steps, or why there is none, expanding at
    most `node_limit` states in the order the strategy gives."""
    early = strategy.begin()
    if early is not None:
        return early
    expanded = 0
    cut_by_depth = False
    while strategy.pending():
        node = strategy.take()
        if node is None:
            continue
        if strategy.is_goal(node):
            return Outcome(Status.FOUND, problem.plan(node.plan), expanded)
        estimate = strategy.evaluate(node)
        if estimate is None:
            continue
        expanded += 1
        if expanded > node_limit:
            return Outcome(Status.LIMIT, expanded=expanded)
        if len(node.plan) >= max_depth:
            cut_by_depth = True
            continue
        strategy.generate(node, estimate, problem.numbered.successors(node.state))
    return Outcome(Status.DEPTH if cut_by_depth else Status.NO_PLAN, expanded=expanded)


def solve(
    state: State,
    goal: Sequence[Literal],
    models: Sequence[ActionModel],
    max_depth: int,
    node_limit: int,
    strategy: str,
    fluent: frozenset[str] | None = None,
) -> Outcome:
    """The whole problem searched with the named strategy ("astar" or "greedy"); `fluent`
    names the predicates that are not static facts (by default those the models change)."""
    with uncollected():
        p = Problem(state, goal, models, fluent)
        if not p.possible:
            return Outcome(Status.NO_PLAN)
        key = (p.goal, p.start, max_depth, node_limit, strategy)
        with _lock:
            kept = _outcomes.setdefault(p.grounding, OrderedDict())
            found = kept.get(key)
            if found is not None:
                kept.move_to_end(key)
                return found
        found = best_first(p, STRATEGIES[strategy](p, FF(p)), max_depth, node_limit)
        with _lock:
            kept[key] = found
            while len(kept) > OUTCOMES:
                kept.popitem(last=False)
        return found


# What each search over a grounding found, by goal, start and bounds: a search is a pure
# function of them, and the same search comes again (a task taught, then repeated from the
# same state; retrospective learning explaining steps of a run it explained before).
OUTCOMES = 256  # kept per grounding, the most recently used
_outcomes: WeakKeyDictionary[Grounding, OrderedDict[object, Outcome]] = WeakKeyDictionary()
_lock = threading.Lock()


@contextmanager
def uncollected() -> Iterator[None]:
    """Python's cycle collector paused while a search runs. A search makes tens of thousands
    of states, queue entries and arrays and keeps many of them, so the collector runs over
    and over through a heap that only grows (8% of gripper-40); yet a search makes no
    reference cycles, so reference counting frees all it drops. The collector is turned
    back on only if it was on (another thread's search may still run: it is then on again
    for that one, which is harmless)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
