"""Procedural memory: the rules learned for a task, in the paper's readable form."""

from __future__ import annotations

import re
from dataclasses import dataclass

from teachable.tasks.tcn import TCN
from teachable.world.atoms import Literal
from teachable.world.calls import TaskCall

_SLOT = re.compile(r"\?arg(\d+)")
_VARIABLE = re.compile(r"\?(x\d+)")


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


def slot_names(text: str) -> str:
    """The rule variables as the paper writes them: ?arg1 -> e1."""
    return _VARIABLE.sub(r"\1", _SLOT.sub(lambda m: f"e{m.group(1)}", text))


def _task_head(tcn: TCN) -> str:
    args = ", ".join(s.var for s in tcn.explicit_slots)
    return slot_names(f"task={tcn.name}({args})")


def _descriptions(tcn: TCN, mentioned: str) -> list[str]:
    return [
        slot_names(lit.readable())
        for s in tcn.implicit_slots
        if s.var in mentioned
        for lit in s.description_literals()
    ]


def _conditions(conditions: tuple[Literal, ...]) -> list[str]:
    return sorted(slot_names(lit.readable()) for lit in conditions)


def policy_text(rule: PolicyRule, tcn: TCN) -> str:
    parts = [_task_head(tcn)]
    if rule.procedural_subgoal:
        parts.append(slot_names(f"subgoal={rule.subgoal.removeprefix('perform ')}"))
    mentioned = " ".join(str(c) for c in rule.conditions) + str(rule.action)
    parts += _descriptions(tcn, mentioned) + _conditions(rule.conditions)
    return f"if {' and '.join(parts)} then do {slot_names(str(rule.action))}"


def proposal_text(rule: ProposalRule, tcn: TCN) -> str:
    mentioned = " ".join(str(c) for c in rule.conditions) + str(rule.action)
    parts = [_task_head(tcn), *_descriptions(tcn, mentioned), *_conditions(rule.conditions)]
    return f"if {' and '.join(parts)} then propose {slot_names(str(rule.action))}"


def goal_text(tcn: TCN) -> str | None:
    """The goal elaboration rule: if task=discard(e1) and garbage(e2) then goal=in(e1, e2)."""
    if not tcn.goal:
        return None
    goal = " and ".join(lit.readable() for lit in tcn.goal)
    parts = [_task_head(tcn), *_descriptions(tcn, goal)]
    goal = slot_names(goal)
    return f"if {' and '.join(parts)} then goal={goal}"


def precondition_text(tcn: TCN) -> str | None:
    """if <preconditions> then propose T(slots): when the task as a whole can be done."""
    if tcn.preconditions is None:
        return None
    head = slot_names(str(tcn.head()).replace("?", "?"))
    conds = _descriptions(tcn, " ".join(map(str, tcn.preconditions))) + _conditions(
        tcn.preconditions
    )
    return f"if {' and '.join(conds) or 'true'} then propose {head}"
