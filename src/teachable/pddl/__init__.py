"""The agent's internal search problem as PDDL: its beliefs, its action models and a goal.

So that an external planner can solve exactly the problem teachable's search solves (and
the two can be compared, or a plan checked), `to_pddl(state, goal, models)` writes a PDDL
domain and problem. Two variants:

- `"adl"` (the default, for Fast Downward): types as unary predicates in preconditions,
  negative preconditions, conditional effects (`forall`/`when`), and wildcard deletes
  expanded to universal effects: `near(self, _)` becomes
  `(forall (?w1) (not (near self ?w1)))`; a parameter with several types gets `or`.
- `"strips"` (for pyperplan, which has none of these): negative preconditions and goals
  become complementary predicates (`not-visible`) kept true exactly when the atom is false;
  wildcard deletes are expanded over the constants that can stand there; a parameter with
  several types becomes one action per type; an action that adds the atom its wildcard
  deletes (go-to adds `at(self, ?l)` and deletes `at(self, _)`) is grounded on that
  parameter; models with conditional effects (open, close) cannot be expressed and are
  left out, so a strips plan is still valid for teachable (it only uses fewer actions).

Models whose parameters are not entities (say's text, drive's number) have no symbolic
effects and are left out of both. Step costs are not exported: every action costs 1.

`export` returns the texts with what is needed to read a planner's plan back
(`read_plan`), as the calls and bindings of teachable's models, and `replay` checks such a
plan with teachable's own models from the same state::

    ex = export(state, goal, models, "strips")
    steps = read_plan(ex, ["(pick-up soda)", "(approach-object garbage)", ...])
    assert replay(state, goal, steps)

The package: `writer` writes the texts, `plans` reads a plan back; `replay` is the search's
own (`teachable.reasoning.search.replay`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from teachable.errors import TooLarge
from teachable.pddl.plans import read_plan
from teachable.pddl.writer import PROFILES, Export, ExportedAction, Writer
from teachable.reasoning.models import ActionModel
from teachable.reasoning.search import replay
from teachable.world.atoms import Literal, State

__all__ = [
    "PROFILES",
    "Export",
    "ExportedAction",
    "TooLarge",
    "export",
    "read_plan",
    "replay",
    "to_pddl",
]


def to_pddl(
    state: State,
    goal: Sequence[Literal],
    models: Iterable[ActionModel],
    profile: str = "adl",
) -> tuple[str, str]:
    """The PDDL domain and problem texts of searching from `state` for `goal`."""
    ex = export(state, goal, models, profile)
    return ex.domain, ex.problem


def export(
    state: State,
    goal: Sequence[Literal],
    models: Iterable[ActionModel],
    profile: str = "adl",
    name: str = "teachable",
    limit: int | None = None,
) -> Export:
    """The PDDL texts and what reads a plan back. `limit` bounds the literals written in
    actions: past it, TooLarge is raised instead of writing a huge domain."""
    if profile not in PROFILES:
        raise ValueError(f"unknown PDDL profile {profile!r}; use one of {', '.join(PROFILES)}")
    return Writer(state, tuple(goal), tuple(models), profile, name, limit).run()
