"""Task calls in English, for the agent's messages: "put the soda in the garbage", "deliver
the package to David", "lead a tour". Primitives use their lexicon's templates; learned
tasks are said as they were commanded: the verb, then each argument after its role."""

from __future__ import annotations

import re
from collections.abc import Collection

from teachable.language import messages
from teachable.language.lexicon import Lexicon
from teachable.world.calls import TaskCall
from teachable.world.entities import World

_ONE = re.compile(r"\b(1|one) ([a-z]+s)\b")


def _one(found: re.Match[str]) -> str:
    singular = messages.english().singular_noun(found.group(2))
    return (
        f"{found.group(1)} {singular}" if isinstance(singular, str) and singular else found.group(0)
    )


class Phrasing:
    def __init__(self, world: World, lexicon: Lexicon, primitives: Collection[object]) -> None:
        self.world = world
        self.lexicon = lexicon
        self.primitives = primitives  # the signatures of the primitive tasks

    def phrase(self, call: TaskCall) -> str:
        template = self.lexicon.phrase(call.name, tuple(a.role for a in call.args))
        if template is not None and call.signature in self.primitives:
            try:
                said = template.format(*(self.value(a.value, a.kind, bare=True) for a in call.args))
                return _ONE.sub(_one, said)  # "drive forward 1 meter", not "1 meters"
            except (IndexError, KeyError):
                pass  # a template that does not fit its task: say it the general way
        words = [call.name.replace("-", " ")]
        for a in call.args:
            shown = self.value(a.value, a.kind)
            words.append(f"{a.role} {shown}" if a.role else shown)
        return " ".join(words)

    def action(self, call: TaskCall) -> str:
        """What the robot reports doing: "I pick up the soda.", "I say 'Hello.'"."""
        phrase = self.phrase(call)
        return messages.say("action", phrase=phrase) if phrase[-1:].isalnum() else f"I {phrase}"

    def entity(self, entity: str) -> str:
        """How to say a thing: "the kitchen", "David"."""
        return self.value(entity, "entity")

    def value(self, value: str, kind: str, bare: bool = False) -> str:
        """One argument: a thing by its name, a text in quotes, a concept with its article
        (unless `bare`, as primitives' templates want: "turn left")."""
        if kind == "text":
            return f"'{value}'"
        if kind == "entity" and value in self.world.entities:
            return self.world.entities[value].describe()
        if kind == "concept" and not bare:
            return messages.indefinite(value.split("-"))
        return value
