"""World files: the shipped office world, every fault's message, and fuzzing."""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import teachable.domains
from teachable.domains.worlds import DEFAULT_WORLD, find_world, shipped_worlds
from teachable.errors import WorldFileError
from teachable.world.atoms import atom, parse_atom
from teachable.world.entities import SELF, World
from teachable.world.worldfile import load_world, parse_world
from teachable.world.worldfile.wording import an

DOMAINS_DIR = Path(teachable.domains.__file__).resolve().parent

ROOMS = ("kitchen", "main-office", "copy-room", "conference-room", "hallway")


@pytest.fixture(scope="module")
def office() -> World:
    return load_world(find_world(DEFAULT_WORLD))


# --- The shipped office world ----------------------------------------------------------------


def test_default_world_is_the_shipped_office() -> None:
    path = find_world(DEFAULT_WORLD)
    assert path == DOMAINS_DIR / "office" / "worlds" / "office.toml"
    assert path.is_file()
    assert "office" in shipped_worlds()


def test_office_header(office: World) -> None:
    assert office.name == "office"
    assert office.domain == "office"
    assert office.source == str(find_world("office"))


def test_office_has_the_required_entities(office: World) -> None:
    kinds = {e.id: e.kind for e in office.entities.values()}
    for room in ROOMS:
        assert kinds[room] == "location"
    for thing in (
        "soda",
        "garbage",
        "fridge",
        "milk",
        "table",
        "package",
        "pantry",
        "mug",
        "stapler",
        "papers",
        "printer",
    ):
        assert kinds[thing] == "object"
    assert kinds["david"] == kinds["bethany"] == "person"
    assert kinds[SELF] == "robot"


def test_office_rooms_connect_through_the_hallway(office: World) -> None:
    expected = {tuple(sorted(("hallway", r))) for r in ROOMS if r != "hallway"}
    assert office.connections == expected
    static = office.static_state()
    assert atom("connected", "kitchen", "hallway") in static
    assert atom("connected", "hallway", "kitchen") in static
    assert atom("connected", "kitchen", "copy-room") not in static


def test_office_initial_state(office: World) -> None:
    expected = {
        atom("at", SELF, "kitchen"),
        atom("arm-free", SELF),
        atom("in", "soda", "kitchen"),
        atom("in", "garbage", "kitchen"),
        atom("in", "fridge", "kitchen"),
        atom("closed", "fridge"),
        atom("in", "milk", "fridge"),
        atom("in", "table", "kitchen"),
        atom("on", "package", "table"),
        atom("in", "pantry", "kitchen"),
        atom("closed", "pantry"),
        atom("in", "mug", "kitchen"),
        atom("in", "stapler", "copy-room"),
        atom("in", "papers", "copy-room"),
        atom("in", "printer", "copy-room"),
        atom("in", "david", "main-office"),
        atom("in", "bethany", "conference-room"),
    }
    assert expected <= office.initial
    assert atom("open", "garbage") not in office.initial
    assert atom("closed", "garbage") not in office.initial
    assert not any(a.pred in ("visible", "near", "grabbed") for a in office.initial)
    # every openable object is either open or closed, never both
    for e in office.entities.values():
        if "openable" in e.properties:
            facts = {atom("open", e.id), atom("closed", e.id)} & office.initial
            assert len(facts) == 1


def test_office_properties(office: World) -> None:
    static = office.static_state()
    present = [
        "grabbable(soda)",
        "soda(soda)",
        "object(soda)",
        "garbage(garbage)",
        "receptacle(garbage)",
        "openable(fridge)",
        "receptacle(fridge)",
        "grabbable(milk)",
        "surface(table)",
        "grabbable(package)",
        "openable(pantry)",
        "receptacle(pantry)",
        "grabbable(mug)",
        "green(mug)",
        "grabbable(stapler)",
        "grabbable(papers)",
        "person(david)",
        "person(bethany)",
        "location(kitchen)",
        "robot(self)",
    ]
    absent = ["openable(garbage)", "grabbable(table)", "grabbable(printer)", "object(david)"]
    for text in present:
        assert parse_atom(text) in static, text
    for text in absent:
        assert parse_atom(text) not in static, text


