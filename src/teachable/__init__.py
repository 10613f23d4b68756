"""teachable: an interactive task learning agent that learns goal-based, procedural and
blended tasks from one dialog (after Mininger & Laird, "Interactively Learning a Blend of
Goal-Based and Procedural Tasks")."""

import gc

# Importing the package makes about 100 classes and the objects that live as long as the
# process: the cycle collector, run some 50 times meanwhile, finds nothing to free. It is
# paused while the package imports (a few milliseconds of every start) and left as it was.
_collecting = gc.isenabled()
gc.disable()
try:
    from teachable.agent import Agent
    from teachable.events import Event
finally:
    if _collecting:
        gc.enable()

__all__ = ["Agent", "Event"]
__version__ = "0.1.0"
