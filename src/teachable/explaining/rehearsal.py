"""Answers to "What would you do to discard the mug?": a dry run of the command from the
current beliefs, said without acting. The task's goal graph is followed as the executive
would (conditions tested when a node is reached, loops), each step chosen by a decider of
its own (policy, then search) and simulated with the action models; a learned subtask is
one step, by its model. Nothing changes: not the world, the beliefs, the memory, nor the
plan the agent is following."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from teachable.deciding import Decider
from teachable.executive import MAX_STEPS, Executive
from teachable.explaining.why import Explainer
from teachable.language import messages
from teachable.language.frames import CommandFrame
from teachable.reasoning.library import ModelLibrary
from teachable.tasks.graph import owner
from teachable.tasks.reasons import How
from teachable.tasks.run import Impasse, Satisfied, TaskRun
from teachable.tasks.tcn import END, identity_of, tasks_named
from teachable.tasks.teaching import Unbound, elaborate, variant
from teachable.world.atoms import State
from teachable.world.calls import TaskCall


@dataclass(frozen=True, slots=True)
class Rehearsed:
    """The steps the dry run took, each with how it was chosen, and how it ended: done,
    stuck (the agent would ask), untaught (a case no branch covers), or failed (a step the
    models say cannot be done)."""

    steps: tuple[tuple[TaskCall, How], ...]
    end: str


class Rehearsal:
    def __init__(self, explainer: Explainer) -> None:
        self.explainer = explainer
        self.saying = explainer.saying
        self.executive: Executive = explainer.executive

    def answer(self, frame: CommandFrame) -> tuple[str, bool]:
        call = self.explainer.called(frame)
        if isinstance(call, str):
            return call, False
        executive = self.executive
        knowledge = executive.knowledge
        phrase = self.saying.call(call)
        if call.signature in executive.primitive_signatures:
            return self._said(phrase, self._primitive(call), None), True
        tcn = knowledge.tcns.get(identity_of(call))
        relations = self.saying.lexicon.relations
        tcn = tcn or variant(tasks_named(knowledge.tcns, call.name), call, relations)
        if tcn is None:
            return messages.say("unknown_task", verb=call.name.replace("-", " ")), True
        bound = elaborate(tcn, call, executive.beliefs)
        if isinstance(bound, Unbound):
            what = " ".join(bound.slot.description)
            return messages.say("no_such", what=what, phrase=phrase), True
        run = TaskRun(tcn, call, dict(bound), executive.beliefs)
        return self._said(phrase, self._task(run), tcn.name.replace("-", " ")), True

    # -- the dry run ----------------------------------------------------------------------------

    def _decider(self) -> Decider:
        e = self.executive
        return Decider(e.knowledge, e.search_depth, e.search_budget)

    def _primitive(self, call: TaskCall) -> Rehearsed:
        """What makes the call possible (found by search), then the call."""
        primitives = ModelLibrary(self.executive.primitive_models)
        decider, state = self._decider(), self.executive.beliefs
        steps: list[tuple[TaskCall, How]] = []
        for _ in range(self.executive.search_depth + 1):
            required = primitives.required(call)
            if required is None or all(lit.holds(state) for lit in required):
                break
            helper = decider.planned(required, primitives.planning, state, call)
            step = primitives.step(helper, state) if helper is not None else None
            if step is None:
                break
            steps.append((step.call, "search"))
            state = step.apply(state)
        if primitives.step(call, state) is None and primitives.for_call(call) is not None:
            return Rehearsed(tuple(steps), "failed")
        return Rehearsed((*steps, (call, "told")), "done")

    def _task(self, run: TaskRun) -> Rehearsed:
        """The task's goal graph followed as `Executive.advance` follows it, in simulation."""
        decider, state = self._decider(), run.start_state
        library = self.executive.knowledge.library([run.tcn.signature])
        steps: list[tuple[TaskCall, How]] = []
        seen: set[tuple[int, State]] = set()
        while len(steps) < MAX_STEPS:
            nodes = run.subgoals()
            if run.index >= len(nodes):
                untaught = any(n.when and n.atoms for n in nodes) and not run.entered_any
                return Rehearsed(tuple(steps), "untaught" if untaught else "done")
            node = nodes[run.index]
            at, ruling = owner(nodes, node)
            if run.entered != ruling.id:
                if not run.passes(ruling, state):
                    run.index = at
                    run.go(ruling.otherwise)
                    continue
                run.entered = ruling.id
                run.entered_any = run.entered_any or not node.empty
            if node.perform is None and not node.empty:
                if (run.index, state) in seen:
                    break
                seen.add((run.index, state))
            decision = decider.decide(run, node, state, [run.tcn.signature])
            if isinstance(decision, Satisfied):
                run.go(node.goto)
                continue
            if isinstance(decision, Impasse):
                break
            after = _after(decision.call, state, library)
            how: How = decision.why.how if decision.why is not None else "search"
            if self.executive.mind.knows(decision.call):  # a step of its own mind
                steps.append((decision.call, how))
                if not self._think(run, decision.call, state):
                    return Rehearsed(tuple(steps), "asking")
                run.go(node.goto)
                continue
            if after is None:
                return Rehearsed((*steps, (decision.call, how)), "failed")
            state = after
            steps.append((decision.call, how))
            if decision.completes:  # what performing it was seen to bring about
                state = state | {lit.atom.substitute(run.binding) for lit in node.expect}
                run.go(node.goto)
                if node.goto == END:
                    break
        return Rehearsed(tuple(steps), "stuck")

    def _think(self, run: TaskRun, call: TaskCall, state: State) -> bool:
        """A mental step in the dry run: a value remembered for the run is held (nothing is
        kept in memory); False for a question, whose answer is not known before it is given."""
        if call.name == "ask":
            return False
        args = {a.role: a for a in call.args}
        if call.name == "remember" and "" in args and "as" in args:
            value = self.executive.mind.value(run, args[""], state)
            if value is not None:
                run.binding[f"?{args['as'].value}"] = value
        return True

    # -- saying it ----------------------------------------------------------------------------

    def _said(self, phrase: str, rehearsed: Rehearsed, task: str | None) -> str:
        """ "To discard the mug, I would pick up the mug, then put the mug in the garbage,
        by the rules I learned for discard."."""
        steps, end = rehearsed.steps, rehearsed.end
        if not steps:
            key = {"done": "would_nothing", "untaught": "would_untaught"}.get(end, "would_ask")
            return messages.say(key, phrase=phrase, task=task or "")
        parts = []
        for how, group in _groups(steps):
            said = messages.alternatives([self.saying.call(c) for c in group], "and")
            source = messages.say(f"would_by_{how}", task=task or "")
            parts.append(f"{said}{source}")
        text = messages.say("would", phrase=phrase, steps="; then ".join(parts))
        if end != "done":
            text += " " + messages.say(f"would_then_{end}")
        return text


def _after(call: TaskCall, state: State, library: ModelLibrary) -> State | None:
    """The state after the call by its model; the same state for a call whose model says
    nothing it changes (say) or that has no model; None if its model says it cannot be
    done."""
    model = library.for_call(call)
    if model is None:
        return state
    step = library.step(call, state)
    if step is None:
        return None
    return step.apply(state)


def _groups(steps: Sequence[tuple[TaskCall, How]]) -> list[tuple[How, list[TaskCall]]]:
    """Consecutive steps chosen the same way, together."""
    out: list[tuple[How, list[TaskCall]]] = []
    for call, how in steps:
        if out and out[-1][0] == how:
            out[-1][1].append(call)
        else:
            out.append((how, [call]))
    return out
