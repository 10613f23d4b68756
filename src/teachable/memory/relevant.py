"""The learned tasks' models as a library asks for them (reasoning/library.py, `Learned`):
the model of one call, and the models that can serve a goal, found through the memory's
index of what each task changes and reads (memory/index.py) before any TCN is decoded.

What a search is given for a goal is what it would keep of every model: the models
`relevant_models` chooses from them, in their order, with the first of models alike but for
their names (as `ModelLibrary.planning` keeps it); and, for each predicate that only other
models change, one of those (a witness), so that what the search counts as changing (its
fluents) is what it was. A witness changes nothing the goal or a chosen model reads, so it
is never chosen, and the search finds what it found over every model."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import cast

from teachable.memory.index import Shape
from teachable.memory.learned import LearnedTasks
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import ActionModel
from teachable.tasks.tcn import TCN
from teachable.world.atoms import Literal

Place = tuple[int, str, str]  # where a task comes in the order of the learned tasks
Parts = tuple[frozenset[str], frozenset[str]]  # what a model changes, and what it reads
Given = tuple[list[ActionModel], list[Parts], list[ActionModel]]


class LearnedModels:
    """The models of the learned tasks of one memory, made as they are asked for."""

    def __init__(self, tcns: LearnedTasks, model: Callable[[TCN], ActionModel | None]) -> None:
        self.tcns = tcns
        self.make = model
        self.indexed = tcns.memory is not None and tcns.memory.indexed
        self._every: list[ActionModel] | None = None
        self._made: dict[str, ActionModel | None] = {}
        self._by_signature: dict[object, ActionModel | None] = {}
        self._unindexed: list[tuple[Place, ActionModel]] | None = None

    def _model(self, tcn: TCN) -> ActionModel | None:
        if tcn.key not in self._made:
            self._made[tcn.key] = self.make(tcn)
        return self._made[tcn.key]

    def every(self, exclude: frozenset[object]) -> tuple[ActionModel, ...]:
        """Every model, in the order of the tasks."""
        if self._every is None:
            self._every = self.tcns.models(self.make)
        return tuple(m for m in self._every if m.signature not in exclude)

    def model(self, signature: object, exclude: frozenset[object]) -> ActionModel | None:
        """The first model with this signature, as the library's list of them has it."""
        if signature in exclude or not isinstance(signature, tuple) or not signature:
            return None
        if signature not in self._by_signature:
            named = (self._model(t) for t in self.tcns.named(str(signature[0])))
            found = next((m for m in named if m is not None and m.signature == signature), None)
            self._by_signature[signature] = found
        return self._by_signature[signature]

    def deleted(self, exclude: frozenset[object]) -> frozenset[str] | None:
        """The predicates some model deletes; None when the memory is not indexed."""
        if not self.indexed or self.tcns.memory is None:
            return None
        out = {a.pred for _, m in self._loose(exclude) for a in m.delete}
        for pred in self.tcns.changed():
            if pred not in out and any(
                pred in s.deletes and self._first(s, exclude) for s in self._shapes(pred)
            ):
                out.add(pred)
        return frozenset(out)

    def serving(
        self, goal: Sequence[Literal], given: Sequence[ActionModel], exclude: frozenset[object]
    ) -> tuple[ActionModel, ...] | None:
        """What a search for the goal is given (see the module text), the given models
        first; None when the memory is not indexed (every model is then searched with)."""
        if not self.indexed or self.tcns.memory is None:
            return None
        from teachable.reasoning.search.grounding import fluent_predicates, read_predicates

        needed = {lit.atom.pred for lit in goal}
        prims, prim_parts, prim_planning = self._given(given)
        loose = [(p, m) for p, m in self._loose(exclude) if m.has_effects]
        loose_parts = [(fluent_predicates((m,)), frozenset(read_predicates(m))) for _, m in loose]
        chosen_prims: set[int] = set()
        chosen_loose: set[int] = set()
        firsts: dict[str, tuple[Place, ActionModel] | None] = {}
        asked: set[str] = set()
        grew = True
        while grew:
            grew = False
            for chosen, parts in ((chosen_prims, prim_parts), (chosen_loose, loose_parts)):
                for i, (changes, reads) in enumerate(parts):
                    if i not in chosen and not needed.isdisjoint(changes):
                        chosen.add(i)
                        needed |= reads
                        grew = True
            new = sorted(needed - asked)
            asked |= needed
            for shape in (s for ss in self.tcns.shapes_changing(new).values() for s in ss):
                if shape.digest in firsts:
                    continue
                first = firsts[shape.digest] = self._first(shape, exclude)
                if first is not None:  # a shape no task has (but excluded ones) reads nothing
                    needed |= shape.reads
                    grew = True
        learned = [loose[i] for i in sorted(chosen_loose)]
        learned += [first for first in firsts.values() if first is not None]
        learned.sort(key=lambda pm: pm[0])
        chosen = {id(prims[i]) for i in chosen_prims}
        kept = [m for m in prim_planning if id(m) in chosen]
        if learned:  # as `ModelLibrary.planning` keeps them: the first of those alike
            seen = {m.nameless() for m in kept}
            for _, m in learned:
                nameless = m.nameless()
                if nameless not in seen:
                    seen.add(nameless)
                    kept.append(m)
        covered = set(fluent_predicates(kept))
        witnesses = []
        for m, (changes, _) in zip(
            (*prims, *(m for _, m in loose)), (*prim_parts, *loose_parts), strict=True
        ):
            if not changes <= covered:
                witnesses.append(m)
                covered |= changes
        for pred in self.tcns.changed():
            for shape in self._shapes(pred) if pred not in covered else ():
                first = self._first(shape, exclude)
                if first is not None:
                    witnesses.append(first[1])
                    covered |= shape.changes
                    break
        return (*kept, *witnesses)

    def _given(self, given: Sequence[ActionModel]) -> Given:
        """The given models that change something, what each changes and reads, and those
        of them `ModelLibrary.planning` keeps: made once for the same models."""
        key = ("given", id(given))
        found = self.tcns._index.get(key)
        if found is None or cast(tuple[object, Given], found)[0] is not given:
            from teachable.reasoning.search.grounding import fluent_predicates, read_predicates

            prims = [m for m in given if m.has_effects]
            parts = [(fluent_predicates((m,)), frozenset(read_predicates(m))) for m in prims]
            planning = list(ModelLibrary(tuple(given)).planning)
            found = self.tcns._index[key] = (given, (prims, parts, planning))
        return cast(tuple[object, Given], found)[1]

    def _shapes(self, pred: str) -> list[Shape]:
        return self.tcns.shapes_changing((pred,))[pred]

    def _first(self, shape: Shape, exclude: frozenset[object]) -> tuple[Place, ActionModel] | None:
        """The model of the first task of the shape that has one and is not excluded."""
        for place, tcn in self.tcns.of_shape(shape.digest):
            made = self._model(tcn)
            if made is not None and made.signature not in exclude:
                return place, made
        return None

    def _loose(self, exclude: frozenset[object]) -> list[tuple[Place, ActionModel]]:
        """The models of the tasks the index does not say, with their places."""
        if self._unindexed is None:
            self._unindexed = [
                (place, made)
                for place, tcn in self.tcns.unindexed()
                if (made := self._model(tcn)) is not None
            ]
        return [(p, m) for p, m in self._unindexed if m.signature not in exclude]
