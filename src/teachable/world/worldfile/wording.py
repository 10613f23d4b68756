"""Words for the messages of world-file faults: a close match to suggest, a value's TOML
type in plain words, a noun with its article, and why a word is reserved."""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from typing import TYPE_CHECKING

from teachable.world.worldfile.syntax import ENTRY_KINDS

if TYPE_CHECKING:
    import inflect

_ENGINE: inflect.engine | None = None  # made on first use: a message is only made on a fault


def suggest(word: str, candidates: Iterable[str]) -> str:
    close = difflib.get_close_matches(word, list(candidates), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def a_value(value: object) -> str:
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


def an(noun: str) -> str:
    """The noun with its indefinite article: "an object", "a location", "a unicorn"."""
    global _ENGINE
    if _ENGINE is None:
        import inflect

        _ENGINE = inflect.engine()
    return _ENGINE.a(noun)


def reserved(word: str) -> str:
    if word in ("open", "closed"):
        return f"'{word}' changes as the robot acts; write closed = true or closed = false"
    if word in ENTRY_KINDS or word == "robot":
        return f"'{word}' is given by the kind of table ([[{word}]]); leave it out"
    return f"'{word}' is a fact the loader or the robot sets, not a category or property"
