"""The FF heuristic: the length of a relaxed plan (deletes ignored) from a state to the goal.

Both strategies of the best-first search order states by it, and the greedy one also takes
its helpful actions (the steps of the relaxed plan applicable now) as preferred operators.
It works on integer-indexed relaxed actions with precomputed precondition counters, since it
runs once for every state the search evaluates."""

from __future__ import annotations

import heapq
import threading
from bisect import bisect_left
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from itertools import chain, repeat
from weakref import WeakKeyDictionary

from teachable.reasoning.search.grounding import Compiled
from teachable.reasoning.search.numbered import Grounding, Numbers
from teachable.reasoning.search.problem import Problem
from teachable.world.atoms import Atom, Literal


@dataclass(frozen=True, slots=True)
class Estimate:
    """A state's distance to the goal by the relaxed plan, and the helpful actions: the
    indices of the problem's steps in that plan that are applicable now."""

    h: int
    helpful: frozenset[int]


class Relaxation:
    """The relaxed problem (no deletes) over compiled steps, for the FF heuristic. Each
    conditional effect becomes a relaxed action of its own; `owner` maps a relaxed action
    back to its step (for preferred operators). Its atoms are numbered once, the goal's
    first, and `table` turns a state's numbers (`numbered`) into these; the atoms of no
    relaxed action share one last number, `unread`, that nothing needs."""

    def __init__(
        self,
        steps: Sequence[Compiled],
        goal: Iterable[Atom],
        ids: Mapping[Atom, int],
        goal_ids: Mapping[Atom, int],
    ) -> None:
        self.ids: dict[Atom, int] = {}
        self.pre: list[tuple[int, ...]] = []
        self.add: list[tuple[int, ...]] = []
        self.owner: list[int] = []
        for a in goal:
            self._id(a)
        self.goals = len(self.ids)
        for i, st in enumerate(steps):
            pre = frozenset(st.pre_pos)
            self._action(pre, st.add, i)
            for eff in st.effects:
                self._action(pre | eff.pos, eff.add, i)
        n = len(self.ids)
        self.needs: list[list[int]] = [[] for _ in range(n + 1)]
        for i, p in enumerate(self.pre):
            for x in p:
                self.needs[x].append(i)
        self.free = [i for i, p in enumerate(self.pre) if not p]
        self.widest = max(1, *map(len, self.pre)) if self.pre else 1
        self.start: dict[int, tuple[list[int], list[int]]] = {}  # by unit (see `explore`)
        found = ((ids.get(a), x) for a, x in self.ids.items())
        self.table = {number: x for number, x in found if number is not None}
        self.unread = n
        self.goal_table = {goal_ids[a]: x for a, x in self.ids.items() if x < self.goals}
        self.known: dict[Numbers, Estimate | None] = {}  # the estimates made, by state

    def _id(self, a: Atom) -> int:
        found = self.ids.get(a)
        if found is None:
            found = self.ids[a] = len(self.ids)
        return found

    def _action(self, pre: Iterable[Atom], add: Iterable[Atom], owner: int) -> None:
        self.pre.append(tuple(self._id(a) for a in pre))
        self.add.append(tuple(self._id(a) for a in add))
        self.owner.append(owner)

    def estimate(
        self, now: Iterable[int], missing: list[int], negative_unmet: int
    ) -> Estimate | None:
        """Length of a relaxed plan from the atoms `now` to the `missing` goal atoms (in
        this relaxation's numbers) and the steps of it applicable now (the helpful
        actions), or None when the goal is unreachable even relaxed."""
        if not missing:
            return Estimate(negative_unmet, frozenset())
        now = list(now)
        unit = _UNIT
        explored = self.explore(now, missing, unit)
        while explored is _TOO_LARGE:
            unit <<= 32
            explored = self.explore(now, missing, unit)
        if explored is None:
            return None
        cost, achiever, ready = explored
        # The relaxed plan: the achievers of the missing atoms, then those of the atoms
        # their preconditions need and that do not hold now, and so on, a layer at a time
        # (set operations, in C); the helpful actions are those of it applicable now.
        pre, at = self.pre, cost.__getitem__
        chosen: set[int] = set()
        seen = set(missing)
        layer: Iterable[int] = missing
        while True:
            actions = set(map(achiever.__getitem__, layer))
            actions -= chosen
            if not actions:
                break
            chosen |= actions
            needed = set(chain.from_iterable(map(pre.__getitem__, actions)))
            needed -= seen
            seen |= needed
            layer = list(filter(at, needed))
        helpful = frozenset(map(self.owner.__getitem__, chosen.intersection(ready)))
        return Estimate(len(chosen) + negative_unmet, helpful)

    def explore(self, now: list[int], missing: list[int], unit: int) -> Explored:
        """The h_add cost of each atom and its achiever, the first relaxed action to reach
        that cost, as far as the missing atoms, and the actions applicable now; None when a
        missing atom cannot be reached.

        Atoms are taken in the order (cost, number) and the actions that need one in their
        order, as a priority queue of (cost, atom, action) would take them; costs only grow
        as atoms are taken, so each cost is a bucket, complete when it is reached. An
        action's count of unmet preconditions and the sum of their costs are one number,
        `pending` (unmet * unit + sum), small enough for Python's fast integers; a cost so
        large that a sum could reach the unit gives _TOO_LARGE, to explore again with a
        larger one."""
        if unit not in self.start:
            # every atom unreached but the last, the number of those no relaxed action reads
            unknown = [unit] * (len(self.needs) - 1) + [0]
            self.start[unit] = [len(p) * unit for p in self.pre], unknown
        pending0, unknown = self.start[unit]
        needs, add = self.needs, self.add
        pending = pending0[:]
        cost = unknown[:]
        achiever = [-1] * len(cost)
        ready = list(self.free)
        for x in now:
            cost[x] = 0
        for x in now:
            for i in needs[x]:
                p = pending[i] - unit
                pending[i] = p
                if not p:
                    ready.append(i)
        ready.sort()
        bucket: list[int] = []
        for i in ready:
            for e in add[i]:
                if cost[e] > 1:
                    cost[e] = 1
                    achiever[e] = i
                    bucket.append(e)
        buckets = {1: bucket}
        order = [1]  # the costs that have a bucket, as a heap
        left, goals, ceiling = len(missing), self.goals, unit // self.widest
        while left and order:
            c = heapq.heappop(order)
            taken = buckets.pop(c)
            taken.sort()
            # The goal atoms come first (they are numbered first). When the bucket holds
            # every goal atom still missing, the costs and achievers the relaxed plan reads
            # are all known: atoms of lower cost were taken, and what this bucket's atoms
            # would reach costs more.
            left -= sum(1 for x in taken[: bisect_left(taken, goals)] if cost[x] == c)
            if not left:
                break
            step = c - unit
            for x in taken:
                if cost[x] != c:
                    continue  # reached more cheaply since
                for i in needs[x]:
                    p = pending[i] + step
                    pending[i] = p
                    if p < unit:  # every precondition reached: p is the sum of their costs
                        nc = p + 1
                        for e in add[i]:
                            if nc < cost[e]:
                                cost[e] = nc
                                achiever[e] = i
                                if nc in buckets:
                                    buckets[nc].append(e)
                                elif nc >= ceiling:
                                    return _TOO_LARGE
                                else:
                                    buckets[nc] = [e]
                                    heapq.heappush(order, nc)
        return None if left else (cost, achiever, ready)


