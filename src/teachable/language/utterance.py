"""Utterances as text, before and beside their meaning: whether one is a question, a yes or
a no, or "Stop."; text that cannot be stored; a step of a sentence said back in words."""

from __future__ import annotations

import re

from teachable.errors import ParseFailure
from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase, Quoted, StopFrame
from teachable.language.meanings import Offer
from teachable.language.parser import parse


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


def said(frame: CommandFrame) -> str:
    """A step of a sentence in words: its verb phrase and arguments."""
    words = [frame.verb_phrase]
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
    words = text.split(maxsplit=1)
    return bool(words) and words[0].lower() in WH_WORDS


WH_WORDS = frozenset(["what", "where", "who", "whom", "whose", "which", "why", "how", "when"])


def asks(text: str) -> bool:
    """Whether a sentence that could not be read looks like a question to the robot."""
    first = text.split(maxsplit=1)[0].lower() if text.split() else ""
    return text.rstrip().endswith("?") or first in QUESTION_WORDS


QUESTION_WORDS = frozenset(
    [
        "what",
        "where",
        "who",
        "whom",
        "whose",
        "which",
        "why",
        "how",
        "when",
        "is",
        "are",
        "am",
        "do",
        "does",
        "did",
        "can",
        "could",
        "will",
        "would",
        "should",
        "shall",
        "may",
        "might",
        "have",
        "has",
    ]
)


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
