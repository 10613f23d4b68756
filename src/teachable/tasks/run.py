"""One run of a task: the frame of the executive's task stack (the TCN, the binding of its
slots, the subgoal at hand, the steps done so far), and what the executive can decide about
its next step."""

from __future__ import annotations

from dataclasses import dataclass, field

from teachable.tasks.episode import EpisodeStep
from teachable.tasks.rules import ProposalRule
from teachable.tasks.tcn import TCN, Subgoal
from teachable.world.atoms import State
from teachable.world.calls import TaskCall


@dataclass(frozen=True, slots=True)
class Satisfied:
    """The subgoal holds: nothing to do for it."""


@dataclass(frozen=True, slots=True)
class Act:
    """Do this subtask next; `completes` says whether doing it completes the subgoal (a
    procedural subgoal's own subtask) or only brings the goal nearer."""

    call: TaskCall
    completes: bool


@dataclass(frozen=True, slots=True)
class Impasse:
    """Neither the policy nor search knows what to do: the instructor must say."""


Decision = Satisfied | Act | Impasse


@dataclass
class TaskRun:
    """One execution of a learned (or being-learned) task: the frame of the task stack."""

    tcn: TCN
    call: TaskCall
    binding: dict[str, str]
    start_state: State
    steps: list[EpisodeStep] = field(default_factory=list)
    index: int = 0  # the current subgoal
    proposals: list[ProposalRule] = field(default_factory=list)
    parent_subgoal: str | None = None
    advances_parent: bool = False  # finishing it satisfies the parent's procedural subgoal
    instructed: bool = False  # the instructor named it (else the agent chose it)
    seen: set[tuple[int, State]] = field(default_factory=set)  # to notice going in circles

    def subgoals(self) -> tuple[Subgoal, ...]:
        return self.tcn.current_subgoals()

    def current_key(self) -> str | None:
        subgoals = self.subgoals()
        return subgoals[self.index].key() if self.index < len(subgoals) else None

    def holds(self, subgoal: Subgoal, beliefs: State) -> bool:
        return all(lit.substitute(self.binding).holds(beliefs) for lit in subgoal.atoms)
