"""What the facts the instructor told mean to noun phrases: a thing is also named by the
kinds and properties it was told to have ("the utensil" is the fork, after "The fork is a
utensil."), and "David's mug" is the mug told to be David's ("The mug is David's.").

The relation a possessive names is the domain's: its lexicon's `[relations]` maps "'s" to a
predicate (`belongs-to` in the shipped domains; `belongs-to(mug, david)`)."""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import replace

from teachable.language import messages
from teachable.language.frames import NounPhrase
from teachable.language.grounding import Ambiguous, Grounded, Grounding, Unowned
from teachable.world.atoms import Atom, State
from teachable.world.entities import Entity

POSSESSIVE = "'s"  # "David's office": the word of the lexicon's relation for it


def owner_word(word: str) -> str | None:
    """ "david's" -> "david"; None for a word that is no possessive."""
    if word.endswith(POSSESSIVE) and len(word) > len(POSSESSIVE):
        return word[: -len(POSSESSIVE)]
    return None


def possessive(np: NounPhrase) -> tuple[NounPhrase, NounPhrase] | None:
    """ "David's green mug" -> (David, the green mug): the owner's phrase and the thing's;
    None when no word before the head is a possessive. The determiner goes with the owner
    ("the cook's mug")."""
    marks = [i for i, w in enumerate(np.modifiers) if owner_word(w) is not None]
    if not marks:
        return None
    last = marks[-1]
    words = np.text.split()
    cut = len(words) - (len(np.modifiers) - last) - 1  # the owner's last word in the text
    if cut < 0 or owner_word(words[cut].lower()) is None:
        return None
    owner_words = (*np.modifiers[:last], owner_word(np.modifiers[last]) or "")
    owner = NounPhrase(
        " ".join([*words[:cut], words[cut][: -len(POSSESSIVE)]]),
        owner_words[-1],
        owner_words[:-1],
        np.determiner,
    )
    rest = np.modifiers[last + 1 :]
    thing = NounPhrase(" ".join(words[cut + 1 :]), np.head, rest, "the", np.where)
    return owner, thing


def with_told(entities: Mapping[str, Entity], facts: Collection[Atom]) -> Mapping[str, Entity]:
    """The entities, each with the one-place facts told of it (utensil(fork)) among its
    categories, so that they name it."""
    extra: dict[str, list[str]] = {}
    for a in sorted(facts):
        if len(a.args) == 1 and a.args[0] in entities:
            extra.setdefault(a.args[0], []).append(a.pred)
    if not extra:
        return entities
    out = dict(entities)
    for x, preds in extra.items():
        e = out[x]
        out[x] = replace(
            e, categories=(*e.categories, *(p for p in preds if p not in e.categories))
        )
    return out


def owned(
    np: NounPhrase,
    split: tuple[NounPhrase, NounPhrase],
    ground: Callable[[NounPhrase], Grounding],
    relation: str,
    beliefs: State,
) -> Grounding:
    """ "David's mug" (`np`, `split` into David and the mug): of the things the words of
    the mug fit, the one the beliefs hold to be David's (`relation`: belongs-to)."""
    owner_np, thing = split
    owner = ground(owner_np)
    if not isinstance(owner, Grounded):
        return owner
    g = ground(thing)
    if not isinstance(g, Grounded | Ambiguous):
        return g
    pool = [g.entity] if isinstance(g, Grounded) else list(g.candidates)
    mine = [c for c in pool if Atom(relation, (c, owner.entity)) in beliefs]
    if len(mine) == 1:
        return Grounded(mine[0])
    return Ambiguous(np, tuple(mine)) if mine else Unowned(owner.entity, thing)


def unowned(g: Unowned, entities: Mapping[str, Entity]) -> str:
    """ "I don't know which office is David's."."""
    owner = entities[g.owner].describe()
    return messages.say("unowned", what=" ".join(g.phrase.words), owner=owner)


class Naming:
    """The world's entities as the facts told that last name them, worked out again only
    when those facts change; the predicates they use join `arity` (known from then on)."""

    def __init__(
        self,
        entities: Mapping[str, Entity],
        told: Callable[[], Collection[Atom]],
        arity: dict[str, int],
    ) -> None:
        self.world = entities
        self.told = told
        self.arity = arity
        self._told: frozenset[Atom] = frozenset()
        self._entities = entities

    def entities(self) -> Mapping[str, Entity]:
        told = frozenset(self.told())
        if told != self._told:
            self._told, self._entities = told, with_told(self.world, told)
            for a in told:
                self.arity.setdefault(a.pred, len(a.args))
        return self._entities
