"""Goals that last: what the executive keeps an eye on between the instructor's lines.

- A kept goal ("the soda is always in the fridge"), once it holds, parks its task: the
  agent watches, and each time the world breaks the goal the task runs again and restores
  it, until "You are done." or its until-clause.
- A loop whose pass changed nothing ("Monitor the door until the meeting is finished.")
  waits for the world; one on the clock ("for ten minutes", "until 9:00") waits it out.
- A trigger ("Whenever you see the soda, pick it up.") fires once for each thing that comes
  to fit it, interrupting the task at hand, which then goes on.
- "Interrupt the tour." parks a task until "Continue the tour.".

`Watching` is the half of the `Executive` (executive.py) that does this; the simulated clock
is the world's (world/clock.py)."""

from __future__ import annotations

import abc
import typing
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from teachable.acting import Emit, Question
from teachable.finding import Finder
from teachable.language import messages
from teachable.language.saying import Saying
from teachable.reasoning.match import match
from teachable.tasks import shaping
from teachable.tasks.graph import loops_around
from teachable.tasks.run import TaskRun
from teachable.tasks.tcn import Condition, Subgoal
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall
from teachable.world.changes import exclusive
from teachable.world.clock import time_text
from teachable.world.simulator import Simulator

Reason = typing.Literal["keep", "world", "interrupted"]  # why runs are parked
Standing = Reason | typing.Literal["trigger"]  # what lasts beyond the task at hand


@dataclass
class Parked:
    """Runs of the task stack set aside: a kept goal that holds, a loop waiting for the
    world, or a task the instructor interrupted. `beliefs` and `now` are when it parked."""

    runs: list[TaskRun]
    reason: Reason
    beliefs: State
    now: int

    @property
    def task(self) -> TaskRun:
        """The outermost task of the runs: what the instructor names it by."""
        named = [r for r in self.runs if not r.anonymous]
        return named[0] if named else self.runs[0]


@dataclass
class Trigger:
    """ "Whenever <condition>, <command>.": the call is over the condition's variables."""

    condition: Condition
    call: TaskCall
    text: str
    things: frozenset[str]  # what it watches for, by name ("Stop watching for David.")
    fired: set[tuple[str, ...]] = field(default_factory=set)  # those that fit now


