"""Reading one field of a table with its type checked: a string, an id, true or false, a
list of strings or ids, names, a position. Every fault is a WorldFileError naming the entry."""

from __future__ import annotations

import math
from collections.abc import Mapping

from teachable.errors import WorldFileError
from teachable.world.worldfile.syntax import ID, ID_RULE
from teachable.world.worldfile.wording import a_value


class FieldReader:
    """The typed fields of the tables of one world file, `source`."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, entry: str, problem: str) -> WorldFileError:
        return WorldFileError(self.source, entry, problem)

    def string(self, table: Mapping[str, object], key: str, label: str) -> str | None:
        value = table.get(key)
        if value is None:
            return None
        if not isinstance(value, str):
            raise self.fail(label, f"'{key}' must be a string, not {a_value(value)}")
        return value

    def ident(self, table: Mapping[str, object], key: str, label: str) -> str | None:
        value = self.string(table, key, label)
        if value is not None and not ID.fullmatch(value):
            raise self.fail(label, f"'{key}' names {value!r}, which is not an id; {ID_RULE}")
        return value

    def boolean(self, table: Mapping[str, object], key: str, label: str) -> bool | None:
        value = table.get(key)
        if value is None or isinstance(value, bool):
            return value
        raise self.fail(label, f"'{key}' must be true or false, not {a_value(value)}")

    def strings(self, table: Mapping[str, object], key: str, label: str) -> tuple[str, ...] | None:
        value = table.get(key)
        if value is None:
            return None
        example = '["soda", "soda can"]' if key == "names" else '["kitchen", "hallway"]'
        if not isinstance(value, list):
            raise self.fail(
                label, f"'{key}' must be a list of strings such as {example}, not {a_value(value)}"
            )
        for item in value:
            if not isinstance(item, str):
                raise self.fail(label, f"'{key}' must hold only strings, not {a_value(item)}")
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
            if not ID.fullmatch(v):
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
            raise self.fail(
                label, f"'position' must be two finite numbers [x, y], not [{value[0]}, {value[1]}]"
            )
        raise self.fail(label, f"'position' must be two numbers [x, y], not {a_value(value)}")
