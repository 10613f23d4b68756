"""Grounding noun phrases to the entities the agent knows of, or to concepts.

Outcomes are values: an entity, a concept word, or one of the reasons a phrase could not be
grounded (an unknown word, nothing like it here, several things that fit)."""

from __future__ import annotations

from collections.abc import Collection, Mapping
from dataclasses import dataclass
from functools import lru_cache

from teachable.language.adjectives import same_as
from teachable.language.frames import NounPhrase
from teachable.language.messages import english
from teachable.language.spelling import near
from teachable.language.wordlists import english_words
from teachable.world.entities import SELF, Entity

DEFINITE = frozenset({"the", "this", "that", "my", "your", "these", "those"})
ROBOT_WORDS = frozenset({"you", "yourself", "robot"})
PRONOUN_HEADS = frozenset({"one", "thing", "object", "it"})
ENGLISH_ZIPF = 1.0  # words rarer than this in English are taken as unknown words


@dataclass(frozen=True, slots=True)
class Grounded:
    entity: str

    def kind(self, entities: Mapping[str, Entity]) -> str:
        """An argument's kind: "entity" for a thing (or a value not known yet, `?x`), "text"
        for words held as a value ("the message": 'Bethany says hi')."""
        text = self.entity not in entities and not self.entity.startswith("?")
        return "text" if text else "entity"


@dataclass(frozen=True, slots=True)
class Concept:
    word: str


@dataclass(frozen=True, slots=True)
class UnknownWord:
    word: str
    near: str = ""  # the known word it is most like ("kitchen" for "kichen"), if any


@dataclass(frozen=True, slots=True)
class Unseen:
    phrase: NounPhrase


@dataclass(frozen=True, slots=True)
class Ambiguous:
    phrase: NounPhrase
    candidates: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class Unresolved:
    """A pronoun ("it", "there") with nothing named before it to refer to."""

    word: str


@dataclass(frozen=True, slots=True)
class Unowned:
    """ "David's office" when no office is known to be David's (language/known.py)."""

    owner: str
    phrase: NounPhrase  # the thing's words: "office"


Grounding = Grounded | Concept | UnknownWord | Unseen | Ambiguous | Unresolved | Unowned


@lru_cache(maxsize=4096)
def is_english(word: str) -> bool:
    plain = word.isascii() and word.isalpha()  # wordfreq's frequency is that of the word
    known = english_words(ENGLISH_ZIPF) if plain else None
    if known is not None:
        return word.lower() in known
    from wordfreq import zipf_frequency  # imported on first use: about 90 ms

    return zipf_frequency(word, "en") >= ENGLISH_ZIPF


def _fits(entity: Entity, words: Collection[str]) -> bool:
    return set(words) <= entity.words


_WORD_INDEXES: list[tuple[Mapping[str, Entity], dict[str, list[Entity]]]] = []


def word_index(entities: Mapping[str, Entity]) -> dict[str, list[Entity]]:
    """The entities (other than the robot) of each word, in the world's order: made once
    for a world's entities, by the interpreter when the agent is made (for 10,000 things it
    takes milliseconds, which the first phrase grounded took before)."""
    index = next((i for known, i in _WORD_INDEXES if known is entities), None)
    if index is None:
        index = {}
        for e in entities.values():
            if e.kind != "robot":
                for w in e.words:
                    index.setdefault(w, []).append(e)
        _WORD_INDEXES[:] = [(entities, index), *_WORD_INDEXES[:3]]
    return index


def _described_by(entities: Mapping[str, Entity], words: Collection[str]) -> list[Entity]:
    """The entities (other than the robot) that every word describes, in the world's order:
    found through the word index, so that a phrase is grounded among thousands of things
    without testing each."""
    index = word_index(entities)
    if not words:
        return [e for e in entities.values() if e.kind != "robot"]
    rarest = min((index.get(w, []) for w in words), key=len)
    return [e for e in rarest if _fits(e, words)]


