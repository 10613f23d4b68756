"""Everyday wordings (classes 10-23 of the paraphrase suite): a held-out measure of the
mechanisms added for the wordings two new users tried (questions, friendly words, goals one
at a time, lesson endings, narrated steps, corrections, conditions said first, phrasal verbs,
a thing and its state, here/there, "don't", several things with one destination, sets,
"from" places).

The cases were written as a new user would word them, without reading the sentences that
the fixes were made for (the testers' reports, tests/test_everyday_*.py): they measure
whether the mechanisms generalize, not whether those sentences work. paraphrases.py appends
them to its CASES (import this module through paraphrases, which defines the helpers)."""

from __future__ import annotations

from collections.abc import Sequence

from paraphrases import (
    AT_FRIDGE,
    DISCARD,
    FRIDGE_OPEN,
    HOLDING_SODA,
    IN_COPY_ROOM,
    IN_MAIN_OFFICE,
    PANTRY_OPEN,
    T_GREEN,
    T_PANTRY_OPEN,
    Case,
    Lines,
    answers,
    refuse,
    same,
    starts,
)
from paraphrases import CLASSES as SUITE_CLASSES

T = "tabletop"

CLASSES: dict[int, str] = {
    10: "everyday questions",
    11: "friendly words",
    12: "goals alone or one at a time",
    13: "ending a lesson in other words",
    14: "narrated steps",
    15: "everyday corrections",
    16: "conditions and loops said first",
    17: "phrasal verbs",
    18: "a thing and its state",
    19: "here and there",
    20: "don't and never",
    21: "several things, one destination",
    22: "sets of things",
    23: "where a thing comes from",
}
SUITE_CLASSES.update(CLASSES)  # before any case is made: a case checks that its class exists


def asks(
    cls: int,
    said: Lines,
    *patterns: str,
    ctx: Lines = (),
    world: str = "office",
    unlike: Sequence[str] = (),
    note: str = "",
) -> Case:
    """An answer (or a friendly reply) that matches every pattern, changing nothing; an
    empty pattern accepts any reply, or none, that is not a refusal."""
    return answers(said, *patterns, ctx=ctx, world=world, unlike=unlike, note=note, cls=cls)


YES = r"(?i)\byes\b"
NO = r"(?i)\bno\b|\bnot\b|n't|\bnothing\b"
LESSON = r"(?i)goal or first subtask|what do i do next"  # a lesson started or continued
ANY = ""

TOUR_STARTED = ("Lead a tour.",)
TOUR_STEP = ("Lead a tour.", "Go to the main office.")
TOUR_TWO = ("Lead a tour.", "Go to the main office.", "Go to the copy room.")
T_SHOW = ("Show the blocks.", "Point to the red block.")
DONE = ("You are done.",)

CASES: list[Case] = []

# -- 10. everyday questions: answered, never a lesson or a step ------------------------------

