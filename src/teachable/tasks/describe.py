"""What was learned, as text: the TCN (slots, subgoals in order, subtasks) and every rule in
the paper's readable form. Variables are named from the data (`tcn_name`: ?arg1 -> arg1)."""

from __future__ import annotations

from collections.abc import Sequence

from teachable.tasks.graph import is_structured
from teachable.tasks.rules import (
    PolicyRule,
    ProposalRule,
    goal_text,
    policy_text,
    precondition_text,
    proposal_text,
    tcn_name,
)
from teachable.tasks.tcn import END, NEXT, OPEN, TCN, Condition, Slot, Subgoal
from teachable.world.atoms import Literal, Naming


def slot_line(slot: Slot) -> str:
    name = tcn_name(slot.var)
    if slot.explicit:
        role = f", after '{slot.role}'" if slot.role else ""
        return f"{name}: {slot.kind} (explicit{role})"
    desc = " and ".join(f"{p}({name})" for p in slot.description)
    return f"{name}: implicit, described by {desc}"


def subgoal_text(sg: Subgoal, naming: Naming | None = None) -> str:
    """`Subgoal.key()` with the variables named: `perform pick-up(arg1)`, `in(arg1, arg2)`.
    The atoms are in the key's order (by their text before naming), so the two agree."""
    if sg.perform is not None:
        return f"perform {sg.perform.readable(naming)}"
    return " and ".join(lit.readable(naming) for lit in sorted(sg.atoms, key=Literal.readable))


def subgoal_line(sg: Subgoal, numbered: bool = False) -> str:
    """One node of the goal graph: its condition, what it is, and where it leads (with its
    id, which edges name, when `numbered`)."""
    text = subgoal_text(sg, tcn_name) if not sg.empty else "loop"
    if sg.expect:
        seen = " and ".join(lit.readable(tcn_name) for lit in sg.expect)
        text = f"{text} (done once {seen})"
    if sg.when is not None:
        text = f"{condition_text(sg.when)}: {text}, else {_edge(sg.otherwise)}"
    if sg.serves:
        text = f"{text} (for {sg.serves})"
    if not numbered:
        return text
    return f"[{sg.id}] {text}" + (f"; then {_edge(sg.goto)}" if sg.goto != NEXT else "")


def condition_text(c: Condition) -> str:
    """A node's condition as `teachable show` says it: `if closed(fridge)`, `3 times`,
    `for each can(?c1)`, `unless clear(table)`."""
    if c.times:
        return f"{c.times} times"
    said = conjunction(c.literals)
    if c.each:
        return f"for each {said}"
    return f"unless {said}" if c.negated else f"if {said}"


def _edge(target: int) -> str:
    return {NEXT: "next", END: "end", OPEN: "end"}.get(target, f"[{target}]")


def conjunction(literals: Sequence[Literal], sep: str = " and ") -> str:
    """Literals as the TCN names their variables, joined: `in(arg1, arg2) and ...`."""
    return sep.join(lit.readable(tcn_name) for lit in literals)


def describe(
    tcn: TCN, policy: Sequence[PolicyRule], proposals: Sequence[ProposalRule], key: str
) -> str:
    lines = [f"task {tcn.head().readable(tcn_name)}", "  slots:"]
    lines += [f"    {slot_line(s)}" for s in tcn.slots]
    goal = conjunction(tcn.goal) if tcn.goal else ""
    lines.append(f"  goal: {goal or 'none (a procedure)'}")
    lines.append("  subgoals:")
    graph = is_structured(tcn.subgoals)
    lines += [
        f"    {i}. {subgoal_line(sg, graph)}" for i, sg in enumerate(tcn.subgoals, start=1)
    ] or ["    none"]
    subtasks = ", ".join(c.readable(tcn_name) for c in tcn.subtasks)
    lines.append("  subtasks: " + (subtasks or "none"))
    if tcn.preconditions is None and not tcn.goal:
        lines.append("  preconditions: none (a procedure without a goal)")
    elif tcn.preconditions is None:
        lines.append("  preconditions: not learned (its models cannot explain the whole task)")
    else:
        pre = conjunction(tcn.preconditions, ", ") or "none"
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
