"""What a step's effects make of a state: the state after it, and whether it differs.

A state of a large world is layered (`teachable.world.layered`): its 32,000 static facts
shared, and a few dozen atoms of its own. A step that touches none of the static facts
changes only its own part; and whether it changes the state at all is read from its adds
and deletes, without making the state after."""

from __future__ import annotations

from collections.abc import Iterator

from teachable.reasoning.match import facts
from teachable.world.atoms import WILDCARD, Atom, State
from teachable.world.layered import Layered, predicates


def changed_by(state: State, delete: frozenset[Atom], add: frozenset[Atom]) -> bool:
    """Whether `after(state, delete, add) != state`: some add is new, or some atom deleted
    is not added back."""
    if not add <= state:
        return True
    exact = (d for d in delete if WILDCARD not in d.args)
    if any(a in state and a not in add for a in exact):
        return True
    patterns = [d for d in delete if WILDCARD in d.args]
    return any(a not in add for a in _matching(state, patterns))


def after(state: State, delete: frozenset[Atom], add: frozenset[Atom]) -> State:
    """`remove_matching(state, delete) | add`; a layered state stays layered over its base
    when the deletes touch none of the base (the world's static facts), and only its small
    part is changed."""
    if isinstance(state, Layered):
        preds = predicates(state.base)
        if not any(d.pred in preds if WILDCARD in d.args else d in state.base for d in delete):
            return Layered(state.base, remove_matching(state.extra, delete) | add)
    return remove_matching(state, delete) | add


def _matching(state: State, patterns: list[Atom]) -> Iterator[Atom]:
    """The atoms of the state the patterns match: of a layered state's own part only when
    no pattern is of a predicate of its base."""
    if isinstance(state, Layered) and not {p.pred for p in patterns} & predicates(state.base):
        return (a for p in patterns for a in state.extra if p.matches(a))
    return (a for p in patterns for a in facts(state, p.pred) if p.matches(a))


def remove_matching(state: State, delete: frozenset[Atom]) -> State:
    """state - delete, where a delete pattern may hold wildcards (near(self, _))."""
    exact = {d for d in delete if WILDCARD not in d.args}
    patterns = [d for d in delete if WILDCARD in d.args]
    if not patterns:
        return state - exact
    # Only atoms of a pattern's predicate can match it: test those alone, since beliefs hold
    # thousands of static atoms that no delete ever touches.
    preds = {p.pred for p in patterns}
    doomed = {a for a in state if a.pred in preds and any(p.matches(a) for p in patterns)}
    return state - exact - doomed
