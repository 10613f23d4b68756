"""Everyday wordings, second part (classes 24-37 of the paraphrase suite): a held-out measure
of the mechanisms of session 9, written before they were built:

- goals: a second goal after the first was reached, "make sure" / "ensure" as goals, "make
  sure to" / "remember to" as the command, several goals introduced as a list (24-27);
- questions about the present and the past, answered from beliefs and the session's journal
  (28-29);
- conditions said after the command or with other words, an unseen condition looked at,
  "here" / "there", lesson endings in other words (30-33);
- "both X and Y" and where a thing is taken from, sets with a destination, corrections in
  everyday words, fillers and typos (34-37).

The sentences were written as a new user would word them, without reading the mechanisms'
own tests or the sentences of benchmarks/everyday.py, tests/ and docs/ (none is reused): they
measure whether the mechanisms generalize, not whether particular sentences work.
paraphrases.py appends them to its CASES after those of everyday.py (import this module
through paraphrases, which defines the helpers)."""

from __future__ import annotations

from everyday import ANY, DONE, LESSON, MUG, NO, T_SHOW, TOUR_STARTED, TOUR_STEP, YES, T, asks
from paraphrases import CLASSES as SUITE_CLASSES
from paraphrases import (
    DISCARD,
    FRIDGE_OPEN,
    HOLDING_SODA,
    IN_COPY_ROOM,
    IN_MAIN_OFFICE,
    PANTRY_OPEN,
    T_GREEN,
    T_PANTRY_OPEN,
    T_YELLOW,
    Case,
    Lines,
    refuse,
    same,
)

CLASSES: dict[int, str] = {
    24: "one more goal after the first was reached",
    25: "make sure and ensure as goals",
    26: "reminders as commands",
    27: "several goals introduced as a list",
    28: "questions about the present",
    29: "questions about the past and the session",
    30: "conditions after the command or in other words",
    31: "a condition not yet seen",
    32: "here and there, again",
    33: "more lesson endings",
    34: "both, and where a thing is taken from",
    35: "sets with a destination",
    36: "corrections in everyday words",
    37: "fillers and typos",
}
SUITE_CLASSES.update(CLASSES)  # before any case is made: a case checks that its class exists


ACTED = r"(?i)^I (pick|put|open|close|go|turn|point)"  # a step said as done

PACKAGE = ("Pick up the package.",)
LIGHT_ON = ("Turn on the light.",)
BOTH_OPEN = ("Approach the fridge.", "Open the fridge.", "Approach the pantry.", "Open the pantry.")

CASES: list[Case] = []

# -- 24. one more goal, said after the first goal was reached --------------------------------

TIDY = ("Tidy the kitchen.",)
SODA_IN_FRIDGE = "The goal is that the soda is in the fridge."
SODA_AND_LIGHT = ("The goal is that the soda is in the fridge and the light is on.",)
STOW = ("Stow the package.",)
PACKAGE_GONE = "The goal is that the package is in the garbage."
PACKAGE_AND_PANTRY = ("The goal is that the package is in the garbage and the pantry is open.",)
ARRANGE = ("Arrange the blocks.",)
GREEN_ON_BLUE = "The goal is that the green block is on the blue block."
GREEN_AND_PANTRY = (
    "The goal is that the green block is on the blue block and the pantry is open.",
)


def more(said: str, ctx: Lines = TIDY, first: str = SODA_IN_FRIDGE, both: Lines = SODA_AND_LIGHT,
         world: str = "office") -> Case:  # fmt: skip
    return same(24, (first, said), both, ctx, world, any_order=True)


CASES += [
    more("Additionally, the light should be on."),
    more("Oh, and the light has to be on."),
    more("In addition, I want the light on."),
    more("The light needs to be on too."),
    more("Another goal: the light is on."),
    more("Also make sure the light is on."),
    more("Also, the pantry must be open.", STOW, PACKAGE_GONE, PACKAGE_AND_PANTRY),
    more("And the pantry should be opened too.", STOW, PACKAGE_GONE, PACKAGE_AND_PANTRY),
    more("There's one more goal: the pantry is open.", STOW, PACKAGE_GONE, PACKAGE_AND_PANTRY),
    more("Also, I'd like the pantry open.", ARRANGE, GREEN_ON_BLUE, GREEN_AND_PANTRY, T),
    more("Oh, the cupboard needs to be open too.", ARRANGE, GREEN_ON_BLUE, GREEN_AND_PANTRY, T),
    more("I also want the pantry opened.", ARRANGE, GREEN_ON_BLUE, GREEN_AND_PANTRY, T),
]

