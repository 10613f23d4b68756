"""English sentences to semantic frames: syntax only, no grounding (forms: grammar.lark).

`parse` turns one sentence into a frame (frames.py), `parse_noun_phrase` a bare noun phrase
("the green one") into a NounPhrase; both raise ParseFailure, and nothing else, for any text
that matches no form, with the 1-based column and the word where parsing stopped (None at the
end). `load` loads the parser before a first sentence needs it."""

from __future__ import annotations

import functools
import re
from dataclasses import replace
from pathlib import Path
from typing import Any

from lark import Lark, Token, v_args
from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedToken, VisitError

from teachable.errors import ParseFailure
from teachable.language.compiled import lalr_parser
from teachable.language.conditions_said import ConditionForms
from teachable.language.corrections import CorrectionForms
from teachable.language.frames import (
    CATEGORY,
    IDENTITY,
    NUMBER_WORDS,
    AgainFrame,
    ArgValue,
    Clause,
    ClockFrame,
    CommandFrame,
    DoneFrame,
    FactFrame,
    ForgetFrame,
    Frame,
    FrameArg,
    GoalFrame,
    NounPhrase,
    Number,
    QuestionFrame,
    Quoted,
    Restriction,
    StepsFrame,
    StopFrame,
    SynonymFrame,
    state_of,
)
from teachable.language.free_relatives import FreeRelativeForms
from teachable.language.questions import QuestionForms
from teachable.language.stepping import StepForms
from teachable.language.structures import structured
from teachable.language.timing import TimingForms
from teachable.language.wishing import WishForms

MAX_LENGTH = 1000
"""Characters in one utterance: longer texts are rejected without parsing (the dialog says
so before it parses); no sentence is that long."""

_CURLY_APOSTROPHE = re.compile(r"(?<=\w)’(?=\w)")


@functools.cache
def _lark() -> Lark:
    grammar = Path(__file__).with_name("grammar.lark").read_text(encoding="utf-8")
    start = ["sentence", "statement", "noun_phrase", "fact"]  # built once, then kept (compiled)
    return lalr_parser(grammar, lexer="contextual", start=start, maybe_placeholders=True)


load = _lark  # the parser, loaded now rather than by the first sentence (a front end starting)


