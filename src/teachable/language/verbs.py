"""Whether a word can be the verb of an English command: the base form of a verb, so that a
new task is started only by a command whose first word is one ("Fetch the stapler.", never
"I'd like a soda." as a task named "i'd", nor "Is ..." as a task named "is").

The words come from lemminflect's lexicon of English lemmas and their inflections (a
package from the registries; nothing is downloaded). Its lookup table is read directly:
importing lemminflect itself also loads numpy for a model of unknown words, 170 ms that this
check does not need; the table alone loads in about 40 ms, once, on first use."""

from __future__ import annotations

import functools
import gzip
import importlib.util
from pathlib import Path

from teachable.language.english import english


@functools.cache
def _table() -> dict[str, str]:
    """Every form of an English verb -> its base form ("picking" -> "pick")."""
    spec = importlib.util.find_spec("lemminflect")
    if spec is None or spec.origin is None:
        return {}
    table = Path(spec.origin).parent / "resources" / "lemma_lu.csv.gz"
    found: dict[str, str] = {}
    with gzip.open(table, "rt", encoding="utf-8") as lines:
        for line in lines:
            word, pos, lemmas = line.rstrip("\n").split(",", 2)
            if pos == "verb":
                forms = lemmas.split("/")
                found[word] = word if word in forms else forms[0]
    return found


def _verbs() -> frozenset[str]:
    return _base_forms()


@functools.cache
def _base_forms() -> frozenset[str]:
    modals = _modals()
    return frozenset(w for w, base in _table().items() if w == base and w not in modals)


def _modals() -> frozenset[str]:
    return english().modals


def base_form(word: str) -> str | None:
    """The base form of a verb form ("picking" -> "pick"), or None if it is none."""
    return _table().get(word.lower())


def is_verb(word: str) -> bool:
    """Whether `word` is the base form of an English verb ("discard", not "discards");
    words joined by a hyphen count by their first part ("re-stock"). True for every word
    if the lexicon cannot be read, so that a damaged install never stops teaching."""
    verbs = _verbs()
    if not _table():
        return True
    low = word.lower()
    return low in verbs or low.split("-")[0] in verbs
