"""Generated office worlds: N rooms, M objects and P people, from a seed, as world files.

They exist so that the office dialogs (discard, tour, deliver, ...) can be replayed in worlds
of any size, from 10 to 10,000 entities, to measure how the agent's response time grows with
the world. Every generated world therefore holds the entities the dialogs name (the kitchen,
main office and copy room; the soda, garbage, mug and package; David and Bethany) and, as
far as the sizes allow, the rest of the shipped office world (hallway, conference room,
table, fridge with milk, ...); everything else is random but valid, with words that never
make the dialogs' noun phrases ambiguous (no second soda, garbage or "copy room").

The text follows docs/worlds.md (`domain = "office"`), so a generated world loads with
`teachable.world.worldfile.load_world` and runs with `teachable --world FILE`::

    from teachable.world.worldfile.syntax import MAX_ENTITIES
from teachable.domains.office.worldgen import generate_world
    text = generate_world(rooms=50, objects=900, people=50, seed=1)

The count of entities is rooms + objects + people; the robot (`self`) is not counted."""

from __future__ import annotations

import json
import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from teachable.domains.office.worldwords import (
    COLOURS,
    FIXTURES,
    ITEMS,
    LOCKABLE,
    PEOPLE,
    RECEPTACLES,
    ROOM_NOUNS,
    SURFACES,
)
from teachable.world.worldfile.syntax import MAX_ENTITIES

MIN_ROOMS = 3  # kitchen, main office, copy room: the rooms the dialogs go to
MIN_OBJECTS = 4  # soda, garbage, mug, package: the things the dialogs handle
MIN_PEOPLE = 2  # David and Bethany: whom deliver gives things to
MIN_ENTITIES = MIN_ROOMS + MIN_OBJECTS + MIN_PEOPLE + 1


@dataclass
class _Room:
    id: str
    names: tuple[str, ...] = ()
    categories: tuple[str, ...] = ()
    connects: list[str] = field(default_factory=list)


@dataclass
class _Thing:
    id: str
    kind: str  # "object" | "person"
    names: tuple[str, ...] = ()
    categories: tuple[str, ...] | None = None
    properties: tuple[str, ...] = ()
    place: tuple[str, str] | None = None  # ("in" | "on", id); None when a person holds it
    closed: bool | None = None
    holding: list[str] = field(default_factory=list)


# The shipped office world's rooms, in the order they are kept when fewer rooms are asked for:
# the first three are the ones the dialogs visit.
_CORE_ROOMS: tuple[_Room, ...] = (
    _Room("kitchen"),
    _Room("main-office", categories=("main-office", "office")),
    _Room("copy-room", categories=("copy-room", "room")),
    _Room("hallway", names=("hallway", "hall", "corridor")),
    _Room("conference-room", categories=("conference-room", "room")),
)

# The shipped office world's objects, in the order they are kept; each with where it goes
# (a room or another core object; the first choice that exists is taken).
_CORE_OBJECTS: tuple[tuple[_Thing, tuple[tuple[str, str], ...]], ...] = (
    (_Thing("soda", "object", ("soda", "soda can"), None, ("grabbable",)), (("in", "kitchen"),)),
    (
        _Thing("garbage", "object", ("garbage", "trash", "garbage bin"), None, ("receptacle",)),
        (("in", "kitchen"),),
    ),
    (_Thing("mug", "object", (), None, ("grabbable", "green")), (("in", "kitchen"),)),
    (
        _Thing("package", "object", ("package", "parcel"), None, ("grabbable",)),
        (("on", "table"), ("in", "kitchen")),
    ),
    (_Thing("table", "object", (), None, ("surface",)), (("in", "kitchen"),)),
    (
        _Thing("fridge", "object", ("fridge", "refrigerator"), None, ("openable", "receptacle")),
        (("in", "kitchen"),),
    ),
    (
        _Thing("milk", "object", ("milk", "milk carton"), None, ("grabbable",)),
        (("in", "fridge"),),
    ),
    (_Thing("pantry", "object", (), None, ("openable", "receptacle")), (("in", "kitchen"),)),
    (_Thing("apple", "object", (), None, ("grabbable",)), (("in", "pantry"),)),
    (_Thing("cereal", "object", (), None, ("grabbable",)), (("in", "pantry"),)),
    (_Thing("stapler", "object", (), None, ("grabbable",)), (("in", "copy-room"),)),
    (_Thing("papers", "object", ("papers", "paper"), None, ("grabbable",)), (("in", "copy-room"),)),
    (_Thing("printer", "object", ("printer", "copier")), (("in", "copy-room"),)),
    (_Thing("desk", "object", (), None, ("surface",)), (("in", "main-office"),)),
    (_Thing("book", "object", (), None, ("grabbable",)), (("on", "desk"),)),
    (
        _Thing("box", "object", (), None, ("grabbable", "receptacle", "red")),
        (("in", "conference-room"), ("in", "kitchen")),
    ),
)

