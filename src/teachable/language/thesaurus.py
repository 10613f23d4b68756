"""Which English verbs mean nearly the same: "throw away" and "toss" are near "discard", so a
command with a verb the agent does not know can be offered as a task it knows ("I don't know
how to toss. Do you mean discard?") instead of starting a new one.

The verbs come from WordNet 3.0, as Debian ships it (the `wordnet-base` package, which
scripts/setup installs: /usr/share/wordnet/data.verb; another copy is named by the
environment variable TEACHABLE_WORDNET). Nothing is downloaded. Two verbs are near when they
share a sense, or when a sense of one is a sense of the other's or the kind of it that it
names directly (a hypernym). Without WordNet no verbs are near, and only spelling is offered.
The file is read once, on first use (about 0.15 s)."""

from __future__ import annotations

import functools
import os
from collections import defaultdict
from pathlib import Path

DEBIAN = Path("/usr/share/wordnet/data.verb")


def source() -> Path | None:
    """The WordNet verb file in use, or None when there is none."""
    named = os.environ.get("TEACHABLE_WORDNET")
    path = Path(named) if named else DEBIAN
    return path if path.is_file() else None


@functools.cache
def _senses() -> tuple[dict[str, frozenset[str]], dict[str, tuple[str, ...]]]:
    """word -> the offsets of its senses; offset -> the words of the sense and of the senses
    it is a kind of."""
    path = source()
    by_word: dict[str, set[str]] = defaultdict(set)
    words_of: dict[str, list[str]] = {}
    parents: dict[str, list[str]] = defaultdict(list)
    if path is None:
        return {}, {}
    with path.open(encoding="latin-1") as lines:
        for line in lines:
            if line.startswith("  "):
                continue  # the licence at the top
            fields = line.split(" | ", 1)[0].split()
            offset, count = fields[0], int(fields[3], 16)
            words = [fields[4 + 2 * i].lower().replace("_", "-") for i in range(count)]
            words_of[offset] = words
            for w in words:
                by_word[w].add(offset)
            at = 4 + 2 * count
            pointers = int(fields[at])
            for i in range(pointers):
                symbol, target = fields[at + 1 + 4 * i], fields[at + 2 + 4 * i]
                if symbol == "@":
                    parents[offset].append(target)
    near = {
        offset: tuple(
            dict.fromkeys([*words, *(w for p in parents[offset] for w in words_of.get(p, []))])
        )
        for offset, words in words_of.items()
    }
    return {w: frozenset(s) for w, s in by_word.items()}, near


def near(word: str, other: str) -> bool:
    """Whether the verbs `word` and `other` ("throw-away", "discard") mean nearly the same."""
    by_word, words = _senses()
    a, b = word.lower(), other.lower()
    if a == b:
        return True
    mine = by_word.get(a, frozenset())
    theirs = by_word.get(b, frozenset())
    if mine & theirs:
        return True
    return any(b in words.get(s, ()) for s in mine) or any(a in words.get(s, ()) for s in theirs)
