"""The dialog: hearing an utterance, saying what was not understood, the question waiting
for its answer, "Which one do you mean?", and the events it all makes.

The dialog turns words into meanings (with the interpreter) and hands them to the
executive; the executive says what it needs to know next, and the dialog asks it."""

from __future__ import annotations

import logging
from collections.abc import Sequence

from teachable import loop_ends
from teachable.adding import Adding, Heard
from teachable.answers import Answerer
from teachable.conversation import Conversation
from teachable.correcting import Corrector
from teachable.errors import ParseFailure
from teachable.executive import Executive
from teachable.instead import Instead
from teachable.language import messages
from teachable.language.commas import comma_after_condition
from teachable.language.ending import ended_task
from teachable.language.frames import (
    AgainFrame,
    CommandFrame,
    ConditionFrame,
    CorrectionFrame,
    DoneFrame,
    EditFrame,
    FactFrame,
    ForgetFrame,
    Frame,
    GoalFrame,
    LoopFrame,
    QuestionFrame,
    RegoalFrame,
    RepeatFrame,
    ReteachFrame,
    StepsFrame,
    StopFrame,
    SynonymFrame,
    UndoChangeFrame,
)
from teachable.language.grounding import Grounded, distinguishing
from teachable.language.interpret import Command, Interpreter, Offer, Overrides, Problem, Which
from teachable.language.lexicon import Lexicon
from teachable.language.parser import MAX_LENGTH, parse, parse_noun_phrase
from teachable.language.phrasing import Phrasing
from teachable.language.requests import plain_request, sentences
from teachable.language.taking_back import read_back
from teachable.language.utterance import (
    again_said,
    ended_after,
    is_stop,
    offer_words,
    said_all,
    unanswerable,
    yes_or_no,
)
from teachable.lasting import Lasting
from teachable.memory.knowledge import Kept
from teachable.questioning import Confirmation, teaches
from teachable.recalling import MindHearing
from teachable.repeating import repeated
from teachable.revising import Reviser
from teachable.structure import Asked, Outcome, Structures
from teachable.telling import CHANGE, Teller

log = logging.getLogger(__name__)


