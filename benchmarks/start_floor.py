"""The floor of a `teachable` start (issue 13, goal 1): what the project's required parts
cost before any of the agent's own code runs.

It imports lark (with the third-party `regex` hidden, as teachable.language does) and the
standard modules the program uses, then makes as many frozen dataclasses as the package
defines, of its average size (107 classes of five fields; 99 frozen, 85 with slots), and
says how long each part took. Time the whole process with
`hyperfine -N 'python benchmarks/start_floor.py' 'python -c pass'`."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass

CLASSES, FROZEN, SLOTS, FIELDS = 107, 99, 85, 5


def main() -> None:
    start = time.perf_counter()
    sys.modules["regex"] = None  # type: ignore[assignment]  # as teachable.language imports lark
    import lark.lark  # noqa: F401

    del sys.modules["regex"]
    import argparse  # noqa: F401
    import json  # noqa: F401
    import pathlib  # noqa: F401
    import sqlite3  # noqa: F401
    import tomllib  # noqa: F401

    imported = time.perf_counter()
    for i in range(CLASSES):
        namespace = {
            "__annotations__": {f"f{k}": "tuple[str, ...]" for k in range(FIELDS)},
            "__doc__": "A value.",
            "__module__": __name__,
        }
        dataclass(frozen=i < FROZEN, slots=i < SLOTS)(type(f"Value{i}", (), namespace))
    made = time.perf_counter()
    print(
        f"imports {1000 * (imported - start):.1f} ms, "
        f"{CLASSES} dataclasses {1000 * (made - imported):.1f} ms"
    )


if __name__ == "__main__":
    main()
