"""Finding things for real: the agent's own search behind the primitive `find`, as Rosie's.

The world's find only looks where the robot is: done when the thing is in view, else the
outcome names it `missing`. The agent then looks for it with what it believes, in order:

1. where it believes the thing is (working memory: where it last saw it, or was told it is):
   it goes to that room, and opens the closed containers it believes the thing is in;
2. the room it stands in (perception shows all of it, as a scan does), then the rooms it
   knows, nearest first (each once), looking at what is in view in each: what is on a
   surface or in an open container is, what is in a closed one is not. It opens no
   container it has no reason to believe the thing is in: it asks instead;
3. when all fail it asks "I can't find the apple, can you help?" (the executive says it):
   told where the thing is ("The apple is in the pantry.", a fact believed as any other),
   the find goes on there; told "I don't know", the thing is `lost` and a find of it is
   refused until the agent learns something new.

Each move is a primitive that the agent's models say brings about what it needs (at(self,
room): go-to; not closed(fridge): approach, then open), done in the world and followed by
one perception, so the agent remembers what it saw on the way. The moves are not reported:
find stays one step of the transcript, of the task's episode and of its rules; the walk
shows on the map (the simulator's trail)."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterable, Iterator

from teachable.memory.working import HELD, PLACING
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.match import facts
from teachable.reasoning.models import ActionModel
from teachable.world.atoms import Literal, State, atom
from teachable.world.calls import TaskCall
from teachable.world.entities import SELF
from teachable.world.simulator import Outcome, Simulator

Moved = Callable[[TaskCall, State], None]  # a move done, and the beliefs before it


class Finder:
    """The agent's search for what its find does not see, over one world: what it was told
    it cannot find (`lost`), and what it asked help to find (`waiting`)."""

    def __init__(
        self,
        simulator: Simulator,
        models: tuple[ActionModel, ...],
        perceive: Callable[[], State],
    ) -> None:
        self.simulator = simulator
        self.models = tuple(m for m in models if m.has_effects)
        self.perceive = perceive  # look, and return the beliefs
        self.lost: dict[str, bool] = {}  # "I don't know" where: whether the refusal was said
        self.waiting: str | None = None  # the thing it asked help to find
        self.looked: set[str] = set()  # what it went to see for a condition, and did not
        self._changing = frozenset(p for m in self.models for p in m.changes())
        self.beliefs: State = frozenset()
        self._library = ModelLibrary(())
        self._moved: Moved | None = None  # told of each move, while it goes and sees

    def execute(self, call: TaskCall, beliefs: State) -> Outcome:
        """Run a primitive in the world; a find of what is not in view looks for it, and is
        missing still if it was nowhere to be seen."""
        outcome = self.simulator.execute(call)
        thing = outcome.missing
        if not thing:
            return outcome
        if thing in self.lost:  # the instructor does not know either: say so once
            said, self.lost[thing] = self.lost[thing], True
            return Outcome(ok=False, reason="" if said else "I don't know where it is")
        self.beliefs = beliefs
        self._library = ModelLibrary(tuple(m for m in self.models if m.signature != call.signature))
        path = self._look_for(thing)
        again = self.simulator.execute(call)  # it looks once more, where it now stands
        if again.missing:  # nowhere to be seen: the executive asks for help
            self.waiting = again.missing
        return Outcome(again.ok, again.reason, (*path, *again.path), again.missing)

    def forget_lost(self) -> None:
        """Something new was learned: what could not be found is looked for again."""
        self.lost.clear()
        self.looked.clear()

    def answered(self, known: bool) -> None:
        """The help question is answered: told where (`known`), or "I don't know"."""
        if not known and self.waiting is not None:
            self.lost[self.waiting] = False
        self.waiting = None

    # -- what a condition needs seen ---------------------------------------------------------

    def unknown(
        self, literals: Iterable[Literal], beliefs: State, again: bool = False
    ) -> tuple[Literal, ...]:
        """The literals whose truth the beliefs cannot say: of a thing or person never seen,
        nor told where it is ("If David is in the main office ...", David not seen); not
        those it went to see and did not find, unless `again`."""
        return tuple(
            lit
            for lit in literals
            if lit.atom.pred in self._changing  # "Bethany is a person" is known unseen
            and not any(_in_view(e, beliefs) for e in lit.atom.args)
            and any(
                _unplaced(e, beliefs) and (again or e not in self.looked) for e in lit.atom.args
            )
        )

    def out_of_view(self, literals: Iterable[Literal], beliefs: State) -> tuple[Literal, ...]:
        """The literals about the world that the agent cannot see from where it stands, so
        that they may come to hold unseen: no place they name is in view, and a thing or
        person they name is not ("David is in the hallway", from the conference room)."""
        return tuple(
            lit
            for lit in literals
            if lit.atom.pred in self._changing
            and not any(_in_view(e, beliefs) for e in lit.atom.args)
            and any(_movable(e, beliefs) and not _seen(e, beliefs) for e in lit.atom.args)
        )

    def look(
        self, literals: Iterable[Literal], beliefs: State, moved: Moved | None = None
    ) -> list[str]:
        """Go and see what each literal says: a room it names, the inside of a closed
        container it names, else wherever the thing may be, as a find looks for it. The
        rooms passed, in order; what is seen is perceived on the way. Each move done is
        told to `moved` (with the beliefs before it): unlike a find's, they are the agent's
        own actions, which it reports."""
        self.beliefs = beliefs
        self._library = ModelLibrary(self.models)
        self._moved = moved
        try:
            return self._look(literals)
        finally:
            self._moved = None

    def _look(self, literals: Iterable[Literal]) -> list[str]:
        path: list[str] = []
        for lit in literals:
            args = lit.atom.args
            seen = self.beliefs
            thing = next((e for e in args if _movable(e, seen) and not _seen(e, seen)), None)
            if thing is None or any(_in_view(e, self.beliefs) for e in args):
                continue  # seen on the way to another
            self.looked.add(thing)
            rooms = [e for e in args if atom("location", e) in self.beliefs]
            containers = [e for e in args if atom("closed", e) in self.beliefs]
            where = believed_place(containers[0], self.beliefs) if containers else None
            if rooms:
                self._reach(Literal(atom("at", SELF, rooms[0])), path)
            elif where is not None and self._reach(Literal(atom("at", SELF, where[0])), path):
                for container in (*where[1], containers[0]):
                    self._reach(Literal(atom("closed", container), False), path)
            else:
                path.extend(self._look_for(thing))
        return path

    # -- the search ---------------------------------------------------------------------------

    def _look_for(self, thing: str) -> list[str]:
        """Walk and look until the thing is in view, or every room known has been looked
        in; the rooms passed, in order."""
        path: list[str] = []
        believed = believed_place(thing, self.beliefs)
        if believed is not None:
            room, closed = believed
            if self._reach(Literal(atom("at", SELF, room)), path):
                for container in closed:  # the outermost first
                    if not self._reach(Literal(atom("closed", container), False), path):
                        break
        looked: set[str] = set()
        links = _connections(self.beliefs)
        here = _room(self.beliefs)
        while not self._sees(thing):
            looked.add(here)
            nearest = next((r for r in _nearest(here, links) if r not in looked), None)
            if nearest is None:
                break
            if self._reach(Literal(atom("at", SELF, nearest)), path):
                here = nearest
            else:
                looked.add(nearest)  # it cannot get there
        return path

    def _sees(self, thing: str) -> bool:
        return atom("visible", thing) in self.beliefs

    def _reach(self, lit: Literal, path: list[str], depth: int = 1) -> bool:
        """Bring the literal about with a primitive whose model does, first bringing about
        what that primitive needs (`depth` times over): approach the fridge to open it."""
        if lit.holds(self.beliefs):
            return True
        for call in self._achievers(lit):
            needs = [r for r in self._library.required(call) or () if not r.holds(self.beliefs)]
            if depth == 0 and needs:
                continue
            if not all(self._reach(r, path, depth - 1) for r in needs):
                return False
            if not self._possible(call):
                continue
            outcome = self.simulator.execute(call)
            if not outcome.ok:
                return False
            path.extend(outcome.path)
            before, self.beliefs = self.beliefs, self.perceive()
            if self._moved is not None:
                self._moved(call, before)
            return lit.holds(self.beliefs)
        return False

    def _possible(self, call: TaskCall) -> bool:
        """Whether the models say the call can be done now: its arguments are of the
        model's types, and what it requires holds."""
        model = self._library.for_call(call)
        if model is None:
            return False
        binding = model.binding_for(call) or {}
        typed = all(
            any(atom(t, binding[p.var]) in self.beliefs for t in p.types)
            for p in model.params
            if p.types
        )
        required = self._library.required(call) or ()
        return typed and all(r.holds(self.beliefs) for r in required)

    def _achievers(self, lit: Literal) -> Iterator[TaskCall]:
        """The calls whose model makes the literal hold: adds its atom, or deletes it."""
        target = lit.atom
        for model in self._library.models:
            for effect in model.add if lit.positive else model.delete:
                if effect.pred != target.pred or len(effect.args) != len(target.args):
                    continue
                binding: dict[str, str] = {}
                for var, value in zip(effect.args, target.args, strict=True):
                    if var.startswith("?") and binding.setdefault(var, value) == value:
                        continue
                    if var != value:
                        break
                else:
                    if all(p.var in binding for p in model.params) and not model.extra:
                        yield model.call(binding)