CASES += [
    asks(10, "Is the soda in the kitchen?", YES, unlike=(r"(?i)^no\b",)),
    asks(10, "Is the fridge shut?", YES, unlike=(LESSON,)),
    asks(10, "Is the pantry open?", NO, unlike=(YES, LESSON)),
    asks(10, "Are you carrying anything?", NO, unlike=(YES, LESSON)),
    asks(10, "Are you holding the soda?", YES, ctx=HOLDING_SODA, unlike=(LESSON,)),
    asks(10, "Are you holding the mug right now?", NO, unlike=(YES, LESSON)),
    asks(10, "Do you have anything in your hand?", r"(?i)soda", ctx=HOLDING_SODA),
    asks(10, "Can you see the garbage?", YES, unlike=(LESSON,)),
    asks(10, "Is David in the kitchen?", NO, unlike=(YES, LESSON)),
    asks(10, "Where are you right now?", r"(?i)kitchen"),
    asks(10, "Which room are you in?", r"(?i)kitchen"),
    asks(10, "What room are you in at the moment?", r"(?i)copy room", ctx=IN_COPY_ROOM),
    asks(10, "Where's the mug?", r"(?i)kitchen"),
    asks(10, "Where did the soda end up?", r"(?i)garbage", ctx=DISCARD),
    asks(10, "What was the last thing you did?", r"(?i)pick", ctx=HOLDING_SODA, unlike=(LESSON,)),
    asks(10, "What have you done until now?", r"(?i)copy room|go|went", ctx=IN_COPY_ROOM),
    asks(
        10,
        "What did you do with the soda?",
        r"(?i)garbage|soda|discard",
        ctx=DISCARD,
        unlike=(LESSON,),
    ),
    asks(10, "Did you pick up the soda?", YES, ctx=HOLDING_SODA, unlike=(LESSON,)),
    asks(10, "Have you picked up the mug?", NO, unlike=(YES, LESSON)),
    asks(
        10,
        "Do you know how to discard something?",
        r"(?i)\byes\b|garbage",
        ctx=DISCARD,
        unlike=(LESSON,),
    ),
    asks(10, "Do you know how to lead a tour?", NO, unlike=(YES, LESSON)),
    asks(10, "What tasks have I taught you?", r"(?i)discard", ctx=DISCARD, unlike=(LESSON,)),
    asks(10, "What are you working on?", r"(?i)tour|learn|teach", ctx=TOUR_STARTED),
    asks(
        10,
        "Where's the trash?",
        r"(?i)kitchen",
        ctx=("Discard the soda.",),
        unlike=(r"(?i)^I go",),
        note="a question inside a lesson is no step of it",
    ),
    asks(10, "Is the fridge closed?", YES, ctx=TOUR_STARTED, unlike=(r"(?i)I (go|open)",)),
    asks(10, "Are you finished?", r"(?i)\b(yes|no|not|ready|nothing)\b", unlike=(LESSON,)),
    # tabletop
    asks(10, "Is the yellow block on the red block?", YES, world=T, unlike=(LESSON,)),
    asks(10, "Is the green block on the blue block?", NO, world=T, unlike=(YES, LESSON)),
    asks(10, "Which block are you holding?", r"(?i)green", ctx=T_GREEN, world=T),
    asks(10, "Is the pantry closed?", YES, world=T, unlike=(LESSON,)),
    asks(10, "What did you do just now?", r"(?i)pick|green", ctx=T_GREEN, world=T),
]

# -- 11. friendly words: a reply or nothing, never a task -----------------------------------

CASES += [
    asks(11, "Thanks a lot!", ANY, unlike=(LESSON,)),
    asks(11, "Great job.", ANY, ctx=HOLDING_SODA, unlike=(LESSON,)),
    asks(11, "Hello there!", ANY, unlike=(LESSON,)),
    asks(11, "Nice work!", ANY, ctx=DISCARD, unlike=(LESSON,)),
    asks(11, "Perfect, thank you.", ANY, ctx=IN_COPY_ROOM, unlike=(LESSON,)),
    asks(11, "Well done, robot!", ANY, ctx=T_GREEN, world=T, unlike=(LESSON,)),
    same(11, ("Thanks.", "Go to the copy room."), "Go to the copy room.", TOUR_STEP),
    same(11, ("Good.", "You are done."), DONE, TOUR_STEP),
    same(11, "Great, now go to the copy room.", "Go to the copy room.", TOUR_STEP),
    same(11, "Awesome, now open the fridge.", "Open the fridge.", AT_FRIDGE),
    same(11, "Nice. Pick up the mug.", "Pick up the mug."),
    same(11, "Hi robot! Please go to the hallway.", "Go to the hallway."),
    same(11, "Thank you! You're done.", DONE, TOUR_STEP),
    same(
        11,
        ("Discard the soda.", "Thanks!", "The goal is that the soda is in the garbage."),
        DISCARD,
        note="friendly words while the goal is asked for",
    ),
    same(11, "Good job, now point to the blue block.", "Point to the blue block.", world=T),
]

# -- 12. goals said alone, or one at a time -------------------------------------------------

PREP = ("Prepare the kitchen.",)
BOTH_GOALS = ("The goal is that the soda is in the garbage and the pantry is open.",)
FIRST = "The goal is that the soda is in the garbage."


