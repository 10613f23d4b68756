"""Matching literals with variables against a state: the join every rule and model uses."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator, Mapping, Sequence

from teachable.world.atoms import WILDCARD, Atom, Literal, State, is_variable

Binding = Mapping[str, str]


class StateIndex:
    """A state indexed by predicate, so that matching a pattern scans only its predicate."""

    def __init__(self, state: State) -> None:
        self.state = state
        self.by_pred: dict[str, list[Atom]] = defaultdict(list)
        for a in state:
            self.by_pred[a.pred].append(a)

    def candidates(self, pattern: Atom) -> list[Atom]:
        return self.by_pred.get(pattern.pred, [])


_INDEXED: list[tuple[State, StateIndex]] = []  # the indexes of the last states matched


def index_of(state: State | StateIndex) -> StateIndex:
    """The state's index: one of the last few is reused when the very same state is matched
    again (the beliefs of a decision are matched against every rule and model)."""
    if isinstance(state, StateIndex):
        return state
    for known, index in tuple(_INDEXED):
        if known is state:
            return index
    made = StateIndex(state)
    _INDEXED[:] = [(state, made), *_INDEXED[:3]]
    return made


def unify(pattern: Atom, ground: Atom, binding: Binding) -> dict[str, str] | None:
    """Extend `binding` so that `pattern` becomes `ground`, or None if it cannot."""
    if pattern.pred != ground.pred or len(pattern.args) != len(ground.args):
        return None
    out = dict(binding)
    for p, g in zip(pattern.args, ground.args, strict=True):
        if p == WILDCARD:
            continue
        if is_variable(p):
            bound = out.get(p)
            if bound is None:
                out[p] = g
            elif bound != g:
                return None
        elif p != g:
            return None
    return out


def _order(literals: Sequence[Literal]) -> list[Literal]:
    """Positive literals first (they bind variables), negative ones last (they only test)."""
    return sorted(literals, key=lambda lit: (not lit.positive, -len(lit.atom.args)))


def match(
    literals: Sequence[Literal], state: State | StateIndex, binding: Binding | None = None
) -> Iterator[dict[str, str]]:
    """Every extension of `binding` under which all literals hold in the state.

    Negative literals are tested by negation as failure once their variables are bound; a
    negative literal with a still-unbound variable holds if no atom matches it at all."""
    index = index_of(state)
    yield from _match(_order(literals), 0, index, dict(binding or {}))


def _match(
    literals: list[Literal], i: int, index: StateIndex, binding: dict[str, str]
) -> Iterator[dict[str, str]]:
    if i == len(literals):
        yield binding
        return
    lit = literals[i]
    pattern = lit.atom.substitute(binding)
    if lit.positive:
        if not pattern.variables and WILDCARD not in pattern.args:
            if pattern in index.state:
                yield from _match(literals, i + 1, index, binding)
            return
        for ground in index.candidates(pattern):
            extended = unify(pattern, ground, binding)
            if extended is not None:
                yield from _match(literals, i + 1, index, extended)
    else:
        if not any(unify(pattern, g, {}) is not None for g in index.candidates(pattern)):
            yield from _match(literals, i + 1, index, binding)


def holds(
    literals: Sequence[Literal], state: State | StateIndex, binding: Binding | None = None
) -> bool:
    return next(match(literals, state, binding), None) is not None
