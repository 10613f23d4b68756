"""The taught tasks of the test suite (tests/test_dialogs.py), as data: how many instructor
utterances teach each one, how many it then needs to be repeated, and how long every
`Agent.tell` of it takes."""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass, field

from teachable.agent import Agent
from teachable.memory.store import Memory
from teachable.reasoning.search import DEFAULT_DEPTH
from teachable.world.atoms import parse_atom
from teachable.world.entities import World

DISCARD = ("Discard the soda.", "The goal is that the soda is in the garbage.")
TOUR = (
    "Lead a tour.",
    "Go to the main office.",
    "Say 'This is the main office.'",
    "Go to the copy room.",
    "Say 'Here is where you can print papers.'",
    "You are done.",
)
DELIVER = (
    "Deliver the package to David.",
    "The goal is that David is holding the package.",
    "Pick up the package.",
)


@dataclass(frozen=True)
class Repeat:
    """A repetition in a fresh world with the memory the teaching left: `lines` end with
    the command (the ones before it only set the scene, as "Go to the copy room."), and
    `check` is a fact it must leave true."""

    lines: tuple[str, ...]
    check: str


@dataclass(frozen=True)
class Dialog:
    name: str
    teach: tuple[str, ...]
    same: Repeat
    new: Repeat | None = None
    paper: int | None = None  # the utterances of the paper's figure, where it has one
    figure: str = ""
    before: tuple[str, ...] = ()  # what is taught or done first, not counted
    without_models: tuple[str, ...] = ()
    search_depth: int = DEFAULT_DEPTH
    needs: tuple[str, ...] = field(default=())  # the entities it names

    def fits(self, world: World) -> bool:
        return all(e in world.entities for e in self.needs)


DIALOGS: tuple[Dialog, ...] = (
    Dialog(
        "discard",
        DISCARD,
        Repeat(("Discard the soda.",), "in(soda, garbage)"),
        Repeat(("Discard the mug.",), "in(mug, garbage)"),
        paper=3,
        figure="Figure 2, at search depth 2",  # at the default depth the pick-up is planned
        needs=("soda", "garbage", "mug"),
    ),
    Dialog(
        "discard, search depth 2",
        (*DISCARD, "Pick up the soda."),
        Repeat(("Discard the soda.",), "in(soda, garbage)"),
        Repeat(("Discard the mug.",), "in(mug, garbage)"),
        paper=3,
        figure="Figure 2",
        search_depth=2,
        needs=("soda", "garbage", "mug"),
    ),
    Dialog(
        "tour",
        TOUR,
        Repeat(("Lead a tour.",), "at(self, copy-room)"),
        None,  # its one argument is the concept "tour": there is no other to give
        paper=6,
        figure="Figure 5",
        needs=("main-office", "copy-room"),
    ),
    Dialog(
        "deliver, without the pick-up model",
        DELIVER,
        Repeat(("Deliver the package to David.",), "holding(david, package)"),
        Repeat(("Go to the copy room.", "Deliver the soda to Bethany."), "holding(bethany, soda)"),
        paper=3,
        figure="Figure 6",
        without_models=("pick-up",),
        needs=("package", "david", "soda", "bethany", "copy-room"),
    ),
    Dialog(
        "bring (two arguments)",
        (
            "Bring the red box to the main office.",
            "The goal is that the box is in the main office.",
        ),
        Repeat(("Bring the red box to the main office.",), "in(box, main-office)"),
        Repeat(("Bring the stapler to the conference room.",), "in(stapler, conference-room)"),
        needs=("box", "main-office", "stapler", "conference-room"),
    ),
    Dialog(
        "secure (a goal that held from the start)",
        ("Secure the fridge.", "The goal is that the fridge is closed."),
        Repeat(
            ("Approach the fridge.", "Open the fridge.", "Secure the fridge."), "closed(fridge)"
        ),
        Repeat(
            ("Approach the pantry.", "Open the pantry.", "Secure the pantry."), "closed(pantry)"
        ),
        needs=("fridge", "pantry"),
    ),
    Dialog(
        "clean (a procedure over a learned task)",
        ("Clean the kitchen.", "Discard the mug.", "Close the fridge.", "You are done."),
        Repeat(("Clean the kitchen.",), "in(mug, garbage)"),
        None,  # its steps name the mug and the fridge as constants
        before=DISCARD,
        needs=("soda", "garbage", "mug", "fridge"),
    ),
    Dialog(
        "tidy (search over a learned task, depth 2)",
        ("Tidy the mug.", "The goal is that the mug is in the garbage."),
        Repeat(("Approach the fridge.", "Tidy the mug."), "in(mug, garbage)"),
        Repeat(("Approach the fridge.", "Tidy the package."), "in(package, garbage)"),
        before=(*DISCARD, "Pick up the soda.", "Approach the fridge."),
        search_depth=2,
        needs=("soda", "garbage", "mug", "package", "fridge"),
    ),
)


@dataclass
class Played:
    """One dialog played through: the time of every tell, and how the repeats went."""

    times: list[float] = field(default_factory=list)
    taught: bool = False
    same_questions: int | None = None
    same_done: bool = False
    new_questions: int | None = None
    new_done: bool = False


def _tell(agent: Agent, lines: Iterable[str], played: Played) -> int:
    """Tell each line, timing it; the number of questions the agent asked."""
    asked = 0
    for line in lines:
        start = time.perf_counter()
        events = agent.tell(line)
        played.times.append(time.perf_counter() - start)
        asked += sum(1 for e in events if e.type == "question")
    return asked


def _agent(world: World, memory: Memory, dialog: Dialog) -> Agent:
    return Agent(
        world=world,
        memory=memory,
        without_models=dialog.without_models,
        search_depth=dialog.search_depth,
    )


def play(dialog: Dialog, world: World) -> Played:
    """Teach the dialog in a fresh agent, then repeat it on the same and on new arguments,
    each in a fresh world with the memory the teaching left."""
    played = Played()
    memory = Memory()
    teacher = _agent(world, memory, dialog)
    _tell(teacher, dialog.before, played)
    _tell(teacher, dialog.teach, played)
    played.taught = not teacher.waiting and bool(teacher.learned_tasks())
    for which in ("same", "new"):
        repeat: Repeat | None = getattr(dialog, which)
        if repeat is None:
            continue
        agent = _agent(world, memory, dialog)
        asked = _tell(agent, repeat.lines, played)
        done = not agent.waiting and parse_atom(repeat.check) in agent.state
        setattr(played, f"{which}_questions", asked)
        setattr(played, f"{which}_done", done)
    memory.close()
    return played
