"""One search problem over shared groundings: the universe of a world's static facts, the
grounding of each state in it, and a state, a goal and those steps as a `Problem`.

States of one world with the same static facts share one `Universe` (the models grounded
over the static facts and every fluent reached so far); the grounding of a state is the part
of the universe reachable from its fluents, its steps in the order of their models and
bindings (never the universe's, which depends on the states it grew from), and states that
reach the same part share one `Grounding` (each decision of a task run, each step
retrospective learning explains), with what is worked out from it once: its index, its
relaxations for the FF estimate."""

from __future__ import annotations

import threading
from array import array
from collections import OrderedDict
from collections.abc import Iterable, Sequence
from dataclasses import replace

from teachable.reasoning.models import ActionModel, Step
from teachable.reasoning.search.grounding import (
    Compiled,
    Fluents,
    Grounded,
    Known,
    compile_step,
    fluent_predicates,
    ground_all,
    split,
)
from teachable.reasoning.search.numbered import Grounding, Numbers, numbers
from teachable.world.atoms import WILDCARD, Atom, Literal, State

GROUNDINGS = 16  # the universes kept, the most recently used
PER_UNIVERSE = 64  # the groundings of states each universe keeps, the most recently used
# the starts whose relaxed closure each universe keeps, the first met first out, while they
# hold this many atoms in all (a start of a world of 10,000 things holds thousands)
FIRED_ATOMS = 100_000


def _compiled(
    found: Iterable[Grounded], fluent: frozenset[str], static: State
) -> tuple[list[Grounded], list[Compiled | None]]:
    grounded = list(found)
    return grounded, [compile_step(g[2], fluent, static) for g in grounded]


def _ranks(models: Sequence[ActionModel], grounded: Iterable[Grounded]) -> dict[int, int]:
    """Each grounded step's model's place in `models`, by identity. A universe grown from
    one made with equal models that are other objects (the key of a universe is their
    value) holds those too: they take the place of the model they equal."""
    rank = {id(m): r for r, m in enumerate(models)}
    others = [m for m, _, _ in grounded if id(m) not in rank]
    if others:
        by_value: dict[ActionModel, int] = {}
        for r, m in enumerate(models):
            by_value.setdefault(m, r)
        rank.update((id(m), by_value[m]) for m in others)
    return rank


