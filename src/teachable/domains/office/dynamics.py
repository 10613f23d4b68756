"""The true dynamics of the office robot: a mobile robot with one arm in a building of rooms.

The simulator keeps the world's dynamic facts (at, in, on, open, closed, holding, grabbed,
near; contains, switched-on, switched-off, heard) as a frozenset of atoms, changed
immutably: `(state - delete) | add`, with the helpers of `teachable.world.dynamics
.FactSimulator`. Visibility, a free arm, empty vessels and clear surfaces (nothing on them)
are derived from them. The agent sees only what `perceive` gives it. Where things are is
building.py's business; liquids and devices (press, switch-on, switch-off, pour, fill) are
appliances.py's.

Refusals are Outcomes with a short reason in the robot's voice ("I don't see the soda");
`execute` never raises."""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping

from teachable.domains.office.appliances import Appliances
from teachable.world.atoms import WILDCARD, Atom, State, atom
from teachable.world.calls import TaskCall
from teachable.world.dynamics import OK, THING, WAITS, Primitive, dispatch, refuse, wait
from teachable.world.entities import SELF, World
from teachable.world.layered import Layered
from teachable.world.simulator import Outcome, Pose

# Facts computed from the others, never stored.
DERIVED = frozenset({"visible", "arm-free", "empty", "clear"})
TURNS: Mapping[str, float] = {"left": 90.0, "right": -90.0, "around": 180.0}
HEADINGS: Mapping[str, float] = {"east": 0.0, "north": 90.0, "west": 180.0, "south": 270.0}
DRIVES: Mapping[str, float] = {"forward": 1.0, "backward": -1.0}

# what the robot perceives of each thing in view (heard: what a person in view was told)
_SEEN_FACTS = frozenset(
    {"in", "on", "open", "closed", "holding", "contains", "switched-on", "switched-off", "heard"}
)


