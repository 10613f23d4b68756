"""teachable: an interactive task learning agent that learns goal-based, procedural and
blended tasks from one dialog (after Mininger & Laird, "Interactively Learning a Blend of
Goal-Based and Procedural Tasks")."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from teachable.agent import Agent
    from teachable.events import Event

__all__ = ["Agent", "Event"]
__version__ = "0.1.0"


def __getattr__(name: str) -> object:
    """`teachable.Agent` and `teachable.Event`, imported when first asked for (PEP 562), so
    that the `teachable` program can import the agent its own way (see `collector`)."""
    if name not in __all__:
        raise AttributeError(f"module 'teachable' has no attribute {name!r}")
    from teachable import collector

    with collector.lasting():
        from teachable.agent import Agent
        from teachable.events import Event
    found: object = {"Agent": Agent, "Event": Event}[name]
    return found