class Universe:
    """Every step the models can reach from any state with these static facts whose fluents
    lie in `fluents`, a set closed under the relaxed steps: the grounding of one such state
    is the part of it reachable from that state's fluents (deletes and negative
    preconditions ignored, as `ground_all` grounds), so states that differ only in fluents
    share one grounding. Conditional effects are kept where their conditions are reachable."""

    grounded: list[Grounded]
    fluents: State

    def __init__(
        self,
        models: Sequence[ActionModel],
        static: State,
        fluents: State,
        fluent: frozenset[str] | None = None,
        grown: Universe | None = None,
    ) -> None:
        """`grown` is the universe of the same models and static facts that this one grows
        (its fluents lie within `fluents`): its steps are not looked for again."""
        self.fluent = fluent_predicates(models) if fluent is None else fluent
        self.static = static
        before: Known | None = None
        made: dict[int, tuple[Step, Compiled | None]] = {}
        if grown is not None and grown.fluent == self.fluent and grown.static == static:
            before, made = (grown.grounded, static | grown.fluents), grown.made
        self.grounded = ground_all(models, static | fluents, before)
        rank = _ranks(models, self.grounded)
        self.ranked = [(rank[id(m)], tuple(sorted(b.items()))) for m, b, _ in self.grounded]
        # each step compiled over fluents, before its patterns are expanded (by identity:
        # a grown universe keeps the steps it had)
        self.made: dict[int, tuple[Step, Compiled | None]] = {}
        compiled: list[Compiled | None] = []
        for _, _, step in self.grounded:
            kept = made.get(id(step))
            c = kept[1] if kept else compile_step(step, self.fluent, static)
            self.made[id(step)] = step, c
            compiled.append(c)
        reached = set(fluents)
        # The relaxed steps over numbered fluents: an entry is a step (effect -1) or one of
        # its conditional effects (its conditions and the step's preconditions).
        self.ids: dict[Atom, int] = {}
        self.entries: list[tuple[int, int]] = []
        self.unsat0: list[int] = []
        self.adds: list[tuple[int, ...]] = []
        self.effects: list[list[int]] = []  # per step, its entries of conditional effects
        needs: list[list[int]] = []
        self.step_entries: list[int] = []  # the entry of each step itself
        for i, (_, _, step) in enumerate(self.grounded):
            pre = {lit.atom for lit in step.pre if lit.positive} - static
            self.step_entries.append(len(self.entries))
            self._entry(i, -1, pre, step.add, needs)
            reached |= step.add
            mine = []
            for j, (when, c_add, _) in enumerate(step.conditional):
                mine.append(len(self.entries))
                self._entry(i, j, pre | ({lit.atom for lit in when} - static), c_add, needs)
                reached |= c_add
            self.effects.append(mine)
        self.needs = needs
        self.fluents = frozenset(a for a in reached if a.pred in self.fluent)
        self.within = Fluents(self.fluents)
        self.compiled = [None if c is None else self.within.expand(c) for c in compiled]
        self.groundings: OrderedDict[bytes, Grounding] = OrderedDict()
        # which entries fire from each start met (searches from one state come again: a
        # decision, then learning's explanation of the step before it)
        self.fired: dict[State, tuple[bytes, list[int], bytes]] = {}
        self.fired_atoms = 0

    def _id(self, a: Atom, needs: list[list[int]]) -> int:
        found = self.ids.get(a)
        if found is None:
            found = self.ids[a] = len(self.ids)
            needs.append([])
        return found

    def _entry(
        self, step: int, effect: int, pre: set[Atom], add: Iterable[Atom], needs: list[list[int]]
    ) -> None:
        e = len(self.entries)
        self.entries.append((step, effect))
        ids = {self._id(a, needs) for a in pre}
        for x in ids:
            needs[x].append(e)
        self.unsat0.append(len(ids))
        self.adds.append(tuple(self._id(a, needs) for a in add))

    def _reached(self, start: State) -> bytes:
        """The pass of the relaxed closure from `start` in which each entry fires, plus one
        (0: never; capped at 255): a step fires when its fluent preconditions are reached,
        a conditional effect when its conditions are too, and what fires in one pass is
        reached for the next, as `ground_all` grounds (counters of unmet preconditions,
        each atom taken once)."""
        ids, needs, adds = self.ids, self.needs, self.adds
        unsat = self.unsat0[:]
        fired = bytearray(len(self.entries))
        done = bytearray(len(ids))
        ready = [e for e, n in enumerate(unsat) if n == 0]
        for a in start:
            x = ids.get(a)
            if x is not None and not done[x]:
                done[x] = 1
                for e in needs[x]:
                    unsat[e] -= 1
                    if unsat[e] == 0:
                        ready.append(e)
        passed = 1
        while ready:
            reached: list[int] = []
            for e in ready:
                if not fired[e]:
                    fired[e] = passed
                    for x in adds[e]:
                        if not done[x]:
                            done[x] = 1
                            reached.append(x)
            ready = []
            for x in reached:
                for f in needs[x]:
                    unsat[f] -= 1
                    if unsat[f] == 0:
                        ready.append(f)
            passed = min(passed + 1, 255)
        return bytes(fired)

    def ground(self, start: State) -> Grounding:
        """The grounding of the state with these static facts whose fluents are `start`.

        Its steps come in the order of their models, then of their bindings' values: never
        in the universe's own order, which depends on the states it grew from, so the same
        problem gives the same plan whatever was searched before in the process; and not by
        the pass that first reaches them either, which differs between starts that reach
        the same steps (they share one grounding, its relaxations and kept searches)."""
        kept = self.fired.get(start)
        if kept is None:
            fired = self._reached(start)
            entries = self.step_entries
            reached = [i for i, e in enumerate(entries) if fired[e]]
            reached.sort(key=self.ranked.__getitem__)
            key = fired.translate(_REACHED) + array("I", reached).tobytes()
            kept = self.fired[start] = (fired, reached, key)
            self.fired_atoms += len(start)
            while self.fired_atoms > FIRED_ATOMS and len(self.fired) > 1:
                self.fired_atoms -= len(next(iter(self.fired)))
                del self.fired[next(iter(self.fired))]
        fired, reached, key = kept
        found = self.groundings.get(key)
        if found is not None:
            self.groundings.move_to_end(key)
            return found
        grounded: list[Grounded] = []
        steps: list[Compiled] = []
        for i in reached:
            g, c = self.grounded[i], self.compiled[i]
            mine = self.effects[i]
            if not all(fired[e] for e in mine):
                kept_effects = (e for e, k in zip(g[2].conditional, mine, strict=True) if fired[k])
                g = (g[0], g[1], replace(g[2], conditional=tuple(kept_effects)))
                c = compile_step(g[2], self.fluent, self.static)
                c = None if c is None else self.within.expand(c)
            if c is not None:
                grounded.append(g)
                steps.append(c)
        found = Grounding(self.fluent, self.static, grounded, steps, self.within)
        self.groundings[key] = found
        while len(self.groundings) > PER_UNIVERSE:
            self.groundings.popitem(last=False)
        return found


