"""Which English adjectives mean the same: "big" and "large" share a sense, so "the big blue
block" is the large blue block when no thing is called big.

The adjectives come from WordNet 3.0 as Debian ships it (`wordnet-base`, as for the verbs
of thesaurus.py: /usr/share/wordnet/index.adj and data.adj, or the folder of the file named
by TEACHABLE_WORDNET). Two adjectives are the same when one of the senses of the one is a
sense of the other (a synset holds both). Nothing is downloaded; without WordNet no
adjective has another word, and only the words of the world's things are understood."""

from __future__ import annotations

import functools
import re

from teachable.language.thesaurus import source

_MARK = re.compile(r"\(\w+\)$")  # "big(a)": where the adjective may stand


@functools.cache
def _index() -> dict[str, tuple[int, ...]]:
    """Each adjective's senses, as byte offsets into data.adj."""
    verbs = source()
    if verbs is None or not (verbs.parent / "index.adj").is_file():
        return {}
    out: dict[str, tuple[int, ...]] = {}
    with (verbs.parent / "index.adj").open(encoding="utf-8") as lines:
        for line in lines:
            if line.startswith(" "):
                continue  # the licence at the head of the file
            fields = line.split()
            senses = int(fields[2])
            out[fields[0]] = tuple(int(x) for x in fields[-senses:])
    return out


@functools.cache
def same_as(word: str) -> frozenset[str]:
    """The adjectives that share a sense with `word` ("big": large, ...), itself aside."""
    offsets = _index().get(word.lower(), ())
    verbs = source()
    if not offsets or verbs is None:
        return frozenset()
    out: set[str] = set()
    with (verbs.parent / "data.adj").open("rb") as data:
        for offset in offsets:
            data.seek(offset)
            fields = data.readline().decode("utf-8").split()
            count = int(fields[3], 16)
            words = fields[4 : 4 + 2 * count : 2]
            out |= {_MARK.sub("", w).lower().replace("_", " ") for w in words}
    return frozenset(out - {word.lower()})
