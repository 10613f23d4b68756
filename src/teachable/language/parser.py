"""English sentences to semantic frames: syntax only, no grounding.

`parse` turns one sentence into a CommandFrame, GoalFrame or DoneFrame, `parse_noun_phrase` a
bare noun phrase ("the green one") into a NounPhrase. Both raise ParseFailure, and nothing else,
for any text that matches no form; its `column` is 1-based and its `word` is the text of the
token where parsing stopped (None at the end of the text). The sentence forms are in
grammar.lark, next to this file.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path
from typing import Any

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedToken

from teachable.errors import ParseFailure
from teachable.language.compiled import lalr_parser
from teachable.language.frames import (
    ArgValue,
    Clause,
    CommandFrame,
    DoneFrame,
    Frame,
    FrameArg,
    GoalFrame,
    NounPhrase,
    Number,
    QuestionFrame,
    Quoted,
    StepsFrame,
    StopFrame,
)

MAX_LENGTH = 1000
"""Characters in one utterance: longer texts are rejected without parsing (the dialog says
so before it parses); no sentence is that long."""

_NUMBER_WORDS = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "twenty": 20,
    "thirty": 30,
    "ninety": 90,
    "hundred": 100,
}
_CURLY_APOSTROPHE = re.compile(r"(?<=\w)’(?=\w)")


@functools.cache
def _lark() -> Lark:
    grammar = Path(__file__).with_name("grammar.lark").read_text(encoding="utf-8")
    return lalr_parser(  # built once per grammar text, then loaded from the user's cache
        grammar,
        lexer="contextual",
        start=["sentence", "statement", "noun_phrase"],
        maybe_placeholders=True,
    )


@v_args(inline=True)
class _ToFrames(Transformer[Token, object]):
    """One method per grammar rule; `text` is the original sentence, for exact substrings."""

    def __init__(self, text: str) -> None:
        super().__init__()
        self.text = text

    def _span(self, first: Token, last: Token) -> str:
        return self.text[first.start_pos : last.end_pos]

    # commands
    def command(self, verb: str, *rest: str | FrameArg) -> CommandFrame:
        particle = next((x for x in rest if isinstance(x, str)), None)
        args = tuple(x for x in rest if isinstance(x, FrameArg))
        return CommandFrame(self.text.strip(), verb, particle, args)

    def verb(self, word: Token) -> str:
        return word.lower()

    def particle(self, word: Token) -> str:
        return word.lower()

    def object(self, value: ArgValue) -> FrameArg:
        return FrameArg("", value)

    def pp(self, role: str, value: ArgValue) -> FrameArg:
        return FrameArg(role, value)

    def prep(self, *words: Token) -> str:
        return " ".join(word.lower() for word in words)

    def quoted(self, token: Token) -> Quoted:
        return Quoted(self._span(token, token)[1:-1])

    def number(self, value: Token, unit: Token | None) -> Number:
        number = float(value) if value.type == "NUMBER" else float(_NUMBER_WORDS[value.lower()])
        return Number(number, unit.lower() if unit is not None else None)

    # noun phrases
    def det_np(self, det: Token, *words: Token) -> NounPhrase:
        *modifiers, head = (word.lower() for word in words)
        return NounPhrase(self._span(det, words[-1]), head, tuple(modifiers), det.lower())

    def bare_np(self, *words: Token) -> NounPhrase:
        *modifiers, head = (word.lower() for word in words)
        return NounPhrase(self._span(words[0], words[-1]), head, tuple(modifiers))

    def steps(self, *commands: CommandFrame) -> StepsFrame:
        return StepsFrame(self.text.strip(), commands)

    # goals
    def goal(self, *items: Clause | bool) -> GoalFrame:
        only = any(item is True for item in items)
        clauses = tuple(c for c in items if isinstance(c, Clause))
        return GoalFrame(self.text.strip(), clauses, only)

    def only(self, *words: Token) -> bool:
        return True

    def small_clause(self, subject: NounPhrase, predicate: tuple[str, NounPhrase | None]) -> Clause:
        relation, obj = predicate
        return Clause(subject, relation, obj)

    def wish(self, *clauses: Clause) -> GoalFrame:
        return GoalFrame(self.text.strip(), clauses)

    def wish_is(self, subject: NounPhrase, predicate: tuple[str, NounPhrase | None]) -> Clause:
        relation, obj = predicate
        return Clause(subject, relation, obj)

    def wish_is_not(self, subject: NounPhrase, predicate: tuple[str, NounPhrase | None]) -> Clause:
        relation, obj = predicate
        return Clause(subject, relation, obj, True)

    def wish_clause(self, clause: Clause) -> Clause:
        return clause  # "Make sure that <clause>"

    # questions
    def ask_abilities(self, *words: Token) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "abilities")

    def ask_doing(self, *words: Token) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "doing")

    def ask_where(self, subject: NounPhrase) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "where", subject)

    def ask_contents(self, relation: str, place: NounPhrase) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "contents", place, relation)

    def ask_who(self, relation: str, place: NounPhrase) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "who", place, relation)

    def ask_task(self, name: str, *rest: Any) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "task", task=name)

    def task_name(self, word: Token) -> str:
        return word.lower()

    def ask_whether(
        self, subject: NounPhrase, negated: bool, predicate: tuple[str, NounPhrase | None]
    ) -> QuestionFrame:
        relation, obj = predicate
        return QuestionFrame(self.text.strip(), "whether", subject, relation, obj, negated=negated)

    def copula_tail(self, *words: Token) -> bool:
        return bool(words)

    def clause(
        self, subject: NounPhrase, negated: bool, predicate: tuple[str, NounPhrase | None]
    ) -> Clause:
        relation, obj = predicate
        return Clause(subject, relation, obj, negated)

    def possession(self, subject: NounPhrase, obj: NounPhrase) -> Clause:
        return Clause(subject, "has", obj)

    def copula(self, *words: Token) -> bool:
        return any(word.lower() in ("not", "isn't", "aren't") for word in words)

    def relation(self, prep: str, obj: NounPhrase) -> tuple[str, NounPhrase | None]:
        return prep, obj

    def state(self, word: Token, obj: NounPhrase | None = None) -> tuple[str, NounPhrase | None]:
        return word.lower(), obj

    # the end of a task
    def done(self, *words: Token) -> DoneFrame:
        return DoneFrame(self.text.strip())

    def stop(self, *words: Token) -> StopFrame:
        return StopFrame(self.text.strip())


def _failure(text: str, error: LarkError) -> ParseFailure:
    """The ParseFailure for a lark error, naming the column and word where parsing stopped."""
    if isinstance(error, UnexpectedToken) and error.token.type != "$END":
        token = error.token
        if token.type == "_END":  # the sentence ends too early: "Put the soda in."
            return ParseFailure(text, token.column, None)
        return ParseFailure(text, token.column, text[token.start_pos : token.end_pos])
    if isinstance(error, UnexpectedCharacters):
        word = text[error.pos_in_stream or 0 :].split(maxsplit=1)
        return ParseFailure(text, error.column, word[0] if word else None)
    return ParseFailure(text, len(text.rstrip()) + 1, None)


def _parse(text: str, start: str) -> object:
    if len(text) > MAX_LENGTH:
        raise ParseFailure(text)
    try:
        tree = _lark().parse(_CURLY_APOSTROPHE.sub("'", text), start=start)
        return _ToFrames(text).transform(tree)
    except LarkError as error:
        raise _failure(text, error) from None


def parse(text: str) -> Frame:
    """One sentence to a frame: "Pick up the soda." -> CommandFrame(verb "pick", particle "up").

    Questions and goals said as wishes are read first (their first words say so: "Where
    is ...", "The soda should be ..."), then commands, goals and the rest; when neither
    reads, the failure is the one that read further."""
    try:
        frame = _parse(text, "statement")
    except ParseFailure as first:
        try:
            frame = _parse(text, "sentence")
        except ParseFailure as second:
            raise _further(first, second) from None
    if not isinstance(frame, Frame):
        raise ParseFailure(text)
    return frame


def _further(first: ParseFailure, second: ParseFailure) -> ParseFailure:
    """The failure that read more of the sentence (the command's, when they tie)."""
    end = len(second.text) + 2
    return first if (first.column or end) > (second.column or end) else second


def parse_noun_phrase(text: str) -> NounPhrase:
    """A bare noun phrase, as an answer to "Which one?": "the green one", "David"."""
    phrase = _parse(text, "noun_phrase")
    if not isinstance(phrase, NounPhrase):
        raise ParseFailure(text)
    return phrase
