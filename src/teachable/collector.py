"""Python's cycle collector while what lives as long as the agent is made.

Importing the package, loading the parser and making an agent allocate some hundred thousand
objects that live as long as the agent: the collector, run some 50 times meanwhile, finds
nothing to free, and each of its later full passes walks them all again. So it is paused
while they are made (`lasting`). The `teachable` program goes one step further: its process
is the agent's, so what its start made is frozen out of the collector's sight for good
(`gc.freeze`, which Python offers for this), which spares the one pass over all of it when
the collector resumes (over 10 ms) and every full pass after. A library user's process is
not the agent's, so there nothing is frozen."""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

_whole_process = False  # set by the `teachable` program: its process is the agent's


def whole_process() -> None:
    """The process is the `teachable` program's: what `lasting` makes is frozen."""
    global _whole_process
    _whole_process = True


@contextlib.contextmanager
def lasting() -> Iterator[None]:
    """The collector paused while the body makes what lives as long as the agent, then
    left as it was; in the program, what exists by then is frozen first."""
    collecting = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if _whole_process:
            gc.freeze()
        if collecting:
            gc.enable()