def test_office_names(office: World) -> None:
    e = office.entities
    assert e["copy-room"].names[0] == "copy room"
    assert e["main-office"].names[0] == "main office"
    assert e["conference-room"].names[0] == "conference room"
    assert e["david"].names == ("David",)
    assert e["david"].describe() == "David"
    assert e["bethany"].describe() == "Bethany"
    assert e["soda"].describe() == "the soda"
    assert e["main-office"].describe() == "the main office"
    assert e[SELF].describe() == "me"
    assert "you" in e[SELF].names


def test_office_has_one_soda_garbage_and_mug(office: World) -> None:
    for category in ("soda", "garbage", "mug"):
        holders = [e.id for e in office.entities.values() if category in e.categories]
        assert holders == [category]
        named = [e.id for e in office.entities.values() if category in e.words]
        assert named == [category]


def test_office_kitchen_holds_only_soda_package_mug_in_the_open(office: World) -> None:
    """Grabbable things in the kitchen, not hidden in a closed container."""
    parent = {a.args[0]: a.args[1] for a in office.initial if a.pred in ("in", "on")}
    closed = {a.args[0] for a in office.initial if a.pred == "closed"}
    loose = set()
    for e in office.entities.values():
        if "grabbable" not in e.properties:
            continue
        x, hidden = e.id, False
        while x in parent:
            if parent[x] in closed and atom("in", x, parent[x]) in office.initial:
                hidden = True
            x = parent[x]
        if x == "kitchen" and not hidden:
            loose.add(e.id)
    assert loose == {"soda", "package", "mug"}


def test_office_positions(office: World) -> None:
    positions = office.positions
    assert isinstance(positions, dict)
    assert set(positions) == set(ROOMS)
    assert all(isinstance(p, tuple) and len(p) == 2 for p in positions.values())


# --- A small valid world, and faults made from it ----------------------------------------------

TINY = """\
name = "tiny"
domain = "office"

[robot]
start = "kitchen"

[[location]]
id = "kitchen"
connects = ["hallway"]

[[location]]
id = "hallway"

[[object]]
id = "soda"
properties = ["grabbable"]
in = "kitchen"

[[object]]
id = "fridge"
properties = ["openable", "receptacle"]
in = "kitchen"

[[object]]
id = "table"
properties = ["surface"]
in = "kitchen"

[[person]]
id = "david"
in = "hallway"
"""


