"""Matching literals with variables against a state: the join every rule and model uses."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator, Mapping, Sequence

from teachable.world.atoms import WILDCARD, Atom, Literal, State, is_variable
from teachable.world.layered import changes

Binding = Mapping[str, str]


class StateIndex:
    """A state indexed by predicate, so that matching a pattern scans only its predicate."""

    def __init__(self, state: State, by_pred: dict[str, list[Atom]] | None = None) -> None:
        self.state = state
        if by_pred is None:
            by_pred = defaultdict(list)
            for a in state:
                by_pred[a.pred].append(a)
        self.by_pred = by_pred

    def candidates(self, pattern: Atom) -> list[Atom]:
        return self.by_pred.get(pattern.pred, [])

    def facts(self, pred: str) -> list[Atom]:
        """The atoms of one predicate: what `for a in state if a.pred == pred` finds."""
        return self.by_pred.get(pred, [])

    def changed(self, state: State) -> StateIndex:
        """The index of `state`, made from this one: only the predicates of the atoms that
        differ are indexed again. The beliefs of one perception differ from the last in a
        handful of atoms, among tens of thousands in a large world."""
        if state is self.state:
            return self
        if abs(len(state) - len(self.state)) > len(state) // 4:  # not alike: made whole
            return StateIndex(state)
        added, removed = changes(self.state, state)
        if len(added) + len(removed) > len(state) // 4:
            return StateIndex(state)
        by_pred = dict(self.by_pred)
        touched: dict[str, list[Atom]] = defaultdict(list)
        for a in added:
            touched[a.pred].append(a)
        for a in removed:
            touched.setdefault(a.pred, [])
        losing = {a.pred for a in removed}
        for pred, new in touched.items():
            old = by_pred.get(pred, ())
            # a predicate that only gains atoms keeps its list (thousands of remembered
            # things `in` others, in a large world) without a test of each
            kept = [a for a in old if a not in removed] if pred in losing else list(old)
            if kept or new:
                by_pred[pred] = kept + new
            else:
                del by_pred[pred]
        return StateIndex(state, by_pred)


_INDEXED: list[tuple[State, StateIndex]] = []  # the indexes of the last states matched


def index_of(state: State | StateIndex) -> StateIndex:
    """The state's index: one of the last few is reused when the very same state is matched
    again (the beliefs of a decision are matched against every rule and model)."""
    if isinstance(state, StateIndex):
        return state
    kept = _kept(state)
    if kept is not None:
        return kept
    if _INDEXED:  # most states matched are a step away from the last (the beliefs, a plan's)
        return adopt(_INDEXED[0][1].changed(state))
    return adopt(StateIndex(state))


def adopt(index: StateIndex) -> StateIndex:
    """Keep `index` as the index of its state, for `index_of` to find (working memory gives
    the index of each beliefs it makes, made from the last one's)."""
    _INDEXED[:] = [(index.state, index), *[kept for kept in _INDEXED if kept[1] is not index][:3]]
    return index


def facts(state: State | StateIndex, pred: str) -> list[Atom]:
    """The atoms of one predicate in the state: through its index when it has one (the
    beliefs have), else by looking at every atom, without making an index to keep."""
    if isinstance(state, StateIndex):
        return state.facts(pred)
    index = _kept(state)
    return index.facts(pred) if index is not None else [a for a in state if a.pred == pred]


def _kept(state: State) -> StateIndex | None:
    """The kept index of this very state, if there is one."""
    return next((index for known, index in tuple(_INDEXED) if known is state), None)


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
