"""teachable: an interactive task learning agent that learns goal-based, procedural and
blended tasks from one dialog (after Mininger & Laird, "Interactively Learning a Blend of
Goal-Based and Procedural Tasks")."""

from teachable.agent import Agent
from teachable.events import Event

__all__ = ["Agent", "Event"]
__version__ = "0.1.0"
