"""The action models the agent can use now: its primitives' and its learned tasks'."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, fields, replace
from functools import cached_property

from teachable.reasoning.match import index_of, match
from teachable.reasoning.models import ActionModel, Step, ground, type_literals
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import TaskCall

_NAMELESS = tuple(f.name for f in fields(ActionModel) if f.name != "name")


@dataclass(frozen=True)
class ModelLibrary:
    models: tuple[ActionModel, ...]

    @cached_property
    def _by_signature(self) -> dict[object, ActionModel]:
        out: dict[object, ActionModel] = {}
        for m in self.models:
            out.setdefault(m.signature, m)
        return out

    @cached_property
    def _undone(self) -> frozenset[str]:
        """The predicates some model deletes: the states an act can be for."""
        return frozenset(a.pred for m in self.models for a in m.delete)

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
            nameless = replace(m, name="")
            if m.has_effects and nameless not in seen:
                seen.add(nameless)
                out.append(m)
        return tuple(out)

    def for_call(self, call: TaskCall) -> ActionModel | None:
        return self._by_signature.get(call.signature)

    def excluding(self, signatures: Iterable[object]) -> ModelLibrary:
        """Without the given tasks: a task may not plan with itself or its callers."""
        out = set(signatures)
        return ModelLibrary(tuple(m for m in self.models if m.signature not in out))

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