def goals(said: Lines, ctx: Lines = PREP) -> Case:
    return same(12, said, BOTH_GOALS, ctx, any_order=True)


CASES += [
    goals((FIRST, "Also, the pantry should be open.")),
    goals((FIRST, "The pantry should also be open.")),
    goals((FIRST, "And the pantry needs to be open too.")),
    goals((FIRST, "One more goal: the pantry is open.")),
    goals((FIRST, "A second goal is that the pantry is open.")),
    goals((FIRST, "The other goal is that the pantry is open.")),
    goals(("The soda should be in the garbage.", "The pantry should be open as well.")),
    goals(("The goals are: the soda is in the garbage and the pantry is open.",)),
    goals(("There are two goals: the soda is in the garbage and the pantry is open.",)),
    same(
        12,
        (
            "The goal is that the yellow block is in the garbage.",
            "Also the green block should be in the pantry.",
        ),
        "The goal is that the yellow block is in the garbage and the green block is in the pantry.",
        "Clean up the table.",
        world=T,
        any_order=True,
    ),
    # a goal with no task: reached, nothing learned
    same(12, "The pantry should be open.", "Open the pantry."),
    same(12, "I want the fridge open.", "Open the fridge."),
    same(12, "Make sure the light is off.", "Turn off the light.", "Turn on the light."),
    same(12, "The fridge should be closed.", "Close the fridge.", FRIDGE_OPEN),
    same(12, "I'd like the pantry open, please.", "Open the pantry.", world=T),
    same(12, "The goal is that the pantry is open.", "Open the pantry.", world=T),
    same(12, "Make sure you're holding the soda.", "Pick up the soda."),
]

# -- 13. a lesson ended in other words ------------------------------------------------------


def ends(said: Lines, ctx: Lines = TOUR_STEP, world: str = "office") -> Case:
    return same(13, said, DONE, ctx, world)


CASES += [
    ends("That's the whole task."),
    ends("And that's it."),
    ends("We're all finished."),
    ends("That completes the task."),
    ends("That's all there is to it."),
    ends("The task is complete."),
    ends("You're finished."),
    ends("That will do."),
    ends("That was the last step."),
    ends("OK, that's all for this task."),
    ends("You have completed the task."),
    ends("That's it, you're done.", TOUR_TWO),
    ends("Done, thanks!", TOUR_TWO),
    ends("The tour is over."),
    ends("That's all.", T_SHOW, T),
    ends("That's the end of the task.", T_SHOW, T),
]

# -- 14. steps narrated rather than commanded -----------------------------------------------


def step(
    said: Lines,
    canonical: Lines = "Go to the main office.",
    ctx: Lines = TOUR_STARTED,
    world: str = "office",
) -> Case:
    return same(14, said, canonical, ctx, world)


CASES += [
    step("First you go to the main office."),
    step("First, go to the main office."),
    step("You should go to the main office."),
    step("The first step is to go to the main office."),
    step("Step one: go to the main office."),
    step("You start by going to the main office."),
    step("You go to the main office."),
    step("Then you go to the copy room.", "Go to the copy room.", TOUR_STEP),
    step("After that, go to the copy room.", "Go to the copy room.", TOUR_STEP),
    step("Now you have to go to the copy room.", "Go to the copy room.", TOUR_STEP),
    step("Then you say 'Welcome.'", "Say 'Welcome.'", TOUR_STEP),
    step("Now you pick up the soda.", "Pick up the soda.", "Discard the soda."),
    step(
        ("First you pick up the soda.", "Then you put it into the garbage.", "You are done."),
        ("Pick up the soda.", "Put the soda in the garbage.", "You are done."),
        "Discard the soda.",
    ),
    step("First you point to the red block.", "Point to the red block.", "Show the blocks.", T),
    step("Then you point to the blue block.", "Point to the blue block.", T_SHOW, T),
]

# -- 15. everyday corrections of the last command -------------------------------------------

MUG = ("Pick up the mug.",)

