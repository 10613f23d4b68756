"""Semantic frames: what the parser makes of a sentence, before grounding to entities."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Restriction:
    """ "that is on the table": what a noun phrase's thing must be in or on."""

    relation: str
    place: NounPhrase


@dataclass(frozen=True, slots=True)
class NounPhrase:
    """ "the green mug": determiner "the", modifiers ("green",), head "mug".

    Words are lower-case; `text` is the phrase as typed, determiner included, in its original
    case ("The Green Mug"). A phrase with no determiner ("David", "left", "forward") may be a
    proper name or a bare concept word; grounding decides."""

    text: str
    head: str
    modifiers: tuple[str, ...] = ()
    determiner: str | None = None
    where: tuple[Restriction, ...] = ()  # "the mug that is on the table", "the book on the desk"
    part: NounPhrase | None = None  # "the storage location of the milk": "storage location"

    @property
    def words(self) -> tuple[str, ...]:
        return (*self.modifiers, self.head)


@dataclass(frozen=True, slots=True)
class Quoted:
    """A quoted text, as in "Say 'This is the main office.'"."""

    text: str


@dataclass(frozen=True, slots=True)
class Number:
    """A number with an optional unit word, as in "Drive forward 2 meters."."""

    value: float
    unit: str | None = None


ArgValue = NounPhrase | Quoted | Number


@dataclass(frozen=True, slots=True)
class FrameArg:
    """An argument of a command: `role` is "" for a direct object, else the preposition as
    written ("to", "into", "onto", "in")."""

    role: str
    value: ArgValue


@dataclass(frozen=True, slots=True)
class CommandFrame:
    """An imperative: "Pick the soda up." -> verb "pick", particle "up", args (the soda)."""

    text: str
    verb: str
    particle: str | None
    args: tuple[FrameArg, ...]
    also: bool = False  # "and the stapler": the verb before it again, on another thing
    negated: bool = False  # "Don't open the fridge.": not to be done (object_states.py)

    @property
    def verb_phrase(self) -> str:
        return f"{self.verb} {self.particle}" if self.particle else self.verb

    def particled(self) -> CommandFrame | None:
        """The command with the word right after its verb read as the verb's particle, where
        the grammar has no such particle: a preposition ("Turn on the light": "turn on", the
        light) or a lone word ("Look around.": "look around"). None if there is no such word;
        the domain's lexicon says whether the verb phrase is one of its own."""
        if self.particle is not None or not self.args:
            return None
        first, rest = self.args[0], self.args[1:]
        if first.role:  # a phrase with a preposition comes first only right after the verb
            return CommandFrame(
                self.text, self.verb, first.role, (FrameArg("", first.value), *rest)
            )
        v = first.value
        if isinstance(v, NounPhrase) and not (v.determiner or v.modifiers or v.where):
            return CommandFrame(self.text, self.verb, v.head, rest)
        return None


NUMBER_WORDS = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "twenty": 20,
    "thirty": 30,
    "ninety": 90,
    "hundred": 100,
}  # the number words of the grammar

CATEGORY = "is-a"  # the relation of a clause "X is a Y": Y names a kind or category of X
CLOCK = "o'clock"  # "it is 9:00": the object's head is the time, in seconds since midnight
IDENTITY = "is-the"  # "David's office is the main office": the object is the same thing


@dataclass(frozen=True, slots=True)
class Clause:
    """One clause of a goal: "the soda is in the garbage" -> subject (the soda), relation
    "in", object (the garbage); "the fridge is closed" -> relation "closed", no object;
    "David is holding the package" -> relation "holding". "you" is the robot."""

    subject: NounPhrase
    relation: str
    object: NounPhrase | None = None
    negated: bool = False
    lasting: str = ""  # "always" or "never" (negated already): a goal that is kept