# -- 25. "make sure" and "ensure" as goals, in a lesson and out of one ------------------------

CASES += [
    same(25, "Make sure the printer is on.", "Turn on the printer.", IN_COPY_ROOM),
    same(25, "Ensure the fridge is open.", "Open the fridge."),
    same(25, "Ensure that the pantry is shut.", "Close the pantry.", PANTRY_OPEN),
    same(25, "Please make sure the mug ends up in the garbage.", "Put the mug in the garbage."),
    same(25, "Could you ensure the package is in the trash?", "Put the package in the garbage."),
    same(
        25,
        "Make sure that the soda is in the fridge.",
        "The goal is that the soda is in the fridge.",
        "Store the soda.",
    ),
    same(
        25,
        "Ensure the package is in the garbage.",
        "The goal is that the package is in the garbage.",
        "Clear the table.",
    ),
    same(
        25,
        "You need to ensure that the mug is on the table.",
        "The goal is that the mug is on the table.",
        "Set out the mug.",
    ),
    same(25, "Ensure the pantry is open.", "Open the pantry.", world=T),
    same(
        25,
        "Make sure that the green block is on the blue block.",
        "The goal is that the green block is on the blue block.",
        "Stack the blocks.",
        world=T,
    ),
    same(
        25,
        "Ensure that the yellow block ends up in the garbage.",
        "The goal is that the yellow block is in the garbage.",
        "Clean up the blocks.",
        world=T,
    ),
    refuse(25, "Make sure the soda is switched on.", note="the soda is not switched on or off"),
]

# -- 26. "make sure to", "be sure to", "remember to": the command itself -----------------------

CASES += [
    same(26, "Remember to shut the fridge.", "Close the fridge.", FRIDGE_OPEN),
    same(26, "Be sure to turn off the light.", "Turn off the light.", LIGHT_ON),
    same(26, "Make sure to grab the package.", "Pick up the package."),
    same(26, "Please remember to open the pantry.", "Open the pantry."),
    same(26, "Don't forget to pick up the mug.", "Pick up the mug."),
    same(26, "Make sure you find Bethany.", "Find Bethany."),
    same(
        26,
        "Remember to go to the copy room.",
        "Go to the copy room.",
        TOUR_STEP,
        note="a step of a lesson",
    ),
    same(
        26,
        "Don't forget to say 'Welcome to the office.'",
        "Say 'Welcome to the office.'",
        TOUR_STEP,
    ),
    same(26, "Be sure to point to the green block.", "Point to the green block.", world=T),
    same(26, "Remember to close the cupboard.", "Close the pantry.", T_PANTRY_OPEN, T),
    same(26, "Make sure to pick up the yellow block.", "Pick up the yellow block.", world=T),
    refuse(26, "Remember to.", note="no command after the reminder"),
]

# -- 27. several goals, introduced as a list --------------------------------------------------


def goals(
    said: str, ctx: Lines = TIDY, both: Lines = SODA_AND_LIGHT, world: str = "office"
) -> Case:
    return same(27, said, both, ctx, world, any_order=True)


CASES += [
    goals("There are two goals. The soda is in the fridge and the light is on."),
    goals("The goals: the soda is in the fridge and the light is on."),
    goals("I have two goals: the soda should be in the fridge and the light should be on."),
    goals("Here are the goals: the soda is in the fridge and the light is on."),
    goals("Two goals: the soda is in the fridge, and the light is on."),
    goals("The goals are that the soda is in the fridge and that the light is on."),
    goals(
        "The goals are: the package is in the garbage and the pantry is open.",
        STOW,
        PACKAGE_AND_PANTRY,
    ),
    goals(
        "There are two goals: the package is in the trash and the pantry is open.",
        STOW,
        PACKAGE_AND_PANTRY,
    ),
    goals(
        "Your goals are: the package is in the garbage and the pantry is open.",
        STOW,
        PACKAGE_AND_PANTRY,
    ),
    goals(
        "The goals are: the green block is on the blue block and the pantry is open.",
        ARRANGE,
        GREEN_AND_PANTRY,
        T,
    ),
    goals(
        "There are two goals: the pantry is open and the green block is on the blue block.",
        ARRANGE,
        GREEN_AND_PANTRY,
        T,
    ),
]

# -- 28. questions about the present: what it holds, where it is, what is here ----------------

