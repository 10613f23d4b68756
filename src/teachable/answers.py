"""Answers to questions the instructor asks the robot: what it can do, what it is doing,
where things are, what is in a place, whether something holds, and how it does a learned
task. Every answer comes from what the agent believes and knows now; a question never
changes the world, the beliefs or what was learned."""

from __future__ import annotations

from dataclasses import replace

from teachable.acting import Question
from teachable.executive import Executive
from teachable.explaining import things
from teachable.explaining.describing import Describer
from teachable.explaining.present import Present
from teachable.explaining.recounting import Recounting
from teachable.explaining.rehearsal import Rehearsal
from teachable.explaining.why import Explainer
from teachable.explaining.why_not import WhyNot
from teachable.language import messages
from teachable.language.asked import UNGROUNDED, plainly
from teachable.language.conditions import is_indefinite
from teachable.language.english import english
from teachable.language.frames import Clause, GoalFrame, NounPhrase, QuestionFrame
from teachable.language.grounding import Grounded, Grounding
from teachable.language.interpret import Interpreter, Overrides, Problem, Which
from teachable.language.lexicon import Lexicon
from teachable.language.phrasing import Phrasing
from teachable.language.saying import Saying, general_call
from teachable.language.verbs import base_form
from teachable.mind import held_values
from teachable.reasoning.match import facts
from teachable.tasks.tcn import TCN
from teachable.watching import Standing
from teachable.world.atoms import Atom, Literal, State
from teachable.world.clock import time_text
from teachable.world.entities import SELF, World

PLACING = ("in", "on")


