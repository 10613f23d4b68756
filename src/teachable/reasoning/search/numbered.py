"""Steps over numbered fluents: the states a search holds are sets of small integers.

A search hashes, compares and combines its states many thousands of times. Atoms are
dataclasses whose hash and equality run Python code; integers are hashed and compared in C.
So the fluents the states of a grounding can hold are numbered once (`Fluents.ids`), every
state of a search is a frozenset of those numbers, and each ground step is compiled once
more, to sets of numbers, with an index that finds the steps applicable in a state by their
rarest precondition. The atoms come back only in the plan, which is of grounded steps."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from itertools import chain, repeat
from typing import cast

from teachable.reasoning.search.grounding import Compiled, Fluents, Grounded
from teachable.world.atoms import Atom, State

Numbers = frozenset[int]  # a state of a search: the numbers of the fluents that hold


def numbers(atoms: Iterable[Atom], ids: Mapping[Atom, int]) -> Numbers:
    """The numbers of the atoms that have one (an atom without one is in no state)."""
    found: set[int | None] = set(map(ids.get, atoms))
    found.discard(None)
    return frozenset(cast("set[int]", found))


@dataclass(frozen=True, slots=True)
class NumberedEffect:
    """A conditional effect over numbers: fires when `pos` hold and none of `neg` does."""

    pos: Numbers
    neg: Numbers
    add: Numbers
    delete: Numbers


@dataclass(frozen=True, slots=True)
class NumberedStep:
    """A compiled step over numbers, its patterns already expanded to the atoms they match."""

    pre: Numbers
    neg: Numbers
    add: Numbers
    delete: Numbers
    effects: tuple[NumberedEffect, ...]
    cost: int

    def apply(self, s: Numbers) -> Numbers:
        add, delete = self.add, self.delete
        for eff in self.effects:
            if eff.pos <= s and eff.neg.isdisjoint(s):
                add = add | eff.add
                delete = delete | eff.delete
        return (s - delete) | add


def _step(c: Compiled, ids: Mapping[Atom, int]) -> NumberedStep | None:
    """The step over numbers; None when it needs an atom no state holds (never applicable).
    What it adds is always numbered: the numbering covers every atom a state can reach."""
    pre = numbers(c.pre_pos, ids)
    if len(pre) < len(c.pre_pos):
        return None
    effects = tuple(
        NumberedEffect(pos, numbers(e.neg, ids), _all(e.add, ids), numbers(e.delete, ids))
        for e in c.effects
        if len(pos := numbers(e.pos, ids)) == len(e.pos)
    )
    return NumberedStep(
        pre,
        numbers(c.pre_neg, ids),
        _all(c.add, ids),
        numbers(c.delete, ids),
        effects,
        c.cost,
    )


def _all(atoms: Iterable[Atom], ids: Mapping[Atom, int]) -> Numbers:
    return frozenset(map(ids.__getitem__, atoms))


class NumberedSteps:
    """The steps of a grounding over numbers (index for index: a step that can never be
    applied is None), and the index of each applicable-step test: a step is listed under
    the precondition fewest steps share, so a state's atoms name few candidates."""

    def __init__(self, steps: Sequence[Compiled], ids: Mapping[Atom, int]) -> None:
        self.steps = [_step(c, ids) for c in steps]
        usable = [(i, st) for i, st in enumerate(self.steps) if st is not None]
        shared = Counter(x for _, st in usable for x in st.pre)
        keyed: dict[int, list[int]] = {}
        self.unkeyed: list[int] = []
        for i, st in usable:
            if st.pre:
                keyed.setdefault(min(st.pre, key=lambda x: (shared[x], x)), []).append(i)
            else:
                self.unkeyed.append(i)
        self.keyed: dict[int, tuple[int, ...]] = {x: tuple(k) for x, k in keyed.items()}
        empty: Numbers = frozenset()
        self.pre = [empty if st is None else st.pre for st in self.steps]
        self.neg = [empty if st is None else st.neg for st in self.steps]
        self.add = [empty if st is None else st.add for st in self.steps]
        self.delete = [empty if st is None else st.delete for st in self.steps]
        self.cost = [0 if st is None else st.cost for st in self.steps]
        self.conditional = [st is not None and bool(st.effects) for st in self.steps]

    def candidates(self, s: Numbers) -> list[int]:
        """The steps indexed under an atom of `s` (or under none), in the order of the
        steps: every step applicable in `s` is among them."""
        found = [*self.unkeyed, *chain.from_iterable(map(self.keyed.get, s, repeat(())))]
        found.sort()
        return found

    def applicable(self, s: Numbers) -> list[int]:
        """The steps whose preconditions hold in `s`, in the order of the steps."""
        pre, neg = self.pre, self.neg
        return [
            i for i in self.candidates(s) if pre[i] <= s and (not neg[i] or neg[i].isdisjoint(s))
        ]

    def successors(self, s: Numbers) -> list[tuple[int, Numbers, int]]:
        """Each applicable step, the state it leads to and its cost, in the order of the
        steps (one comprehension: it runs for every state the search expands)."""
        pre, neg, add, delete, cost = self.pre, self.neg, self.add, self.delete, self.cost
        conditional, steps = self.conditional, self.steps
        return [
            (i, _applied(steps[i], s) if conditional[i] else (s - delete[i]) | add[i], cost[i])
            for i in self.candidates(s)
            if pre[i] <= s and (not neg[i] or neg[i].isdisjoint(s))
        ]


def _applied(step: NumberedStep | None, s: Numbers) -> Numbers:
    assert step is not None  # an applicable step has a numbered form
    return step.apply(s)


class Grounding:
    """The ground steps of some models over a state, compiled to fluent sets and numbered:
    what every search from that state with those models shares, whatever its goal (and
    every search from a state that reaches the same steps). `within` holds every fluent a
    state of theirs can hold, each with its number."""

    def __init__(
        self,
        fluent: frozenset[str],
        static: State,
        grounded: list[Grounded],
        steps: list[Compiled],
        within: Fluents,
    ) -> None:
        self.fluent, self.static = fluent, static
        self.grounded, self.steps = grounded, steps
        self.within = within
        self.numbered = NumberedSteps(steps, within.ids)
