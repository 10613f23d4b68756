"""What the agent reports: each utterance, question, message, action and error."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True, slots=True)
class Event:
    """`action` events (one per primitive executed in the world, never for internal
    simulation) also carry the primitive's `name` and `args`."""

    type: str
    text: str
    name: str | None = None
    args: tuple[str, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": self.type, "text": self.text}
        if self.type == "action":
            out["name"] = self.name
            out["args"] = list(self.args)
        return out
