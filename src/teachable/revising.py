"""Changes to what was learned, by sentence: a task's steps edited ("Forget the last step of
the tour.", "In the tour, go to the copy room after the main office.", "In the tour, say
'Welcome.' first.", "In the tour, don't say 'Hello.'"), a task taught anew ("Let me teach
you again how to discard."), and the last change taken back ("Undo the last change to the
tour.").

An edit is shown back ("Now the tour is: ...") and made only on a yes; any other answer
leaves the task as it was. Each change is kept in memory with who made it and when
(tasks/editing.py), so that it can be undone. A task taught anew keeps what it was until
the new lesson ends: a lesson given up with "Stop." changes nothing."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

from teachable.executive import Executive
from teachable.language import messages
from teachable.language.frames import (
    CommandFrame,
    EditFrame,
    NounPhrase,
    Number,
    Quoted,
    RegoalFrame,
    ReteachFrame,
    UndoChangeFrame,
)
from teachable.language.grounding import Grounded
from teachable.language.interpret import Command, Interpreter, Problem, Which
from teachable.language.saying import Saying
from teachable.language.utterance import yes_or_no
from teachable.memory.knowledge import Kept, Knowledge, Replacing
from teachable.tasks import editing, shaping
from teachable.tasks.editing import Change, task_name
from teachable.tasks.graph import new_id
from teachable.tasks.run import TaskRun
from teachable.tasks.tcn import END, TCN, Condition, Subgoal, identity_of, signature_key
from teachable.world.atoms import Literal
from teachable.world.calls import TaskCall

Said = tuple[str, str]


@dataclass(frozen=True, slots=True)
class Proposal:
    """An edit shown back, waiting for its yes."""

    said: str
    before: TCN
    after: TCN
    dropped: TaskCall | None = None


def named(np: NounPhrase, tcns: list[TCN]) -> list[TCN]:
    """The tasks a noun phrase names: by the word of a concept argument ("the tour"), or
    by the task's verb ("discard", "the task discard")."""
    words = {np.head, "-".join(np.words), "-".join(np.words[1:])}
    return [
        t
        for t in tcns
        if t.name in words or any(s.concept in words for s in t.explicit_slots if s.concept)
    ]


