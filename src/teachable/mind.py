"""The agent's mental steps: remembering a value for the task at hand, keeping one in
semantic memory, recalling it, and asking someone (language/mental.py reads them).

Values held for a run are slots of the run's binding named by their words (`?starting-
location`, `?answer`), so the goals and steps said after them generalize over them as over
any slot: a fetch task brings things back to wherever it started. A mental step is a
primitive of the agent itself, with no action model: in a task it is always a step of the
procedure, done again each time the task runs (an ask asks again: that is its purpose)."""

from __future__ import annotations

import typing
from collections.abc import Callable, Collection, Mapping

from teachable.language import messages
from teachable.language.mental import KINDS
from teachable.memory.knowledge import Knowledge
from teachable.reasoning.match import match
from teachable.tasks.run import TaskRun
from teachable.tasks.teaching import is_held
from teachable.world.atoms import Atom, State, parse_literal
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import names_entity

Outcome = typing.Literal["done", "asked", "refused"]
Emit = Callable[[str, str, TaskCall | None], None]
ANSWER = "?answer"


class Mind:
    def __init__(
        self,
        knowledge: Knowledge,
        values: Mapping[str, str],
        name: Callable[[str], str],
        emit: Emit,
    ) -> None:
        self.knowledge = knowledge
        self.values = values  # the domain's computed values: current-location = at(self, ?x)
        self.name = name  # how to say an entity ("the kitchen")
        self.emit = emit
        self.asked: str | None = None  # the question waiting for its answer
        self.asking: TaskCall | None = None  # the ask step that put it
        self.session: dict[str, str] = {}  # remembered with no task at hand: for the session

    def knows(self, call: TaskCall) -> bool:
        return call.name in KINDS

    def do(self, run: TaskRun, call: TaskCall, beliefs: State) -> Outcome:
        args = {a.role: a for a in call.args}
        if call.name == "recall":
            return self._recall(run, args, beliefs)
        if call.name == "ask":
            self.asking = call
            return self._ask(args)
        if call.name == "describe":
            return self._describe(run, args[""], beliefs)
        value = self.value(run, args[""], beliefs)
        if value is None:  # a value not held ("I don't know." to the ask), or unseen
            what = _words(args[""])
            known = args[""].kind == "concept" and f"?{args[''].value}" not in run.binding
            said = messages.say("not_held", what=what, name=_words(args["as"])) if known else None
            self.emit("error", said or messages.say("unseen", what=f"the {what}"), None)
            return "refused"
        name, words = args["as"].value, _words(args["as"])
        if call.name == "remember" or "of" not in args:
            run.binding[f"?{name}"] = value
            if run.anonymous:  # "Remember the stapler as the tool.", said alone
                self.session[name] = value
            said = messages.say("remembered", value=self._shown(value, beliefs), name=words)
        else:
            owner = self.value(run, args["of"], beliefs) or args["of"].value
            self._memorize(Atom(name, (owner, value)))
            shown = self._shown(value, beliefs)
            said = messages.say("memorized", value=shown, name=words, owner=self.name(owner))
        self.emit("message", said, None)
        return "done"

    def _recall(self, run: TaskRun, args: Mapping[str, Arg], beliefs: State) -> Outcome:
        """ "Recall the preferred drink of David.": the value for the steps after it."""
        name = args[""].value
        owner = self.value(run, args["of"], beliefs) or args["of"].value
        known = self._known(beliefs)
        found = sorted(a.args[1] for a in known if a.pred == name and a.args[0] == owner)
        words = {"name": _words(args[""]), "owner": self.name(owner)}
        if found:
            run.binding[f"?{name}"] = found[0]
            said = messages.say("recalled", value=self._shown(found[0], beliefs), **words)
        else:
            run.binding.pop(f"?{name}", None)  # unknown: a condition may test it
            said = messages.say("not_recalled", **words)
        self.emit("message", said, None)
        return "done"

    def _describe(self, run: TaskRun, arg: Arg, beliefs: State) -> Outcome:
        """ "Describe the mug.": what it is and where it is believed to be, in the world's words."""
        thing = self.value(run, arg, beliefs)
        if thing is None:
            self.emit("error", messages.say("unseen", what=f"the {_words(arg)}"), None)
            return "refused"
        facts = self._known(beliefs)
        kinds = sorted({a.pred for a in facts if a.args == (thing,)} - {"visible", thing})
        places = sorted(
            f"{a.pred} {self.name(a.args[1])}"
            for a in facts
            if len(a.args) == 2 and a.args[0] == thing and a.pred in ("in", "on")
        )
        said = messages.say(
            "described",
            thing=self.name(thing)[:1].upper() + self.name(thing)[1:],
            kinds=", ".join(k.replace("-", " ") for k in kinds) or "a thing",
            where=f", {' and '.join(places)}" if places else "",
        )
        self.emit("message", said, None)
        return "done"

    def _ask(self, args: Mapping[str, Arg]) -> Outcome:
        """Say the question; its answer comes with the next utterance."""
        texts = [a.value for a in args.values() if a.kind == "text"]
        people = [self.name(a.value) for a in args.values() if a.kind == "entity"]
        person = people[0][:1].upper() + people[0][1:] if people else ""
        if "about" in args:
            text = messages.say("ask_about", person=person, name=_words(args["about"]))
        elif people and texts:  # "David, do you want a soda?"
            text = f"{person}, {texts[0][:1].lower()}{texts[0][1:]}"
        else:
            text = texts[0] if texts else ""
        self.put(text)
        return "asked"

    def put(self, question: str) -> None:
        """Ask a question (a step's, or "I can't find the apple, can you help?"): its answer
        comes with the next utterance."""
        self.asked = question
        self.emit("question", question, None)

    def answered(self, run: TaskRun, call: TaskCall, value: str | None) -> None:
        """The answer to the question asked by `call`; None: "I don't know"."""
        self.asked = None
        names = [f"?{a.value}" for a in call.args if a.role == "about"] + [ANSWER]
        for name in names:
            if value is None:
                run.binding.pop(name, None)
            else:
                run.binding[name] = value

    def value(self, run: TaskRun, arg: Arg, beliefs: State) -> str | None:
        """What an argument stands for now: the entity, a value held in the run, or one the
        domain computes from the beliefs."""
        if arg.kind != "concept":
            return arg.value
        held = run.binding.get(f"?{arg.value}")
        if held is not None:
            return held
        pattern = self.values.get(arg.value)
        if pattern is None:
            return None
        lit = parse_literal(pattern)
        found = next(match((lit,), beliefs), None)
        var = next((a for a in lit.atom.args if a.startswith("?")), None)
        return found[var] if found is not None and var is not None else None

    def _shown(self, value: str, beliefs: State) -> str:
        """A value as said: an entity by its name ("the kitchen"), a text quoted."""
        return self.name(value) if names_entity(value, beliefs) else f"'{value}'"

    def _known(self, beliefs: State) -> set[Atom]:
        return set(beliefs) | set(self.knowledge.facts)

    def _memorize(self, fact: Atom) -> None:
        old = [a for a in self.knowledge.facts if a.pred == fact.pred and a.args[0] == fact.args[0]]
        for a in old:
            if a != fact:
                self.knowledge.forget_fact(a)
        if fact not in self.knowledge.facts:
            self.knowledge.add_fact(fact)


def _words(arg: Arg) -> str:
    return arg.value.replace("-", " ")


def held_values(run: TaskRun | None, texts: Collection[str] = ()) -> dict[str, str]:
    """The values a run holds, by name ("starting-location" -> kitchen); with `texts`, the
    words that name its one text argument ("the message" of "Remind Bethany '...'")."""
    if run is None:
        return {}
    held = {k[1:]: v for k, v in run.binding.items() if is_held(k)}
    given = [run.binding[s.var] for s in run.tcn.explicit_slots if s.kind == "text"]
    if len(given) == 1:
        held |= {word: given[0] for word in texts}
    return held
