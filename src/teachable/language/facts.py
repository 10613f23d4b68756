"""Fact sentences to literals over entities: what the instructor tells as true.

- "The milk is in the fridge.", "Bethany is in the conference room.", "David has the
  package.", "The fridge is open." read as goal clauses do (goals.py): in(milk, fridge), ...
- "The fork is a utensil." is the kind, a one-place predicate: utensil(fork). A kind the agent
  has no word for is a new one, learned: "The fork is a kitchen utensil." gives
  kitchen-utensil(fork) and utensil(fork). A state or property word it does not know ("The
  mug is fragile.") is refused: "X is a Y" is how a new word for things is taught.
- "The mug is David's." is the relation the lexicon names for "'s": belongs-to(mug, david);
  "David's office is the main office." and "The main office is David's office." say that and
  the kind: belongs-to(main-office, david), office(main-office).

Whether a fact is a belief (where things are, what state they are in) or lasts (kinds,
properties, owners) is not decided here: the agent's models say which predicates change."""

from __future__ import annotations

from dataclasses import dataclass

from teachable.language import messages
from teachable.language.frames import CATEGORY, IDENTITY, Clause, FactFrame, GoalFrame, NounPhrase
from teachable.language.goals import Reader, read_goal
from teachable.language.grounding import Concept, Grounded, Unseen, is_english
from teachable.language.known import POSSESSIVE, owner_word, possessive
from teachable.language.meanings import Overrides, Phrases, Problem, Which
from teachable.world.atoms import Atom, Literal, State


@dataclass(frozen=True, slots=True)
class Told:
    """What a fact sentence says: literals over entities, in order, and the words that
    named each entity."""

    literals: tuple[Literal, ...]
    phrases: Phrases


Reading = tuple[Literal, ...] | Problem | Which


def read_facts(
    reader: Reader, frame: FactFrame, beliefs: State, overrides: Overrides
) -> Told | Problem | Which:
    """The facts a fact sentence tells, or why they cannot be taken."""
    literals: list[Literal] = []
    phrases: Phrases = {}
    for clause in frame.clauses:
        read = _clause(reader, frame.text, clause, beliefs, overrides, phrases)
        if not isinstance(read, tuple):
            return read
        literals.extend(read)
    return Told(tuple(literals), phrases)


def _clause(
    reader: Reader,
    text: str,
    clause: Clause,
    beliefs: State,
    overrides: Overrides,
    phrases: Phrases,
) -> Reading:
    if clause.relation == IDENTITY and clause.object is not None:
        return _identity(reader, clause, beliefs, overrides, phrases)
    subject = _thing(reader, clause.subject, beliefs, overrides, phrases)
    if not isinstance(subject, str):
        return subject
    if clause.relation == CATEGORY and clause.object is not None:
        return _kind(reader, subject, clause.object, clause.negated)
    owner = owner_word(clause.relation)
    if owner is not None:  # "The mug is David's.", "The main office is David's office."
        owned = _owned(reader, subject, owner, clause, beliefs, overrides, phrases)
        if not isinstance(owned, tuple) or clause.object is None or clause.negated:
            return owned
        kind = _kind(reader, subject, clause.object, False)
        return (*owned, *kind) if isinstance(kind, tuple) else kind
    named = {clause.subject: subject}
    if clause.object is not None:  # what it names, said as a fact's phrase is
        obj = _thing(reader, clause.object, beliefs, overrides, phrases)
        if not isinstance(obj, str):
            return obj
        named[clause.object] = obj
    goal = read_goal(reader, GoalFrame(text, (clause,)), beliefs, {**overrides, **named})
    if isinstance(goal, Problem | Which):
        return goal
    phrases.update(goal.phrases)
    return goal.literals


def _identity(
    reader: Reader, clause: Clause, beliefs: State, overrides: Overrides, phrases: Phrases
) -> Reading:
    """ "David's office is the main office.": the main office is David's, and an office."""
    assert clause.object is not None
    thing = _thing(reader, clause.object, beliefs, overrides, phrases)
    if not isinstance(thing, str):
        return thing
    split = possessive(clause.subject)
    if split is None:
        same = _thing(reader, clause.subject, beliefs, overrides, phrases)
        if not isinstance(same, str):
            return same
        if same != thing:
            one, other = clause.subject.text, clause.object.text
            return Problem(messages.say("two_things", one=one, other=other))
        return ()  # "The soda is the soda."
    owner_np, kind = split
    owned = _owned_by(reader, thing, owner_np, clause.negated, beliefs, overrides, phrases)
    if not isinstance(owned, tuple) or clause.negated:
        return owned
    category = _kind(reader, thing, kind, False)
    return (*owned, *category) if isinstance(category, tuple) else category


def _owned(
    reader: Reader,
    subject: str,
    owner: str,
    clause: Clause,
    beliefs: State,
    overrides: Overrides,
    phrases: Phrases,
) -> Reading:
    """ "The mug is David's.": the owner's phrase is the word without its "'s"."""
    words = clause.relation.split()
    owner_np = NounPhrase(owner, owner, tuple(words[:-1]))
    return _owned_by(reader, subject, owner_np, clause.negated, beliefs, overrides, phrases)


def _owned_by(
    reader: Reader,
    thing: str,
    owner_np: NounPhrase,
    negated: bool,
    beliefs: State,
    overrides: Overrides,
    phrases: Phrases,
) -> Reading:
    relation = reader.lexicon.relations.get(POSSESSIVE)
    if relation is None:
        return Problem(messages.say("unknown_word", word=POSSESSIVE))
    owner = _thing(reader, owner_np, beliefs, overrides, phrases)
    if not isinstance(owner, str):
        return owner
    return (Literal(Atom(relation, (thing, owner)), positive=not negated),)


def _kind(reader: Reader, subject: str, kind: NounPhrase, negated: bool) -> Reading:
    """ "is a utensil": the kind the words name, a one-place predicate; a kind the agent has
    no word for is new ("a kitchen utensil": kitchen-utensil and utensil)."""
    joined = "-".join(kind.words)
    names = [joined] if joined == kind.head else [joined, kind.head]
    for pred in names:
        if reader.arity.get(pred) == 1:
            return (Literal(Atom(pred, (subject,)), positive=not negated),)
    if any(pred in reader.arity for pred in names) or not kind.head.isalpha():
        return Problem(messages.say("unknown_word", word=" ".join(kind.words)))
    return tuple(Literal(Atom(pred, (subject,)), positive=not negated) for pred in names)


def _thing(
    reader: Reader, np: NounPhrase, beliefs: State, overrides: Overrides, phrases: Phrases
) -> str | Problem | Which:
    """The entity a phrase of a fact names; a thing the agent knows nothing of is said so."""
    g = reader.ground(np, beliefs, overrides)
    if isinstance(g, Grounded):
        phrases.setdefault(g.entity, np.words)
        return g.entity
    if isinstance(g, Concept) and not is_english(g.word) and g.word not in reader.vocabulary:
        return Problem(messages.say("unknown_word", word=g.word))
    if isinstance(g, Concept | Unseen):
        return Problem(messages.say("no_such_thing", what=" ".join(np.words)))
    problem = reader.problem_of(g)
    assert problem is not None
    return problem
