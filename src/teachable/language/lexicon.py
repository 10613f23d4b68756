"""A domain's words: which verb phrases name its primitive tasks, and which words name the
relations of goal clauses. Read from the domain's lexicon.toml (see docs/domains.md)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import Any

from teachable import kept
from teachable.errors import DomainError
from teachable.language.frames import CommandFrame
from teachable.world.calls import Arg

# Sentences the agent offers as examples in its help; a domain gives its own in its
# lexicon's [examples] table, with the names of its world's things.
EXAMPLES = {
    "command": "<verb> the <thing>.",
    "goal": "The goal is that the <thing> is in the <place>.",
    "task": "<new verb> the <thing>.",
}


def _frozen(d: Mapping[str, str]) -> Mapping[str, str]:
    return MappingProxyType(dict(d))


@dataclass(frozen=True)
class VerbSense:
    """One way of naming a primitive: "go to X" names go-to(X)."""

    task: str
    words: frozenset[str]
    roles: Mapping[str, str] = field(default_factory=lambda: _frozen({}))
    double_object: str | None = None
    # Only with the one who speaks as its first object: "Show me the red block." points to
    # it, while "Show the blocks." is a task to learn.
    speaker: bool = False
    phrases: Mapping[str, str] = field(default_factory=lambda: _frozen({}))
    example: str = ""  # a sentence that commands it, for "What can you do?"


@dataclass(frozen=True)
class Lexicon:
    verbs: tuple[VerbSense, ...]
    prepositions: Mapping[str, str]
    relations: Mapping[str, str]
    robot_relations: Mapping[str, str]
    complements: Mapping[str, str] = field(default_factory=lambda: _frozen({}))
    # A state word that is also a relation word: "the light is on" (switched on), as against
    # "the mug is on the table".
    states: Mapping[str, str] = field(default_factory=lambda: _frozen({}))
    # Relation words that name a predicate with its two things the other way round: "the
    # package is with David" is holding(david, package), "the block under the yellow block"
    # the one the yellow block is on.
    inverse: Mapping[str, str] = field(default_factory=lambda: _frozen({}))
    # Values the agent computes from what it believes: "the current location" is the
    # room it is in (`current-location = "at(self, ?x)"`), for "Remember ... as ...".
    values: Mapping[str, str] = field(default_factory=lambda: _frozen({}))
    examples: Mapping[str, str] = field(default_factory=lambda: _frozen(EXAMPLES))
    # Nouns for a kind of the world file's tables: with `room = "location"`, "What rooms are
    # there?" counts every location (one table per room), not the two whose id ends in "room".
    kinds: Mapping[str, str] = field(default_factory=lambda: _frozen({}))

    def senses(self, verb_phrase: str) -> list[VerbSense]:
        return [v for v in self.verbs if verb_phrase in v.words]

    def particle_reading(
        self, frame: CommandFrame, args: Sequence[Arg]
    ) -> tuple[str, list[Arg]] | None:
        """The command's verb phrase and arguments with the word right after its verb read
        as the verb's particle ("Turn on the light.": "turn on", the light; "Look around.":
        "look around"), when the two are one of these verb phrases; None otherwise."""
        particled = frame.particled()
        if particled is None or not self.senses(particled.verb_phrase):
            return None
        if len(particled.args) < len(args):  # a lone word
            return particled.verb_phrase, list(args[1:])
        return particled.verb_phrase, [replace(args[0], role=""), *args[1:]]

    def role(self, preposition: str) -> str:
        return self.prepositions.get(preposition, preposition)

    def phrase(self, task: str, roles: tuple[str, ...]) -> str | None:
        """The English template of a primitive call, such as "put {0} in {1}"."""
        key = "_".join(r for r in roles if r)
        for v in self.verbs:
            if v.task == task:
                return v.phrases.get(key) or (None if key else v.phrases.get(""))
        return None

    @property
    def words(self) -> frozenset[str]:
        out: set[str] = set()
        for v in self.verbs:
            for w in v.words:
                out.update(w.split())
        out.update(self.prepositions)
        out.update(self.relations)
        return frozenset(out)


def load_lexicon(path: Path) -> Lexicon:
    try:
        data: dict[str, Any] = kept.toml(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:  # ValueError: tomllib's TOMLDecodeError, or not UTF-8
        raise DomainError(f"{path}: cannot read the lexicon: {e}") from e
    verbs = []
    for i, raw in enumerate(data.get("verb", [])):
        if "task" not in raw or "words" not in raw:
            raise DomainError(f"{path}: verb {i + 1} needs 'task' and 'words'")
        phrases = {"": raw.get("phrase", raw["task"])}
        phrases.update(
            {k.removeprefix("phrase_"): v for k, v in raw.items() if k.startswith("phrase_")}
        )
        verbs.append(
            VerbSense(
                task=raw["task"],
                words=frozenset(raw["words"]),
                roles=_frozen(raw.get("roles", {})),
                double_object=raw.get("double_object"),
                speaker=bool(raw.get("speaker", False)),
                phrases=_frozen(phrases),
                example=raw.get("example", ""),
            )
        )
    return Lexicon(
        verbs=tuple(verbs),
        prepositions=_frozen(data.get("prepositions", {})),
        relations=_frozen(data.get("relations", {})),
        robot_relations=_frozen(data.get("robot_relations", {})),
        complements=_frozen(data.get("complements", {})),
        states=_frozen(data.get("states", {})),
        inverse=_frozen(data.get("inverse_relations", {})),
        values=_frozen(data.get("values", {})),
        examples=_frozen({**EXAMPLES, **data.get("examples", {})}),
        kinds=_frozen(data.get("kinds", {})),
    )