def believed_place(thing: str, beliefs: State) -> tuple[str, tuple[str, ...]] | None:
    """The room the agent believes the thing is in (through what it is in or on and who
    holds it), and the closed containers around it, the outermost first; None when the
    beliefs do not lead to a room."""
    up: dict[str, tuple[str, str]] = {}
    for a in beliefs:
        if a.pred in PLACING and len(a.args) == 2:
            up[a.args[0]] = (a.pred, a.args[1])
        elif a.pred == HELD and len(a.args) == 2:
            up[a.args[1]] = (HELD, a.args[0])
        elif a.pred == "grabbed":
            up[a.args[0]] = (HELD, SELF)
    closed: list[str] = []
    current, seen = thing, {thing}
    while atom("location", current) not in beliefs:
        if current == SELF:
            return _room(beliefs), tuple(reversed(closed))
        link = up.get(current)
        if link is None or link[1] in seen:
            return None
        relation, current = link
        seen.add(current)
        if relation == "in" and atom("closed", current) in beliefs:
            closed.append(current)
    return current, tuple(reversed(closed))


def _room(beliefs: State) -> str:
    return next((a.args[1] for a in facts(beliefs, "at") if a.args[0] == SELF), "")


def _connections(beliefs: State) -> dict[str, list[str]]:
    links: dict[str, list[str]] = {}
    for a in sorted(facts(beliefs, "connected")):
        links.setdefault(a.args[0], []).append(a.args[1])
    return links


