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
(`object 'soda'`, `location 'kitchen'`, `[robot]`, `top level`) and what is wrong.

This module is the face: `load_world` and `parse_world`. Behind it, `syntax` says what a file
may hold, `fields` reads one field with its type checked, `entries` reads one table into an
entry, `references` checks the entries against each other, `reader` makes the `World` of a
whole document, `layout` draws a map when no positions are given, and `wording` has the words
of the messages. Shipped worlds are found by name in `teachable.domains.worlds`."""

from __future__ import annotations

from pathlib import Path

from teachable import kept
from teachable.errors import WorldFileError
from teachable.world.entities import World
from teachable.world.worldfile.layout import default_layout
from teachable.world.worldfile.reader import Reader
from teachable.world.worldfile.syntax import (
    ENTRY_KINDS,
    FIELDS,
    ID_RULE,
    RESERVED,
    ROBOT_NAMES,
    TOP_LEVEL_KEYS,
)

__all__ = [
    "ENTRY_KINDS",
    "FIELDS",
    "ID_RULE",
    "RESERVED",
    "ROBOT_NAMES",
    "TOP_LEVEL_KEYS",
    "default_layout",
    "load_world",
    "parse_world",
]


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
        doc = kept.toml(text)
    except ValueError as e:  # tomllib's TOMLDecodeError
        raise WorldFileError(source, "", f"not valid TOML: {e}") from None
    except RecursionError:
        raise WorldFileError(source, "", "not valid TOML: nested too deeply") from None
    return Reader(source).read(doc)
