"""Answers to "Why didn't you open the fridge?": why a subtask was not done in the last task,
from the models and the beliefs when the task began. It was done after all; it was a taught
step whose condition did not hold; it was no step of the procedure taught; what it would
bring about already held; it could not be done (a condition no task changes failed); it
does nothing for the goal; or the goal was reached another way. Answering changes nothing."""

from __future__ import annotations

from collections.abc import Sequence

from teachable.explaining.why import Explainer
from teachable.language import messages
from teachable.language.frames import CommandFrame
from teachable.reasoning.library import ModelLibrary
from teachable.tasks.graph import owner
from teachable.tasks.reasons import Entry, Frame, frame_of
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall


class WhyNot:
    def __init__(self, explainer: Explainer) -> None:
        self.explainer = explainer
        self.saying = explainer.saying
        self.executive = explainer.executive

    def answer(self, frame: CommandFrame) -> tuple[str, bool]:
        call = self.explainer.called(frame)
        if isinstance(call, str):
            return call, False
        task, entries = self._last_task()
        phrase = self.saying.call(call)
        done = next((e for e in reversed(entries) if e.call == call), None)
        if done is not None:
            said = messages.say("why_not_did", phrase=phrase)
            return f"{said} {self.explainer.reason(done)}", True
        library = self.executive.knowledge.library()
        if library.for_call(call) is None:
            return messages.say("unknown_task", verb=call.name.replace("-", " ")), True
        if task is None or task.anonymous:
            return self._now(call, library), True
        start = entries[0].before if entries else self.executive.beliefs
        return self._in_task(call, task, entries, start, library), True

    def _last_task(self) -> tuple[Frame | None, list[Entry]]:
        """The task under way, or the one done last, and the subtasks done in it."""
        stack = self.executive.stack
        entries = list(self.executive.decider.journal)
        last = (
            frame_of(stack[0])
            if stack
            else next((e.within[0] for e in reversed(entries) if e.within), None)
        )
        if last is None:
            return None, []
        mine: list[Entry] = []
        for e in reversed(entries):
            if not e.within or e.within[0].call != last.call:
                break
            mine.append(e)
        return last, [e for e in reversed(mine) if not e.task]

    def _in_task(
        self,
        call: TaskCall,
        task: Frame,
        done: Sequence[Entry],
        start: State,
        library: ModelLibrary,
    ) -> str:
        binding = dict(task.binding)
        nodes = task.tcn.current_subgoals()
        phrase = self.saying.call(call)
        for node in nodes:
            if node.perform is None or node.perform.substitute(binding) != call:
                continue
            _, ruling = owner(nodes, node)
            if ruling.when is not None and ruling.when.literals:
                literals = [lit.substitute(binding) for lit in ruling.when.literals]
                if ruling.when.negated:
                    literals = [Literal(lit.atom, not lit.positive) for lit in literals]
                if not all(lit.holds(start) for lit in literals):  # the condition failed
                    condition = self.saying.clauses(literals, _anything(literals))
                    return messages.say("why_not_condition", phrase=phrase, condition=condition)
            expected = [lit.substitute(binding) for lit in node.expect]
            already = self._already(call, start, library, expected)
            if already is not None:
                return already
            return messages.say(
                "why_not_stopped", task=self.saying.task(task.tcn, dict(task.binding))
            )
        goals = [n for n in nodes if n.atoms]
        if not goals:
            if task.open:
                return messages.say("why_not_untold")
            return messages.say(
                "why_not_procedure", task=self.saying.task(task.tcn, dict(task.binding))
            )
        already = self._already(call, start, library)
        if already is not None:
            return already
        cannot = self._cannot(call, start, library)
        if cannot is not None:
            return cannot
        node = task.node if task.node is not None and task.node.atoms else goals[0]
        target = tuple(lit.substitute(binding) for lit in node.atoms)
        basis = self.explainer.basis(task, target)
        if not self._bears(call, start, library, [*target, *self._needed(done, library)]):
            doing = self.saying.gerund(phrase)
            return messages.say("why_not_needed", basis=basis, doing=doing)
        steps = [self.saying.gerund(self.saying.call(e.call)) for e in done]
        if not steps:
            return messages.say("why_not_needed", basis=basis, doing=self.saying.gerund(phrase))
        return messages.say("why_not_other", basis=basis, steps=messages.alternatives(steps, "and"))

    def _now(self, call: TaskCall, library: ModelLibrary) -> str:
        """No task was done: what the call would do holds already, it cannot be done, or it
        was not asked for."""
        beliefs = self.executive.beliefs
        adds = _adds(call, library)
        if adds and all(lit.holds(beliefs) for lit in adds):
            state = self.saying.clauses(adds, mood="now")
            return messages.say("why_not_already_now", state=state[:1].upper() + state[1:])
        cannot = self._cannot(call, beliefs, library)
        if cannot is not None:
            return cannot
        return messages.say("why_not_asked", phrase=self.saying.call(call))

    def _already(
        self, call: TaskCall, state: State, library: ModelLibrary, expected: Sequence[Literal] = ()
    ) -> str | None:
        """ "Because the fridge was already open.": what the call brings about held."""
        for held in (list(expected), _adds(call, library)):
            if held and all(lit.holds(state) for lit in held):
                return messages.say(
                    "why_not_already", state=self.saying.clauses(held, mood="already")
                )
        return None

    def _cannot(self, call: TaskCall, state: State, library: ModelLibrary) -> str | None:
        """A precondition that failed and that no task changes: "the printer must be
        openable to open it"."""
        changing = _changing(library)
        for lit in library.required(call) or ():
            if not lit.holds(state) and lit.atom.pred not in changing:
                need = self.saying.clause(lit, mood="must")
                general = self.saying.general(call, lit.atom.args)
                fact = self.saying.clause(Literal(lit.atom, not lit.positive))
                return messages.say("why_not_cannot", need=need, step=general, fact=fact)
        return None

    def _needed(self, done: Sequence[Entry], library: ModelLibrary) -> list[Literal]:
        """The preconditions of the subtasks done."""
        out: list[Literal] = []
        for e in done:
            out.extend(library.required(e.call) or ())
        return out

    def _bears(
        self, call: TaskCall, state: State, library: ModelLibrary, needed: Sequence[Literal]
    ) -> bool:
        """Whether what the call changes (done from `state`, or by its model's effects) is
        something the goal or a step done needed."""
        step = library.step(call, state)
        if step is not None:
            after = step.apply(state)
            added, removed = after - state, state - after
        else:
            added = frozenset(lit.atom for lit in _adds(call, library))
            removed = frozenset()
        return any(
            (lit.positive and lit.atom in added) or (not lit.positive and lit.atom in removed)
            for lit in needed
        )


def _adds(call: TaskCall, library: ModelLibrary) -> list[Literal]:
    """What the call's model says it brings about, ground."""
    model = library.for_call(call)
    binding = model.binding_for(call) if model is not None else None
    if model is None or binding is None:
        return []
    atoms = [a.substitute(binding) for a in model.add]
    return [Literal(a) for a in atoms if not a.variables]


def _changing(library: ModelLibrary) -> set[str]:
    """The predicates some task changes."""
    out: set[str] = set()
    for m in library.models:
        out.update(a.pred for a in (*m.add, *m.delete))
        for c in m.conditional:
            out.update(a.pred for a in (*c.add, *c.delete))
    return out


def _anything(literals: Sequence[Literal]) -> dict[str, str]:
    return {a: "something" for lit in literals for a in lit.atom.args if a.startswith("?")}