CASES += [
    same(15, "Whoops, I meant the soda.", "Pick up the soda.", MUG),
    same(15, "Not the mug, the package.", "Pick up the package.", MUG),
    same(15, "Actually, I meant the soda.", "Pick up the soda.", MUG),
    same(15, "I meant the copy room, sorry.", "Go to the copy room.", IN_MAIN_OFFICE),
    same(15, "Oops, I meant the conference room.", "Go to the conference room.", IN_COPY_ROOM),
    same(15, "Sorry, I meant the pantry.", "Approach the pantry.", AT_FRIDGE),
    same(15, "No wait, I meant Bethany.", "Find Bethany.", "Find David."),
    same(15, "Oops, I meant the blue block.", "Pick up the blue block.", T_GREEN, T),
    same(
        15, "Sorry, I meant the red one.", "Point to the red block.", "Point to the blue block.", T
    ),
    refuse(15, "Oops, I meant the package.", note="nothing said before to correct"),
    refuse(15, "Sorry, I meant the spoon.", MUG, note="no spoon in the world"),
]

# -- 16. conditions and loops: said first, about what is known or not yet seen ---------------

CASES += [
    same(16, "If the fridge is closed, open it.", "Open the fridge."),
    same(16, "If the pantry is closed then open it.", "Open the pantry."),
    same(16, "Open the fridge if it's closed.", "Open the fridge."),
    same(16, "In case the pantry is closed, open it.", "Open the pantry."),
    same(16, "If the soda is in the kitchen, pick it up.", "Pick up the soda."),
    same(16, "If the fridge is open, close it.", "Close the fridge.", FRIDGE_OPEN),
    same(16, "If you're holding the soda, put it down.", "Put down the soda.", HOLDING_SODA),
    same(
        16,
        "If the stapler is in the copy room, pick it up.",
        ("Go to the copy room.", "Pick up the stapler."),
        note="the stapler is not seen from the kitchen: go and look, then do it",
    ),
    same(
        16,
        "If the papers are in the copy room, pick them up.",
        ("Go to the copy room.", "Pick up the papers."),
    ),
    same(
        16,
        "While the package is on the table, pick the package up and put it in the garbage.",
        ("Pick up the package.", "Put the package in the garbage."),
    ),
    same(
        16,
        "As long as the soda is in the kitchen, pick it up and put it in the fridge.",
        (
            "Pick up the soda.",
            "Approach the fridge.",
            "Open the fridge.",
            "Put the soda in the fridge.",
        ),
    ),
    same(16, "If the pantry is closed, open it.", "Open the pantry.", world=T),
    same(
        16,
        "If the yellow block is on the red block, put it on the table.",
        ("Pick up the yellow block.", "Put the yellow block on the table."),
        world=T,
    ),
    refuse(16, "If the fridge is open.", note="a condition with no step"),
    refuse(16, "While the pantry is closed.", world=T),
]

# -- 17. phrasal verbs: the particle anywhere, and never another verb's meaning --------------

CASES += [
    same(17, "Pick the mug up.", "Pick up the mug."),
    same(17, "Pick it up.", "Pick up the soda.", "Approach the soda."),
    same(17, "Go ahead and put it down.", "Put down the soda.", HOLDING_SODA),
    same(17, "Set the soda down, please.", "Put down the soda.", HOLDING_SODA),
    same(17, "Turn the light off.", "Turn off the light.", "Turn on the light."),
    same(17, "Switch on the light.", "Turn on the light."),
    same(17, "Switch the printer on.", "Turn on the printer.", IN_COPY_ROOM),
    same(
        17,
        "Turn the printer back off.",
        "Turn off the printer.",
        (*IN_COPY_ROOM, "Turn on the printer."),
    ),
    same(17, "Go back to the kitchen.", "Go to the kitchen.", IN_COPY_ROOM),
    same(
        17,
        "Hand the package over to David.",
        "Give the package to David.",
        ("Pick up the package.", "Find David."),
    ),
    starts(17, "Put away the mug.", "put-away", "mug"),
    starts(17, "Put the stapler away.", "put-away", "stapler", ctx=IN_COPY_ROOM),
    starts(17, "Clean up the conference room.", "clean-up", "conference"),
    same(17, "Pick the green block up.", "Pick up the green block.", world=T),
    same(17, "Put the green block down.", "Put down the green block.", T_GREEN, T),
    starts(17, "Put away the green block.", "put-away", "green", world=T),
]

