"""Which English verbs mean nearly the same: "throw away" and "toss" are near "discard", so a
command with a verb the agent does not know can be offered as a task it knows ("I don't know
how to toss. Do you mean discard?") instead of starting a new one.

The verbs come from WordNet 3.0, as Debian ships it (the `wordnet-base` package, which
scripts/setup installs: /usr/share/wordnet/data.verb; another copy is named by the
environment variable TEACHABLE_WORDNET). Nothing is downloaded. A new word is near a known
verb when a sense of the one is related to a sense of the other by WordNet's own links:

- they share a sense ("throw away" and "discard");
- the new word's sense is a kind of the known verb's, directly or through one kind between
  them ("chuck": throw away, a kind of abandon, a kind of discard);
- the known verb's sense is directly a kind of the new word's;
- a sense in the new word's verb group (WordNet's "$": senses of one verb that are alike)
  is the known verb's, or what it is directly a kind of ("take" something somewhere is in
  the group of bring and convey, of which "deliver" is a kind), or the other way round.

The links go one way only: two hops up from the new word, one from the task, so that a task
is not offered for a verb as general as "move". Without WordNet no verbs are near, and only
spelling is offered. The file is read once, on first use, and kept in the cache folder
(`wordlists.py`)."""

from __future__ import annotations

import functools
import os
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from teachable.language.wordlists import Links, kept_links

DEBIAN = Path("/usr/share/wordnet/data.verb")
HYPERNYM = "@"
VERB_GROUP = "$"


def source() -> Path | None:
    """The WordNet verb file in use, or None when there is none."""
    named = os.environ.get("TEACHABLE_WORDNET")
    path = Path(named) if named else DEBIAN
    return path if path.is_file() else None


@dataclass(frozen=True)
class Senses:
    """WordNet's verbs: each word's senses, and each sense's links."""

    of_word: Links
    kind_of: Links  # sense -> the senses it is directly a kind of
    group: Links  # sense -> the senses of its verb group

    def up(self, sense: str, steps: int) -> frozenset[str]:
        """The sense and what it is a kind of, at most `steps` kinds up."""
        seen, edge = {sense}, {sense}
        for _ in range(steps):
            edge = {p for s in edge for p in self.kind_of.get(s, frozenset())} - seen
            seen |= edge
        return frozenset(seen)

    def grouped(self, sense: str) -> frozenset[str]:
        return self.group.get(sense, frozenset()) | {sense}


@functools.cache
def _senses() -> Senses:
    """WordNet's verbs, from the cache folder once they have been read there (reading the
    file takes about 70 ms, more than the rest of a process that meets a new verb)."""
    path = source()
    if path is None:
        return Senses({}, {}, {})

    def part(n: int) -> Callable[[], dict[str, frozenset[str]]]:
        return lambda: _read(path)[n]

    return Senses(
        kept_links("wordnet-senses", path, part(0)),
        kept_links("wordnet-kinds", path, part(1)),
        kept_links("wordnet-groups", path, part(2)),
    )


@functools.cache
def _read(path: Path) -> tuple[dict[str, frozenset[str]], ...]:
    """Each word's senses, each sense's kinds and each sense's verb group, from the file."""
    by_word: dict[str, set[str]] = defaultdict(set)
    links: dict[str, dict[str, set[str]]] = {s: defaultdict(set) for s in (HYPERNYM, VERB_GROUP)}
    with path.open(encoding="latin-1") as lines:
        for line in lines:
            if line.startswith("  "):
                continue  # the licence at the top
            fields = line.split(" | ", 1)[0].split()
            offset, count = fields[0], int(fields[3], 16)
            for i in range(count):
                by_word[fields[4 + 2 * i].lower().replace("_", "-")].add(offset)
            at = 4 + 2 * count
            for i in range(int(fields[at])):
                symbol, target = fields[at + 1 + 4 * i], fields[at + 2 + 4 * i]
                if symbol in links:
                    links[symbol][offset].add(target)

    def frozen(d: dict[str, set[str]]) -> dict[str, frozenset[str]]:
        return {k: frozenset(v) for k, v in d.items()}

    return frozen(by_word), frozen(links[HYPERNYM]), frozen(links[VERB_GROUP])


def near(word: str, other: str) -> bool:
    """Whether the verb `word`, new to the agent ("chuck", "throw-away"), means nearly what
    the verb `other` ("discard") it knows means."""
    a, b = word.lower(), other.lower()
    if a == b:
        return True
    senses = _senses()
    mine = senses.of_word.get(a, frozenset())
    theirs = senses.of_word.get(b, frozenset())
    for s in mine:
        for t in theirs:
            if t in senses.up(s, 2) or s in senses.up(t, 1):
                return True
            if senses.grouped(s) & senses.up(t, 1) or senses.grouped(t) & senses.up(s, 1):
                return True
    return False
