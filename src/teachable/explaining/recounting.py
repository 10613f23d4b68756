"""Answers about this session: what the agent did ("What did you do?", "What did you just
do?", "Did you close the fridge?"), where it has been, what it has learned and what it
remembers. They come from the decider's journal (tasks/reasons.py: every subtask done in
this session, with the tasks it was part of and the beliefs when it was chosen), the
learned tasks and semantic memory; answering changes nothing."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from teachable.errors import ParseFailure
from teachable.executive import Executive
from teachable.explaining.why import Explainer
from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase
from teachable.language.mental import name_of
from teachable.language.parser import parse_noun_phrase
from teachable.language.saying import Saying
from teachable.reasoning.match import facts
from teachable.tasks.reasons import Entry
from teachable.world.atoms import Atom, Literal
from teachable.world.calls import TaskCall
from teachable.world.entities import SELF

SHOWN = 8  # the tasks and commands of the session "What did you do?" says at most


@dataclass(frozen=True)
class Done:
    """One thing the instructor had the agent do: the task or command, and the steps it
    took for it (none for a primitive said alone)."""

    call: TaskCall
    steps: tuple[TaskCall, ...]


class Recounting:
    def __init__(self, executive: Executive, explainer: Explainer, saying: Saying) -> None:
        self.executive = executive
        self.explainer = explainer
        self.saying = saying
        # the task last told of by "What did you just do?" and "... before that?", with the
        # journal's length then: a step done since starts from the last again
        self.told: tuple[int, int] | None = None

    def done(self) -> list[Done]:
        """The session's tasks and commands, first to last, each with the steps done for it."""
        out: list[Done] = []
        for entry in self.executive.decider.journal:
            top = _top(entry)
            if top is None:
                out.append(Done(entry.call, ()))
            elif out and out[-1].call == top:
                out[-1] = Done(top, (*out[-1].steps, entry.call))
            else:
                out.append(Done(top, (entry.call,)))
        return out

    def recount(self, kind: str) -> str:
        """The session's tasks (did_what), the last (did_last), the first (did_first), or
        the one before that last told of (did_before)."""
        if kind == "did_first":
            return self.did_first()
        return self.did_before() if kind == "did_before" else self.did_what(kind == "did_last")

    def did_what(self, last: bool = False) -> str:
        """ "What did you do?": the session's tasks, first to last; with `last`, only the
        last one ("What did you just do?")."""
        done = self.done()
        if not done:
            return messages.say("why_nothing")
        if last:
            self.told = (len(done) - 1, len(self.executive.decider.journal.entries))
            return messages.say("did_last", done=self._done(done[-1]))
        shown = [self._done(d) for d in done[-SHOWN:]]
        text = messages.say("did_these", done="; ".join(shown))
        if len(done) > SHOWN:
            text += " " + messages.say("did_before", count=len(done) - SHOWN)
        return text

    def did_first(self) -> str:
        """ "What did you do first?": the session's first task or command."""
        done = self.done()
        if not done:
            return messages.say("why_nothing")
        self.told = (0, len(self.executive.decider.journal.entries))
        return messages.say("did_first_was", done=self._done(done[0]))

    def did_before(self) -> str:
        """ "What did you do before that?": the task before the one last told of (the last
        one, when none was)."""
        done, length = self.done(), len(self.executive.decider.journal.entries)
        if not done:
            return messages.say("why_nothing")
        told = self.told[0] if self.told and self.told[1] == length else len(done) - 1
        if told <= 0:
            self.told = (0, length)
            return messages.say("did_first", done=self._done(done[0]))
        self.told = (told - 1, length)
        return messages.say("did_earlier", done=self._done(done[told - 1]))

    def happened(self, entity: str, where: str) -> str:
        """ "What happened to the soda?": the session's tasks done with it, and where it is."""
        primitives = self.executive.decider.journal.primitives

        def touched(call: TaskCall) -> bool:
            return any(a.value == entity for a in call.args)

        done = [  # its steps done with it; a task started and not yet stepped did nothing
            self._done(Done(d.call, tuple(filter(touched, d.steps))))
            for d in self.done()
            if any(map(touched, d.steps)) or (touched(d.call) and d.call.signature in primitives)
        ]
        thing = self.saying.name(entity)
        if not done:
            return messages.say("happened_nothing", thing=thing, where=where)
        return messages.say("happened", thing=thing, done="; ".join(done[-SHOWN:]), where=where)

    def did_thing(self, verb: str) -> str:
        """ "What did you pick up?": the session's steps said with that verb, first to last."""
        said = [self.saying.call(e.call) for e in self.executive.decider.journal]
        found = list(dict.fromkeys(s for s in said if s.startswith(verb + " ")))
        if not found:
            return messages.say("did_not", phrase=f"{verb} anything")
        return messages.say("did_these", done="; ".join(found))

    def _done(self, done: Done) -> str:
        said = self.saying.call(done.call)
        if not done.steps:
            return said
        steps = messages.alternatives([self.saying.call(s) for s in done.steps], "and")
        return messages.say("did_by", task=said, steps=steps)

    def did(self, frame: CommandFrame) -> tuple[str, bool]:
        """ "Did you close the fridge?": whether a subtask of this session did that."""
        call = self.explainer.called(frame)
        if isinstance(call, str):
            return call, False
        if self.executive.decider.journal.find(call) is None:
            return messages.say("did_not", phrase=self.saying.call(call)), True
        return messages.say("did_yes", phrase=self.saying.call(call)), True

    def moved(self, entity: str) -> bool:
        """Whether a subtask of this session was done to the thing."""
        return any(
            any(a.value == entity for a in e.call.args) for e in self.executive.decider.journal
        )

    def been(self, name: Callable[[str], str]) -> str:
        """ "Where have you been?": the rooms it was in this session, first to last."""
        rooms = self.rooms()
        if not rooms:
            return messages.say("been_nowhere")
        if len(rooms) == 1:
            return messages.say("been_here", place=name(rooms[0]))
        places = messages.alternatives([name(r) for r in dict.fromkeys(rooms[:-1])], "and")
        return messages.say("been", places=places, place=name(rooms[-1]))

    def rooms(self) -> list[str]:
        """The rooms the robot was in this session, first to last, each once in a row."""
        rooms: list[str] = []
        states = [e.before for e in self.executive.decider.journal]
        for state in (*states, self.executive.beliefs):
            room = next((a.args[1] for a in facts(state, "at") if a.args[0] == SELF), None)
            if room is not None and (not rooms or rooms[-1] != room):
                rooms.append(room)
        return rooms

    def been_to(self, place: str, name: Callable[[str], str]) -> str:
        """ "Have you been to the kitchen?"."""
        key = "been_yes" if place in self.rooms() else "been_not"
        return messages.say(key, place=name(place))

    def learned(self, examples: Sequence[str]) -> str:
        """ "What did you learn?": the tasks it was taught."""
        if not examples:
            return messages.say("learned_nothing", task=self.saying.lexicon.examples["task"])
        return messages.say("learned", examples=messages.alternatives(list(examples), "and"))

    def _value(self, value: str) -> str:
        """A value held, as said: a thing by its name, a text (an answer) quoted."""
        return self.saying.name(value) if value in self.saying.entities() else f"'{value}'"

    def remembered(self, held: dict[str, str]) -> str:
        """ "What do you remember?": the values kept in semantic memory, and those held for
        the task at hand."""
        said = [
            messages.say(
                "recalled",
                name=a.pred.replace("-", " "),
                owner=self.saying.name(a.args[0]),
                value=self.saying.name(a.args[1]),
            )
            if len(a.args) == 2 and a.pred not in self.saying.lexicon.relations.values()
            else _capital(self.saying.clause(Literal(a))) + "."
            for a in sorted(self.executive.knowledge.facts, key=_order)
        ]
        said += [
            messages.say("held", name=k.replace("-", " "), value=self._value(v))
            for k, v in sorted(held.items())
        ]
        return " ".join(said) if said else messages.say("remember_nothing")

    def asked_value(self, text: str, ground: Callable[[NounPhrase], str | None]) -> str | None:
        """ "What is the storage location of the mug?": the value kept of the thing, when
        the words after the question's opening name one ("the X of Y"); else None."""
        words = text.rstrip(" ?.!").split()
        opening = next(
            (p for p in english().asking.values if tuple(w.lower() for w in words[: len(p)]) == p),
            None,
        )
        try:
            np = parse_noun_phrase(" ".join(words[len(opening) :])) if opening else None
        except ParseFailure:
            return None
        return self.value_of(np, ground) if np is not None else None

    def value_of(self, np: NounPhrase, ground: Callable[[NounPhrase], str | None]) -> str | None:
        """The value kept of a thing that "the X of Y" names; None when X names no value."""
        if np.part is None:
            return None
        name, facts = name_of(np.part), self.executive.knowledge.facts
        if np.part.head not in english().mind["values"] and not any(a.pred == name for a in facts):
            return None
        owner = ground(replace(np, part=None))
        if owner is None:
            return None
        found = sorted(a.args[1] for a in facts if a.pred == name and a.args[:1] == (owner,))
        said = {"name": " ".join(np.part.words), "owner": self.saying.name(owner)}
        if not found:
            return messages.say("not_recalled", **said)
        return messages.say("recalled", value=self.saying.name(found[0]), **said)


def _top(entry: Entry) -> TaskCall | None:
    """The task said to the agent that the subtask was done for; None for one said itself
    (or one that makes such possible)."""
    named = [f for f in entry.within if not f.anonymous]
    return named[0].call if named else None


def _order(atom: Atom) -> tuple[str, tuple[str, ...]]:
    return atom.pred, atom.args


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]
