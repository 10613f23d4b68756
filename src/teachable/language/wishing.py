"""The transformer methods of goals said to the robot about itself, with no subject: "Be in
the kitchen.", "Make sure to be holding the mug." (grammar.lark's `be_clause`; "make sure
to" is taken off before parsing, english.toml's openers). The subject is "you", the robot,
as in "Make sure you are in the kitchen.", so that what is asked is the robot's own state
and never a task named "be". parser.py's transformer takes them over."""

from __future__ import annotations

from lark import Token, Transformer, v_args

from teachable.language.frames import Clause, NounPhrase

Predicate = tuple[str, NounPhrase | None]

_YOU = NounPhrase("you", "you")


@v_args(inline=True)
class WishForms(Transformer[Token, object]):
    def be_clause(self, predicate: Predicate) -> tuple[Clause, ...]:
        relation, obj = predicate
        return (Clause(_YOU, relation, obj),)
