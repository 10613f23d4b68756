"""Words that say where a command is done, when that is where the robot is anyway: "Put it
down there." in the room it stands in is "Put it down." The room it is in is the domain's
computed value "current-location" (its lexicon's [values]); "here" and "there" are place
pronouns (referents.py)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace

from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase
from teachable.language.grounding import Grounded, Grounding, Unresolved
from teachable.reasoning.match import match
from teachable.world.atoms import State, parse_literal
from teachable.world.calls import Arg
from teachable.world.entities import Entity

CURRENT = "current-location"


def particle_before_place(
    frame: CommandFrame, is_place: Callable[[NounPhrase], bool]
) -> CommandFrame:
    """ "Put it down there": "down" is the verb's particle, not a preposition whose object is
    "there" (a place pronoun takes none)."""
    if frame.particle is not None:
        return frame
    particles = english().explaining.particles
    args = list(frame.args)
    for i, a in enumerate(args):
        if a.role in particles and isinstance(a.value, NounPhrase) and is_place(a.value):
            args[i] = replace(a, role="")
            return replace(frame, particle=a.role, args=tuple(args))
    return frame


def where_it_is(
    frame: CommandFrame,
    args: list[Arg],
    here: str | None,
    is_place: Callable[[NounPhrase], bool],
    entities: Mapping[str, Entity],
) -> list[Arg] | None:
    """The arguments without a place said as "here" or "there" with no preposition ("Wait
    here.", "Stay there."), when it names where the robot is: the room it is in, or a thing
    it was just at (not a room elsewhere: "wait there" is no wait here). None when no such
    place is said."""
    kept = [
        a
        for fa, a in zip(frame.args, args, strict=True)
        if fa.role
        or not isinstance(fa.value, NounPhrase)
        or not is_place(fa.value)
        or (a.value != here and a.value in entities and entities[a.value].kind == "location")
    ]
    return kept if len(kept) < len(args) else None


def here_is(np: NounPhrase, values: Mapping[str, str], beliefs: State) -> Grounding | None:
    """What "here" names: the room the robot is in, by the domain's value of that word
    (None for "there" and any other word without one)."""
    if np.head not in values:
        return None
    room = current_location(values, beliefs, np.head)
    return Grounded(room) if room is not None else Unresolved(np.text)


def current_location(values: Mapping[str, str], beliefs: State, name: str = CURRENT) -> str | None:
    """Where the robot is, by the domain's pattern for it (or the value `name`: "here");
    None when it has none."""
    pattern = values.get(name)
    if pattern is None:
        return None
    lit = parse_literal(pattern)
    var = next((a for a in lit.atom.args if a.startswith("?")), None)
    found = next(match((lit,), beliefs), None)
    return found[var] if found is not None and var is not None else None


def without_here(args: list[Arg], here: str | None) -> list[Arg] | None:
    """The arguments without the one that names the room the robot is in, if one does and
    others are left; never a destination ("Take the soda to the kitchen." in the kitchen is
    a task that takes things somewhere, not a pick-up)."""
    if here is None:
        return None
    goes = english().destinations
    kept = [a for a in args if not (a.kind == "entity" and a.value == here and a.role not in goes)]
    return kept if kept and len(kept) == len(args) - 1 else None
