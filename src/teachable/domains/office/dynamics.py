"""The true dynamics of the office robot: a mobile robot with one arm in a building of rooms.

The simulator keeps the world's dynamic facts (at, in, on, open, closed, holding, grabbed,
near) as a frozenset of atoms, changed immutably: `(state - delete) | add`, with the helpers
of `teachable.world.dynamics.FactSimulator`. Visibility and a free arm are derived from them.
The agent sees only what `perceive` gives it.

Refusals are Outcomes with a short reason in the robot's voice ("I don't see the soda");
`execute` never raises."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping

from teachable.world.atoms import WILDCARD, State, atom
from teachable.world.calls import TaskCall
from teachable.world.dynamics import OK, THING, FactSimulator, Primitive, dispatch, refuse
from teachable.world.entities import SELF, World
from teachable.world.simulator import Outcome, Pose

# Facts computed from the others, never stored.
DERIVED = frozenset({"visible", "arm-free"})
TURNS: Mapping[str, float] = {"left": 90.0, "right": -90.0, "around": 180.0}
DRIVES: Mapping[str, float] = {"forward": 1.0, "backward": -1.0}

_SEEN_FACTS = frozenset({"in", "on", "open", "closed", "holding"})


class OfficeSimulator(FactSimulator):
    """The office world's truth and dynamics; implements the Simulator protocol."""

    def __init__(self, world: World) -> None:
        super().__init__(world, DERIVED)
        self._pose = Pose()
        self._neighbours: dict[str, list[str]] = {}
        for a, b in sorted(world.connections):
            self._neighbours.setdefault(a, []).append(b)
            self._neighbours.setdefault(b, []).append(a)
        self._links_cache: dict[str, str] = {}
        self._links_for: State | None = None
        self._visible_cache: frozenset[str] = frozenset()
        self._visible_for: State | None = None
        self.trail: list[str] = [self.room]
        self.said: list[str] = []

    # -- the Simulator protocol ------------------------------------------------------------

    @property
    def pose(self) -> Pose:
        """Odometry from the start: only drive and turn change it."""
        return self._pose

    def primitives(self) -> frozenset[str]:
        return frozenset(PRIMITIVES)

    def true_state(self) -> State:
        derived = {atom("visible", x) for x in self.visible()}
        if self.grabbed() is None:
            derived.add(atom("arm-free", SELF))
        return self._static | self._state | derived

    def perceive(self) -> State:
        seen = self.visible()
        beliefs = {a for a in self._state if a.pred in ("at", "near", "grabbed")}
        if self.grabbed() is None:
            beliefs.add(atom("arm-free", SELF))
        # where each visible thing is, whether it is open, and what visible persons hold
        beliefs |= {a for a in self._state if a.pred in _SEEN_FACTS and a.args[0] in seen}
        beliefs |= {atom("visible", x) for x in seen}
        return self._static | frozenset(beliefs)

    def execute(self, call: TaskCall) -> Outcome:
        return dispatch(self, PRIMITIVES, self.world, call)

    # -- what is where -----------------------------------------------------------------------

    @property
    def room(self) -> str:
        """The room the robot is in."""
        return self._first("at", SELF)

    def near(self) -> str | None:
        return next((a.args[1] for a in self._state if a.pred == "near"), None)

    def holder(self, x: str) -> str | None:
        """The person holding x, if any."""
        return next(
            (a.args[0] for a in self._state if a.pred == "holding" and a.args[1] == x), None
        )

    def place(self, x: str) -> tuple[str, tuple[str, ...]]:
        """The room x is in, following in/on, who holds it and the robot's arm, and the closed
        containers around it, innermost first."""
        closed: list[str] = []
        seen = {x}
        current = x
        while self.world.entities[current].kind != "location":
            if current == SELF:
                current = self.room
                continue
            up = self._up(current)
            if up is None or up in seen:  # the loader forbids this; be safe anyway
                return "", tuple(closed)
            if atom("in", current, up) in self._state and self.is_closed(up):
                closed.append(up)
            seen.add(up)
            current = up
        return current, tuple(closed)

    def visible(self) -> frozenset[str]:
        """Objects and persons in the robot's room not hidden in a closed container (the
        robot's own load and what visible persons hold included)."""
        if self._visible_for is not self._state:  # asked several times per step
            self._visible_cache = self._in_view()
            self._visible_for = self._state
        return self._visible_cache

    def _in_view(self) -> frozenset[str]:
        """The things whose `place` is the robot's room with no closed container around
        them, found from the room down (what is in or on it, what those hold, ...) rather
        than by following every entity of the world up to its room."""
        entities = self.world.entities
        below: dict[str, list[str]] = {}
        for x, up in self._links().items():
            if x != SELF:
                below.setdefault(up, []).append(x)
        here = self.room
        seen: set[str] = set()
        edge = [SELF, *below.get(here, ())]  # the robot is where it is, whatever links say
        while edge:
            x = edge.pop()
            if x in seen or x not in entities or entities[x].kind == "location":
                continue
            seen.add(x)
            edge.extend(
                y
                for y in below.get(x, ())
                if not (atom("in", y, x) in self._state and self.is_closed(x))
            )
        return frozenset(x for x in seen if entities[x].kind in ("object", "person"))

    def inside(self, x: str, container: str) -> bool:
        """Whether x is (directly or not) in or on `container`."""
        current: str | None = self._up(x)
        seen = {x}
        while current is not None and current not in seen:
            if current == container:
                return True
            seen.add(current)
            current = self._up(current)
        return False

    def route(self, start: str, goal: str) -> list[str] | None:
        """The rooms passed from start to goal (goal included, start not), or None."""
        previous: dict[str, str] = {start: start}
        queue = deque([start])
        while queue:
            here = queue.popleft()
            if here == goal:
                path = []
                while here != start:
                    path.append(here)
                    here = previous[here]
                return path[::-1]
            for nxt in self._neighbours.get(here, []):
                if nxt not in previous:
                    previous[nxt] = here
                    queue.append(nxt)
        return None

    def _up(self, x: str) -> str | None:
        """What x is directly in or on, the person holding it, or the robot if grabbed."""
        return self._links().get(x)

    def _links(self) -> dict[str, str]:
        """_up for every entity at once, indexed once per state: perception asks for each
        entity, and scanning the whole state each time grows with the square of the world."""
        if self._links_for is not self._state:
            links: dict[str, str] = {}
            for a in self._state:
                if a.pred == "holding":
                    links[a.args[1]] = a.args[0]
            for a in self._state:
                if a.pred in ("in", "on"):
                    links[a.args[0]] = a.args[1]
            for a in self._state:
                if a.pred == "grabbed":
                    links[a.args[0]] = SELF
            self._links_cache, self._links_for = links, self._state
        return self._links_cache

    def _first(self, pred: str, subject: str) -> str:
        return next(a.args[1] for a in self._state if a.pred == pred and a.args[0] == subject)

    def _move_along(self, path: list[str]) -> None:
        if not path:
            return
        self._change(
            delete=[atom("at", SELF, WILDCARD), atom("near", SELF, WILDCARD)],
            add=[atom("at", SELF, path[-1])],
        )
        self.trail.extend(path)

    # -- the primitives: one function each --------------------------------------------------

    def _pick_up(self, call: TaskCall) -> Outcome:
        o = call.args[0].value
        held = self.grabbed()
        if held == o:
            return refuse(f"I am already holding {self._describe(o)}")
        if self.world.entities[o].kind != "object" or not self._has(o, "grabbable"):
            return refuse(f"{self._describe(o)} can't be picked up")
        if o not in self.visible():
            return refuse(f"I don't see {self._describe(o)}")
        person = self.holder(o)
        if person is not None:
            return refuse(f"{self._describe(person)} is holding {self._describe(o)}")
        if held is not None:
            return refuse(f"I am holding {self._describe(held)}")
        self._change(
            delete=[atom("in", o, WILDCARD), atom("on", o, WILDCARD)],
            add=[atom("grabbed", o)],
        )
        return OK

    def _put_down(self, call: TaskCall) -> Outcome:
        o = call.args[0].value
        if self.grabbed() != o:
            return refuse(f"I am not holding {self._describe(o)}")
        if len(call.args) == 1:
            return self._leave(o, "in", self.room)
        relation, d = call.args[1].role, call.args[1].value
        if relation == "in" and self.world.entities[d].kind == "location":
            if d != self.room:
                return refuse(f"I am not in {self._describe(d)}")
            return self._leave(o, "in", d)
        if d == o or self.inside(d, o):
            return refuse(f"I can't put {self._describe(o)} {relation} itself")
        if relation == "in" and not self._has(d, "receptacle"):
            return refuse(f"{self._describe(d)} is not a container")
        if relation == "on" and not self._has(d, "surface"):
            return refuse(f"{self._describe(d)} is not a surface")
        if d not in self.visible():
            return refuse(f"I don't see {self._describe(d)}")
        if self.near() != d:
            return refuse(f"I am not near {self._describe(d)}")
        if relation == "in" and self.is_closed(d):
            return refuse(f"{self._describe(d)} is closed")
        return self._leave(o, relation, d)

    def _approach(self, call: TaskCall) -> Outcome:
        x = call.args[0].value
        if self.world.entities[x].kind == "location":
            return refuse(f"{self._describe(x)} is a location; I can go to it")
        if x not in self.visible():
            return refuse(f"I don't see {self._describe(x)}")
        self._change(delete=[atom("near", SELF, WILDCARD)], add=[atom("near", SELF, x)])
        return OK

    def _go_to(self, call: TaskCall) -> Outcome:
        goal = call.args[0].value
        if self.world.entities[goal].kind != "location":
            return refuse(f"{self._describe(goal)} is not a location")
        path = self.route(self.room, goal)
        if path is None:
            return refuse(f"I can't get from {self._describe(self.room)} to {self._describe(goal)}")
        self._move_along(path)
        return Outcome(ok=True, path=tuple(path))

    def _find(self, call: TaskCall) -> Outcome:
        x = call.args[0].value
        kind = self.world.entities[x].kind
        if kind == "location":
            return self._go_to(call)
        if kind == "robot":
            return refuse("I can't find myself")
        if x in self.visible():
            return OK
        room, closed = self.place(x)
        path = self.route(self.room, room)
        if path is None:
            return refuse(f"I can't get to {self._describe(x)}")
        self._move_along(path)
        for container in reversed(closed):  # the outermost first
            self._change(
                delete=[atom("near", SELF, WILDCARD), atom("closed", container)],
                add=[atom("near", SELF, container), atom("open", container)],
            )
        return Outcome(ok=True, path=tuple(path))

    def _give(self, call: TaskCall) -> Outcome:
        o, p = call.args[0].value, call.args[1].value
        if self.grabbed() != o:
            return refuse(f"I am not holding {self._describe(o)}")
        if self.world.entities[p].kind != "person":
            return refuse(f"{self._describe(p)} is not a person")
        if p not in self.visible():
            return refuse(f"I don't see {self._describe(p)}")
        self._change(delete=[atom("grabbed", o)], add=[atom("holding", p, o)])
        return OK

    def _open(self, call: TaskCall) -> Outcome:
        return self._open_or_close(call.args[0].value, "open")

    def _close(self, call: TaskCall) -> Outcome:
        return self._open_or_close(call.args[0].value, "closed")

    def _out_of_reach(self, x: str) -> Outcome | None:
        """The office robot opens and closes only what it is near."""
        if self.near() != x:
            return refuse(f"I am not near {self._describe(x)}")
        return None

    def _say(self, call: TaskCall) -> Outcome:
        self.said.append(call.args[0].value)
        return OK

    def _drive(self, call: TaskCall) -> Outcome:
        direction, amount = call.args[0].value, call.args[1].value
        if direction not in DRIVES:
            return refuse("I can only drive forward or backward")
        try:
            distance = float(amount)
        except ValueError:
            return refuse(f"'{amount}' is not a distance")
        if not math.isfinite(distance):
            return refuse(f"'{amount}' is not a distance")
        step = DRIVES[direction] * distance
        rad = math.radians(self._pose.heading)
        self._pose = Pose(
            x=round(self._pose.x + step * math.cos(rad), 9),
            y=round(self._pose.y + step * math.sin(rad), 9),
            heading=self._pose.heading,
        )
        return OK

    def _turn(self, call: TaskCall) -> Outcome:
        direction = call.args[0].value
        if direction not in TURNS:
            return refuse("I can only turn left, right or around")
        heading = (self._pose.heading + TURNS[direction]) % 360.0
        self._pose = Pose(self._pose.x, self._pose.y, heading)
        return OK


PRIMITIVES: Mapping[str, Primitive[OfficeSimulator]] = {
    "pick-up": Primitive((THING,), OfficeSimulator._pick_up),
    "put-down": Primitive(
        (THING, (*THING, ("in", "entity")), (*THING, ("on", "entity"))),
        OfficeSimulator._put_down,
    ),
    "approach": Primitive((THING,), OfficeSimulator._approach),
    "go-to": Primitive((THING,), OfficeSimulator._go_to),
    "find": Primitive((THING,), OfficeSimulator._find),
    "give": Primitive(((*THING, ("to", "entity")),), OfficeSimulator._give),
    "say": Primitive(((("", "text"),),), OfficeSimulator._say),
    "open": Primitive((THING,), OfficeSimulator._open),
    "close": Primitive((THING,), OfficeSimulator._close),
    "drive": Primitive(((("", "concept"), ("", "number")),), OfficeSimulator._drive),
    "turn": Primitive(((("", "concept"),),), OfficeSimulator._turn),
}
