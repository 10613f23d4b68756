"""Answers about the present: what the robot holds ("Is your hand empty?", "Which block do
you have?"), whether a thing is where it stands ("Is the mug here?"), what it is learning and
what comes next ("What's next?": in a lesson, the question it waits on). From the beliefs
and the task stack alone; answering changes nothing."""

from __future__ import annotations

from collections.abc import Callable

from teachable.acting import Question
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.frames import NounPhrase, QuestionFrame
from teachable.language.grounding import Grounded, UnknownWord
from teachable.language.interpret import Interpreter
from teachable.language.saying import Saying
from teachable.reasoning.match import facts
from teachable.world.atoms import Atom, State
from teachable.world.entities import SELF

Naming = Callable[[str], str]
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
            return self.hand(beliefs, q.kind == "hand_empty")
        if q.kind == "held_kind" and q.subject is not None and q.object is not None:
            return self.held_kind(q.subject, q.object, beliefs)
        if q.kind == "here" and q.subject is not None:
            return self.here(q.subject, beliefs, where)
        if q.kind == "learning":
            return self.learning(pending, doing)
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

    def hand(self, beliefs: State, empty: bool) -> str:
        """ "Is your hand empty?" (`empty`), "Are you carrying anything?"."""
        held = self.held(SELF, beliefs)
        if not held:
            return messages.say("hand_empty" if empty else "holding_none")
        return messages.say("hand_full" if empty else "holding_yes", things=self._names(held))

    def held_kind(self, kind: NounPhrase, holder_np: NounPhrase, beliefs: State) -> str:
        """ "Which block do you have?": the held thing the kind names."""
        holder = self.interpreter.ground(holder_np, beliefs, {})
        if not isinstance(holder, Grounded):
            return messages.say("no_idea", what=holder_np.text)
        held = self.held(holder.entity, beliefs)
        who = self.saying.name(holder.entity)
        verb = "am" if holder.entity == SELF else "is"
        if not held:
            return messages.say("holding_nothing_of", who=_capital(who), verb=verb)
        found = self.interpreter.ground_among(kind, beliefs, held)
        said = {"who": _capital(who), "verb": verb, "things": self._names(held)}
        if isinstance(found, Grounded):
            return messages.say("holding_of", **{**said, "things": self.saying.name(found.entity)})
        if isinstance(found, UnknownWord):
            return (
                messages.say("no_idea", what=kind.text) + " " + messages.say("holding_of", **said)
            )
        return messages.say("holding_other", kind=messages.indefinite([kind.head]), **said)

    def here(self, np: NounPhrase, beliefs: State, where: Naming) -> str:
        """ "Is the mug here?": whether it is in view where the robot stands."""
        thing = self.interpreter.ground(np, beliefs, {})
        assert isinstance(thing, Grounded)  # the answerer grounds the subject first
        entity = thing.entity
        room = next((a.args[1] for a in facts(beliefs, "at") if a.args[0] == SELF), None)
        if entity in (SELF, room):
            return messages.say("here_self", place=self.saying.name(room) if room else "here")
        kind = self.interpreter.world.entities[entity].kind
        if kind == "location":
            place = self.saying.name(room) if room else "somewhere else"
            return messages.say("here_not_place", what=self.saying.name(entity), place=place)
        if entity in self.held(SELF, beliefs) or Atom("visible", (entity,)) in beliefs:
            return messages.say("here_yes", where=where(entity))
        return messages.say("here_no", where=where(entity))

    def learning(self, pending: Question | None, doing: Doing) -> str:
        """ "What are you learning?": the tasks being taught, innermost last."""
        lessons = [r for r in self.executive.stack if r.lesson]
        if not lessons:
            return messages.say("learning_none", task=self.saying.lexicon.examples["task"])
        tasks = ", and within it to ".join(self.executive.task_words(r) for r in lessons)
        return messages.say("learning", tasks=tasks) + " " + doing(pending)

    def next(self, pending: Question | None, doing: Doing) -> str:
        """ "What's next?": the question it waits on (asked again after the answer)."""
        if pending is not None:
            return messages.say("next_waiting", doing=doing(pending))
        if not self.executive.stack:
            return messages.say("next_nothing", task=self.saying.lexicon.examples["task"])
        return doing(pending)


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]
