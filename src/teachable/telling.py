"""What the instructor tells rather than asks or commands: facts, and `!` lines.

A fact ("The milk is in the fridge.", "The fork is a utensil.", "The mug is David's.") is
weighed against what the agent sees right now (memory/told.py). Seen otherwise, it is
answered with what is seen ("No, I see the milk on the table.") and changes nothing. Where
things are and what state they are in (the predicates some action model or the world's
start changes) is belief, which perception may later correct; what lasts (kinds, properties,
owners) is kept in semantic memory, across restarts. Either is used from then on by
grounding ("the utensil"), conditions and search, since both are part of the beliefs.

A `!` line ("! The soda is in the pantry.") is no word to the robot: it changes the true
world, behind the robot's back (Simulator.change), and the robot notices only what it then
perceives. One that names something unknown or an impossible state changes nothing and says
why."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from teachable.errors import ParseFailure
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.facts import read_facts
from teachable.language.frames import FactFrame
from teachable.language.grounding import distinguishing
from teachable.language.interpret import Interpreter, Overrides, Problem, Which
from teachable.language.known import POSSESSIVE
from teachable.language.parser import parse
from teachable.language.requests import plain_request, sentences
from teachable.language.utterance import yes_or_no
from teachable.memory.knowledge import Kept
from teachable.memory.told import HELD, PLACING, Verdict, about, judge
from teachable.tasks.tcn import tasks_named
from teachable.world.atoms import WILDCARD, Atom, Literal, State, atom
from teachable.world.changes import STATES, impossible
from teachable.world.entities import KINDS, SELF

CHANGE = "!"  # a line that starts with it changes the world
Said = tuple[str, str]  # the kind of event and its text


@dataclass(frozen=True, slots=True)
class Heard:
    """What the agent says to a fact told, and whether it took it (it did not when it sees
    otherwise)."""

    said: Said
    taken: bool = False
    contrary: bool = False  # what it sees is otherwise: said as the task's goal, it may be one


class Teller:
    def __init__(self, executive: Executive, interpreter: Interpreter) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.lexicon = interpreter.lexicon
        world = executive.world
        static = world.static_state()
        changing = {a.pred for m in executive.primitive_models for a in (*m.add, *m.delete)}
        seen = {a.pred for a in executive.simulator.perceive() - static}
        # What changes: beliefs. The rest (kinds, properties, owners) lasts.
        initial = {a.pred for a in world.initial}
        self.dynamic = frozenset(changing | seen | initial | {"visible"} | set(STATES))
        self._words = {v: k for k, v in reversed(list(self.lexicon.relations.items()))}
        self.forgetting: str | None = None  # the task "Are you sure?" asks about
        self.forget_said = ""  # how it was said

    # -- goals that cannot be -----------------------------------------------------------------

    def impossible(self, literals: Sequence[Literal]) -> str | None:
        """Why a goal can never hold, by the rules the world's changes follow ("the table is
        not a container"), or None."""
        ex = self.executive
        static = ex.working_memory.static
        for lit in literals:  # against what never changes only: the rest a plan may change
            if any(x.startswith("?") for x in lit.atom.args):
                continue  # a value not known yet
            why = impossible(frozenset(), static, ex.world.entities, lit)
            if why is not None:
                return messages.say("cannot_be", reason=why)
        return None

    # -- forgetting --------------------------------------------------------------------------

    def forget(self, words: str, said: str = "") -> Said:
        """ "Forget how to discard.": "Are you sure?" first."""
        name = words.replace(" ", "-")
        known = tasks_named(self.executive.knowledge.tcns, name)
        if not known:
            return "error", messages.say("forget_unknown", task=words)
        rules = sum(len(self.executive.knowledge.policy_of(t.key)) for t in known)
        self.forgetting, self.forget_said = name, said
        return "question", messages.say("forget_sure", task=words, rules=rules)

    def sure(self, text: str) -> Said | None:
        """The answer to "Are you sure?"; None (and nothing forgotten) if it is not yes/no."""
        name, self.forgetting = self.forgetting, None
        answer = yes_or_no(text)
        if name is None or answer is None:
            return None
        words = name.replace("-", " ")
        if not answer:
            return "message", messages.say("forget_kept", task=words)
        if self.executive.stack and any(r.tcn.name == name for r in self.executive.stack):
            return "error", messages.say("forget_busy", task=words)
        kept = self.executive.knowledge.forget(name, self.forget_said)
        key = "forgotten" if kept is Kept.SAVED else "forget_failed"
        return ("message" if kept is Kept.SAVED else "error"), messages.say(key, task=words)

    # -- words told --------------------------------------------------------------------------

    def synonym(self, word: str, task: str) -> Said:
        """ "Toss means discard.": another word for a task, kept in memory."""
        if not self.interpreter.knows_task(task):
            return "error", messages.say("synonym_unknown", word=word, task=task)
        if self.interpreter.knows_learned(word) or word == task:
            return "error", messages.say("synonym_taken", word=word)  # a primitive's word may
        kept = self.executive.knowledge.add_synonym(word, task)
        key = "synonym_kept" if kept is Kept.SAVED else "synonym_for_now"
        return "message", messages.say(key, word=word, task=task)

    # -- facts told --------------------------------------------------------------------------

    def tell(self, frame: FactFrame, overrides: Overrides) -> Heard | Problem | Which:
        """Take a fact told: "Ok.", the answer of what is seen, or why it cannot be taken."""
        ex = self.executive
        told = read_facts(self.interpreter, frame, ex.beliefs, overrides)
        if isinstance(told, Problem | Which):
            return told
        self.interpreter.note_entities(dict(reversed(told.phrases.items())))  # "it": the subject
        perceived = ex.simulator.perceive()
        believe: list[Literal] = []
        lasting: list[Literal] = []
        for lit in told.literals:
            if lit.atom.pred not in self.dynamic:
                answer = self._against_knowledge(lit)
                if answer is not None:
                    return Heard(("message", answer))
                lasting.append(lit)
                continue
            verdict = judge(lit, perceived)
            x = about(lit)
            if verdict is Verdict.UNLIKE and (x == SELF or atom("visible", x) in perceived):
                return Heard(("message", self._seen_otherwise(lit, perceived)), contrary=True)
            static = ex.working_memory.static
            why = impossible(ex.beliefs - static, static, ex.world.entities, lit)
            if why is not None:
                return Heard(("error", messages.say("cannot_be", reason=why)))
            if verdict is Verdict.UNLIKE:
                return Heard(("message", self._seen_otherwise(lit, perceived)), contrary=True)
            if verdict is Verdict.OUT_OF_VIEW:
                believe.append(lit)
        self._believe(believe)
        kept = self._keep(lasting)
        ex.working_memory.know(ex.knowledge.facts)
        self.interpreter.naming.entities()  # a new kind is a word from now on
        ex.perceive()
        ex.unsee()  # new knowledge: a run may come back to a state it has been in
        if kept is not Kept.UNSAVED:
            return Heard(("message", messages.say("told")), taken=True)
        key = "told_for_now" if ex.memory.read_only else "told_unsaved"
        return Heard(("message", messages.say(key)), taken=True)

    def hinted(self, atoms: Sequence[Atom]) -> None:
        """ "Get the milk from the fridge.", the milk not seen: believed where it comes from
        until seen otherwise, so that the search looks there first (not kept as a fact)."""
        if atoms:
            self._believe([Literal(a) for a in atoms])
            self.executive.perceive()  # believed from now on, beside what is seen

    def _against_knowledge(self, lit: Literal) -> str | None:
        """The answer when what lasts is known otherwise: the soda is an object, not a person."""
        a = lit.atom
        entity = self.executive.world.entities[a.args[0]]
        static = self.executive.working_memory.static
        if a.pred in KINDS and lit.positive != (entity.kind == a.pred):
            return messages.say("no_it_is", clause=self._said(Literal(Atom(entity.kind, a.args))))
        if not lit.positive and a in static:
            return messages.say("no_it_is", clause=self._said(Literal(a)))
        return None

    def _believe(self, literals: Sequence[Literal]) -> None:
        """Believe what was told of things out of view, in place of what it replaces."""
        add: list[Atom] = []
        retract: list[Atom] = []
        for lit in literals:
            a = lit.atom
            if not lit.positive:
                retract.append(a)
                continue
            add.append(a)
            if a.pred in (*PLACING, HELD, "grabbed"):
                x = about(lit)
                retract += [atom(p, x, WILDCARD) for p in PLACING]
                retract += [atom(HELD, WILDCARD, x), atom("grabbed", x)]
            complement = self.lexicon.complements.get(a.pred)
            if complement is not None and len(a.args) == 1:
                retract.append(atom(complement, *a.args))
        self.executive.working_memory.tell(add, [r for r in retract if r not in add])

    def _keep(self, literals: Sequence[Literal]) -> Kept:
        """Keep in semantic memory what lasts (or forget what was told and is not so)."""
        knowledge = self.executive.knowledge
        static = self.executive.working_memory.static
        kept = Kept.SAVED
        for lit in literals:
            if lit.positive and lit.atom not in static and lit.atom not in knowledge.facts:
                kept = _worse(kept, knowledge.add_fact(lit.atom))
            elif not lit.positive and lit.atom in knowledge.facts:
                kept = _worse(kept, knowledge.forget_fact(lit.atom))
        return kept

    def _seen_otherwise(self, lit: Literal, perceived: State) -> str:
        """ "No, I see the milk on the table.": what perception shows of the thing."""
        a, x = lit.atom, about(lit)
        if not lit.positive:
            if a.pred in (*PLACING, HELD):
                return messages.say("no_i_see", what=self._said(Literal(a), seen=True))
            return messages.say("no_i_see_that", clause=self._said(Literal(a)))
        if x == SELF:  # "You are in the hallway.": the robot knows where it is
            here = sorted(b for b in perceived if b.pred == a.pred and b.args[0] == SELF)
            shown = Literal(here[0]) if here and a.pred == "at" else Literal(a, positive=False)
            return messages.say("no_it_is", clause=self._said(shown))
        held = sorted(b for b in perceived if b.pred == "grabbed")
        if a.pred == "grabbed" and held:  # "You are holding the soda."
            return messages.say("no_it_is", clause=self._said(Literal(held[0])))
        visible = atom("visible", x) in perceived
        if visible and a.pred in (*PLACING, HELD, "grabbed"):
            for b in sorted(perceived):
                if (b.pred in PLACING and b.args[0] == x) or (b.pred == HELD and b.args[1] == x):
                    return messages.say("no_i_see", what=self._said(Literal(b), seen=True))
                if b.pred == "grabbed" and b.args[0] == x:
                    return messages.say("no_it_is", clause=self._said(Literal(b)))
        if a.pred == "grabbed":
            return messages.say("no_it_is", clause=self._said(Literal(a, positive=False)))
        if visible and len(a.args) == 1:
            states = [b for b in sorted(perceived) if b.args == a.args and b.pred in self.dynamic]
            for b in states:
                if b.pred != "visible":
                    return messages.say("no_i_see_that", clause=self._said(Literal(b)))
        return messages.say("no_i_dont_see", clause=self._said(lit))

    # -- `!` lines ---------------------------------------------------------------------------

    def change(self, text: str) -> Said:
        """A `!` line: the true world made so, and perceived; or why nothing changed."""
        rest = text.strip()[len(CHANGE) :].strip()
        if not rest:
            return "error", messages.say("change_empty")
        ex = self.executive
        truth = ex.simulator.true_state() | frozenset(ex.knowledge.facts)
        literals: list[Literal] = []
        for sentence in sentences(rest):
            try:
                frame = parse(plain_request(sentence))
            except ParseFailure:
                frame = None
            if not isinstance(frame, FactFrame):
                return "error", messages.say("change_not_fact", text=sentence)
            told = read_facts(self.interpreter, frame, truth, {})
            if isinstance(told, Which):
                options = distinguishing(told.candidates, ex.world.entities)
                return "error", messages.say(
                    "change_which", phrase=told.phrase.text, options=messages.alternatives(options)
                )
            if isinstance(told, Problem):
                return "error", messages.say("unchanged", reason=told.text.rstrip("."))
            for lit in told.literals:
                if lit.atom.pred not in self.dynamic:
                    return "error", messages.say("change_lasting", clause=self._said(lit))
                literals.append(lit)
        outcome = ex.simulator.change(literals)
        if not outcome.ok:
            return "error", messages.say("unchanged", reason=outcome.reason)
        ex.perceive()  # the robot notices what it now sees, and nothing else
        clauses = [self._said(lit, robot="the robot") for lit in literals]
        return "world", messages.say("changed", clauses=messages.alternatives(clauses, "and"))

    # -- wording -----------------------------------------------------------------------------

    def _said(self, lit: Literal, seen: bool = False, robot: str = "I") -> str:
        """A fact in words: "the milk is in the fridge", "I am in the hallway", "the mug is
        David's", "the fork is a utensil"; `seen` says it as seen: "the milk in the fridge"."""
        a = lit.atom
        entities = self.executive.world.entities
        names = [robot if x == SELF else entities[x].describe() for x in a.args]
        be = ("am" if names[0] == "I" else "is") + ("" if lit.positive else " not")
        if a.pred == "grabbed":
            subject = "I am" if robot == "I" else f"{robot} is"
            return f"{subject}{'' if lit.positive else ' not'} holding {names[0]}"
        if len(a.args) == 2:
            if a.pred == self.lexicon.relations.get(POSSESSIVE):
                return f"{names[0]} {be} {names[1]}'s"
            if a.pred == HELD:
                word = "holding"
            else:
                word = "in" if a.pred == "at" else self._words.get(a.pred, a.pred)
            return f"{names[0]} {word} {names[1]}" if seen else f"{names[0]} {be} {word} {names[1]}"
        adjective = a.pred in self.dynamic or any(a.pred in e.properties for e in entities.values())
        kind = (
            self._words.get(a.pred, a.pred) if adjective else messages.indefinite(a.pred.split("-"))
        )
        return f"{names[0]} {be} {kind}"


def _worse(a: Kept, b: Kept) -> Kept:
    order = [Kept.SAVED, Kept.WAITING, Kept.UNSAVED]
    return max(a, b, key=order.index)