# -- 18. a thing and the state it is to be in -----------------------------------------------

CASES += [
    same(18, "Leave the pantry open.", "Open the pantry."),
    same(18, "Get the pantry open.", "Open the pantry."),
    same(18, "Leave the light off.", "Turn off the light.", "Turn on the light."),
    same(18, "Get the printer on.", "Turn on the printer.", IN_COPY_ROOM),
    same(18, "Have the fridge closed.", "Close the fridge.", FRIDGE_OPEN),
    same(
        18,
        "Keep the pantry open.",
        "Make sure the pantry is always open.",
        note="a kept goal outside a task",
    ),
    same(
        18,
        ("Keep the fridge shut.", "You are done."),
        ("The goal is that the fridge is always closed.", "You are done."),
        "Secure the kitchen.",
        note="a kept goal said as a lesson's goal",
    ),
    same(18, "Leave the pantry open.", "Open the pantry.", world=T),
    same(18, "Get the pantry closed.", "Close the pantry.", T_PANTRY_OPEN, T),
    refuse(18, "Leave the soda open.", note="the soda cannot be open"),
    refuse(18, "Make the mug on.", note="the mug is not switched on or off"),
]

# -- 19. here and there ---------------------------------------------------------------------

CASES += [
    same(19, "Put the soda down here.", "Put down the soda.", HOLDING_SODA),
    same(19, "Leave the soda here.", "Put down the soda.", HOLDING_SODA),
    same(19, "Wait right here.", "Wait.", IN_COPY_ROOM),
    same(19, "Stay here for a minute.", "Wait for 1 minute.", IN_COPY_ROOM),
    same(19, "Go to the copy room and stay there.", ("Go to the copy room.", "Wait.")),
    same(19, "Pick up the stapler there.", "Pick up the stapler.", IN_COPY_ROOM),
    same(
        19,
        "Go there.",
        "Go to the copy room.",
        "Where is the stapler?",
        note="there: the place just said",
    ),
    asks(19, "Is the soda here?", YES, unlike=(LESSON,)),
    asks(19, "What's here?", r"(?i)soda|garbage|fridge|mug", unlike=(LESSON,)),
    asks(19, "Is Bethany here?", NO, unlike=(YES, LESSON)),
    same(19, "Put the green block down here.", "Put down the green block.", T_GREEN, T),
    same(19, "Wait right here.", "Wait.", world=T),
]

# -- 20. don't and never: never done, never a lesson ----------------------------------------

CASES += [
    refuse(20, "Don't pick up the mug."),
    refuse(20, "Do not go to the copy room."),
    refuse(20, "Never open the pantry."),
    refuse(20, "Don't go to the kitchen.", TOUR_STARTED, note="inside a lesson: no step"),
    refuse(20, "Don't say anything.", TOUR_STEP),
    refuse(20, "Don't throw away the soda."),
    same(
        20,
        "Don't forget to close the fridge.",
        "Close the fridge.",
        FRIDGE_OPEN,
        note="'don't forget to X' asks for X",
    ),
    same(
        20,
        ("Don't leave the pantry open.", "You are done."),
        ("The goal is that the pantry is always closed.", "You are done."),
        "Secure the kitchen.",
    ),
    same(
        20, "Don't leave the light on.", "Make sure the light is always off.", "Turn on the light."
    ),
    refuse(20, "Don't pick up the red block.", world=T),
    asks(
        20,
        "Never put the blue block in the garbage.",
        r"(?i)keep|never|not in the garbage",
        world=T,
        unlike=(LESSON,),
        note="a kept goal, already true: nothing to do but say it is kept",
    ),
    refuse(20, "Don't point to the green block.", "Show the blocks.", world=T),
]

