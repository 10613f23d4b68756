"""What was learned, as text: the TCN (slots, subgoals in order, subtasks) and every rule in
the paper's readable form."""

from __future__ import annotations

import re
from collections.abc import Sequence

from teachable.tasks.rules import (
    PolicyRule,
    ProposalRule,
    goal_text,
    policy_text,
    precondition_text,
    proposal_text,
)
from teachable.tasks.tcn import TCN, Slot, Subgoal

_VARIABLE = re.compile(r"\?(arg\d+|x\d+)")


def plain(text: str) -> str:
    """Slots as the TCN names them: ?arg1 -> arg1 (a question mark in a text stays)."""
    return _VARIABLE.sub(r"\1", text)


def slot_line(slot: Slot) -> str:
    name = plain(slot.var)
    if slot.explicit:
        role = f", after '{slot.role}'" if slot.role else ""
        return f"{name}: {slot.kind} (explicit{role})"
    desc = " and ".join(f"{p}({name})" for p in slot.description)
    return f"{name}: implicit, described by {desc}"


def subgoal_line(sg: Subgoal) -> str:
    if not sg.expect:
        return plain(sg.key())
    seen = " and ".join(lit.readable() for lit in sg.expect)
    return plain(f"{sg.key()} (done once {seen})")


def describe(
    tcn: TCN, policy: Sequence[PolicyRule], proposals: Sequence[ProposalRule], key: str
) -> str:
    lines = [f"task {plain(str(tcn.head()))}", "  slots:"]
    lines += [f"    {slot_line(s)}" for s in tcn.slots]
    goal = plain(" and ".join(lit.readable() for lit in tcn.goal)) if tcn.goal else ""
    lines.append(f"  goal: {goal or 'none (a procedure)'}")
    lines.append("  subgoals:")
    lines += [f"    {i}. {subgoal_line(sg)}" for i, sg in enumerate(tcn.subgoals, start=1)] or [
        "    none"
    ]
    lines.append("  subtasks: " + (", ".join(plain(str(c)) for c in tcn.subtasks) or "none"))
    if tcn.preconditions is None and not tcn.goal:
        lines.append("  preconditions: none (a procedure without a goal)")
    elif tcn.preconditions is None:
        lines.append("  preconditions: not learned (its models cannot explain the whole task)")
    else:
        pre = ", ".join(plain(lit.readable()) for lit in tcn.preconditions) or "none"
        lines.append(f"  preconditions: {pre}")
    lines.append(f"  postconditions: {goal or 'none'}")
    lines.append("  rules:")
    goal_rule = goal_text(tcn)
    if goal_rule:
        lines.append(f"    {goal_rule}")
    pre_rule = precondition_text(tcn)
    if pre_rule:
        lines.append(f"    {pre_rule}")
    mine = [r for r in policy if r.task == key]
    for r in sorted(mine, key=lambda r: (r.subgoal, r.distance, str(r.action))):
        lines.append(f"    {policy_text(r, tcn)}")
    for p in (p for p in proposals if p.task == key):
        lines.append(f"    {proposal_text(p, tcn)}")
    return "\n".join(lines)
