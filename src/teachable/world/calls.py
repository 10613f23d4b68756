"""A task call: a task (primitive or learned) with its arguments, as executed or proposed."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass


@dataclass(frozen=True, order=True, slots=True)
class Arg:
    """One argument: `role` is "" for the direct object, else its preposition ("to", "in").

    `value` is an entity id, a concept word ("tour"), a text to say, or a number (as text)."""

    role: str
    value: str
    kind: str = "entity"

    def readable(self, naming: Callable[[str], str] | None = None) -> str:
        """`soda`, `to: david`, `'Hello.'`; with a naming (atoms.Naming), a variable as it
        names it."""
        variable = self.value.startswith("?")
        if variable and naming is not None:
            shown = naming(self.value)
        else:
            shown = f"'{self.value}'" if self.kind == "text" and not variable else self.value
        return f"{self.role}: {shown}" if self.role else shown


@dataclass(frozen=True, order=True, slots=True)
class TaskCall:
    """`pick-up(soda)`, `put-down(soda, in: garbage)`, `say('Hello.')`."""

    name: str
    args: tuple[Arg, ...] = ()

    def __str__(self) -> str:
        return self.readable()

    def readable(self, naming: Callable[[str], str] | None = None) -> str:
        """`put-down(soda, in: garbage)`; with a naming, each variable as it names it."""
        return f"{self.name}({', '.join(a.readable(naming) for a in self.args)})"

    @property
    def signature(self) -> tuple[str, tuple[tuple[str, str], ...]]:
        """Name and argument structure (roles and kinds): what identifies a task."""
        return self.name, tuple((a.role, a.kind) for a in self.args)

    def entities(self) -> tuple[str, ...]:
        return tuple(a.value for a in self.args if a.kind == "entity")

    def substitute(self, binding: Mapping[str, str]) -> TaskCall:
        return TaskCall(
            self.name,
            tuple(Arg(a.role, binding.get(a.value, a.value), a.kind) for a in self.args),
        )
