"""The FF heuristic: the length of a relaxed plan (deletes ignored) from a state to the goal.

Both strategies of the best-first search order states by it, and the greedy one also takes
its helpful actions (the steps of the relaxed plan applicable now) as preferred operators.
It works on integer-indexed relaxed actions with precomputed precondition counters, since it
runs once for every state the search evaluates."""

from __future__ import annotations

import heapq
import threading
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from weakref import WeakKeyDictionary

from teachable.reasoning.search.grounding import Compiled, Grounding
from teachable.reasoning.search.problem import Problem
from teachable.world.atoms import Atom, Literal, State


@dataclass(frozen=True, slots=True)
class Estimate:
    """A state's distance to the goal by the relaxed plan, and the helpful actions: the
    indices of the problem's steps in that plan that are applicable now."""

    h: int
    helpful: frozenset[int]


class Relaxation:
    """The relaxed problem (no deletes) over compiled steps, for the FF heuristic. Each
    conditional effect becomes a relaxed action of its own; `owner` maps a relaxed action
    back to its step (for preferred operators). Atoms are numbered once, so that the
    exploration run for every state hashes integers, not atoms."""

    def __init__(self, steps: Sequence[Compiled], goal: Iterable[Atom]) -> None:
        self.ids: dict[Atom, int] = {}
        self.pre: list[tuple[int, ...]] = []
        self.add: list[tuple[int, ...]] = []
        self.owner: list[int] = []
        for a in goal:
            self._id(a)
        for i, st in enumerate(steps):
            pre = frozenset(st.pre_pos)
            self._action(pre, st.add, i)
            for eff in st.effects:
                self._action(pre | eff.pos, eff.add, i)
        self.needs: list[list[int]] = [[] for _ in self.ids]
        for i, p in enumerate(self.pre):
            for x in p:
                self.needs[x].append(i)
        self.unsat0 = [len(p) for p in self.pre]
        self.free = [i for i, n in enumerate(self.unsat0) if n == 0]
        self.known: dict[State, Estimate | None] = {}  # the estimates made, by state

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
        self, state: State, positive: frozenset[Atom], negative_unmet: int
    ) -> Estimate | None:
        """Length of a relaxed plan to the goal and the steps of it applicable now (the
        helpful actions), or None when the goal is unreachable even relaxed."""
        missing = positive - state
        if not missing:
            return Estimate(negative_unmet, frozenset())
        ids = self.ids
        now = [ids[a] for a in state if a in ids]
        infinite = 1 << 60
        cost = [infinite] * len(ids)
        for x in now:
            cost[x] = 0
        achiever = [-1] * len(ids)
        unsat = self.unsat0[:]
        pre_cost = [0] * len(self.pre)
        needs, add = self.needs, self.add
        heap: list[tuple[int, int, int]] = []
        for i in self.free:
            for e in add[i]:
                if cost[e]:
                    heap.append((1, e, i))
        for x in now:
            for i in needs[x]:
                unsat[i] -= 1
                if unsat[i] == 0:
                    for e in add[i]:
                        if cost[e]:
                            heap.append((1, e, i))
        heapq.heapify(heap)
        remaining = {ids[a] for a in missing}
        done = [False] * len(ids)
        for x in now:
            done[x] = True
        pop, push = heapq.heappop, heapq.heappush
        while heap and remaining:
            c, x, by = pop(heap)
            if done[x]:
                continue
            done[x] = True
            cost[x] = c
            achiever[x] = by
            remaining.discard(x)
            for i in needs[x]:
                unsat[i] -= 1
                pre_cost[i] += c
                if unsat[i] == 0:
                    nc = pre_cost[i] + 1
                    for e in add[i]:
                        if not done[e] and nc < cost[e]:
                            cost[e] = nc
                            push(heap, (nc, e, i))
        if remaining:
            return None
        chosen: set[int] = set()
        agenda = [ids[a] for a in missing]
        seen: set[int] = set()
        while agenda:
            x = agenda.pop()
            if x in seen or cost[x] == 0:
                continue
            seen.add(x)
            i = achiever[x]
            if i not in chosen:
                chosen.add(i)
                agenda.extend(self.pre[i])
        helpful = frozenset(self.owner[i] for i in chosen if all(cost[x] == 0 for x in self.pre[i]))
        return Estimate(len(chosen) + negative_unmet, helpful)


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
                relaxed = kept[problem.goal] = Relaxation(problem.steps, problem.goal_pos)
        self.relaxed = relaxed

    def __call__(self, s: State) -> Estimate | None:
        known = self.relaxed.known  # estimates are kept: searches to one goal meet states again
        if s in known:
            return known[s]
        p = self.problem
        found = known[s] = self.relaxed.estimate(s, p.goal_pos, p.negative_unmet(s))
        if len(known) > KNOWN:
            known.clear()
        return found