def write(tmp_path: Path, text: str, name: str = "world.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def fault(tmp_path: Path, text: str) -> WorldFileError:
    path = write(tmp_path, text)
    with pytest.raises(WorldFileError) as info:
        load_world(path)
    err = info.value
    assert err.path == str(path)
    assert str(path) in str(err)
    return err


def test_tiny_world_loads_with_defaults(tmp_path: Path) -> None:
    world = load_world(write(tmp_path, TINY))
    e = world.entities
    assert world.name == "tiny"
    assert e["soda"].names == ("soda",)
    assert e["soda"].categories == ("soda",)
    assert e["david"].names == ("David",)
    assert e["david"].categories == ()
    assert e["david"].proper and not e["soda"].proper
    assert atom("closed", "fridge") in world.initial  # openable things start closed
    assert atom("in", "david", "hallway") in world.initial
    assert world.connections == {("hallway", "kitchen")}


def test_name_defaults_to_the_file_name(tmp_path: Path) -> None:
    text = TINY.replace('name = "tiny"\n', "")
    assert load_world(write(tmp_path, text, "lab.toml")).name == "lab"


def test_default_layout_when_no_position_is_given(tmp_path: Path) -> None:
    text = TINY + '\n[[location]]\nid = "lab"\nconnects = ["hallway"]\n'
    positions = load_world(write(tmp_path, text)).positions
    assert isinstance(positions, dict)
    assert positions["kitchen"] == (0.0, 0.0)
    assert positions["hallway"][0] == 1.0
    assert positions["lab"][0] == 2.0
    assert len(set(positions.values())) == 3


def test_multiword_ids_give_names_and_categories(tmp_path: Path) -> None:
    text = TINY + (
        '\n[[object]]\nid = "red-box"\nproperties = ["red"]\nin = "kitchen"\n'
        '\n[[person]]\nid = "mary-ann"\nin = "kitchen"\n'
    )
    e = load_world(write(tmp_path, text)).entities
    assert e["red-box"].names == ("red box",)
    assert e["red-box"].categories == ("box",)
    assert e["mary-ann"].names == ("Mary Ann",)
    assert e["mary-ann"].describe() == "Mary Ann"


def test_holding_open_and_positions(tmp_path: Path) -> None:
    text = (
        TINY.replace('in = "hallway"\n', 'in = "hallway"\nholding = ["cup"]\n')
        .replace('id = "kitchen"\n', 'id = "kitchen"\nposition = [0, 0]\n')
        .replace('id = "hallway"\n', 'id = "hallway"\nposition = [2.5, -1]\n')
        .replace(
            'properties = ["openable", "receptacle"]\n', 'properties = ["openable"]\nopen = true\n'
        )
        + '\n[[object]]\nid = "cup"\nproperties = ["grabbable"]\n'
    )
    world = load_world(write(tmp_path, text))
    assert atom("holding", "david", "cup") in world.initial
    assert atom("open", "fridge") in world.initial
    assert world.positions == {"kitchen": (0.0, 0.0), "hallway": (2.5, -1.0)}


def test_parse_world_names_its_source() -> None:
    with pytest.raises(WorldFileError, match=r"^<text>: "):
        parse_world("name = ", "<text>")
    assert parse_world(TINY, "<text>").source == "<text>"


def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nowhere.toml"
    with pytest.raises(WorldFileError) as info:
        load_world(path)
    assert str(path) in str(info.value)
    assert "no such file" in str(info.value)


def test_directory_is_not_a_world_file(tmp_path: Path) -> None:
    with pytest.raises(WorldFileError, match="is a directory"):
        load_world(tmp_path)


def test_not_utf8(tmp_path: Path) -> None:
    path = tmp_path / "w.toml"
    path.write_bytes(b'name = "\xff\xfe"\n')
    with pytest.raises(WorldFileError, match="not UTF-8"):
        load_world(path)


def test_not_toml_gives_line_and_column(tmp_path: Path) -> None:
    err = fault(tmp_path, 'name = "x"\ndomain = "office"\n[robot\nstart = "kitchen"\n')
    assert "not valid TOML" in str(err)
    assert "line 3" in str(err)
    assert "column" in str(err)


# (replace this, with this) in TINY, or add this at the end; the entry; words of the problem.
Case = tuple[str, str, str, tuple[str, ...]]
_FIELD = '[[object]]\nid = "mug"\nin = "kitchen"\n'

FAULTS: dict[str, Case] = {
    "unknown top-level key": (
        'name = "tiny"',
        'name = "tiny"\nobjects = []',
        "top level",
        ("unknown key 'objects'", "did you mean 'object'"),
    ),
    "missing domain": ('domain = "office"\n', "", "top level", ("has no domain",)),
    "bad domain": ('domain = "office"', 'domain = "Office!"', "top level", ("'Office!'",)),
    "name not a string": ('name = "tiny"', "name = 3", "top level", ("'name' must be a string",)),
    "entry without id": ("", '[[object]]\nin = "kitchen"\n', "[[object]] #4", ("has no id",)),
    "id not a string": (
        "",
        "[[location]]\nid = 7\n",
        "[[location]] #3",
        ("'id' must be a string",),
    ),
    "duplicate id": (
        "",
        '[[object]]\nid = "soda"\nin = "kitchen"\n',
        "object 'soda'",
        ("'soda' is already used by an object", "unique"),
    ),
    "duplicate id across kinds": (
        "",
        '[[object]]\nid = "kitchen"\nin = "hallway"\n',
        "object 'kitchen'",
        ("already used by a location",),
    ),
    "bad id characters": (
        "",
        '[[object]]\nid = "Soda Can"\nin = "kitchen"\n',
        "object 'Soda Can'",
        ("not valid", "lower-case words joined by hyphens"),
    ),
    "id self": (
        "",
        '[[object]]\nid = "self"\nin = "kitchen"\n',
        "object 'self'",
        ("robot",),
    ),
    "unknown field": (
        "",
        _FIELD + 'colour = "red"\n',
        "object 'mug'",
        ("unknown field 'colour'", "fields id, names"),
    ),
    "field of another kind": (
        "",
        _FIELD + 'connects = ["hallway"]\n',
        "object 'mug'",
        ("unknown field 'connects'",),
    ),
    "unknown robot field": (
        'start = "kitchen"',
        'start = "kitchen"\nstrat = 1',
        "[robot]",
        ("unknown field 'strat'", "did you mean 'start'"),
    ),
    "names a string": (
        "",
        _FIELD + 'names = "mug"\n',
        "object 'mug'",
        ("'names' must be a list of strings", "not a string ('mug')"),
    ),
    "names empty": ("", _FIELD + "names = []\n", "object 'mug'", ("'names' is empty",)),
    "properties hold a number": (
        "",
        _FIELD + "properties = [1]\n",
        "object 'mug'",
        ("'properties' must hold only strings", "a whole number (1)"),
    ),
    "property not an id": (
        "",
        _FIELD + 'properties = ["Green"]\n',
        "object 'mug'",
        ("'properties' holds 'Green'",),
    ),
    "reserved property": (
        "",
        _FIELD + 'properties = ["closed"]\n',
        "object 'mug'",
        ("'closed'", "closed = true"),
    ),
    "reserved category": (
        "",
        _FIELD + 'categories = ["person"]\n',
        "object 'mug'",
        ("'person' is given by the kind",),
    ),
    "in a list": (
        'properties = ["grabbable"]\nin = "kitchen"',
        'properties = ["grabbable"]\nin = ["kitchen"]',
        "object 'soda'",
        ("'in' must be a string, not a list",),
    ),
    "closed not a boolean": (
        'properties = ["openable", "receptacle"]',
        'properties = ["openable", "receptacle"]\nclosed = "yes"',
        "object 'fridge'",
        ("'closed' must be true or false", "a string ('yes')"),
    ),
    "bad position": (
        'id = "hallway"',
        'id = "hallway"\nposition = [1]',
        "location 'hallway'",
        ("two numbers [x, y]",),
    ),
    "position only on some rooms": (
        'id = "hallway"',
        'id = "hallway"\nposition = [1, 2]',
        "location 'kitchen'",
        ("has no position while other locations have one",),
    ),
    "unknown reference": (
        "",
        '[[object]]\nid = "mug"\nin = "kichen"\n',
        "object 'mug'",
        ("no location or receptacle 'kichen' exists", "did you mean 'kitchen'"),
    ),
    "unknown surface": (
        "",
        '[[object]]\nid = "mug"\non = "tabel"\n',
        "object 'mug'",
        ("no surface 'tabel' exists", "did you mean 'table'"),
    ),
    "on a thing that is not a surface": (
        "",
        '[[object]]\nid = "mug"\non = "fridge"\n',
        "object 'mug'",
        ("'fridge' is not a surface", 'in = "fridge"'),
    ),
    "on a location": (
        "",
        '[[object]]\nid = "mug"\non = "kitchen"\n',
        "object 'mug'",
        ("'kitchen' is not a surface",),
    ),
    "in a thing that is not a receptacle": (
        "",
        '[[object]]\nid = "mug"\nin = "soda"\n',
        "object 'mug'",
        ("'soda' is neither a location nor a receptacle",),
    ),
    "in a surface": (
        "",
        '[[object]]\nid = "mug"\nin = "table"\n',
        "object 'mug'",
        ("'table' is neither a location nor a receptacle", 'on = "table"'),
    ),
    "in a person": (
        "",
        '[[object]]\nid = "mug"\nin = "david"\n',
        "object 'mug'",
        ("'david' is a person", "holding"),
    ),
    "both in and on": (
        "",
        '[[object]]\nid = "mug"\nin = "kitchen"\non = "table"\n',
        "object 'mug'",
        ("both 'in' and 'on'",),
    ),
    "no place": ("", '[[object]]\nid = "mug"\n', "object 'mug'", ("has no place",)),
    "containment cycle": (
        "",
        '[[object]]\nid = "box"\nproperties = ["receptacle"]\nin = "crate"\n'
        '[[object]]\nid = "crate"\nproperties = ["receptacle"]\nin = "box"\n',
        "object 'box'",
        ("containment cycle", "box is in crate", "crate is in box"),
    ),
    "in itself": (
        "",
        '[[object]]\nid = "box"\nproperties = ["receptacle"]\nin = "box"\n',
        "object 'box'",
        ("containment cycle", "box is in box"),
    ),
    "closed on something not openable": (
        'properties = ["grabbable"]\nin = "kitchen"',
        'properties = ["grabbable"]\nin = "kitchen"\nclosed = true',
        "object 'soda'",
        ("has 'closed' but is not openable", '"openable"'),
    ),
    "open on something not openable": (
        'properties = ["grabbable"]\nin = "kitchen"',
        'properties = ["grabbable"]\nin = "kitchen"\nopen = false',
        "object 'soda'",
        ("has 'open' but is not openable",),
    ),
    "both closed and open": (
        'properties = ["openable", "receptacle"]',
        'properties = ["openable", "receptacle"]\nclosed = true\nopen = true',
        "object 'fridge'",
        ("both 'closed' and 'open'",),
    ),
    "person in an object": (
        'id = "david"\nin = "hallway"',
        'id = "david"\nin = "fridge"',
        "person 'david'",
        ("'in' names 'fridge', which is an object, not a location",),
    ),
    "person nowhere": (
        'id = "david"\nin = "hallway"',
        'id = "david"',
        "person 'david'",
        ("has no 'in'",),
    ),
    "person in an unknown room": (
        'id = "david"\nin = "hallway"',
        'id = "david"\nin = "halway"',
        "person 'david'",
        ("no location 'halway' exists", "did you mean 'hallway'"),
    ),
    "holding an unknown object": (
        'id = "david"\nin = "hallway"',
        'id = "david"\nin = "hallway"\nholding = ["sodda"]',
        "person 'david'",
        ("no object 'sodda' exists", "did you mean 'soda'"),
    ),
    "holding a location": (
        'id = "david"\nin = "hallway"',
        'id = "david"\nin = "hallway"\nholding = ["kitchen"]',
        "person 'david'",
        ("'holding' names 'kitchen', which is a location, not an object",),
    ),
    "held and placed": (
        'id = "david"\nin = "hallway"',
        'id = "david"\nin = "hallway"\nholding = ["soda"]',
        "object 'soda'",
        ("is held by David", "also has 'in'"),
    ),
    "held twice": (
        'id = "david"\nin = "hallway"',
        'id = "david"\nin = "hallway"\nholding = ["cup"]\n'
        '[[person]]\nid = "bethany"\nin = "hallway"\nholding = ["cup"]\n'
        '[[object]]\nid = "cup"',
        "person 'bethany'",
        ("'cup' is already held by David",),
    ),
    "connects to a non-location": (
        'connects = ["hallway"]',
        'connects = ["hallway", "soda"]',
        "location 'kitchen'",
        ("'connects' names 'soda', which is an object, not a location",),
    ),
    "connects to nothing known": (
        'connects = ["hallway"]',
        'connects = ["hallway", "lobby"]',
        "location 'kitchen'",
        ("no location 'lobby' exists",),
    ),
    "connects to itself": (
        'connects = ["hallway"]',
        'connects = ["kitchen"]',
        "location 'kitchen'",
        ("connects to itself",),
    ),
    "robot start not a location": (
        'start = "kitchen"',
        'start = "soda"',
        "[robot]",
        ("'start' names 'soda', which is an object, not a location",),
    ),
    "robot start unknown": (
        'start = "kitchen"',
        'start = "kichen"',
        "[robot]",
        ("no location 'kichen' exists", "did you mean 'kitchen'"),
    ),
    "robot without start": ('start = "kitchen"', "", "[robot]", ("has no start",)),
    "robot not a table": (
        '[robot]\nstart = "kitchen"\n',
        'robot = "kitchen"\n',
        "[robot]",
        ("must be a table",),
    ),
    "missing robot": ('[robot]\nstart = "kitchen"\n', "", "[robot]", ("is missing",)),
}


def _apply(case: Case) -> str:
    old, new, _, _ = case
    if not old:
        return TINY + "\n" + new
    assert old in TINY, old
    return TINY.replace(old, new, 1)


@pytest.mark.parametrize("case", FAULTS, ids=str)
def test_fault_names_file_entry_and_problem(tmp_path: Path, case: str) -> None:
    text = _apply(FAULTS[case])
    _, _, entry, words = FAULTS[case]
    err = fault(tmp_path, text)
    assert err.entry == entry
    message = str(err)
    assert f": {entry}: " in message
    for w in words:
        assert w in message, (w, message)


def test_object_written_as_one_table(tmp_path: Path) -> None:
    text = TINY.split("[[object]]")[0] + '[object]\nid = "soda"\nin = "kitchen"\n'
    err = fault(tmp_path, text)
    assert err.entry == "top level"
    assert "'object' must be written as [[object]] tables, one per object" in str(err)


def test_articles_in_messages_follow_the_sound_of_the_word() -> None:
    assert [an(w) for w in ("object", "location", "unicorn", "hour")] == [
        "an object",
        "a location",
        "a unicorn",
        "an hour",
    ]


# --- find_world ---------------------------------------------------------------------------------


def test_find_world_uses_an_existing_path_as_is(tmp_path: Path) -> None:
    path = write(tmp_path, TINY)
    assert find_world(str(path)) == path


def test_find_world_unknown_name_lists_shipped_worlds() -> None:
    with pytest.raises(WorldFileError) as info:
        find_world("ofice")
    message = str(info.value)
    assert message.startswith("ofice: ")
    assert "shipped worlds: " in message and "office" in message
    assert "did you mean 'office'" in message


def test_find_world_missing_path(tmp_path: Path) -> None:
    with pytest.raises(WorldFileError, match="no such file"):
        find_world(str(tmp_path / "missing.toml"))


# --- Fuzzing: anything gives a World or a WorldFileError, never another exception ---------------


def _loads_or_world_file_error(path: Path) -> None:
    try:
        world = load_world(path)
    except WorldFileError as err:
        assert str(path) in str(err)
    else:
        assert SELF in world.entities


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.binary(max_size=300))
def test_random_bytes(tmp_path_factory: pytest.TempPathFactory, data: bytes) -> None:
    path = tmp_path_factory.mktemp("bytes") / "w.toml"
    path.write_bytes(data)
    _loads_or_world_file_error(path)


