"""Taking back the last step in everyday words: "That's not right.", "Cancel that.",
"Oops, put it on the table.", "Actually, put it in the fridge instead.". Each is written as
the one form the grammar has for it ("No.", "No, put it on the table.") before parsing, so
that a refused correction never leaves a wrong step in the lesson. The phrases are English,
kept as data in english.toml (`[taking_back]`)."""

from __future__ import annotations

import functools
import re

from teachable.language.english import english
from teachable.language.requests import TOKEN, low_word

_SEPARATORS = frozenset({",", ";", "-", ":", "!", ".", "and", "then"})  # "Undo that and ..."
_END = frozenset({".", "!", "?"})


@functools.cache
def _phrases(key: str) -> tuple[tuple[str, ...], ...]:
    split = {tuple(p.split()) for p in english().taking_back[key]}
    return tuple(sorted(split, key=lambda p: (-len(p), p)))


def taken_back(text: str) -> str:
    """The sentence as "No" and what is said in the last step's place ("No, put it on the
    table."), when it takes back the last step in other words; else the text itself (less
    "where it was" after "back")."""
    spans = list(TOKEN.finditer(text))
    low = [low_word(m.group(0)) for m in spans]
    last = len(spans)
    while last and low[last - 1] in _END:
        last -= 1
    end = "".join(low[last:])
    whole = last
    for phrase in _phrases("back_where"):  # "Put it back where it was.": back, as it was
        n = len(phrase)
        if last > n and tuple(low[last - n : last]) == phrase and low[last - n - 1] == "back":
            last -= n
            break
    first, wrong = 0, False
    while first < last and (found := _marker(low, first, last)) is not None:
        first, is_wrong = found
        wrong = wrong or is_wrong
        while first < last and low[first] in _SEPARATORS:
            first += 1
    if first < last and low[last - 1] in english().taking_back["instead"]:
        last, wrong = last - 1, True  # "Put it in the fridge instead."
        while last > first and low[last - 1] in _SEPARATORS:
            last -= 1
    if first and any(tuple(low[first : first + len(p)]) == p for p in _phrases("meant")):
        wrong = True  # "Sorry, I meant the soda.": a correction's own words after a hedge
    if not wrong:
        return text if last == whole else _span(text, spans, 0, last) + end
    if first >= last:
        return "No" + end
    return "No, " + _span(text, spans, first, last) + end


def _span(text: str, spans: list[re.Match[str]], first: int, last: int) -> str:
    return text[spans[first].start() : spans[last - 1].end()]


def _marker(low: list[str], first: int, last: int) -> tuple[int, bool] | None:
    """Where the phrase of `wrong`, `instead` or `hedges` said at `first` ends, and whether
    it takes the last step back; None when no such phrase stands there as a clause of its
    own (at the end, or before a comma): "Take it back to the kitchen." is a command."""
    for key in ("wrong", "instead", "hedges"):
        for phrase in _phrases(key):
            n = len(phrase)
            if tuple(low[first : first + n]) != phrase:
                continue
            after = first + n
            if after < last and low[after] not in _SEPARATORS:
                continue
            return after, key != "hedges"
    return None
