"""Words that say where a command is done, when that is where the robot is anyway: "Put it
down there." in the room it stands in is "Put it down." The room it is in is the domain's
computed value "current-location" (its lexicon's [values]); "here" and "there" are place
pronouns (referents.py)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace

from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase
from teachable.reasoning.match import match
from teachable.world.atoms import State, parse_literal
from teachable.world.calls import Arg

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


def current_location(values: Mapping[str, str], beliefs: State) -> str | None:
    """Where the robot is, by the domain's pattern for it; None when it has none."""
    pattern = values.get(CURRENT)
    if pattern is None:
        return None
    lit = parse_literal(pattern)
    var = next((a for a in lit.atom.args if a.startswith("?")), None)
    found = next(match((lit,), beliefs), None)
    return found[var] if found is not None and var is not None else None


def without_here(args: list[Arg], here: str | None) -> list[Arg] | None:
    """The arguments without the one that names the room the robot is in, if one does and
    others are left."""
    if here is None:
        return None
    kept = [a for a in args if not (a.kind == "entity" and a.value == here)]
    return kept if kept and len(kept) == len(args) - 1 else None
