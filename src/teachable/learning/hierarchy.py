"""Learned tasks as action models, so that they serve as steps of other tasks and of search.

A learned task's preconditions are those learned from its first run; its postconditions are
its goal: only what the task intends, not every side effect of its subtasks."""

from __future__ import annotations

from teachable.reasoning.models import ActionModel, Param
from teachable.tasks.tcn import TCN
from teachable.world.atoms import Literal


def task_model(tcn: TCN) -> ActionModel | None:
    """The model of a learned task, or None while its preconditions or goal are unknown."""
    if tcn.preconditions is None or not tcn.goal:
        return None
    params = tuple(Param(s.var, s.role, s.kind, ()) for s in tcn.explicit_slots)
    extra = []
    pre: list[Literal] = list(tcn.preconditions)
    for s in tcn.implicit_slots:
        first, *rest = s.description or ("object",)
        extra.append(Param(s.var, "", s.kind, (first,)))
        pre.extend(Literal(lit.atom) for lit in s.description_literals() if lit.atom.pred in rest)
    mentioned = {v for lit in pre for v in lit.atom.variables}
    if any(p.var not in mentioned and p.kind == "entity" for p in params):
        return None  # a slot no precondition constrains: the search could not bind it
    return ActionModel(
        name=tcn.name,
        params=params,
        pre=tuple(pre),
        add=tuple(lit.atom for lit in tcn.goal if lit.positive),
        delete=tuple(lit.atom for lit in tcn.goal if not lit.positive),
        extra=tuple(extra),
        cost=max(1, len(tcn.subtasks)),
    )
