"""The sentences of explanations and descriptions, from what was learned: a literal as a
clause ("the soda is in the garbage", "I must be near the garbage", "the fridge was already
open"), a task call in general words ("put something in it", "pick it up"), its gerund
("opening the fridge"), a condition of the goal graph, and a learned task's head ("discard
something", "lead a tour"). The words are the domain's lexicon's and english.toml's."""

from __future__ import annotations

import re
import typing
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import replace
from functools import cached_property

from teachable.language import messages
from teachable.language.english import english
from teachable.language.known import POSSESSIVE
from teachable.language.lexicon import Lexicon
from teachable.language.phrasing import Phrasing
from teachable.language.verbs import participle
from teachable.tasks.tcn import TCN, UNKNOWN, Condition
from teachable.world.atoms import Literal
from teachable.world.calls import Arg, TaskCall
from teachable.world.clock import duration_text, time_text
from teachable.world.entities import SELF, Entity

# is: "the soda is in the garbage"; must: "I must be near the garbage"; was: "the fridge
# was closed"; already: "the fridge was already open"; now: "the fridge is already open".
Mood = typing.Literal["is", "must", "was", "already", "now"]
_VERBS = {  # (for the robot, for anything else); "{n}" is where "not" goes
    "is": ("am{n}", "is{n}"),
    "must": ("must{n} be", "must{n} be"),
    "was": ("was{n}", "was{n}"),
    "already": ("was{n} already", "was{n} already"),
    "now": ("am{n} already", "is{n} already"),
}


def _first_words(words: Mapping[str, str]) -> dict[str, str]:
    """The first word of the lexicon that names each predicate."""
    out: dict[str, str] = {}
    for word, pred in words.items():
        out.setdefault(pred, word)
    return out


NUMBERED = re.compile(r"\?(arg|x|c)\d+$")  # slots and rule variables, said by the caller
CONDITION_VARIABLE = re.compile(r"\?c\d+")  # a condition's own, said as "something" if not


def general_call(tcn: TCN) -> TaskCall:
    """The task's head with its slots said in words: "discard something", "lead a tour"."""
    args = []
    for s in tcn.explicit_slots:
        value = s.concept if s.kind == "concept" else ("something" if s.kind == "entity" else "...")
        kind = "concept" if s.kind == "concept" else "word"
        args.append(Arg(s.role, value, kind))
    return TaskCall(tcn.name, tuple(args))


