"""The conversation's bookkeeping: the utterance in, its events out (and to listeners), the
last guard against a bug, the question waiting for its answer, and asking it again; a turn
taken back ("No, put it on the table.").

`Conversation` is the half of the `Dialog` (dialog.py) that keeps the turns; the other half
hears what each sentence means."""

from __future__ import annotations

import abc
import logging
from collections.abc import Callable, Sequence

from teachable.acting import Question
from teachable.answers import Answerer
from teachable.correcting import Corrector
from teachable.errors import ParseFailure
from teachable.events import Event
from teachable.executive import Executive
from teachable.instead import Instead
from teachable.language import messages
from teachable.language.frames import CommandFrame, CorrectionFrame, Frame, NounPhrase, StepsFrame
from teachable.language.interpret import Interpreter, Overrides, Problem, Which
from teachable.language.lexicon import Lexicon
from teachable.language.utterance import asks, social, valid_text
from teachable.memory.knowledge import Kept
from teachable.questioning import Clarification, Confirmation
from teachable.world.calls import TaskCall

log = logging.getLogger("teachable.dialog")


class Conversation(abc.ABC):
    """The turns of one conversation with the instructor, over one executive."""

    corrector: Corrector  # checkpoints of the dialog, to take a step back
    instead: Instead  # what is said in the place of a step taken back
    answerer: Answerer  # made by the dialog: answers to the questions no form reads
    interpreter: Interpreter  # made by the dialog: what "it" refers to, after a thing not found

    def __init__(self, executive: Executive, lexicon: Lexicon) -> None:
        self.executive = executive
        self.lexicon = lexicon
        self.pending: Question | None = None  # the question waiting for its answer
        self.clarifying: Clarification | None = None
        self.confirming: Confirmation | None = None
        self.transcript: list[Event] = []
        self.listeners: list[Callable[[Event], None]] = []  # told of each event as it happens
        self._events: list[Event] = []

    @abc.abstractmethod
    def _utterance(self, text: str) -> None:
        """Hear a line that is valid text: a `!` change of the world, or sentences."""

    @abc.abstractmethod
    def _dispatch(self, frame: Frame, overrides: Overrides) -> None:
        """Do what a sentence's frame means."""

    @abc.abstractmethod
    def _hear_steps(self, steps: Sequence[CommandFrame], overrides: Overrides) -> None:
        """Each command of a sentence in order, as if said alone."""

    @property
    def waiting(self) -> bool:
        """Whether the agent is in the middle of a task (or of a find), waiting for an answer."""
        busy = bool(self.executive.stack) or self.pending == "help"
        return busy or self.clarifying is not None or bool(self.confirming)

    def tell(self, text: str) -> list[Event]:
        """Hear one utterance; act, learn and answer. Returns what happened, in order."""
        self._events = []
        clean = valid_text(text)
        self.emit("instructor", clean)
        try:
            self._flush_memory()
            if clean != text:  # never let text that cannot be stored reach memory
                self.emit("error", messages.say("bad_text"))
                self._repeat_question()
            else:
                self.executive.perceive()  # the world may have changed since the last utterance
                self._utterance(text)
        except Exception:  # the last guard: a bug must not end the session
            log.exception("internal error on %r", text)
            self.executive.stack.clear()
            self.pending = None
            self.clarifying = None
            self.emit(
                "error",
                "Something went wrong inside me while I handled that; I have stopped the task. "
                "What I learned before is safe. Please give me a new task.",
            )
        self.transcript.extend(self._events)
        return self._events

    def _flush_memory(self) -> None:
        """Write lessons that had to wait for a locked memory file, and say so once done."""
        knowledge = self.executive.knowledge
        if knowledge.waiting and knowledge.flush() is Kept.SAVED:
            self.emit("message", messages.say("memory_saved"))

    def emit(self, kind: str, text: str, call: TaskCall | None = None) -> None:
        if call is None:
            event = Event(kind, text)
        else:
            event = Event(kind, text, call.name, tuple(a.value for a in call.args))
        self._events.append(event)
        for listener in self.listeners:
            listener(event)

    def _friendly(self, text: str) -> bool:
        """A line of friendly words only ("Thank you.", "Hi", "Good job."): a short reply,
        nothing done, and the question waiting asked again. False for any other line."""
        kinds = social(text)
        if kinds:
            self.emit("message", messages.say(f"social_{kinds[0]}", **self.lexicon.examples))
            self._repeat_question()
        return bool(kinds)

    def _unanswered(self, plain: str) -> None:
        """A question no form reads: a value kept ("What is the storage location of the
        mug?"), or that it can't answer that yet."""
        text, answered = self.answerer.unparsed(plain)
        self.emit("message" if answered else "error", text)
        self._repeat_question()

    def _not_understood(self, e: ParseFailure, stripped: str, plain: str) -> None:
        """A sentence no form reads: a question it can't answer yet, or where it stopped."""
        shown = stripped if len(stripped) <= 80 else stripped[:77] + "..."
        if asks(plain):
            return self._unanswered(plain)
        if e.word:
            text = messages.say(
                "not_understood_at", text=shown, word=e.word, **self.lexicon.examples
            )
        else:
            text = messages.say("not_understood", text=shown, **self.lexicon.examples)
        self.emit("error", text)
        return self._repeat_question()

    def _repeat_question(self) -> None:
        if self.clarifying is not None:
            self.emit("question", self.clarifying.question)
        elif self.pending in ("answer", "help"):
            self.emit("question", self.executive.mind.asked or "")
        elif self.pending is not None:
            self._ask(self.pending)

    def _ask(self, kind: Question | None) -> None:
        """Ask what the executive needs to know, or wait for a new task when it needs nothing."""
        self.pending = kind
        if kind == "more":
            name = self.executive.stack[-1].tcn.name if self.executive.stack else ""
            self.emit("question", messages.say("ask_more", task=name or "this"))
        elif kind in ("goal", "next"):
            self.emit("question", messages.say("ask_goal" if kind == "goal" else "ask_next"))

    def _problem(
        self,
        outcome: Problem | Which,
        frame: Frame,
        overrides: Overrides,
        rest: tuple[CommandFrame, ...] = (),
    ) -> None:
        if isinstance(outcome, Which):
            about = self._taught_about(outcome.candidates)
            if about is not None:  # "Pick up the block." in a lesson of "Move a block ...":
                told = {**overrides, outcome.phrase: about}  # the block the task is about
                if isinstance(frame, CommandFrame):
                    return self._hear_steps((frame, *rest), told)
                return self._dispatch(frame, told)
            self.clarifying = Clarification(
                frame, outcome.phrase, outcome.candidates, outcome.question, dict(overrides), rest
            )
            self.emit("question", outcome.question)
        else:
            if isinstance(frame, CommandFrame) and self._unfound(frame, overrides):
                self.interpreter.referents.unfound()
            self.emit("error", outcome.text)
            self._repeat_question()

    def _taught_about(self, candidates: Sequence[str]) -> str | None:
        """Of the things a phrase may name, the one the task being taught is about, if the
        innermost lesson that takes any of them takes exactly one."""
        for run in reversed(self.executive.stack):
            if not run.lesson:
                continue
            taken = {v for v in run.binding.values() if v in candidates}
            if taken:
                return taken.pop() if len(taken) == 1 else None
        return None

    def _unfound(self, frame: CommandFrame, overrides: Overrides) -> bool:
        """Whether the command's object names nothing there is (not a pronoun)."""
        np = frame.args[0].value if frame.args and not frame.args[0].role else None
        if not isinstance(np, NounPhrase) or self.interpreter.referents.pronoun(np):
            return False
        found = self.interpreter.ground(np, self.executive.beliefs, overrides)
        return not isinstance(getattr(found, "entity", None), str)

    # -- a turn taken back ----------------------------------------------------------------

    def _correct(self, frame: CorrectionFrame) -> None:
        """ "No, put it on the table.": the last step taken back, and the one said instead;
        nothing is taken back when what is said instead can't be taken ("No, put it on the
        shelf.", with no shelf); "No, the soda.": the step again with the soda in it."""
        said = self.instead.said(frame, self.executive.beliefs)
        if isinstance(said, Problem):
            return self._problem(said, frame, {})
        steps, overrides = said
        if steps and not self.instead.replaces(frame, self.executive.beliefs):
            self.corrector.heard(StepsFrame(frame.text, steps), self.pending)
            return self._hear_steps(steps, overrides)  # nothing to replace: the command
        point = self.corrector.latest()
        undone = self.instead.undo(self.executive.beliefs, said)
        for kind, text in undone.said:
            self.emit(kind, text)
        self.pending = undone.pending if undone.ok else self.pending
        if undone.ok and frame.which and not steps:  # "Wrong one.": which one, then?
            self.clarifying = self.instead.which(point, self.executive.beliefs, frame.which)
            if self.clarifying is not None and point is not None:
                self.corrector.heard(point.frame, self.pending)
        if not (undone.ok and steps):
            return self._repeat_question()
        self.corrector.heard(StepsFrame(frame.text, steps), self.pending)
        return self._hear_steps(steps, overrides)
