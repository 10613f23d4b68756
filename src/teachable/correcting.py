"""Corrections while a task is taught: "No.", "That was wrong.", "Undo that.", "No, put it
on the table.".

Before each step, goal or structure the instructor says, the corrector keeps a checkpoint:
the task stack as it was (every run, its goal graph and its steps), what the agent believed
and the question it had asked. A correction goes back to the last checkpoint that something
happened after: the steps done since leave the runs (and so the lesson), the nodes they
added leave the goal graph, and the world is put back as it was by a plan found with the
primitives' own action models (put-down undoes pick-up, close undoes open, go-to goes back
to where the robot was), or the agent says what it cannot bring back. What was said
instead is then heard as a step of its own."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

from teachable.acting import Question
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.frames import (
    AgainFrame,
    CommandFrame,
    ConditionFrame,
    Frame,
    GoalFrame,
    LoopFrame,
    RepeatFrame,
    StepsFrame,
    StopFrame,
)
from teachable.language.referents import Referents
from teachable.language.saying import Saying
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import remove_matching
from teachable.tasks.editing import task_name
from teachable.tasks.reasons import Entry
from teachable.tasks.run import TaskRun
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import TaskCall

TAUGHT = (CommandFrame, StepsFrame, GoalFrame, ConditionFrame, LoopFrame, RepeatFrame, AgainFrame)
KEPT = 20  # checkpoints kept: so many steps can be taken back, one by one
UNSEEN = frozenset({"visible"})  # what perception alone changes: not put back
Said = tuple[str, str]


@dataclass(frozen=True, slots=True)
class Checkpoint:
    """The dialog before one instruction: the runs of the task stack (the objects, and a
    copy of each as it was), the beliefs, and the question asked."""

    said: str
    frame: Frame  # the instruction, to be said again otherwise ("No, the soda.")
    runs: tuple[TaskRun, ...]
    copies: tuple[TaskRun, ...]
    beliefs: State
    pending: Question | None
    last: Entry | None  # the journal's last subtask: what was done after it is taken back
    named: dict[str, list[str]]  # what "it", "there" referred to, for the step said again

    def unchanged(self, stack: list[TaskRun], beliefs: State, last: Entry | None) -> bool:
        """Whether nothing happened since: the same runs, nodes, steps and beliefs, and no
        subtask done (pointing at a block changes nothing else)."""
        return (
            tuple(stack) == self.runs
            and beliefs == self.beliefs
            and last is self.last
            and all(
                r.tcn == c.tcn and len(r.steps) == len(c.steps)
                for r, c in zip(self.runs, self.copies, strict=True)
            )
        )


@dataclass(frozen=True, slots=True)
class Undone:
    """What a correction came to: what to say, and the question to ask again."""

    said: tuple[Said, ...]
    pending: Question | None = None
    ok: bool = True


def copied(run: TaskRun) -> TaskRun:
    """A copy of a run whose containers are its own."""
    return replace(
        run,
        steps=list(run.steps),
        binding=dict(run.binding),
        proposals=list(run.proposals),
        seen=set(),
        loops=list(run.loops),
        closing=set(run.closing),
        counters=dict(run.counters),
        chosen={k: set(v) for k, v in run.chosen.items()},
    )


def restore(run: TaskRun, copy: TaskRun) -> None:
    """Make the run what the copy says it was."""
    again = copied(copy)  # the checkpoint's copy stays as it is, to go back to again
    for f in fields(TaskRun):
        setattr(run, f.name, getattr(again, f.name))


class Corrector:
    """Checkpoints of the dialog, and going back to them."""

    def __init__(self, executive: Executive, saying: Saying, referents: Referents) -> None:
        self.executive = executive
        self.saying = saying
        self.referents = referents
        self.checkpoints: list[Checkpoint] = []
        self.moved = False  # whether the last correction acted in the world

    def heard(self, frame: Frame, pending: Question | None) -> None:
        """An instruction is about to be heard: keep a checkpoint if it teaches a step."""
        if isinstance(frame, StopFrame):
            self.checkpoints.clear()
        if not isinstance(frame, TAUGHT):
            return
        ex = self.executive
        runs = tuple(ex.stack)
        self.checkpoints.append(
            Checkpoint(
                frame.text.strip().rstrip("."),
                frame,
                runs,
                tuple(copied(r) for r in runs),
                ex.beliefs,
                pending,
                ex.decider.journal.latest(actions_only=False),
                {k: list(v) for k, v in self.referents.last.items()},
            )
        )
        del self.checkpoints[:-KEPT]

    def latest(self) -> Checkpoint | None:
        """The checkpoint a correction would go back to: the last one something happened after."""
        ex = self.executive
        last = ex.decider.journal.latest(actions_only=False)
        changed = (
            p for p in reversed(self.checkpoints) if not p.unchanged(ex.stack, ex.beliefs, last)
        )
        return next(changed, None)

    def changed(self) -> frozenset[str]:
        """The things the step a correction would take back changed (by the models)."""
        point = self.latest()
        target = self._target(point.beliefs, point.last) if point is not None else None
        return frozenset(arg for lit in target or () for arg in lit.atom.args)

    def undo(self, instead: TaskCall | None = None) -> Undone:
        """Take back the last instruction that did something; what the step said `instead`
        will change anyway is not put back first ("I meant the conference room." after "Go to
        the copy room." goes there, not back to the kitchen first)."""
        ex = self.executive
        last = ex.decider.journal.latest(actions_only=False)
        while self.checkpoints and self.checkpoints[-1].unchanged(ex.stack, ex.beliefs, last):
            self.checkpoints.pop()
        nothing = messages.say("undo_nothing" if ex.stack else "undo_nothing_yet")  # a lesson?
        if not self.checkpoints:
            return Undone((("error", nothing),), ok=False)
        point = self.checkpoints.pop()
        if any(r not in ex.stack for r in point.runs):  # the task it was in is over
            self.checkpoints.clear()
            over = ex.finished if ex.finished in point.runs else None
            if over is None:
                return Undone((("error", nothing),), ok=False)
            task, verb = self.saying.task(over.tcn, over.binding), over.tcn.name.replace("-", " ")
            text = messages.say("undo_over", task=task, name=task_name(over.tcn), verb=verb)
            return Undone((("error", text),), ok=False)
        missing = self._put_back(point.beliefs, point.last, instead)
        ex.stack[:] = list(point.runs)
        for run, copy in zip(point.runs, point.copies, strict=True):
            restore(run, copy)
        ex.decider.plan = None  # the plan being followed, if any, is no longer
        ex.paused = None
        ex.unsee()
        if missing:
            what = self.saying.clauses(missing)
            return Undone((("error", messages.say("undo_cannot", said=point.said, what=what)),),
                          point.pending)  # fmt: skip
        key = "undone_world" if self.moved else "undone"
        return Undone((("message", messages.say(key, said=point.said)),), point.pending)

    def _target(self, before: State, last: Entry | None) -> tuple[Literal, ...] | None:
        """What the steps done since the journal's `last` changed, as it was `before`: the
        effects, by their models, of the steps the instructor named (else of every step
        done), and what was so of one thing alone (closed) and is no longer, that no longer
        hold; what perception alone changes is not put back. None when there is nothing to
        put back."""
        entries: list[Entry] = []
        for entry in reversed(self.executive.decider.journal.entries):
            if entry is last:
                break
            if not entry.task:
                entries.append(entry)
        told = [e for e in entries if e.why.how == "told"]
        primitives = ModelLibrary(self.executive.primitive_models)
        touched: set[Atom] = set()
        found: set[Atom] = set()  # what a step undid that was seen only after the checkpoint
        steps = [(e, primitives.step(e.call, e.before)) for e in entries]
        made = {a for e, st in steps if st is not None for a in st.effects_in(e.before)[0]}
        for entry, step in steps:
            if step is not None and (not told or entry in told):
                add, delete, _ = step.effects_in(entry.before)
                deleted = entry.before - remove_matching(entry.before, delete)
                touched |= add | deleted  # not found: what a step since made so, then undid
                found |= {a for a in deleted if a not in before | made and not _known(a, before)}
        now = self.executive.beliefs
        touched |= {a for a in before if len(a.args) == 1 and a not in now}  # the state of a
        back = [  # thing a step before it changed: the fridge opened to put the soda in
            Literal(a, positive=a in before or a in found)
            for a in sorted(touched)
            if a.pred not in UNSEEN and (a in before or a in found) != (a in now)
        ]
        return tuple(back) or None

    def _put_back(
        self, before: State, last: Entry | None, instead: TaskCall | None = None
    ) -> tuple[Literal, ...]:
        """Put the world back as it was `before`, by a plan with the primitives' models;
        what could not be brought back (empty when all was)."""
        ex = self.executive
        target = self._target(before, last)
        self.moved = False
        if target is not None and instead is not None:
            target = self._left_for(instead, target, before) or None
        if target is None:
            return ()
        from teachable.reasoning.search import search  # on first use, as deciding.py does

        models = ModelLibrary(ex.primitive_models).planning
        found = search(ex.beliefs, target, models, ex.search_depth + 2, ex.search_budget)
        if found.found:
            for step in found.plan:
                if ex._do(None, step.call, None, False) != "done":
                    break
                self.moved = True
        return tuple(lit for lit in target if not lit.holds(ex.beliefs))

    def _left_for(
        self, instead: TaskCall, target: tuple[Literal, ...], before: State
    ) -> tuple[Literal, ...]:
        """What to put back before the step said instead: not what that step, done now, makes
        so anyway (the robot is no longer in the copy room once it goes to the conference
        room), nor what it would undo again done where things were (the robot would leave
        the kitchen it came back to). A step no primitive's model says (or can't do now or
        then) leaves all of it."""
        primitives = ModelLibrary(self.executive.primitive_models)
        now = primitives.step(instead, self.executive.beliefs)
        then = primitives.step(instead, before)
        after_now = now.apply(self.executive.beliefs) if now is not None else None
        after_then = then.apply(before) if then is not None else None
        return tuple(
            lit
            for lit in target
            if not (after_now is not None and lit.holds(after_now))
            and not (after_then is not None and not lit.holds(after_then))
        )


def _known(atom: Atom, beliefs: State) -> bool:
    """Whether the beliefs said anything of the atom's kind about its first thing: where the
    milk was, before the milk in the closed fridge was seen."""
    return any(a.pred == atom.pred and a.args[:1] == atom.args[:1] for a in beliefs)
