"""What "it", "them", "him", "her", "there" and "that one" refer to: the thing, person or
place the dialog named last. The dialog notes what each command and goal named; grounding
asks here first, so a pronoun is never guessed from the world, only from the talk."""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass, field

from teachable.language.english import english
from teachable.language.frames import NounPhrase
from teachable.world.atoms import State
from teachable.world.entities import SELF, World

VISIBLE = "visible"  # what perception says of each thing in view

# The kind of referent each pronoun stands for.
PRONOUNS = {
    "it": "thing",
    "them": "thing",
    "this": "thing",
    "that": "thing",
    "him": "person",
    "her": "person",
    "he": "person",
    "she": "person",
    "they": "thing",
    "there": "place",
    "here": "place",
}
SAME = frozenset({"one", "same"})  # "that one", "the same one", "the same"
PLACE_ROLES = frozenset({"in", "on", "to", "into", "onto", "inside"})
PLACE_OF = frozenset({"in", "on"})  # the relations that say where a thing is


@dataclass
class Referents:
    world: World
    last: dict[str, list[str]] = field(default_factory=dict)  # kind -> ids, the latest first
    place_role: str = "in"  # how the last place was named as a destination ("in", "on")
    choices: tuple[str, ...] = ()  # the things the last "Which one?" offered
    group: list[str] = field(default_factory=list)  # named together: "them" (together.py)
    also: bool = False  # whether the command read last was "and <another thing>"

    def pronoun(self, np: NounPhrase) -> str | None:
        """The kind of referent the phrase stands for, if it is a pronoun."""
        if np.modifiers:
            return None
        if np.determiner is None and np.head in PRONOUNS:
            return PRONOUNS[np.head]
        if np.determiner in ("that", "this", "the") and np.head in SAME:
            return "thing"
        return None

    def resolve(self, np: NounPhrase, exclude: Collection[str] = ()) -> str | None:
        """What the pronoun refers to: the latest named of its kind that is not among
        `exclude` (what the same sentence names otherwise)."""
        kind = self.pronoun(np)
        if kind is None:
            return None
        pool = self.last.get(kind, [])
        if kind == "place":  # "there" is a place, or else a thing one puts things in
            pool = pool + self.last.get("thing", [])
        return next((e for e in pool if e not in exclude), None)

    def present(self, np: NounPhrase, beliefs: State, exclude: Collection[str] = ()) -> str | None:
        """What a pronoun for a person ("him", "her") points to when no person was named:
        the one person in view, if there is exactly one."""
        if self.pronoun(np) != "person":
            return None
        seen = [
            a.args[0]
            for a in beliefs
            if a.pred == VISIBLE
            and a.args[0] not in exclude
            and getattr(self.world.entities.get(a.args[0]), "kind", None) == "person"
        ]
        return seen[0] if len(seen) == 1 else None

    def others(self, pool: Collection[str]) -> list[str]:
        """ "the other one": of `pool` (or of the last choices offered), those not named last."""
        pool = list(pool) or list(self.choices)
        latest = [e for kind in ("thing", "place", "person") for e in self.last.get(kind, [])[:1]]
        return [e for e in pool if e not in latest]

    def note(self, entity: str, role: str = "") -> None:
        """The dialog named `entity` (with the preposition `role`, if any)."""
        known = self.world.entities.get(entity)
        if known is None or entity == SELF:
            return
        if known.kind == "person":
            self._push("person", entity)
        elif known.kind == "location":
            self._push("place", entity)
            self.place_role = "in"
        elif role in english().sources:  # "from the table": "it" is still what is moved
            self._push("place", entity)
        else:
            self._push("thing", entity)
            if not role:  # "the fridge and the pantry": the group goes on, or starts anew
                self.group = [*self.group, entity] if self.also else [entity]
            if role in PLACE_ROLES:
                self._push("place", entity)
                self.place_role = "on" if role in ("on", "onto") else "in"

    def unfound(self) -> None:
        """A command named a thing the world lacks ("Pick up the green block that is on the
        table.", none being there): "it" next is that thing, not one named before it nor the
        place inside the phrase, so it stands for nothing until something is named again."""
        self.last.pop("thing", None)
        self.group = []

    def note_where(self, entity: str, beliefs: State) -> None:
        """An answer said where `entity` is ("It is in the copy room."): "there" is that
        place from now on, the container or surface it is in or on named last (so the
        latest: "Put the mug there." after "The soda is on the table, in the kitchen."), the
        room it is in before."""
        places: list[tuple[str, str]] = []
        at = entity
        while len(places) < 4:
            found = next(
                (a for a in beliefs if a.pred in PLACE_OF and len(a.args) == 2 and a.args[0] == at),
                None,
            )
            if found is None or found.args[1] in (p for _, p in places):
                break
            places.append((found.pred, found.args[1]))
            at = found.args[1]
        for role, place in reversed(places):  # places only: "it" is still the thing asked of
            self._push("place", place)
            known = self.world.entities.get(place)
            self.place_role = role if known is not None and known.kind != "location" else "in"

    def _push(self, kind: str, entity: str) -> None:
        seen = [e for e in self.last.get(kind, []) if e != entity]
        self.last[kind] = [entity, *seen][:8]
