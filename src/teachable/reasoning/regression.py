"""Regression: the conditions that mattered for a sequence of steps to reach a goal.

This is the explanation of explanation-based learning. It walks a concrete trajectory
backwards (each step with the state it started in), so it knows which conditional effects
fired, and keeps only what the goal needed: preconditions of the steps, and the parts of the
goal no step achieved. A pure function with no I/O."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from teachable.reasoning.models import Step
from teachable.world.atoms import Atom, Literal, State


@dataclass(frozen=True, slots=True)
class Explanation:
    """The conditions under which the steps reach the goal, and for each step whether the
    goal (or a later step) needed any of its effects. A step that contributed nothing has
    not been explained: nothing says why it was done."""

    conditions: frozenset[Literal]
    contributed: tuple[bool, ...]

    @property
    def explains_all(self) -> bool:
        return all(self.contributed)


def regress_step(
    goal: frozenset[Literal], step: Step, before: State
) -> tuple[frozenset[Literal], bool] | None:
    """The conditions before `step` under which the goal holds after it, and whether the
    step achieved any part of the goal; None if the step destroys part of the goal."""
    add, delete, _ = step.effects_in(before)
    fired = [(when, c_add, c_del) for when, c_add, c_del in step.conditional if _all(when, before)]
    kept: set[Literal] = set()
    used = False
    extra: set[Literal] = set()
    for lit in goal:
        a = lit.atom
        made = a in add if lit.positive else _deleted(a, delete) and a not in add
        if made:
            # The step served the goal only if it changed this: a wildcard delete of
            # at(self, _) does not bring about "not at(self, kitchen)" away from the kitchen.
            used = used or not lit.holds(before)
            for when, c_add, c_del in fired:
                if (lit.positive and a in c_add) or (not lit.positive and _deleted(a, c_del)):
                    extra.update(when)
            continue
        broken = _deleted(a, delete) and a not in add if lit.positive else a in add
        if broken:
            return None
        kept.add(lit)
    return frozenset(kept | set(step.pre) | extra), used


def explain(
    goal: Sequence[Literal], trajectory: Sequence[tuple[Step, State]]
) -> Explanation | None:
    """Regress the goal through every (step, state-before) pair, last first."""
    conditions = frozenset(goal)
    contributed: list[bool] = []
    for step, before in reversed(trajectory):
        result = regress_step(conditions, step, before)
        if result is None:
            return None
        conditions, used = result
        contributed.append(used)
    return Explanation(conditions, tuple(reversed(contributed)))


def _deleted(atom: Atom, delete: frozenset[Atom]) -> bool:
    return any(d.matches(atom) for d in delete)


def _all(when: tuple[Literal, ...], state: State) -> bool:
    return all(lit.holds(state) for lit in when)
