"""World files: a TOML description of a world's rooms, objects, persons and the robot.

The format is documented in docs/worlds.md. In short::

    name = "office"
    domain = "office"

    [robot]
    start = "kitchen"

    [[location]]
    id = "kitchen"
    connects = ["hallway"]

    [[object]]
    id = "soda"
    properties = ["grabbable"]
    in = "kitchen"

Every fault raises `WorldFileError(path, entry, problem)`, naming the file, the entry
(`object 'soda'`, `location 'kitchen'`, `[robot]`, `top level`) and what is wrong."""

from __future__ import annotations

import difflib
import itertools
import math
import re
import tomllib
from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from teachable.errors import WorldFileError
from teachable.world.atoms import Atom
from teachable.world.entities import SELF, Entity, World

ROBOT_NAMES = ("you", "robot", "yourself")

ID_RULE = 'ids are lower-case words joined by hyphens, such as "main-office"'
_ID = re.compile(r"[a-z][a-z0-9]*(?:-[a-z0-9]+)*")

TOP_LEVEL_KEYS = ("name", "domain", "description", "robot", "location", "object", "person")
ENTRY_KINDS = ("location", "object", "person")
_COMMON = ("id", "names", "categories", "properties", "proper")
FIELDS: Mapping[str, tuple[str, ...]] = {
    "location": (*_COMMON, "connects", "position"),
    "object": (*_COMMON, "in", "on", "closed", "open"),
    "person": (*_COMMON, "in", "holding"),
    "robot": ("start", "names"),
}
# Predicates the loader or the dynamics set: they cannot be written as categories/properties.
RESERVED = frozenset(
    {
        *ENTRY_KINDS,
        "robot",
        "visible",
        "grabbed",
        "near",
        "at",
        "in",
        "on",
        "open",
        "closed",
        "holding",
        "arm-free",
        "connected",
    }
)


# ---------------------------------------------------------------------------------------------
# Loading


def load_world(path: str | Path) -> World:
    """Read and check a world file; raises WorldFileError for every fault."""
    source = str(path)
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise WorldFileError(
            source, "", "no such file; give the path of a world file or a shipped world's name"
        ) from None
    except IsADirectoryError:
        raise WorldFileError(source, "", "is a directory, not a world file") from None
    except OSError as e:
        raise WorldFileError(source, "", f"cannot be read: {e.strerror or e}") from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise WorldFileError(
            source, "", f"is not UTF-8 text (bad byte at offset {e.start}); a world file is TOML"
        ) from None
    return parse_world(text, source)