@v_args(inline=True)
class _ToFrames(
    QuestionForms,
    TimingForms,
    CorrectionForms,
    StepForms,
    ConditionForms,
    WishForms,
    FreeRelativeForms,
):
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

    def as_prep(self, word: Token) -> str:
        return word.lower()

    def how_often(self, value: Number) -> FrameArg:
        return FrameArg("", value)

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
        number = float(value) if value.type == "NUMBER" else float(NUMBER_WORDS[value.lower()])
        return Number(number, unit.lower() if unit is not None else None)

    # noun phrases
    def det_np(self, det: Token, *items: Token | Restriction | tuple[Any, ...]) -> NounPhrase:
        words = [x for i in items for x in (i if isinstance(i, tuple) else (i,))]
        where = tuple(w for w in words if isinstance(w, Restriction))
        tokens = [w for w in words if isinstance(w, Token) and w.type != "RELATIVE"]
        tokens[-1:-1] = [w for w in words if isinstance(w, Token) and w.type == "RELATIVE"]
        while det.lower() == "all" and len(tokens) > 1 and tokens[0].lower() in ("the", "of"):
            tokens = tokens[1:]  # "all the blocks", "all of the blocks"
        *modifiers, head = (word.lower() for word in tokens)
        text = self._span(det, tokens[-1])
        return NounPhrase(text, head, tuple(modifiers), det.lower(), where)

    def relative(self, *items: Token | str | NounPhrase) -> tuple[Restriction | Token, ...]:
        """Where the thing is, and what it is like (a word put before the head)."""
        out: list[Restriction | Token] = []
        for i, item in enumerate(items):
            if isinstance(item, NounPhrase) and isinstance(items[i - 1], str):
                out.append(Restriction(str(items[i - 1]), item))
            elif isinstance(item, Token) and item.type == "RELATIVE":
                out.append(item)
        return tuple(out)

    def rel_property(self, word: Token) -> Token:
        return Token("RELATIVE", word.lower(), word.start_pos, end_pos=word.end_pos)

    def np_where(self, np: NounPhrase, relation: str, place: NounPhrase) -> NounPhrase:
        return NounPhrase(
            np.text, np.head, np.modifiers, np.determiner, (Restriction(relation, place),)
        )

    def of_np(self, container: NounPhrase, contents: NounPhrase) -> NounPhrase:
        return replace(contents, part=container)  # "the can of soda" names the soda

    def bare_np(self, *words: Token) -> NounPhrase:
        *modifiers, head = (word.lower() for word in words)
        return NounPhrase(self._span(words[0], words[-1]), head, tuple(modifiers))

    # goals: every clause rule gives one Clause per subject ("the soda and the mug are ...")
    def goal(self, *items: Clauses | bool | str | NounPhrase) -> GoalFrame:
        only, turn, more = any(i is True for i in items), "turn" in items, "more" in items
        return GoalFrame(self.text.strip(), _flat(items), only, turn, more)

    def verb_clause(self, subjects: tuple[NounPhrase, ...], *rest: Any) -> Clauses:
        verb, obj = rest[-2], rest[-1]  # "the mug contains water": the verb is the relation
        return _clauses(subjects, (str(verb), obj))

    def relation_verb(self, word: Token) -> str:
        return word.lower()

    def there_is(self, thing: NounPhrase, relation: str, place: NounPhrase) -> Clauses:
        return (Clause(thing, relation, place),)

    def turn(self, *words: Token) -> str:
        return "turn"

    def more(self, *words: Token) -> str:  # "Another goal is ...", "The goal is also ..."
        return "more"

    def wish(self, *items: Clauses | NounPhrase) -> GoalFrame:
        return GoalFrame(self.text.strip(), _flat(items))

    def only(self, *words: Token) -> bool:
        return True

    def also_np(self, np: NounPhrase) -> NounPhrase:
        return np  # "... as well as the mug": the clause before, said of it

    def subjects(self, *items: Token | NounPhrase) -> tuple[NounPhrase, ...]:
        return tuple(i for i in items if isinstance(i, NounPhrase))

    def small_clause(self, subjects: tuple[NounPhrase, ...], predicate: Predicate) -> Clauses:
        return _clauses(subjects, predicate)

    def wish_is(self, subjects: tuple[NounPhrase, ...], *rest: Any) -> Clauses:
        """ "The soda should (always) be in the fridge.": the predicate comes last."""
        lasting = rest[0] if len(rest) == 2 and isinstance(rest[0], str) else None
        return _clauses(subjects, rest[-1], lasting=lasting)

    def wish_is_not(self, subjects: tuple[NounPhrase, ...], predicate: Predicate) -> Clauses:
        return _clauses(subjects, predicate, negated=True)

    def wish_np(self, np: NounPhrase) -> Clauses:
        """ "I want the fridge closed": the noun phrase took the state word along."""
        clause = state_of(np)
        if clause is None:
            raise _NoParse(np.text)
        return (clause,)

    def clause_become(self, subjects: tuple[NounPhrase, ...], predicate: Predicate) -> Clauses:
        return _clauses(subjects, predicate)

    def again(self, *items: Token | NounPhrase) -> AgainFrame:
        thing = next(i for i in items if isinstance(i, NounPhrase))
        return AgainFrame(self.text.strip(), thing)

    def synonym(self, word: str, task: str) -> SynonymFrame:
        return SynonymFrame(self.text.strip(), word, task)

    def forget(self, task: str) -> ForgetFrame:
        return ForgetFrame(self.text.strip(), task)

    def syn_verb(self, *words: Token) -> str:
        return " ".join(w.lower() for w in words)

    # questions: the rest are in questions.py
    def ask_whether(
        self, subject: NounPhrase, negated: bool, predicate: tuple[str, NounPhrase | None]
    ) -> QuestionFrame:
        relation, obj = predicate
        return QuestionFrame(self.text.strip(), "whether", subject, relation, obj, negated=negated)

    def ask_whether_np(self, np: NounPhrase) -> QuestionFrame:
        """ "Is the fridge open?": the noun phrase took the state word along."""
        (clause,) = self.wish_np(np)
        return QuestionFrame(self.text.strip(), "whether", clause.subject, clause.relation)

    def copula_tail(self, *words: Token) -> bool:
        return bool(words)

    def clause(
        self,
        subjects: tuple[NounPhrase, ...],
        negated: bool,
        lasting: str | None,
        predicate: Predicate,
    ) -> Clauses:
        return _clauses(subjects, predicate, negated, lasting)

    copula_clause = clause

    def fact_is(
        self, subjects: tuple[NounPhrase, ...], negated: bool, predicate: Predicate
    ) -> Clauses:
        return _clauses(subjects, predicate, negated)

    def possession(self, subjects: tuple[NounPhrase, ...], obj: NounPhrase) -> Clauses:
        return _clauses(subjects, ("has", obj))

    def copula(self, *words: Token) -> bool:
        return any(word.lower() in ("not", "isn't", "aren't") for word in words)

    def relation(self, prep: str, obj: NounPhrase) -> tuple[str, NounPhrase | None]:
        return prep, obj

    def state(self, word: Token, obj: NounPhrase | None = None) -> tuple[str, NounPhrase | None]:
        return word.lower(), obj

    def category(self, *words: Token) -> tuple[str, NounPhrase | None]:
        """ "is a person": the relation CATEGORY with the kind as its object."""
        *modifiers, head = (w.lower() for w in words)
        text = "a " + " ".join(words)
        return CATEGORY, NounPhrase(text, head, tuple(modifiers), "a")

    # facts told
    def facts(self, *items: Clauses | NounPhrase | ClockFrame) -> FactFrame | ClockFrame:
        passing = next((i for i in items if isinstance(i, ClockFrame)), None)
        if passing is not None:
            return passing  # "Ten minutes pass."
        return self.clock_fact(FactFrame(self.text.strip(), _flat(items)))

    def identity(self, subjects: tuple[NounPhrase, ...], negated: bool, the: NounPhrase) -> Clauses:
        return _clauses(subjects, (IDENTITY, the), negated)

    fact_copula = copula  # "is", "is not", "isn't" (and "now", "still" after them)
    the_np = det_np  # "the main office", after "David's office is"

    # the end of a task
    def done(self, *words: Token) -> DoneFrame:
        return DoneFrame(self.text.strip())

    def stop(self, *words: Token) -> StopFrame:
        return StopFrame(self.text.strip())


