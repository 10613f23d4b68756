"""A state as a large part many states share plus a small part of its own.

The beliefs of a world of 10,000 things are its 32,000 static facts and the few dozen atoms
perception and memory add to them. A `Layered` state is still a frozenset (every reader of
a state reads it as before), and it keeps the two parts apart: `base`, shared by identity
with the other states made over it (the world's static facts), and `extra`, the rest,
disjoint from the base. What differs between two states over one base is then what differs
between their extras, found without a pass over the shared facts; and what is kept of a base
(its entities, its index) is made once for all the states over it."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable
from typing import Generic, TypeVar, cast

from teachable.world.atoms import Atom, State

_K = TypeVar("_K")
_V = TypeVar("_V")


class ByIdentity(Generic[_K, _V]):
    """What `make` made of each of the last `size` objects it was made for, found by identity:
    what is worked out once of a base (the world's static facts, one object that every state
    of the world shares) or of the state at hand. The entries are replaced whole, so that a
    thread (the web server runs agents in several) reads either the old ones or the new."""

    def __init__(self, make: Callable[[_K], _V], size: int = 2) -> None:
        self._make, self._size = make, size
        self._entries: tuple[tuple[_K, _V], ...] = ()

    def __call__(self, key: _K) -> _V:
        entries = self._entries
        for known, made in entries:
            if known is key:
                return made
        made = self._make(key)
        self._entries = ((key, made), *entries[: self._size - 1])
        return made


class Layered(frozenset[Atom]):
    """`base | extra` as a frozenset, with its two parts (`extra` shares no atom with
    `base`). Set operations give plain frozensets; copies and pickles too."""

    __slots__ = ("base", "extra")
    base: State
    extra: State

    def __new__(cls, base: State, extra: Iterable[Atom] = ()) -> Layered:
        own = frozenset(extra)
        own = own - base if own else own  # a pass over the small part only
        if not own:
            self = super().__new__(cls, base)
        else:  # one copy of the base, not two (`base | own`, then that into the subclass)
            with _lock:
                scratch = _scratch(base)
                scratch |= own
                try:
                    self = super().__new__(cls, scratch)
                finally:
                    scratch -= own
        self.base, self.extra = base, own
        return untracked(self)

    def __reduce__(self) -> tuple[type[frozenset[Atom]], tuple[list[Atom]]]:
        return frozenset, (list(self),)


_scratch: ByIdentity[State, set[Atom]] = ByIdentity(set)
"""A set equal to the base, that `Layered` adds a state's own atoms to and takes them away
from again (under `_lock`): a frozenset is made from a set in one copy of its table."""
_lock = threading.Lock()  # agents of the web server may run in several threads


UNTRACKED_FROM = 4096  # atoms of a state worth keeping out of the cyclic collector

_States = TypeVar("_States", bound=frozenset[Atom])
_untrack: Callable[[object], None] | None = None


def untracked(state: _States) -> _States:
    """The state itself, out of the cyclic garbage collector's care when it is large
    (CPython's PyObject_GC_UnTrack). A set of atoms (strings, and tuples of them) can be in
    no reference cycle, so counting references frees it; yet each collection of the young
    objects while it lived visited every atom (0.7 ms for 32,000), and each perception of a
    large world makes such states. CPython untracks tuples and dicts of atomic contents for
    the same reason; it does not for sets."""
    global _untrack
    if len(state) >= UNTRACKED_FROM:
        if _untrack is None:
            _untrack = _gc_untrack()
        _untrack(state)
    return state


def _gc_untrack() -> Callable[[object], None]:
    """PyObject_GC_UnTrack through ctypes (imported only for a large world: 5 ms), or a
    function that does nothing where there is none."""
    try:
        import ctypes

        function = ctypes.pythonapi.PyObject_GC_UnTrack
    except (ImportError, AttributeError):
        return lambda state: None
    function.argtypes = [ctypes.py_object]
    function.restype = None
    return cast(Callable[[object], None], function)


def parts(state: State) -> tuple[State, State]:
    """The shared part of a state and the rest: the base and extra of a layered one, and
    for any other state nothing shared."""
    if isinstance(state, Layered):
        return state.base, state.extra
    return frozenset(), state


def changes(before: State, after: State) -> tuple[State, State]:
    """What `after` added to `before` and what it removed: `after - before` and `before -
    after`, looking only at the extras when both are layered over the same base."""
    if after is before:
        return frozenset(), frozenset()
    if isinstance(before, Layered) and isinstance(after, Layered) and before.base is after.base:
        return after.extra - before.extra, before.extra - after.extra
    return after - before, before - after


def over(state: State, base: State) -> State | None:
    """What `state` holds beside `base` when it is layered over that very base, else None."""
    if isinstance(state, Layered) and state.base is base:
        return state.extra
    return None


def adding(state: State, atoms: Iterable[Atom]) -> State:
    """`state | atoms`, layered as the state is (the state itself when nothing is new)."""
    new = frozenset(atoms)
    if not new or new <= state:
        return state
    if isinstance(state, Layered):
        return Layered(state.base, state.extra | new)
    return state | new


def _predicates(base: State) -> frozenset[str]:
    return frozenset(a.pred for a in base)


predicates: ByIdentity[State, frozenset[str]] = ByIdentity(_predicates)
"""The predicates of a base's atoms, found once per base."""


def _unary(base: State) -> dict[str, frozenset[str]]:
    found: dict[str, set[str]] = {}
    for a in base:
        if len(a.args) == 1:
            found.setdefault(a.pred, set()).add(a.args[0])
    return {p: frozenset(xs) for p, xs in found.items()}


_unary_of = ByIdentity(_unary)


def having(base: State, pred: str) -> frozenset[str]:
    """The entities of which a one-argument predicate holds in a base: `atom(pred, x) in
    base` for every x at once, found once per base. A simulator asks it of the world's
    static facts some 50,000 times as it is made in a world of 10,000 things."""
    return _unary_of(base).get(pred, frozenset())
