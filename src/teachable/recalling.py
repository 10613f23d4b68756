"""Hearing the agent's mental steps and the answers to its questions: "Remember ... as
...", "Recall ...", 'Ask "..."' (language/mental.py reads them, mind.py does them), the next
utterance after a question asked (a thing, a text, yes, no, "I don't know"), and the phrases
that name a value held in the task at hand ("the starting location", "the answer")."""

from __future__ import annotations

from teachable.acting import Question
from teachable.errors import ParseFailure
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import (
    CommandFrame,
    ConditionFrame,
    Frame,
    GoalFrame,
    LoopFrame,
    NounPhrase,
    QuestionFrame,
    StepsFrame,
)
from teachable.language.grounding import Grounded
from teachable.language.interpret import Command, Interpreter, Overrides
from teachable.language.mental import name_of, read_mental
from teachable.language.parser import parse, parse_noun_phrase
from teachable.language.requests import plain_request
from teachable.language.utterance import yes_or_no
from teachable.language.verbs import is_verb
from teachable.mind import held_values
from teachable.structure import Asked, Outcome
from teachable.world.entities import SELF

UNKNOWN = ("i don't know", "i do not know", "no idea", "don't know", "i'm not sure")


class MindHearing:
    def __init__(self, executive: Executive, interpreter: Interpreter) -> None:
        self.executive = executive
        self.interpreter = interpreter

    def held(self) -> dict[str, str]:
        """The values held in the task at hand, by name: starting-location -> kitchen."""
        ex = self.executive
        held = held_values(ex.stack[-1] if ex.stack else None, english().mind["texts"])
        return {**ex.mind.session, **held}  # "Remember ... as ..." said alone lasts

    def command(self, frame: CommandFrame, overrides: Overrides) -> Outcome | None:
        """A mental step, or None if the command is none."""
        ex = self.executive
        names = {*self.held(), *self.interpreter.lexicon.values, "answer"}
        command = read_mental(self.interpreter, frame, ex.beliefs, overrides, names)
        if command is None or not isinstance(command, Command):
            return command
        return Asked(ex.instruct(command))

    def answer(self, text: str) -> Question | None:
        """The answer to the question asked: the thing it names, yes or no, the text said,
        or nothing known ("I don't know"); anything else is no answer, and it asks again."""
        said = plain_request(text.strip()).rstrip(".!").strip()  # "Yes, please." is yes
        quoted = said[:1] in "\"'“‘" and len(said) > 1
        value: str | None = said.strip("\"'“”‘’")
        if said.lower() in UNKNOWN:
            value = None
        elif yes_or_no(said) is not None:
            value = "yes" if yes_or_no(said) else "no"
        elif not quoted:
            try:
                np = parse_noun_phrase(said)
            except ParseFailure:
                np = None
            g = self.interpreter.ground(np, self.executive.beliefs, {}) if np else None
            if isinstance(g, Grounded) and np is not None:
                value = g.entity
                self.interpreter.note_entities({g.entity: np.words})
            elif np is None and not _commands(said):  # words, no thing: the text said
                value = said  # ("Lunch is ready" to "What is the message?")
            elif np is None or (len(said.split()) > 1 and is_verb(said.split()[0].lower())):
                question = self.executive.mind.asked or ""
                self.executive.emit("error", messages.say("no_answer", question=question), None)
                self.executive.emit("question", question, None)
                return "answer"
        return self.executive.answer(value)

    def reply(self, text: str, help: bool) -> Asked | str:
        """The next utterance after a question the agent asked: the answer to a step's
        question, or to "I can't find the apple, can you help?" (`help`): "I don't know", or
        where the apple is, a sentence to hear as a fact (`where`)."""
        if not help:
            return text if _asked_meanwhile(text) else Asked(self.answer(text))
        told = self.where(text)
        return Asked(self.executive.helped(False)) if told is None else told

    def where(self, text: str) -> str | None:
        """Where the thing it could not find is, as a sentence to hear: a fact ("The apple
        is in the pantry.", "It's in the pantry.": "it" is the apple; "In the pantry." and
        "The pantry." are said of the apple), or None for "I don't know"."""
        said = plain_request(text.strip()).rstrip(".!").strip()
        thing = self.executive.finder.waiting
        if said.lower() in UNKNOWN or thing is None:
            return None
        self.interpreter.referents.note(thing)
        try:
            frame: Frame | None = parse(said)
        except ParseFailure:
            frame = None
        if frame is not None and not isinstance(frame, CommandFrame):
            return text  # a fact, or a question asked meanwhile
        first = said.split()[0].lower() if said.split() else ""
        if self.interpreter.lexicon.relations.get(first) in ("in", "on"):
            return f"{self.executive.phrasing.entity(thing)} is {said}."
        try:  # "The pantry.": it is in the pantry
            parse_noun_phrase(said)
        except ParseFailure:
            return text
        return f"{self.executive.phrasing.entity(thing)} is in {said}."

    def help_hint(self) -> str:
        """How to answer "I can't find the apple, can you help?"."""
        ex = self.executive
        what = ex.phrasing.entity(ex.finder.waiting or "")
        room = next((a.args[1] for a in ex.beliefs if a.pred == "at" and a.args[0] == SELF), "")
        example = f"{what[:1].upper()}{what[1:]} is in {ex.phrasing.entity(room)}."
        return messages.say("help_answer", what=what, example=example)

    def remembered(self, frame: Frame) -> dict[NounPhrase, str]:
        """The phrases of a sentence that name values held in the task at hand; in a goal
        of a task being taught, a value not known yet ("the storage location", before the
        step that asks for it) is the variable the steps taught next will give a value."""
        held = self.held()
        out = {np: held[name_of(np)] for np in _phrases(frame) if np.determiner == "the"
               and name_of(np) in held}  # fmt: skip
        ex = self.executive
        if isinstance(frame, GoalFrame) and ex.stack and ex.stack[-1].open:
            # a value's usual words, and the word of a concept the task was given ("Tell
            # David a message.": "the message" is the one its steps will come to hold)
            concepts = [s.concept for s in ex.stack[-1].tcn.explicit_slots if s.kind == "concept"]
            heads = {*english().mind["values"], *concepts}
            for np in _phrases(frame):
                if np in out or np.determiner != "the" or np.head not in heads:
                    continue
                if not isinstance(self.interpreter.ground(np, ex.beliefs, {}), Grounded):
                    out[np] = f"?{name_of(np)}"  # said when it is needed: "I don't know ..."
        return out


