"""Working memory: what the agent perceives now, and what it last saw of things out of view.

Perception only shows what is in view; the agent remembers where it last saw the rest (the
milk it put in the pantry stays in the pantry after the door is closed). A memory is dropped
when the thing comes into view again, or when the agent looks where the thing was and it is
no longer there. The words of perception that every domain shares are used here: visible,
and the placing relations in and on, holding, and closed.

What the instructor tells of things out of view ("The milk is in the fridge.") is believed
the same way, until perception says otherwise (`tell`); events (the meeting) are heard of
wherever the agent is; what it tells that lasts ("The fork
is a utensil.", semantic memory) is part of every belief (`know`)."""

from __future__ import annotations

from collections.abc import Iterable

from teachable.reasoning.match import StateIndex, adopt
from teachable.world.atoms import Atom, State
from teachable.world.entities import SELF
from teachable.world.layered import Layered, over

PLACING = frozenset({"in", "on"})
HELD = "holding"  # holding(person, thing): what the person holds is seen with the thing


class WorkingMemory:
    def __init__(self, static: State) -> None:
        self.static = static
        self.remembered: frozenset[Atom] = frozenset()
        self.known: frozenset[Atom] = frozenset()  # told facts that last
        self.told: frozenset[Atom] = frozenset()  # the memories told, not seen
        # what of the static facts the looks below read (none, in the shipped worlds)
        self._looked = frozenset(a for a in static if a.pred in ("visible", "at", "closed"))
        # events are heard of wherever the agent is: perception says what holds of them, and
        # what the instructor told of one stands
        self.events = frozenset(a.args[0] for a in static if a.pred == "event")
        self.index: StateIndex | None = None  # of the last beliefs, made from the one before
        self._perceived: State | None = None  # what they were believed from (None: told since)
        self._about = Remembered()  # the memories by what they are about, for `_believed`

    def update(self, perceived: State) -> State:
        """The beliefs now, with their index (for matching, and for `facts`) made from the
        index of the beliefs before: in a large world most of the atoms stay the same. The
        same perception, with nothing told since, gives the same beliefs."""
        if perceived is self._perceived and self.index is not None:
            return adopt(self.index).state
        beliefs = self._believed(perceived)
        self._perceived = perceived
        self.index = StateIndex(beliefs) if self.index is None else self.index.changed(beliefs)
        adopt(self.index)
        return beliefs

    def _believed(self, perceived: State) -> State:
        """The beliefs now: the perception, plus the memories it does not contradict."""
        # Perception holds every static fact of the world: only the rest is looked at, one
        # pass in Python over what changes rather than over the whole world.
        own = over(perceived, self.static)  # what perception added, when it says so
        dynamic = (perceived - self.static if own is None else own) | (self._looked & perceived)
        visible = {a.args[0] for a in dynamic if a.pred == "visible"}
        here = {a.args[1] for a in dynamic if a.pred == "at" and a.args[0] == SELF}
        closed = {a.args[0] for a in dynamic if a.pred == "closed"}

        def still_believed(a: Atom) -> bool:
            if a.args[0] in self.events:
                return a in self.told
            if a.args[0] in visible or (a.pred == HELD and a.args[1] in visible):
                return False  # perception says what holds of it now
            if a.pred in PLACING and len(a.args) == 2:
                place = a.args[1]
                looked = place in here or (place in visible and place not in closed)
                return not looked  # it would be in view if it were still there
            return True

        fresh = {
            a
            for a in dynamic
            if a not in self.static and a.pred != "visible" and SELF not in a.args and a.args
        }
        # only the memories about what is in view, or placed where it looks, may go: the
        # rest stay (a robot that walked a building remembers thousands of things)
        places = here | {p for p in visible if p not in closed}
        doubted = self._about.doubted(self.remembered, self.events, visible, places)
        gone = {a for a in doubted if not still_believed(a)}
        self.remembered = self._about.changed(self.remembered, gone, fresh)
        self.told = (self.told & self.remembered) - fresh
        if self.remembered <= perceived and not self.known:
            return perceived
        if own is not None:  # kept as the static facts and the rest, as perception is
            return Layered(self.static, own.union(self.remembered, self.known))
        return perceived | self.remembered | self.known

    def tell(self, add: Iterable[Atom] = (), retract: Iterable[Atom] = ()) -> None:
        """Believe what the instructor told of things out of view, in place of the memories
        it replaces (`retract`: patterns, "_" for any entity); `update` makes it a belief."""
        self._perceived = None
        patterns = list(retract)
        kept = {a for a in self.remembered if not any(p.matches(a) for p in patterns)}
        self.remembered = frozenset(kept | set(add))
        self.told = (self.told & self.remembered) | frozenset(add)

    def know(self, facts: Iterable[Atom]) -> None:
        """The told facts that last, believed from now on beside what is perceived."""
        self._perceived = None
        self.known = frozenset(facts)