CASES += [
    asks(28, "What's in your hand?", r"(?i)mug", ctx=MUG, unlike=(LESSON,)),
    asks(28, "What are you carrying right now?", r"(?i)package", ctx=PACKAGE, unlike=(LESSON,)),
    asks(28, "Are your hands empty?", YES, unlike=(LESSON,)),
    asks(28, "Tell me where you are.", r"(?i)main office", ctx=IN_MAIN_OFFICE, unlike=(LESSON,)),
    asks(28, "What room is this?", r"(?i)copy room", ctx=IN_COPY_ROOM, unlike=(LESSON,)),
    asks(28, "What is in this room?", r"(?i)stapler|papers|printer", ctx=IN_COPY_ROOM),
    asks(28, "What can you see around you?", r"(?i)soda|fridge|garbage|table|mug"),
    asks(28, "What's on the desk?", r"(?i)book|lamp|glass", ctx=IN_MAIN_OFFICE),
    asks(28, "Who is in here?", r"(?i)david", ctx=IN_MAIN_OFFICE, unlike=(LESSON,)),
    asks(28, "What are you holding now?", r"(?i)yellow", ctx=T_YELLOW, world=T),
    asks(28, "What's on top of the red block?", r"(?i)yellow", world=T),
    asks(28, "What do you see on the table?", r"(?i)block", world=T, unlike=(LESSON,)),
    asks(28, "Where is the green block right now?", r"(?i)table", world=T),
]

# -- 29. questions about the past and the session: the journal, the tasks, the lesson --------

PUT_PACKAGE = ("Pick up the package.", "Put the package in the garbage.")

CASES += [
    asks(29, "What happened to the soda?", r"(?i)garbage", ctx=DISCARD, unlike=(LESSON,)),
    asks(29, "Where did you put the package?", r"(?i)garbage", ctx=PUT_PACKAGE),
    asks(29, "What did you do last?", r"(?i)open", ctx=FRIDGE_OPEN, unlike=(LESSON,)),
    asks(29, "What was your last step?", r"(?i)pick|mug", ctx=MUG, unlike=(LESSON,)),
    asks(
        29,
        "Tell me everything you have done.",
        r"(?i)copy room",
        r"(?i)printer",
        ctx=(*IN_COPY_ROOM, "Turn on the printer."),
    ),
    asks(29, "Which tasks do you know?", r"(?i)discard", ctx=DISCARD, unlike=(LESSON,)),
    asks(29, "What have I taught you so far?", r"(?i)tour|lead", ctx=(*TOUR_STEP, *DONE)),
    asks(29, "What are you up to?", r"(?i)tour|lead|learn", ctx=TOUR_STEP, unlike=(ACTED,)),
    asks(29, "What task are you learning?", r"(?i)tour|lead", ctx=TOUR_STARTED, unlike=(ACTED,)),
    asks(29, "Have you opened the fridge yet?", YES, ctx=FRIDGE_OPEN, unlike=(LESSON,)),
    asks(29, "Have you been to the copy room?", NO, unlike=(YES, LESSON)),
    asks(29, "What did you do with the green block?", r"(?i)pick|green", ctx=T_GREEN, world=T),
    asks(29, "Which tasks have you learned?", r"(?i)show", ctx=(*T_SHOW, *DONE), world=T),
]

# -- 30. conditions said after the command, or with other words --------------------------------

CASES += [
    same(30, "Turn on the light if it's off.", "Turn on the light."),
    same(30, "Pick up the mug if it is in the kitchen.", "Pick up the mug."),
    same(30, "Shut the fridge in case it's open.", "Close the fridge.", FRIDGE_OPEN),
    same(30, "Provided that the pantry is closed, open it.", "Open the pantry."),
    same(
        30, "If you are holding the mug, put it in the garbage.", "Put the mug in the garbage.", MUG
    ),
    same(30, "In case you're carrying the soda, drop it.", "Put down the soda.", HOLDING_SODA),
    same(
        30,
        "As long as the package is on the table, take it and throw it in the trash.",
        ("Pick up the package.", "Put the package in the garbage."),
    ),
    asks(
        30,
        "Turn off the light if it is on.",
        ANY,
        unlike=(ACTED, LESSON),
        note="the light is off: nothing to do",
    ),
    asks(30, "Open the fridge if the pantry is open.", ANY, unlike=(ACTED, LESSON)),
    same(30, "Open the cupboard if it is closed.", "Open the pantry.", world=T),
    same(
        30,
        "Put the yellow block on the table if it's on the red block.",
        ("Pick up the yellow block.", "Put the yellow block on the table."),
        world=T,
    ),
    same(
        30,
        "Provided the green block is on the table, pick it up.",
        "Pick up the green block.",
        world=T,
    ),
    refuse(30, "Pick up the mug if.", note="a condition with nothing after it"),
]

# -- 31. a condition not seen yet: it goes and looks, and says what it does -------------------

