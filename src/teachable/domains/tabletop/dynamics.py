"""The true dynamics of the tabletop arm: a fixed arm over a table of blocks, with a pantry
and a garbage beside it, all within its reach.

The simulator keeps the world's dynamic facts (on, in, grabbed, open, closed, and the arm's
fixed at(self, workspace)) as a frozenset of atoms, changed immutably: `(state - delete) |
add`, with the helpers of `teachable.world.dynamics.FactSimulator`. Four facts are derived
from them, never stored:

- visible(x): x is not inside a closed container;
- clear(x): x is a surface with room on it: a block with nothing on it that the arm does not
  hold, or the table, which always has room (what the planner stacks by);
- bare(x): x is a surface with nothing on it, the table as a block: what English calls
  clear ("until the table is clear");
- arm-free(self): the arm holds nothing.

The agent sees only what `perceive` gives it: everything outside the closed pantry.
Refusals are Outcomes with a short reason in the robot's voice ("the yellow block is on the
red block"); `execute` never raises."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from teachable.world.atoms import WILDCARD, Atom, State, atom
from teachable.world.calls import TaskCall
from teachable.world.dynamics import (
    OK,
    THING,
    WAITS,
    FactSimulator,
    Primitive,
    dispatch,
    refuse,
    wait,
)
from teachable.world.entities import SELF, World
from teachable.world.simulator import Outcome, Pose

DERIVED = frozenset({"visible", "clear", "bare", "arm-free"})

_SEEN_FACTS = frozenset({"on", "in", "open", "closed"})


class TabletopSimulator(FactSimulator):
    """The tabletop world's truth and dynamics; implements the Simulator protocol."""

    def __init__(self, world: World) -> None:
        super().__init__(world, DERIVED)
        self.pointed: list[str] = []  # what the arm pointed to, in order
        # the rooms the robot has been in, as the office's: the arm stays in its workspace
        self.trail: list[str] = [a.args[1] for a in self._state if a.pred == "at"]

    # -- the Simulator protocol ------------------------------------------------------------

    @property
    def pose(self) -> Pose:
        """The arm is fixed: its base never moves."""
        return Pose()

    def primitives(self) -> frozenset[str]:
        return frozenset(PRIMITIVES)

    def true_state(self) -> State:
        return self._static | self._state | self._derived(self.world.entities)

    def perceive(self) -> State:
        seen = self.visible()
        beliefs = {a for a in self._state if a.pred in ("at", "grabbed")}
        beliefs |= {a for a in self._state if a.pred in _SEEN_FACTS and a.args[0] in seen}
        return self._static | frozenset(beliefs) | self._derived(seen) | self.heard_of()

    def execute(self, call: TaskCall) -> Outcome:
        return dispatch(self, PRIMITIVES, self.world, call, self.clock)

    def copy(self) -> TabletopSimulator:
        """A simulator in the same state, to try calls on without changing this one."""
        twin = TabletopSimulator(self.world)
        twin._state = self._state
        twin.pointed = list(self.pointed)
        twin.trail = list(self.trail)
        return twin

    # -- what is where -----------------------------------------------------------------------

    def support(self, x: str) -> str | None:
        """What x is directly on or in."""
        return next(
            (a.args[1] for a in self._state if a.pred in ("on", "in") and a.args[0] == x), None
        )

    def on_top_of(self, x: str) -> str | None:
        """What stands directly on x."""
        return next((a.args[0] for a in self._state if a.pred == "on" and a.args[1] == x), None)

    def table(self) -> str | None:
        """Where "put down" puts a block: the surface that cannot be picked up."""
        return next(
            (
                e.id
                for e in self.world.entities.values()
                if self._has(e.id, "surface") and not self._has(e.id, "grabbable")
            ),
            None,
        )

    def hidden(self, x: str) -> bool:
        """Whether x is (directly or not) inside a closed container."""
        seen = {x}
        current = self.support(x)
        below = x
        while current is not None and current not in seen:
            if atom("in", below, current) in self._state and self.is_closed(current):
                return True
            seen.add(current)
            below, current = current, self.support(current)
        return False

    def visible(self) -> frozenset[str]:
        """The objects not hidden in a closed container (the arm's load included)."""
        return frozenset(
            e.id
            for e in self.world.entities.values()
            if e.kind == "object" and not self.hidden(e.id)
        )

    def clear(self, x: str) -> bool:
        """Whether something can be put on x."""
        if not self._has(x, "surface"):
            return False
        if not self._has(x, "grabbable"):
            return True  # the table always has room
        return self.on_top_of(x) is None and self.grabbed() != x

    def bare(self, x: str) -> bool:
        """Whether x is a surface with nothing on it."""
        return self._has(x, "surface") and self.on_top_of(x) is None

    def _derived(self, among: Iterable[str]) -> frozenset[Atom]:
        """visible, clear, bare and arm-free, for the entities in `among`."""
        seen = self.visible()
        out = {atom("visible", x) for x in among if x in seen}
        out |= {atom("clear", x) for x in among if self.clear(x)}
        out |= {atom("bare", x) for x in among if self.bare(x)}
        if self.grabbed() is None:
            out.add(atom("arm-free", SELF))
        return frozenset(out)

    # -- the primitives: one function each --------------------------------------------------

    def _pick_up(self, call: TaskCall) -> Outcome:
        o = call.args[0].value
        held = self.grabbed()
        if held == o:
            return refuse(f"I am already holding {self._describe(o)}")
        if not self._has(o, "grabbable"):
            return refuse(f"{self._describe(o)} can't be picked up")
        if self.hidden(o):
            return refuse(f"I don't see {self._describe(o)}")
        above = self.on_top_of(o)
        if above is not None:
            return refuse(f"{self._describe(above)} is on {self._describe(o)}")
        if held is not None:
            return refuse(f"I am holding {self._describe(held)}")
        self._change(
            delete=[atom("on", o, WILDCARD), atom("in", o, WILDCARD)],
            add=[atom("grabbed", o)],
        )
        return OK

    def _put_down(self, call: TaskCall) -> Outcome:
        o = call.args[0].value
        if self.grabbed() != o:
            return refuse(f"I am not holding {self._describe(o)}")
        if len(call.args) == 1:
            table = self.table()
            if table is None:
                return refuse("there is no table to put it on")
            return self._leave(o, "on", table)
        relation, d = call.args[1].role, call.args[1].value
        if d == o:
            return refuse(f"I can't put {self._describe(o)} {relation} itself")
        if relation == "on":
            return self._put_on(o, d)
        return self._put_in(o, d)

    def _put_on(self, o: str, d: str) -> Outcome:
        if not self._has(d, "surface"):
            return refuse(f"{self._describe(d)} is not a surface")
        if self.hidden(d):
            return refuse(f"I don't see {self._describe(d)}")
        above = self.on_top_of(d)
        if above is not None and not self.clear(d):
            return refuse(f"{self._describe(above)} is on {self._describe(d)}")
        return self._leave(o, "on", d)

    def _put_in(self, o: str, d: str) -> Outcome:
        if not self._has(d, "receptacle"):
            return refuse(f"{self._describe(d)} is not a container")
        if self.hidden(d):
            return refuse(f"I don't see {self._describe(d)}")
        if self.is_closed(d):
            return refuse(f"{self._describe(d)} is closed")
        return self._leave(o, "in", d)

    def _open(self, call: TaskCall) -> Outcome:
        return self._open_or_close(call.args[0].value, "open")

    def _close(self, call: TaskCall) -> Outcome:
        return self._open_or_close(call.args[0].value, "closed")

    def _placing_refused(self, x: str, relation: str, d: str, state: State) -> str | None:
        """A block holds one block: a change may not put a second one on it, nor have the
        arm hold a block with another on it."""
        under = x if relation == "grabbed" else d
        if relation not in ("on", "grabbed") or not self._has(under, "grabbable"):
            return None
        above = next((a.args[0] for a in state if a.pred == "on" and a.args[1] == under), None)
        if above is None or above == x:
            return None
        return f"{self._describe(above)} is on {self._describe(under)}"

    def _hand_busy(self) -> Outcome | None:
        """The arm opens and closes the pantry with its gripper: it must hold nothing."""
        held = self.grabbed()
        if held is not None:
            return refuse(f"I am holding {self._describe(held)}")
        return None

    def _point(self, call: TaskCall) -> Outcome:
        x = call.args[0].value
        kind = self.world.entities[x].kind
        if kind == "robot":
            return refuse("I can't point to myself")
        if kind != "object":
            return refuse(f"I can only point to things; {self._describe(x)} is all around me")
        if self.hidden(x):
            return refuse(f"I don't see {self._describe(x)}")
        self.pointed.append(x)
        return OK


PRIMITIVES: Mapping[str, Primitive[TabletopSimulator]] = {
    "pick-up": Primitive((THING,), TabletopSimulator._pick_up),
    "put-down": Primitive(
        (THING, (*THING, ("on", "entity")), (*THING, ("in", "entity"))),
        TabletopSimulator._put_down,
    ),
    "open": Primitive((THING,), TabletopSimulator._open),
    "close": Primitive((THING,), TabletopSimulator._close),
    "point": Primitive((THING,), TabletopSimulator._point),
    "wait": Primitive(WAITS, lambda simulator, call: wait(call)),
}
