"""Variabilization: entities replaced by the slots they fill."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from teachable.world.atoms import Literal
from teachable.world.calls import Arg, TaskCall


def inverse(binding: Mapping[str, str]) -> dict[str, str]:
    """entity -> slot, the first slot winning when one entity fills two."""
    out: dict[str, str] = {}
    for var, value in binding.items():
        out.setdefault(value, var)
    return out


def general_call(call: TaskCall, binding: Mapping[str, str]) -> TaskCall:
    """A subtask over slots: entities and concepts that fill a slot become that slot;
    anything else (main-office, a text to say) stays a constant."""
    back = inverse(binding)
    return TaskCall(
        call.name,
        tuple(
            Arg(a.role, back[a.value], a.kind)
            if a.kind in ("entity", "concept") and a.value in back
            else a
            for a in call.args
        ),
    )


def general_literals(
    literals: Iterable[Literal], binding: Mapping[str, str]
) -> tuple[Literal, ...]:
    back = inverse(binding)
    return tuple(sorted({lit.substitute(back) for lit in literals}))
