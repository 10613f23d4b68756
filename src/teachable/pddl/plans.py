"""Reading a planner's plan back: PDDL action lines as teachable models and bindings.

`read_plan` undoes the export's naming (`Export.actions`, `Export.entities`); the plan is
then checked with teachable's own models by `teachable.reasoning.search.replay`, the replay
the search uses for a plan found over a subset of the entities."""

from __future__ import annotations

from collections.abc import Iterable

from teachable.pddl.writer import Export
from teachable.reasoning.models import ActionModel


def read_plan(ex: Export, lines: Iterable[str]) -> list[tuple[ActionModel, dict[str, str]]]:
    """A planner's plan ("(pick-up soda)" a line, ";" comments) as models and bindings."""
    out: list[tuple[ActionModel, dict[str, str]]] = []
    for line in lines:
        text = line.split(";", 1)[0].strip().strip("()").strip()
        if not text:
            continue
        head, *args = text.lower().split()
        action = ex.actions.get(head)
        if action is None:
            raise ValueError(f"the plan uses '{head}', which the export has no action for")
        if len(args) != len(action.params):
            raise ValueError(f"'{text}' has {len(args)} arguments, not {len(action.params)}")
        binding = dict(action.fixed)
        for var, arg in zip(action.params, args, strict=True):
            binding[var] = ex.entities.get(arg, arg)
        out.append((action.model, binding))
    return out