def _nearest(start: str, links: dict[str, list[str]]) -> Iterator[str]:
    """The rooms from `start` outwards, the nearest first (in the order of their names
    among those as near)."""
    seen, queue = {start}, deque([start])
    while queue:
        here = queue.popleft()
        yield here
        for room in links.get(here, ()):
            if room not in seen:
                seen.add(room)
                queue.append(room)


def _unplaced(entity: str, beliefs: State) -> bool:
    """Whether the entity is a thing or person the agent has not seen and does not
    believe to be anywhere."""
    if not _movable(entity, beliefs) or _seen(entity, beliefs):
        return False
    return believed_place(entity, beliefs) is None


def _movable(entity: str, beliefs: State) -> bool:
    """A thing or person (not the robot, not a room)."""
    return entity != SELF and (
        atom("object", entity) in beliefs or atom("person", entity) in beliefs
    )


def _seen(entity: str, beliefs: State) -> bool:
    return atom("visible", entity) in beliefs


def _in_view(place: str, beliefs: State) -> bool:
    """Whether the place is one the agent sees all of: the room it is in, or an open
    container or a surface in view (what is not in it there is nowhere in it)."""
    if atom("location", place) in beliefs:
        return place == _room(beliefs)
    return atom("visible", place) in beliefs and atom("closed", place) not in beliefs
