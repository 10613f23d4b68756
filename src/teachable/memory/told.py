"""How a fact the instructor tells stands against what the agent perceives right now: seen
to hold, seen otherwise, or out of view (then it may be believed).

Perception shows everything of a thing in view (where it is, whether it is open), and the
robot's own state (where it is, what it holds, what it is near, what it sees); it shows what
is in a place it looks into (the room it is in, an open container in view) and what a person
in view holds. The words used are those of perception that every domain shares, as in
working.py: visible, in, on, holding and closed."""

from __future__ import annotations

import enum

from teachable.world.atoms import Literal, State
from teachable.world.entities import SELF

PLACING = frozenset({"in", "on"})
HELD = "holding"
OWN = frozenset({"visible", "grabbed", "arm-free"})  # the robot's own perception


class Verdict(enum.Enum):
    SEEN = "seen"  # perception shows it holds: nothing to learn
    UNLIKE = "unlike"  # perception shows otherwise: answer with what is seen
    OUT_OF_VIEW = "out of view"  # perception says nothing of it: it may be believed


def about(lit: Literal) -> str:
    """The thing a fact is about: what is held for holding(p, x), else its first argument."""
    a = lit.atom
    return a.args[1] if a.pred == HELD and len(a.args) == 2 else a.args[0]


def judge(lit: Literal, perceived: State) -> Verdict:
    """Whether perception shows the literal to hold, shows otherwise, or cannot tell."""
    present = lit.atom in perceived
    if present:
        return Verdict.SEEN if lit.positive else Verdict.UNLIKE
    if not observable(lit, perceived):
        return Verdict.OUT_OF_VIEW
    return Verdict.UNLIKE if lit.positive else Verdict.SEEN


def observable(lit: Literal, perceived: State) -> bool:
    """Whether perception would show the fact if it held."""
    a = lit.atom
    if SELF in a.args or a.pred in OWN:
        return True
    visible = {b.args[0] for b in perceived if b.pred == "visible"}
    if about(lit) in visible:
        return True
    if len(a.args) != 2 or a.pred not in (*PLACING, HELD):
        return False
    place = a.args[0] if a.pred == HELD else a.args[1]
    here = {b.args[1] for b in perceived if b.pred == "at" and b.args[0] == SELF}
    closed = {b.args[0] for b in perceived if b.pred == "closed"}
    return place in here or (place in visible and (a.pred == HELD or place not in closed))
