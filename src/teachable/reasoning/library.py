"""The action models the agent can use now: its primitives' and its learned tasks'.

The learned tasks' models may be kept elsewhere (`Learned`: the memory) and made as they
are asked for: the model of one call, and the models a search for a goal needs, so that a
memory of thousands of learned tasks costs a decision only the tasks that can serve it."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, fields
from functools import cached_property
from typing import Protocol

from teachable.reasoning.match import index_of, match
from teachable.reasoning.models import ActionModel, Step, ground, type_literals
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import TaskCall

_NAMELESS = tuple(f.name for f in fields(ActionModel) if f.name != "name")


class Learned(Protocol):
    """Models kept outside the library, made as it asks (memory/relevant.py); each answer
    is what the same question would get of the list of them all, but the excluded."""

    def every(self, exclude: frozenset[object]) -> tuple[ActionModel, ...]: ...

    def model(self, signature: object, exclude: frozenset[object]) -> ActionModel | None: ...

    def deleted(self, exclude: frozenset[object]) -> frozenset[str] | None: ...

    def serving(
        self, goal: Sequence[Literal], given: Sequence[ActionModel], exclude: frozenset[object]
    ) -> tuple[ActionModel, ...] | None: ...


@dataclass(frozen=True)
class ModelLibrary:
    given: tuple[ActionModel, ...]  # the models held (the primitives', or all of them)
    learned: Learned | None = field(default=None, compare=False)  # and those kept elsewhere
    exclude: frozenset[object] = frozenset()  # the signatures of the learned left out

    @cached_property
    def models(self) -> tuple[ActionModel, ...]:
        """Every model, the given first."""
        if self.learned is None:
            return self.given
        return (*self.given, *self.learned.every(self.exclude))

    @cached_property
    def _by_signature(self) -> dict[object, ActionModel]:
        out: dict[object, ActionModel] = {}
        for m in self.given if self.learned is not None else self.models:
            out.setdefault(m.signature, m)
        return out

    @cached_property
    def _undone(self) -> frozenset[str]:
        """The predicates some model deletes: the states an act can be for."""
        given = frozenset(a.pred for m in self.given for a in m.delete)
        learned = self.learned.deleted(self.exclude) if self.learned is not None else frozenset()
        if learned is None:
            return frozenset(a.pred for m in self.models for a in m.delete)
        return given | learned

    @cached_property
    def planning(self) -> tuple[ActionModel, ...]:
        """The models to search with: those that change something, and of models that differ
        only in their names (learned tasks that do the same thing, from the same
        preconditions) only the first, since a plan with one of them is a plan with any."""
        seen: set[ActionModel] = set()
        alike: set[tuple[int, ...]] = set()  # models made from one by renaming share its parts
        out = []
        for m in self.models:
            parts = tuple(id(getattr(m, f)) for f in _NAMELESS)
            if parts in alike:
                continue  # the same parts as a model before it: equal to it but for the name
            alike.add(parts)
            nameless = m.nameless()
            if m.has_effects and nameless not in seen:
                seen.add(nameless)
                out.append(m)
        return tuple(out)

    @cached_property
    def _serving(self) -> dict[tuple[Literal, ...], tuple[ActionModel, ...]]:
        return {}

    def planning_for(self, goal: Sequence[Literal]) -> tuple[ActionModel, ...]:
        """The models to search with for this goal: a search over them finds what it finds
        over `planning` (only the learned tasks that can serve the goal are made; see
        memory/relevant.py)."""
        if self.learned is None:
            return self.planning
        key = tuple(goal)
        found = self._serving.get(key)
        if found is None:
            found = self.learned.serving(key, self.given, self.exclude)
            self._serving[key] = found = self.planning if found is None else found
        return found

    def for_call(self, call: TaskCall) -> ActionModel | None:
        found = self._by_signature.get(call.signature)
        if found is None and self.learned is not None:
            return self.learned.model(call.signature, self.exclude)
        return found

    def excluding(self, signatures: Iterable[object]) -> ModelLibrary:
        """Without the given tasks: a task may not plan with itself or its callers."""
        out = set(signatures)
        given = tuple(m for m in self.given if m.signature not in out)
        if self.learned is None:
            return ModelLibrary(given)
        return ModelLibrary(given, self.learned, self.exclude | out)

    def step(self, call: TaskCall, state: State) -> Step | None:
        """The call as a ground step in `state` (its extra variables bound by the state), or
        None if there is no model for it, or its arguments are not of the model's types (a
        printer is not a person to give things to), or its preconditions do not hold."""
        model = self.for_call(call)
        if model is None:
            return None
        binding = model.binding_for(call)
        assert binding is not None
        if not all(
            any(Atom(t, (binding[p.var],)) in state for t in p.types)
            for p in model.params
            if p.types
        ):
            return None
        index = index_of(state)
        if model.extra:
            literals = [*type_literals(model.extra), *model.pre]
            full = next(match(literals, index, binding), None)
            if full is None:
                return None
            binding = full
        st = ground(model, binding, index)
        return st if st.applicable(state) else None

    def required(self, call: TaskCall) -> tuple[Literal, ...] | None:
        """The ground preconditions of a call: what must hold before it can be done; None
        when no model says (the agent then just tries). A guard is left out: "not at(self,
        ?l)" of go-to says when going is needed, and is nothing to bring about first."""
        model = self.for_call(call)
        if model is None:
            return None
        binding = model.binding_for(call)
        assert binding is not None
        return tuple(
            lit.substitute(binding)
            for lit in model.pre
            if all(v in binding for v in lit.atom.variables)
            and (lit.positive or lit.atom not in model.add)
        )

    def achieved(self, call: TaskCall, state: State) -> bool:
        """Whether what the call is for already holds: everything its model adds is true
        now (going to the room the robot is in, finding what is in view). What no model
        can undo (that David heard a greeting) is a record of the act, not a state it is
        for: saying it again is no less wanted."""
        model = self.for_call(call)
        if model is None or not model.add or model.extra:
            return False
        if any(a.pred not in self._undone for a in model.add):
            return False
        binding = model.binding_for(call)
        assert binding is not None
        return all(a.substitute(binding) in state for a in model.add)
