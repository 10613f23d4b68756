"""Where things are in the office building: rooms and how they connect, what is in or on
what, what the robot can see from where it stands, and the rooms it has been in. The base of
the office simulator (dynamics.py), which adds the primitives and perception."""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable

from teachable.world.atoms import WILDCARD, Atom, State, atom
from teachable.world.dynamics import FactSimulator
from teachable.world.entities import SELF, World
from teachable.world.simulator import Pose

_PLACED = frozenset({"in", "on", "holding", "grabbed"})  # the facts _links reads


class Building(FactSimulator):
    """The office's facts with the robot's place among them: `trail` is every room it has
    passed, in order, from its start."""

    def __init__(self, world: World, derived: frozenset[str]) -> None:
        super().__init__(world, derived)
        self._pose = Pose()
        self._neighbours: dict[str, list[str]] = {}
        for a, b in sorted(world.connections):
            self._neighbours.setdefault(a, []).append(b)
            self._neighbours.setdefault(b, []).append(a)
        self._links_cache: dict[str, str] = {}
        self._links_for: State | None = None
        self._below: dict[str, list[str]] = {}  # _links the other way round
        self._visible_cache: frozenset[str] = frozenset()
        self._visible_for: State | None = None
        self.trail: list[str] = [self.room]

    @property
    def room(self) -> str:
        """The room the robot is in."""
        return self._first("at", SELF)

    def near(self) -> str | None:
        return next((a.args[1] for a in self._facts("near")), None)

    def holder(self, x: str) -> str | None:
        """The person holding x, if any."""
        return next((a.args[0] for a in self._facts("holding") if a.args[1] == x), None)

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
        below = self._links_below()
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
            self._below = {}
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

    def _links_below(self) -> dict[str, list[str]]:
        """What is directly in or on each thing, or held by it: _links the other way."""
        links = self._links()
        if not self._below:
            for x, up in links.items():
                if x != SELF:
                    self._below.setdefault(up, []).append(x)
        return self._below

    def _change(self, *, delete: Iterable[Atom] = (), add: Iterable[Atom] = ()) -> None:
        """As FactSimulator's; the index of what is in or on what is kept when nothing
        placed changes (the robot only moves: it walks a building of many rooms)."""
        delete, add = list(delete), list(add)
        kept = self._links_for is self._state and all(a.pred not in _PLACED for a in delete + add)
        super()._change(delete=delete, add=add)
        if kept:
            self._links_for = self._state

    def _first(self, pred: str, subject: str) -> str:
        return next(a.args[1] for a in self._facts(pred) if a.args[0] == subject)

    def _move_along(self, path: list[str]) -> None:
        if not path:
            return
        self._change(
            delete=[atom("at", SELF, WILDCARD), atom("near", SELF, WILDCARD)],
            add=[atom("at", SELF, path[-1])],
        )
        self.trail.extend(path)

    def nearest_unvisited(self) -> str | None:
        """The room nearest the robot that it has not been in (the first of those as near,
        in the order of the map's connections), or None when it has been in every room it
        can get to."""
        been = set(self.trail)
        seen = {self.room}
        queue = deque([self.room])
        while queue:
            here = queue.popleft()
            if here not in been:
                return here
            for nxt in self._neighbours.get(here, []):
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append(nxt)
        return None