_CORE_PEOPLE: tuple[tuple[str, str, tuple[str, ...]], ...] = (
    ("david", "David", ("main-office",)),
    ("bethany", "Bethany", ("conference-room", "main-office")),
)


def split_entities(entities: int) -> tuple[int, int, int]:
    """Rooms, objects and people for a world of `entities` entities: about one room and one
    person per twenty entities (so rooms hold some eighteen objects each, like an office), and
    at least what the dialogs need."""
    if entities < MIN_ENTITIES - 1:
        raise ValueError(
            f"a generated world has at least {MIN_ENTITIES - 1} entities "
            f"({MIN_ROOMS} rooms, {MIN_OBJECTS} objects, {MIN_PEOPLE} people), not {entities}"
        )
    rooms = max(MIN_ROOMS, entities // 20)
    people = max(MIN_PEOPLE, entities // 20)
    return rooms, entities - rooms - people, people


def generate_world(
    rooms: int, objects: int, people: int, seed: int = 0, name: str | None = None
) -> str:
    """The text of a world file with these many rooms, objects and people.

    The same arguments give the same text. Raises ValueError when a count is below what the
    dialogs need (3 rooms, 4 objects, 2 people) or the world would be absurdly large."""
    for what, n, least in (
        ("rooms", rooms, MIN_ROOMS),
        ("objects", objects, MIN_OBJECTS),
        ("people", people, MIN_PEOPLE),
    ):
        if n < least:
            raise ValueError(f"a generated world needs at least {least} {what}, not {n}")
    if rooms + objects + people > MAX_ENTITIES:
        raise ValueError(f"a generated world has at most {MAX_ENTITIES} entities")
    rng = random.Random(seed)
    room_list = _rooms(rooms, rng)
    things = _objects(objects, room_list, rng)
    persons = _people(people, room_list, things, rng)
    title = name or f"generated-{rooms}r-{objects}o-{people}p-s{seed}"
    return _render(title, seed, room_list, things, persons)


def write_world(path: str | Path, rooms: int, objects: int, people: int, seed: int = 0) -> Path:
    """Generate a world and write it to `path` (its name is the file's stem)."""
    out = Path(path)
    out.write_text(generate_world(rooms, objects, people, seed, name=out.stem), encoding="utf-8")
    return out


# -- the parts -----------------------------------------------------------------------------


def _rooms(n: int, rng: random.Random) -> list[_Room]:
    """The core rooms (a hallway joins them when there is one), then random rooms, each
    joined to an earlier one so that every room can be reached, and a few extra doors."""
    core = [_Room(r.id, r.names, r.categories) for r in _CORE_ROOMS[: min(n, len(_CORE_ROOMS))]]
    ids = {r.id for r in core}
    hub = "hallway" if "hallway" in ids else "kitchen"
    by_id = {r.id: r for r in core}
    for r in core:
        if r.id != hub:
            _connect(by_id[hub], r)
    rooms = list(core)
    counters: dict[str, int] = {}
    for _ in range(n - len(core)):
        noun = rng.choice(ROOM_NOUNS)
        counters[noun] = counters.get(noun, 0) + 1
        room = _Room(f"{noun}-{counters[noun]}", (f"{noun} {counters[noun]}",), (noun,))
        _connect(room, rng.choice(rooms))
        rooms.append(room)
    for _ in range(len(rooms) // 10):
        a, b = rng.sample(rooms, 2)
        if b.id not in a.connects and a.id not in b.connects:
            _connect(a, b)
    return rooms


def _connect(a: _Room, b: _Room) -> None:
    a.connects.append(b.id)  # connections are symmetric: one side is enough


def _objects(n: int, rooms: Sequence[_Room], rng: random.Random) -> list[_Thing]:
    room_ids = [r.id for r in rooms]
    things: list[_Thing] = []
    present = set(room_ids)
    for template, places in _CORE_OBJECTS[: min(n, len(_CORE_OBJECTS))]:
        place = next(((rel, where) for rel, where in places if where in present), None)
        if place is None:
            place = ("in", rng.choice(room_ids))
        things.append(
            _Thing(
                template.id,
                "object",
                template.names,
                template.categories,
                template.properties,
                place,
                True if "openable" in template.properties else None,
            )
        )
        present.add(template.id)
    receptacles: list[str] = []
    surfaces: list[str] = []
    counters: dict[str, int] = {}
    for _ in range(n - len(things)):
        roll = rng.random()
        properties: list[str] = []
        closed: bool | None = None
        if roll < 0.08:
            noun = rng.choice(RECEPTACLES)
            properties.append("receptacle")
        elif roll < 0.12:
            noun = rng.choice(LOCKABLE)
            properties += ["openable", "receptacle"]
            closed = rng.random() < 0.5
        elif roll < 0.18:
            noun = rng.choice(SURFACES)
            properties.append("surface")
        elif roll < 0.28:
            noun = rng.choice(FIXTURES)
        else:
            noun = rng.choice(ITEMS)
            properties.append("grabbable")
        if rng.random() < 0.3:
            properties.append(rng.choice(COLOURS))
        counters[noun] = counters.get(noun, 0) + 1
        k = counters[noun]
        thing = _Thing(f"{noun}-{k}", "object", (f"{noun} {k}",), (noun,), tuple(properties))
        thing.closed = closed
        if "grabbable" in properties:
            where = rng.random()
            if where < 0.15 and receptacles:
                thing.place = ("in", rng.choice(receptacles))
            elif where < 0.3 and surfaces:
                thing.place = ("on", rng.choice(surfaces))
            else:
                thing.place = ("in", rng.choice(room_ids))
        else:
            # containers and furniture stand in rooms, so containment never nests deeper
            # than one level and can have no cycle
            thing.place = ("in", rng.choice(room_ids))
            if "receptacle" in properties:
                receptacles.append(thing.id)
            if "surface" in properties:
                surfaces.append(thing.id)
        things.append(thing)
    return things


def _people(
    n: int, rooms: Sequence[_Room], things: list[_Thing], rng: random.Random
) -> list[_Thing]:
    room_ids = {r.id for r in rooms}
    persons: list[_Thing] = []
    for pid, shown, homes in _CORE_PEOPLE[:n]:
        home = next((h for h in homes if h in room_ids), rng.choice(sorted(room_ids)))
        persons.append(_Thing(pid, "person", (shown,), place=("in", home)))
    counters: dict[str, int] = {}
    free_items = [
        t
        for t in things
        if "grabbable" in t.properties
        and t.place is not None
        and t.place[0] == "in"
        and t.place[1] in room_ids
        and not _is_core(t.id)
    ]
    ordered_rooms = [r.id for r in rooms]
    for _ in range(n - len(persons)):
        first = rng.choice(PEOPLE)
        counters[first] = counters.get(first, 0) + 1
        k = counters[first]
        person = _Thing(
            f"{first}-{k}",
            "person",
            (f"{first.title()} {k}",),
            place=("in", rng.choice(ordered_rooms)),
        )
        if free_items and rng.random() < 0.2:
            item = free_items.pop(rng.randrange(len(free_items)))
            item.place = None  # held: neither in nor on
            person.holding.append(item.id)
        persons.append(person)
    return persons


def _is_core(entity_id: str) -> bool:
    return any(t.id == entity_id for t, _ in _CORE_OBJECTS)


# -- writing TOML ----------------------------------------------------------------------------


def _s(text: str) -> str:
    """A TOML basic string (JSON's escapes are valid TOML for these ASCII ids and names)."""
    return json.dumps(text)


def _list(items: Sequence[str]) -> str:
    return "[" + ", ".join(_s(i) for i in items) + "]"


def _render(
    title: str,
    seed: int,
    rooms: Sequence[_Room],
    things: Sequence[_Thing],
    people: Sequence[_Thing],
) -> str:
    lines = [
        f"# Generated by teachable.domains.office.worldgen (seed {seed}): {len(rooms)} rooms, "
        f"{len(things)} objects, {len(people)} people.",
        f"name = {_s(title)}",
        'domain = "office"',
        f"description = {_s(f'A generated office of {len(rooms)} rooms.')}",
        "",
        "[robot]",
        'start = "kitchen"',
    ]
    for r in rooms:
        lines += ["", "[[location]]", f"id = {_s(r.id)}"]
        if r.names:
            lines.append(f"names = {_list(r.names)}")
        if r.categories:
            lines.append(f"categories = {_list(r.categories)}")
        if r.connects:
            lines.append(f"connects = {_list(r.connects)}")
    for t in things:
        lines += ["", "[[object]]", f"id = {_s(t.id)}"]
        if t.names:
            lines.append(f"names = {_list(t.names)}")
        if t.categories is not None:
            lines.append(f"categories = {_list(t.categories)}")
        if t.properties:
            lines.append(f"properties = {_list(t.properties)}")
        if t.closed is not None:
            lines.append(f"closed = {'true' if t.closed else 'false'}")
        if t.place is not None:
            lines.append(f"{t.place[0]} = {_s(t.place[1])}")
    for p in people:
        lines += ["", "[[person]]", f"id = {_s(p.id)}", f"names = {_list(p.names)}"]
        assert p.place is not None
        lines.append(f"in = {_s(p.place[1])}")
        if p.holding:
            lines.append(f"holding = {_list(p.holding)}")
    return "\n".join(lines) + "\n"
