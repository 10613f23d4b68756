"""Utterances as text, before and beside their meaning: whether one is a question, a yes or
a no, or "Stop."; text that cannot be stored; a step of a sentence said back in words."""

from __future__ import annotations

import re
from collections.abc import Sequence

from teachable.errors import ParseFailure
from teachable.language.english import english
from teachable.language.frames import (
    AgainFrame,
    CommandFrame,
    DoneFrame,
    FactFrame,
    Frame,
    NounPhrase,
    QuestionFrame,
    Quoted,
    StepsFrame,
    StopFrame,
)
from teachable.language.meanings import Offer
from teachable.language.parser import parse
from teachable.language.requests import plain_request


def offer_words(offer: Offer) -> dict[str, str]:
    return {"word": offer.word.replace("-", " "), "task": offer.task}


def yes_or_no(text: str) -> bool | None:
    """True for a yes, False for a no, None for neither. A yes or a no may be said in
    parts, each a yes (or each a no), with thanks or a please among them: "Yes, I do.",
    "No, I don't.", "Yeah, sure, thanks."."""
    words = english()
    said = " ".join(text.lower().replace("’", "'").strip(" .!?,").split())
    polite = {" ".join(p) for p in words.closers}
    found: set[bool] = set()
    for part in (p.strip() for p in said.split(",")):
        if part in words.yes or part in words.no:
            found.add(part in words.yes)
        elif part not in polite:
            return None
    return found.pop() if len(found) == 1 else None


def said_all(frames: Sequence[CommandFrame]) -> str:
    """Steps of a sentence in words, each quoted: "'put the mug in the garbage'"."""
    return "; ".join(f"'{said(f)}'" for f in frames)


def said(frame: CommandFrame) -> str:
    """A step of a sentence in words: its verb phrase and arguments."""
    words = [frame.verb_phrase.replace("-", " ")]  # "throw away", written as one verb
    for a in frame.args:
        value = a.value
        shown = (
            value.text
            if isinstance(value, NounPhrase)
            else (f"'{value.text}'" if isinstance(value, Quoted) else f"{value.value:g}")
        )
        words.append(f"{a.role} {shown}" if a.role else shown)
    return " ".join(words)


def asks_what(text: str) -> bool:
    """Whether the sentence opens with a question word ("what", "where", ...)."""
    words = _WORD.findall(text)[:1]  # "What?" opens with "what"
    return bool(words) and _low(words[0]) in english().asking.wh


def asks(text: str) -> bool:
    """Whether a sentence that could not be read looks like a question to the robot."""
    first = next((_low(w) for w in _WORD.findall(text)[:1]), "")
    asking = english().asking
    return text.rstrip().endswith("?") or first in asking.wh or first in asking.auxiliaries


def asks_by_verb(text: str) -> bool:
    """Whether the sentence is a question by its first words, an auxiliary verb that asks
    and who it asks about ("Do you know David?", "Shall we start?", "Is there ...?"): never
    a command, whatever the grammar reads in it ("Do the dishes." is one)."""
    words = [_low(w) for w in _WORD.findall(text)[:2]]
    asking = english().asking
    if not words or words[0] not in asking.auxiliaries:
        return False
    return words[0] in asking.never_commands or (len(words) > 1 and words[1] in asking.subjects)


def unanswerable(frame: Frame, plain: str) -> bool:
    """Whether a sentence read as something else is a question the agent has no form for:
    one that opens with a question word and reads as a command or a fact ("Who is
    David?" read as a fact), or with an auxiliary that asks ("Shall we start?"), which is
    never a command."""
    if isinstance(frame, QuestionFrame):
        return False
    if isinstance(frame, CommandFrame | StepsFrame | FactFrame) and asks_what(plain):
        return True
    return asks_by_verb(plain)


def social(text: str) -> tuple[str, ...]:
    """The kinds of the friendly phrases the line is made of, in the order english.toml
    lists them, the one to reply to first ("Great, thanks!" -> thanks, praise); empty when
    it says anything else. A name for the robot may be said beside them ("Hello robot")."""
    words = tuple(_low(w) for w in _WORD.findall(text))
    table = english().social
    kinds: list[str] = []
    i = 0
    while i < len(words):
        phrases = table.by_first.get(words[i], ())
        found = next(((k, len(p)) for k, p in phrases if words[i : i + len(p)] == p), None)
        name = next((len(p) for p in table.names if words[i : i + len(p)] == p), None)
        if found is None and name is None:
            return ()
        if found is not None and (name is None or found[1] >= name):
            kinds.append(found[0])
            i += found[1]
        else:
            i += name or 1
    return tuple(kind for kind, _ in table.kinds if kind in kinds)


_WORD = re.compile(r"[\w'’-]+")


def _low(word: str) -> str:
    return word.lower().replace("’", "'")


def valid_text(text: str) -> str:
    """The text with every character that has no UTF-8 form (a lone surrogate, as a broken
    emoji or an undecodable byte gives) replaced by U+FFFD."""
    return _SURROGATE.sub("\ufffd", text)


_SURROGATE = re.compile("[\ud800-\udfff]")


def is_stop(text: str) -> bool:
    try:
        return isinstance(parse(text), StopFrame)
    except ParseFailure:
        return False


def ended_after(text: str, stop: bool = False) -> DoneFrame | None:
    """ "Yes, that's it.", "No, that's all.", "Stop, you're done." (with `stop`, for a
    sentence that reads as nothing else): the end of the lesson said after a yes, a no or a
    stop and its comma, which add nothing to it; None when the sentence is no such thing."""
    head, comma, rest = text.partition(",")
    if not comma or not rest.strip():
        return None
    if yes_or_no(head) is None and not (stop and len(head.split()) <= 2 and is_stop(head)):
        return None
    try:
        frame = parse(rest.strip())
    except ParseFailure:
        return None
    return frame if isinstance(frame, DoneFrame) else None


def again_said(text: str) -> AgainFrame | None:
    """ "Do it again.", "Once more.", "Please repeat that.": the last command as it was
    (english.toml's [again] sentences, politeness taken off); None for anything else."""
    phrases = english().again
    for said in (text, plain_request(text)):
        words = " ".join(re.sub(r"[.!?,]", " ", said.lower()).split())
        if words in phrases:
            return AgainFrame(text.strip())
    return None
