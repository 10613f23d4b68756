"""Hearing what lasts and what is timed: "At 8:15, move the mug onto the table.", "After
five minutes, ...", "Observe David for ten minutes.", "Whenever you see the soda, pick it
up.", "Stop watching for David.", "Interrupt the tour." / "Continue the tour.", kept goals
said outside any task ("Never leave the fridge open."), and the clock's `!` lines ("! It is
9:00.", "! Ten minutes pass."). The words are read here; the executive's watching half
(watching.py) keeps them."""

from __future__ import annotations

from dataclasses import replace

from teachable.errors import ParseFailure
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.conditions import Reading, read_condition
from teachable.language.english import english, seconds_in, seconds_of
from teachable.language.frames import (
    ClockFrame,
    CommandFrame,
    Frame,
    GoalFrame,
    LoopFrame,
    NounPhrase,
    Number,
    TimedFrame,
    TriggerFrame,
    UnwatchFrame,
)
from teachable.language.grounding import Grounded
from teachable.language.interpret import Command, Interpreter, Overrides, Problem
from teachable.language.parser import parse
from teachable.language.requests import plain_request
from teachable.learning.variables import general_call
from teachable.structure import Asked, Outcome, Structures
from teachable.tasks import shaping
from teachable.tasks.tcn import Condition
from teachable.telling import CHANGE
from teachable.watching import Parked, Trigger
from teachable.world.clock import duration_text, time_text

PRONOUNS = ("it", "them", "him", "her", "there")
Said = tuple[str, str]