@settings(max_examples=150, deadline=None)
@given(text=st.text(max_size=300))
def test_random_text(text: str) -> None:
    try:
        parse_world(text, "<fuzz>")
    except WorldFileError as err:
        assert str(err).startswith("<fuzz>: ")


# TOML-ish documents: real keys and plausible values, put together at random.
_IDS = ["kitchen", "hallway", "soda", "fridge", "table", "david", "self", "kichen", "Bad Id", ""]
_KEYS = sorted(
    {
        k
        for fields in (
            ("id", "names", "categories", "properties", "proper", "connects", "position"),
            ("in", "on", "closed", "open", "holding", "start"),
        )
        for k in fields
    }
    | {"colour"}
)
_scalar = st.one_of(
    st.sampled_from(_IDS),
    st.text(max_size=8),
    st.booleans(),
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
)
_value = st.one_of(
    _scalar, st.lists(_scalar, max_size=3), st.lists(st.sampled_from(_IDS), max_size=3)
)
_table = st.dictionaries(st.sampled_from(_KEYS), _value, max_size=5)
_document = st.fixed_dictionaries(
    {},
    optional={
        "name": _value,
        "domain": st.one_of(st.just("office"), _value),
        "robot": st.one_of(_table, _value),
        "location": st.lists(_table, max_size=3),
        "object": st.lists(_table, max_size=3),
        "person": st.lists(_table, max_size=2),
        "stray": _value,
    },
)