class OfficeSimulator(Appliances):
    """The office world's truth and dynamics; implements the Simulator protocol."""

    def __init__(self, world: World) -> None:
        super().__init__(world, DERIVED)
        self._perceived: State = frozenset()
        self._perceived_for: State | None = None
        self._change(add=self._appliance_facts())
        self.said: list[str] = []

    # -- the Simulator protocol ------------------------------------------------------------

    @property
    def pose(self) -> Pose:
        """Odometry from the start: only drive, turn, rotate and face change it."""
        return self._pose

    def primitives(self) -> frozenset[str]:
        return frozenset(PRIMITIVES)

    def true_state(self) -> State:
        derived = {atom("visible", x) for x in self.visible()} | self._empty() | self._clear()
        if self.grabbed() is None:
            derived.add(atom("arm-free", SELF))
        return self._static | self._state | derived

    def perceive(self) -> State:
        """What the robot perceives: the same object again while the world's facts are the
        same (working memory then has nothing to do)."""
        if self._perceived_for is not self._state:
            self._perceived = self._perceive()
            self._perceived_for = self._state
        return self._perceived

    def _perceive(self) -> State:
        seen = self.visible()
        beliefs = set(self._facts("at", "near", "grabbed"))
        if self.grabbed() is None:
            beliefs.add(atom("arm-free", SELF))
        # where each visible thing is, whether it is open, and what visible persons hold
        beliefs |= self._facts_about(seen, _SEEN_FACTS)
        beliefs |= {atom("visible", x) for x in seen} | self._empty(seen) | self._clear(seen)
        return Layered(self._static, beliefs.union(self.heard_of()))

    def execute(self, call: TaskCall) -> Outcome:
        return dispatch(self, PRIMITIVES, self.world, call, self.clock)

    @functools.cached_property
    def _surfaces(self) -> tuple[str, ...]:
        return tuple(x for x in self.world.entities if self._has(x, "surface"))

    def _clear(self, among: frozenset[str] | None = None) -> set[Atom]:
        """clear(s) for each surface (of `among`, if given) that has nothing on it."""
        covered = {a.args[1] for a in self._facts("on")}
        return {
            atom("clear", s)
            for s in self._surfaces
            if s not in covered and (among is None or s in among)
        }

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
        """Looking for x where the robot is: found when it is in view (a room is gone to).
        The search is the agent's, with what it believes (teachable/finding.py): the world
        only says that x is not in view here (`missing`), and the agent walks and looks."""
        x = call.args[0].value
        kind = self.world.entities[x].kind
        if kind == "location":
            return self._go_to(call)
        if kind == "robot":
            return refuse("I can't find myself")
        if x in self.visible():
            return OK
        return Outcome(ok=False, reason=f"I don't see {self._describe(x)} here", missing=x)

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
        """Everyone in view hears what the robot says; said to someone, they must be in view."""
        text = call.args[0].value
        if len(call.args) == 2:
            p = call.args[1].value
            if self.world.entities[p].kind != "person":
                return refuse(f"{self._describe(p)} is not a person")
            if p not in self.visible():
                return refuse(f"I don't see {self._describe(p)}")
        self.said.append(text)
        people = (x for x in self.visible() if self.world.entities[x].kind == "person")
        self._change(add=[atom("heard", p, text) for p in people])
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
        if direction in HEADINGS:  # "Turn north." faces north
            return self._face(call)
        if direction not in TURNS:
            return refuse("I can only turn left, right or around")
        self._heading((self._pose.heading + TURNS[direction]) % 360.0)
        return OK

    def _rotate(self, call: TaskCall) -> Outcome:
        """Turning by degrees: to the left (counter-clockwise) unless told right."""
        direction = call.args[0].value if len(call.args) == 2 else "left"
        amount = call.args[-1].value
        if direction not in ("left", "right"):
            return refuse("I can only turn left or right by degrees")
        degrees = _finite(amount)
        if degrees is None:
            return refuse(f"'{amount}' is not an angle")
        sign = 1.0 if direction == "left" else -1.0
        self._heading(round((self._pose.heading + sign * degrees) % 360.0, 9))
        return OK

    def _face(self, call: TaskCall) -> Outcome:
        direction = call.args[0].value
        if direction not in HEADINGS:
            return refuse("I can only face north, south, east or west")
        self._heading(HEADINGS[direction])
        return OK

    def _heading(self, heading: float) -> None:
        self._pose = Pose(self._pose.x, self._pose.y, heading)

    def _scan(self, call: TaskCall) -> Outcome:
        """Looking around: the robot sees all of the room it is in from where it stands, so
        the world does not change; the agent learns again what is in view."""
        return OK

    def _explore(self, call: TaskCall) -> Outcome:
        """Going to the nearest room not visited yet; when every room has been visited, it
        looks around where it is."""
        room = self.nearest_unvisited()
        path = self.route(self.room, room) if room is not None else None
        if not path:
            return OK
        self._move_along(path)
        return Outcome(ok=True, path=tuple(path))

    def _wait(self, call: TaskCall) -> Outcome:
        return wait(call)


def _finite(amount: str) -> float | None:
    try:
        value = float(amount)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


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
    "say": Primitive(((("", "text"),), (("", "text"), ("to", "entity"))), OfficeSimulator._say),
    "open": Primitive((THING,), OfficeSimulator._open),
    "close": Primitive((THING,), OfficeSimulator._close),
    "drive": Primitive(((("", "concept"), ("", "number")),), OfficeSimulator._drive),
    "turn": Primitive(((("", "concept"),),), OfficeSimulator._turn),
    "rotate": Primitive(
        ((("", "number"),), (("", "concept"), ("by", "number"))), OfficeSimulator._rotate
    ),
    "face": Primitive(((("", "concept"),),), OfficeSimulator._face),
    "scan": Primitive(((),), OfficeSimulator._scan),
    "explore": Primitive(((),), OfficeSimulator._explore),
    "press": Primitive((THING,), OfficeSimulator._press),
    "switch-on": Primitive((THING,), OfficeSimulator._switch_on),
    "switch-off": Primitive((THING,), OfficeSimulator._switch_off),
    "pour": Primitive(((*THING, ("in", "entity")),), OfficeSimulator._pour),
    "fill": Primitive(((*THING, ("with", "entity")),), OfficeSimulator._fill),
    "wait": Primitive(WAITS, OfficeSimulator._wait),
}
