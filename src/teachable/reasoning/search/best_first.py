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

import heapq
import itertools
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum

from teachable.reasoning.models import ActionModel, Step
from teachable.reasoning.search.grounding import Grounded
from teachable.reasoning.search.heuristic import FF, Estimate
from teachable.reasoning.search.numbered import Numbers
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
    """A state on the frontier, the steps (indices into the problem) that reach it, their
    cost, and the estimate it is ordered by."""

    state: Numbers
    plan: tuple[int, ...]
    g: int
    h: int
    exact: bool = True  # False: h is only a bound from below, the state not evaluated yet


class Queue:
    """Nodes by priority; equal priorities in the order they were queued (the count)."""

    def __init__(self) -> None:
        self.heap: list[tuple[tuple[int, ...], int, Node]] = []

    def __bool__(self) -> bool:
        return bool(self.heap)

    def push(self, priority: tuple[int, ...], count: int, node: Node) -> None:
        heapq.heappush(self.heap, (priority, count, node))

    def pop(self) -> Node:
        return heapq.heappop(self.heap)[2]

    def pop_entry(self) -> tuple[int, Node]:
        _, count, node = heapq.heappop(self.heap)
        return count, node


class Strategy(ABC):
    """What the loop asks of a search: open the start, take the next node, test and
    evaluate it, and queue a successor."""

    def __init__(self, problem: Problem, ff: FF) -> None:
        self.problem = problem
        self.ff = ff
        self.counter = itertools.count()

    @staticmethod
    @abstractmethod
    def priority(g: int, h: int) -> tuple[int, ...]:
        """The order of the frontier for a node of cost `g` and estimate `h`: lowest first."""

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
    def generate(
        self, parent: Node, estimate: Estimate, step: int, state: Numbers, cost: int
    ) -> None:
        """Queue (or prune) the successor `state` reached from `parent` by `step`."""


class AStar(Strategy):
    """A*: ordered by f = g + h, then h, each successor evaluated when it first reaches the
    front of the queue (see the module text)."""

    def __init__(self, problem: Problem, ff: FF) -> None:
        super().__init__(problem, ff)
        self.frontier = Queue()
        self.best_g: dict[Numbers, int] = {}

    @staticmethod
    def priority(g: int, h: int) -> tuple[int, ...]:
        return g + h, h

    def begin(self) -> Outcome | None:
        start = self.problem.start
        first = self.ff(start)
        if first is None:
            return Outcome(Status.NO_PLAN)
        self.frontier.push(
            self.priority(0, first.h), next(self.counter), Node(start, (), 0, first.h)
        )
        self.best_g[start] = 0
        return None

    def pending(self) -> bool:
        return bool(self.frontier)

    def take(self) -> Node | None:
        count, node = self.frontier.pop_entry()
        if self.best_g.get(node.state, node.g) < node.g:
            return None
        if node.exact:
            return node
        e = self.ff(node.state)
        if e is None:
            return None  # a dead end: eager evaluation would never have queued it
        node = Node(node.state, node.plan, node.g, e.h)
        if e.h == 1:
            return node  # its key was its true key: no node left can come before it
        self.frontier.push(self.priority(node.g, e.h), count, node)
        return None

    def is_goal(self, node: Node) -> bool:
        return node.h == 0 and self.problem.holds(node.state)

    def evaluate(self, node: Node) -> Estimate | None:
        return Estimate(node.h, frozenset())  # evaluated when it was taken

    def generate(
        self, parent: Node, estimate: Estimate, step: int, state: Numbers, cost: int
    ) -> None:
        g = parent.g + cost
        if self.best_g.get(state, g + 1) <= g:
            return
        self.best_g[state] = g
        if self.problem.holds(state):
            node = Node(state, (*parent.plan, step), g, 0)
        else:  # not a goal: its estimate is at least 1, computed when it is taken
            node = Node(state, (*parent.plan, step), g, 1, exact=False)
        self.frontier.push(self.priority(g, node.h), next(self.counter), node)


class LazyGreedy(Strategy):
    """Lazy greedy best-first search with preferred operators: ordered by the parent's h,
    evaluated when taken, helpful successors also in a preferred queue taken in turn."""

    def __init__(self, problem: Problem, ff: FF) -> None:
        super().__init__(problem, ff)
        self.queues = (Queue(), Queue())  # all successors, those by helpful actions
        self.closed: set[Numbers] = set()
        self.turn = 0

    @staticmethod
    def priority(g: int, h: int) -> tuple[int, ...]:
        return (h,)

    def begin(self) -> Outcome | None:
        start = self.problem.start
        if self.problem.holds(start):
            return Outcome(Status.FOUND)
        self.queues[0].push(self.priority(0, 0), next(self.counter), Node(start, (), 0, 0))
        return None

    def pending(self) -> bool:
        return bool(self.queues[0]) or bool(self.queues[1])

    def take(self) -> Node | None:
        self.turn ^= 1
        queue = self.queues[self.turn] if self.queues[self.turn] else self.queues[1 - self.turn]
        node = queue.pop()
        if node.state in self.closed:
            return None
        self.closed.add(node.state)
        return node

    def is_goal(self, node: Node) -> bool:
        return self.problem.holds(node.state)

    def evaluate(self, node: Node) -> Estimate | None:
        return self.ff(node.state)

    def generate(
        self, parent: Node, estimate: Estimate, step: int, state: Numbers, cost: int
    ) -> None:
        if state in self.closed:
            return
        node = Node(state, (*parent.plan, step), parent.g + cost, estimate.h)
        priority, count = self.priority(node.g, estimate.h), next(self.counter)
        if step in estimate.helpful:
            self.queues[1].push(priority, count, node)
        self.queues[0].push(priority, count, node)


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
        for i, state, cost in problem.numbered.successors(node.state):
            strategy.generate(node, estimate, i, state, cost)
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
    p = Problem(state, goal, models, fluent)
    if not p.possible:
        return Outcome(Status.NO_PLAN)
    return best_first(p, STRATEGIES[strategy](p, FF(p)), max_depth, node_limit)
