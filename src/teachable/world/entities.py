"""Entities and the static description of a world, as read from a world file."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

from teachable.world.atoms import Atom, State
from teachable.world.clock import ClockSpec

KINDS = ("object", "person", "location", "robot")
SELF = "self"


def names_entity(value: str, facts: State) -> bool:
    """Whether a value held or said is an entity of these facts (its kind is among them),
    not a text ("Bethany says hi", an answer remembered as the message)."""
    return any(Atom(kind, (value,)) in facts for kind in KINDS)


@dataclass(frozen=True, slots=True)
class Entity:
    """An object, person or location (or the robot, `self`).

    `names` are the words that refer to it ("soda", "soda can", "David"); `categories`
    (soda, garbage) and `properties` (red, grabbable, openable) become one-argument atoms
    that never change. `proper` entities are named without an article ("David")."""

    id: str
    kind: str
    names: tuple[str, ...] = ()
    categories: tuple[str, ...] = ()
    properties: tuple[str, ...] = ()
    proper: bool = False
    # Every word that can describe this entity in a noun phrase, made once: grounding a
    # noun phrase tests the words of every entity of the world.
    words: frozenset[str] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        out: set[str] = set()
        for n in self.names:
            out.update(n.lower().split())
        out.update(c.replace("-", " ") for c in self.categories)
        out.update(self.categories)
        out.update(self.properties)
        object.__setattr__(self, "words", frozenset(out))

    def static_atoms(self) -> frozenset[Atom]:
        preds = {self.kind, *self.categories, *self.properties}
        return frozenset(Atom(p, (self.id,)) for p in preds)

    def describe(self) -> str:
        """How the agent refers to it in a message: "David", "the soda"."""
        if self.kind == "robot":
            return "me"
        name = self.names[0] if self.names else self.id.replace("-", " ")
        return name if self.proper else f"the {name}"


@dataclass(frozen=True)
class World:
    """A world as a world file describes it: its entities, how rooms connect, and the true
    initial state (dynamic atoms such as in, on, at, closed, holding); for people, where each
    room is drawn on a map (`positions`, id -> (x, y)) and a line about the world."""

    name: str
    domain: str
    source: str
    entities: Mapping[str, Entity]
    connections: frozenset[tuple[str, str]]
    initial: State
    positions: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    description: str = ""
    clock: ClockSpec = field(default_factory=ClockSpec)  # the start time, what actions take

    def static_state(self) -> State:
        """Facts that never change: kinds, categories, properties, connected(a, b)."""
        return self._static

    @cached_property
    def _static(self) -> State:  # made once: a world of 10,000 entities has 30,000 of them
        atoms: set[Atom] = set()
        for e in self.entities.values():
            atoms |= e.static_atoms()
        for a, b in self.connections:
            atoms.add(Atom("connected", (a, b)))
            atoms.add(Atom("connected", (b, a)))
        return frozenset(atoms)

    def entity(self, entity_id: str) -> Entity:
        return self.entities[entity_id]
