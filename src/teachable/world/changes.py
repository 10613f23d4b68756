"""A change to the world's true state, as a `!` line says it ("! The soda is in the pantry."):
literals to make hold, with what they move along, or the reason the world cannot be so.

A change may say what a world file says of the start (docs/worlds.md), with the same rules:
where an object is (in a location or a receptacle, on a surface, held by a person or by the
robot), where a person is (in a location), where the robot is, what is open or closed (only
what is openable), switched on or off (only what is switchable), and which events are
finished. A thing has one place: put somewhere, it leaves where it was, and
what is in or on it, or held by it, goes along; the robot is no longer near a thing that
moved, nor near anything once it moved itself. Visibility is never stored: what a change
hides (a thing put in a closed pantry) is hidden because the simulator derives it so.

Everything is checked against the state as the literals before it left it, and a change is
all or nothing: `changed` gives the new state, or the reason for the first literal that
cannot hold, and the caller keeps its state."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

from teachable.world.atoms import WILDCARD, Atom, Literal, State, atom
from teachable.world.entities import SELF, Entity

PLACES = frozenset({"in", "on", "holding", "grabbed"})  # where a thing is: one of them
# A state -> what a thing must be to be in it; the states of one such are exclusive.
STATES: Mapping[str, str] = {
    "open": "openable",
    "closed": "openable",
    "switched-on": "switchable",
    "switched-off": "switchable",
    "finished": "event",
}
_CANNOT = {
    "openable": "can't be opened or closed",
    "switchable": "can't be switched on or off",
    "event": "is no event, so it is not finished or under way",
}
Refusal = Callable[[str, str, str, State], str | None]  # thing, relation, place, state


def changed(
    state: State,
    static: State,
    entities: Mapping[str, Entity],
    literals: Sequence[Literal],
    refused: Refusal | None = None,
) -> State | str:
    """The dynamic `state` with every literal made to hold, or why the world can't be so.
    `refused(thing, relation, place, state)` adds a domain's own rule for placing a thing
    (the tabletop's: one block on a block)."""
    rules = _Rules(static, entities, refused)
    for lit in literals:
        result = rules.apply(state, lit)
        if isinstance(result, str):
            return result
        state = result
    return state


def exclusive(kept: Sequence[Literal], other: Sequence[Literal]) -> bool:
    """Whether two goals can't hold at once by these rules: a literal and its negation, a
    thing in or on two places, a thing in two states of one kind (open and closed)."""
    for a in kept:
        for b in other:
            x, y = a.atom, b.atom
            if x == y and a.positive != b.positive:
                return True
            if not (a.positive and b.positive) or x == y or x.args[:1] != y.args[:1]:
                continue
            if x.pred in ("in", "on") and y.pred in ("in", "on"):
                return True
            if x.pred in STATES and STATES[x.pred] == STATES.get(y.pred):
                return True
    return False


def impossible(
    state: State, static: State, entities: Mapping[str, Entity], lit: Literal
) -> str | None:
    """Why things can't be as the literal says, by the same rules (the table is not a
    container), or None; what the rules do not cover (near, clear) may be."""
    if not lit.positive or lit.atom.pred not in (*PLACES, *STATES, "at"):
        return None
    result = _Rules(static, entities, None).apply(state, lit)
    return result if isinstance(result, str) else None


class _Rules:
    def __init__(
        self, static: State, entities: Mapping[str, Entity], refused: Refusal | None
    ) -> None:
        self.static = static
        self.entities = entities
        self.refused = refused

    def name(self, x: str) -> str:
        return "the robot" if x == SELF else self.entities[x].describe()

    def kind(self, x: str) -> str:
        known = self.entities.get(x)
        return known.kind if known is not None else ""

    def has(self, x: str, prop: str) -> bool:
        return atom(prop, x) in self.static

    def apply(self, state: State, lit: Literal) -> State | str:
        a = lit.atom
        unknown = [x for x in a.args if x != SELF and x not in self.entities]
        if unknown:
            return f"there is nothing called '{unknown[0]}' in this world"
        if not lit.positive:
            if a.pred in STATES and not self.has(a.args[0], STATES[a.pred]):
                return f"{self.name(a.args[0])} {_CANNOT[STATES[a.pred]]}"
            if a.pred in STATES or a not in state:
                return _without(state, [a])  # "not closed(fridge)" goes with "open(fridge)"
            return f"say where {self.name(a.args[0])} is instead of where it is not"
        if a.pred == "at" and len(a.args) == 2:
            return self.robot_at(state, a)
        if a.pred in PLACES:
            return self.place(state, a)
        if a.pred in STATES and len(a.args) == 1:
            x, needs = a.args[0], STATES[a.pred]
            if not self.has(x, needs):
                return f"{self.name(x)} {_CANNOT[needs]}"
            return _without(state, [atom(s, x) for s, n in STATES.items() if n == needs]) | {a}
        return (
            f"'{a.pred}' is not something a '!' line can make true: it can say where things "
            "and persons are, who holds what, what is open or closed or switched on or off, "
            "and which events are finished"
        )

    def robot_at(self, state: State, a: Atom) -> State | str:
        who, room = a.args
        if who != SELF:
            return f"only the robot is said to be at a place; say {self.name(who)} is in it"
        if self.kind(room) != "location":
            return f"{self.name(room)} is not a place the robot can be in"
        moved = _without(state, [atom("at", SELF, WILDCARD)])
        return frozenset(b for b in moved if not (len(b.args) == 2 and b.args[0] == SELF)) | {a}

    def place(self, state: State, a: Atom) -> State | str:
        """in(x, d), on(x, d), holding(p, x), grabbed(x): x leaves where it was."""
        if a.pred == "grabbed":
            thing, relation, place = a.args[0], "grabbed", SELF
        elif a.pred == "holding":
            place, thing, relation = a.args[0], a.args[1], "holding"
        else:
            thing, place, relation = a.args[0], a.args[1], a.pred
        why = self.placing(state, thing, relation, place)
        if why is None and self.refused is not None:
            why = self.refused(thing, relation, place, state)
        if why is not None:
            return why
        gone = [
            atom("in", thing, WILDCARD),
            atom("on", thing, WILDCARD),
            atom("holding", WILDCARD, thing),
            atom("grabbed", thing),
        ]
        if self.kind(thing) == "person":
            gone = gone[:1]
        moved = _without(state, gone)
        near = frozenset(b for b in moved if SELF in b.args and thing in b.args)
        return (moved - near) | {a}

    def placing(self, state: State, thing: str, relation: str, place: str) -> str | None:
        """Why `thing` can't be `relation` `place` (the world file's rules), or None."""
        what, there = self.name(thing), self.name(place)
        kind = self.kind(thing)
        if thing == SELF or kind == "location":
            return f"{what} is a place; it is not in or on anything"
        if kind == "person":
            if relation != "in" or self.kind(place) != "location":
                return f"a person can only be in a place, and {there} is not one"
            return None
        if relation == "holding" and self.kind(place) != "person":
            return f"{there} is not a person"
        if relation == "grabbed":
            held = next((b.args[0] for b in state if b.pred == "grabbed"), None)
            if not self.has(thing, "grabbable"):
                return f"the robot can't hold {what}"
            if held not in (None, thing):
                return f"the robot is holding {self.name(held)}"
            return None
        if place == thing or self.inside(state, place, thing):
            return f"{what} can't be {relation} {there}: {there} is {self.where(state, place)}"
        place_kind = self.kind(place)
        if relation == "in" and place_kind == "person":
            return f"{there} is a person; say that {there} has {what}"
        if relation == "in" and place_kind != "location" and not self.has(place, "receptacle"):
            return f"{there} is not a container"
        if relation == "on" and not self.has(place, "surface"):
            return f"{there} is not a surface"
        return None

    def inside(self, state: State, x: str, container: str) -> bool:
        """Whether x is (directly or not) in, on or held by `container`."""
        seen = {x}
        current = _up(state, x)
        while current is not None and current not in seen:
            if current == container:
                return True
            seen.add(current)
            current = _up(state, current)
        return False

    def where(self, state: State, x: str) -> str:
        for b in state:
            if b.pred in ("in", "on") and b.args[0] == x:
                return f"{b.pred} {self.name(b.args[1])}"
        return "held"


def _up(state: State, x: str) -> str | None:
    for b in state:
        if b.pred in ("in", "on") and b.args[0] == x:
            return b.args[1]
        if b.pred == "holding" and b.args[1] == x:
            return b.args[0]
        if b.pred == "grabbed" and b.args[0] == x:
            return SELF
    return None


def _without(state: State, patterns: Sequence[Atom]) -> State:
    return frozenset(a for a in state if not any(p.matches(a) for p in patterns))