_UNIT = 1 << 20  # one unmet precondition in `pending`, while the costs stay below it
_TOO_LARGE: tuple[list[int], list[int], list[int]] = ([], [], [])
Explored = tuple[list[int], list[int], list[int]] | None


KNOWN = 20_000  # estimates kept per relaxation before they are dropped
_relaxations: WeakKeyDictionary[Grounding, dict[tuple[Literal, ...], Relaxation]]
_relaxations = WeakKeyDictionary()
_lock = threading.Lock()


class FF:
    """The FF heuristic of one problem: `ff(state)` is the state's Estimate, or None when
    the goal cannot be reached from it even with deletes ignored. The relaxation of a goal
    over a grounding is made once, for every search that shares both."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        with _lock:
            kept = _relaxations.setdefault(problem.grounding, {})
            relaxed = kept.get(problem.goal)
            if relaxed is None:
                relaxed = kept[problem.goal] = Relaxation(
                    problem.steps,
                    problem.goal_pos,
                    problem.grounding.within.ids,
                    problem.goal_ids,
                )
        self.relaxed = relaxed
        self.positive = problem.positive
        self.negative = bool(problem.negative or problem.matched)

    def __call__(self, s: Numbers) -> Estimate | None:
        r = self.relaxed
        known = r.known  # estimates are kept: searches to one goal meet states again
        if s in known:
            return known[s]
        missing = list(map(r.goal_table.__getitem__, self.positive - s))
        unmet = self.problem.negative_unmet(s) if self.negative else 0
        found = known[s] = r.estimate(map(r.table.get, s, repeat(r.unread)), missing, unmet)
        if len(known) > KNOWN:
            known.clear()
        return found