def _toml_value(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "nan" if value != value else repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return json.dumps(value, ensure_ascii=False)


def _toml(doc: dict[str, object]) -> str:
    def lines(table: dict[str, object]) -> Iterator[str]:
        for key, value in table.items():
            yield f"{json.dumps(key)} = {_toml_value(value)}"

    out: list[str] = []
    tables: list[tuple[str, dict[str, object]]] = []
    for key, value in doc.items():
        if isinstance(value, dict):
            tables.append((f"[{key}]", value))
        elif key in ("location", "object", "person") and isinstance(value, list):
            tables.extend((f"[[{key}]]", item) for item in value)
        else:
            out.extend(lines({key: value}))
    for header, table in tables:
        out.append(header)
        out.extend(lines(table))
    return "\n".join(out) + "\n"


@settings(max_examples=300, deadline=None)
@given(doc=_document)
def test_random_toml_documents(doc: dict[str, object]) -> None:
    try:
        world = parse_world(_toml(doc), "<fuzz>")
    except WorldFileError as err:
        assert str(err).startswith("<fuzz>: ")
        assert err.problem
    else:
        assert SELF in world.entities


def test_the_example_in_the_docs_is_a_valid_world() -> None:
    docs = Path(__file__).resolve().parents[1] / "docs" / "worlds.md"
    blocks = re.findall(r"```toml\n(.*?)```", docs.read_text(encoding="utf-8"), re.S)
    assert len(blocks) == 1
    world = parse_world(blocks[0], str(docs))
    assert world.name == "lab"
    assert atom("holding", "alice", "notebook") in world.initial


def test_a_world_larger_than_supported_is_refused_before_it_is_read(tmp_path: Path) -> None:
    from teachable.world.worldfile.syntax import MAX_ENTITIES

    extra = "".join(
        f'\n[[object]]\nid = "thing-{i}"\nin = "kitchen"\n' for i in range(MAX_ENTITIES)
    )
    err = fault(tmp_path, TINY + extra)
    assert err.entry == "top level"
    assert f"holds {MAX_ENTITIES + 6:,} entities" in err.problem  # TINY holds six
    assert f"at most {MAX_ENTITIES:,}" in err.problem and "docs/worlds.md" in err.problem


@pytest.mark.parametrize("value", ["[nan, 1.0]", "[0.0, inf]", "[-inf, nan]"])
def test_a_position_that_is_not_finite_says_so(tmp_path: Path, value: str) -> None:
    text = TINY.replace('id = "hallway"\n', f'id = "hallway"\nposition = {value}\n').replace(
        'connects = ["hallway"]\n', 'connects = ["hallway"]\nposition = [0.0, 0.0]\n'
    )
    err = fault(tmp_path, text)
    assert "two finite numbers" in err.problem and "not a list" not in err.problem
