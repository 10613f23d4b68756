"""Answers about the present: what the robot holds ("Is your hand empty?", "Which block do
you have?"), whether a thing is where it stands ("Is the mug here?"), what it is learning and
what comes next ("What's next?": in a lesson, the question it waits on). From the beliefs
and the task stack alone; answering changes nothing."""

from __future__ import annotations

from collections.abc import Callable

from teachable.acting import Question
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.conditions import describe
from teachable.language.english import english
from teachable.language.frames import NounPhrase, QuestionFrame
from teachable.language.grounding import Grounded
from teachable.language.interpret import Interpreter, Problem, Which
from teachable.language.saying import Saying
from teachable.reasoning.match import facts, match
from teachable.world.atoms import Atom, State
from teachable.world.entities import SELF

Naming = Callable[[str, State], str]  # where a thing is, by the beliefs
Doing = Callable[[Question | None], str]  # "I am trying to ...", and what it waits for


class Present:
    def __init__(self, executive: Executive, interpreter: Interpreter, saying: Saying) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.saying = saying

    def answer(
        self, q: QuestionFrame, pending: Question | None, doing: Doing, where: Naming
    ) -> str | None:
        """The answer to a question of the present; None for one of another kind."""
        beliefs = self.executive.beliefs
        if q.kind in ("hand_empty", "holding_any"):
            hand = q.object.head if q.kind == "hand_empty" and q.object else None
            return self.hand(beliefs, hand)
        if q.kind == "held_kind" and q.object is not None:
            return self.held_kind(q.subject, q.object, beliefs)
        if q.kind == "holds_this" and q.object is not None:
            return self.holds(q.object, beliefs)
        if q.kind in ("kind_in", "any_here"):
            return self.kind_in(q, beliefs, q.kind == "any_here")
        if q.kind == "place_here" and q.subject is not None:
            return self.place_here(q.subject, beliefs, where)
        if q.kind == "here" and q.subject is not None:
            return self.here(q.subject, beliefs, lambda e: where(e, beliefs))
        if q.kind == "learning":
            return self.learning(pending)
        if q.kind == "next":
            return self.next(pending, doing)
        return None

    def held(self, holder: str, beliefs: State) -> list[str]:
        """What the robot (SELF) or someone holds, as far as the beliefs say."""
        if holder == SELF:
            return sorted(a.args[0] for a in facts(beliefs, "grabbed"))
        return sorted(a.args[1] for a in facts(beliefs, "holding") if a.args[0] == holder)

    def _names(self, entities: list[str]) -> str:
        return messages.alternatives([self.saying.name(e) for e in entities], "and")

    def hand(self, beliefs: State, hand: str | None) -> str:
        """ "Is your gripper empty?" (`hand`: the word said), "Are you carrying anything?"."""
        held = self.held(SELF, beliefs)
        if not held:
            are = "are" if hand and messages.english().singular_noun(hand) else "is"  # "hands"
            return messages.say("hand_empty" if hand else "holding_none", hand=hand, are=are)
        key = "hand_full" if hand else "holding_yes"
        return messages.say(key, things=self._names(held))

    def holds(self, np: NounPhrase, beliefs: State) -> str:
        """ "Are you holding the mug?": yes, or what it holds instead."""
        thing = self.interpreter.ground(np, beliefs, {})
        if not isinstance(thing, Grounded):
            problem = self.interpreter.problem_of(thing)
            if isinstance(problem, Which):
                return problem.question
            return problem.text if problem else messages.say("no_idea", what=np.text)
        held = self.held(SELF, beliefs)
        if thing.entity in held:
            return messages.say("holding_yes", things=self.saying.name(thing.entity))
        if not held:
            return messages.say("holding_none")
        return messages.say("hand_full", things=self._names(held))

    def held_kind(self, kind: NounPhrase | None, holder_np: NounPhrase, beliefs: State) -> str:
        """ "Which block do you have?": the held thing the kind names (any, with no kind:
        "What is David holding?")."""
        holder = self.interpreter.ground(holder_np, beliefs, {})
        if not isinstance(holder, Grounded):
            return messages.say("no_idea", what=holder_np.text)
        held = self.held(holder.entity, beliefs)
        who = self.saying.name(holder.entity)
        if holder.entity != SELF and Atom("visible", (holder.entity,)) not in beliefs:
            sort = self.interpreter.world.entities[holder.entity].kind
            it = english().explaining.pronoun_of(sort)
            return messages.say("holding_unseen", who=who, it=it)
        verb = "am" if holder.entity == SELF else "is"
        if not held and holder.entity == SELF:
            return messages.say("holding_nothing")
        if not held:
            return messages.say("holding_nothing_of", who=_capital(who), verb=verb)
        said = {"who": _capital(who), "verb": verb, "things": self._names(held)}
        fit = self.of_kind(kind, held, beliefs) if kind is not None else held
        if isinstance(fit, Problem):  # "Which gizmo ...?"
            return fit.text + " " + messages.say("holding_of", **said)
        if fit:
            return messages.say("holding_of", **{**said, "things": self._names(fit)})
        assert kind is not None
        return messages.say("holding_other", kind=messages.indefinite(kind.words), **said)

    def of_kind(self, kind: NounPhrase, among: list[str], beliefs: State) -> list[str] | Problem:
        """Those of `among` the noun names ("block", "people"; "thing": all of them); a
        Problem when it names no kind known."""
        if kind.head in english().structure.things and not kind.modifiers:
            return among
        described = describe(self.interpreter, kind, "?x")
        if isinstance(described, Problem):
            return described
        fit = {m["?x"] for m in match(described, beliefs)}
        return [e for e in among if e in fit]

    def kind_in(self, q: QuestionFrame, beliefs: State, whether: bool) -> str:
        """ "Which block is on the table?" and, `whether`, "Is there a mug here?": the
        things of the kind in the place, from what is seen of it."""
        assert q.subject is not None and q.object is not None and q.relation is not None
        room = _room(beliefs)
        if q.object.head == "here":
            place: str | None = room
        else:
            found = self.interpreter.ground(q.object, beliefs, {})
            if not isinstance(found, Grounded):
                problem = self.interpreter.problem_of(found)
                return (
                    problem.question
                    if isinstance(problem, Which)
                    else messages.say("no_idea", what=q.object.text)
                )
            place = found.entity
        if place is None:
            return messages.say("here_unknown")
        entities = self.interpreter.world.entities
        if place == room:  # here: what is in view, the room and the robot aside
            inside = [
                a.args[0]
                for a in facts(beliefs, "visible")
                if entities[a.args[0]].kind not in ("location", "robot")
            ]
        else:
            rel = self.saying.lexicon.relations.get(q.relation, q.relation)
            inside = [a.args[0] for a in facts(beliefs, rel) if a.args[1:] == (place,)]
        fit = self.of_kind(q.subject, sorted(inside), beliefs)
        if isinstance(fit, Problem):
            return fit.text
        where = "here" if place == room else f"{q.relation} {self.saying.name(place)}"
        if fit:
            are = "is" if len(fit) == 1 else "are"
            said = f"{self._names(fit)} {are} {where}."
            return f"Yes: {said}" if whether else _capital(said)
        if Atom("closed", (place,)) in beliefs:
            return messages.say("closed_inside", place=self.saying.name(place))
        if place != room and Atom("visible", (place,)) not in beliefs:
            return messages.say("cannot_see", place=self.saying.name(place))
        none = messages.say("none_of", kind=" ".join(q.subject.words), where=where)
        return f"No: {none}" if whether else _capital(none)

    def here(self, np: NounPhrase, beliefs: State, where: Callable[[str], str]) -> str:
        """ "Is the mug here?": whether it is in view where the robot stands."""
        thing = self.interpreter.ground(np, beliefs, {})
        assert isinstance(thing, Grounded)  # the answerer grounds the subject first
        entity = thing.entity
        room = _room(beliefs)
        if entity in (SELF, room):
            return messages.say("here_self", place=self.saying.name(room) if room else "here")
        kind = self.interpreter.world.entities[entity].kind
        if kind == "location":
            place = self.saying.name(room) if room else "somewhere else"
            return messages.say("here_not_place", what=self.saying.name(entity), place=place)
        if entity in self.held(SELF, beliefs) or Atom("visible", (entity,)) in beliefs:
            return messages.say("here_yes", where=where(entity))
        return messages.say("here_no", where=where(entity))

    def place_here(self, kind: NounPhrase, beliefs: State, where: Naming) -> str:
        """ "What room is this?": where the robot stands, if the noun names its kind."""
        room = _room(beliefs)
        if room is None:
            return messages.say("here_unknown")
        if kind.head in english().asking.places:  # "room", "place": any world's
            return where(SELF, beliefs)
        fit = self.of_kind(kind, [room], beliefs)
        if isinstance(fit, Problem):
            return fit.text
        if not fit:  # "What mug is this?": where it stands is no mug
            said = messages.say("here_not_kind", kind=messages.indefinite(kind.words))
            return f"{said} {where(SELF, beliefs)}"
        return where(SELF, beliefs)

    def learning(self, pending: Question | None) -> str:
        """ "What are you learning?": the tasks being taught, innermost last."""
        lessons = [r for r in self.executive.stack if r.lesson]
        if not lessons:
            return messages.say("learning_none", task=self.saying.lexicon.examples["task"])
        tasks = ", and within it to ".join(self.executive.task_words(r) for r in lessons)
        waiting = {"goal": "waiting_goal", "next": "waiting_next"}.get(pending or "")
        said = messages.say("learning", tasks=tasks)
        return f"{said} {messages.say(waiting)}" if waiting else said

    def next(self, pending: Question | None, doing: Doing) -> str:
        """ "What's next?": the question it waits on (asked again after the answer)."""
        if pending is not None:
            return messages.say("next_waiting", doing=doing(pending))
        if not self.executive.stack:
            return messages.say("next_nothing", task=self.saying.lexicon.examples["task"])
        return doing(pending)


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _room(beliefs: State) -> str | None:
    return next((a.args[1] for a in facts(beliefs, "at") if a.args[0] == SELF), None)
