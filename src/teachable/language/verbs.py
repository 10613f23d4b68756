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

from teachable.language.wordlists import kept_words, verb_table


@functools.cache
def _verbs() -> Container[str]:
    table = verb_table()
    if table is None:
        return frozenset()
    return kept_words("verbs", table, lambda: _read(table))  # read once, then from the cache


def _read(table: Path) -> frozenset[str]:
    found: set[str] = set()
    with gzip.open(table, "rt", encoding="utf-8") as lines:
        for line in lines:
            word, pos, lemmas = line.rstrip("\n").split(",", 2)
            if pos == "verb" and word in lemmas.split("/"):
                found.add(word)  # a base form: "discard", "be", not "is"
    return frozenset(found)


def is_verb(word: str) -> bool:
    """Whether `word` is the base form of an English verb ("discard", not "discards");
    words joined by a hyphen count by their first part ("re-stock"). True for every word
    if the lexicon cannot be read, so that a damaged install never stops teaching."""
    verbs = _verbs()
    if not verbs:
        return True
    low = word.lower()
    return low in verbs or low.split("-")[0] in verbs