CASES += [
    same(
        31, "If the book is on the desk, grab it.", ("Go to the main office.", "Pick up the book.")
    ),
    same(
        31,
        "Pick up the stapler if it's in the copy room.",
        ("Go to the copy room.", "Pick up the stapler."),
    ),
    same(
        31,
        "If the glass is on the desk, take it.",
        ("Go to the main office.", "Pick up the glass."),
    ),
    same(
        31,
        "In case the printer is off, turn it on.",
        ("Go to the copy room.", "Turn on the printer."),
    ),
    same(
        31,
        "If the lamp in the main office is off, switch it on.",
        ("Go to the main office.", "Turn on the lamp."),
    ),
    same(
        31,
        "If the box is in the copy room, pick it up.",
        "Go to the copy room.",
        note="it is not there: looking is all it does",
    ),
    same(
        31,
        "Grab the book if it's in the copy room.",
        "Go to the copy room.",
        note="the book is not in the copy room",
    ),
    same(
        31,
        "If the apple is in the pantry, take it.",
        ("Approach the pantry.", "Open the pantry.", "Pick up the apple."),
        note="inside the closed pantry: it opens it to look",
    ),
    same(
        31,
        "If the milk is in the fridge, pick it up.",
        ("Approach the fridge.", "Open the fridge.", "Pick up the milk."),
    ),
    same(
        31,
        "Provided the papers are in the copy room, pick them up.",
        ("Go to the copy room.", "Pick up the papers."),
    ),
]

# -- 32. here and there ------------------------------------------------------------------------

CASES += [
    same(32, "Drop the mug here.", "Put down the mug.", MUG),
    same(32, "Set it down here.", "Put down the soda.", HOLDING_SODA),
    same(32, "Leave the package right here.", "Put down the package.", PACKAGE),
    same(32, "Just wait here.", "Wait.", IN_MAIN_OFFICE),
    same(32, "Please stay right here.", "Wait.", IN_COPY_ROOM),
    same(32, "Head over there.", "Go to the main office.", "Where is David?"),
    same(32, "Go over there, please.", "Go to the conference room.", "Where is Bethany?"),
    same(32, "Can you go there?", "Go to the copy room.", "Where are the papers?"),
    same(
        32,
        "Go there and pick it up.",
        ("Go to the main office.", "Pick up the book."),
        "Where is the book?",
    ),
    refuse(32, "Head there.", note="no place said before"),
    same(32, "Put the block down here.", "Put down the yellow block.", T_YELLOW, T),
    same(32, "Wait here, please.", "Wait.", world=T),
]

# -- 33. more lesson endings ------------------------------------------------------------------

CLEAN_TABLE = ("Clean the table.", "Pick up the package.", "Put the package in the garbage.")


def ends(said: str, ctx: Lines = TOUR_STEP, world: str = "office") -> Case:
    return same(33, said, DONE, ctx, world)


CASES += [
    ends("That is everything for this task."),
    ends("Okay, we're done with this."),
    ends("This task is finished."),
    ends("The tour is finished now."),
    ends("That concludes the tour."),
    ends("All done with the tour!"),
    ends("End of task."),
    ends("The table is clean now, you're done.", CLEAN_TABLE),
    ends("That's how you clean the table.", CLEAN_TABLE),
    ends("Cleaning the table is done.", CLEAN_TABLE),
    ends("That's the end of it.", T_SHOW, T),
    ends("We are finished with this task.", T_SHOW, T),
    ends("Showing the blocks is complete.", T_SHOW, T),
]

# -- 34. both X and Y; where a thing is taken from -------------------------------------------

CASES += [
    same(34, "Open both the fridge and the pantry.", ("Open the fridge.", "Open the pantry.")),
    same(
        34,
        "Close both the fridge and the pantry.",
        ("Close the fridge.", "Close the pantry."),
        BOTH_OPEN,
    ),
    same(
        34,
        "Discard both the mug and the package.",
        ("Discard the mug.", "Discard the package."),
        DISCARD,
    ),
    same(34, "Find both David and Bethany.", ("Find David.", "Find Bethany.")),
    same(
        34,
        "Point to both the red block and the yellow block.",
        ("Point to the red block.", "Point to the yellow block."),
        world=T,
    ),
    same(34, "Take the apple out of the pantry.", "Pick up the apple.", PANTRY_OPEN),
    same(34, "Grab the cereal out of the pantry.", "Pick up the cereal.", PANTRY_OPEN),
    same(34, "Get the milk carton from the fridge.", "Pick up the milk.", FRIDGE_OPEN),
    same(34, "Take the book from the desk.", "Pick up the book.", IN_MAIN_OFFICE),
    same(34, "Take the papers from the copy room.", "Pick up the papers."),
    same(34, "Take the green block off the table.", "Pick up the green block.", world=T),
    same(
        34,
        "Grab the yellow block from on top of the red block.",
        "Pick up the yellow block.",
        world=T,
    ),
    refuse(34, "Take the soda out of the pantry.", note="the soda is not in the pantry"),
]

