"""Words nearly known: "kichen" is no word the agent knows, but "kitchen" is. A word of a
noun phrase that names nothing is said back with the known word it is most like ("I don't
know the word 'kichen'. Did you mean 'kitchen'?"), so that the instructor says it again;
it is never taken for that word silently, nor blamed on the world ("I don't see a teh
soda.").

The known words are those of the world's names and the lexicons (passed in) and grammar.lark's
keywords. A word counts as misspelled only when English uses it rarely ("teh" is in wordfreq's
list, "tour" and "greet" are words of their own) and it is close to a known word: by
difflib's ratio, or one pair of letters swapped ("teh", "mgu"), which difflib rates low in a
short word."""

from __future__ import annotations

import difflib
import functools
import re
from collections.abc import Collection
from pathlib import Path

from teachable.language import messages
from teachable.language.wordlists import english_words

COMMON_ZIPF = 3.5  # a word at least this frequent in English is a word of its own
CLOSE = 0.8  # difflib's ratio from which a word is like a known one
SHORTEST = 3  # shorter words are too like too many others


def near(word: str, known: Collection[str]) -> str | None:
    """The known word `word` is most likely a misspelling of; None when it is known, common
    in English, or like no known word."""
    low = word.lower()
    if len(low) < SHORTEST or not low.isalpha() or low in known or low in keywords():
        return None
    common = english_words(COMMON_ZIPF)
    if common is not None and low in common:
        return None
    for i in range(len(low) - 1):  # "teh": two letters swapped
        swapped = low[:i] + low[i + 1] + low[i] + low[i + 2 :]
        if swapped in known or swapped in keywords():
            return swapped
    pool = [w for w in (*known, *keywords()) if w.isalpha() and abs(len(w) - len(low)) <= 2]
    found = difflib.get_close_matches(low, pool, n=1, cutoff=CLOSE)
    return found[0] if found else None


@functools.cache
def keywords() -> frozenset[str]:
    """The words grammar.lark spells out ("the", "in", "from", ...)."""
    text = (Path(__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    return frozenset(w.lower() for w in re.findall(r'"([A-Za-z]+)"i', text))


def unknown_word(word: str, close: str = "") -> str:
    """What to say of a word the agent does not know, with the known word it is like."""
    if close:
        return messages.say("unknown_word_near", word=word, near=close)
    return messages.say("unknown_word", word=word)
