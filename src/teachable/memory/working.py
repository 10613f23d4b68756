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
        self.remembered = frozenset(fresh | {a for a in self.remembered if still_believed(a)})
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
