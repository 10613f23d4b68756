"""Hearing a goal: of the task at hand, as the paper has it; and when no task is being
taught, one more goal of the task just taught, or a goal for its own sake.

Goals are often said one at a time ("The goal is that the soda is in the garbage." ...
"Another goal is that the mug is in the fridge."), and the first may already end the
lesson. A goal said right after a lesson with "also", "another" or "too" is one more goal
of the task just taught: the task runs on to reach it and is learned again with every goal
it was given. Said without such a word, the agent asks whether it is. Any other goal said
with no task at hand is reached by search, in a task of its own that is not learned."""

from __future__ import annotations

from dataclasses import dataclass

from teachable.acting import Question
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.frames import GoalFrame
from teachable.language.interpret import Goal, Interpreter, Overrides, Problem, Which
from teachable.language.requests import adds
from teachable.language.utterance import yes_or_no
from teachable.lasting import Lasting
from teachable.tasks import shaping
from teachable.tasks.run import TaskRun
from teachable.telling import Teller

Said = tuple[tuple[str, str], ...]  # (kind, text) of each thing said


@dataclass(frozen=True, slots=True)
class Heard:
    """What came of a goal: what to say, then the question to ask (None: nothing waits)."""

    said: Said = ()
    question: Question | None = None


@dataclass(frozen=True, slots=True)
class MoreGoal:
    """The open question "Is that one more goal of prepare?" and the goal it is about."""

    run: TaskRun
    goal: Goal


class Adding:
    """The goals the instructor says, with the lesson that ended last."""

    def __init__(
        self, executive: Executive, interpreter: Interpreter, teller: Teller, lasting: Lasting
    ) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.teller = teller
        self.lasting = lasting
        self.taught: TaskRun | None = None  # the lesson the sentence before ended
        self.asking: MoreGoal | None = None
        self.asked = False  # the sentence changed nothing: a question, friendly words
        self._seen: TaskRun | None = None

    def heard(self, waiting: bool) -> None:
        """After each sentence: the lesson it ended, if any ("right after" a lesson); kept
        while a question about the sentence waits (`waiting`: "Which one do you mean?"), and
        over a question to the robot or friendly words, which change nothing ("What is the
        goal of prepare?", "Thanks.")."""
        if waiting or self.asked:
            self.asked = False
            return
        finished = self.executive.finished
        ended = finished is not None and finished is not self._seen and finished.lesson
        self.taught = finished if ended and not self.executive.stack else None
        self._seen = finished

    @staticmethod
    def marked(frame: GoalFrame, said: str) -> GoalFrame:
        """The goal frame, marked as one more goal when the sentence said so with a word that
        is taken off before parsing ("Also, ...", "... too.")."""
        if frame.more or not adds(said):
            return frame
        return GoalFrame(frame.text, frame.clauses, frame.only, frame.turn, more=True)

    def hear(self, frame: GoalFrame, overrides: Overrides) -> Heard | Problem | Which:
        ex = self.executive
        finished = ex.finished
        if not ex.stack and frame.turn and finished is not None:
            ex.stack.append(shaping.reopened(finished))  # "The next goal is ...": its next goal
        self.lasting.kept_outside(frame)  # "Never leave the fridge open.": a task of its own
        goal = self.interpreter.goal(frame, ex.beliefs, overrides)
        if isinstance(goal, Problem | Which):
            return goal
        why = self.teller.impossible(goal.literals)  # "the package is in the table"
        if why is not None:
            return Problem(why)
        self.interpreter.note_entities(goal.phrases)
        run = ex.stack[-1] if ex.stack else None
        if run is not None and frame.more and run.tcn.goal and not run.tcn.subgoals:
            static = ex.world.static_state() | ex.working_memory.known  # "Another goal is ..."
            shaping.extended(run, goal.literals, goal.phrases, static, ex.categories)
            return Heard((), ex.advance())  # the whole goal said before, and this one
        if run is not None:
            return Heard((), ex.set_goal(goal, whole=not frame.turn, keep=frame.keep))
        taught = self.taught
        if taught is not None and frame.more:
            return self._extend(taught, goal)
        if taught is not None:
            self.asking = MoreGoal(taught, goal)
            return Heard((("question", self.question()),))
        return self._alone(goal)

    def answer(self, text: str) -> Heard | None:
        """The answer to "Is that one more goal of ...?"; None if it is none (the question
        is dropped, and the sentence heard as itself)."""
        asking, self.asking = self.asking, None
        assert asking is not None
        answer = yes_or_no(text)
        if answer is None:
            return None
        return self._extend(asking.run, asking.goal) if answer else self._alone(asking.goal)

    def question(self) -> str:
        """ "Is that one more goal of ...?", asked again (after friendly words)."""
        assert self.asking is not None
        task = self.executive.task_words(self.asking.run)
        return messages.say("more_goal_or_not", task=task)

    def left_aside(self, asking: MoreGoal) -> str:
        """What became of the goal "Is that one more goal of ...?" asked about, when the
        answer was neither yes nor no: left aside, and how to have it."""
        ex = self.executive
        what = ex.saying.clauses(asking.goal.literals)
        return messages.say("more_goal_left", goal=what, task=ex.task_words(asking.run))

    def _extend(self, run: TaskRun, goal: Goal) -> Heard:
        """The task runs on to reach its new goal. When it can do nothing towards it (the
        goals can't all hold: the soda in the garbage and in the fridge), it keeps those it
        had, and says so."""
        ex = self.executive
        static = ex.world.static_state() | ex.working_memory.known
        tcn, binding, steps = run.tcn, dict(run.binding), list(run.steps)
        shaping.extended(run, goal.literals, goal.phrases, static, ex.categories)
        ex.stack.append(run)
        self.taught, self._seen = None, None  # when it ends again, it ended a lesson again
        what = ex.saying.clauses([lit.substitute(run.binding) for lit in goal.literals])
        task = ex.task_words(run)
        ex.emit("message", messages.say("more_goal", task=task, goal=what), None)
        question = ex.advance()
        if question != "next" or len(run.steps) != len(steps) or ex.stack[-1:] != [run]:
            return Heard((), question)
        ex.stack.pop()
        run.tcn, run.binding, run.steps, run.open = tcn, binding, steps, False
        self._seen = None  # it is still the task just taught
        return Heard((("error", messages.say("more_goal_not", task=task)),))

    def _alone(self, goal: Goal) -> Heard:
        """A goal of its own: reached now by search, learned by no task."""
        ex = self.executive
        if all(lit.holds(ex.beliefs) for lit in goal.literals):
            what = ex.saying.clauses(goal.literals)
            return Heard((("message", messages.say("goal_holds", goal=what)),))
        return Heard((), ex.set_goal(goal))