Predicate = tuple[str, NounPhrase | None]
Clauses = tuple[Clause, ...]


class _NoParse(Exception):
    """A tree that reads but means no frame (raised inside the transformer)."""


def _clauses(
    subjects: tuple[NounPhrase, ...],
    predicate: Predicate,
    negated: bool = False,
    lasting: str | None = None,
) -> Clauses:
    """One clause per subject; "never" is "always not"."""
    relation, obj = predicate
    negated = negated != (lasting == "never")
    return tuple(Clause(s, relation, obj, negated, lasting or "") for s in subjects)


def _flat(items: tuple[object, ...]) -> Clauses:
    """The clauses in order; a bare noun phrase ("as well as the mug") takes the predicate of
    the clause before it."""
    out: list[Clause] = []
    for item in items:
        if isinstance(item, tuple):
            out.extend(c for c in item if isinstance(c, Clause))
        elif isinstance(item, NounPhrase) and out:
            last = out[-1]
            out.append(replace(last, subject=item))
    return tuple(out)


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
    lark = _lark()  # a grammar that does not build is a bug, never "I don't understand"
    try:
        tree = lark.parse(_CURLY_APOSTROPHE.sub("'", text), start=start)
        return _ToFrames(text).transform(tree)
    except VisitError as error:
        if isinstance(error.orig_exc, _NoParse | ParseFailure):
            raise ParseFailure(text) from None
        raise
    except LarkError as error:
        raise _failure(text, error) from None


@functools.lru_cache(maxsize=1024)
def parse(text: str) -> Frame:
    """One sentence to a frame: "Pick up the soda." -> CommandFrame(verb "pick", particle "up").

    A frame is a value of the text alone, so the frames of the last sentences read are kept
    (a command said again, as a taught task is, is not parsed again); a sentence that does
    not parse is tried again each time.

    Questions and goals said as wishes are read first (their first words say so: "Where
    is ...", "The soda should be ..."), then commands, goals and the rest. A fact told
    ("Bethany is in the kitchen.") is read where the sentence would be a command, for a
    sentence "X is ..." never starts one ("bethany" is no verb), and never from a
    sentence left unfinished ("The goal is that"). When none reads, the failure is the one
    that read furthest."""
    try:
        frame = _parse(text, "statement")
    except ParseFailure as first:
        try:
            frame = _parse(text, "sentence")
        except ParseFailure as second:
            if second.word is None and second.column is not None:
                raise _further(first, second) from None  # "The goal is that": unfinished
            frame = _fact(text, _further(first, second))
        else:
            if isinstance(frame, CommandFrame | StepsFrame):
                frame = _fact(text, None) or frame
    if not isinstance(frame, Frame):
        raise ParseFailure(text)
    return structured(frame)


def _fact(text: str, failure: ParseFailure | None) -> object:
    """The fact the text tells; else None, or the failure that read further (when given)."""
    try:
        return _parse(text, "fact")
    except ParseFailure as third:
        if failure is None:
            return None
        raise _further(failure, third) from None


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