_REACHED = bytes([0, *[1] * 255])  # a pass number to whether the entry fires at all


_universes: OrderedDict[tuple[tuple[ActionModel, ...], State], Universe] = OrderedDict()
_lock = threading.Lock()


def forget_groundings() -> None:
    """Drop every kept grounding (a benchmark times a search with its grounding)."""
    with _lock:
        _universes.clear()


def _shareable(models: Sequence[ActionModel]) -> bool:
    """Whether the models' groundings can be shared: a negative condition of a conditional
    effect would hold over a small reachable set and not over a larger one, and a wildcard
    in a positive condition matches no one atom."""
    conditions = [
        lit for m in models for lit in (*m.pre, *(c for e in m.conditional for c in e.when))
    ]
    negative_when = any(not c.positive for m in models for e in m.conditional for c in e.when)
    return not negative_when and not any(
        lit.positive and WILDCARD in lit.atom.args for lit in conditions
    )


def grounding(
    state: State, models: Sequence[ActionModel], fluent: frozenset[str] | None = None
) -> Grounding:
    """The grounding of the models over the state, from the universe of its static facts
    (made once, grown when a state has fluents it never reached). `fluent` names the
    predicates that are not static (by default, those the models change)."""
    usable = tuple(models)
    fluent = fluent_predicates(usable) if fluent is None else fluent
    static = frozenset(a for a in state if a.pred not in fluent)
    start = state - static
    if not _shareable(usable):
        grounded, compiled = _compiled(ground_all(usable, state), fluent, static)
        pairs = [(g, c) for g, c in zip(grounded, compiled, strict=True) if c is not None]
        # every fluent a state can hold: the start's and what some step adds
        reach = set(start).union(*(c.add for _, c in pairs))
        reach.update(*(e.add for _, c in pairs for e in c.effects))
        within = Fluents(frozenset(reach))
        steps = [within.expand(c) for _, c in pairs]
        return Grounding(fluent, static, [g for g, _ in pairs], steps, within)
    key = (usable, static)
    with _lock:  # agents of the web server may search in several threads
        universe = _universes.get(key)
        if universe is None or not start <= universe.fluents:
            fluents = start | universe.fluents if universe is not None else start
            universe = Universe(usable, static, fluents, fluent, universe)
        _universes[key] = universe
        _universes.move_to_end(key)
        while len(_universes) > GROUNDINGS:
            _universes.popitem(last=False)
        return universe.ground(start)


class Problem:
    """A state, a goal and the ground steps over it, compiled to fluent sets; the search's
    states are the numbers of their fluents (`numbered`). `possible` is False when a static
    goal literal is false: no plan can change it."""

    def __init__(
        self,
        state: State,
        goal: Sequence[Literal],
        models: Sequence[ActionModel],
        fluent: frozenset[str] | None = None,
    ) -> None:
        g = self.grounding = grounding(state, models, fluent)
        self.goal = tuple(goal)
        self.static = g.static
        ids = g.within.ids
        self.start: Numbers = numbers(state - g.static, ids)
        self.grounded, self.steps = g.grounded, g.steps
        self.numbered = g.numbered
        parts = split(goal, g.fluent, self.static)
        self.possible = parts is not None
        self.goal_pos, goal_neg, patterns = parts or (frozenset(), frozenset(), ())
        # a goal atom no state can hold is given a number no state has
        unheld = (a for a in self.goal_pos if a not in ids)
        self.goal_ids = {a: ids[a] for a in self.goal_pos if a in ids}
        self.goal_ids.update((a, -1 - k) for k, a in enumerate(unheld))
        self.positive: Numbers = frozenset(self.goal_ids.values())
        self.negative: Numbers = numbers(goal_neg, ids)
        # each negative pattern as the numbers of the atoms it matches
        self.matched = tuple(numbers(g.within.matching((p,)), ids) for p in patterns)

    def holds(self, s: Numbers) -> bool:
        return (
            self.positive <= s
            and self.negative.isdisjoint(s)
            and all(m.isdisjoint(s) for m in self.matched)
        )

    def negative_unmet(self, s: Numbers) -> int:
        """How many negative goal literals `s` violates (a relaxed plan cannot fix those)."""
        return len(self.negative & s) + sum(1 for m in self.matched if not m.isdisjoint(s))

    def plan(self, indices: Iterable[int]) -> tuple[Grounded, ...]:
        return tuple(self.grounded[i] for i in indices)