class Reviser:
    def __init__(self, executive: Executive, interpreter: Interpreter, saying: Saying) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.saying = saying
        self.proposed: Proposal | None = None
        self.reteaching: tuple[str, str] | None = None  # the task to teach anew, and how said

    @property
    def knowledge(self) -> Knowledge:
        return self.executive.knowledge

    # -- editing the steps ---------------------------------------------------------------------

    def edit(self, frame: EditFrame) -> Said:
        """An edit of a task's steps, shown back for a yes; or why it cannot be made."""
        found = self._task(frame.task)
        if isinstance(found, tuple):
            return found
        tcn = found
        if not editing.editable(tcn):
            return "error", messages.say("edit_structured", task=task_name(tcn))
        dropped: TaskCall | None = None
        if frame.add and frame.step is not None:
            call = self._call(frame.step)
            if isinstance(call, tuple):
                return call
            anchor = None
            if frame.place in ("after", "before"):
                anchor = self._anchor(tcn, frame)
                if anchor is None:
                    return "error", self._no_step(tcn, frame)
            after = editing.with_step(tcn, call, frame.place, anchor)
        else:
            node = None
            if frame.step is None:
                node = editing.by_ordinal(tcn, frame.place)
            else:
                call = self._call(frame.step)
                if isinstance(call, tuple):
                    return call
                node = editing.matching(tcn, call)
            if node is None or node.perform is None:
                return "error", self._no_step(tcn, frame)
            dropped = node.perform
            after = editing.without_step(tcn, node)
        self.proposed = Proposal(frame.text, tcn, after, dropped)
        return "question", messages.say("edit_confirm", now=self.now(after))

    def answer(self, text: str) -> Said | None:
        """The answer to "Now the tour is: ... Is that right?"; None (nothing changed) if
        it is neither yes nor no."""
        proposal, self.proposed = self.proposed, None
        answer = yes_or_no(text)
        if proposal is None or answer is None:
            return None
        name = task_name(proposal.before)
        if not answer:
            return "message", messages.say("edit_kept", task=name)
        busy = self._busy(proposal.before.name)
        if busy is not None:
            return busy
        before = self.knowledge.version(proposal.before.name, proposal.before.key)
        keys = {n.key() for n in proposal.after.subgoals}
        after = replace(
            before,
            tcns=(proposal.after,),
            policy=tuple(r for r in before.policy if not r.subgoal or r.subgoal in keys),
            proposals=(
                editing.proposals_without(before, proposal.dropped)
                if proposal.dropped and proposal.dropped not in editing.calls(proposal.after)
                else before.proposals
            ),
        )
        kept = self.knowledge.revise(
            Change(proposal.before.name, "edit", proposal.said, before, after)
        )
        return "message", messages.say(_kept_key(kept, "edit_done"), task=name)

    def now(self, tcn: TCN) -> str:
        """ "the tour is: I go to the main office, ... and go to the copy room"."""
        names = _names(tcn)
        parts = []
        for node in tcn.subgoals:
            if node.perform is not None:
                parts.append(self.saying.call(node.perform, names))
            elif node.atoms:
                goal = self.saying.clauses(node.atoms, names)
                parts.append(messages.say("edit_goal_step", goal=goal))
        steps = messages.alternatives(parts, "and") or messages.say("edit_no_steps")
        return messages.say("edit_now", task=task_name(tcn), steps=steps)

    def _task(self, np: NounPhrase) -> TCN | Said:
        found = named(np, self.knowledge.learned_tasks())
        if not found:
            return "error", messages.say("edit_unknown", task=np.text)
        busy = self._busy(found[0].name)
        return busy if busy is not None else found[0]

    def _busy(self, name: str) -> Said | None:
        if any(r.tcn.name == name for r in self.executive.stack):
            return "error", messages.say("edit_busy")
        return None

    def _call(self, step: CommandFrame) -> TaskCall | Said:
        """The step a sentence names, as a call."""
        meant = self.interpreter.command(step, self.executive.beliefs, {})
        if isinstance(meant, Problem):
            return "error", meant.text
        if isinstance(meant, Which):
            return "error", messages.say("edit_which", question=meant.question)
        if not isinstance(meant, Command) or meant.kind == "new":
            return "error", messages.say("edit_unknown_step", verb=step.verb_phrase)
        return meant.call

    def _anchor(self, tcn: TCN, frame: EditFrame) -> Subgoal | None:
        value = frame.anchor
        if isinstance(value, Quoted):
            return editing.naming(tcn, value.text)
        if isinstance(value, Number):
            return editing.naming(tcn, f"{value.value:g}")
        if isinstance(value, NounPhrase):
            g = self.interpreter.ground(value, self.executive.beliefs, {})
            if isinstance(g, Grounded):
                return editing.naming(tcn, g.entity)
        return None

    def _no_step(self, tcn: TCN, frame: EditFrame) -> str:
        return messages.say("edit_no_step", now=self.now(tcn))

    # -- undoing a change ------------------------------------------------------------------

    def undo(self, frame: UndoChangeFrame) -> Said:
        """ "Undo the last change to the tour.": the task as it was before that change."""
        known = self.knowledge.learned_tasks()
        once = [t for c in self.knowledge.changes for t in (*c.before.tcns, *c.after.tcns)]
        found = named(frame.task, known) or named(frame.task, once)
        change = self.knowledge.last_change(found[-1].name) if found else None
        if change is None:
            return "error", messages.say("undo_no_change", task=frame.task.text)
        busy = self._busy(change.task)
        if busy is not None:
            return busy
        kept = self.knowledge.revise(change.undoing(frame.text), undoes=change)
        said = change.said or messages.say(f"change_{change.kind}", task=change.task)
        now = [t for t in change.before.tcns]
        state = (
            self.now(now[0])
            if now
            else messages.say("undo_gone", task=change.task.replace("-", " "))
        )
        text = messages.say(_kept_key(kept, "change_undone"), said=said, who=change.who, now=state)
        return "message", text

    # -- a goal corrected ------------------------------------------------------------------

    def regoal(
        self, frame: RegoalFrame, impossible: Callable[[tuple[Literal, ...]], str | None]
    ) -> Said | None:
        """ "Stop, the goal is that the soda is in the fridge.": the learned task at hand (or
        just done) is given up and runs again with the goal said, for this case (a branch
        on its arguments) or for the task (`always`: its goal replaced), on the stack for
        the executive to advance; the lesson of that run is a change kept in memory. None
        when no learned task is at hand: the goal is heard as any goal is."""
        ex = self.executive
        kept = next((p for p in reversed(ex.parked) if p.reason != "interrupted"), None)
        runs = [r for r in ex.stack if not r.anonymous]
        if not runs and kept is not None:  # a kept goal it watches, or a wait
            runs = [r for r in kept.runs if not r.anonymous]
        run = runs[0] if runs else ex.finished
        tcn = ex.knowledge.tcns.get(identity_of(run.call)) if run is not None else None
        if run is None or tcn is None:
            return None
        things = [a.value for a in run.call.args if a.kind == "entity"]
        told = {  # "From now on, the goal is that it is in the pantry.": "it" is the soda
            np: things[0]
            for c in frame.goal.clauses
            for np in (c.subject, c.object)
            if np is not None and np.determiner is None and np.head in ("it", "them") and things
        }
        goal = self.interpreter.goal(frame.goal, ex.beliefs, told)
        if isinstance(goal, Problem | Which):
            return "error", goal.text if isinstance(goal, Problem) else goal.question
        named = {a for lit in goal.literals for a in lit.atom.args}
        if frame.always and things and not named & set(things):  # the task's own things
            what = messages.alternatives([ex.phrasing.entity(t) for t in things], "or")
            return "error", messages.say("regoal_unrelated", what=what)
        why = impossible(goal.literals)  # "the mug is in the sink": the sink holds nothing
        if why is not None:
            return "error", why
        ex.stop()
        if kept is not None and run in kept.runs:
            ex.parked.remove(kept)
        again = TaskRun(tcn, run.call, dict(run.binding), ex.beliefs, instructed=True)
        static, kinds = ex.world.static_state() | ex.working_memory.known, ex.categories
        if frame.always:
            shaping.whole_goal(again, goal.literals, goal.phrases, static, kinds)
        else:
            node = shaping.goal_node(again, goal.literals, goal.phrases, static, kinds)
            case = tuple((s.var, again.binding[s.var]) for s in tcn.explicit_slots)
            nodes = again.tcn.subgoals
            node = replace(node, id=new_id(nodes), when=Condition(equals=case), goto=END)
            again.tcn = replace(again.tcn, subgoals=(node, *nodes))
        self.knowledge.replacing[tcn.key] = Replacing(frame.text, "goal", frame.always)
        ex.stack.append(again)
        key = "regoal_always" if frame.always else "regoal_case"
        said = self.saying.clauses(goal.literals)
        return "message", messages.say(key, task=ex.phrasing.phrase(run.call), goal=said)

    # -- teaching anew ---------------------------------------------------------------------

    def reteach(self, frame: ReteachFrame) -> tuple[Said, Command | None]:
        """ "Let me teach you again how to discard.": the next lesson of the task (this one,
        when its arguments are said) starts from nothing and, once over, replaces it."""
        meant = self.interpreter.command(frame.command, self.executive.beliefs, {})
        name = frame.command.verb_phrase.replace(" ", "-")
        if isinstance(meant, Command):
            name = meant.call.name
        known = [t for t in self.knowledge.learned_tasks() if t.name == name]
        words = name.replace("-", " ")
        if not known:
            return ("message", messages.say("reteach_unknown", task=words)), None
        busy = self._busy(name)
        if busy is not None:
            return busy, None
        self.reteaching = (name, frame.text)
        if isinstance(meant, Command) and meant.kind == "learned":
            return ("message", messages.say("reteach_now", task=words)), self.fresh(meant)
        return ("message", messages.say("reteach_ready", task=words)), None

    def fresh(self, command: Command) -> Command:
        """The command that starts the lesson of a task taught anew: a new task, whose
        lesson replaces the old one when it ends."""
        waiting = self.reteaching
        if waiting is None or command.call.name != waiting[0] or self.executive.stack:
            return command
        if command.kind != "learned":
            return command
        self.reteaching = None
        key = signature_key(*identity_of(command.call))
        self.knowledge.replacing[key] = Replacing(waiting[1])
        return replace(command, kind="new")

    def heard(self) -> None:
        """A new utterance: a task taught anew whose lesson was given up stays as it was."""
        replacing = self.knowledge.replacing
        for key in list(replacing):
            if not any(r.tcn.key == key for r in self.executive.stack):
                del replacing[key]


def _names(tcn: TCN) -> dict[str, str]:
    things = [s for s in tcn.explicit_slots if s.kind == "entity"]
    letters = "XYZUVW"
    out = {s.var: ("it" if len(things) == 1 else letters[i]) for i, s in enumerate(things)}
    out |= {s.var: "the " + " ".join(s.description) for s in tcn.implicit_slots if s.description}
    return out


def _kept_key(kept: Kept, key: str) -> str:
    return key if kept is Kept.SAVED else key + "_unsaved"