def state_of(np: NounPhrase) -> Clause | None:
    """ "the fridge closed", read as one noun phrase ("I want the fridge closed"): the
    clause that the thing is in the state its last word names; None for a single word."""
    if not np.modifiers:
        return None
    *modifiers, head = np.modifiers
    subject = NounPhrase(np.text.rsplit(" ", 1)[0], head, tuple(modifiers), np.determiner)
    return Clause(subject, np.head)


@dataclass(frozen=True, slots=True)
class GoalFrame:
    """ "The goal is that <clause> and <clause> ...", and the goal said as a wish ("The soda
    should be in the garbage."). `only` is "The only goal is ...": the whole goal."""

    text: str
    clauses: tuple[Clause, ...]
    only: bool = False
    turn: bool = False  # "The next goal is ...": one goal in turn, more may follow
    more: bool = False  # "Another goal is ...", "... too": one more goal of the task just taught

    @property
    def keep(self) -> bool:
        """ "... is always in the fridge", "Never leave the fridge open.": a kept goal."""
        return any(c.lasting for c in self.clauses)


@dataclass(frozen=True, slots=True)
class FactFrame:
    """What the instructor tells as true: "The milk is in the fridge.", "The fork is a
    utensil.", "The mug is David's." (language/facts.py reads it)."""

    text: str
    clauses: tuple[Clause, ...]


@dataclass(frozen=True, slots=True)
class StepsFrame:
    """Several commands in one sentence, in order: "Pick up the papers and put them on the
    table." Each is a step as if it had been said alone."""

    text: str
    steps: tuple[CommandFrame, ...]


@dataclass(frozen=True, slots=True)
class QuestionFrame:
    """A question to the robot, answered from what it believes and knows; never a task.

    `kind` is abilities, doing, where, contents, who, task (how a task is done), goal (its
    goal), whether, why (a subtask done: `command`, or the last one), why_not (a subtask
    not done) or would (what it would do for `command`); `subject` the thing asked about;
    `relation` the preposition ("in") or state, and `object` what follows it; `task` the
    verb asked about."""

    text: str
    kind: str
    subject: NounPhrase | None = None
    relation: str | None = None
    object: NounPhrase | None = None
    task: str | None = None
    negated: bool = False
    command: CommandFrame | None = None


@dataclass(frozen=True, slots=True)
class DoneFrame:
    """ "You are done." ends a task that has no goal."""

    text: str


@dataclass(frozen=True, slots=True)
class StopFrame:
    """ "Stop." gives up the task at hand without learning from it."""

    text: str


@dataclass(frozen=True, slots=True)
class SynonymFrame:
    """ "Toss means discard.": `word` is another word for the task `task` (verb phrases)."""

    text: str
    word: str
    task: str


@dataclass(frozen=True, slots=True)
class ForgetFrame:
    """ "Forget how to discard.": the learned task `task` (a verb phrase) leaves memory."""

    text: str
    task: str


@dataclass(frozen=True, slots=True)
class AgainFrame:
    """ "Do the same with the mug.": the last command, with `thing` for its first thing;
    "Do it again.": the last command as it was (no `thing`)."""

    text: str
    thing: NounPhrase | None = None


@dataclass(frozen=True, slots=True)
class ConditionFrame:
    """ "If the fridge is closed then open the fridge." (`otherwise`: "Otherwise ...", with
    no clauses of its own): a step or goal taken only when the clauses hold."""

    text: str
    clauses: tuple[Clause, ...]
    body: CommandFrame | GoalFrame | StepsFrame
    otherwise: bool = False
    unclear: tuple[str, ...] = ()  # "Put the soda in the fridge if it is open.": which "it"


@dataclass(frozen=True, slots=True)
class LoopFrame:
    """ "Repeat the following tasks three times." (no body: the steps said next are it),
    "Turn right four times.", "Move the mug into the sink until the table is clear."
    `times` counts the passes; else the clauses are tested before each (`until`: the loop
    ends once they hold; else it goes on while they hold)."""

    text: str
    body: CommandFrame | StepsFrame | None  # steps: "While C, pick it up and ..."
    times: int = 0
    clauses: tuple[Clause, ...] = ()
    until: bool = False
    clock: int = -1  # "until 9:00": seconds since midnight
    first: bool = False  # the condition said first: "While C, open it." ("it" is of C)


