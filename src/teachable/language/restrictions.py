"""Noun phrases narrowed by where their thing is: "the mug that is on the table", "the book
on the desk", "the stapler from the copy room". A thing is where another is when the beliefs
place it there, directly or through what it is in or on (the mug on the table in the
kitchen is in the kitchen)."""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence

from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import Restriction
from teachable.world.atoms import Atom, State

PLACING = ("in", "on")
ANYWHERE = frozenset({"from", "off", "at", "inside", "within"})  # in or on, whichever holds
DEPTH = 4  # how many containers up a thing is followed


def located(
    thing: str, place: str, relation: str | None, beliefs: State, through: bool = True
) -> bool:
    """Whether the beliefs put `thing` `relation` `place` ("in", "on"; None for either),
    directly or (when `through`) through what it is in or on: a thing on a table in the
    kitchen is in the kitchen, but a block on a block on the table is not on the table."""
    here = thing
    for depth in range(DEPTH):
        parent = _parent(here, beliefs)
        if parent is None:
            return False
        pred, holder = parent
        if holder == place and (relation is None or relation == pred or depth > 0):
            return True
        if not through:
            return False
        here = holder
    return False


def _parent(thing: str, beliefs: State) -> tuple[str, str] | None:
    for pred in PLACING:
        for a in beliefs:
            if a.pred == pred and len(a.args) == 2 and a.args[0] == thing:
                return pred, a.args[1]
    return None


def is_locative(word: str, relations: Mapping[str, str]) -> bool:
    """Whether a preposition says where a thing is ("on", "from"), not where it goes."""
    return word in ANYWHERE or word in english().sources or relations.get(word) in PLACING


def placing(word: str, relations: Mapping[str, str]) -> str | None:
    """The placing predicate a locative preposition asks for; None when either will do."""
    pred = relations.get(word)
    anywhere = word in ANYWHERE or word in english().sources  # "out of the fridge"
    return None if anywhere or pred not in PLACING else pred


def narrow(
    candidates: Collection[str],
    place: str,
    relation: str | None,
    beliefs: State,
    through: bool = True,
) -> list[str]:
    """The candidates that are where the phrase says."""
    return sorted(c for c in candidates if located(c, place, relation, beliefs, through))


def hinted(
    candidates: Collection[str],
    narrowed: list[str],
    word: str,
    place: str,
    beliefs: State,
    types: Mapping[str, tuple[tuple[str, ...], ...]],
) -> tuple[list[str], tuple[Atom, ...]] | None:
    """ "the milk from the fridge", none believed there: the one thing the words name, when
    nothing is believed of where it is, for a place it comes "from" says where to look for
    it, not which one is meant ("Get the milk from the fridge." looks there first); with
    where it is then taken to be: on the place when the models put things on such a place
    (a surface), else in it. None when the place narrows the phrase as it is."""
    if narrowed or len(candidates) != 1 or word not in english().sources:
        return None
    thing = next(iter(candidates))
    if _parent(thing, beliefs) is not None:
        return None
    kinds = types.get("on", ((), ()))[1:2]
    surface = all(not k or any(Atom(t, (place,)) in beliefs for t in k) for k in kinds)
    return [thing], (Atom("on" if surface else "in", (thing, place)),)


def holding_up(candidates: Collection[str], thing: str, pred: str, beliefs: State) -> list[str]:
    """The candidates that `thing` is `pred` ("on"): "the block under the yellow block"."""
    return sorted(
        c for c in candidates if any(a.pred == pred and a.args == (thing, c) for a in beliefs)
    )


def unseen_there(
    words: Sequence[str], where: Sequence[Restriction], relations: Mapping[str, str]
) -> str:
    """A thing the agent does not see where the phrase says, said with that place: "a soda
    in the fridge", for "the soda out of the fridge" when the soda it knows is elsewhere."""
    said = messages.indefinite(words)
    for r in where:
        pred = relations.get(r.relation, r.relation)
        word = pred if pred in PLACING else english().source_places.get(r.relation, r.relation)
        said += f" {word} {r.place.text}"
    return said