class Dialog(Conversation):
    """One conversation with the instructor, over one executive."""

    def __init__(
        self,
        executive: Executive,
        interpreter: Interpreter,
        lexicon: Lexicon,
        phrasing: Phrasing,
    ) -> None:
        super().__init__(executive, lexicon)
        self.interpreter = interpreter
        self.phrasing = phrasing
        self.answerer = Answerer(executive, interpreter, lexicon, phrasing)
        self.structures = Structures(executive, interpreter)
        self.mindful = MindHearing(executive, interpreter)  # mental steps and answers
        self.teller = Teller(executive, interpreter)  # facts told, and `!` lines
        self.lasting = Lasting(executive, interpreter, self.structures)  # time, triggers
        self.last: Command | None = None  # the last command that was done, for "the same"
        saying = self.answerer.saying
        self.corrector = Corrector(executive, saying, interpreter.referents)  # "No."
        self.reviser = Reviser(executive, interpreter, saying)  # edits and their undoing
        self.adding = Adding(executive, interpreter, self.teller, self.lasting)  # goals
        self.instead = Instead(self.corrector, interpreter, phrasing)  # "No, the soda."

    # -- hearing ------------------------------------------------------------------------------

    def _utterance(self, text: str) -> None:
        if text.lstrip().startswith(CHANGE):  # "! The soda is in the pantry."
            said = self.lasting.clock_line(text) or self.teller.change(text)
            self.emit(*said)  # the world changes: no word to me
        else:
            for sentence in sentences(text) or [text]:
                self._hear(sentence)  # each as if said alone
                self.adding.heard(self.clarifying is not None)
        if not (self.clarifying or self.confirming or self.pending in ("answer", "help")):
            woken = self.executive.wake(text.lstrip().startswith(CHANGE))  # waits, triggers
            if woken is not None:
                self._ask(woken)

    def _hear(self, text: str) -> None:
        stripped = text.strip()
        if not stripped:
            self.emit("error", messages.say("empty", **self.lexicon.examples))
            return self._repeat_question()
        if len(stripped) > MAX_LENGTH:
            self.emit("error", messages.say("too_long", length=len(stripped), limit=MAX_LENGTH))
            return self._repeat_question()
        if self.clarifying is not None and not is_stop(stripped) and self._clarify(stripped):
            return None
        if self.confirming is not None and self._confirm(stripped):
            return None
        if (asking := self.adding.asking) is not None:  # "Is that one more goal of ...?"
            if self._friendly(stripped):  # "Thanks.": still waiting for the answer
                return self.emit("question", self.adding.question())
            if (more := self.adding.answer(stripped)) is not None:
                return self._said(more)
            self.emit("message", self.adding.left_aside(asking))  # not answered: left aside
        if self.teller.forgetting and (sure := self.teller.sure(stripped)) is not None:
            return self.emit(*sure)  # "Are you sure?" answered
        self.reviser.heard()
        if self.reviser.proposed and (edited := self.reviser.answer(stripped)) is not None:
            return self.emit(*edited)  # "Now the tour is: ... Is that right?" answered
        if self.pending in ("answer", "help") and not is_stop(stripped):  # its own question
            reply = self.mindful.reply(stripped, self.pending == "help")
            if isinstance(reply, Asked):
                return self._ask(None if reply.question == "refused" else reply.question)
            stripped = reply  # where the thing it could not find is: a fact, heard as one
        if self._friendly(stripped):  # "Thank you.", "Hi", "Good job.": no command
            self.adding.asked = True  # changes nothing: a goal said next is still "right after"
            return None
        back = read_back(plain_request(stripped))  # "No.", as the grammar says it
        plain = comma_after_condition(back.text)  # "If C, X"
        try:
            frame = (
                ended_after(stripped) or again_said(stripped) or parse(plain)
            )  # "Yes, that's it."
        except ParseFailure as e:
            ended = ended_after(stripped, stop=True)  # "Stop, you're done."
            if ended is None:
                return self._not_understood(e, stripped, plain)
            frame = ended
        if isinstance(meant := self.structures.meant(frame), Problem):
            return self._problem(meant, frame, {})  # "Don't open the fridge."
        frame = meant  # "Keep the fridge closed.": a goal; "Close them.": each of two
        frame = ended_task(frame, self.executive.stack)  # "The cleaning is finished."
        if isinstance(frame, CorrectionFrame):
            frame = self.instead.marked(frame, back)  # "Wrong one.", "... instead of ..."
        if unanswerable(frame, plain):  # "What is the meaning of ...?"
            return self._unanswered(plain)
        self.clarifying = None
        if self.pending == "help" and not isinstance(frame, FactFrame | QuestionFrame | StopFrame):
            self.emit("error", self.mindful.help_hint())  # where is it, or "I don't know"?
            return self._repeat_question()
        if isinstance(frame, GoalFrame):
            frame = self.adding.marked(frame, stripped)  # "..., too."
        if not isinstance(frame, DoneFrame | StopFrame):
            self.executive.given_up = []  # "You are done." takes it up only right after
        self.corrector.heard(frame, self.pending)
        self._dispatch(frame, {})
        return None

    def _confirm(self, text: str) -> bool:
        """Take the answer to "Do you mean discard?"; False if it is not yes or no."""
        c = self.confirming
        assert c is not None
        self.confirming = None
        answer = yes_or_no(text)
        if answer is None and teaches(text):  # a goal or a step of the new task: not that one
            self._run(c.offer.new, quiet=True)
        if answer is None:
            return False
        if answer:
            kept = self.executive.knowledge.add_synonym(c.offer.word, c.offer.task)
            key = "synonym_kept" if kept is Kept.SAVED else "synonym_for_now"
            self.emit("message", messages.say(key, **offer_words(c.offer)))
        command = c.offer.meant if answer else c.offer.new
        if self._run(command, quiet=bool(c.rest)) and c.rest:
            self._hear_steps(c.rest, {})
        return True

    def _again(self, frame: AgainFrame) -> None:
        """The last command again, as it was or on another thing (repeating.py)."""
        again = repeated(frame, self.last, self.interpreter, self.executive)
        if isinstance(again, str):
            self.emit("error", again)
            return self._repeat_question()
        self._run(again, quiet=False)
        return None

    def _clarify(self, text: str) -> bool:
        """Take the answer to "Which one do you mean?"; False if it is not an answer."""
        c = self.clarifying
        assert c is not None
        try:
            np = parse_noun_phrase(text)
        except ParseFailure:
            return False
        world = self.executive.world
        g = self.interpreter.ground_among(np, self.executive.beliefs, c.candidates)
        if not isinstance(g, Grounded):
            options = messages.alternatives(
                distinguishing(c.candidates, world.entities, self.interpreter.affordances)
            )
            self.emit("question", messages.say("still_which", options=options))
            return True
        self.clarifying = None
        self.interpreter.referents.choices = c.candidates  # for "the other one" later
        overrides = {**c.overrides, c.phrase: g.entity}
        if c.rest and isinstance(c.frame, CommandFrame):
            self._hear_steps((c.frame, *c.rest), overrides)
        else:
            self._dispatch(c.frame, overrides)
        return True

    # -- what the sentence means ------------------------------------------------------------

    def _dispatch(self, frame: Frame, overrides: Overrides) -> None:
        executive = self.executive
        overrides = {**self.mindful.remembered(frame), **overrides}  # "the starting location"
        if isinstance(frame, AgainFrame):
            self._again(frame)
        elif isinstance(frame, SynonymFrame):
            self.emit(*self.teller.synonym(frame.word, frame.task))
            self._repeat_question()
        elif isinstance(frame, QuestionFrame):
            text, answered = self.answerer.answer(frame, self.pending, overrides)
            self.adding.asked = True  # changes nothing: a goal said next is still "right after"
            self.emit("message" if answered else "error", text)
            self._repeat_question()
        elif isinstance(frame, StepsFrame):
            self._hear_steps(frame.steps, overrides)
        elif isinstance(frame, StopFrame):
            self._stop()
        elif isinstance(frame, DoneFrame) and not executive.taken_up():
            if executive.end_watch() is not None:  # the kept goal, or a wait
                return self._ask(executive.done())
            self.emit("message", messages.say("no_task", **self.lexicon.examples))
        elif (lasting := self.lasting.hear(frame, overrides)) is not None:  # time, triggers
            if isinstance(lasting, tuple):
                self.emit(*lasting)
                return self._repeat_question()
            self._structure(frame, lasting, overrides)
        elif isinstance(frame, DoneFrame):
            self._ask(executive.done())
        elif isinstance(frame, GoalFrame):
            self._hear_goal(frame, overrides)
        elif isinstance(frame, RegoalFrame):  # "Stop, the goal is ...": a learned task's
            regoaled = self.reviser.regoal(frame, self.teller.impossible)
            if regoaled is None:
                return self._hear_goal(frame.goal, overrides)  # a task taught now: its goal
            self.emit(*regoaled)
            self._ask(executive.advance() if regoaled[0] != "error" else None)
        elif isinstance(frame, CorrectionFrame):
            self._correct(frame)
        elif isinstance(frame, ForgetFrame):
            self.emit(*self.teller.forget(frame.task, frame.text))
        elif isinstance(frame, EditFrame):
            self.emit(*self.reviser.edit(frame))
        elif isinstance(frame, UndoChangeFrame):
            self.emit(*self.reviser.undo(frame))
        elif isinstance(frame, ReteachFrame):
            said, command = self.reviser.reteach(frame)
            self.emit(*said)
            if command is not None:
                self._run(command, quiet=False)
        elif isinstance(frame, ConditionFrame):
            self._structure(frame, self.structures.condition(frame, overrides), overrides)
        elif isinstance(frame, LoopFrame):
            self._structure(frame, self.structures.loop(frame, overrides), overrides)
        elif isinstance(frame, RepeatFrame):  # "Repeat.": also in a step's sub-lesson
            error, asked = loop_ends.repeat(executive)
            if error:
                self.emit("error", error)
                return self._repeat_question()
            self._ask(asked)
        elif isinstance(frame, FactFrame):
            self._hear_fact(frame, overrides)
        elif isinstance(frame, CommandFrame):
            self._hear_command(frame, overrides)
        return None

    def _structure(self, frame: Frame, outcome: Outcome, overrides: Overrides) -> None:
        """Say what came of a step, goal or loop with a condition."""
        if isinstance(outcome, Asked):
            if outcome.question == "refused":
                return self._repeat_question()
            return self._ask(outcome.question)
        if isinstance(outcome, Offer):  # a new word in a structure: taken as a new task
            return self._structure(frame, Asked(self.executive.instruct(outcome.new)), overrides)
        return self._problem(outcome, frame, overrides)

    def _stop(self) -> None:
        if not self.executive.stack:
            self.executive.end_watch(say=False)  # "Stop." ends a kept goal, or a wait
        top = self.executive.stop()  # with no task, a command may be looking for something
        looking = self.last.call if self.pending == "help" and self.last is not None else None
        call, self.pending = top.call if top is not None else looking, None
        if call is None:
            return self.emit("message", messages.say("no_task", **self.lexicon.examples))
        phrase = self.executive.task_words(top) if top is not None else self.phrasing.phrase(call)
        lesson = "stopped_lesson" if self.executive.given_up else "stopped"
        self.emit("message", messages.say(lesson, phrase=phrase))

    def _hear_goal(self, frame: GoalFrame, overrides: Overrides) -> None:
        heard = self.adding.hear(frame, overrides)
        if isinstance(heard, Problem | Which):
            return self._problem(heard, frame, overrides)
        self._said(heard)
        return None

    def _said(self, heard: Heard) -> None:
        for kind, text in heard.said:
            self.emit(kind, text)
        if not heard.said or heard.said[-1][0] != "question":
            self._ask(heard.question)

    def _hear_fact(self, frame: FactFrame, overrides: Overrides) -> None:
        """ "The milk is in the fridge.": "Ok." or what is seen; a waiting task goes on."""
        heard = self.teller.tell(frame, overrides)
        if isinstance(heard, Problem | Which):
            return self._problem(heard, frame, overrides)
        self.emit(*heard.said)
        if heard.contrary and self.pending == "goal":  # "The fridge isn't open.", to be so
            self.emit("message", messages.say("as_goal"))
            return self._hear_goal(GoalFrame(frame.text, frame.clauses), overrides)
        if heard.taken and self.pending == "help":  # told where the thing it looks for is
            return self._ask(self.executive.helped(True))
        if self.executive.stack and heard.taken:
            return self._ask(self.executive.advance())
        return self._repeat_question()

    def _hear_steps(self, steps: Sequence[CommandFrame], overrides: Overrides) -> None:
        """Each command of the sentence in order, as if said alone; only the last one's
        question is asked. A step that cannot be taken ends the sentence there."""
        for i, step in enumerate(steps):
            rest, told = tuple(steps[i + 1 :]), overrides if i == 0 else {}
            also = bool(rest) and rest[0].also
            meant = self.interpreter.command(step, self.executive.beliefs, told) if also else None
            if isinstance(meant, Command) and meant.kind == "new":
                self.emit("message", messages.say("rest_after_lesson", steps=said_all(rest)))
                self._hear_command(step, told)  # "Bring the soda and the mug to ...": the mug
                # is not a subtask of the soda's lesson
                return
            if not self._hear_command(step, told, rest, quiet=bool(rest)):
                if rest and self.clarifying is None and self.confirming is None:
                    self.emit("message", messages.say("rest_not_done", steps=said_all(rest)))
                return

    def _hear_command(
        self,
        frame: CommandFrame,
        overrides: Overrides,
        rest: tuple[CommandFrame, ...] = (),
        quiet: bool = False,
    ) -> bool:
        """Do one command; False if it could not be taken (the reason or a question said).
        `quiet` leaves the question that follows unasked (a step follows in the sentence)."""
        self.executive.unsee()  # an instruction is new knowledge
        control = self.lasting.control(frame)  # "Interrupt the tour.", "Continue the tour."
        if control is not None:
            kind, said, parked = control
            self.emit(kind, said)
            self._ask(self.executive.resume(parked) if parked else None)
            return kind != "error"
        over_set = self.mindful.command(frame, overrides)
        over_set = over_set or self.lasting.lasting_for(frame, overrides)
        over_set = over_set or self.structures.quantified(frame, overrides)
        if over_set is not None:
            self._structure(frame, over_set, overrides)
            return isinstance(over_set, Asked) and over_set.question != "refused"
        command = self.interpreter.command(frame, self.executive.beliefs, overrides)
        if isinstance(command, Problem | Which):
            self._problem(command, frame, overrides, rest)
            return False
        if isinstance(command, Command) and (back := self.instead.put_back(frame, command)):
            self._correct(back)  # "Put it back.": the last step taken back
            return not back.refused
        if isinstance(command, Offer):
            self.confirming = Confirmation(command, rest)
            self.emit("question", messages.say("do_you_mean", **offer_words(command)))
            return False
        return self._run(command, quiet)

    def _run(self, command: Command, quiet: bool) -> bool:
        """Hand a command to the executive; False if it could not start."""
        command = self.reviser.fresh(command)  # the first lesson of a task taught anew
        self.teller.hinted(self.interpreter.hints)  # "from the fridge": look there first
        self.interpreter.note(command.call)
        self.last = command
        asked = self.executive.instruct(command)
        if asked == "refused":
            self._repeat_question()
            return False
        if quiet:
            self.pending = asked
        else:
            self._ask(asked)
        return True
