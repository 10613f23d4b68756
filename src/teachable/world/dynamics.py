"""What every domain's dynamics share: a table of primitives, each with the argument forms
it accepts and the function that runs it, the dispatch of a call through that table, and
refusals as values (never exceptions)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Generic, TypeVar

from teachable.world.calls import TaskCall
from teachable.world.entities import World
from teachable.world.simulator import Outcome

Form = tuple[tuple[str, str], ...]  # the (role, kind) of each argument, as TaskCall.signature
THING: Form = (("", "entity"),)
OK = Outcome(ok=True)

S = TypeVar("S")


def refuse(reason: str) -> Outcome:
    return Outcome(ok=False, reason=reason)


@dataclass(frozen=True)
class Primitive(Generic[S]):
    """A primitive task: the argument forms it accepts and the function that runs it."""

    forms: tuple[Form, ...]
    run: Callable[[S, TaskCall], Outcome]


def dispatch(
    simulator: S, primitives: Mapping[str, Primitive[S]], world: World, call: TaskCall
) -> Outcome:
    """Run a call with the primitive it names, or refuse it: an unknown task or form, or
    an entity the world does not have."""
    primitive = primitives.get(call.name)
    if primitive is None or call.signature[1] not in primitive.forms:
        return refuse(f"I don't know how to do {call}")
    unknown = [e for e in call.entities() if e not in world.entities]
    if unknown:
        return refuse(f"I don't know what '{unknown[0]}' is")
    return primitive.run(simulator, call)
