"""Steps said out of the order they are done in: "After you pick up the mug, put it in the
sink.", "Approach the garbage after picking up the soda.", "Before going to the kitchen,
grab the mug." A clause opened by a word of english.toml's [clauses] (after, once, before)
is a command said of the robot ("you pick up", "picking up", "you've picked up"); the
sentence is written as its steps in the order they are done ("pick up the mug, then put it
in the sink") before the grammar reads it. Only when the clause reads as a command: "after
five minutes" or "after the meeting" are left as they are.

A step moved before another that named its thing says it by name: "Before you open the
pantry, approach it." is "Approach the pantry, then open the pantry.", for "it" is the
pantry, which the step done first has not named yet."""

from __future__ import annotations

import re
from dataclasses import dataclass

from teachable.errors import ParseFailure
from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase, StepsFrame
from teachable.language.parser import parse
from teachable.language.verbs import base_form, is_verb

_WORDS = re.compile(
    r"""["“”][^"“”]*["“”]|['‘’](?:[^'‘’]|['‘’](?=\w))*['‘’](?!\w)|[\w'’-]+|[^\w\s]"""
)
_THINGS = frozenset({"it", "them"})


@dataclass(frozen=True)
class Clause:
    command: str  # the clause as a command: "pick up the mug"
    frames: tuple[CommandFrame, ...]


def in_order(text: str) -> str:
    """The sentence with a clause of "after" or "before" put where its step is done; the
    text itself when it has none that reads as a command."""
    words = english().clauses
    tokens = [m for m in _WORDS.finditer(text)]
    if not tokens:
        return text
    end = text[tokens[-1].start() :] if tokens[-1].group(0) in (".", "!", "?") else ""
    body = text[: len(text) - len(end)].strip() if end else text.strip()
    low = [_low(t.group(0)) for t in tokens]
    for connective, first in words.items():
        n = len(connective)
        if tuple(low[:n]) == connective:  # "After you pick up the mug, put it in the sink."
            comma = next((i for i in range(n, len(low)) if low[i] == ","), None)
            if comma is None:
                continue
            sub = body[tokens[n].start() : tokens[comma].start()]
            main = re.sub(r"^\s*then\b,?", "", body[tokens[comma].end() :], flags=re.I)
            return _joined(sub, main, first, end) or text
        for i in range(1, len(low) - n):  # "Approach the garbage after picking up the soda."
            if tuple(low[i : i + n]) == connective:
                main = body[: tokens[i].start()].rstrip(" ,")
                sub = body[tokens[i + n - 1].end() :]
                return _joined(sub, main, first, end) or text
    return text


def _joined(sub: str, main: str, sub_first: bool, end: str) -> str | None:
    clause = _clause(sub)
    if clause is None or not main.strip():
        return None
    try:
        said = parse(main)
    except ParseFailure:
        return None
    if not isinstance(said, CommandFrame | StepsFrame):
        return None
    if sub_first:
        return f"{clause.command}, then {main.strip()}{end}"
    return f"{_named(main.strip(), clause)}, then {clause.command}{end}"


def _clause(sub: str) -> Clause | None:
    """The clause as a command, if it is one said of the robot."""
    words = sub.split()
    if words and _low(words[0]) in ("you", "you've", "you'd"):
        words = words[1:]
    if words and _low(words[0]) in ("have", "had"):
        words = words[1:]
    if not words:
        return None
    base = base_form(_low(words[0]))
    if base is None or base in english().clause_not or not is_verb(base):
        return None
    command = " ".join([base, *words[1:]])
    try:
        frame = parse(command)
    except ParseFailure:
        return None
    if isinstance(frame, CommandFrame):
        return Clause(command, (frame,))
    if isinstance(frame, StepsFrame):
        return Clause(command, frame.steps)
    return None


def _named(main: str, clause: Clause) -> str:
    """The main clause with "it" or "them" said as the thing the clause names first."""
    thing = next(
        (
            a.value.text
            for f in clause.frames
            for a in f.args
            if not a.role and isinstance(a.value, NounPhrase) and a.value.head not in _THINGS
        ),
        None,
    )
    if thing is None:
        return main
    out, done = [], False
    for m in _WORDS.finditer(main):
        word = m.group(0)
        if not done and _low(word) in _THINGS:
            word, done = thing, True
        out.append((m.start(), m.end(), word))
    if not done:
        return main
    said, at = [], 0
    for start, stop, word in out:
        said.append(main[at:start])
        said.append(word)
        at = stop
    said.append(main[at:])
    return "".join(said)


def _low(word: str) -> str:
    return word.lower().replace("’", "'")