class Saying:
    def __init__(
        self,
        lexicon: Lexicon,
        phrasing: Phrasing,
        entities: Callable[[], Mapping[str, Entity]],
    ) -> None:
        self.lexicon = lexicon
        self.phrasing = phrasing
        self.entities = entities  # the world's, named also by the kinds told of them

    @cached_property
    def _words(self) -> dict[str, str]:
        return _first_words(self.lexicon.relations)

    @cached_property
    def _robot_words(self) -> dict[str, str]:
        return _first_words(self.lexicon.robot_relations)

    def name(self, entity: str) -> str:
        """A thing as a message names it; a word that is no thing (a slot's name) as it is."""
        if entity == SELF:
            return "I"
        known = self.entities().get(entity)
        if known is not None:
            return known.describe()
        if _held(entity):  # a value held for the run: ?answer is "the answer"
            return "the " + entity[1:].replace("-", " ")
        if CONDITION_VARIABLE.fullmatch(entity):  # what a condition finds: "something"
            return english().explaining.any_of("default")
        return entity

    def _kind_words(self) -> set[str]:
        return {k for e in self.entities().values() for k in (e.kind, *e.categories)}

    def clause(
        self, lit: Literal, names: Mapping[str, str] | None = None, mood: Mood = "is"
    ) -> str:
        """ "the soda is in the garbage", "I must be holding the soda", "the fork is a
        utensil", "the mug is David's"; `names` says slots and things in other words."""
        return " ".join(self._parts(lit, names, mood))

    def _parts(
        self, lit: Literal, names: Mapping[str, str] | None, mood: Mood
    ) -> tuple[str, str, str]:
        """The clause's subject, verb and the rest."""
        a = lit.atom
        args = list(a.args)
        word = self._words.get(a.pred, a.pred)
        if len(args) == 1 and a.pred in self._robot_words:
            word, args = self._robot_words[a.pred], [SELF, args[0]]  # "I am holding the soda"
        elif len(args) == 2 and args[0] == SELF and a.pred in self._robot_words:
            word = self._robot_words[a.pred]  # "I am in the kitchen", not "at"
        said = [(names or {}).get(x, x) for x in args]
        subject = self.name(said[0])
        verb = _VERBS[mood][0 if said[0] == SELF else 1].format(n="" if lit.positive else " not")
        if len(said) == 1:
            if a.pred in self._kind_words() and a.pred not in self._words:
                word = messages.indefinite(a.pred.split("-"))  # "the fork is a utensil"
            return subject, verb, word
        if word == POSSESSIVE:  # "the mug is David's"
            return subject, verb, f"{self.name(said[1])}{POSSESSIVE}"
        return subject, verb, f"{word} {self._object(said[1])}"

    def _object(self, entity: str) -> str:
        return "me" if entity == SELF else self.name(entity)

    def clauses(
        self, lits: Sequence[Literal], names: Mapping[str, str] | None = None, mood: Mood = "is"
    ) -> str:
        """The clauses joined, those of one subject together ("the mug is grabbable and
        visible"), the robot's first."""
        groups: dict[tuple[str, str], list[str]] = {}
        for lit in lits:
            subject, verb, rest = self._parts(lit, names, mood)
            groups.setdefault((subject, verb), []).append(rest)
        ordered = sorted(groups.items(), key=lambda g: g[0][0] != "I")
        said = [f"{s} {v} {' and '.join(rest)}" for (s, v), rest in ordered]
        return messages.alternatives(said, "and")

    def condition(self, c: Condition, names: Mapping[str, str] | None = None) -> str:
        """What a node's condition tests, as a clause: "the fridge is closed", "it is the
        soda" (a value the task holds, or one of its arguments, by what it is)."""
        said = [self.clauses(c.literals, names)] if c.literals else []
        for var, value in c.equals:
            who = (names or {}).get(var) or self.name(var)
            be = "is not" if c.negated else "is"
            said.append(f"{who} {be} {self.name(value) if value != UNKNOWN else 'unknown'}")
        if c.clock >= 0:
            said.append(messages.say("clock_says", time=time_text(c.clock)))
        if c.after:
            said.append(messages.say("time_passed", time=duration_text(c.after)))
        return messages.alternatives(said, "and")

    def call(self, call: TaskCall, names: Mapping[str, str] | None = None) -> str:
        """ "put the soda in the garbage"; with `names`, its arguments in other words."""
        said = {a.value: self.name(a.value) for a in call.args if _held(a.value)}
        return _pronoun_first(self.phrasing.phrase(call.substitute({**said, **(names or {})})))

    def general(self, call: TaskCall, keep: Collection[str] = ()) -> str:
        """The call in general words: a thing in `keep` by its pronoun, any other by the
        word for any thing of its kind: "put something in it", "give something to them"."""
        words = english().explaining
        names = {}
        for a in call.args:
            known = self.entities().get(a.value)
            if a.kind != "entity" or known is None or a.value == SELF:
                continue
            if a.value in keep:
                names[a.value] = words.pronoun_of(known.kind)
            else:
                names[a.value] = words.any_of(known.kind)
        return self.call(call, names)

    def gerund(self, phrase: str) -> str:
        """ "opening the fridge" for "open the fridge"."""
        verb, _, rest = phrase.partition(" ")
        ing = participle(verb) or messages.english().present_participle(verb)
        return f"{ing} {rest}".strip()

    def task(self, tcn: TCN, binding: Mapping[str, str] | None = None) -> str:
        """A learned task in general words: "discard something", "lead a tour"; with the
        things its slots are bound to, each by the word for its kind ("deliver something
        to someone")."""
        call = general_call(tcn)
        if binding:
            words = english().explaining
            kinds = {s.var: self.entities().get(binding.get(s.var, "")) for s in tcn.explicit_slots}
            args = [
                replace(a, value=words.any_of(known.kind))
                if a.value == "something" and known
                else a
                for a, known in zip(call.args, kinds.values(), strict=True)
            ]
            call = replace(call, args=tuple(args))
        return self.phrasing.phrase(call)


def _held(term: str) -> bool:
    """Whether a term is a value held for a run (?answer), not a slot or a rule's variable."""
    return term.startswith("?") and not NUMBERED.match(term)


def _pronoun_first(phrase: str) -> str:
    """ "pick it up", not "pick up it": a pronoun goes before the particle of its verb."""
    words = english().explaining
    particles = "|".join(sorted(words.particles))
    pronouns = "|".join(sorted(words.pronouns))
    return re.sub(rf"\b({particles}) ({pronouns})\b", r"\2 \1", phrase)