class Remembered:
    """An index of a set of memories by what they are about: the thing itself (its first
    argument), the thing held (of `holding`) and the place (of `in` and `on`). Made again
    when the memories are other than those it was made for (`tell`), else kept up to date
    from what changed."""

    def __init__(self) -> None:
        self._for: frozenset[Atom] = frozenset()
        self._of: dict[str, set[Atom]] = {}  # by first argument
        self._held: dict[str, set[Atom]] = {}  # holding(p, x), by x
        self._placed: dict[str, set[Atom]] = {}  # in(x, y) and on(x, y), by y
        self._bare: set[Atom] = set()  # atoms with no argument (none, in the shipped worlds)

    def doubted(
        self,
        remembered: frozenset[Atom],
        events: frozenset[str],
        visible: set[str],
        places: set[str],
    ) -> set[Atom]:
        """The memories `still_believed` may drop: those about an event, about a thing in
        view, of what a thing in view holds, and of what is in or on a place looked at.
        For every other memory it keeps it."""
        if remembered is not self._for:
            self._index(remembered)
        out = set(self._bare)
        subjects = events if len(events) < len(self._of) else self._of.keys() & events
        for keys, index in ((subjects, self._of), (visible, self._of), (visible, self._held)):
            for x in keys:
                out.update(index.get(x, ()))
        for place in places:
            out.update(self._placed.get(place, ()))
        return out

    def changed(
        self, remembered: frozenset[Atom], gone: set[Atom], fresh: set[Atom]
    ) -> frozenset[Atom]:
        """`(remembered - gone) | fresh`, with the index following."""
        if remembered is not self._for:
            self._index(remembered)
        out = (remembered - gone) | fresh
        for a in gone - fresh:
            self._put(a, add=False)
        for a in fresh - remembered:
            self._put(a, add=True)
        self._for = out
        return out

    def _index(self, remembered: frozenset[Atom]) -> None:
        self._of, self._held, self._placed, self._bare = {}, {}, {}, set()
        for a in remembered:
            self._put(a, add=True)
        self._for = remembered

    def _put(self, a: Atom, add: bool) -> None:
        if not a.args:
            _file(self._bare, a, add)
            return
        _keyed(self._of, a.args[0], a, add)
        if len(a.args) == 2 and a.pred == HELD:
            _keyed(self._held, a.args[1], a, add)
        if len(a.args) == 2 and a.pred in PLACING:
            _keyed(self._placed, a.args[1], a, add)


def _file(atoms: set[Atom], a: Atom, add: bool) -> None:
    if add:
        atoms.add(a)
    else:
        atoms.discard(a)


def _keyed(index: dict[str, set[Atom]], key: str, a: Atom, add: bool) -> None:
    if add:
        atoms = index.get(key)
        if atoms is None:
            index[key] = {a}
        else:
            atoms.add(a)
    elif key in index:
        index[key].discard(a)
        if not index[key]:
            del index[key]