class Lasting:
    def __init__(
        self, executive: Executive, interpreter: Interpreter, structures: Structures
    ) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.structures = structures

    def hear(self, frame: Frame, overrides: Overrides) -> Outcome | Said | None:
        """What comes of a sentence of time or triggers: an outcome for the dialog to say,
        or words to say; None for any other sentence."""
        if isinstance(frame, TimedFrame):
            return self.timed(frame, overrides)
        if isinstance(frame, TriggerFrame):
            out = self.trigger(frame, overrides)
            return ("message", out) if isinstance(out, str) else out
        if isinstance(frame, UnwatchFrame):
            return "message", self.unwatch(frame, overrides)
        if isinstance(frame, ClockFrame):
            return self.clock(frame, change=False)
        if isinstance(frame, LoopFrame) and frame.clock >= 0:
            return self.until_time(frame, overrides)
        return None

    def timed(self, frame: TimedFrame, overrides: Overrides) -> Outcome:
        """ "At 8:15, ..." and "After five minutes, ...": a step (or steps) the agent waits
        for; in a task being taught, the wait is part of it."""
        if frame.after is not None:
            seconds = _seconds(frame.after)
            if isinstance(seconds, Problem):
                return seconds
            when = Condition(after=seconds, wait=True)
        else:
            when = Condition(clock=frame.at, wait=True)
        if isinstance(frame.body, CommandFrame):
            command = self.interpreter.command(frame.body, self.executive.beliefs, overrides)
            if not isinstance(command, Command):
                return command
            self.interpreter.note(command.call)
            return Asked(self.executive.instruct(command, when=when))
        return self.structures.block(frame.body, when, Reading(), overrides)

    def lasting_for(self, frame: CommandFrame, overrides: Overrides) -> Outcome | None:
        """ "Observe David for ten minutes.": the command again and again for that long (a
        loop on the clock); None when the last argument is no such time, or when the
        command takes it (wait takes a time)."""
        last = frame.args[-1] if frame.args else None
        if last is not None and not last.role and isinstance(last.value, Number):
            if not isinstance(_seconds(last.value), int):
                return None  # "Drive forward 2 meters."
            timed = replace(frame, args=(*frame.args[:-1], replace(last, role="for")))
            meant = self.interpreter.command(timed, self.executive.beliefs, overrides)
            if isinstance(meant, Command) and meant.kind == "primitive":
                return Asked(self.executive.instruct(meant))  # "Wait 5 minutes."
        if last is None or last.role != "for":
            return None
        value = last.value
        if isinstance(value, NounPhrase):  # "for an hour"
            seconds: int | Problem | None = seconds_in(
                value.determiner, (*value.modifiers, value.head)
            )
        else:
            seconds = _seconds(value) if isinstance(value, Number) else None
        if not isinstance(seconds, int):
            return None
        whole = self.interpreter.command(frame, self.executive.beliefs, overrides)
        if isinstance(whole, Command) and whole.kind == "primitive":
            return None  # "Wait for two minutes."
        body = replace(frame, args=frame.args[:-1])
        command = self.interpreter.command(body, self.executive.beliefs, overrides)
        if not isinstance(command, Command):
            return command
        self.interpreter.note(command.call)
        repeat = Condition(after=seconds, negated=True)
        return Asked(self.executive.instruct(command, repeat=repeat))

    def until_time(self, frame: LoopFrame, overrides: Overrides) -> Outcome:
        """ "Wait until 9:00.", "Patrol until 5 pm.", "Repeat the following tasks until
        9:00.": the loop ends once the time has come."""
        repeat = Condition(clock=frame.clock, negated=True)
        if not isinstance(frame.body, CommandFrame):  # its steps are said next
            shaping.begin_loop(self.executive.task_at_hand(), repeat)
            return Asked(self.executive.advance())
        command = self.interpreter.command(frame.body, self.executive.beliefs, overrides)
        if not isinstance(command, Command):
            return command
        self.interpreter.note(command.call)
        return Asked(self.executive.instruct(command, repeat=repeat))

    def trigger(self, frame: TriggerFrame, overrides: Overrides) -> Outcome | str:
        """ "Whenever you see the soda, pick it up.": a rule for the rest of the session;
        what it says once it is kept."""
        ex = self.executive
        read = read_condition(self.interpreter, frame.clauses, ex.beliefs, overrides)
        if not isinstance(read, Reading):
            return read
        if not isinstance(frame.body, CommandFrame):
            return Problem(messages.say("trigger_steps"))
        told = {**overrides, **self.structures.standing(frame.body, read)}
        command = self.interpreter.command(frame.body, ex.beliefs, told)
        if not isinstance(command, Command):
            return command
        if command.kind == "new":
            return Problem(messages.say("trigger_new", verb=frame.body.verb))
        call = general_call(command.call, read.witness)
        things = {a for lit in read.literals for a in lit.atom.args if not a.startswith("?")}
        words = {np.head for c in frame.clauses for np in (c.subject, c.object) if np}
        ex.watch(Trigger(Condition(read.literals), call, frame.text, frozenset(things | words)))
        return messages.say("watching", rule=frame.text)

    def unwatch(self, frame: UnwatchFrame, overrides: Overrides) -> str:
        ex = self.executive
        if frame.thing is None:  # "Stop watching."
            ended = len(ex.triggers)
            ex.triggers = []
            return messages.say("unwatched_all" if ended else "not_watching", what="anything")
        g = self.interpreter.ground(frame.thing, ex.beliefs, overrides)
        thing = g.entity if isinstance(g, Grounded) else frame.thing.head
        ended = ex.unwatch(thing) or ex.unwatch(frame.thing.head)
        if not ended:
            return messages.say("not_watching", what=frame.thing.text)
        return messages.say("unwatched", what=frame.thing.text)

    def clock(self, frame: ClockFrame, change: bool) -> tuple[str, str]:
        """A `!` line that moves the clock; said to the robot, the time its clock says."""
        clock = self.executive.simulator.clock
        if not change:
            return "message", messages.say("clock_is", time=time_text(clock.now))
        if frame.passes is not None:
            seconds = _seconds(frame.passes)
            if isinstance(seconds, Problem):
                return "error", seconds.text
            clock.wait(seconds)
            said = duration_text(seconds)
        else:
            clock.set(frame.at)
            said = ""
        passed = f" by {said}" if said else ""
        return "world", messages.say("clock_moved", passed=passed, time=time_text(clock.now))

    def clock_line(self, text: str) -> tuple[str, str] | None:
        """A `!` line about the clock, done; None for any other `!` line."""
        try:
            frame = parse(plain_request(text.strip()[len(CHANGE) :].strip()))
        except ParseFailure:
            return None
        return self.clock(frame, change=True) if isinstance(frame, ClockFrame) else None

    def control(self, frame: CommandFrame) -> tuple[str, str, Parked | None] | None:
        """ "Interrupt the tour." / "Continue the tour.": what to say, and the task to go on
        with; None if the verb is neither (english.toml, [lasting])."""
        words = english().lasting
        verb = frame.verb_phrase
        if verb not in words["interrupt"] | words["resume"] or len(frame.args) > 1:
            return None
        if not frame.args and any(verb in v.words for v in self.interpreter.lexicon.verbs):
            return None  # "Pause." alone is the domain's wait
        name = ""
        if frame.args:
            value = frame.args[0].value
            if not isinstance(value, NounPhrase) or value.determiner not in (None, "the", "your"):
                return None
            name = value.head if value.head not in (*PRONOUNS, "task", "that", "this") else ""
        ex = self.executive
        if verb in words["interrupt"]:
            run = ex.interrupt(name)
            if run is None:
                return "error", messages.say("not_doing", what=name or "anything"), None
            said = messages.say("interrupted", task=ex.task_words(run))
            return "message", said, None
        parked = ex.unpark("interrupted", name) or (ex.unpark(None, name) if name else None)
        if parked is None:
            return "error", messages.say("nothing_parked", what=name or "a task"), None
        said = messages.say("resumed", task=ex.task_words(parked.task))
        return "message", said, parked

    def kept_outside(self, frame: GoalFrame) -> bool:
        """A kept goal said with no task at hand ("Never leave the fridge open."): kept by a
        task of its own, for the session (not learned)."""
        ex = self.executive
        if ex.stack or not frame.keep:
            return False
        ex.stack.append(shaping.anonymous(ex.domain, ex.beliefs))
        return True


def _seconds(number: Number) -> int | Problem:
    seconds = seconds_of(number.value, number.unit)
    if seconds is None:
        return Problem(messages.say("no_duration", what=f"{number.value:g} {number.unit or ''}"))
    return seconds