def _commands(text: str) -> bool:
    """Whether the words read as a command (or steps): said instead of an answer."""
    try:
        return isinstance(parse(text), CommandFrame | StepsFrame)
    except ParseFailure:
        return False


def _phrases(frame: Frame) -> list[NounPhrase]:
    """The noun phrases of a command, a goal or a structure's body."""
    if isinstance(frame, CommandFrame):
        return [a.value for a in frame.args if isinstance(a.value, NounPhrase)]
    if isinstance(frame, StepsFrame):
        return [np for step in frame.steps for np in _phrases(step)]
    if isinstance(frame, GoalFrame):
        out = []
        for c in frame.clauses:
            out += [c.subject] + ([c.object] if c.object is not None else [])
        return out
    if isinstance(frame, ConditionFrame):
        return _phrases(frame.body) + _phrases(GoalFrame("", frame.clauses))
    if isinstance(frame, QuestionFrame):  # "Where is the tool?"
        return [np for np in (frame.subject, frame.object) if np is not None]
    if isinstance(frame, LoopFrame):
        return (_phrases(frame.body) if frame.body else []) + _phrases(GoalFrame("", frame.clauses))
    return []


def _asked_meanwhile(text: str) -> bool:
    """Whether the line is a question to the robot ("What's next?"), answered before the
    question the robot waits on is asked again, never taken for the answer to it."""
    try:
        return isinstance(parse(plain_request(text.strip())), QuestionFrame)
    except ParseFailure:
        return False
