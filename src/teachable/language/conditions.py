"""Conditions of steps, goals and loops: "if the fridge is closed", "until the table is
clear", "while a plate is on the table", and the sets and new things of "every can in the
kitchen" and "an object from the table".

A definite phrase names an entity, as in a goal; an indefinite one ("a plate", "something")
is a variable (`?c1`) that the condition binds when it is tested, described by its kind
(`plate(?c1)`). What is said after the condition may name the same thing again ("the
plate", "it"): `witness` is what each variable stands for now, so that the rest of the
sentence is read about it and then kept over the variable."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace

from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import Clause, NounPhrase
from teachable.language.goals import Reader, category, clause_literal
from teachable.language.meanings import Overrides, Phrases, Problem, Which
from teachable.language.messages import english as inflection
from teachable.reasoning.match import match
from teachable.world.atoms import Atom, Literal, State

INDEFINITE = ("a", "an", "some", "any")
QUANTIFIED = ("every", "each", "all")


@dataclass
class Reading:
    """A condition read: its literals, what each variable stands for now (when anything
    does) and the words that name each variable."""

    literals: tuple[Literal, ...] = ()
    witness: dict[str, str] = field(default_factory=dict)
    words: dict[str, str] = field(default_factory=dict)  # variable -> head word ("plate")


def is_indefinite(np: NounPhrase) -> bool:
    if np.determiner is None:
        return np.head in english().structure.indefinite and not np.modifiers
    return np.determiner in INDEFINITE


def read_condition(
    reader: Reader,
    clauses: Sequence[Clause],
    beliefs: State,
    overrides: Overrides,
    first: int = 1,
) -> Reading | Problem | Which:
    """The literals the clauses say, over entities and variables ?c<first>, ..."""
    reading = Reading()
    kinds: list[Literal] = []
    by_text: dict[str, str] = {}
    phrases: Phrases = {}

    def variable(np: NounPhrase) -> str | Problem | None:
        if not is_indefinite(np):
            return None
        if np.text.lower() in by_text:
            return by_text[np.text.lower()]
        var = f"?c{first + len(by_text)}"
        by_text[np.text.lower()] = var
        reading.words[var] = np.head
        described = describe(reader, np, var)
        if isinstance(described, Problem):
            return described
        kinds.extend(described)
        return var

    literals: list[Literal] = []
    for clause in clauses:
        lit = clause_literal(reader, clause, beliefs, overrides, phrases, variable)
        if not isinstance(lit, Literal):
            return lit
        literals.append(lit)
    reading.literals = (*kinds, *literals)
    variables = list(by_text.values())
    found = _first(match(reading.literals, beliefs), variables) or _first(
        match(kinds, beliefs), variables
    )
    if found is not None:
        reading.witness = {v: found[v] for v in variables if v in found}
    return reading


def _first(found: Iterable[dict[str, str]], variables: Sequence[str]) -> dict[str, str] | None:
    """The binding whose values come first by name: never the first the beliefs' hashing
    gives, which differs between processes (which block "every block" starts with)."""
    return min(found, key=lambda b: tuple(b.get(v, "") for v in variables), default=None)


def describe(reader: Reader, np: NounPhrase, var: str) -> tuple[Literal, ...] | Problem:
    """What a phrase for any one thing says of it: its kind ("a plate", "every can"; in the
    singular), nothing for "something"."""
    words = english().structure
    if np.determiner is None and np.head in words.indefinite:
        return ()
    if np.head in words.things:  # "every grabbable thing": what its modifiers say
        said = [Literal(Atom(m, (var,))) for m in np.modifiers if reader.arity.get(m) == 1]
        if not np.modifiers and not np.where:  # "Discard everything.": of what?
            return Problem(messages.say("too_wide"))
        if len(said) != len(np.modifiers) or (not said and not np.where):
            return Problem(messages.say("unknown_word", word=" ".join(np.words)))
        return tuple(said)  # "each thing on the table": where it is says it
    singular = inflection().singular_noun(np.head)
    head = singular if isinstance(singular, str) and singular else np.head
    kind = NounPhrase(np.text, head, np.modifiers, np.determiner)
    found = category(reader, var, kind, False)
    if isinstance(found, Problem) and head != np.head:  # "all the papers": a plural name
        found = category(reader, var, replace(kind, head=np.head), False)
    if isinstance(found, Problem):
        return Problem(messages.say("unknown_word", word=" ".join(np.words)))
    said = [Literal(Atom(m, (var,))) for m in np.modifiers if reader.arity.get(m) == 1]
    return (found, *(lit for lit in said if lit != found))  # "a red block": red, too


def members(
    reader: Reader, np: NounPhrase, var: str, beliefs: State, overrides: Overrides
) -> Reading | Problem | Which:
    """ "every can in the kitchen": the kind of the members and where they are, and one of
    them now."""
    kind = describe(reader, np, var)
    if isinstance(kind, Problem):
        return kind
    literals = list(kind)
    if not literals and not np.where:
        return Problem(messages.say("unknown_word", word=" ".join(np.words)))
    for restriction in np.where:
        place = reader.ground(restriction.place, beliefs, overrides)
        entity = getattr(place, "entity", None)
        if entity is None:
            problem = reader.problem_of(place)
            return problem if problem is not None else Problem(messages.say("nothing_to_repeat"))
        word = restriction.relation  # "off the desk" is where a thing is, not a lamp's "off"
        source = word in english().sources
        relation = (None if source else reader.lexicon.relations.get(word)) or _source(
            word, entity, beliefs
        )
        literals.append(Literal(Atom(relation, (var, entity))))
    reading = Reading(tuple(literals), words={var: np.head})
    found = _first(match(reading.literals, beliefs), [var])
    if found is None:
        return Problem(messages.say("unseen", what=messages.indefinite(np.words)))
    reading.witness = {var: found[var]}
    return reading


def _source(word: str, place: str, beliefs: State) -> str:
    """What "from", "out of" or "off" a place says of a thing there: on it when things are
    believed on it (a table), else in it (english.toml's `source_places`)."""
    if word not in english().sources:
        return word
    held = {a.pred for a in beliefs if len(a.args) == 2 and a.args[1] == place}
    on = "on" in held and "in" not in held
    return "on" if on else english().source_places.get(word, word)
