"""Episodes: what happened in one task run (the subtasks in order, each with the beliefs at
its start), and the lesson a run teaches. Retrospective learning reads episodes; memory keeps
them. They are plain values, so learning needs no storage."""

from __future__ import annotations

from dataclasses import dataclass

from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN
from teachable.world.atoms import State
from teachable.world.calls import TaskCall


@dataclass(frozen=True, slots=True)
class EpisodeStep:
    """One subtask executed during a task run, the subgoal it served and the beliefs at its
    start."""

    subtask: TaskCall
    subgoal: str | None
    start_state: State
    instructed: bool = False  # named by the instructor, not chosen by the agent
    # The run's binding when the step was done (variables of conditions change from one pass
    # of a loop to the next); kept for learning in this session, not in the memory file.
    binding: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True, slots=True)
class Episode:
    task: str
    call: TaskCall
    start_state: State
    steps: tuple[EpisodeStep, ...]
    end_state: State = frozenset()  # the beliefs when the task ended

    def after(self, i: int) -> State:
        """The beliefs when step i had finished: at the start of the next, or at the end."""
        return self.steps[i + 1].start_state if i + 1 < len(self.steps) else self.end_state


@dataclass(frozen=True, slots=True)
class Lesson:
    """Everything one task run teaches, written together."""

    tcn: TCN
    policy: tuple[PolicyRule, ...]
    proposals: tuple[ProposalRule, ...]
    episode: Episode
