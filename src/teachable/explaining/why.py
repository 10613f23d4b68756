"""Answers to "Why did you approach the garbage?" and "Why?": the reason each subtask was
done, from what was learned and decided when it was chosen (the journal of tasks/reasons.py).

A step the policy or a search chose is explained by what it made possible: its models say
which of its effects the next step of the plan needs ("I must be near the garbage to put
something in it"), or that it reached the goal; the policy rule's conditions or the
search's plan say how it was chosen. A procedural subgoal was taught, and an instructed
step was told. Answering changes nothing."""

from __future__ import annotations

from collections.abc import Sequence

from teachable.executive import Executive
from teachable.language import messages
from teachable.language.frames import CommandFrame
from teachable.language.interpret import Command, Interpreter, Offer, Problem, Which
from teachable.language.saying import Saying
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.match import match
from teachable.reasoning.models import Step
from teachable.tasks.graph import owner
from teachable.tasks.reasons import Entry, Frame
from teachable.tasks.tcn import NEXT, Condition
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall

Link = tuple[TaskCall | None, Literal]  # the later step (None: the goal) and what it needed


class Explainer:
    def __init__(self, executive: Executive, interpreter: Interpreter, saying: Saying) -> None:
        self.executive = executive
        self.interpreter = interpreter
        self.saying = saying

    # -- the question -------------------------------------------------------------------------

    def called(self, frame: CommandFrame) -> TaskCall | str:
        """The subtask a question names ("approach the garbage"), or why it names none."""
        meant = self.interpreter.command(frame, self.executive.beliefs, {})
        if isinstance(meant, Offer):
            meant = meant.meant
        if isinstance(meant, Problem):
            return meant.text
        if isinstance(meant, Which):
            return meant.question
        assert isinstance(meant, Command)
        return meant.call

    def why(self, frame: CommandFrame | None) -> tuple[str, bool]:
        """Why the subtask was done (the last action, without `frame`); and whether that is
        an answer (False: the question names nothing it can answer about)."""
        journal = self.executive.decider.journal
        if frame is None:
            entry = journal.latest()
            return (self.reason(entry), True) if entry else (messages.say("why_nothing"), True)
        call = self.called(frame)
        if isinstance(call, str):
            return call, False
        entry = journal.find(call)
        if entry is None:
            return messages.say("did_not", phrase=self.saying.call(call)), True
        return self.reason(entry), True

    def latest(self) -> str | None:
        """Why the last action was done (what "Why?" answers), or None before any."""
        entry = self.executive.decider.journal.latest()
        return self.reason(entry) if entry is not None else None

    # -- the reason of one subtask --------------------------------------------------------------

    def reason(self, entry: Entry) -> str:
        why, frame = entry.why, entry.frame
        if frame is not None and frame.anonymous:
            frame = None  # a structure said outside any task: told
        if why.how == "seeing":  # gone to see whether a condition held
            return messages.say("why_seeing", what=self.saying.clauses(list(why.target)))
        if why.how == "told" or (frame is None and why.enables is None):
            return messages.say("why_told")
        if why.how == "procedure":
            assert frame is not None
            return self._taught(entry.call, frame)
        library = self._library(entry)
        link = self._link(entry, library)
        if why.enables is not None:
            text = self._enabling(entry, frame, link)
        else:
            assert frame is not None
            basis = self.basis(frame, why.target)
            if link is None:
                text = messages.say("why_toward", basis=basis)
            elif link[0] is None:
                text = messages.say("why_goal", basis=basis)
            else:
                step = self.saying.call(link[0])
                text = messages.say("why_step", step=step, basis=basis, need=self._need(link))
        return " ".join(t for t in (text, self._how(entry, frame), self._within(entry)) if t)

    def _within(self, entry: Entry) -> str:
        """ "I was discarding the mug to tidy the mug.": the subtask the step was part of."""
        if len(entry.within) < 2 or entry.within[-2].anonymous:
            return ""
        inner, outer = entry.within[-1].call, entry.within[-2].call
        doing = self.saying.gerund(self.saying.call(inner))
        return messages.say("why_within", doing=doing, task=self.saying.call(outer))

    def _taught(self, call: TaskCall, frame: Frame) -> str:
        """A procedural subgoal: taught, in the branch whose condition held."""
        binding = dict(frame.binding)
        task, step = self.saying.task(frame.tcn, binding), self.saying.call(call)
        nodes = frame.tcn.current_subgoals()
        if frame.node is None or frame.node not in nodes:
            return messages.say("why_procedure", task=task)
        at, ruling = owner(nodes, frame.node)
        before = nodes[at - 1] if at > 0 else None
        if _tests(ruling.when):
            assert ruling.when is not None
            held = [lit.substitute(binding) for lit in ruling.when.literals]
            if ruling.when.negated:
                held = [Literal(lit.atom, not lit.positive) for lit in held]
            condition = self.saying.clauses(held, mood="was")
            return messages.say("why_procedure_if", condition=condition, task=task, step=step)
        if before is not None and _tests(before.when) and before.goto not in (NEXT, ruling.id):
            assert before.when is not None
            failed = [lit.substitute(binding) for lit in before.when.literals]
            if before.when.negated:
                condition = self.saying.clauses(failed, mood="was")
            elif len(failed) == 1:
                negated = Literal(failed[0].atom, not failed[0].positive)
                condition = self.saying.clause(negated, mood="was")
            else:
                condition = messages.say("not_so", clauses=self.saying.clauses(failed))
            return messages.say("why_procedure_else", condition=condition, task=task, step=step)
        return messages.say("why_procedure", task=task)

    def _enabling(self, entry: Entry, frame: Frame | None, link: Link | None) -> str:
        """A step that makes a subtask possible: one the instructor named, or a procedural
        subgoal of the task."""
        enables = entry.why.enables
        assert enables is not None
        step = self.saying.call(enables)
        node = frame.node if frame is not None else None
        taught = (
            frame is not None
            and not frame.open
            and node is not None
            and node.perform is not None
            and node.perform.substitute(dict(frame.binding)) == enables
        )
        if link is None or link[0] is None:
            return messages.say("why_enables", step=step)
        if link[0] != enables:
            step = f"{self.saying.call(link[0])} and then {step}"
        need = self._need(link)
        if taught:
            assert frame is not None
            task = self.saying.task(frame.tcn, dict(frame.binding))
            return messages.say("why_enables_taught", step=step, task=task, need=need)
        return messages.say("why_enables_told", step=step, need=need)

    def _need(self, link: Link) -> str:
        """ "I must be near the garbage to put something in it"."""
        step, lit = link
        need = self.saying.clause(lit, mood="must")
        if step is None:
            return need
        return f"{need} to {self.saying.general(step, lit.atom.args)}"

    def _how(self, entry: Entry, frame: Frame | None) -> str:
        """How the step was chosen: the rule's conditions, or the search's plan."""
        why = entry.why
        if why.how == "policy" and why.rule is not None and frame is not None:
            binding = dict(frame.binding)
            found = next(match(why.rule.conditions, entry.before, binding), binding)
            name = _task_name(frame)
            if not why.rule.conditions:
                return messages.say("why_rule_always", task=name)
            said = [lit.substitute(found) for lit in why.rule.conditions]
            return messages.say("why_rule", task=name, conditions=self.saying.clauses(said))
        if why.how == "search" and why.plan:
            steps = [self.saying.call(s.call) for s in why.plan]
            return messages.say("why_plan", steps=messages.alternatives(steps, "and"))
        return ""

    def basis(self, frame: Frame, target: Sequence[Literal]) -> str:
        """ "the goal of discard is that the soda is in the garbage"."""
        binding = dict(frame.binding)
        goal = self.saying.clauses(target)
        name = _task_name(frame)
        node = frame.node
        when = node.when if node is not None else None
        if when is not None and when.literals and not (when.times or when.each):
            condition = [lit.substitute(binding) for lit in when.literals]
            said = self.saying.clauses(condition)
            if when.negated:
                said = self.saying.clauses([Literal(c.atom, not c.positive) for c in condition])
            return messages.say("goal_basis_since", task=name, condition=said, goal=goal)
        whole = {lit.substitute(binding) for lit in frame.tcn.goal or ()}
        goals = [n for n in frame.tcn.current_subgoals() if n.atoms]
        if set(target) == whole or len(goals) <= 1:
            return messages.say("goal_basis", task=name, goal=goal)
        return messages.say("goal_basis_one", task=name, goal=goal)

    # -- what a step made possible ------------------------------------------------------------

    def _library(self, entry: Entry) -> ModelLibrary:
        """The models the step was chosen with: a task does not plan with itself or the tasks
        it is part of."""
        return self.executive.knowledge.library([f.tcn.signature for f in entry.within])

    def _rest(self, entry: Entry, after: State, library: ModelLibrary) -> tuple[Step, ...]:
        """The plan after the step: the search's own, or for a rule the plan the rule was
        learned from, found again from the state the step was to lead to."""
        why = entry.why
        if why.how == "search":
            return why.plan[why.at + 1 :]
        if not why.target or all(lit.holds(after) for lit in why.target):
            return ()
        from teachable.reasoning.search import search  # on first use: start-up is faster

        depth = max(why.rule.distance if why.rule else 0, 1)
        budget = self.executive.search_budget
        found = search(after, why.target, library.planning_for(why.target), depth, budget)
        return found.plan if found.found else ()

    def _link(self, entry: Entry, library: ModelLibrary) -> Link | None:
        """The first later step that needs something the step brought about (with what it
        needed), else a literal of the target it brought about (the step None), else None."""
        step = library.step(entry.call, entry.before)
        if step is None:
            return None
        before, after = entry.before, step.apply(entry.before)
        later = list(self._rest(entry, after, library))
        enables = entry.why.enables
        if enables is not None:
            later.append(Step(enables, library.required(enables) or (), frozenset(), frozenset()))
        for s in later:
            for lit in s.pre:
                if _brought(lit, before, after):
                    return s.call, lit
        return next(((None, lit) for lit in entry.why.target if _brought(lit, before, after)), None)


def _tests(when: Condition | None) -> bool:
    """Whether a node's condition tests the state (not a count, nor a set gone through)."""
    return when is not None and bool(when.literals) and not (when.times or when.each)


def _brought(lit: Literal, before: State, after: State) -> bool:
    """Whether a step from `before` to `after` made the literal hold."""
    return lit.holds(after) and not lit.holds(before)


def _task_name(frame: Frame) -> str:
    return frame.tcn.name.replace("-", " ")
