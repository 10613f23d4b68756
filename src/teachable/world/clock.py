"""The world's simulated clock: what time it is, and how long each primitive takes.

Time never passes in real time (`teachable run` never sleeps): the clock moves when the
robot acts, by what the world file says the primitive takes, when it waits, and when a `!`
line sets it ("! It is 9:00.", "! Ten minutes pass."). Times are seconds since midnight."""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from teachable.world.calls import TaskCall

DAY = 24 * 3600
_TIME = re.compile(r"(\d{1,2})(?::(\d{2}))?\s*(am|pm|a\.m\.|p\.m\.)?", re.IGNORECASE)


@dataclass(frozen=True, slots=True)
class ClockSpec:
    """A world file's `[clock]`: the start time, the seconds a primitive takes unless
    `takes` names it, and `takes` (primitive name -> seconds)."""

    start: int = 8 * 3600
    step: int = 10
    takes: Mapping[str, int] = field(default_factory=lambda: MappingProxyType({}))

    def seconds(self, call: TaskCall) -> int:
        """How long doing the call takes. A wait for a number of seconds takes that long."""
        if call.name == "wait":
            for arg in call.args:
                if arg.kind == "number":
                    return max(0, round(float(arg.value)))
        return self.takes.get(call.name, self.step)


class Clock:
    """The time now in one simulated world."""

    def __init__(self, spec: ClockSpec) -> None:
        self.spec = spec
        self.now = spec.start

    def tick(self, call: TaskCall) -> None:
        """A primitive was done: the time it took passes."""
        self.now += self.spec.seconds(call)

    def wait(self, seconds: int) -> None:
        self.now += max(0, seconds)

    def set(self, time_of_day: int) -> None:
        """The clock says `time_of_day` now: later today, or tomorrow if that is earlier."""
        day = self.now - self.now % DAY
        later = day + time_of_day
        self.now = later if later >= self.now else later + DAY


def parse_time(text: str) -> int | None:
    """Seconds since midnight for "8:15", "8:15 am", "2 pm", "14:05"; None if it is not one."""
    found = _TIME.fullmatch(text.strip())
    if found is None:
        return None
    hours, minutes, half = int(found.group(1)), int(found.group(2) or 0), found.group(3)
    if found.group(2) is None and half is None:
        return None  # a bare number is not a time
    if minutes > 59 or hours > 23 or (half and not 1 <= hours <= 12):
        return None
    if half is not None:
        hours = hours % 12 + (12 if half.lower().startswith("p") else 0)
    return hours * 3600 + minutes * 60


def time_text(seconds: int) -> str:
    """ "8:15" for a time of day (or a time on a later day: the hour and minute)."""
    of_day = seconds % DAY
    return f"{of_day // 3600}:{of_day % 3600 // 60:02d}"


def duration_text(seconds: int) -> str:
    """ "2 minutes", "1 hour and 5 minutes", "30 seconds"."""
    hours, rest = divmod(max(0, seconds), 3600)
    minutes, secs = divmod(rest, 60)
    parts = [
        f"{n} {unit}{'' if n == 1 else 's'}"
        for n, unit in ((hours, "hour"), (minutes, "minute"), (secs, "second"))
        if n
    ]
    return " and ".join(parts) if parts else "no time"
