"""The paraphrase suite of issue 10: sentences as a person who never read docs/language.md
would type them, each with the meaning it must get.

A case is told to a fresh agent (an in-memory memory): first its `context` lines, then the
`said` lines (the paraphrase, and the answers a person would give to the questions it
provokes, such as "Yes."). Its expected meaning is given in one of four ways:

- `canonical`: lines of the canonical wording (forms of README.md and docs/teaching.md, which
  work), told after the same context to another fresh agent; the paraphrase must have the same
  outcome (actions, task stack, what is learned, the world after);
- `answer`: regexes the agent's answer must match (`unlike`: regexes it must not match), with
  nothing learned, no task started and no action;
- `refused`: the agent must say it did not understand, or ask, and do nothing else;
- `starts`: the agent must start learning a new task of this name (its call naming each word
  of `starts_args`), with no action: the meaning of a verb it has no task for, which no
  canonical sentence can name without being the same sentence.

benchmarks/understanding.py runs the suite."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

CLASSES: dict[int, str] = {
    1: "requests and politeness",
    2: "goal forms",
    3: "several steps in one sentence",
    4: "pronouns and references",
    5: "richer noun phrases",
    6: "verbs and synonyms",
    7: "questions to the robot",
    8: "prerequisites of a command",
    9: "never learn from a misparse",
}
WORLDS = ("office", "tabletop")


@dataclass(frozen=True)
class Case:
    cls: int
    world: str
    context: tuple[str, ...]
    said: tuple[str, ...]
    canonical: tuple[str, ...] | None = None
    answer: tuple[str, ...] | None = None
    refused: bool = False
    starts: str | None = None
    starts_args: tuple[str, ...] = ()
    unlike: tuple[str, ...] = ()
    any_order: bool = False  # the canonical's actions may come in another order
    note: str = ""

    def __post_init__(self) -> None:
        given = [
            self.canonical is not None,
            self.answer is not None,
            self.refused,
            self.starts is not None,
        ]
        if sum(given) != 1:
            raise ValueError(f"{self.said}: give exactly one expected meaning")
        if self.cls not in CLASSES:
            raise ValueError(f"{self.said}: no class {self.cls}")
        if self.world not in WORLDS:
            raise ValueError(f"{self.said}: no world {self.world!r}")
        if not self.said:
            raise ValueError("a case says something")

    @property
    def class_name(self) -> str:
        return CLASSES[self.cls]

    @property
    def kind(self) -> str:
        if self.canonical is not None:
            return "canonical"
        if self.answer is not None:
            return "answer"
        return "refused" if self.refused else "starts"


Lines = str | Sequence[str]


def _lines(x: Lines) -> tuple[str, ...]:
    return (x,) if isinstance(x, str) else tuple(x)


def same(
    cls: int,
    said: Lines,
    canonical: Lines,
    ctx: Lines = (),
    world: str = "office",
    any_order: bool = False,
    note: str = "",
) -> Case:
    """The paraphrase `said` must do what `canonical` does after the same context."""
    return Case(
        cls,
        world,
        _lines(ctx),
        _lines(said),
        canonical=_lines(canonical),
        any_order=any_order,
        note=note,
    )


def answers(
    said: Lines,
    *patterns: str,
    ctx: Lines = (),
    world: str = "office",
    unlike: Sequence[str] = (),
    note: str = "",
) -> Case:
    """A question to the robot: the answer matches every pattern, and nothing changes."""
    return Case(
        7, world, _lines(ctx), _lines(said), answer=patterns, unlike=tuple(unlike), note=note
    )


def refuse(cls: int, said: Lines, ctx: Lines = (), world: str = "office", note: str = "") -> Case:
    """Not to be understood: the agent says so (or asks) and does nothing else."""
    return Case(cls, world, _lines(ctx), _lines(said), refused=True, note=note)


def starts(
    cls: int,
    said: Lines,
    name: str,
    *args: str,
    ctx: Lines = (),
    world: str = "office",
    note: str = "",
) -> Case:
    """The agent starts learning a new task `name` (its call naming `args`)."""
    return Case(cls, world, _lines(ctx), _lines(said), starts=name, starts_args=args, note=note)


# -- contexts -------------------------------------------------------------------------------

DISCARD = ("Discard the soda.", "The goal is that the soda is in the garbage.")
DELIVER = ("Deliver the package to David.", "The goal is that David is holding the package.")
TOUR = (
    "Lead a tour.",
    "Go to the main office.",
    "Say 'This is the main office.'",
    "Go to the copy room.",
    "Say 'Here is where you can print papers.'",
    "You are done.",
)
AT_FRIDGE = ("Approach the fridge.",)
FRIDGE_OPEN = ("Approach the fridge.", "Open the fridge.")
PANTRY_OPEN = ("Approach the pantry.", "Open the pantry.")
HOLDING_SODA = ("Pick up the soda.",)
SODA_AT_GARBAGE = ("Pick up the soda.", "Approach the garbage.")
MUG_AT_TABLE = ("Pick up the mug.", "Approach the table.")
IN_COPY_ROOM = ("Go to the copy room.",)
IN_MAIN_OFFICE = ("Go to the main office.",)
PACKAGE_TO_DAVID = ("Pick up the package.", "Find David.")
PACKAGE_TO_BETHANY = ("Pick up the package.", "Find Bethany.")
BOOK_TO_DAVID = ("Go to the main office.", "Pick up the book.")

# tabletop
T = "tabletop"
T_GREEN = ("Pick up the green block.",)
T_YELLOW = ("Pick up the yellow block.",)
T_PANTRY_OPEN = ("Open the pantry.",)


CASES: list[Case] = []

# -- 1. requests and politeness, at both ends -----------------------------------------------

CASES += [
    same(1, "Could you pick up the soda?", "Pick up the soda."),
    same(1, "Would you go to the copy room please?", "Go to the copy room."),
    same(1, "Can you please approach the fridge?", "Approach the fridge."),
    same(1, "Will you find David?", "Find David."),
    same(1, "I'd like you to open the fridge.", "Open the fridge.", AT_FRIDGE),
    same(1, "I need you to close the fridge.", "Close the fridge.", FRIDGE_OPEN),
    same(1, "I want you to discard the mug.", "Discard the mug.", DISCARD),
    same(1, "Let's go to the main office.", "Go to the main office."),
    same(1, "Hey robot, pick up the mug.", "Pick up the mug."),
    same(1, "OK, find Bethany.", "Find Bethany."),
    same(1, "Alright, turn left.", "Turn left."),
    same(1, "So, lead a tour.", "Lead a tour."),
    same(1, "Now approach the garbage.", "Approach the garbage."),
    same(1, "Then go to the kitchen.", "Go to the kitchen.", "Go to the hallway."),
    same(1, "Pick up the stapler, thanks.", "Pick up the stapler.", IN_COPY_ROOM),
    same(1, "Put down the soda, thank you.", "Put down the soda.", HOLDING_SODA),
    same(1, "Pick up the package for me.", "Pick up the package."),
    same(1, "Go to the conference room now.", "Go to the conference room."),
    same(1, "Find David right away.", "Find David."),
    same(1, "Please pick up the soda.", "Pick up the soda."),
    same(1, "Kindly approach the pantry.", "Approach the pantry."),
    same(1, "Could you please go to the copy room for me?", "Go to the copy room."),
    same(1, "Can you go to the main office, please?", "Go to the main office."),
    same(1, "Would you mind picking up the mug?", "Pick up the mug."),
    same(1, "Do you think you could find Bethany?", "Find Bethany."),
    same(1, "Please, could you open the pantry?", "Open the pantry.", ("Approach the pantry.",)),
    same(1, "I would like you to approach the garbage.", "Approach the garbage."),
    same(
        1,
        "Hey, can you put the soda in the garbage?",
        "Put the soda in the garbage.",
        SODA_AT_GARBAGE,
    ),
    same(1, "Robot, go to the hallway.", "Go to the hallway."),
    same(1, "Okay so now pick up the soda.", "Pick up the soda."),
    same(1, "Now, please, discard the mug.", "Discard the mug.", DISCARD),
    same(1, "Go ahead and pick up the package.", "Pick up the package."),
    same(1, "Just turn right.", "Turn right."),
    same(1, "Pick up the mug, would you?", "Pick up the mug."),
    same(
        1,
        "Give the package to David, please and thank you.",
        "Give the package to David.",
        PACKAGE_TO_DAVID,
    ),
    same(
        1,
        "Could you give the package to Bethany?",
        "Give the package to Bethany.",
        PACKAGE_TO_BETHANY,
    ),
    same(1, "Please say 'hello'.", "Say 'hello'."),
    same(1, "could you pick up the soda", "Pick up the soda."),
    same(1, "PLEASE GO TO THE COPY ROOM!", "Go to the copy room."),
    same(1, "I’d like you to find David.", "Find David."),
    same(1, "Let’s approach the fridge, shall we?", "Approach the fridge."),
    same(
        1, "Would you kindly put the mug on the table?", "Put the mug on the table.", MUG_AT_TABLE
    ),
    same(1, "Can you discard the soda please?", DISCARD[:1]),
    # inside a task being taught
    same(
        1,
        ("Could you go to the main office?", "You are done."),
        ("Go to the main office.", "You are done."),
        "Lead a tour.",
    ),
    same(
        1,
        ("Okay, go to the copy room now.", "Thanks, you're done."),
        ("Go to the copy room.", "You are done."),
        "Lead a tour.",
    ),
    same(1, "Alright, the goal is that the soda is in the garbage.", DISCARD[1:], DISCARD[:1]),
    # tabletop
    same(1, "Could you pick up the green block?", "Pick up the green block.", world=T),
    same(1, "Would you point to the red block please?", "Point to the red block.", world=T),
    same(1, "Can you please open the pantry?", "Open the pantry.", world=T),
    same(
        1,
        "I'd like you to put the yellow block on the table.",
        "Put the yellow block on the table.",
        T_YELLOW,
        world=T,
    ),
    same(1, "Hey robot, pick up the blue block.", "Pick up the blue block.", world=T),
    same(1, "OK, close the pantry.", "Close the pantry.", T_PANTRY_OPEN, world=T),
    same(
        1,
        "Please stack the red block on the blue block.",
        "Stack the red block on the blue block.",
        world=T,
    ),
    same(1, "Let's pick up the green block.", "Pick up the green block.", world=T),
    same(
        1,
        "Put the green block in the garbage, thanks!",
        "Put the green block in the garbage.",
        T_GREEN,
        world=T,
    ),
    same(1, "Point to the blue block for me.", "Point to the blue block.", world=T),
    same(
        1,
        "I need you to put the green block down right away.",
        "Put down the green block.",
        T_GREEN,
        world=T,
    ),
]

# -- 2. goals in every common form ----------------------------------------------------------

G_SODA = ("Discard the soda.",), "The goal is that the soda is in the garbage."
G_DAVID = ("Deliver the package to David.",), "The goal is that David is holding the package."
G_SHUT = (*FRIDGE_OPEN, "Secure the fridge."), "The goal is that the fridge is closed."
G_CHILL = ("Chill the soda.",), "The goal is that the soda is in the fridge."
G_BOX = (
    ("Bring the red box to the main office.",),
    "The goal is that the box is in the main office.",
)
G_OPEN = ("Prepare the pantry.",), "The goal is that the pantry is open."
G_BOTH = (
    ("Clear the kitchen.",),
    "The goal is that the soda is in the garbage and the mug is in the garbage.",
)
G_TABLE = ("Lay the table.",), "The goal is that the mug is on the table."
G_BETHANY = ("Serve Bethany.",), "The goal is that Bethany is holding the soda."
G_CLOSED = (
    (*FRIDGE_OPEN, *PANTRY_OPEN, "Secure the kitchen."),
    "The goal is that the fridge is closed and the pantry is closed.",
)
G_MIXED = (
    ("Ready the kitchen.",),
    "The goal is that the mug is on the table and the pantry is open.",
)
G_STACK = (
    ("Stack the red block on the blue block.",),
    "The goal is that the red block is on the blue block.",
)
G_STOW = ("Stow the green block.",), "The goal is that the green block is in the pantry."
G_BIN = ("Discard the blue block.",), "The goal is that the blue block is in the garbage."
G_T_SHUT = ("Open the pantry.", "Secure the pantry."), "The goal is that the pantry is closed."
G_T_BOTH = (
    ("Clean up the table.",),
    "The goal is that the yellow block is in the garbage and the green block is in the pantry.",
)


def goal(said: str, which: tuple[tuple[str, ...], str], world: str = "office") -> Case:
    ctx, canonical = which
    return same(2, said, canonical, ctx, world)


CASES += [
    goal("The only goal is that the soda is in the garbage.", G_SODA),
    goal("The soda should be in the garbage.", G_SODA),
    goal("The soda needs to be in the garbage.", G_SODA),
    goal("I want the soda in the garbage.", G_SODA),
    goal("I want the soda to be in the garbage.", G_SODA),
    goal("Make sure the soda is in the garbage.", G_SODA),
    goal("Make sure that the soda ends up in the garbage.", G_SODA),
    goal("The goal is to have the soda in the garbage.", G_SODA),
    goal("The goal is to get the soda into the garbage.", G_SODA),
    goal("The goal is to put the soda in the garbage.", G_SODA),
    goal("The soda ends up in the garbage.", G_SODA),
    goal("Your goal is that the soda is in the garbage.", G_SODA),
    goal("Goal: the soda is in the garbage.", G_SODA),
    goal("The goal's that the soda's in the garbage.", G_SODA),
    goal("the goal is that the soda is inside the garbage", G_SODA),
    goal("The soda has to be in the garbage.", G_SODA),
    goal("The goal is for the soda to be in the garbage.", G_SODA),
    goal("Your goal is to get the soda in the trash.", G_SODA),
    goal("The soda goes in the garbage.", G_SODA),
    goal("I’d like the soda to be in the garbage.", G_SODA),
    goal("When you're done, the soda should be in the garbage.", G_SODA),
    goal("The soda needs to go in the garbage.", G_SODA),
    goal("David should have the package.", G_DAVID),
    goal("The goal is that David has the package.", G_DAVID),
    goal("I want David to have the package.", G_DAVID),
    goal("Make sure David gets the package.", G_DAVID),
    goal("David needs to be holding the package.", G_DAVID),
    goal("The goal is that David's holding the package.", G_DAVID),
    goal("The package should end up with David.", G_DAVID),
    goal("The goal is for David to be holding the package.", G_DAVID),
    goal("Bethany should have the soda.", G_BETHANY),
    goal("The only goal is that Bethany is holding the soda.", G_BETHANY),
    goal("The fridge isn't open.", G_SHUT),
    goal("The goal is that the fridge is not open.", G_SHUT),
    goal("The fridge shouldn't be open.", G_SHUT),
    goal("Make sure the fridge is closed.", G_SHUT),
    goal("I want the fridge closed.", G_SHUT),
    goal("The goal is that the fridge isn’t open.", G_SHUT),
    goal("The pantry should be open.", G_OPEN),
    goal("The goal is that the pantry isn't closed.", G_OPEN),
    goal("I want the pantry to be open.", G_OPEN),
    goal("The soda should be in the fridge.", G_CHILL),
    goal("The goal is to have the soda in the fridge.", G_CHILL),
    goal("The box needs to end up in the main office.", G_BOX),
    goal("I want the box in the main office.", G_BOX),
    goal("The mug should be on the table.", G_TABLE),
    goal("The goal is to put the mug on the table.", G_TABLE),
    goal("The soda and the mug should be in the garbage.", G_BOTH),
    goal("The goal is that the soda is in the garbage, and the mug is in the garbage.", G_BOTH),
    goal("The goal is that the soda is in the garbage and that the mug is in the garbage.", G_BOTH),
    goal("The soda should be in the garbage as well as the mug.", G_BOTH),
    goal("I want the soda and the mug in the garbage.", G_BOTH),
    goal("The goal is that both the soda and the mug are in the garbage.", G_BOTH),
    goal("The fridge and the pantry shouldn't be open.", G_CLOSED),
    goal("The goal is that the fridge and the pantry aren't open.", G_CLOSED),
    goal("Make sure the fridge is closed and the pantry is closed.", G_CLOSED),
    goal("The mug should be on the table, and the pantry should be open.", G_MIXED),
    goal("The goal is that the mug's on the table and the pantry's open.", G_MIXED),
    # tabletop
    goal("The red block should be on the blue block.", G_STACK, T),
    goal("The only goal is that the red block is on top of the blue block.", G_STACK, T),
    goal("I want the red block on the blue block.", G_STACK, T),
    goal("The goal is to have the red block on the blue block.", G_STACK, T),
    goal("Make sure the red block ends up on the blue block.", G_STACK, T),
    goal("The green block needs to be in the pantry.", G_STOW, T),
    goal("Goal: green block in the pantry.", G_STOW, T),
    goal("The blue block should end up in the garbage.", G_BIN, T),
    goal("The goal's that the blue block's in the trash.", G_BIN, T),
    goal("The pantry shouldn't be open.", G_T_SHUT, T),
    goal("The goal is that the pantry isn't open.", G_T_SHUT, T),
    goal(
        "The yellow block should be in the garbage and the green block in the pantry.", G_T_BOTH, T
    ),
]
