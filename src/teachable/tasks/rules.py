"""Procedural memory: the rules learned for a task, in the paper's readable form.

The texts name the variables from the data, term by term: `paper_name` for the rules
(?arg1 -> e1), `tcn_name` for the TCN (?arg1 -> arg1)."""

from __future__ import annotations

from collections.abc import Collection, Iterable
from dataclasses import dataclass

from teachable.tasks.tcn import TCN, Subgoal
from teachable.world.atoms import Literal, is_variable
from teachable.world.calls import TaskCall


@dataclass(frozen=True, slots=True)
class PolicyRule:
    """if task=T(slots) [and subgoal=G] and <conditions> then do <subtask>.

    `distance` is how many steps the explanation needed after this subtask to reach the
    subgoal: when several rules apply, the one nearest the subgoal is preferred."""

    task: str
    subgoal: str
    conditions: tuple[Literal, ...]
    action: TaskCall
    distance: int
    procedural_subgoal: bool = False


@dataclass(frozen=True, slots=True)
class ProposalRule:
    """if task=T(slots) and <the subtask's own preconditions> then propose <subtask>."""

    task: str
    conditions: tuple[Literal, ...]
    action: TaskCall


def paper_name(var: str) -> str:
    """A variable as the paper's rules write it: the slot ?arg1 is e1, the rule's own
    variable ?x1 is x1. Any other variable keeps its name."""
    name = var.removeprefix("?")
    if name.startswith("arg") and name[3:].isdigit():
        return f"e{name[3:]}"
    return name if name.startswith("x") and name[1:].isdigit() else var


def tcn_name(var: str) -> str:
    """A variable as the TCN names it: the slot ?arg1 is arg1, a rule variable ?x1 is x1.
    Any other variable keeps its name."""
    name = var.removeprefix("?")
    numbered = any(name.startswith(p) and name[len(p) :].isdigit() for p in ("arg", "x"))
    return name if numbered else var


def variables_in(
    literals: Iterable[Literal] = (), calls: Iterable[TaskCall] = ()
) -> frozenset[str]:
    """The variables the literals and calls speak of (slots and rule variables)."""
    found = {v for lit in literals for v in lit.atom.variables}
    found.update(a.value for c in calls for a in c.args if is_variable(a.value))
    return frozenset(found)


def _task_head(tcn: TCN) -> str:
    args = ", ".join(paper_name(s.var) for s in tcn.explicit_slots)
    return f"task={tcn.name}({args})"


def _descriptions(tcn: TCN, mentioned: Collection[str]) -> list[str]:
    """What describes each implicit slot among the variables `mentioned`: garbage(e2)."""
    return [
        lit.readable(paper_name)
        for s in tcn.implicit_slots
        if s.var in mentioned
        for lit in s.description_literals()
    ]


def _conditions(conditions: tuple[Literal, ...]) -> list[str]:
    return sorted(lit.readable(paper_name) for lit in conditions)


def _performed(subgoal: str, tcn: TCN) -> str:
    """The subtask of a procedural subgoal, from its key (`perform pick-up(?arg1)`): the
    call the task performs or uses under that key, in the paper's names."""
    calls = [sg.perform for sg in tcn.subgoals if sg.perform is not None] + list(tcn.subtasks)
    for call in calls:
        if Subgoal(perform=call).key() == subgoal:
            return call.readable(paper_name)
    return subgoal.removeprefix("perform ")  # a subgoal the task no longer has: as kept


def policy_text(rule: PolicyRule, tcn: TCN) -> str:
    parts = [_task_head(tcn)]
    if rule.procedural_subgoal:
        parts.append(f"subgoal={_performed(rule.subgoal, tcn)}")
    mentioned = variables_in(rule.conditions, [rule.action])
    parts += _descriptions(tcn, mentioned) + _conditions(rule.conditions)
    return f"if {' and '.join(parts)} then do {rule.action.readable(paper_name)}"


def proposal_text(rule: ProposalRule, tcn: TCN) -> str:
    mentioned = variables_in(rule.conditions, [rule.action])
    parts = [_task_head(tcn), *_descriptions(tcn, mentioned), *_conditions(rule.conditions)]
    return f"if {' and '.join(parts)} then propose {rule.action.readable(paper_name)}"


def goal_text(tcn: TCN) -> str | None:
    """The goal elaboration rule: if task=discard(e1) and garbage(e2) then goal=in(e1, e2)."""
    if not tcn.goal:
        return None
    goal = " and ".join(lit.readable(paper_name) for lit in tcn.goal)
    parts = [_task_head(tcn), *_descriptions(tcn, variables_in(tcn.goal))]
    return f"if {' and '.join(parts)} then goal={goal}"


def precondition_text(tcn: TCN) -> str | None:
    """if <preconditions> then propose T(slots): when the task as a whole can be done."""
    if tcn.preconditions is None:
        return None
    head = tcn.head().readable(paper_name)
    conds = _descriptions(tcn, variables_in(tcn.preconditions)) + _conditions(tcn.preconditions)
    return f"if {' and '.join(conds) or 'true'} then propose {head}"
