"""Whether a word can be the verb of an English command: the base form of a verb, so that a
new task is started only by a command whose first word is one ("Fetch the stapler.", never
"I'd like a soda." as a task named "i'd", nor "Is ..." as a task named "is").

The words come from lemminflect's lexicon of English lemmas and their inflections (a
package from the registries; nothing is downloaded). Its lookup table is read directly:
importing lemminflect itself also loads numpy for a model of unknown words, 170 ms that this
check does not need; the table alone loads in about 40 ms, once, and its verbs are then kept
in the cache folder (`wordlists.py`)."""

from __future__ import annotations

import functools
import gzip
from collections.abc import Container
from pathlib import Path

from teachable.language.english import english
from teachable.language.wordlists import kept_words, verb_table


@functools.cache
def _verbs() -> Container[str]:
    """The base forms of English verbs ("discard", "be", not "is")."""
    table = verb_table()
    if table is None:
        return frozenset()
    return kept_words("verb-bases", table, lambda: _read_bases(table))  # then from the cache


def _lines(table: Path) -> list[tuple[str, list[str]]]:
    out = []
    with gzip.open(table, "rt", encoding="utf-8") as lines:
        for line in lines:
            word, pos, lemmas = line.rstrip("\n").split(",", 2)
            if pos == "verb":
                out.append((word, lemmas.split("/")))
    return out


def _read_bases(table: Path) -> frozenset[str]:
    return frozenset(word for word, forms in _lines(table) if word in forms)


@functools.cache
def _table() -> dict[str, str]:
    """Every form of an English verb -> its base form ("picking" -> "pick")."""
    table = verb_table()
    if table is None:
        return {}
    return {word: word if word in forms else forms[0] for word, forms in _lines(table)}


def base_form(word: str) -> str | None:
    """The base form of a verb form ("picking" -> "pick"), or None if it is none."""
    return _table().get(word.lower())


def is_verb(word: str) -> bool:
    """Whether `word` is the base form of an English verb ("discard", not "discards"), and
    no modal ("can", "would"); words joined by a hyphen count by their first part
    ("re-stock"). True for every word if the lexicon cannot be read, so that a damaged
    install never stops teaching."""
    if verb_table() is None:
        return True
    low = word.lower()
    if low in english().modals:
        return False
    verbs = _verbs()
    return low in verbs or low.split("-")[0] in verbs


@functools.cache
def _participles() -> dict[str, str]:
    """The base form of each verb -> its "-ing" form ("open" -> "opening")."""
    out: dict[str, str] = {}
    for word, base in sorted(_table().items()):
        if word.endswith("ing") and word != base:
            out.setdefault(base, word)
    return out


def participle(verb: str) -> str | None:
    """The "-ing" form of a verb ("open" -> "opening", "put" -> "putting"), or None if
    the lexicon has none."""
    return _participles().get(verb.lower())
