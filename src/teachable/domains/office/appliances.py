"""The office's liquids and devices: what the water cooler, the sink, the buttons and the
lights do (the primitives press, switch-on, switch-off, pour and fill).

A liquid is an object with the property `liquid`. Water and coffee sit in their sources (the
water cooler, the coffee machine: objects with the property `source`), and a source gives the
liquids in it; a source with the property `tap` (the sink) gives water too. The milk and the
juice are their own cartons: grabbable liquids, poured as they are. A `vessel` (the mug, the
glass) holds liquids: `contains(mug, water)` is kept as a fact, and so is `contains(source,
liquid)` for what each source gives, for ever; `empty(vessel)` is derived (a vessel that
contains nothing). A `drain` (the sink) takes what is poured into it. A `pressable` button on
a source fills every vessel standing in that source. A `switchable` thing (a light, the
printer) is `switched-on` or `switched-off`, off at the start."""

from __future__ import annotations

import functools

from teachable.domains.office.building import Building
from teachable.world.atoms import WILDCARD, Atom, atom
from teachable.world.calls import TaskCall
from teachable.world.dynamics import OK, refuse
from teachable.world.entities import SELF
from teachable.world.simulator import Outcome

TAP_GIVES = "water"  # the category of the liquid a tap gives


class Appliances(Building):
    """Liquids, sources, buttons and switches, over the building's facts."""

    def _appliance_facts(self) -> list[Atom]:
        """The facts of the start that a world file does not say: what each source gives,
        and every switchable thing switched off."""
        entities = self.world.entities
        out = [atom("switched-off", x) for x in entities if self._has(x, "switchable")]
        for x in entities:
            up = self._up(x)
            if up is not None and self._has(x, "liquid") and self._has(up, "source"):
                out.append(atom("contains", up, x))
        tap_water = [x for x in entities if self._has(x, "liquid") and self._has(x, TAP_GIVES)]
        for x in entities:
            if self._has(x, "tap") and self._has(x, "source"):
                out.extend(atom("contains", x, w) for w in tap_water)
        return out

    def contents(self, x: str) -> list[str]:
        """The liquids x contains, in order."""
        return sorted(a.args[1] for a in self._state if a.pred == "contains" and a.args[0] == x)

    @functools.cached_property
    def _vessels(self) -> tuple[str, ...]:
        return tuple(x for x in self.world.entities if self._has(x, "vessel"))

    def _empty(self, among: frozenset[str] | None = None) -> set[Atom]:
        """empty(v) for each vessel (of `among`, if given) that contains nothing."""
        full = {a.args[0] for a in self._facts("contains")}
        return {
            atom("empty", v)
            for v in self._vessels
            if v not in full and (among is None or v in among)
        }

    def _fill_with(self, vessel: str, liquids: list[str]) -> None:
        self._change(add=[atom("contains", vessel, liquid) for liquid in liquids])

    # -- the primitives ------------------------------------------------------------------------

    def _press(self, call: TaskCall) -> Outcome:
        b = call.args[0].value
        if not self._has(b, "pressable"):
            return refuse(f"{self._describe(b)} can't be pressed")
        if b not in self.visible():
            return refuse(f"I don't see {self._describe(b)}")
        device = self._up(b)
        if self.near() not in (b, device):
            return refuse(f"I am not near {self._describe(b)}")
        if device is not None and self._has(device, "source"):
            for v in sorted(self._standing_in(device)):
                self._fill_with(v, self.contents(device))
        return OK

    def _standing_in(self, device: str) -> set[str]:
        return {
            a.args[0]
            for a in self._state
            if a.pred == "in" and a.args[1] == device and self._has(a.args[0], "vessel")
        }

    def _switch_on(self, call: TaskCall) -> Outcome:
        return self._switch(call.args[0].value, "on")

    def _switch_off(self, call: TaskCall) -> Outcome:
        return self._switch(call.args[0].value, "off")

    def _switch(self, x: str, becomes: str) -> Outcome:
        was = "off" if becomes == "on" else "on"
        if not self._has(x, "switchable"):
            return refuse(f"{self._describe(x)} can't be switched {becomes}")
        if x not in self.visible():
            return refuse(f"I don't see {self._describe(x)}")
        if atom(f"switched-{becomes}", x) in self._state:
            return refuse(f"{self._describe(x)} is already {becomes}")
        self._change(delete=[atom(f"switched-{was}", x)], add=[atom(f"switched-{becomes}", x)])
        return OK

    def _pour(self, call: TaskCall) -> Outcome:
        o, d = call.args[0].value, call.args[1].value
        if self.grabbed() != o:
            return refuse(f"I am not holding {self._describe(o)}")
        if not (self._has(o, "vessel") or self._has(o, "liquid")):
            return refuse(f"{self._describe(o)} is nothing to pour")
        if d == o:
            return refuse(f"I can't pour {self._describe(o)} into itself")
        if not (self._has(d, "vessel") or self._has(d, "drain")):
            return refuse(f"I can't pour anything into {self._describe(d)}")
        if d not in self.visible():
            return refuse(f"I don't see {self._describe(d)}")
        if self.near() != d:
            return refuse(f"I am not near {self._describe(d)}")
        poured = self.contents(o) if self._has(o, "vessel") else [o]
        self._change(delete=[atom("contains", o, WILDCARD)] if self._has(o, "vessel") else [])
        if self._has(d, "vessel"):
            self._fill_with(d, poured)  # down a drain, it is gone
        return OK

    def _fill(self, call: TaskCall) -> Outcome:
        v, liquid = call.args[0].value, call.args[1].value
        if not self._has(v, "vessel"):
            return refuse(f"{self._describe(v)} can't be filled")
        if not self._has(liquid, "liquid"):
            return refuse(f"{self._describe(liquid)} is not something to fill it with")
        if self.grabbed() != v:
            return refuse(f"I am not holding {self._describe(v)}")
        if liquid in self.contents(v):
            return refuse(f"{self._describe(v)} already has {self._describe(liquid)} in it")
        source = self._source_of(liquid)
        if source is None:
            return refuse(f"I know of nowhere to get {self._describe(liquid)}")
        room, _ = self.place(source)
        path = self.route(self.room, room) or []
        self._move_along(path)
        self._change(delete=[atom("near", SELF, WILDCARD)], add=[atom("near", SELF, source)])
        self._fill_with(v, [liquid])
        return Outcome(ok=True, path=tuple(path)) if path else OK

    def _source_of(self, liquid: str) -> str | None:
        """Where the robot fills a vessel with the liquid: the source it is near, else one in
        view, else the nearest one in the building (the first by name of those as near)."""
        sources = [
            s
            for s in sorted(self.world.entities)
            if self._has(s, "source") and liquid in self.contents(s)
        ]
        near, seen = self.near(), self.visible()
        for choice in ([s for s in sources if s == near], [s for s in sources if s in seen]):
            if choice:
                return choice[0]
        routes = [(self.route(self.room, self.place(s)[0]), s) for s in sources]
        reachable = [(len(path), s) for path, s in routes if path is not None]
        return min(reachable)[1] if reachable else None
