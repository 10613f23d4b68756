"""Deciding the next subtask for the node at hand: the policy it learned first, then a
search with its models, keeping the plan found while the world does what it predicted (so a
plan is searched for once, not before every step). Each subtask chosen comes with its
reason (tasks/reasons.py): the rule or the plan that chose it, and what it was for."""

from __future__ import annotations

from collections.abc import Container, Sequence
from dataclasses import dataclass

from teachable.memory.knowledge import Knowledge
from teachable.reasoning.match import match
from teachable.reasoning.models import TEXT, ActionModel, Step
from teachable.tasks.reasons import Journal, Reason, Run
from teachable.tasks.rules import PolicyRule
from teachable.tasks.run import Act, Decision, Impasse, Satisfied, TaskRun
from teachable.tasks.tcn import Signature, Subgoal
from teachable.tasks.teaching import is_held
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import TaskCall
from teachable.world.entities import names_entity
from teachable.world.layered import adding


@dataclass(frozen=True, slots=True)
class Plan:
    """The rest of a plan being followed: to this target with these models, from the state
    its last step was to lead to (empty: nothing to follow)."""

    target: tuple[Literal, ...]
    models: tuple[ActionModel, ...]
    expected: State
    steps: tuple[Step, ...]
    whole: tuple[Step, ...] = ()  # the plan as it was found

    def __bool__(self) -> bool:
        return bool(self.steps)


class Decider:
    """Policy, then search, for one agent's knowledge; and the journal of why each subtask
    done was chosen."""

    def __init__(
        self,
        knowledge: Knowledge,
        search_depth: int,
        search_budget: int,
        primitives: Container[object] = (),
    ) -> None:
        self.knowledge = knowledge
        self.search_depth = search_depth
        self.search_budget = search_budget  # states one search may expand
        self.plan: Plan | None = None
        self.last: Reason | None = None  # why the last subtask chosen was chosen
        self.journal = Journal(primitives)

    def note(self, call: TaskCall, stack: Sequence[Run], before: State, told: bool) -> None:
        """A subtask done in the tasks of `stack` (a primitive executed, or a learned task
        started), from the beliefs `before`: for the reason it was last chosen for, unless
        the instructor named it (`told`)."""
        self.journal.note(call, stack, before, told, self.last)

    def decide(
        self, run: TaskRun, subgoal: Subgoal, beliefs: State, stack: Sequence[Signature] = ()
    ) -> Decision:
        """The next subtask for the current subgoal: by policy, then by search."""
        key = subgoal.key()
        beliefs = adding(beliefs, _texts(run, beliefs))  # the texts it has are things it may say
        if subgoal.perform is None:
            if run.holds(subgoal, beliefs):
                return Satisfied()
            target = tuple(lit.substitute(run.binding) for lit in subgoal.atoms)
            unknown = [x for lit in target for x in lit.atom.args if x.startswith("?")]
            if unknown:  # "in the storage location" when none is known: nothing to search
                return Impasse(unknown[0][1:].replace("-", " "))
            return self._toward(run, key, target, beliefs, stack, None) or Impasse()
        wanted = subgoal.perform.substitute(run.binding)
        if any(a.value.startswith("?") for a in wanted.args):
            self.last = Reason("procedure")
            return Act(wanted, True, self.last)  # a value it does not know: nothing to prepare
        seen_before = [lit.substitute(run.binding) for lit in subgoal.expect]
        if seen_before and all(lit.holds(beliefs) for lit in seen_before):
            return Satisfied()  # what performing it brought about last time holds already
        if self.knowledge.library().achieved(wanted, beliefs):
            return Satisfied()  # e.g. go to the main office when already there
        required = self.knowledge.library().required(wanted)
        if required is not None and not all(lit.holds(beliefs) for lit in required):
            helper = self._toward(run, key, required, beliefs, stack, wanted)
            if helper is not None:
                return helper
        self.last = Reason("procedure")
        return Act(wanted, True, self.last)

    def _toward(
        self,
        run: TaskRun,
        key: str,
        target: tuple[Literal, ...],
        beliefs: State,
        stack: Sequence[Signature],
        enables: TaskCall | None,
    ) -> Act | None:
        """A step towards the target: by a policy rule, else by search; None if neither."""
        chosen = self._by_policy(run, key, beliefs, stack)
        if chosen is not None:
            rule, call = chosen
            self.last = Reason("policy", rule, target=target, enables=enables)
            return Act(call, False, self.last)
        found = self._by_search(target, beliefs, stack, enables)
        return Act(found, False, self.last) if found is not None else None

    def _by_policy(
        self, run: TaskRun, key: str, beliefs: State, stack: Sequence[Signature]
    ) -> tuple[PolicyRule, TaskCall] | None:
        """The applicable policy rule nearest the subgoal, and the call it chooses."""
        best: tuple[int, str, TaskCall, PolicyRule] | None = None
        for rule in self.knowledge.policy_of(run.tcn.key):
            if rule.subgoal != key:
                continue
            for b in match(rule.conditions, beliefs, run.binding):
                call = rule.action.substitute(b)
                if self._useful(call, beliefs, stack):
                    candidate = (rule.distance, str(call), call, rule)
                    if best is None or candidate[:2] < best[:2]:
                        best = candidate
                    break
        return (best[3], best[2]) if best else None

    def _useful(self, call: TaskCall, beliefs: State, stack: Sequence[Signature]) -> bool:
        """Whether the models expect the call to be possible and to change something."""
        library = self.knowledge.library(stack)
        model = library.for_call(call)
        if model is None:
            return call.signature not in stack
        step = library.step(call, beliefs)
        if step is None:
            return False
        return not model.has_effects or step.changes(beliefs)

    def _by_search(
        self,
        target: Sequence[Literal],
        beliefs: State,
        stack: Sequence[Signature],
        enables: TaskCall | None = None,
    ) -> TaskCall | None:
        models = self.knowledge.library(stack).planning_for(target)
        return self.planned(target, models, beliefs, enables)

    def planned(
        self,
        target: Sequence[Literal],
        models: Sequence[ActionModel],
        beliefs: State,
        enables: TaskCall | None = None,
    ) -> TaskCall | None:
        """The first step of a plan to the target: the next one of the plan being followed
        while the world does what the models predicted (same target and models, and the
        beliefs are the state its last step was to lead to), else of a new search.
        `enables` is the subtask the target is the preconditions of, if any."""
        goal, usable, plan = tuple(target), tuple(models), self.plan
        if not plan or (plan.target, plan.models, plan.expected) != (goal, usable, beliefs):
            from teachable.reasoning.search import search  # on first use: start-up is faster

            found = search(beliefs, goal, usable, self.search_depth, self.search_budget)
            plan = Plan(goal, usable, beliefs, found.plan, found.plan) if found.found else None
        if not plan:
            self.plan = None
            return None
        step = plan.steps[0]
        self.plan = Plan(goal, usable, step.apply(beliefs), plan.steps[1:], plan.whole)
        at = len(plan.whole) - len(plan.steps)
        self.last = Reason("search", plan=plan.whole, at=at, target=goal, enables=enables)
        return step.call


def _texts(run: TaskRun, beliefs: State) -> set[Atom]:
    """The texts a run has to say: those it was given (a text slot) and those it holds (a
    quoted answer remembered as "the message"), which name no entity."""
    texts = {run.binding[s.var] for s in run.tcn.slots if s.kind == "text"}
    for var, value in run.binding.items():
        if is_held(var) and not names_entity(value, beliefs):
            texts.add(value)
    return {Atom(TEXT, (t,)) for t in texts}
