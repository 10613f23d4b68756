"""Things named together, and "them" for all of them: after "Open the fridge and the
pantry." (the same command on a second thing), "Close them." closes both, each in turn, not
only the last one named. The group is the things the last commands joined by "and" were
done to (referents.py keeps it); any other command starts it anew.

"them" is written out as the name of each thing ("the fridge", "the pantry"), so that the
sentence is heard as the steps it stands for, only where each name grounds to its thing
alone; otherwise "them" stays the last thing named, as before."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

from teachable.errors import ParseFailure
from teachable.language.english import english
from teachable.language.frames import CommandFrame, FrameArg, NounPhrase, StepsFrame
from teachable.language.parser import parse_noun_phrase
from teachable.world.entities import Entity


def each_of(
    frame: CommandFrame,
    group: Sequence[str],
    entities: Mapping[str, Entity],
    names: Callable[[NounPhrase], str | None],
) -> StepsFrame | None:
    """The command once for each thing of the group, when one of its objects is "them" and
    the group has several; None otherwise. `names` grounds a phrase (None when it names no
    one thing)."""
    if len(group) < 2:
        return None
    at = next((i for i, a in enumerate(frame.args) if _plural(a)), None)
    if at is None:
        return None
    steps: list[CommandFrame] = []
    for entity in group:
        np = _phrase(entities.get(entity))
        if np is None or names(np) != entity:
            return None
        args = list(frame.args)
        args[at] = FrameArg(frame.args[at].role, np)
        steps.append(CommandFrame(frame.text, frame.verb, frame.particle, tuple(args), bool(steps)))
    return StepsFrame(frame.text, tuple(steps))


def _plural(arg: FrameArg) -> bool:
    v = arg.value
    return (
        isinstance(v, NounPhrase)
        and v.determiner is None
        and not v.modifiers
        and v.head in english().together
    )


def _phrase(entity: Entity | None) -> NounPhrase | None:
    """The noun phrase of a thing's name: "the fridge"."""
    if entity is None:
        return None
    try:
        return parse_noun_phrase(entity.describe())
    except ParseFailure:
        return None