class Answerer:
    def __init__(
        self, executive: Executive, interpreter: Interpreter, lexicon: Lexicon, phrasing: Phrasing
    ) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.lexicon = lexicon
        self.phrasing = phrasing
        self.saying = Saying(lexicon, phrasing, lambda: interpreter.entities)
        self.explainer = Explainer(executive, interpreter, self.saying)
        self.describer = Describer(executive, self.saying)
        self.why_not = WhyNot(self.explainer)
        self.rehearsal = Rehearsal(self.explainer)
        self.recounting = Recounting(executive, self.explainer, self.saying)
        self.present = Present(executive, interpreter, self.saying)
        self.told: Overrides = {}  # the values the question's phrases name

    @property
    def world(self) -> World:
        return self.executive.world

    def answer(
        self, q: QuestionFrame, pending: Question | None, told: Overrides | None = None
    ) -> tuple[str, bool]:
        """The answer, and whether it is one (False: why the question cannot be answered);
        `told` grounds the phrases that name values held ("the tool")."""
        self.told, q = told or {}, plainly(q)  # "What is in your hand?": what it holds
        if q.kind == "unread":  # a form whose words say nothing it can answer
            return messages.say("cannot_answer"), False
        if q.kind == "why":
            return self.explainer.why(q.command)
        if q.kind == "why_not" and q.command is not None:
            return self.why_not.answer(q.command)
        if q.kind == "would" and q.command is not None:
            return self.rehearsal.answer(q.command)
        if things.finished(q):
            q = replace(q, kind="finished")  # "Are you done?"
        if q.kind == "did" and q.command is not None:
            return self.recounting.did(q.command)
        if q.kind == "known" and q.subject is not None and q.subject.part is not None:
            value = self.recounting.value_of(q.subject, self._entity)  # "the X of Y"
            if value is not None:
                return value, True
        if q.kind == "whether" and q.subject is not None and not is_indefinite(q.subject):
            grounded = self.interpreter.ground(q.subject, self.executive.beliefs, self.told)
            if not isinstance(grounded, Grounded):  # "Is anything in ...?" names no one thing
                return self._not_grounded(q.subject, grounded), False
        if q.subject is not None and q.kind not in UNGROUNDED:
            if q.kind == "known" and self.interpreter.is_place_pronoun(q.subject.head):
                room = _value(self.executive.beliefs, "at", SELF)  # "Who is here?"
                if room is not None:
                    return self.contents(
                        room, "in", q.relation == "who", self.executive.beliefs
                    ), True
            grounded = self.interpreter.ground(q.subject, self.executive.beliefs, self.told)
            if not isinstance(grounded, Grounded) and q.kind == "known":  # "What is open?"
                beliefs = self.executive.beliefs
                state = things.which(self.interpreter, self.saying, q.subject, beliefs)
                if state is not None:
                    return state, True
            if not isinstance(grounded, Grounded):
                return self._not_grounded(q.subject, grounded), False
        return self._answer(q, pending), True

    def unparsed(self, text: str) -> tuple[str, bool]:
        """A question no form reads: a value kept of a thing, or that it can't answer yet."""
        self.told = {}
        value = self.recounting.asked_value(text, self._entity)
        return (value, True) if value else (messages.say("cannot_answer"), False)

    def _entity(self, np: NounPhrase) -> str | None:
        grounded = self.interpreter.ground(np, self.executive.beliefs, self.told)
        return grounded.entity if isinstance(grounded, Grounded) else None

    def _not_grounded(self, np: NounPhrase, grounded: Grounding) -> str:
        problem = self.interpreter.problem_of(grounded)
        if isinstance(problem, Which):
            return problem.question
        return problem.text if problem else messages.say("no_idea", what=np.text)

    def _answer(self, q: QuestionFrame, pending: Question | None) -> str:
        beliefs = self.executive.beliefs
        if q.kind == "abilities":
            return self.abilities()
        if q.kind == "doing":
            return self.doing(pending)
        if q.kind == "time":
            return messages.say("clock_is", time=time_text(self.executive.now))
        if q.kind == "visible":
            return self.visible(beliefs)
        if q.kind == "where_speaker":
            return messages.say("speaker_where")
        if q.kind == "holding":
            held = [a.args[0] for a in facts(beliefs, "grabbed")]
            return f"I am holding {self._name(held[0])}." if held else "I am holding nothing."
        if q.kind in ("task", "goal") and q.task is not None:
            return self.task(q.task, "goal" if q.kind == "goal" else "how")
        if (said := self.present.answer(q, pending, self.doing, self.where)) is not None:
            return said  # what it holds, what is here, what it learns, what is next
        if q.kind in ("did_what", "did_last", "did_before", "did_first"):
            return self.recounting.recount(q.kind)
        if q.kind == "did_thing" and q.task is not None:
            return self.recounting.did_thing(q.task)
        if q.kind == "been":
            return self.recounting.been(self._name)
        if q.kind == "learned":
            learned = self.executive.knowledge.learned_tasks()
            return self.recounting.learned([self._example(t) for t in learned])
        if q.kind == "remembered":
            return self.recounting.remembered(self.held())
        if q.kind == "finished":
            if not self.executive.stack:
                return messages.say("finished_yes")
            return messages.say("finished_no", doing=self.doing(pending))
        if q.kind == "count" and q.subject is not None:
            return things.count(self.interpreter, self.saying, q.subject, beliefs)
        if q.kind == "whether" and q.relation is not None:
            return self.whether(q, beliefs)
        if q.subject is None:
            return messages.say("cannot_answer")
        grounded = self.interpreter.ground(q.subject, beliefs, self.told)
        if not isinstance(grounded, Grounded):
            problem = self.interpreter.problem_of(grounded)
            if isinstance(problem, Which):
                return problem.question
            if problem is not None:
                return problem.text
            return messages.say("no_idea", what=q.subject.text)
        entity = grounded.entity
        if grounded.kind(self.interpreter.entities) == "text":  # words held: "the greeting"
            name = q.subject.text[:1].upper() + q.subject.text[1:]
            return messages.say("text_held", name=name, value=entity)
        if q.kind == "known":
            return self.known(entity, beliefs)
        if q.kind == "happened":
            return self.recounting.happened(entity, self.where(entity, beliefs))
        if q.kind == "been_to":
            return self.recounting.been_to(entity, self._name)
        if q.kind == "where_put":
            if self.recounting.moved(entity):
                return self.where(entity, beliefs)
            phrase = f"{q.task} {self._name(entity)}"
            return messages.say("did_not", phrase=phrase) + " " + self.where(entity, beliefs)
        if q.kind == "where":
            self.interpreter.referents.note_where(entity, beliefs)  # "Go there." next
            return self.where(entity, beliefs)
        if q.kind in ("contents", "who"):
            return self.contents(entity, q.relation or "in", q.kind == "who", beliefs)
        return messages.say("cannot_answer")

    # -- what the robot can do and is doing ------------------------------------------------

    def abilities(self) -> str:
        examples = [f'"{v.example}"' for v in self.lexicon.verbs if v.example]
        can = messages.say("can_do", examples=messages.alternatives(examples, "and"))
        learned = [self._example(t) for t in self.executive.knowledge.learned_tasks()]
        if learned:
            can += " " + messages.say("learned", examples=messages.alternatives(learned, "and"))
        return can + " " + messages.say("teach_me", task=self.lexicon.examples["task"])

    def _example(self, tcn: TCN) -> str:
        episodes = self.executive.memory.episodes(tcn.domain, tcn.key)
        call = episodes[-1].call if episodes else general_call(tcn)
        return f'"{_sentence(self.phrasing.phrase(call))}"'

    def doing(self, pending: Question | None) -> str:
        stack = self.executive.stack
        lost = self.executive.finder.waiting if pending == "help" else None
        waiting = messages.say("waiting_help", what=self._name(lost)) if lost else ""
        aside = self._aside()
        if not stack:
            return " ".join(t for t in (waiting, aside) if t) or messages.say("doing_nothing")
        tasks = [self.executive.task_words(run) for run in stack]
        text = messages.say("doing", task=tasks[0])
        if len(tasks) > 1:
            text += " " + messages.say("doing_within", tasks=", then ".join(tasks[1:]))
        if pending is not None:
            key = {"goal": "waiting_goal", "answer": "waiting_answer"}.get(pending, "waiting_next")
            text += " " + (waiting or messages.say(key))
        return f"{text} {aside}" if aside else text

    def standing(self) -> list[tuple[Standing, str]]:
        """What lasts beyond the task at hand, as (kind, words): "keep", "world" (a wait
        for the world), "interrupted" (set aside), "trigger"."""
        ex = self.executive
        out: list[tuple[Standing, str]] = [
            (p.reason, self.executive.task_words(p.task)) for p in ex.parked
        ]
        return out + [("trigger", t.text) for t in ex.triggers]

    def _aside(self) -> str:
        """What is parked and watched for: kept goals, waits, interrupted tasks, triggers."""
        keys = {"trigger": "aside_trigger"}
        return " ".join(
            messages.say(keys.get(kind, f"aside_{kind}"), task=text, rule=text)
            for kind, text in self.standing()
        )

    # -- where things are -------------------------------------------------------------------

    def visible(self, beliefs: State) -> str:
        """ "What do you see?": the things in view, the room it stands in aside."""
        entities = self.world.entities
        seen = sorted(
            a.args[0]
            for a in beliefs
            if a.pred == "visible"
            and a.args[0] in entities
            and entities[a.args[0]].kind not in ("location", "robot")
        )
        if seen:
            return messages.say(
                "seeing", things=messages.alternatives([self._name(e) for e in seen], "and")
            )
        room = _value(beliefs, "at", SELF)
        return messages.say("seeing_nothing", place=self._name(room) if room else "where I am")

    def _not_seen(self, entity: str) -> str:
        known = self.world.entities.get(entity)
        it = english().explaining.pronoun_of(known.kind if known is not None else "")
        return messages.say("not_seen", what=self._name(entity), it=it)

    def where(self, entity: str, beliefs: State) -> str:
        entities = self.world.entities
        if entity == SELF:
            room = _value(beliefs, "at", SELF)
            near = _value(beliefs, "near", SELF)
            held = [a.args[0] for a in facts(beliefs, "grabbed")]
            text = f"I am in {self._name(room)}" if room else "I don't know where I am"
            if near:
                text += f", near {self._name(near)}"
            if held:
                text += f", holding {self._name(held[0])}"
            return text + "."
        name = _capital(self._name(entity))
        if entities[entity].kind == "location":
            nexts = sorted(a.args[1] for a in facts(beliefs, "connected") if a.args[0] == entity)
            joined = messages.alternatives([self._name(n) for n in nexts], "and")
            return (
                f"{name} is a place; from there one can go to {joined}."
                if nexts
                else f"{name} is a place."
            )
        if Atom("grabbed", (entity,)) in beliefs:
            return f"I am holding {self._name(entity)}."
        holder = next((a.args[0] for a in facts(beliefs, "holding") if a.args[1] == entity), None)
        place = self._placement(entity, beliefs)
        seen = Atom("visible", (entity,)) in beliefs
        if holder is not None:
            where = f"{self._name(holder)} is holding it"
            return (
                f"{name}: {where}." if seen else f"When I last saw {self._name(entity)}, {where}."
            )
        if place is None:
            return self._not_seen(entity)
        if seen:
            return f"{name} is {place}."
        told = self.executive.working_memory.told
        if any(a.args[0] == entity and a.pred in PLACING for a in told):
            return f"I was told that {self._name(entity)} is {place}."
        return f"I last saw {self._name(entity)} {place}."

    def _placement(self, entity: str, beliefs: State, depth: int = 0) -> str | None:
        """ "in the fridge, in the kitchen": where a thing is, and where that is, from the
        beliefs."""
        for a in beliefs:
            if a.pred in PLACING and len(a.args) == 2 and a.args[0] == entity:
                place = a.args[1]
                text = f"{a.pred} {self._name(place)}"
                if self.world.entities[place].kind != "location" and depth < 3:
                    outer = self._placement(place, beliefs, depth + 1)
                    if outer:
                        text += f", {outer}"
                return text
        return None

    def contents(self, place: str, relation: str, people: bool, beliefs: State) -> str:
        entities = self.world.entities
        rel = self.lexicon.relations.get(relation, relation)
        inside = sorted(
            a.args[0]
            for a in beliefs
            if a.pred == rel
            and len(a.args) == 2
            and a.args[1] == place
            and (entities[a.args[0]].kind == "person") == people
        )
        where = f"{relation} {self._name(place)}"
        if inside:
            return _capital(f"{where} there {'is' if len(inside) == 1 else 'are'} ") + (
                messages.alternatives([self._name(e) for e in inside], "and") + "."
            )
        if Atom("closed", (place,)) in beliefs:
            return messages.say("closed_inside", place=self._name(place))
        looked = Atom("visible", (place,)) in beliefs or Atom("at", (SELF, place)) in beliefs
        if not looked:
            return messages.say("cannot_see", place=self._name(place))
        return messages.say("nobody" if people else "nothing", where=where)

    def whether(self, q: QuestionFrame, beliefs: State) -> str:
        assert q.subject is not None and q.relation is not None
        clause = Clause(q.subject, q.relation, q.object, q.negated)
        if is_indefinite(q.subject) or (q.object is not None and is_indefinite(q.object)):
            found = things.whether_any(self.interpreter, self.saying, clause, beliefs)
            place = self._entity(q.object) if q.object and q.relation in PLACING else None
            if found is None and place is not None and q.subject.determiner is None:
                people = q.subject.head in english().structure.people  # "anyone in ...?"
                return self.contents(place, q.relation, people, beliefs)  # closed, unseen
            return found or "No, as far as I can see."
        goal = self.interpreter.goal(GoalFrame(q.text, (clause,)), beliefs, self.told)
        if isinstance(goal, Problem):
            return goal.text
        if isinstance(goal, Which):
            return goal.question
        lit = goal.literals[0]
        subject = lit.atom.args[0]
        if lit.holds(beliefs):
            return f"Yes: {self._clause(lit)}."
        known = Atom("visible", (subject,)) in beliefs or self._placement(subject, beliefs)
        heard = Atom("event", (subject,)) in beliefs  # an event is heard of, not seen
        if not known and not heard and subject != SELF:
            return self._not_seen(subject)
        return "No, as far as I know." if heard else "No, as far as I can see."

    def known(self, entity: str, beliefs: State) -> str:
        """ "Who is David?", "What is the mug?": its kind, what it is like, where it is."""
        where = self.where(entity, beliefs)
        if self.world.entities[entity].kind == "location":
            return where
        return f"{things.what(self.world, self.saying, entity, beliefs)} {where}"

    def held(self) -> dict[str, str]:
        stack = self.executive.stack
        held = held_values(stack[-1] if stack else None, english().mind["texts"])
        return {**self.executive.mind.session, **held}

    # -- how it does a task ----------------------------------------------------------------

    def task(self, verb: str, aspect: str = "how") -> str:
        """How a learned task is done ("how"), or only its goal ("goal"); a verb form
        ("discarding") names the task of its base form."""
        learned = self.executive.knowledge.learned_tasks()
        base = base_form(verb) or verb
        named = [t for t in learned if t.name == verb] or [t for t in learned if t.name == base]
        if not named:
            if any(v.task in (verb, base) or base in v.words for v in self.lexicon.verbs):
                return messages.say("primitive", verb=base)
            beliefs = self.executive.beliefs
            thing = self.interpreter.ground(NounPhrase(verb, verb), beliefs, {})
            if isinstance(thing, Grounded):  # "What do you know about David?"
                return self.known(thing.entity, beliefs)
            return messages.say("unknown_task", verb=base)
        say = self.describer.goal if aspect == "goal" else self.describer.how
        return " ".join(say(t) for t in named)

    def _clause(self, lit: Literal) -> str:
        return self.saying.clause(lit)

    def _name(self, entity: str) -> str:
        if entity == SELF:
            return "I"
        known = self.world.entities.get(entity)
        return known.describe() if known is not None else entity


def _value(beliefs: State, pred: str, first: str) -> str | None:
    return next((a.args[1] for a in facts(beliefs, pred) if a.args[0] == first), None)


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _sentence(phrase: str) -> str:
    return _capital(phrase) + ("" if phrase.endswith((".", "!", "?", "'")) else ".")
