"""Goal sentences to goals: each clause's phrases grounded to entities, its words to a
predicate of the domain ("is in" -> in, "isn't open" -> closed where the lexicon names the
complement), as literals over what the beliefs know."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from typing import Protocol

from teachable.language import messages
from teachable.language.frames import CATEGORY, Clause, GoalFrame, NounPhrase, state_of
from teachable.language.grounding import Concept, Grounded, Grounding, is_english
from teachable.language.known import POSSESSIVE, owner_word
from teachable.language.lexicon import Lexicon
from teachable.language.meanings import Goal, Overrides, Phrases, Problem, Which
from teachable.reasoning.models import ActionModel
from teachable.world.atoms import Atom, Literal, State
from teachable.world.entities import SELF


class Reader(Protocol):
    """What reading a goal needs of the interpreter."""

    @property
    def lexicon(self) -> Lexicon: ...

    @property
    def arity(self) -> Mapping[str, int]: ...

    @property
    def vocabulary(self) -> frozenset[str]: ...

    @property
    def types(self) -> Mapping[str, tuple[tuple[str, ...], ...]]: ...

    @property
    def static(self) -> State: ...

    def ground(self, np: NounPhrase, beliefs: State, overrides: Overrides) -> Grounding: ...

    def problem_of(self, g: Grounding) -> Problem | Which | None: ...

    def is_person(self, entity: str) -> bool: ...

    def is_place_pronoun(self, word: str) -> bool: ...

    @property
    def place_role(self) -> str: ...


def read_goal(
    reader: Reader, frame: GoalFrame, beliefs: State, overrides: Overrides
) -> Goal | Problem | Which:
    """The goal a goal sentence states, or why it cannot be taken."""
    literals: list[Literal] = []
    phrases: Phrases = {}
    for clause in frame.clauses:
        lit = clause_literal(reader, _state_taken(reader, clause), beliefs, overrides, phrases)
        if not isinstance(lit, Literal):
            return lit
        literals.append(lit)
    return Goal(tuple(literals), phrases)


def _state_taken(reader: Reader, clause: Clause) -> Clause:
    """A subject that took a state word along is the thing in that state: "the pantry open"
    in "the soda in the garbage and the pantry open" (given the place of the clause before,
    or read as one of two subjects) is that the pantry is open, never that the pantry is in
    the garbage. A word names a state when the lexicon has it for a predicate of one thing
    (not a kind: "the green mug" is no state "mug" of "the green")."""
    state = state_of(clause.subject)
    if state is None or clause.negated or not _one_place(reader, state.relation):
        return clause
    return replace(state, lasting=clause.lasting)


def _one_place(reader: Reader, word: str) -> bool:
    lexicon = reader.lexicon
    if word in lexicon.states:
        return True
    predicate = lexicon.relations.get(word)
    return predicate is not None and reader.arity.get(predicate) == 1


def _entity(
    reader: Reader,
    np: NounPhrase,
    beliefs: State,
    overrides: Overrides,
    phrases: dict[str, tuple[str, ...]],
) -> str | Problem | Which:
    g = reader.ground(np, beliefs, overrides)
    if isinstance(g, Grounded):
        phrases.setdefault(g.entity, np.words)
        return g.entity
    if isinstance(g, Concept):
        if not is_english(g.word) and g.word not in reader.vocabulary:
            return Problem(messages.say("unknown_word", word=g.word))
        return Problem(messages.say("unseen", what=messages.indefinite(np.words)))
    problem = reader.problem_of(g)
    assert problem is not None
    return problem


Resolve = Callable[[NounPhrase], "str | Problem | Which | None"]


def _phrasal(lexicon: Lexicon, clause: Clause) -> Clause:
    """A relation of several words that the parser read as a state word and the start of a
    bare noun phrase ("the light is switched on", "the mug is full of water"), when the
    lexicon names it: the relation "switched on" with no object, "full of" with water."""
    np = clause.object
    if np is None or np.determiner is not None or np.where:
        return clause
    words = np.words
    for n in range(len(words), 0, -1):
        relation = " ".join((clause.relation, *words[:n]))
        if relation in lexicon.relations or relation in lexicon.robot_relations:
            rest = words[n:]
            text = " ".join(np.text.split()[n:])
            obj = NounPhrase(text, rest[-1], tuple(rest[:-1])) if rest else None
            return replace(clause, relation=relation, object=obj)
    return clause


def clause_literal(
    reader: Reader,
    clause: Clause,
    beliefs: State,
    overrides: Overrides,
    phrases: dict[str, tuple[str, ...]],
    resolve: Resolve | None = None,
) -> Literal | Problem | Which:
    """The literal a clause says; `resolve` may stand a phrase for something other than an
    entity (a variable of a condition: "a plate")."""
    clause = _phrasal(reader.lexicon, clause)
    if clause.object is None and reader.is_place_pronoun(clause.relation):  # "it is there"
        where = NounPhrase(clause.relation, clause.relation)
        clause = replace(clause, relation=reader.place_role, object=where)

    def entity(np: NounPhrase) -> str | Problem | Which:
        found = resolve(np) if resolve is not None else None
        return found if found is not None else _entity(reader, np, beliefs, overrides, phrases)

    subject = entity(clause.subject)
    if not isinstance(subject, str):
        return subject
    if clause.relation == CATEGORY and clause.object is not None:
        return category(reader, subject, clause.object, clause.negated)
    owner = owner_word(clause.relation) if clause.object is None else None
    if owner is not None:  # "the mug is David's": the lexicon's relation for "'s"
        whose = entity(NounPhrase(owner, owner))
        if not isinstance(whose, str):
            return whose
        owns = reader.lexicon.relations.get(POSSESSIVE, POSSESSIVE)
        return Literal(Atom(owns, (subject, whose)), positive=not clause.negated)
    obj: str | None = None
    if clause.object is not None:
        o = entity(clause.object)
        if not isinstance(o, str):
            return o
        obj = o
    table = reader.lexicon.robot_relations if subject == SELF else reader.lexicon.relations
    if obj is None and clause.relation in reader.lexicon.states:
        table = reader.lexicon.states  # "the light is on": a state, not "on" something
    pred = table.get(clause.relation) or reader.lexicon.relations.get(clause.relation)
    inverse = reader.lexicon.inverse.get(clause.relation)
    if pred is not None and inverse is not None and obj is not None:  # "the bin contains it"
        pred = pred if _typed(reader, Atom(pred, (subject, obj)), beliefs) else None
    if pred is None and inverse is not None and obj is not None:  # "... with David"
        holder = obj if not reader.is_person(subject) or reader.is_person(obj) else subject
        held = subject if holder == obj else obj  # "David ends up with the package"
        return Literal(Atom(inverse, (holder, held)), positive=not clause.negated)
    if pred is None:
        pred = clause.relation if clause.relation in reader.arity else None
    if pred is None:
        return Problem(messages.say("unknown_word", word=clause.relation))
    arity = reader.arity.get(pred, 2 if obj else 1)
    if arity == 2 and obj is not None:
        args: tuple[str, ...] = (subject, obj)
    elif arity == 1:
        args = (obj,) if obj is not None and subject == SELF else (subject,)
    else:
        return Problem(
            messages.say("unknown_word", word=clause.relation)
            if obj is None
            else f"'{clause.relation}' needs something after it."
        )
    complement = reader.lexicon.complements.get(pred)
    if clause.negated and complement is not None and len(args) == 1:
        return Literal(Atom(complement, args))  # "the fridge isn't open": it is closed
    return Literal(Atom(pred, args), positive=not clause.negated)


def predicate_types(models: Sequence[ActionModel]) -> dict[str, tuple[tuple[str, ...], ...]]:
    """The types each argument of a predicate has where a model makes it true ("contains":
    a vessel, then a liquid, by fill's parameters); () where no model types it."""
    out: dict[str, tuple[tuple[str, ...], ...]] = {}
    for m in models:
        types = {p.var: p.types for p in (*m.params, *m.extra)}
        for a in m.add:
            said = tuple(types.get(x, ()) for x in a.args)
            if a.pred not in out or sum(map(bool, said)) > sum(map(bool, out[a.pred])):
                out[a.pred] = said
    return out


def _typed(reader: Reader, atom: Atom, beliefs: State) -> bool:
    """Whether the arguments have the types the models give the predicate (any one will do)."""
    wanted = reader.types.get(atom.pred, ())
    facts = beliefs | reader.static
    return all(
        not kinds or any(Atom(k, (x,)) in facts for k in kinds)
        for x, kinds in zip(atom.args, wanted, strict=False)
    )


def category(reader: Reader, subject: str, kind: NounPhrase, negated: bool) -> Literal | Problem:
    """ "the fork is a utensil": the kind or category, a one-place predicate of the world;
    a noun the domain gives for a kind ("room": a location) is that kind."""
    named = reader.lexicon.kinds.get(kind.head, "")
    joined = "-".join(kind.words)
    for pred in (joined, named, kind.head) if kind.modifiers else (named, joined):
        if reader.arity.get(pred) == 1:
            return Literal(Atom(pred, (subject,)), positive=not negated)
    return Problem(messages.say("unknown_word", word=" ".join(kind.words)))
