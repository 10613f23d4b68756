"""Taking back the last step in everyday words: "That's not right.", "Cancel that.",
"Oops, put it on the table.", "Actually, put it in the fridge instead.". Each is written as
the one form the grammar has for it ("No.", "No, put it on the table.") before parsing, so
that a refused correction never leaves a wrong step in the lesson. The phrases are English,
kept as data in english.toml (`[taking_back]`). `read_back` also says what `taken_back` leaves
out of the form: that the thing was the wrong one ("Wrong one.": ask which was meant), that
the step is said in the place of the last ("... instead": none to replace, it is just the
command) and what it replaces ("... instead of the mug")."""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

from teachable.language.english import english
from teachable.language.requests import TOKEN, low_word

_SEPARATORS = frozenset({",", ";", "-", ":", "!", ".", "and", "then"})  # "Undo that and ..."
_END = frozenset({".", "!", "?"})
_WHICH = {"wrong_one": "thing", "wrong_place": "place"}  # what was wrong, to ask which


@functools.cache
def _phrases(key: str) -> tuple[tuple[str, ...], ...]:
    split = {tuple(p.split()) for p in english().taking_back[key]}
    return tuple(sorted(split, key=lambda p: (-len(p), p)))


@dataclass(frozen=True, slots=True)
class TakenBack:
    """A sentence as the grammar's form of it, and what that form leaves out."""

    text: str
    which: str = ""  # "thing" ("Wrong one."), "place" ("Wrong place."): ask which was meant
    instead: bool = False  # "... instead": said in the last step's place
    replaced: str = ""  # "... instead of the mug": what the step to replace named


def taken_back(text: str) -> str:
    """The sentence as "No" and what is said in the last step's place ("No, put it on the
    table."), when it takes back the last step in other words; else the text itself (less
    "where it was" after "back")."""
    return read_back(text).text


@functools.lru_cache(maxsize=256)
def read_back(text: str) -> TakenBack:
    """`taken_back`'s form of the sentence, and what it leaves out."""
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
    first, wrong, which = 0, False, ""
    while first < last and (found := _marker(low, first, last)) is not None:
        first, key = found
        wrong = wrong or key != "hedges"
        which = which or _WHICH.get(key, "")
        while first < last and low[first] in _SEPARATORS:
            first += 1
    replaced, kept = "", (first, last)
    if (of := _instead_of(low, first, last)) is not None:  # "X instead of the mug."
        (start, stop), kept = of
        replaced, wrong = _span(text, spans, start, stop), True
    instead = False
    if first < last and low[last - 1] in english().taking_back["instead"]:
        last, wrong, instead = last - 1, True, True  # "Put it in the fridge instead."
        while last > first and low[last - 1] in _SEPARATORS:
            last -= 1
        kept = (kept[0], min(kept[1], last))
    if first and any(tuple(low[first : first + len(p)]) == p for p in _phrases("meant")):
        wrong = True  # "Sorry, I meant the soda.": a correction's own words after a hedge
    if not wrong:
        said = text if last == whole else _span(text, spans, 0, last) + end
        return TakenBack(said)
    instead = instead or bool(replaced)
    if first >= last:
        return TakenBack("No" + end, which, instead, replaced)
    if replaced:  # the command less "instead of ...": before it, or after its comma
        said = _span(text, spans, *kept)
        return TakenBack("No, " + said + end, which, instead, replaced)
    return TakenBack("No, " + _span(text, spans, first, last) + end, which, instead, replaced)


def _instead_of(
    low: list[str], first: int, last: int
) -> tuple[tuple[int, int], tuple[int, int]] | None:
    """Where "instead of ..." names what is replaced, and where the command is, in the
    sentence's words from `first` to `last`: "Pick up the soda instead of the mug.",
    "Instead of the mug, pick up the soda."; None when it says no "instead of"."""
    words = english().taking_back["instead"]
    at = next((i for i in range(first, last - 2) if low[i] in words and low[i + 1] == "of"), None)
    if at is None:
        return None
    stop = next((i for i in range(at + 2, last) if low[i] in _SEPARATORS), last)
    if at == first:  # "Instead of the mug, pick up the soda."
        start = stop
        while start < last and low[start] in _SEPARATORS:
            start += 1
        return ((at + 2, stop), (start, last)) if start < last else None
    before = at
    while before > first and low[before - 1] in _SEPARATORS:
        before -= 1
    return (at + 2, stop), (first, before)


def _span(text: str, spans: list[re.Match[str]], first: int, last: int) -> str:
    return text[spans[first].start() : spans[last - 1].end()]


def _marker(low: list[str], first: int, last: int) -> tuple[int, str] | None:
    """Where the phrase of `wrong_one`, `wrong_place`, `wrong`, `instead` or `hedges` said
    at `first` ends, and its key; None when no such phrase stands there as a clause of its
    own (at the end, or before a comma): "Take it back to the kitchen." is a command."""
    for key in ("wrong_one", "wrong_place", "wrong", "instead", "hedges"):
        for phrase in _phrases(key):
            n = len(phrase)
            if tuple(low[first : first + n]) != phrase:
                continue
            after = first + n
            if after < last and low[after] not in _SEPARATORS:
                continue
            return after, key
    return None