def ground_noun_phrase(
    np: NounPhrase,
    entities: Mapping[str, Entity],
    visible: Collection[str],
    vocabulary: Collection[str],
    among: Collection[str] | None = None,
) -> Grounding:
    """The entity `np` refers to. Visible entities win over ones elsewhere; `among`
    restricts the choice (the answer to "Which one do you mean?")."""
    if np.head in ROBOT_WORDS and not np.modifiers:
        return Grounded(SELF)
    words = [w for w in np.words if w not in PRONOUN_HEADS] or list(np.words)
    candidates = [e for e in _described_by(entities, words) if among is None or e.id in among]
    pool: list[Entity] = []  # every entity it may be: needed only when none fits the words
    if not candidates:
        pool = [e for e in entities.values() if e.kind != "robot"]
        pool = pool if among is None else [e for e in pool if e.id in among]
    if not candidates and all("-" in w or w in vocabulary for w in words):
        joined = "-".join(words)
        candidates = [e for e in pool if e.id == joined or joined in e.words]
    if not candidates and len(words) > 1:
        candidates = _compound(words, pool)
    if not candidates and len(words) > 1:  # "the big block": the large one
        candidates = _synonymous(words, pool)
    if not candidates and np.determiner in DEFINITE:  # "the person": a kind of entity
        *rest, head = words
        candidates = [e for e in pool if e.kind == head and _fits(e, rest)]
    if len(candidates) > 1:
        exact = [e for e in candidates if " ".join(words) in (n.lower() for n in e.names)]
        seen = [e for e in candidates if e.id in visible]
        for narrower in (exact, seen, [e for e in exact if e.id in visible]):
            if len(narrower) == 1:
                return Grounded(narrower[0].id)
        return Ambiguous(np, tuple(sorted(e.id for e in candidates)))
    if candidates:
        return Grounded(candidates[0].id)
    misspelled = _misspelled(words, vocabulary, pool) if among is None else None
    if misspelled is not None:  # "the kichen", "teh soda": never a concept, nor unseen
        return misspelled
    if np.determiner not in DEFINITE and among is None:
        return Concept(np.head if not np.modifiers else "-".join(np.words))
    if among is None and _plural_of_known(words, pool):  # "the blocks": a kind, as a concept
        return Concept("-".join(words))
    for w in words:
        if w not in vocabulary and not is_english(w):
            return UnknownWord(w)
    return Unseen(np)


def _misspelled(
    words: list[str], vocabulary: Collection[str], pool: Collection[Entity]
) -> UnknownWord | None:
    """The first word that names nothing and is nearly a known word (spelling.py), unless
    the words are the plural of known things ("the staplers")."""
    unknown = [w for w in words if w not in vocabulary and "-" not in w]
    for w in unknown:
        close = near(w, vocabulary)
        if close is not None and not _plural_of_known(words, pool):
            return UnknownWord(w, close)
    return None


def _compound(words: list[str], pool: Collection[Entity]) -> list[Entity]:
    """A compound noun no thing is named by: "the kitchen table" (a room's word before the
    thing's: the table), "the trash can" (a thing's own word before a word for what it is:
    the trash). Properties never go: "the red mug" is no mug when no mug is red."""
    rooms = {w for e in pool if e.kind == "location" for w in e.words}
    rest = [w for w in words if w not in rooms]
    if rest and len(rest) < len(words):
        found = [e for e in pool if e.kind != "location" and _fits(e, rest)]
        if found:
            return found
    *modifiers, _ = words
    properties = {p for e in pool for p in e.properties}
    if modifiers and modifiers[-1] not in properties:
        return [e for e in pool if _fits(e, modifiers) and e.kind != "location"]
    return []


def _synonymous(words: list[str], pool: Collection[Entity]) -> list[Entity]:
    """The things the words fit with each modifier no thing has put in another word of the
    same sense (WordNet's adjectives: "big" for "large")."""
    known = {w for e in pool for w in e.words}
    *modifiers, head = words
    options: list[set[str]] = []
    for w in modifiers:
        options.append({w} if w in known else set(same_as(w) & known))
        if not options[-1]:
            return []
    return [e for e in pool if head in e.words and all(o & e.words for o in options)]


def _plural_of_known(words: list[str], pool: Collection[Entity]) -> bool:
    """Whether the words name known things in the plural: "blocks", "red blocks", "boxes",
    "knives" (the singular of the head word from inflect)."""
    *rest, head = words
    singular = english().singular_noun(head)
    if not isinstance(singular, str) or not singular:
        return False  # not a plural
    return any(_fits(e, [*rest, singular]) for e in pool)


def distinguishing(
    ids: Collection[str], entities: Mapping[str, Entity], unseen: Collection[str] = ()
) -> list[str]:
    """How to tell the candidates apart in a question: "the red box", "the blue box".
    `unseen` are properties one cannot see (grabbable, openable: what the models test),
    which would not help the instructor tell which is which."""
    shared = set.intersection(*(set(entities[i].properties) for i in ids)) if ids else set()
    out = []
    for i in sorted(ids):
        e = entities[i]
        base = e.describe()
        named = set(base.lower().split())  # "the red block" needs no second "red"
        extra = [p for p in e.properties if p not in shared and p not in unseen and p not in named]
        if extra and base.startswith("the "):
            base = "the " + " ".join(extra) + " " + base[4:]
        out.append(base if extra or base not in out else f"{base} ({e.id})")
    return out
