"""The paraphrase suite of issue 10: sentences as a person who never read docs/language.md
would type them, each with the meaning it must get.

A case is told to a fresh agent (an in-memory memory): first its `context` lines, then the
`said` lines (the paraphrase, and the answers a person would give to the questions it
provokes, such as "The green one." to "Which one do you mean?"), then `confirm` (such as
"Yes."), only if the agent ends asking a yes/no question ("Do you mean discard?"). Its
expected meaning is given in one of four ways:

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

from dialogs import DISCARD, TOUR  # the taught tasks of the suite's dialogs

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
    confirm: str | None = None  # the reply to a yes/no question, told only if one is asked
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
    confirm: str | None = None,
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
        confirm=confirm,
        note=note,
    )


def answers(
    said: Lines,
    *patterns: str,
    ctx: Lines = (),
    world: str = "office",
    unlike: Sequence[str] = (),
    note: str = "",
    cls: int = 7,
) -> Case:
    """A question to the robot (class 7 unless said): the answer matches every pattern, and
    nothing changes."""
    return Case(
        cls, world, _lines(ctx), _lines(said), answer=patterns, unlike=tuple(unlike), note=note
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
    confirm: str | None = None,
    note: str = "",
) -> Case:
    """The agent starts learning a new task `name` (its call naming `args`)."""
    return Case(
        cls,
        world,
        _lines(ctx),
        _lines(said),
        starts=name,
        starts_args=args,
        confirm=confirm,
        note=note,
    )


# -- contexts -------------------------------------------------------------------------------

DELIVER = ("Deliver the package to David.", "The goal is that David is holding the package.")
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

# -- 3. several steps in one sentence -------------------------------------------------------

PAPERS_BY_TABLE = (
    "Go to the copy room.",
    "Pick up the papers.",
    "Go to the kitchen.",
    "Approach the table.",
    "Put down the papers.",
)

CASES += [
    same(
        3,
        "Pick up the soda and approach the garbage.",
        ("Pick up the soda.", "Approach the garbage."),
    ),
    same(
        3,
        "Pick up the soda, approach the garbage, and put the soda in the garbage.",
        ("Pick up the soda.", "Approach the garbage.", "Put the soda in the garbage."),
    ),
    same(
        3,
        "Go to the copy room, then pick up the stapler.",
        ("Go to the copy room.", "Pick up the stapler."),
    ),
    same(
        3,
        "Go to the copy room and then pick up the stapler.",
        ("Go to the copy room.", "Pick up the stapler."),
    ),
    same(
        3,
        "First go to the copy room, then pick up the stapler.",
        ("Go to the copy room.", "Pick up the stapler."),
    ),
    same(
        3,
        "Go to the copy room. Pick up the stapler.",
        ("Go to the copy room.", "Pick up the stapler."),
    ),
    same(
        3,
        "go to the copy room; then pick up the papers",
        ("Go to the copy room.", "Pick up the papers."),
    ),
    same(3, "Approach the pantry and then open it.", PANTRY_OPEN),
    same(3, "First approach the fridge and then open it.", FRIDGE_OPEN),
    same(
        3,
        "Approach the fridge, open it, and pick up the milk.",
        (*FRIDGE_OPEN, "Pick up the milk."),
    ),
    same(
        3,
        "Find David and give him the package.",
        ("Find David.", "Give the package to David."),
        "Pick up the package.",
    ),
    same(
        3,
        "Pick up the package, find Bethany and give it to her.",
        ("Pick up the package.", "Find Bethany.", "Give the package to Bethany."),
    ),
    same(
        3,
        "Go to the hallway and then to the main office.",
        ("Go to the hallway.", "Go to the main office."),
    ),
    same(
        3,
        "Go to the main office and then come back to the kitchen.",
        ("Go to the main office.", "Go to the kitchen."),
    ),
    same(3, "Turn left and drive forward 2.", ("Turn left.", "Drive forward 2.")),
    same(3, "Turn left, then turn right.", ("Turn left.", "Turn right.")),
    same(3, "Say 'hello' and then go to the hallway.", ("Say 'hello'.", "Go to the hallway.")),
    same(
        3,
        "Pick up the mug, approach the table and put the mug on the table.",
        ("Pick up the mug.", "Approach the table.", "Put the mug on the table."),
    ),
    same(3, "Pick up the mug and then put it down.", ("Pick up the mug.", "Put down the mug.")),
    same(
        3,
        "Open the fridge and close it again.",
        ("Open the fridge.", "Close the fridge."),
        AT_FRIDGE,
    ),
    same(
        3,
        "Go to the main office, pick up the book and give it to David.",
        (*BOOK_TO_DAVID, "Give the book to David."),
    ),
    same(
        3,
        "After you pick up the soda, approach the garbage.",
        ("Pick up the soda.", "Approach the garbage."),
    ),
    same(
        3,
        "Approach the garbage after picking up the soda.",
        ("Pick up the soda.", "Approach the garbage."),
    ),
    same(3, "Before you open the pantry, approach it.", PANTRY_OPEN),
    same(
        3,
        "Pick up the soda and put it in the garbage.",
        ("Pick up the soda.", "Put the soda in the garbage."),
        "Approach the garbage.",
    ),
    same(
        3,
        "Pick up the papers and put them on the table.",
        ("Pick up the papers.", "Put the papers on the table."),
        PAPERS_BY_TABLE,
    ),
    same(
        3,
        "First open the pantry and then put the mug in it.",
        ("Open the pantry.", "Put the mug in the pantry."),
        ("Pick up the mug.", "Approach the pantry."),
    ),
    # inside a task being taught: each clause a step of the episode
    same(
        3,
        ("Go to the main office and say 'This is the main office.'", "You are done."),
        ("Go to the main office.", "Say 'This is the main office.'", "You are done."),
        "Lead a tour.",
    ),
    same(
        3,
        (
            "Go to the hallway, then go to the copy room, then go to the conference room.",
            "You are done.",
        ),
        (
            "Go to the hallway.",
            "Go to the copy room.",
            "Go to the conference room.",
            "You are done.",
        ),
        "Patrol the office.",
    ),
    same(
        3,
        ("Approach the fridge and open it.", "You are done."),
        (*FRIDGE_OPEN, "You are done."),
        "Prepare the kitchen.",
    ),
    same(
        3,
        ("Discard the mug, then approach the fridge.", "You are done."),
        ("Discard the mug.", "Approach the fridge.", "You are done."),
        (*DISCARD, "Clean the kitchen."),
    ),
    same(
        3,
        (
            "Go to the main office. Say 'This is the main office.' Then go to the copy room.",
            "You are done.",
        ),
        (
            "Go to the main office.",
            "Say 'This is the main office.'",
            "Go to the copy room.",
            "You are done.",
        ),
        "Lead a tour.",
    ),
    # tabletop
    same(
        3,
        "Pick up the yellow block and put it on the table.",
        ("Pick up the yellow block.", "Put the yellow block on the table."),
        world=T,
    ),
    same(
        3,
        "Pick up the yellow block and put it down.",
        ("Pick up the yellow block.", "Put down the yellow block."),
        world=T,
    ),
    same(
        3,
        "Open the pantry, pick up the green block, and put it in the pantry.",
        ("Open the pantry.", "Pick up the green block.", "Put the green block in the pantry."),
        world=T,
    ),
    same(
        3,
        "Pick up the green block, then put it on the blue block.",
        ("Pick up the green block.", "Put the green block on the blue block."),
        world=T,
    ),
    same(
        3,
        "Point to the red block and then point to the blue block.",
        ("Point to the red block.", "Point to the blue block."),
        world=T,
    ),
    same(
        3,
        "Pick up the yellow block. Put it on the green block.",
        ("Pick up the yellow block.", "Put the yellow block on the green block."),
        world=T,
    ),
    same(
        3,
        "First open the pantry, then pick up the blue block and put it in the pantry.",
        ("Open the pantry.", "Pick up the blue block.", "Put the blue block in the pantry."),
        world=T,
    ),
    same(
        3,
        ("Pick up the green block and put it in the garbage.", "You are done."),
        ("Pick up the green block.", "Put the green block in the garbage.", "You are done."),
        "Clear the table.",
        world=T,
    ),
]

# -- 4. pronouns and other references -------------------------------------------------------

CASES += [
    same(4, "Open it.", "Open the fridge.", AT_FRIDGE),
    same(4, "Open it, please.", "Open the pantry.", "Approach the pantry."),
    same(4, "Now close it.", "Close the fridge.", FRIDGE_OPEN),
    same(4, "Put it in the garbage.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    same(4, "Put it in there.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    same(4, "Put it down.", "Put down the mug.", "Pick up the mug."),
    same(4, "Put it on the table.", "Put the mug on the table.", MUG_AT_TABLE),
    same(4, "Put them down.", "Put down the papers.", (*IN_COPY_ROOM, "Pick up the papers.")),
    same(
        4,
        "Give them to him.",
        "Give the papers to David.",
        (*IN_COPY_ROOM, "Pick up the papers.", "Find David."),
    ),
    same(4, "Give it to her.", "Give the package to Bethany.", PACKAGE_TO_BETHANY),
    same(4, "Give her the package.", "Give the package to Bethany.", PACKAGE_TO_BETHANY),
    same(4, "Give it to him.", "Give the book to David.", BOOK_TO_DAVID),
    same(4, "Go to the main office and pick up the book there.", BOOK_TO_DAVID),
    same(4, "Put the soda there.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    same(4, "Put it down there.", "Put down the stapler.", (*IN_COPY_ROOM, "Pick up the stapler.")),
    same(4, "Pick it up.", "Pick up the stapler.", "Find the stapler."),
    same(4, "Pick it up again.", "Pick up the soda.", ("Pick up the soda.", "Put down the soda.")),
    same(
        4,
        "Go to the other one.",
        "Go to the conference room.",
        ("Go to the room.", "The copy room."),
    ),
    same(4, "Do the same with the mug.", "Discard the mug.", DISCARD),
    same(4, "Now do that with the mug.", "Discard the mug.", DISCARD),
    same(4, "Same for the mug, please.", "Discard the mug.", DISCARD),
    same(4, "The goal is that it is in the garbage.", G_SODA[1], G_SODA[0]),
    same(4, "It should be in the garbage.", G_SODA[1], G_SODA[0]),
    same(4, "The goal is that he is holding it.", G_DAVID[1], G_DAVID[0]),
    same(4, "He should have it.", G_DAVID[1], G_DAVID[0]),
    same(4, "The goal is that it is there.", G_BOX[1], G_BOX[0]),
    same(4, ("Go to the room.", "The conference one."), "Go to the conference room."),
    same(4, ("Go to the room.", "the copy room, please"), "Go to the copy room."),
    # tabletop
    same(
        4, "Put it on the blue block.", "Put the green block on the blue block.", T_GREEN, world=T
    ),
    same(4, "Put it in the garbage.", "Put the green block in the garbage.", T_GREEN, world=T),
    same(4, "Now put it on the table.", "Put the yellow block on the table.", T_YELLOW, world=T),
    same(4, "Pick it up.", "Pick up the blue block.", "Point to the blue block.", world=T),
    same(4, "Pick that one up.", "Pick up the blue block.", "Point to the blue block.", world=T),
    same(4, "Pick up that one.", "Pick up the green block.", "Point to the green block.", world=T),
    same(4, "Close it.", "Close the pantry.", T_PANTRY_OPEN, world=T),
    same(4, ("Pick up the block.", "The green one."), "Pick up the green block.", world=T),
    same(4, ("Pick up the small block.", "The yellow one."), "Pick up the yellow block.", world=T),
    same(
        4,
        ("Point to the block.", "The one on the red block."),
        "Point to the yellow block.",
        world=T,
    ),
    same(
        4,
        ("Point to the small block.", "The one on the table."),
        "Point to the green block.",
        world=T,
    ),
    same(
        4,
        ("Point to the large block.", "The one under the yellow block."),
        "Point to the red block.",
        world=T,
    ),
    same(4, ("Point to the large block.", "Blue."), "Point to the blue block.", world=T),
    same(4, ("Pick up the small block.", "green"), "Pick up the green block.", world=T),
    same(
        4,
        "Point to the other large block.",
        "Point to the blue block.",
        "Point to the red block.",
        world=T,
    ),
    same(
        4,
        "Now point to the other one.",
        "Point to the yellow block.",
        ("Point to the small block.", "The green one."),
        world=T,
    ),
    same(
        4,
        "Put it in the pantry.",
        "Put the yellow block in the pantry.",
        ("Open the pantry.", "Pick up the yellow block."),
        world=T,
        note="'it' is what is held, though the pantry was named last",
    ),
]

# -- 5. richer noun phrases -----------------------------------------------------------------

CASES += [
    same(5, "Pick up the can of soda.", "Pick up the soda."),
    same(5, "Pick up the soda can.", "Pick up the soda."),
    same(
        5,
        "Put the soda in the trash can.",
        "Put the soda in the garbage.",
        SODA_AT_GARBAGE,
        note="'can' here is part of 'trash can', not the soda can",
    ),
    same(5, "Put the soda in the trash bin.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    same(5, "Put the soda in the garbage can.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    same(5, "Approach the trash bin.", "Approach the garbage."),
    same(5, "Pick up the carton of milk.", "Pick up the milk.", FRIDGE_OPEN),
    same(5, "Pick up the bottle of milk.", "Pick up the milk.", FRIDGE_OPEN),
    same(5, "Pick up the milk carton.", "Pick up the milk.", FRIDGE_OPEN),
    same(5, "Pick up the stack of papers.", "Pick up the papers.", IN_COPY_ROOM),
    same(5, "Pick up the pile of paper.", "Pick up the papers.", IN_COPY_ROOM),
    same(
        5,
        "Pick up the box of cereal.",
        "Pick up the cereal.",
        PANTRY_OPEN,
        note="the cereal, not the red box",
    ),
    same(5, "Approach the kitchen table.", "Approach the table."),
    same(5, "Approach the table in the kitchen.", "Approach the table."),
    same(5, "Approach the fridge in the kitchen.", "Approach the fridge."),
    same(5, "Put the mug on the kitchen table.", "Put the mug on the table.", MUG_AT_TABLE),
    same(5, "Pick up the mug that is in the kitchen.", "Pick up the mug."),
    same(5, "Pick up the mug in the kitchen.", "Pick up the mug."),
    same(5, "Pick up the package on the table.", "Pick up the package."),
    same(5, "Pick up the package that's on the table.", "Pick up the package."),
    same(5, "Pick up the book on the desk.", "Pick up the book.", IN_MAIN_OFFICE),
    same(5, "Pick up the book that is on the desk.", "Pick up the book.", IN_MAIN_OFFICE),
    same(5, "Pick up the book from the desk.", "Pick up the book.", IN_MAIN_OFFICE),
    same(5, "Pick up the stapler from the copy room.", "Pick up the stapler.", IN_COPY_ROOM),
    same(5, "Pick up the papers from the copy room.", "Pick up the papers.", IN_COPY_ROOM),
    same(5, "Pick up the soda from the kitchen.", "Pick up the soda."),
    same(5, "Pick up the green mug.", "Pick up the mug."),
    same(5, "Pick up the green thing.", "Pick up the mug."),
    same(5, "Pick up the red box.", "Pick up the box.", "Go to the conference room."),
    same(5, "Pick up the red thing.", "Pick up the box.", "Go to the conference room."),
    same(
        5,
        "Go to David's office.",
        "Go to the main office.",
        note="the office David is in: the world says where he is, not who owns the room",
    ),
    same(5, "Drive forward two meters.", "Drive forward 2."),
    same(5, "Drive forward 3 meters.", "Drive forward 3."),
    same(5, "Drive two meters forward.", "Drive forward 2."),
    same(5, "Drive forward five metres.", "Drive forward 5."),
    same(
        5,
        "Give the papers to the person in the conference room.",
        "Give the papers to Bethany.",
        (*IN_COPY_ROOM, "Pick up the papers.", "Go to the conference room."),
    ),
    # tabletop
    same(5, "Pick up the small green block.", "Pick up the green block.", world=T),
    same(5, "Pick up the big blue block.", "Pick up the blue block.", world=T),
    same(5, "Pick up the block on the red block.", "Pick up the yellow block.", world=T),
    same(
        5,
        "Pick up the block that is on top of the red block.",
        "Pick up the yellow block.",
        world=T,
    ),
    same(5, "Pick up the yellow block from the red block.", "Pick up the yellow block.", world=T),
    same(5, "Point to the block under the yellow block.", "Point to the red block.", world=T),
    same(5, "Point to the block beneath the yellow one.", "Point to the red block.", world=T),
    same(
        5,
        "Put the green block in the trash can.",
        "Put the green block in the garbage.",
        T_GREEN,
        world=T,
    ),
    same(5, "Pick up the green block on the table.", "Pick up the green block.", world=T),
    same(
        5,
        "Point to the large block that is on the table and is blue.",
        "Point to the blue block.",
        world=T,
    ),
]

# -- 6. verbs: multi-word verbs, synonyms offered, taught and understood --------------------

HOLDING_BOOK_WITH_DAVID = BOOK_TO_DAVID

CASES += [
    # synonyms and multi-word forms of the primitives
    same(6, "Grab the soda.", "Pick up the soda."),
    same(6, "Could you grab the stapler?", "Pick up the stapler.", IN_COPY_ROOM),
    same(6, "Take the mug.", "Pick up the mug."),
    same(6, "Lift the package.", "Pick up the package."),
    same(6, "Pick the soda up.", "Pick up the soda."),
    same(6, "Head to the copy room.", "Go to the copy room."),
    same(6, "Walk to the main office.", "Go to the main office."),
    same(6, "Move to the hallway.", "Go to the hallway."),
    same(6, "Make your way to the conference room.", "Go to the conference room."),
    same(6, "Head over to the copy room, please.", "Go to the copy room."),
    same(6, "Walk over to the fridge.", "Approach the fridge."),
    same(6, "Go up to the pantry.", "Approach the pantry."),
    same(
        6,
        "Go to the garbage.",
        "Approach the garbage.",
        note="go-to is for places; going to a thing in view is approaching it",
    ),
    same(6, "Look for David.", "Find David."),
    same(6, "Search for the stapler.", "Find the stapler."),
    same(6, "Locate Bethany.", "Find Bethany."),
    same(6, "Go and find David.", "Find David."),
    same(6, "Go find the stapler.", "Find the stapler."),
    same(6, "Hand the book to David.", "Give the book to David.", HOLDING_BOOK_WITH_DAVID),
    same(6, "Hand David the book.", "Give the book to David.", HOLDING_BOOK_WITH_DAVID),
    same(6, "Give David the book.", "Give the book to David.", HOLDING_BOOK_WITH_DAVID),
    same(6, "Pass the package to Bethany.", "Give the package to Bethany.", PACKAGE_TO_BETHANY),
    same(6, "Shut the fridge.", "Close the fridge.", FRIDGE_OPEN),
    same(6, "Open up the pantry.", "Open the pantry.", "Approach the pantry."),
    same(6, "Drop the soda.", "Put down the soda.", HOLDING_SODA),
    same(6, "Set the soda down.", "Put down the soda.", HOLDING_SODA),
    same(6, "Put the soda down.", "Put down the soda.", HOLDING_SODA),
    same(6, "Place the mug on the table.", "Put the mug on the table.", MUG_AT_TABLE),
    same(6, "Throw the soda in the garbage.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    same(6, "Toss the soda into the trash.", "Put the soda in the garbage.", SODA_AT_GARBAGE),
    # synonyms of a learned task: understood, or offered as a question and accepted
    same(6, "Throw away the mug.", "Discard the mug.", DISCARD, confirm="Yes."),
    same(6, "Throw out the mug.", "Discard the mug.", DISCARD, confirm="Yes."),
    same(6, "Get rid of the mug.", "Discard the mug.", DISCARD, confirm="Yes."),
    same(6, "Chuck the mug.", "Discard the mug.", DISCARD, confirm="Yes."),
    same(6, "Trash the mug.", "Discard the mug.", DISCARD, confirm="Yes, I do."),
    same(6, "Dump the mug.", "Discard the mug.", DISCARD, confirm="yeah"),
    same(6, "Ditch the mug.", "Discard the mug.", DISCARD, confirm="Yep."),
    same(
        6,
        "Take the soda to Bethany.",
        "Deliver the soda to Bethany.",
        (*G_DAVID[0], G_DAVID[1], "Go to the kitchen."),
        confirm="Yes.",
    ),
    same(
        6,
        "Bring the soda to Bethany.",
        "Deliver the soda to Bethany.",
        (*G_DAVID[0], G_DAVID[1], "Go to the kitchen."),
        confirm="Yes.",
    ),
    # synonyms taught outright
    same(6, ("Toss means discard.", "Toss the mug."), "Discard the mug.", DISCARD),
    same(6, ("To toss something is to discard it.", "Toss the mug."), "Discard the mug.", DISCARD),
    same(6, ("When I say junk, I mean discard.", "Junk the mug."), "Discard the mug.", DISCARD),
    same(6, ("Bin is the same as discard.", "Bin the mug."), "Discard the mug.", DISCARD),
    # a word with no task and none close: a new task, whatever the answer to an offer
    starts(6, "Recycle the mug.", "recycle", "mug", ctx=DISCARD, confirm="No."),
    # a primitive's verb with arguments it does not take: a new task
    starts(6, "Drive in a square.", "drive", "square"),
    starts(6, "Drive in a circle.", "drive", "circle"),
    starts(6, "Turn around the table.", "turn", "table"),
    starts(6, "Drive around the table.", "drive", "table"),
    # tabletop
    same(6, "Grab the green block.", "Pick up the green block.", world=T),
    same(
        6,
        "Set the green block on the blue block.",
        "Put the green block on the blue block.",
        T_GREEN,
        world=T,
    ),
    same(
        6,
        "Place the yellow block on top of the table.",
        "Put the yellow block on the table.",
        T_YELLOW,
        world=T,
    ),
    same(6, "Shut the pantry.", "Close the pantry.", T_PANTRY_OPEN, world=T),
    same(
        6,
        "Drop the green block in the garbage.",
        "Put the green block in the garbage.",
        T_GREEN,
        world=T,
    ),
    same(6, "Show me the red block.", "Point to the red block.", world=T),
    same(6, "Point at the blue block.", "Point to the blue block.", world=T),
    same(
        6,
        "Throw away the green block.",
        "Discard the green block.",
        (*G_BIN[0], G_BIN[1]),
        world=T,
        confirm="Yes.",
    ),
    same(
        6,
        "Chuck the green block.",
        "Discard the green block.",
        (*G_BIN[0], G_BIN[1]),
        world=T,
        confirm="Yes.",
    ),
]

# -- 7. questions to the robot: answered, never learned -------------------------------------

PRIMITIVES = (r"(?i)pick", r"(?i)\bgo\b|go-to", r"(?i)find")
NOT_KNOWN = r"(?i)(n't|\bnot\b|\bnever\b|\bno idea\b|unknown)"

CASES += [
    answers("What can you do?", *PRIMITIVES),
    answers("help", *PRIMITIVES),
    answers("Help!", *PRIMITIVES),
    answers("What can you do?", *PRIMITIVES, r"(?i)discard", ctx=DISCARD),
    answers("What do you know how to do?", r"(?i)discard", ctx=DISCARD),
    answers("What tasks do you know?", r"(?i)discard", ctx=DISCARD),
    answers("What have you learned?", r"(?i)deliver", ctx=DELIVER),
    answers("What are you doing?", r"(?i)discard", r"(?i)soda", ctx="Discard the soda."),
    answers("what are you doing", r"(?i)lead", r"(?i)tour", ctx=("Lead a tour.",)),
    answers("What are you doing?", r"(?i)(nothing|not doing|no task|ready|waiting|idle)"),
    answers("Where is the soda?", r"(?i)kitchen"),
    answers("Where's the package?", r"(?i)table|kitchen"),
    answers("Where are you?", r"(?i)kitchen"),
    answers("Where are you now?", r"(?i)copy[- ]room", ctx=IN_COPY_ROOM),
    answers(
        "Where is the stapler?",
        r"(?i)copy[- ]room",
        ctx=(*IN_COPY_ROOM, "Go to the kitchen."),
        note="where it last saw the stapler",
    ),
    answers(
        "Where is the stapler?",
        NOT_KNOWN,
        unlike=(r"(?i)copy",),
        note="never seen: it must not answer from the world's truth",
    ),
    answers("Where is David?", r"(?i)main[- ]office", ctx=(*IN_MAIN_OFFICE, "Go to the kitchen.")),
    answers("Where is Bethany?", NOT_KNOWN, unlike=(r"(?i)conference",)),
    answers("What is in the fridge?", r"(?i)milk", ctx=FRIDGE_OPEN),
    answers("What's in the pantry?", r"(?i)apple", r"(?i)cereal", ctx=PANTRY_OPEN),
    answers(
        "What is in the fridge?",
        NOT_KNOWN,
        unlike=(r"(?i)milk",),
        note="the fridge is closed and was never opened",
    ),
    answers("Who is in the main office?", r"(?i)david", ctx=IN_MAIN_OFFICE),
    answers("Who's in the conference room?", r"(?i)bethany", ctx="Go to the conference room."),
    answers("What is on the table?", r"(?i)package"),
    answers("What is on the desk?", r"(?i)book", ctx=IN_MAIN_OFFICE),
    answers("What are you holding?", r"(?i)soda", ctx=HOLDING_SODA),
    answers("What are you holding?", r"(?i)(nothing|not holding|empty|free)"),
    answers("What is the goal of discard?", r"(?i)garbage", ctx=DISCARD),
    answers("What's the goal of deliver?", r"(?i)hold|\bha(s|ve)\b", ctx=DELIVER),
    answers("How do you discard something?", r"(?i)garbage", ctx=DISCARD),
    answers("How do you deliver something?", r"(?i)hold|give|\bha(s|ve)\b", ctx=DELIVER),
    answers("How do you lead a tour?", r"(?i)main[- ]office", r"(?i)copy[- ]room", ctx=TOUR),
    answers("What does discard mean?", r"(?i)garbage", ctx=DISCARD),
    # "Why?" before anything was done: answered so, not learned and not refused
    answers("Why?", r"(?i)not done anything"),
    # in the middle of a task being taught: answered, and the task waits as it was
    answers("What can you do?", *PRIMITIVES, ctx="Discard the soda."),
    answers("Where is the garbage?", r"(?i)kitchen", ctx="Discard the soda."),
    # questions it cannot answer: a clear "I can't answer that", nothing learned
    refuse(7, "Why is the fridge closed?"),
    refuse(7, "What is the capital of France?"),
    refuse(7, "How heavy is the box?"),
    refuse(7, "What time is it?", ctx="Discard the soda."),
    # tabletop
    answers("What can you do?", r"(?i)pick", r"(?i)point", world=T),
    answers("Where is the yellow block?", r"(?i)red", world=T),
    answers("What is on the red block?", r"(?i)yellow", world=T),
    answers("What's on the table?", r"(?i)blue", r"(?i)green", r"(?i)red", world=T),
    answers("What are you holding?", r"(?i)green", ctx=T_GREEN, world=T),
    answers("What are you doing?", r"(?i)stack", ctx=G_STACK[0], world=T),
    answers("What is the goal of stack?", r"(?i)\bon\b", ctx=(*G_STACK[0], G_STACK[1]), world=T),
    refuse(7, "Why is the red block red?", world=T),
]

# -- 8. a top-level command gets its prerequisites ------------------------------------------

CASES += [
    same(8, "Open the pantry.", PANTRY_OPEN),
    same(8, "Open the fridge.", FRIDGE_OPEN),
    same(8, "Could you open the fridge?", FRIDGE_OPEN),
    same(
        8,
        "Close the fridge.",
        ("Approach the fridge.", "Close the fridge."),
        (*FRIDGE_OPEN, "Approach the garbage."),
    ),
    same(
        8,
        "Put the soda in the garbage.",
        ("Pick up the soda.", "Approach the garbage.", "Put the soda in the garbage."),
    ),
    same(
        8,
        "Put the soda in the garbage.",
        ("Approach the garbage.", "Put the soda in the garbage."),
        HOLDING_SODA,
    ),
    same(
        8,
        "Put the mug on the table.",
        ("Pick up the mug.", "Approach the table.", "Put the mug on the table."),
    ),
    same(
        8,
        "Please put the package in the garbage.",
        ("Pick up the package.", "Approach the garbage.", "Put the package in the garbage."),
    ),
    same(
        8,
        "Put the soda in the fridge.",
        (
            "Pick up the soda.",
            "Approach the fridge.",
            "Open the fridge.",
            "Put the soda in the fridge.",
        ),
        any_order=True,
    ),
    same(
        8,
        "Give the soda to Bethany.",
        ("Pick up the soda.", "Find Bethany.", "Give the soda to Bethany."),
    ),
    same(
        8,
        "Give the package to David.",
        ("Pick up the package.", "Find David.", "Give the package to David."),
    ),
    same(
        8,
        "Give the package to David.",
        ("Find David.", "Give the package to David."),
        "Pick up the package.",
    ),
    same(8, "Pick up the stapler.", ("Find the stapler.", "Pick up the stapler.")),
    same(
        8,
        "Put the soda on the table.",
        ("Pick up the soda.", "Approach the table.", "Put the soda on the table."),
    ),
    # tabletop
    same(
        8,
        "Pick up the red block.",
        ("Pick up the yellow block.", "Put down the yellow block.", "Pick up the red block."),
        world=T,
    ),
    same(
        8,
        "Put the green block in the pantry.",
        ("Open the pantry.", "Pick up the green block.", "Put the green block in the pantry."),
        world=T,
    ),
    same(
        8,
        "Put the red block in the garbage.",
        (
            "Pick up the yellow block.",
            "Put down the yellow block.",
            "Pick up the red block.",
            "Put the red block in the garbage.",
        ),
        world=T,
    ),
    same(
        8,
        "Put the red block on the blue block.",
        (
            "Pick up the yellow block.",
            "Put down the yellow block.",
            "Pick up the red block.",
            "Put the red block on the blue block.",
        ),
        world=T,
    ),
    same(
        8,
        "Put the blue block in the garbage.",
        ("Pick up the blue block.", "Put the blue block in the garbage."),
        world=T,
    ),
    same(
        8,
        "Open the pantry.",
        ("Put down the green block.", "Open the pantry."),
        T_GREEN,
        world=T,
        note="the arm is holding a block and must be free to open the pantry",
    ),
]

# -- 9. never learn from a misparse ---------------------------------------------------------

CASES += [
    # the words before the verb are not a task's name
    same(9, "Can you fetch the stapler?", "Fetch the stapler."),
    same(9, "can you please fetch the stapler", "Fetch the stapler."),
    same(9, "First, fetch the stapler.", "Fetch the stapler."),
    same(9, "I'd like you to fetch the stapler.", "Fetch the stapler."),
    same(9, "Could you tidy the mug?", "Tidy the mug."),
    same(9, "Would you clean the kitchen for me?", "Clean the kitchen."),
    same(9, "Can you lead a tour?", "Lead a tour."),
    same(9, "What I want you to do is fetch the stapler.", "Fetch the stapler."),
    same(9, "Then, secure the fridge.", "Secure the fridge."),
    same(9, "Maybe you could store the mug?", "Store the mug."),
    same(
        9,
        "Could you stack the red block on the blue block?",
        "Stack the red block on the blue block.",
        world=T,
    ),
    same(9, "I’d like you to sort the blocks.", "Sort the blocks.", world=T),
    # nothing to do: it says so, and learns nothing
    refuse(9, "Can you?"),
    refuse(9, "What?"),
    refuse(9, "asdf qwerty"),
    refuse(9, "The soda."),
    refuse(9, "I'd say so."),
    refuse(9, "First things first."),
    refuse(9, "What a mess."),
    refuse(9, "Hmm, let me think."),
    refuse(9, "Soda garbage fridge."),
    refuse(9, "the the the"),
    refuse(9, "Is it raining outside?"),
    refuse(9, "Can can can."),
    refuse(9, "Blah blah blah."),
    refuse(9, "Please."),
    refuse(9, "Maybe."),
    refuse(9, "Could you maybe"),
    refuse(9, "What if the soda was blue?"),
    refuse(9, "I'd the soda in the garbage."),
    refuse(9, "Lorem ipsum dolor sit amet."),
    refuse(9, "What can the soda do?"),
    refuse(9, "How tall is David?"),
    # in the middle of a task being taught: no step, no subtask
    refuse(9, "Can you?", "Discard the soda."),
    refuse(9, "asdf qwerty", "Discard the soda."),
    refuse(9, "Hmm.", "Lead a tour."),
    refuse(9, "What a mess.", ("Lead a tour.", "Go to the main office.")),
    # tabletop
    refuse(9, "Can you?", world=T),
    refuse(9, "Blocks blocks blocks.", world=T),
    refuse(9, "What if the red block was blue?", world=T),
    refuse(9, "The green.", world=T),
]

# -- more wordings a new user types, found by trying the agent as one (each class) ----------

DELIVERED = (*G_DAVID[0], G_DAVID[1], "Go to the kitchen.")

CASES += [
    same(1, "Please go forward two meters.", "Drive forward 2."),
    same(1, "Could you grab the book from the desk for me?", "Pick up the book.", IN_MAIN_OFFICE),
    goal("David should end up with the package.", G_DAVID),
    goal("The package should be with David.", G_DAVID),
    goal("I want the package to end up with David.", G_DAVID),
    same(
        3,
        "Before going to the hallway, grab the soda.",
        ("Pick up the soda.", "Go to the hallway."),
    ),
    same(
        3,
        "Once you've picked up the soda, approach the garbage.",
        ("Pick up the soda.", "Approach the garbage."),
    ),
    same(
        3,
        "Go to the hallway before picking up the soda.",
        ("Go to the hallway.", "Pick up the soda."),
    ),
    same(
        3,
        "After going to the copy room, pick up the stapler.",
        ("Go to the copy room.", "Pick up the stapler."),
    ),
    same(
        3,
        ("After you go to the main office, say 'This is the main office.'", "You are done."),
        ("Go to the main office.", "Say 'This is the main office.'", "You are done."),
        "Lead a tour.",
    ),
    same(4, "Hand it to him.", "Give the book to David.", BOOK_TO_DAVID),
    same(
        4,
        "Put the stapler down here.",
        "Put down the stapler.",
        (*IN_COPY_ROOM, "Pick up the stapler."),
    ),
    same(5, "Grab the book from the desk.", "Pick up the book.", IN_MAIN_OFFICE),
    same(5, "Take the book off the desk.", "Pick up the book.", IN_MAIN_OFFICE),
    same(5, "Pick up the block underneath the yellow block.", "Pick up the red block.", world=T),
    same(5, "Point to the block below the yellow block.", "Point to the red block.", world=T),
    same(6, "Go forward 3 meters.", "Drive forward 3."),
    same(6, "Deliver Bethany the soda.", "Deliver the soda to Bethany.", DELIVERED),
    same(
        6, "Could you chuck the package?", "Discard the package.", DISCARD, confirm="Yes, please."
    ),
    same(6, "Ditch the package.", "Discard the package.", DISCARD, confirm="Yes, I do."),
    same(
        6,
        "Take the mug to Bethany.",
        "Deliver the mug to Bethany.",
        DELIVERED,
        confirm="Yes.",
    ),
    same(6, "Show me the green block.", "Point to the green block.", world=T),
    starts(6, "Show the blocks.", "show", "blocks", world=T),
    answers("Can you see the soda?", r"(?i)^yes"),
    answers("Do you see the soda?", r"(?i)^yes"),
    answers("Do you see the milk?", r"(?i)not seen"),
    answers("Can you see the red block?", r"(?i)^yes", world=T),
    # found by trying the agent as a new user, after 443/451 (issue 10, second round)
    same(6, "Switch the light on.", "Turn on the light."),
    same(6, "Turn the light on.", "Turn on the light."),
    same(3, "Open the fridge and the pantry.", ("Open the fridge.", "Open the pantry.")),
    refuse(
        3,
        "Grab the papers and the stapler.",
        ("Go to the copy room.", "Pick up the papers."),
        note="the one arm holds the papers: picking up the stapler too would undo that",
    ),
    answers("What do you see?", r"(?i)^I see .*the soda", unlike=[r"the kitchen"]),
    answers("What can you see?", r"(?i)^I see .*the fridge"),
    answers("Where am I?", r"(?i)don't know where you are", unlike=[r"any where"]),
    answers("Do you see David?", r"(?i)not seen them", unlike=[r"seen it"]),
    same(
        2,
        "The garbage should contain the soda.",
        "The goal is that the soda is in the garbage.",
        "Discard the soda.",
    ),
    same(
        2,
        "The mug should contain water.",
        "The goal is that the mug is full of water.",
        "Refill the mug.",
    ),
    same(
        2,
        "The goal: the soda is in the garbage.",
        "The goal is that the soda is in the garbage.",
        "Discard the soda.",
    ),
    same(
        2,
        "In the end, the soda should be in the garbage.",
        "The goal is that the soda is in the garbage.",
        "Discard the soda.",
    ),
    refuse(
        2,
        "When you're done, go to the kitchen.",
        "Discard the soda.",
        note="a step after the task: not taken yet, so not taken as one now",
    ),
    same(
        2,
        "The soda is in the garbage.",
        "The goal is that the soda is in the garbage.",
        "Discard the soda.",
        note="said when the goal is asked for, and seen otherwise: taken as the goal, said so",
    ),
    same(
        2,
        "Bethany should end up with the papers.",
        "The goal is that Bethany is holding the papers.",
        "Deliver the papers to Bethany.",
    ),
    same(
        5,
        "Give the papers to the person.",
        "Give the papers to Bethany.",
        (*IN_COPY_ROOM, "Pick up the papers.", "Go to the conference room."),
    ),
    same(5, "Point to the block that is blue.", "Point to the blue block.", world=T),
    same(5, "Point to the big red block.", "Point to the red block.", world=T),
    same(
        5,
        "Pick up the block that is on the red block and put it on the table.",
        ("Pick up the yellow block.", "Put the yellow block on the table."),
        world=T,
    ),
]

# -- everyday wordings, a held-out measure (classes 10-23): benchmarks/everyday.py ----------

from everyday import CASES as EVERYDAY  # noqa: E402  (it builds on the helpers above)

CASES += EVERYDAY

# -- everyday wordings, second part (classes 24-37): benchmarks/everyday2.py ----------------

from everyday2 import CASES as EVERYDAY2  # noqa: E402  (it builds on the helpers above)

CASES += EVERYDAY2
