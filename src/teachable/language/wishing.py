"""The transformer methods of goals said without a verb of being: of the robot itself, with
no subject ("Be in the kitchen.", "Make sure to be holding the mug."; "make sure to" is taken
off before parsing, english.toml's openers), and a thing with its state as one noun phrase
after a colon or "to have" ("One more goal: the fridge closed.", "The goal is to keep the
fridge closed."). The subject left out is "you", the robot, as in "Make sure you are in the
kitchen.", so that what is asked is the robot's own state and never a task named "be".
parser.py's transformer takes them over."""

from __future__ import annotations

from lark import Token, Transformer, v_args

from teachable.errors import ParseFailure
from teachable.language.frames import Clause, NounPhrase, state_of

Predicate = tuple[str, NounPhrase | None]

_YOU = NounPhrase("you", "you")


@v_args(inline=True)
class WishForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def be_clause(self, predicate: Predicate) -> tuple[Clause, ...]:
        relation, obj = predicate
        return (Clause(_YOU, relation, obj),)

    def state_np(self, np: NounPhrase) -> tuple[Clause, ...]:
        """ "the fridge closed": the noun phrase took the state word along."""
        clause = state_of(np)
        if clause is None:
            raise ParseFailure(self.text)  # "Goal: the fridge.": no state
        return (clause,)
