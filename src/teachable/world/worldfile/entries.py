"""One [[location]], [[object]] or [[person]] table read into an `Entry`: its id, its
entity (names, categories, properties), and the references it makes (in, on, connects,
holding), each checked for type but not yet against the other entries."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from teachable.world.entities import SELF, Entity
from teachable.world.worldfile.fields import FieldReader
from teachable.world.worldfile.syntax import FIELDS, ID, ID_RULE, RESERVED
from teachable.world.worldfile.wording import a_value, an, reserved, suggest


@dataclass
class Entry:
    """One [[location]], [[object]] or [[person]] table, with its fields checked for type."""

    kind: str
    id: str
    label: str
    entity: Entity
    table: Mapping[str, object]
    refs: dict[str, str] = field(default_factory=dict)  # in, on
    lists: dict[str, tuple[str, ...]] = field(default_factory=dict)  # connects, holding
    position: tuple[float, float] | None = None
    closed: bool | None = None
    finished: bool = False  # an event that is over at the start


class EntryReader(FieldReader):
    """Reads the tables of one world file, one at a time."""

    def entry(self, kind: str, n: int, table: Mapping[str, object]) -> Entry:
        raw_id = table.get("id")
        if raw_id is None:
            raise self.fail(f"[[{kind}]] #{n}", 'has no id; give it one, such as id = "soda"')
        if not isinstance(raw_id, str):
            raise self.fail(f"[[{kind}]] #{n}", f"'id' must be a string, not {a_value(raw_id)}")
        if not ID.fullmatch(raw_id):
            raise self.fail(f"{kind} {raw_id!r}", f"the id {raw_id!r} is not valid; {ID_RULE}")
        label = f"{kind} '{raw_id}'"
        if raw_id == SELF:
            raise self.fail(label, "the id 'self' is the robot's; the [robot] table describes it")
        self.check_fields(label, kind, table)

        words = raw_id.split("-")
        default_names: tuple[str, ...]
        default_categories: tuple[str, ...]
        if kind == "person":
            default_names, default_categories = (" ".join(w.title() for w in words),), ()
        else:
            default_names, default_categories = (" ".join(words),), (words[-1],)
        names = self.names(table, label) or default_names
        categories = self.ids(table, "categories", label)
        properties = self.ids(table, "properties", label)
        for word in (*(categories or ()), *(properties or ())):
            if word in RESERVED:
                raise self.fail(label, reserved(word))
        proper = self.boolean(table, "proper", label)
        entity = Entity(
            id=raw_id,
            kind=kind,
            names=names,
            categories=default_categories if categories is None else categories,
            properties=properties or (),
            proper=(kind == "person") if proper is None else proper,
        )
        entry = Entry(kind, raw_id, label, entity, table)
        for key in ("in", "on"):
            ref = self.ident(table, key, label)
            if ref is not None:
                entry.refs[key] = ref
        for key in ("connects", "holding"):
            refs = self.ids(table, key, label)
            if refs is not None:
                entry.lists[key] = refs
        if "position" in table:
            entry.position = self.position(table["position"], label)
        entry.closed = self.openness(entry)
        entry.finished = bool(self.boolean(table, "finished", label))
        return entry

    def check_fields(self, label: str, kind: str, table: Mapping[str, object]) -> None:
        allowed = FIELDS[kind]
        for key in table:
            if key not in allowed:
                raise self.fail(
                    label,
                    f"unknown field '{key}'{suggest(key, allowed)}; "
                    f"{an(kind)} has the fields {', '.join(allowed)}",
                )

    def openness(self, entry: Entry) -> bool | None:
        """closed = true|false or open = true|false, on openable objects only."""
        closed = self.boolean(entry.table, "closed", entry.label)
        opened = self.boolean(entry.table, "open", entry.label)
        if closed is not None and opened is not None:
            raise self.fail(entry.label, "has both 'closed' and 'open'; give only one of them")
        given = "closed" if closed is not None else "open"
        if closed is None and opened is not None:
            closed = not opened
        if closed is not None and "openable" not in entry.entity.properties:
            raise self.fail(
                entry.label,
                f"has '{given}' but is not openable; add \"openable\" to its properties "
                f"or leave '{given}' out",
            )
        return closed