def parse_world(text: str, source: str) -> World:
    """Check the text of a world file; `source` names it in messages and in `World.source`."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise WorldFileError(source, "", f"not valid TOML: {e}") from None
    except RecursionError:
        raise WorldFileError(source, "", "not valid TOML: nested too deeply") from None
    return _Reader(source).read(doc)


# ---------------------------------------------------------------------------------------------
# Checking


@dataclass
class _Entry:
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


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source
        self.entries: dict[str, _Entry] = {}

    def fail(self, entry: str, problem: str) -> WorldFileError:
        return WorldFileError(self.source, entry, problem)

    # -- the whole document --------------------------------------------------------------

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
        if not _ID.fullmatch(domain):
            raise self.fail("top level", f"the domain {domain!r} is not valid; {ID_RULE}")
        for kind in ENTRY_KINDS:
            for n, table in enumerate(self.tables(doc, kind), start=1):
                self.add(self.entry(kind, n, table))
        robot, start = self.robot(doc)
        self.check_places()
        self.check_holding()
        self.check_connections()
        self.check_cycles()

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
        )

    def tables(self, doc: Mapping[str, object], kind: str) -> list[Mapping[str, object]]:
        value = doc.get(kind, [])
        if not isinstance(value, list):
            raise self.fail(
                "top level", f"'{kind}' must be written as [[{kind}]] tables, one per {kind}"
            )
        for n, item in enumerate(value, start=1):
            if not isinstance(item, dict):
                raise self.fail(
                    f"[[{kind}]] #{n}", f"must be a table, not {_a(item)}; write it as [[{kind}]]"
                )
        return value

    # -- one entry -----------------------------------------------------------------------

    def entry(self, kind: str, n: int, table: Mapping[str, object]) -> _Entry:
        raw_id = table.get("id")
        if raw_id is None:
            raise self.fail(f"[[{kind}]] #{n}", 'has no id; give it one, such as id = "soda"')
        if not isinstance(raw_id, str):
            raise self.fail(f"[[{kind}]] #{n}", f"'id' must be a string, not {_a(raw_id)}")
        if not _ID.fullmatch(raw_id):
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
                raise self.fail(label, _reserved(word))
        proper = self.boolean(table, "proper", label)
        entity = Entity(
            id=raw_id,
            kind=kind,
            names=names,
            categories=default_categories if categories is None else categories,
            properties=properties or (),
            proper=(kind == "person") if proper is None else proper,
        )
        entry = _Entry(kind, raw_id, label, entity, table)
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
        return entry

    def check_fields(self, label: str, kind: str, table: Mapping[str, object]) -> None:
        allowed = FIELDS[kind]
        for key in table:
            if key not in allowed:
                raise self.fail(
                    label,
                    f"unknown field '{key}'{suggest(key, allowed)}; "
                    f"{_an(kind)} has the fields {', '.join(allowed)}",
                )

    def add(self, entry: _Entry) -> None:
        other = self.entries.get(entry.id)
        if other is not None:
            raise self.fail(
                entry.label,
                f"the id '{entry.id}' is already used by {_an(other.kind)} above; "
                "every id must be unique in the world",
            )
        self.entries[entry.id] = entry

    def openness(self, entry: _Entry) -> bool | None:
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

    # -- the robot -----------------------------------------------------------------------

    def robot(self, doc: Mapping[str, object]) -> tuple[Entity, str]:
        label = "[robot]"
        table = doc.get("robot")
        if table is None:
            raise self.fail(
                label,
                'is missing; add a [robot] table with start = "<location id>", '
                "the room where the robot starts",
            )
        if not isinstance(table, dict):
            raise self.fail(label, f"must be a table, not {_a(table)}; write it as [robot]")
        self.check_fields(label, "robot", table)
        start = self.ident(table, "start", label)
        if start is None:
            raise self.fail(
                label, 'has no start; give the room where the robot starts: start = "<location id>"'
            )
        self.expect(label, "start", start, ("location",), "location")
        names = self.names(table, label) or ROBOT_NAMES
        return Entity(SELF, "robot", names=names, proper=True), start

    # -- references between entries -----------------------------------------------------

    def expect(self, label: str, key: str, ref: str, kinds: tuple[str, ...], what: str) -> None:
        """`ref`, given in field `key`, must name an existing entry of one of `kinds`."""
        target = self.entries.get(ref)
        if target is None:
            candidates = [e.id for e in self.entries.values() if e.kind in kinds]
            raise self.fail(label, f"no {what} '{ref}' exists{suggest(ref, candidates)}")
        if target.kind not in kinds:
            raise self.fail(
                label, f"'{key}' names '{ref}', which is {_an(target.kind)}, not {_an(what)}"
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

    def check_in(self, e: _Entry, ref: str) -> None:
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

    def check_on(self, e: _Entry, ref: str) -> None:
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

    # -- fields --------------------------------------------------------------------------

    def string(self, table: Mapping[str, object], key: str, label: str) -> str | None:
        value = table.get(key)
        if value is None:
            return None
        if not isinstance(value, str):
            raise self.fail(label, f"'{key}' must be a string, not {_a(value)}")
        return value

    def ident(self, table: Mapping[str, object], key: str, label: str) -> str | None:
        value = self.string(table, key, label)
        if value is not None and not _ID.fullmatch(value):
            raise self.fail(label, f"'{key}' names {value!r}, which is not an id; {ID_RULE}")
        return value

    def boolean(self, table: Mapping[str, object], key: str, label: str) -> bool | None:
        value = table.get(key)
        if value is None or isinstance(value, bool):
            return value
        raise self.fail(label, f"'{key}' must be true or false, not {_a(value)}")

    def strings(self, table: Mapping[str, object], key: str, label: str) -> tuple[str, ...] | None:
        value = table.get(key)
        if value is None:
            return None
        example = '["soda", "soda can"]' if key == "names" else '["kitchen", "hallway"]'
        if not isinstance(value, list):
            raise self.fail(
                label, f"'{key}' must be a list of strings such as {example}, not {_a(value)}"
            )
        for item in value:
            if not isinstance(item, str):
                raise self.fail(label, f"'{key}' must hold only strings, not {_a(item)}")
        return tuple(value)

    def names(self, table: Mapping[str, object], label: str) -> tuple[str, ...] | None:
        names = self.strings(table, "names", label)
        if names is None:
            return None
        if not names:
            raise self.fail(label, "'names' is empty; give at least one name or leave it out")
        for n in names:
            if not n.strip():
                raise self.fail(label, "'names' holds a blank name")
        return tuple(" ".join(n.split()) for n in names)

    def ids(self, table: Mapping[str, object], key: str, label: str) -> tuple[str, ...] | None:
        values = self.strings(table, key, label)
        for v in values or ():
            if not _ID.fullmatch(v):
                raise self.fail(label, f"'{key}' holds {v!r}, which is not valid; {ID_RULE}")
        return values

    def position(self, value: object, label: str) -> tuple[float, float]:
        if (
            isinstance(value, list)
            and len(value) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
        ):
            x, y = float(value[0]), float(value[1])
            if math.isfinite(x) and math.isfinite(y):
                return (x, y)
        raise self.fail(label, f"'position' must be two numbers [x, y], not {_a(value)}")


def default_layout(
    start: str, rooms: list[str], connections: Iterable[tuple[str, str]]
) -> dict[str, tuple[float, float]]:
    """A plain map: each room in a column by its distance (in rooms) from the start room,
    stacked in file order within the column; rooms not reachable go one column further."""
    neighbours: dict[str, list[str]] = {r: [] for r in rooms}
    for a, b in connections:
        neighbours[a].append(b)
        neighbours[b].append(a)
    order = {r: i for i, r in enumerate(rooms)}
    depth = {start: 0}
    queue = deque([start])
    while queue:
        here = queue.popleft()
        for nxt in sorted(neighbours[here], key=order.__getitem__):
            if nxt not in depth:
                depth[nxt] = depth[here] + 1
                queue.append(nxt)
    far = max(depth.values()) + 1
    rows: dict[int, int] = {}
    out: dict[str, tuple[float, float]] = {}
    for r in sorted(rooms, key=lambda r: (depth.get(r, far), order[r])):
        column = depth.get(r, far)
        row = rows.get(column, 0)
        rows[column] = row + 1
        out[r] = (float(column), float(-row))
    return out


# ---------------------------------------------------------------------------------------------
# Words for messages


def suggest(word: str, candidates: Iterable[str]) -> str:
    close = difflib.get_close_matches(word, list(candidates), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _a(value: object) -> str:
    """A value's TOML type in plain words: "a string ('soda')", "a list"."""
    if isinstance(value, bool):
        return f"{'true' if value else 'false'} (true or false)"
    if isinstance(value, str):
        shown = value if len(value) <= 30 else value[:27] + "..."
        return f"a string ({shown!r})"
    if isinstance(value, int):
        return f"a whole number ({value})"
    if isinstance(value, float):
        return f"a number ({value})"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a table"
    return "a date or time"


def _an(noun: str) -> str:
    return f"{'an' if noun[0] in 'aeiou' else 'a'} {noun}"


def _reserved(word: str) -> str:
    if word in ("open", "closed"):
        return f"'{word}' changes as the robot acts; write closed = true or closed = false"
    if word in ENTRY_KINDS or word == "robot":
        return f"'{word}' is given by the kind of table ([[{word}]]); leave it out"
    return f"'{word}' is a fact the loader or the robot sets, not a category or property"
