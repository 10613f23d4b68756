"""Why each subtask was done: the reason the agent had when it chose it (the policy rule,
the plan its search found, the procedure it was taught, or the instructor's word), kept
with the context it was chosen in, for the answers to "Why did you do that?".

The journal of this session keeps the last few hundred subtasks done; it is not written to
the memory file (what is learned is; why each step of a session was taken is not)."""

from __future__ import annotations

import typing
from collections import deque
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from teachable.reasoning.models import Step
from teachable.tasks.rules import PolicyRule
from teachable.tasks.tcn import TCN, Subgoal
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall

# policy: a learned rule chose it; search: the first step of a plan found with the models;
# procedure: a procedural subgoal of the task; told: the instructor named it.
How = typing.Literal["policy", "search", "procedure", "told", "seeing"]  # seeing: a condition
KEPT = 500  # subtasks the journal remembers at most
ATOMS = 1_000_000  # atoms of the beliefs it keeps at most (about 30 MB), in a large world


@dataclass(frozen=True, slots=True)
class Reason:
    """How a subtask was chosen. `target` is what it was chosen to bring about (the ground
    literals of the node at hand, or the preconditions of `enables`: the subtask it makes
    possible, a procedural subgoal's or one the instructor named); `plan` is the plan a
    search found, whose step `at` this subtask is."""

    how: How
    rule: PolicyRule | None = None
    plan: tuple[Step, ...] = ()
    at: int = 0
    target: tuple[Literal, ...] = ()
    enables: TaskCall | None = None


TOLD = Reason("told")


@dataclass(frozen=True, slots=True)
class Frame:
    """A task under way when a subtask was done: its call, what it knew then, the binding
    of its slots and the node of its goal graph at hand."""

    call: TaskCall
    tcn: TCN
    binding: tuple[tuple[str, str], ...]
    node: Subgoal | None
    anonymous: bool = False  # a structure said outside any task
    open: bool = False  # being taught


@dataclass(frozen=True, slots=True)
class Entry:
    """One subtask done: a primitive executed, or a learned task started (`task`); the
    beliefs when it was chosen; the tasks it was done in, the innermost last."""

    call: TaskCall
    why: Reason
    before: State
    within: tuple[Frame, ...]
    task: bool = False

    @property
    def frame(self) -> Frame | None:
        return self.within[-1] if self.within else None


class Run(typing.Protocol):
    """What the journal reads of a task run (tasks/run.py's TaskRun)."""

    call: TaskCall
    tcn: TCN
    binding: dict[str, str]
    anonymous: bool
    open: bool

    def current(self) -> Subgoal | None: ...


def frame_of(run: Run) -> Frame:
    """The frame of a task run as it is now."""
    binding = tuple(run.binding.items())
    return Frame(run.call, run.tcn, binding, run.current(), run.anonymous, run.open)


class Journal:
    """The subtasks done in this session, oldest first: the last `kept` of them, fewer when
    their beliefs would hold more than `atoms` atoms (a world of 10,000 things has about
    30,000 in each)."""

    def __init__(
        self, primitives: typing.Container[object], kept: int = KEPT, atoms: int = ATOMS
    ) -> None:
        self.primitives = primitives  # the signatures of the primitive tasks
        self.entries: deque[Entry] = deque()
        self.kept, self.atoms, self._held = kept, atoms, 0

    def note(
        self,
        call: TaskCall,
        stack: Sequence[Run],
        before: State,
        instructed: bool,
        why: Reason | None,
    ) -> None:
        """A subtask done in the tasks of `stack` (a primitive executed, or a learned task
        started); `why` is the decider's reason, unless the instructor named it."""
        within = tuple(frame_of(r) for r in stack)
        reason = TOLD if instructed or why is None else why
        task = call.signature not in self.primitives
        self.entries.append(Entry(call, reason, before, within, task))
        self._held += len(before)
        while len(self.entries) > 1 and (len(self.entries) > self.kept or self._held > self.atoms):
            self._held -= len(self.entries.popleft().before)

    def __iter__(self) -> Iterator[Entry]:
        return iter(self.entries)

    def latest(self, actions_only: bool = True) -> Entry | None:
        for entry in reversed(self.entries):
            if not (actions_only and entry.task):
                return entry
        return None

    def find(self, call: TaskCall) -> Entry | None:
        """The last time this subtask was done; else the last subtask of the same name
        whose arguments include the call's ("put the soda down" for put the soda in the
        garbage)."""
        for entry in reversed(self.entries):
            if entry.call == call:
                return entry
        wanted = set(call.args)
        for entry in reversed(self.entries):
            if entry.call.name == call.name and wanted <= set(entry.call.args):
                return entry
        return None
