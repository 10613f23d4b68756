"""What every domain's dynamics share: a table of primitives, each with the argument forms
it accepts and the function that runs it, the dispatch of a call through that table,
refusals as values (never exceptions), and `FactSimulator`, the base of a simulator that
keeps the world's dynamic facts as a set of atoms (and changes them behind the robot's back,
for a `!` line: `change`)."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Generic, TypeVar

from teachable.world.atoms import WILDCARD, Atom, Literal, State, atom
from teachable.world.calls import TaskCall
from teachable.world.changes import changed
from teachable.world.clock import Clock
from teachable.world.entities import SELF, World
from teachable.world.layered import having, untracked
from teachable.world.simulator import Outcome

Form = tuple[tuple[str, str], ...]  # the (role, kind) of each argument, as TaskCall.signature
THING: Form = (("", "entity"),)
OK = Outcome(ok=True)

S = TypeVar("S")


def refuse(reason: str) -> Outcome:
    return Outcome(ok=False, reason=reason)


WAITS: tuple[Form, ...] = ((), (("for", "number"),))  # "Wait.", "Wait for two minutes."


def wait(call: TaskCall) -> Outcome:
    """The wait every domain has: nothing changes, the clock moves on by what it takes
    (world/clock.py: a step, or the seconds it is told)."""
    for arg in call.args:
        try:
            seconds = float(arg.value)
        except ValueError:
            return refuse(f"'{arg.value}' is not a length of time")
        if not 0 <= seconds < float("inf"):
            return refuse(f"'{arg.value}' is not a length of time")
    return OK


@dataclass(frozen=True)
class Primitive(Generic[S]):
    """A primitive task: the argument forms it accepts and the function that runs it."""

    forms: tuple[Form, ...]
    run: Callable[[S, TaskCall], Outcome]


def dispatch(
    simulator: S,
    primitives: Mapping[str, Primitive[S]],
    world: World,
    call: TaskCall,
    clock: Clock | None = None,
) -> Outcome:
    """Run a call with the primitive it names, or refuse it: an unknown task or form, or
    an entity the world does not have. Once done, the time it took passes on `clock`."""
    primitive = primitives.get(call.name)
    if primitive is None or call.signature[1] not in primitive.forms:
        return refuse(f"I don't know how to do {call}")
    unknown = [e for e in call.entities() if e not in world.entities]
    if unknown:
        return refuse(f"I don't know what '{unknown[0]}' is")
    outcome = primitive.run(simulator, call)
    if outcome.ok and clock is not None:
        clock.tick(call)
    return outcome


class FactSimulator:
    """The world's truth as facts: the static ones (`_static`: kinds, categories, properties,
    connections) and the dynamic ones (`_state`: in, on, grabbed, open, closed, ...), a
    frozenset of atoms changed immutably, `(state - delete) | add`. Facts a domain derives
    from the others (visible, arm-free, ...) are `derived`: never stored, so left out of the
    world's initial state.

    A domain's simulator subclasses it and adds perception, the primitives and the Simulator
    protocol; the helpers here are those every arm with one gripper needs."""

    def __init__(self, world: World, derived: frozenset[str] = frozenset()) -> None:
        self.world = world
        self._static = world.static_state()
        self._now: State = frozenset()
        self._by_pred: dict[str, set[Atom]] = {}  # the dynamic facts of each predicate
        self._about: dict[str, set[Atom]] = {}  # ... and of each first argument
        self._mirror: set[Atom] = set()  # a set equal to `_mirror_for`, changed in place
        self._mirror_for: State | None = None
        self._state = frozenset(a for a in world.initial if a.pred not in derived)
        self.trail: list[str] = self._rooms()
        self.clock = Clock(world.clock)

    @property
    def _state(self) -> State:
        return self._now

    @_state.setter
    def _state(self, state: State) -> None:
        """A new state, its facts indexed by predicate and by first argument from what
        changed: perception asks for a few facts of a world of thousands."""
        self._move(state, self._now - state, state - self._now)

    def _move(self, state: State, gone: Iterable[Atom], new: Iterable[Atom]) -> None:
        """The new state, with what it took from the last and added to it (known to the
        caller: `_change`), indexed from those."""
        for index, key in ((self._by_pred, _pred), (self._about, _subject)):
            for a in gone:
                facts = index[key(a)]
                facts.discard(a)
                if not facts:
                    del index[key(a)]
            for a in new:
                index.setdefault(key(a), set()).add(a)
        self._now = state

    def _facts(self, *preds: str) -> list[Atom]:
        """The dynamic facts of these predicates."""
        return [a for p in preds for a in self._by_pred.get(p, ())]

    def _facts_about(self, things: Iterable[str], preds: frozenset[str]) -> set[Atom]:
        """The dynamic facts of these predicates whose first argument is one of `things`."""
        return {a for x in things for a in self._about.get(x, ()) if a.pred in preds}

    def heard_of(self) -> frozenset[Atom]:
        """What the robot knows wherever it is: which events are finished (the meeting is
        announced over, not seen)."""
        return frozenset(self._facts("finished"))

    def _rooms(self) -> list[str]:
        return [a.args[1] for a in self._facts("at") if a.args[0] == SELF]

    def change(self, literals: Sequence[Literal]) -> Outcome:
        """Make the literals hold in the world, behind the robot's back (a `!` line), with
        what they move along (world/changes.py); refused, changing nothing, when the world
        can't be so."""
        result = changed(
            self._state, self._static, self.world.entities, literals, self._placing_refused
        )
        if isinstance(result, str):
            return refuse(result)
        before = self._rooms()
        self._state = result
        if self._rooms() != before:
            self.trail.extend(self._rooms())
        return OK

    def _placing_refused(self, x: str, relation: str, d: str, state: State) -> str | None:
        """A domain's own reason why x can't be put `relation` (in, on, holding,
        grabbed) d in `state`, beyond the world file's rules; None when it can."""
        return None

    def grabbed(self) -> str | None:
        """What the arm holds, if anything."""
        return next((a.args[0] for a in self._facts("grabbed")), None)

    def is_closed(self, x: str) -> bool:
        return atom("closed", x) in self._state

    def _describe(self, x: str) -> str:
        return self.world.entities[x].describe()

    def _has(self, x: str, prop: str) -> bool:
        """Whether x has a static property (grabbable, openable, receptacle, ...)."""
        return x in having(self._static, prop)

    def _change(self, *, delete: Iterable[Atom] = (), add: Iterable[Atom] = ()) -> None:
        """state = (state - delete) | add; a delete may use the wildcard (near(self, _))."""
        patterns = list(delete)
        # only the facts of each pattern's predicate, or of its first argument, are matched
        gone = frozenset(a for p in patterns for a in self._candidates(p) if p.matches(a))
        new = frozenset(add)
        # the new state in one copy of the facts, from a set kept equal to the last state
        # (`difference` and then `|` made two of the 10,000 of a large world)
        if self._mirror_for is not self._now:
            self._mirror = set(self._now)
        self._mirror -= gone
        self._mirror |= new
        state = untracked(frozenset(self._mirror))
        self._mirror_for = state
        self._move(state, gone - new, new - self._now)

    def _candidates(self, pattern: Atom) -> Iterable[Atom]:
        """The dynamic facts a pattern may match: those about its first argument (`in(soda,
        _)`: a few), or of its predicate when that is the wildcard (thousands, in a large
        world)."""
        if pattern.args and pattern.args[0] != WILDCARD:
            return [a for a in self._about.get(pattern.args[0], ()) if a.pred == pattern.pred]
        return self._by_pred.get(pattern.pred, ())

    def _leave(self, o: str, relation: str, d: str) -> Outcome:
        """Let go of o, leaving it `relation` (in, on) d."""
        self._change(delete=[atom("grabbed", o)], add=[atom(relation, o, d)])
        return OK

    def _open_or_close(self, x: str, becomes: str) -> Outcome:
        """Make x open or closed (`becomes`). It is refused, in this order: when x is not
        openable, when x is already so (said first: "Close the fridge." from across the
        room means nothing to do, not "I am not near it"), when `_out_of_reach(x)` says why,
        and when `_hand_busy()` says why."""
        verb = "opened" if becomes == "open" else "closed"
        was = "closed" if becomes == "open" else "open"
        if not self._has(x, "openable"):
            return refuse(f"{self._describe(x)} can't be {verb}")
        if atom(becomes, x) in self._state:
            return refuse(f"{self._describe(x)} is already {becomes}")
        out_of_reach = self._out_of_reach(x)
        if out_of_reach is not None:
            return out_of_reach
        busy = self._hand_busy()
        if busy is not None:
            return busy
        self._change(delete=[atom(was, x)], add=[atom(becomes, x)])
        return OK

    def _out_of_reach(self, x: str) -> Outcome | None:
        """The refusal when the robot cannot reach x from where it is, or None (it can)."""
        return None

    def _hand_busy(self) -> Outcome | None:
        """The refusal when the hand is needed to open or close but is busy, or None."""
        return None


def _pred(a: Atom) -> str:
    return a.pred


def _subject(a: Atom) -> str:
    return a.args[0] if a.args else ""
