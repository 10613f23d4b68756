"""A world file's document read into a `World`: the top level, every entry, the robot, the
checks between them, and the initial state and map they give."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from types import MappingProxyType

from teachable.world.atoms import Atom
from teachable.world.clock import ClockSpec, parse_time
from teachable.world.entities import SELF, Entity, World
from teachable.world.worldfile.entries import Entry, EntryReader
from teachable.world.worldfile.layout import default_layout
from teachable.world.worldfile.references import References
from teachable.world.worldfile.syntax import (
    ENTRY_KINDS,
    ID,
    ID_RULE,
    MAX_ENTITIES,
    ROBOT_NAMES,
    TOP_LEVEL_KEYS,
)
from teachable.world.worldfile.wording import a_value, an, suggest

DEFAULT_CLOCK = ClockSpec()


class Reader(EntryReader):
    """Reads one world document; every fault raises a WorldFileError."""

    def __init__(self, source: str) -> None:
        super().__init__(source)
        self.entries: dict[str, Entry] = {}

    def read(self, doc: Mapping[str, object]) -> World:
        for key in doc:
            if key not in TOP_LEVEL_KEYS:
                raise self.fail(
                    "top level",
                    f"unknown key '{key}'{suggest(key, TOP_LEVEL_KEYS)}; "
                    f"the keys are {', '.join(TOP_LEVEL_KEYS)}",
                )
        name = self.string(doc, "name", "top level")
        domain = self.string(doc, "domain", "top level")
        description = self.string(doc, "description", "top level")
        if domain is None:
            raise self.fail(
                "top level",
                'has no domain; say which domain supplies the primitives, as in domain = "office"',
            )
        if not ID.fullmatch(domain):
            raise self.fail("top level", f"the domain {domain!r} is not valid; {ID_RULE}")
        tables = {kind: self.tables(doc, kind) for kind in ENTRY_KINDS}
        count = sum(len(t) for t in tables.values())
        if count > MAX_ENTITIES:
            raise self.fail(
                "top level",
                f"holds {count:,} entities; teachable supports worlds of at most "
                f"{MAX_ENTITIES:,} (larger ones load and answer too slowly: see docs/worlds.md)",
            )
        for kind in ENTRY_KINDS:
            for n, table in enumerate(tables[kind], start=1):
                self.add(self.entry(kind, n, table))
        references = References(self.source, self.entries)
        robot, start = self.robot(doc, references)
        references.check()

        entities = {SELF: robot} | {e.id: e.entity for e in self.entries.values()}
        return World(
            name=name if name is not None else Path(self.source).stem,
            domain=domain,
            source=self.source,
            entities=MappingProxyType(entities),
            connections=frozenset(self.connections()),
            initial=frozenset(self.initial(start)),
            positions=self.positions(start),
            description=description or "",
            clock=self.clock(doc.get("clock", {})),
        )

    def clock(self, table: object) -> ClockSpec:
        """`[clock]`: `start = "8:00"`, `step = 10` (seconds a primitive takes), and
        `[clock.takes]`, seconds by primitive (`go-to = 60`)."""
        if not isinstance(table, Mapping):
            raise self.fail("clock", f"must be a table such as [clock], not {a_value(table)}")
        for key in table:
            if key not in ("start", "step", "takes"):
                raise self.fail("clock", f"unknown key '{key}'; the keys are start, step and takes")
        start_text = self.string(table, "start", "clock")
        start = DEFAULT_CLOCK.start if start_text is None else parse_time(start_text)
        if start is None:
            raise self.fail("clock", f"'start' must be a time such as \"8:00\", not {start_text!r}")
        step = self._seconds(table.get("step", DEFAULT_CLOCK.step), "step")
        takes = table.get("takes", {})
        if not isinstance(takes, Mapping):
            raise self.fail(
                "clock", f"'takes' must be a table such as [clock.takes], not {a_value(takes)}"
            )
        seconds = {str(k): self._seconds(v, f"takes.{k}") for k, v in takes.items()}
        return ClockSpec(start, step, MappingProxyType(seconds))

    def _seconds(self, value: object, key: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise self.fail(
                "clock", f"'{key}' must be a whole number of seconds, not {a_value(value)}"
            )
        return value

    def tables(self, doc: Mapping[str, object], kind: str) -> list[Mapping[str, object]]:
        value = doc.get(kind, [])
        if not isinstance(value, list):
            raise self.fail(
                "top level", f"'{kind}' must be written as [[{kind}]] tables, one per {kind}"
            )
        for n, item in enumerate(value, start=1):
            if not isinstance(item, dict):
                raise self.fail(
                    f"[[{kind}]] #{n}",
                    f"must be a table, not {a_value(item)}; write it as [[{kind}]]",
                )
        return value

    def add(self, entry: Entry) -> None:
        other = self.entries.get(entry.id)
        if other is not None:
            raise self.fail(
                entry.label,
                f"the id '{entry.id}' is already used by {an(other.kind)} above; "
                "every id must be unique in the world",
            )
        self.entries[entry.id] = entry

    def robot(self, doc: Mapping[str, object], references: References) -> tuple[Entity, str]:
        label = "[robot]"
        table = doc.get("robot")
        if table is None:
            raise self.fail(
                label,
                'is missing; add a [robot] table with start = "<location id>", '
                "the room where the robot starts",
            )
        if not isinstance(table, dict):
            raise self.fail(label, f"must be a table, not {a_value(table)}; write it as [robot]")
        self.check_fields(label, "robot", table)
        start = self.ident(table, "start", label)
        if start is None:
            raise self.fail(
                label, 'has no start; give the room where the robot starts: start = "<location id>"'
            )
        references.expect(label, "start", start, ("location",), "location")
        names = self.names(table, label) or ROBOT_NAMES
        return Entity(SELF, "robot", names=names, proper=True), start

    # -- what the world holds ------------------------------------------------------------

    def connections(self) -> Iterable[tuple[str, str]]:
        for e in self.entries.values():
            for other in e.lists.get("connects", ()):
                yield (min(e.id, other), max(e.id, other))

    def initial(self, start: str) -> Iterable[Atom]:
        yield Atom("at", (SELF, start))
        yield Atom("arm-free", (SELF,))
        for e in self.entries.values():
            for key in ("in", "on"):
                if key in e.refs:
                    yield Atom(key, (e.id, e.refs[key]))
            if "openable" in e.entity.properties and e.kind == "object":
                closed = True if e.closed is None else e.closed
                yield Atom("closed" if closed else "open", (e.id,))
            for obj in e.lists.get("holding", ()):
                yield Atom("holding", (e.id, obj))
            if e.finished:
                yield Atom("finished", (e.id,))

    def positions(self, start: str) -> dict[str, tuple[float, float]]:
        """Room positions as given, or a layout by distance from the start if none is given."""
        rooms = [e for e in self.entries.values() if e.kind == "location"]
        given = [e for e in rooms if e.position is not None]
        if given:
            for e in rooms:
                if e.position is None:
                    raise self.fail(
                        e.label,
                        "has no position while other locations have one; "
                        "give every location a position or none",
                    )
            return {e.id: e.position for e in given if e.position is not None}
        return default_layout(start, [e.id for e in rooms], list(self.connections()))
