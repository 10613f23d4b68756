"""English around the sentence forms, as data (english.toml beside this file): requests and
thanks, short forms, modal verbs. Read once, on first use."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from teachable import kept


@dataclass(frozen=True)
class Structure:
    """Words that make a command a loop, and noun phrases that stand for anything."""

    repeat: frozenset[str]
    sequence: frozenset[str]
    following: frozenset[str]
    steps: frozenset[str]
    times: frozenset[str]
    counts: dict[str, int]
    indefinite: frozenset[str]
    people: frozenset[str]  # of `indefinite`, those that stand for a person
    things: frozenset[str]
    every_placed: frozenset[str]  # "anything on the table": every thing there


@dataclass(frozen=True)
class Explaining:
    """Words of the explanations: particles that go after a pronoun ("pick it up"), and
    the words for any thing and for the thing just named, by the kind of entity."""

    particles: frozenset[str]
    pronouns: frozenset[str]
    anything: dict[str, str]
    pronoun: dict[str, str]

    def any_of(self, kind: str) -> str:
        return self.anything.get(kind, self.anything["default"])

    def pronoun_of(self, kind: str) -> str:
        return self.pronoun.get(kind, self.pronoun["default"])


@dataclass(frozen=True)
class Asking:
    """The first words that make a sentence a question to the robot: a question word, or
    an auxiliary verb with who it asks about after it ("Do you ...", "Shall we ...")."""

    wh: frozenset[str]
    auxiliaries: frozenset[str]
    never_commands: frozenset[str]  # "is", "did": no command starts with these
    subjects: frozenset[str]
    finished: frozenset[str]  # "Are you done?"
    existential: frozenset[str]  # "Is there a mug ...?" is "Is a mug ...?"
    copulas: frozenset[str]
    values: tuple[tuple[str, ...], ...]  # "What is the storage location of ...?"
    embedding: tuple[tuple[str, ...], ...]  # "Tell me where the soda is."
    infinitive: frozenset[str]  # "how to ...", after those
    hands: frozenset[str]  # "your hand": where the robot holds a thing
    empty: frozenset[str]  # "Is your hand empty?"
    holding: frozenset[str]  # "Are you carrying anything?"
    places: frozenset[str]  # "this room": where the robot stands
    timeless: frozenset[str]  # "currently": nothing, inside a question
    here_words: frozenset[str]  # "nearby": "here", at the end of a question
    where_tails: frozenset[str]  # "Where are you located?": "Where are you?"
    places_asked: frozenset[str]  # "where": the question words that ask for a place
    went: frozenset[str]  # "Where did the soda go?"
    empty_handed: frozenset[str]  # "Are you empty-handed?"
    full: frozenset[str]  # "Is your hand full?"
    busy: frozenset[str]  # "Are you busy?"
    learning: frozenset[str]  # "Are you learning something?"


@dataclass(frozen=True)
class Social:
    """Phrases said to be friendly ("Thank you.", "Hi", "Good job."), by kind, the kind to
    reply to first when several are said; and the names for the robot said beside them."""

    kinds: tuple[tuple[str, tuple[tuple[str, ...], ...]], ...]  # kind -> its phrases, longest first
    names: tuple[tuple[str, ...], ...]
    before_commands: frozenset[str]  # the kinds that may open a command ("Hello, ...")

    @functools.cached_property
    def by_first(self) -> dict[str, list[tuple[str, tuple[str, ...]]]]:
        """The phrases (with their kinds) by their first word, longest first."""
        out: dict[str, list[tuple[str, tuple[str, ...]]]] = {}
        for kind, phrases in self.kinds:
            for phrase in phrases:
                out.setdefault(phrase[0], []).append((kind, phrase))
        for found in out.values():
            found.sort(key=lambda kp: -len(kp[1]))
        return out


@dataclass(frozen=True)
class English:
    openers: tuple[tuple[str, ...], ...]  # longest first
    closers: tuple[tuple[str, ...], ...]
    additions: tuple[tuple[str, ...], ...]  # "too", "also": one more goal of the last task
    contractions: dict[str, str]
    embedded_contractions: dict[str, str]  # "you're": "you are", in "tell me what you're ..."
    copula_s: frozenset[str]
    gerund_openers: tuple[tuple[str, ...], ...]
    end_openers: tuple[tuple[str, ...], ...]  # "When you're done, <goal>": no command after
    modals: frozenset[str]
    yes: frozenset[str]
    no: frozenset[str]
    phrasal_verbs: dict[str, str]
    light_verbs: frozenset[str]
    speaker: frozenset[str]
    sources: frozenset[str]
    destinations: frozenset[str]  # roles of where a thing goes ("to")
    source_places: dict[str, str]  # "out of the fridge": in it, "off the table": on it
    perceiving: frozenset[str]
    wishes: frozenset[str]  # "Would you like a soda?" asks
    dative: str
    clauses: dict[tuple[str, ...], bool]  # the word opening a clause -> its step is first
    clause_not: frozenset[str]  # verbs of clauses that say no step
    structure: Structure
    mind: dict[str, frozenset[str]]  # the agent's own steps: their verbs
    explaining: Explaining
    durations: dict[str, int]  # a unit of time -> its seconds
    lasting: dict[str, frozenset[str]]  # "interrupt", "resume": their verbs
    narrating: dict[str, frozenset[str]]  # "You pick up the soda.", "Step 1: ..."
    taking_back: dict[str, tuple[str, ...]]  # "That's not right.": read as "No."
    again: frozenset[str]  # "Do it again.": the last command as it was
    condition_openers: frozenset[str]  # "if", "while": a condition said before its step
    condition_phrases: tuple[tuple[str, ...], ...]  # the same, whole: "so long as"
    conditions_asking: frozenset[str]  # "Check if ...": an "if" that asks whether
    conditions_there: dict[str, str]  # "Go to the copy room if it is there": "in" it
    ending_states: frozenset[str]  # "The cleaning is finished.": the task at hand is over
    asking: Asking
    social: Social
    together: frozenset[str]  # "them": all the things named together
    object_states: dict[str, frozenset[str]]  # "keep", "leave": a state after the object
    back: frozenset[str] = frozenset()  # "back" in "Turn it back on": left out
    back_before: frozenset[str] = frozenset()  # the words after which it is
    emphasis: frozenset[str] = frozenset()  # "right" in "Wait right here": left out
    emphasis_before: frozenset[str] = frozenset()  # before "here" and "there"

    @functools.cached_property
    def opening(self) -> dict[str, tuple[tuple[str, ...], ...]]:
        """The openers by their first word, longest first: a sentence is matched against the
        few that can open it."""
        return _by_word(self.openers, 0)

    @functools.cached_property
    def closing(self) -> dict[str, tuple[tuple[str, ...], ...]]:
        """The closers by their last word, longest first."""
        return _by_word(self.closers, -1)


def _by_word(
    phrases: tuple[tuple[str, ...], ...], at: int
) -> dict[str, tuple[tuple[str, ...], ...]]:
    out: dict[str, list[tuple[str, ...]]] = {}
    for phrase in phrases:  # longest first, and so they stay
        out.setdefault(phrase[at], []).append(phrase)
    return {word: tuple(found) for word, found in out.items()}


@functools.cache
def english() -> English:
    data = kept.toml(Path(__file__).with_name("english.toml").read_text(encoding="utf-8"))

    def phrases(key: str, table: dict[str, list[str]] = data) -> tuple[tuple[str, ...], ...]:
        split = {tuple(p.lower().split()) for p in table[key]}
        return tuple(sorted(split, key=lambda p: (-len(p), p)))

    social = data["social"]

    return English(
        openers=phrases("openers"),
        closers=phrases("closers"),
        additions=phrases("additions"),
        contractions={k.lower(): v for k, v in data["contractions"].items()},
        embedded_contractions={k.lower(): v for k, v in data["embedded_contractions"].items()},
        copula_s=frozenset(data["copula_s"]["followed_by"]),
        gerund_openers=phrases("gerund_openers"),
        end_openers=phrases("end_openers"),
        modals=frozenset(data["modals"]),
        yes=frozenset(data["yes"]),
        no=frozenset(data["no"]),
        phrasal_verbs={k.lower(): v for k, v in data["phrasal_verbs"].items()},
        light_verbs=frozenset(data["light_verbs"]),
        speaker=frozenset(data["speaker"]),
        sources=frozenset(data["sources"]),
        destinations=frozenset(data["destinations"]),
        source_places=dict(data["source_places"]),
        perceiving=frozenset(data["perceiving"]),
        wishes=frozenset(data["wishes"]),
        dative=str(data["dative"]),
        clauses={
            tuple(k.split()): bool(v) for k, v in data["clauses"].items() if isinstance(v, bool)
        },
        clause_not=frozenset(data["clauses"]["not_steps"]),
        mind={k: frozenset(v) for k, v in data["mind"].items()},
        durations={k.lower(): int(v) for k, v in data["durations"].items()},
        lasting={k: frozenset(v) for k, v in data["lasting"].items()},
        narrating={k: frozenset(v) for k, v in data["narrating"].items()},
        taking_back={k: tuple(p.lower() for p in v) for k, v in data["taking_back"].items()},
        again=frozenset(p.lower() for p in data["again"]["whole"]),
        condition_openers=frozenset(p[0] for p in phrases("openers", data["conditions"])),
        condition_phrases=phrases("openers", data["conditions"]),
        conditions_asking=frozenset(data["conditions"]["asking"]),
        conditions_there=dict(data["conditions"]["there"]),
        ending_states=frozenset(data["ending"]["states"]),
        asking=Asking(
            **{
                k: frozenset(v)
                for k, v in data["asking"].items()
                if k not in ("values", "embedding")
            },
            values=phrases("values", data["asking"]),
            embedding=phrases("embedding", data["asking"]),
        ),
        social=Social(
            kinds=tuple((kind, phrases(kind, social)) for kind in social),
            names=phrases("names", data["social_use"]),
            before_commands=frozenset(data["social_use"]["before_commands"]),
        ),
        together=frozenset(data["together"]),
        object_states={k: frozenset(v) for k, v in data["object_states"].items()},
        back=frozenset(data["back"]["words"]),
        back_before=frozenset(data["back"]["before"]),
        emphasis=frozenset(data["emphasis"]["words"]),
        emphasis_before=frozenset(data["emphasis"]["before"]),
        structure=Structure(
            **{k: frozenset(v) for k, v in data["structure"].items() if k != "counts"},
            counts={k: int(v) for k, v in data["structure"]["counts"].items()},
        ),
        explaining=Explaining(
            particles=frozenset(data["explaining"]["particles"]),
            pronouns=frozenset(data["explaining"]["pronouns"]),
            anything=dict(data["explaining"]["anything"]),
            pronoun=dict(data["explaining"]["pronoun"]),
        ),
    )


def seconds_in(determiner: str | None, words: tuple[str, ...]) -> int | None:
    """ "an hour", "a minute", "a moment": the seconds of one unit said with an article;
    None for any other words."""
    if determiner in ("a", "an", "one") and len(words) == 1:
        return seconds_of(1, words[0])
    return None


def seconds_of(value: float, unit: str | None) -> int | None:
    """How many seconds "two minutes" is; None when the unit is no unit of time."""
    factor = english().durations.get(unit or "")
    return None if factor is None else round(value * factor)
