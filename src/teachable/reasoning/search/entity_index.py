"""What relevance reads of a state, by entity, made once for the shared part of the states.

Before a search over a world of 10,000 things runs over the few that matter, relevance asks
the state for its entities, the entities of each one-argument predicate, the neighbours of
an entity (what a relation joins it to) and the atoms over a set of entities. Looking at
every atom for each cost more than the search itself. The beliefs are layered
(`teachable.world.layered`): the world's static facts, the same object for every belief of
the world, and a few dozen atoms of their own. So these are kept for the static facts, made
once, and the few atoms of each state are added to them as they are asked; a state that is
not layered is indexed whole, as it was looked at whole before."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

from teachable.world.atoms import Atom, State
from teachable.world.entities import SELF
from teachable.world.layered import ByIdentity, parts


class _Index:
    """The atoms of a set of atoms by entity, and what is read of them."""

    def __init__(self, atoms: Iterable[Atom]) -> None:
        self.unary: dict[str, set[str]] = defaultdict(set)
        self.neighbours: dict[str, set[str]] = defaultdict(set)
        self.about: dict[str, list[Atom]] = defaultdict(list)
        self.nullary: list[Atom] = []
        for a in atoms:
            args = a.args
            if len(args) == 1:
                self.unary[a.pred].add(args[0])
            elif len(args) > 1:
                for x in args:
                    self.neighbours[x].update(args)
            if not args:
                self.nullary.append(a)
            for x in set(args):
                self.about[x].append(a)
        self.entities = frozenset(self.about)
        self.selfish = frozenset(x for a in self.about.get(SELF, ()) for x in a.args)


_of_base: ByIdentity[State, _Index] = ByIdentity(_Index)  # the index of a base, made once


_EMPTY = _Index(())


def _union(base: set[str] | None, own: set[str] | None) -> set[str] | frozenset[str]:
    """Both sets (one of them itself when the other is empty: never to be changed)."""
    if base is None or own is None:
        return base or own or frozenset()
    return base | own


class EntityIndex:
    """A state's atoms by entity: those of its base, made once and shared, and its own."""

    def __init__(self, state: State) -> None:
        self.state = state
        base, extra = parts(state)
        self._base = _of_base(base) if base else _EMPTY
        self._own = _Index(extra)
        self._unary: dict[str, set[str] | frozenset[str]] = {}

    def entities(self) -> set[str]:
        """Every entity an atom of the state names."""
        return set(self._base.entities | self._own.entities)

    def count(self) -> int:
        """How many entities the state names: `len(entities())`, without making the set
        (10,000 entities in a large world, for a search that asks only how many)."""
        return len(self._base.entities) + len(self._own.entities - self._base.entities)

    def unary(self, pred: str) -> set[str] | frozenset[str]:
        """The entities of which the one-argument predicate holds (not to be changed)."""
        known = self._unary.get(pred)
        if known is None:
            known = _union(self._base.unary.get(pred), self._own.unary.get(pred))
            self._unary[pred] = known
        return known

    def neighbours(self, x: str) -> set[str] | frozenset[str]:
        """The entities some atom of two or more arguments joins x to (x among them)."""
        return _union(self._base.neighbours.get(x), self._own.neighbours.get(x))

    def selfish(self) -> frozenset[str]:
        """The entities of the atoms that name the robot itself."""
        return self._base.selfish | self._own.selfish

    def restrict(self, keep: set[str] | frozenset[str]) -> State:
        """The atoms whose arguments are all among `keep`."""
        out = {
            a
            for index in (self._base, self._own)
            for x in keep
            for a in index.about.get(x, ())
            if all(y in keep for y in a.args)
        }
        out.update(self._base.nullary, self._own.nullary)
        return frozenset(out)


entity_index: ByIdentity[State, EntityIndex] = ByIdentity(EntityIndex, size=1)
"""The state's index, the same one again while the same state is asked of (a search asks
for its entities, its relevance, its rings and its subsets)."""