# -- 35. sets of things, with a destination ----------------------------------------------------

CASES += [
    same(35, "Put whatever is on the table in the trash.", "Put the package in the garbage."),
    same(35, "Throw everything on the table into the garbage.", "Put the package in the garbage."),
    same(
        35,
        "Put everything that's on the table in the fridge.",
        "Put the package in the fridge.",
        FRIDGE_OPEN,
    ),
    same(
        35,
        "Drop whatever's on the desk into the trash.",
        ("Put the book in the garbage.", "Put the glass in the garbage."),
        any_order=True,
        note="the lamp is on the desk too, and cannot be carried",
    ),
    same(
        35,
        "Put everything in the pantry on the table.",
        (
            "Put the apple on the table.",
            "Put the cereal on the table.",
            "Put the juice on the table.",
        ),
        PANTRY_OPEN,
        any_order=True,
    ),
    same(
        35,
        "Put all the papers on the table.",
        "Put the papers on the table.",
        IN_COPY_ROOM,
    ),
    same(
        35,
        "Put everything on the red block in the pantry.",
        "Put the yellow block in the pantry.",
        T_PANTRY_OPEN,
        T,
    ),
    same(
        35,
        "Throw whatever is on the red block in the garbage.",
        "Put the yellow block in the garbage.",
        world=T,
    ),
    same(
        35,
        "Put every small block in the garbage.",
        ("Put the green block in the garbage.", "Put the yellow block in the garbage."),
        world=T,
        any_order=True,
    ),
    refuse(35, "Put everything on the shelf in the garbage.", note="no shelf"),
]

# -- 36. corrections in everyday words -------------------------------------------------------

CASES += [
    same(36, "Sorry, I meant the package.", "Pick up the package.", MUG),
    same(36, "No, I meant the soda, sorry.", "Pick up the soda.", MUG),
    same(36, "Oh, I meant the conference room.", "Go to the conference room.", IN_MAIN_OFFICE),
    same(
        36,
        "My bad, I meant the main office.",
        "Go to the main office.",
        IN_COPY_ROOM,
        note="straight to the place meant, not back first",
    ),
    same(36, "Wait, I meant the fridge.", "Approach the fridge.", "Approach the pantry."),
    same(36, "Oops, I meant David.", "Find David.", "Find Bethany."),
    same(36, "Undo that, please.", "Close the fridge.", FRIDGE_OPEN),
    same(36, "Please undo that.", "Close the pantry.", PANTRY_OPEN),
    same(36, "Undo the last thing you did.", "Turn off the light.", LIGHT_ON),
    same(36, "Sorry, I meant the yellow block.", "Pick up the yellow block.", T_GREEN, T),
    same(
        36,
        "Oh sorry, I meant the green one.",
        "Point to the green block.",
        "Point to the red block.",
        T,
    ),
    same(36, "Undo your last step.", "Close the pantry.", T_PANTRY_OPEN, T),
    refuse(36, "Sorry, I meant the spaceship.", MUG, note="no spaceship"),
    refuse(36, "Undo that, please.", note="nothing done yet to undo"),
]

# -- 37. fillers dropped, typos named and not acted on -----------------------------------------

CASES += [
    same(37, "Um, pick up the package.", "Pick up the package."),
    same(37, "Well, go to the hallway.", "Go to the hallway."),
    same(37, "Uh, open the pantry.", "Open the pantry."),
    same(37, "Hmm, turn on the light.", "Turn on the light."),
    same(37, "Well, um, close the fridge.", "Close the fridge.", FRIDGE_OPEN),
    same(37, "Um, the goal is that the soda is in the garbage.", DISCARD[1], DISCARD[0]),
    same(37, "Uh, go to the copy room.", "Go to the copy room.", TOUR_STEP),
    same(37, "Er, point to the yellow block.", "Point to the yellow block.", world=T),
    same(37, "Well, pick up the blue block.", "Pick up the blue block.", world=T),
    refuse(37, "Go to the confrence room.", note="a typo: no room by that name"),
    refuse(37, "Pick up the staplr.", IN_COPY_ROOM),
    refuse(37, "Open the frdge."),
    refuse(37, "Find Davd."),
    refuse(37, "Point to the yelow block.", world=T),
]