@dataclass(frozen=True, slots=True)
class RepeatFrame:
    """ "Repeat.": the steps of the loop being taught are all said."""

    text: str


@dataclass(frozen=True, slots=True)
class TimedFrame:
    """ "At 8:15, move the mug onto the table." (`at`: seconds since midnight), "After five
    minutes, close the fridge." (`after`: how long)."""

    text: str
    body: CommandFrame | StepsFrame
    at: int = -1
    after: Number | None = None


@dataclass(frozen=True, slots=True)
class TriggerFrame:
    """ "Whenever you see the soda, pick it up.": a standing rule for the session."""

    text: str
    clauses: tuple[Clause, ...]
    body: CommandFrame | StepsFrame


@dataclass(frozen=True, slots=True)
class UnwatchFrame:
    """ "Stop watching for David.": the standing rules about it end (all of them: none)."""

    text: str
    thing: NounPhrase | None


@dataclass(frozen=True, slots=True)
class ClockFrame:
    """A `!` line about time: "! It is 9:00." (`at`), "! Ten minutes pass." (`passes`)."""

    text: str
    at: int = -1
    passes: Number | None = None


@dataclass(frozen=True, slots=True)
class CorrectionFrame:
    """ "No, put it on the table.", "Undo that.": the last step taken back, and `steps`
    said instead (none: only taken back). "No, not the mug, the soda.": the last step done
    again with `meant` in place of what it named (`instead_of`, else the like of `meant`)."""

    text: str
    steps: tuple[CommandFrame, ...] = ()
    meant: FrameArg | None = None
    instead_of: FrameArg | None = None
    refused: str = ""  # why it cannot be taken ("Put the soda back.", when it was not moved)
    which: str = ""  # "thing" ("Wrong one."), "place" ("Wrong place."): ask which was meant
    instead: bool = False  # "... instead (of the mug)": with no step to replace, the command


@dataclass(frozen=True, slots=True)
class RegoalFrame:
    """ "Stop, the goal is that the soda is in the fridge.": the goal of the task at hand
    (or just done) corrected, for this case, or for the task (`always`)."""

    text: str
    goal: GoalFrame
    always: bool = False


@dataclass(frozen=True, slots=True)
class EditFrame:
    """An edit of a learned task's steps, said of the task `task` ("the tour"): a step
    added (`step`, at `place`: "first", "last", or "after"/"before" the step of `anchor`),
    or dropped (`step`, or by its `place`: "last", "first", "second", ...)."""

    text: str
    task: NounPhrase
    add: bool
    step: CommandFrame | None = None
    place: str = ""
    anchor: ArgValue | None = None


@dataclass(frozen=True, slots=True)
class ReteachFrame:
    """ "Let me teach you again how to discard.": `command` (its arguments may be left
    out) is taught anew, and replaces what was learned once the new lesson is over."""

    text: str
    command: CommandFrame


@dataclass(frozen=True, slots=True)
class UndoChangeFrame:
    """ "Undo the last change to the tour.": the last edit of the task `task` taken back."""

    text: str
    task: NounPhrase


Frame = (
    RegoalFrame
    | TimedFrame
    | TriggerFrame
    | UnwatchFrame
    | ClockFrame
    | ForgetFrame
    | CorrectionFrame
    | EditFrame
    | ReteachFrame
    | UndoChangeFrame
    | ConditionFrame
    | LoopFrame
    | RepeatFrame
    | AgainFrame
    | SynonymFrame
    | CommandFrame
    | StepsFrame
    | GoalFrame
    | DoneFrame
    | StopFrame
    | QuestionFrame
    | FactFrame
)
