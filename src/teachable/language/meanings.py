"""What interpretation gives: a command, a goal, an offer of a known task, or the reason the
words cannot be taken (a problem to tell, or "Which one do you mean?")."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from teachable.language.frames import NounPhrase
from teachable.world.atoms import Literal
from teachable.world.calls import TaskCall


@dataclass(frozen=True, slots=True)
class Problem:
    """Something the instructor said that the agent cannot take, with the reason."""

    text: str


@dataclass(frozen=True, slots=True)
class Which:
    """Several things fit a noun phrase: ask which one is meant."""

    phrase: NounPhrase
    candidates: tuple[str, ...]
    question: str


@dataclass(frozen=True, slots=True)
class Command:
    """A call, and whether it names a primitive, a learned task, or a task to learn."""

    call: TaskCall
    kind: str  # "primitive" | "learned" | "new"


@dataclass(frozen=True, slots=True)
class Offer:
    """An unknown verb near a task the agent knows: ask "Do you mean <task>?"; `meant` is the
    command if yes, `new` if no (a new task named by the verb)."""

    word: str
    task: str
    meant: Command
    new: Command


@dataclass(frozen=True, slots=True)
class Goal:
    literals: tuple[Literal, ...]
    phrases: Mapping[str, tuple[str, ...]]  # entity -> the words that named it in the goal


Overrides = Mapping[NounPhrase, str]
Phrases = dict[str, tuple[str, ...]]  # entity -> the words that named it