class Watching(abc.ABC):
    """Parked runs, triggers and the clock; the executive's state it works on is declared."""

    domain: str
    simulator: Simulator
    saying: Saying
    emit: Emit
    beliefs: State
    stack: list[TaskRun]
    parked: list[Parked]
    triggers: list[Trigger]
    finder: Finder
    floor: int  # runs below it are not the advance's own: a woken run parks only its own
    slot: int | None  # where the runs being woken were parked: they go back there

    @abc.abstractmethod
    def perceive(self) -> State:
        """Look at the world."""

    @abc.abstractmethod
    def learn_so_far(self, run: TaskRun) -> None:
        """Learn from the run as it is, and keep the lesson; the run goes on."""

    @abc.abstractmethod
    def advance(self, floor: int = 0) -> Question | None:
        """Work on the stack above `floor` until it needs the instructor."""

    @abc.abstractmethod
    def go_see(self, literals: Sequence[Literal]) -> None:
        """Go and see what the literals say, each move its own action, reported."""

    @property
    def now(self) -> int:
        return self.simulator.clock.now

    # -- the clock ----------------------------------------------------------------------------

    def wait_until(self, due: int) -> None:
        """Wait for the time to come ("At 8:15, ..."): the simulated clock moves on."""
        if due > self.now:
            self.emit("message", messages.say("waiting", time=time_text(due)), None)
            self.simulator.clock.wait(due - self.now)
            self.perceive()

    def _waits(self, run: TaskRun, node: Subgoal) -> None:
        """A node the agent waits for, reached: wait until its time has come."""
        if node.when is not None and node.when.wait and node.when.timed:
            self.wait_until(run.due(node, self.now))

    def _idle(self, run: TaskRun, head: Subgoal, beliefs: State) -> bool:
        """A loop's head reached again after a pass that changed nothing the agent believes:
        on the clock it waits until the loop's time is up (False: test it now); else the
        task waits for the world to change (True: parked)."""
        when = head.when
        if when is None or when.times or when.each or when.equals:
            return False
        before = run.heads.get(head.id)
        run.heads[head.id] = beliefs
        if before != beliefs:
            return False
        if when.timed:
            self.wait_until(run.due(head, self.now))
            return False
        literals = _literals(run, head)  # of the run's arguments: "the table is clear"
        said = self.saying.condition(replace(when, literals=tuple(literals))) if literals else ""
        unseen = self.finder.out_of_view(literals, beliefs)  # "in the hallway", unseen
        key = "waiting_unseen" if unseen else "waiting_for"
        self.emit("message", messages.say(key, condition=said), None)
        self.park("world")
        return True

    # -- parking ------------------------------------------------------------------------------

    def park(self, reason: Reason) -> None:
        """Set aside the runs of this advance (all of the stack above the floor); runs woken
        from their place go back to it, so the order is the order they were first set aside."""
        runs = self.stack[self.floor :]
        del self.stack[self.floor :]
        if runs:
            at = len(self.parked) if self.slot is None else min(self.slot, len(self.parked))
            self.parked.insert(at, Parked(runs, reason, self.beliefs, self.now))
            self.slot = None

    def kept(self, parked: Parked) -> tuple[Literal, ...]:
        """The goal a parked group keeps (none for a wait or a task set aside)."""
        top = parked.runs[-1]
        node = top.current()
        if parked.reason != "keep" or node is None or not node.keep:
            return ()
        return tuple(lit.substitute(top.binding) for lit in node.atoms)

    def task_words(self, run: TaskRun) -> str:
        """A run in words: its command; a task of its own by what it keeps or does."""
        if not run.anonymous:
            return self.saying.phrasing.phrase(run.call)
        kept = [lit.substitute(run.binding) for n in run.subgoals() if n.keep for lit in n.atoms]
        if kept:
            return messages.say("keep_that", goal=self.saying.clauses(kept))
        steps = [self.saying.phrasing.phrase(n.perform) for n in run.subgoals() if n.perform]
        return messages.alternatives(steps, "and") if steps else messages.say("doing_steps")

    def keeping(self, run: TaskRun, node: Subgoal) -> None:
        """A kept goal holds: watch it. Said once, when it first holds."""
        if not run.keeping:
            goal = self.saying.clauses([lit.substitute(run.binding) for lit in node.atoms])
            self.emit("message", messages.say("keeping", goal=goal), None)
            if run.open and not run.anonymous:  # taught: learned now, kept after a restart
                self.learn_so_far(run)
            atoms = tuple(lit.substitute(run.binding) for lit in node.atoms)
            for old in [p for p in self.parked if exclusive(self.kept(p), atoms)]:
                self.parked.remove(old)  # the newer goal stands; both can't hold at once
                said = self.saying.clauses(self.kept(old))
                self.emit("message", messages.say("keep_replaced", old=said), None)
        run.keeping = True
        self.park("keep")

    def wake(self, happened: bool = False) -> Question | None:
        """After each line the instructor says: fire the triggers that now fit, and go on
        with each parked run the world (or the clock) has changed for. When something
        `happened` in the world, it first goes to see what a wait is for where it cannot
        see it from here ("until David is in the hallway")."""
        if not self.triggers and not any(p.reason != "interrupted" for p in self.parked):
            return None
        self.perceive()
        for parked in self.parked if happened else ():
            node = parked.runs[-1].current()
            if parked.reason == "world" and node is not None:
                unseen = self.finder.out_of_view(_literals(parked.runs[-1], node), self.beliefs)
                if unseen:
                    self.go_see(unseen)
        self.floor = len(self.stack)
        question: Question | None = None
        if self._fire():
            question = self.advance(self.floor)
        for _ in range(3):  # again while restoring one kept goal broke another
            woke = False
            for parked in list(self.parked):
                if question is not None or parked.reason == "interrupted":
                    continue
                if parked.beliefs == self.beliefs and parked.now == self.now:
                    continue
                self.slot, woke = self.parked.index(parked), True
                self.parked.remove(parked)
                goal = self.kept(parked)
                if goal and not all(lit.holds(self.beliefs) for lit in goal):
                    said = self.saying.clauses(goal)
                    self.emit("message", messages.say("restoring", goal=said), None)
                self._resume(self._loop_over(parked))
                question = self.advance(self.floor)
                self.slot = None
            if not woke or question is not None:
                break
        self.floor = 0
        return question

    def _loop_over(self, parked: Parked) -> Parked:
        """A loop around the parked work whose condition now ends it ("Keep the mug in the
        fridge until David arrives."): the work inside it is given up, and the task that
        has the loop goes on after it."""
        for depth, run in enumerate(parked.runs[:-1]):
            nodes = run.subgoals()
            taught = [i for i, n in enumerate(nodes) if n.id in run.loops]  # not closed yet
            for at in loops_around(nodes, run.index) + taught[::-1]:
                if not run.passes(nodes[at], self.beliefs, self.now):
                    if nodes[at].id in run.loops:
                        shaping.end_loop(run)  # its body is the step said with it
                    run.index, run.entered = at, None
                    run.go(run.subgoals()[at].otherwise)
                    return replace(parked, runs=parked.runs[: depth + 1])
        return parked

    def _resume(self, parked: Parked) -> None:
        top = parked.runs[-1]
        top.entered = None  # its condition is tested again: "until the meeting is finished"
        top.seen.clear()
        self.stack.extend(parked.runs)

    def unpark(self, reason: Reason | None = None, name: str = "") -> Parked | None:
        """The parked runs the instructor means: the last parked (for `reason`), or the one
        whose task is called `name` ("Continue the tour.")."""
        for parked in reversed(self.parked):
            if reason is not None and (parked.reason == "interrupted") != (reason == "interrupted"):
                continue
            if name and name not in _names(parked.task):
                continue
            self.parked.remove(parked)
            return parked
        return None

    def end_watch(self, say: bool = True) -> Parked | None:
        """ "You are done." or "Stop." with no task at hand: the last kept goal or wait set
        aside ends (said which), back on the stack for the executive to finish or stop."""
        parked = self.unpark("keep")
        if parked is not None:
            if say:
                said = messages.say("watch_ended", task=self.task_words(parked.task))
                self.emit("message", said, None)
            self.stack.extend(parked.runs)
        return parked

    def resume(self, parked: Parked) -> Question | None:
        self._resume(parked)
        return self.advance()

    def interrupt(self, name: str) -> TaskRun | None:
        """ "Interrupt the tour.": the tour (running, waiting or kept) is parked until it is
        continued; None if no such task is at hand."""
        at = next((i for i, r in enumerate(self.stack) if name in _names(r)), None)
        if not name and self.stack:
            at = 0
        if at is not None:
            runs = self.stack[at:]
            del self.stack[at:]
            self.parked.append(Parked(runs, "interrupted", self.beliefs, self.now))
            return runs[0]
        parked = self.unpark(None, name)
        if parked is None:
            return None
        parked.reason = "interrupted"
        self.parked.append(parked)
        return parked.task

    # -- triggers -----------------------------------------------------------------------------

    def watch(self, trigger: Trigger) -> None:
        """A new standing rule; what fits it now has been seen already, and fires only
        when it comes to fit again."""
        trigger.fired = self._fitting(trigger)
        self.triggers.append(trigger)

    def unwatch(self, thing: str) -> int:
        """ "Stop watching for David.": how many rules about it end."""
        before = len(self.triggers)
        self.triggers = [t for t in self.triggers if thing not in t.things]
        return before - len(self.triggers)

    def _fitting(self, trigger: Trigger) -> set[tuple[str, ...]]:
        variables = trigger.condition.variables()
        found = match(trigger.condition.literals, self.beliefs, {})
        return {tuple(f[v] for v in variables) for f in found}

    def _fire(self) -> bool:
        """Start the response of each trigger for each thing that newly fits it (once per
        occurrence: a thing that stops fitting may fire again later)."""
        fired = False
        for trigger in self.triggers:
            now = self._fitting(trigger)
            new, trigger.fired = sorted(now - trigger.fired), now
            for values in new:
                binding = dict(zip(trigger.condition.variables(), values, strict=True))
                run = shaping.anonymous(self.domain, self.beliefs)
                shaping.teach(run, Subgoal(perform=trigger.call.substitute(binding)), True)
                run.open, run.reflex = False, True
                self.emit("message", messages.say("fired", rule=trigger.text), None)
                self.stack.append(run)
                fired = True
        return fired


def _names(run: TaskRun) -> set[str]:
    """What a task run may be called by: its name, and the word of a concept it takes
    ("the tour" of "lead a tour")."""
    words = {run.tcn.name, *(a.value for a in run.call.args if a.kind == "concept")}
    return {w for w in words if w}


def _literals(run: TaskRun, node: Subgoal) -> list[Literal]:
    """The literals of the node's condition, of the run's arguments."""
    when = node.when
    return [lit.substitute(run.binding) for lit in when.literals] if when is not None else []
