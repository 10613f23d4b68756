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
_SEVERAL = "?several"  # what _link_of finds of a thing in two places: never an entity


def _placing(a: Atom) -> bool:
    """Whether a placed fact has the arguments `_links` reads of it."""
    return len(a.args) >= (1 if a.pred == "grabbed" else 2)


def _placed(a: Atom) -> str:
    """The thing a placed fact places: x of in(x, y), on(x, y), grabbed(x), holding(p, x)."""
    return a.args[1] if a.pred == "holding" else a.args[0]


class Building(FactSimulator):
    """The office's facts with the robot's place among them: `trail` is every room it has
    passed, in order, from its start."""

    def __init__(self, world: World, derived: frozenset[str]) -> None:
        self._links_cache: dict[str, str] = {}  # made when first asked (`_move` reads it)
        self._links_for: State | None = None
        self._below: dict[str, list[str]] = {}  # _links the other way round
        super().__init__(world, derived)
        self._pose = Pose()
        self._neighbours: dict[str, list[str]] = {}
        for a, b in sorted(world.connections):
            self._neighbours.setdefault(a, []).append(b)
            self._neighbours.setdefault(b, []).append(a)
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

    def _move(self, state: State, gone: Iterable[Atom], new: Iterable[Atom]) -> None:
        """As FactSimulator's; the index of what is in or on what follows the change: kept
        when nothing placed changes (the robot only moves: it walks a building of many
        rooms), and changed for the few things placed anew (it picks up the soda)."""
        valid = self._links_for is not None and self._links_for is self._state
        super()._move(state, gone, new)
        if not valid:
            return
        placed = [a for a in (*gone, *new) if a.pred in _PLACED]
        if all(_placing(a) for a in placed) and self._relink({_placed(a) for a in placed}):
            self._links_for = state

    def _relink(self, things: set[str]) -> bool:
        """Change `_links` (and `_below`, when made) for these things, as `_links` would
        find them from every fact; False, changing nothing, when that would depend on the
        order of the facts (a thing in two places, or held by two persons)."""
        found = {x: self._link_of(x) for x in things}
        if any(link is _SEVERAL for link in found.values()):
            return False
        links = self._links_cache
        for x, link in found.items():
            old = links.pop(x, None)
            if old is not None and x != SELF and self._below:
                self._below[old].remove(x)
                if not self._below[old]:
                    del self._below[old]
            if link is not None:
                links[x] = link
                if x != SELF and self._below:
                    self._below.setdefault(link, []).append(x)
        return True

    def _link_of(self, x: str) -> str | None:
        """What `_links` finds for x: the robot when grabbed, else what it is in or on, else
        the person holding it (`_SEVERAL` when more than one)."""
        about = self._about.get(x, ())
        if any(a.pred == "grabbed" for a in about):
            return SELF
        placing = [a for a in about if a.pred in ("in", "on")]
        if not placing:
            placing = [a for a in self._by_pred.get("holding", ()) if x in a.args[1:2]]
        if len(placing) > 1 or not all(_placing(a) for a in placing):
            return _SEVERAL
        places = [a.args[0] if a.pred == "holding" else a.args[1] for a in placing]
        return places[0] if places else None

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
