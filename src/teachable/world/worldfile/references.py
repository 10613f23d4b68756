"""The checks between entries: every in, on, holding, connects and start names an entry of
the right kind, each object has one place, and following in/on ends in a location."""

from __future__ import annotations

import itertools
from collections.abc import Mapping

from teachable.errors import WorldFileError
from teachable.world.worldfile.entries import Entry
from teachable.world.worldfile.wording import an, suggest


class References:
    """The references between the entries of one world file, `source`."""

    def __init__(self, source: str, entries: Mapping[str, Entry]) -> None:
        self.source = source
        self.entries = entries

    def fail(self, entry: str, problem: str) -> WorldFileError:
        return WorldFileError(self.source, entry, problem)

    def check(self) -> None:
        """Everything but the robot's start, which `expect` checks as the robot is read."""
        self.check_places()
        self.check_holding()
        self.check_connections()
        self.check_cycles()

    def expect(self, label: str, key: str, ref: str, kinds: tuple[str, ...], what: str) -> None:
        """`ref`, given in field `key`, must name an existing entry of one of `kinds`."""
        target = self.entries.get(ref)
        if target is None:
            candidates = [e.id for e in self.entries.values() if e.kind in kinds]
            raise self.fail(label, f"no {what} '{ref}' exists{suggest(ref, candidates)}")
        if target.kind not in kinds:
            raise self.fail(
                label, f"'{key}' names '{ref}', which is {an(target.kind)}, not {an(what)}"
            )

    def check_places(self) -> None:
        """`in` and `on` of objects and persons."""
        for e in self.entries.values():
            if e.kind == "person":
                if "in" not in e.refs:
                    raise self.fail(
                        e.label,
                        "has no 'in'; say which location the person is in: in = \"kitchen\"",
                    )
                self.expect(e.label, "in", e.refs["in"], ("location",), "location")
            if e.kind != "object":
                continue
            if "in" in e.refs and "on" in e.refs:
                raise self.fail(
                    e.label, "has both 'in' and 'on'; an object is either in or on one thing"
                )
            if "in" in e.refs:
                self.check_in(e, e.refs["in"])
            if "on" in e.refs:
                self.check_on(e, e.refs["on"])

    def check_in(self, e: Entry, ref: str) -> None:
        target = self.entries.get(ref)
        if target is None:
            containers = [
                x.id
                for x in self.entries.values()
                if x.kind == "location" or "receptacle" in x.entity.properties
            ]
            raise self.fail(
                e.label, f"no location or receptacle '{ref}' exists{suggest(ref, containers)}"
            )
        if target.kind == "person":
            raise self.fail(
                e.label,
                f"'{ref}' is a person; to have them hold it, list it in their 'holding' "
                "and leave 'in' out",
            )
        if target.kind == "object" and "receptacle" not in target.entity.properties:
            hint = (
                f'put it on the {ref} instead (on = "{ref}")'
                if "surface" in target.entity.properties
                else f"to put things in it, add \"receptacle\" to the properties of '{ref}'"
            )
            raise self.fail(e.label, f"'{ref}' is neither a location nor a receptacle; {hint}")

    def check_on(self, e: Entry, ref: str) -> None:
        surfaces = [x.id for x in self.entries.values() if "surface" in x.entity.properties]
        target = self.entries.get(ref)
        if target is None:
            raise self.fail(e.label, f"no surface '{ref}' exists{suggest(ref, surfaces)}")
        if target.kind != "object" or "surface" not in target.entity.properties:
            hint = (
                f'use in = "{ref}"'
                if target.kind == "location" or "receptacle" in target.entity.properties
                else f"to put things on it, add \"surface\" to the properties of '{ref}'"
            )
            raise self.fail(e.label, f"'{ref}' is not a surface; {hint}")

    def holders(self) -> dict[str, str]:
        """Object id -> the person who holds it (checked by check_holding)."""
        return {o: e.id for e in self.entries.values() for o in e.lists.get("holding", ())}

    def check_holding(self) -> None:
        held_by: dict[str, str] = {}
        for e in self.entries.values():
            for obj in e.lists.get("holding", ()):
                self.expect(e.label, "holding", obj, ("object",), "object")
                if obj in held_by:
                    holder = self.entries[held_by[obj]].entity.describe()
                    raise self.fail(e.label, f"'{obj}' is already held by {holder}")
                held_by[obj] = e.id
                item = self.entries[obj]
                for key in ("in", "on"):
                    if key in item.refs:
                        raise self.fail(
                            item.label,
                            f"is held by {e.entity.describe()} and also has '{key}'; "
                            f"leave '{key}' out for an object a person holds",
                        )
        for e in self.entries.values():
            if e.kind == "object" and not e.refs and e.id not in held_by:
                raise self.fail(
                    e.label,
                    'has no place; say where it is with in = "<location or receptacle id>" '
                    'or on = "<surface id>"',
                )

    def check_connections(self) -> None:
        for e in self.entries.values():
            for other in e.lists.get("connects", ()):
                self.expect(e.label, "connects", other, ("location",), "location")
                if other == e.id:
                    raise self.fail(e.label, "connects to itself; list only other locations")

    def check_cycles(self) -> None:
        """Following in/on (and who holds what) from any object must end in a location."""
        holders = self.holders()
        for e in self.entries.values():
            if e.kind == "event":
                continue  # an event is nowhere
            chain = [e.id]
            current = e
            while current.kind != "location":
                up = current.refs.get("in") or current.refs.get("on") or holders[current.id]
                if up in chain:
                    cycle = [*chain[chain.index(up) :], up]
                    steps = ", ".join(
                        f"{a} is {self.relation(a)} {b}" for a, b in itertools.pairwise(cycle)
                    )
                    raise self.fail(
                        e.label,
                        f"is in a containment cycle ({steps}); "
                        "everything must end up in a location",
                    )
                chain.append(up)
                current = self.entries[up]

    def relation(self, entity_id: str) -> str:
        refs = self.entries[entity_id].refs
        return "on" if "on" in refs else "in" if "in" in refs else "held by"
