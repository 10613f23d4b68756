"""The dialog's open questions to the instructor: "Which one do you mean?" and "Do you
mean discard?", with the sentence each holds up; and whether a line that answers neither
goes on teaching."""

from __future__ import annotations

from dataclasses import dataclass

from teachable.errors import ParseFailure
from teachable.language.frames import (
    CommandFrame,
    ConditionFrame,
    DoneFrame,
    Frame,
    GoalFrame,
    LoopFrame,
    NounPhrase,
)
from teachable.language.interpret import Offer
from teachable.language.parser import parse
from teachable.language.requests import plain_request


@dataclass
class Clarification:
    """An open "Which one do you mean?" question and the sentence it holds up."""

    frame: Frame
    phrase: NounPhrase
    candidates: tuple[str, ...]
    question: str
    overrides: dict[NounPhrase, str]
    rest: tuple[CommandFrame, ...] = ()  # the steps of the sentence after this one


@dataclass
class Confirmation:
    """An open "Do you mean discard?" question, and the steps of the sentence after it."""

    offer: Offer
    rest: tuple[CommandFrame, ...] = ()


def teaches(text: str) -> bool:
    """Whether a line says a goal or the structure of a task ("The only goal is ...",
    "If ... then ...", "You are done."): said after "Do you mean discard?", it teaches the
    new task rather than answers."""
    try:
        frame = parse(plain_request(text))
    except ParseFailure:
        return False
    return isinstance(frame, GoalFrame | ConditionFrame | LoopFrame | DoneFrame)
