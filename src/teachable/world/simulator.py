"""The contract between the agent and a world: the simulator holds the true state and the
dynamics; the agent only sees what `perceive` gives it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall
from teachable.world.clock import Clock
from teachable.world.entities import World


@dataclass(frozen=True, slots=True)
class Outcome:
    """What happened when a primitive ran: done, or refused with the reason in words
    ("I am holding the stapler"); `path` lists rooms passed through, for the map. `missing`
    names what a find did not see where the robot is: the agent looks for it (finding.py)."""

    ok: bool
    reason: str = ""
    path: tuple[str, ...] = ()
    missing: str = ""


@dataclass(frozen=True, slots=True)
class Pose:
    x: float = 0.0
    y: float = 0.0
    heading: float = 0.0  # degrees, 0 = facing +x, counter-clockwise


class Simulator(Protocol):
    """What every domain's simulator offers the agent."""

    world: World
    trail: list[str]  # the locations the robot has been in, in order: its path on a map
    clock: Clock  # the simulated time: each primitive done takes its time (world/clock.py)

    def true_state(self) -> State:
        """The world's full truth: static facts and dynamic ones."""
        ...

    def perceive(self) -> State:
        """The agent's beliefs now: static knowledge of every entity, plus the dynamic
        facts it can perceive from where it is."""
        ...

    def execute(self, call: TaskCall) -> Outcome:
        """Run one primitive in the world; never raises for a refusal."""
        ...

    def change(self, literals: Sequence[Literal]) -> Outcome:
        """Make the literals hold in the true world, behind the robot's back (a `!` line),
        or refuse, changing nothing, when the world can't be so."""
        ...

    def primitives(self) -> frozenset[str]:
        """Names of the primitive tasks this world can execute."""
        ...

    @property
    def pose(self) -> Pose: ...