# -- 21. several things with one destination ------------------------------------------------

CASES += [
    same(
        21,
        "Put the soda and the mug on the table.",
        ("Put the soda on the table.", "Put the mug on the table."),
    ),
    same(
        21,
        "Put both the soda and the mug in the fridge.",
        ("Put the soda in the fridge.", "Put the mug in the fridge."),
        FRIDGE_OPEN,
    ),
    same(
        21,
        "Put the soda, the mug and the package in the garbage.",
        (
            "Put the soda in the garbage.",
            "Put the mug in the garbage.",
            "Put the package in the garbage.",
        ),
    ),
    same(
        21,
        "Discard the mug and the package.",
        ("Discard the mug.", "Discard the package."),
        DISCARD,
    ),
    same(
        21,
        "Give the stapler and the papers to Bethany.",
        ("Give the stapler to Bethany.", "Give the papers to Bethany."),
    ),
    same(
        21,
        "Put the soda on the table and the mug in the garbage.",
        ("Put the soda on the table.", "Put the mug in the garbage."),
    ),
    same(
        21,
        "Put the green block and the blue block in the garbage.",
        ("Put the green block in the garbage.", "Put the blue block in the garbage."),
        world=T,
    ),
    same(
        21,
        "Put the green block and the blue block in the pantry.",
        ("Put the green block in the pantry.", "Put the blue block in the pantry."),
        T_PANTRY_OPEN,
        T,
    ),
    same(
        21,
        "Point to the red block and the green block.",
        ("Point to the red block.", "Point to the green block."),
        world=T,
    ),
]

# -- 22. sets of things ---------------------------------------------------------------------

CASES += [
    same(22, "Pick up whatever is on the table.", "Pick up the package."),
    same(22, "Put everything on the table in the garbage.", "Put the package in the garbage."),
    same(22, "Discard everything that is on the table.", "Discard the package.", DISCARD),
    same(
        22,
        "Pick up each thing on the table.",
        "Pick up the package.",
        note="the desk has a lamp on it too, that cannot be carried: the table has one thing",
    ),
    same(22, "Pick up all the papers.", "Pick up the papers.", IN_COPY_ROOM),
    same(22, "Put all the papers in the garbage.", "Put the papers in the garbage.", IN_COPY_ROOM),
    same(
        22,
        "Point to every block.",
        (
            "Point to the red block.",
            "Point to the blue block.",
            "Point to the green block.",
            "Point to the yellow block.",
        ),
        world=T,
        any_order=True,
    ),
    same(
        22,
        "Put everything on the red block on the table.",
        "Put the yellow block on the table.",
        world=T,
    ),
    refuse(
        22, "Discard everything in the spoon drawer.", DISCARD, note="no such place: nothing to do"
    ),
]

# -- 23. where a thing comes from -----------------------------------------------------------

CASES += [
    same(23, "Take the milk out of the fridge.", "Pick up the milk.", FRIDGE_OPEN),
    same(23, "Pick up the milk from the fridge.", "Pick up the milk.", FRIDGE_OPEN),
    same(23, "Get the juice out of the pantry.", "Pick up the juice.", PANTRY_OPEN),
    same(23, "Pick up the apple from the pantry.", "Pick up the apple.", PANTRY_OPEN),
    same(23, "Pick up the package from the table.", "Pick up the package."),
    same(23, "Pick up the glass from the desk.", "Pick up the glass.", IN_MAIN_OFFICE),
    same(23, "Pick up the stapler from the copy room.", "Pick up the stapler."),
    same(23, "Get the papers from the copy room.", "Pick up the papers."),
    starts(
        23,
        "Bring the stapler from the copy room to the kitchen.",
        "bring",
        "stapler",
        "copy-room",
        "kitchen",
        note="bring is no task yet (a synonym only of a deliver taught): a lesson with both places",
    ),
    same(23, "Get the yellow block from the red block.", "Pick up the yellow block.", world=T),
    same(23, "Take the yellow block off the red block.", "Pick up the yellow block.", world=T),
]
