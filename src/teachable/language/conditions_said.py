"""The transformer methods of conditions and loops in the orders and words people say them
(grammar.lark's `conditional`, `otherwise`, `repeated` and `loop_test` rules): "If the fridge
is closed then open it.", "Close the pantry if it is open.", "In case the pantry is closed,
open it.", "Unless the fridge is closed, close it.", "As long as C, ..." (a loop, as "While
C, ..."). A condition said after its command means what it means said first: the frame is
the same, and "it" in the condition is the thing the command names ("Close the pantry if it
is open." is "If the pantry is open, close the pantry."). parser.py's transformer takes
them over."""

from __future__ import annotations

from dataclasses import replace

from lark import Token, Transformer, v_args

from teachable.errors import ParseFailure
from teachable.language.english import english
from teachable.language.frames import (
    Clause,
    CommandFrame,
    ConditionFrame,
    GoalFrame,
    LoopFrame,
    NounPhrase,
    StepsFrame,
)

Clauses = tuple[Clause, ...]
Body = CommandFrame | GoalFrame | StepsFrame


@v_args(inline=True)
class ConditionForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def conditional(self, *items: Clauses | Body) -> ConditionFrame:
        body = next(i for i in items if isinstance(i, Body))
        return ConditionFrame(self.text.strip(), _clauses(items), body)

    def conditional_after(self, command: CommandFrame, *clauses: Clauses) -> ConditionFrame:
        """ "Close the pantry if it is open.": never "Check if the fridge is open.", whose
        "if" asks whether (a verb of english.toml's `[conditions] asking`)."""
        words = english()
        asking = words.conditions_asking | words.speaker  # "Let me know if ..."
        if command.verb in words.conditions_asking and all(
            isinstance(a.value, NounPhrase) and set(a.value.words) <= asking for a in command.args
        ):  # "Check if ...", "Tell me if ...": but "Say 'Hi.' if David is here."
            raise ParseFailure(self.text)
        said = _clauses(clauses)
        unclear = _unclear(said, command)
        return ConditionFrame(
            self.text.strip(), _of_command(said, command), command, False, unclear
        )

    def unless(self, clauses: Clauses, *items: Clauses | Body) -> ConditionFrame:
        """ "Unless the fridge is closed, close it.": if the fridge is not closed."""
        body = next(i for i in items if isinstance(i, Body))
        return ConditionFrame(self.text.strip(), _negated(clauses), body)

    def unless_after(self, command: CommandFrame, clauses: Clauses) -> ConditionFrame:
        said = _of_command(_negated(clauses), command)
        return ConditionFrame(self.text.strip(), said, command, False, _unclear(clauses, command))

    def otherwise(self, body: CommandFrame | GoalFrame) -> ConditionFrame:
        return ConditionFrame(self.text.strip(), (), body, otherwise=True)

    def repeated(self, body: CommandFrame, test: str, *clauses: Clauses) -> LoopFrame:
        return LoopFrame(self.text.strip(), body, 0, _clauses(clauses), test == "until")

    def loop_test(self, word: Token) -> str:
        return word.lower()

    def as_long_as(self, *words: Token) -> str:
        return "while"


def _clauses(items: tuple[object, ...]) -> Clauses:
    return tuple(c for item in items if isinstance(item, tuple) for c in item)


def _negated(clauses: Clauses) -> Clauses:
    return tuple(replace(c, negated=not c.negated) for c in clauses)


def _pronoun(np: NounPhrase | None) -> bool:
    if np is None or np.determiner is not None or np.modifiers:
        return False
    return np.head in english().together or np.head == "it"


def _unclear(clauses: Clauses, command: CommandFrame) -> tuple[str, ...]:
    """The things "it" in the condition could be, when the command names more than one
    ("Put the soda in the fridge if it is open."): none is taken for it, the agent asks."""
    named = [
        a.value.text
        for a in command.args
        if isinstance(a.value, NounPhrase) and not _pronoun(a.value) and a.value.head != "there"
    ]
    if len(named) < 2 or not any(_pronoun(c.subject) or _pronoun(c.object) for c in clauses):
        return ()
    return tuple(named)


def _of_command(clauses: Clauses, command: CommandFrame) -> Clauses:
    """The clauses with "it" (or "them") as the thing the command names: its object, else
    the one noun phrase it has; "there" as the place it names ("Go to the copy room if the
    stapler is there.": in the copy room, english.toml's `[conditions] there`). Each is left
    as said when the command names none, or several."""
    phrases = [a.value for a in command.args if isinstance(a.value, NounPhrase)]
    objects = [a.value for a in command.args if a.role == "" and isinstance(a.value, NounPhrase)]
    there = english().conditions_there
    places = [
        (there[a.role], a.value)
        for a in command.args
        if a.role in there and isinstance(a.value, NounPhrase)
    ]
    thing = objects[0] if objects else phrases[0] if len(phrases) == 1 else None
    place = places[0] if len(places) == 1 else None
    pronouns = english().together | {"it"}

    def named(np: NounPhrase | None) -> NounPhrase | None:
        if np is None or np.determiner is not None or np.modifiers:
            return np
        if np.head in pronouns and thing is not None:
            return thing
        return place[1] if np.head == "there" and place is not None else np

    def placed(clause: Clause) -> Clause:
        if clause.relation == "there" and clause.object is None and place is not None:
            return replace(clause, relation=place[0], object=place[1])  # "is there"
        return replace(
            clause, subject=named(clause.subject) or clause.subject, object=named(clause.object)
        )

    return tuple(placed(c) for c in clauses)
