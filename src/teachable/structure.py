"""Hearing what gives a task its structure: "If ... then ...", "Otherwise ...", "Repeat the
following tasks three times.", "... until ...", "Repeat.", and commands over a set ("Put
all the blocks on the table.") or over a new thing each time ("Move an object from the
table into the sink." in a loop). The conditions are read here (language/conditions.py)
and handed to the executive, which adds the nodes to the task's goal graph; the dialog
says what comes of it."""

from __future__ import annotations

import typing
from collections.abc import Mapping
from dataclasses import dataclass, replace

from teachable.acting import Question
from teachable.executive import Executive
from teachable.language import messages
from teachable.language.conditions import (
    QUANTIFIED,
    Reading,
    is_indefinite,
    members,
    read_condition,
)
from teachable.language.english import english
from teachable.language.frames import (
    IDENTITY,
    Clause,
    CommandFrame,
    ConditionFrame,
    Frame,
    FrameArg,
    GoalFrame,
    LoopFrame,
    NounPhrase,
    Restriction,
    StepsFrame,
)
from teachable.language.free_relatives import every_placed
from teachable.language.interpret import Command, Interpreter, Offer, Overrides, Problem, Which
from teachable.language.mental import name_of, read_mental
from teachable.language.object_states import stated
from teachable.language.together import each_of
from teachable.learning.variables import general_condition
from teachable.mind import held_values
from teachable.tasks import shaping
from teachable.tasks.tcn import Condition
from teachable.tasks.teaching import is_held
from teachable.world.atoms import Atom, Literal
from teachable.world.calls import Arg
from teachable.world.entities import SELF

PRONOUNS = ("it", "them", "him", "her", "one")


@dataclass(frozen=True, slots=True)
class Asked:
    """The structure was taken; what the executive needs to know next."""

    question: Question | typing.Literal["refused"] | None


Outcome = Asked | Problem | Which | Offer


class Structures:
    def __init__(self, executive: Executive, interpreter: Interpreter) -> None:
        self.executive = executive
        self.interpreter = interpreter

    def condition(self, frame: ConditionFrame, overrides: Overrides) -> Outcome:
        """ "If <clauses> then <step or goal>." and "Otherwise <step or goal>."."""
        ex = self.executive
        if frame.unclear:  # "Put the soda in the fridge if it is open.": which is "it"?
            things = messages.alternatives(list(frame.unclear), "or")
            return Problem(messages.say("unclear_it", things=things, last=frame.unclear[-1]))
        reopened = frame.otherwise and not ex.stack and ex.finished is not None
        if frame.otherwise:
            if reopened and ex.finished is not None:  # after a branch that ended the task
                ex.stack.append(shaping.reopened(ex.finished, branch=True))
            if not (ex.stack and shaping.otherwise(ex.stack[-1])):
                return Problem(messages.say("otherwise_alone"))
            reading = Reading()
            when = None
        elif (tested := self._held(frame.clauses, overrides)) is not None:
            reading, when = Reading(), tested  # "If the answer is yes then ..."
        else:
            read = read_condition(self.interpreter, frame.clauses, ex.beliefs, overrides)
            if not isinstance(read, Reading):
                return read
            reading, when = read, Condition(read.literals)
        told = {**overrides, **self._standing(frame.body, reading)}
        if isinstance(frame.body, GoalFrame):
            goal = self.interpreter.goal(frame.body, ex.beliefs, told)
            if isinstance(goal, Problem | Which):
                return goal
            self.interpreter.note_entities(goal.phrases)
            whole = frame.body.only
            asked = ex.set_goal(goal, whole=whole, when=when, witness=reading.witness)
            if reopened and whole and ex.stack:  # both branches end the task: it is taught
                ex.finish(ex.stack[-1])
                asked = None
            return Asked(asked)
        if isinstance(frame.body, StepsFrame):
            return self.block(frame.body, when, reading, told)
        command = self._command(frame.body, told)
        if not isinstance(command, Command):
            return command
        self.interpreter.note(command.call)
        return Asked(ex.instruct(command, when=when, witness=reading.witness))

    def _command(self, frame: CommandFrame, told: Overrides) -> Command | Problem | Which | Offer:
        """A step said after a condition: one of the agent's own, or a command."""
        ex = self.executive
        names = {*held_values(ex.stack[-1] if ex.stack else None), "answer"}
        names |= {a.value for a in self._asked()} | set(self.interpreter.lexicon.values)
        mental = read_mental(self.interpreter, frame, ex.beliefs, told, names)
        return mental if mental is not None else self.interpreter.command(frame, ex.beliefs, told)

    def block(
        self, steps: StepsFrame, when: Condition | None, reading: Reading, told: Overrides
    ) -> Outcome:
        """Several steps under one condition: the first carries it, the others are entered
        when it was, and when it fails the task goes past them all."""
        ex = self.executive
        commands = []
        for step in steps.steps:  # every step is read before any is done
            command = self.interpreter.command(
                step, ex.beliefs, {**told, **self._standing(step, reading)}
            )
            if not isinstance(command, Command):
                return command
            commands.append(command)
        run = ex.task_at_hand()
        asked: Question | typing.Literal["refused"] | None = None
        first, entered = None, False
        for i, command in enumerate(commands):
            self.interpreter.note(command.call)
            if first is not None:
                run.branch_taken = not entered
            asked = ex.instruct(
                command, when=when if first is None else None, witness=reading.witness
            )
            if first is None:
                first, entered = run.tcn.subgoals[-1], run.taught_entered
            shaping.joined(run, first, i == len(commands) - 1)
            if asked == "refused" or (ex.stack and ex.stack[-1] is not run):
                break  # a step that cannot be taken, or a task to teach first, ends it
            if not entered and run not in ex.stack:
                break  # said with no task, its condition false: the task of it is over
        return Asked(asked)

    def _held(self, clauses: tuple[Clause, ...], overrides: Overrides) -> Condition | None:
        """A condition on values the task holds ("the answer is yes", "the preferred drink
        is unknown", "the answer is the pantry"), tested by what they are; None if a clause
        is about something else."""
        binding = self.executive.stack[-1].binding if self.executive.stack else {}
        equals: list[tuple[str, str]] = []
        negated = {c.negated for c in clauses}
        for c in clauses:
            var = f"?{name_of(c.subject)}"
            if c.subject.determiner != "the" or not is_held(var) or len(negated) > 1:
                return None
            if var not in binding and not any(a.value == var[1:] for a in self._asked()):
                return None
            if c.object is None:
                equals.append((var, c.relation))
            elif c.relation == IDENTITY:
                g = self.interpreter.ground(c.object, self.executive.beliefs, overrides)
                equals.append((var, getattr(g, "entity", None) or name_of(c.object)))
            else:
                return None
        return Condition(equals=tuple(equals), negated=negated == {True})

    def _asked(self) -> list[Arg]:
        """The names the mental steps of the task at hand give values (known or not): the
        answer of an ask, the value recalled or remembered."""
        run = self.executive.stack[-1] if self.executive.stack else None
        nodes = run.tcn.subgoals if run else ()
        out: list[Arg] = []
        for call in (n.perform for n in nodes if n.perform is not None):
            if call.name == "ask":
                out += [Arg("", "answer", "concept")] + [a for a in call.args if a.role == "about"]
            elif call.name == "recall":
                out += [a for a in call.args if a.role == ""]
            elif call.name in ("remember", "memorize"):
                out += [a for a in call.args if a.role == "as"]
        return out

    def loop(self, frame: LoopFrame, overrides: Overrides) -> Outcome:
        """ "Repeat the following tasks three times.", "Turn right four times.", "... until
        the table is clear."."""
        ex = self.executive
        reading = Reading()
        if frame.clauses:
            read = read_condition(self.interpreter, frame.clauses, ex.beliefs, overrides)
            if not isinstance(read, Reading):
                return read
            reading, test = read, Condition(read.literals, negated=frame.until)
        else:
            test = Condition(times=frame.times or 1)
        if frame.body is None:
            run = ex.task_at_hand()
            shaping.begin_loop(run, _general(test, run.binding))
            return Asked(ex.advance())
        if isinstance(frame.body, StepsFrame):
            return self._loop_of_steps(frame.body, test, reading, overrides)
        if frame.first:  # "While the fridge is closed, open it.": the fridge
            overrides = {**overrides, **self._standing(frame.body, reading)}
        command = self.interpreter.command(frame.body, ex.beliefs, overrides)
        if not isinstance(command, Command):
            return command
        self.interpreter.note(command.call)
        return Asked(ex.instruct(command, repeat=test, witness=reading.witness or None))

    def _loop_of_steps(
        self, steps: StepsFrame, test: Condition, reading: Reading, overrides: Overrides
    ) -> Outcome:
        """ "While the fridge is closed, open it and say 'Open.'": the loop's body is the
        steps, each read before any is done ("it" is what the condition names), then closed
        as "Repeat." closes it."""
        ex = self.executive
        commands: list[Command] = []
        for step in steps.steps:
            told = {**overrides, **self._standing(step, reading)} if not commands else {}
            command = self.interpreter.command(step, ex.beliefs, told)
            if not isinstance(command, Command):
                return command
            self.interpreter.note(command.call)  # "it" in the next step
            commands.append(command)
        run = ex.task_at_hand()
        shaping.begin_loop(run, _general(test, run.binding), reading.witness)
        for command in commands:
            asked = ex.instruct(command, witness=reading.witness)
            if asked == "refused" or not ex.stack or ex.stack[-1] is not run:
                return Asked(asked)  # a step that cannot be taken, or a task to teach first
        shaping.end_loop(run)
        return Asked(ex.advance())

    def meant(self, frame: Frame) -> Frame | Problem:
        """The sentence as what it means, before it is heard: a command with a state after
        its object as the goal it states (object_states.py); "Close them." after "Open the
        fridge and the pantry." as the command on each (together.py)."""
        reader = self.interpreter
        frame_or_problem = stated(frame, reader.lexicon, reader.arity)
        if not isinstance(frame_or_problem, CommandFrame):
            return frame_or_problem
        beliefs = self.executive.beliefs

        def names(np: NounPhrase) -> str | None:
            return getattr(reader.ground(np, beliefs, {}), "entity", None)

        each = each_of(frame_or_problem, reader.referents.group, reader.entities, names)
        return each or frame_or_problem

    def quantified(self, frame: CommandFrame, overrides: Overrides) -> Outcome | None:
        """A command over every member of a set ("Discard every can in the kitchen."), or,
        in a loop being taught, over a new thing each pass ("Move an object from the table
        into the sink."); None for any other command."""
        ex = self.executive
        in_loop = bool(ex.stack and ex.stack[-1].loops)
        frame = every_placed(frame, self.interpreter.lexicon.relations)  # "anything on ..."
        for arg in frame.args:
            np = arg.value
            if not isinstance(np, NounPhrase) or np in overrides:
                continue
            every = np.determiner in QUANTIFIED
            one = bool(is_indefinite(np) and np.determiner)  # "a block (on the table)"
            placed = one and self._where_members(frame, np, "?c", overrides)[1] is not np
            if not every and not (one and (in_loop or placed)):
                continue
            var = f"?c{sum(1 for r in ex.stack for v in r.binding if v.startswith('?c')) + 1}"
            if every or placed:  # "every can in the kitchen", when the task takes no "in"
                frame, np = self._where_members(frame, np, var, overrides)
            read = members(self.interpreter, np, var, ex.beliefs, overrides)
            if not isinstance(read, Reading):
                return read
            literals = read.literals + self._from(frame, read.witness[var], var, overrides)
            command = self.interpreter.command(
                frame, ex.beliefs, {**overrides, np: read.witness[var]}
            )
            if not isinstance(command, Command):
                return command
            self.interpreter.note(command.call)
            each = Condition(literals, each=True)
            if every:
                return Asked(ex.instruct(command, repeat=each, witness=read.witness))
            return Asked(ex.instruct(command, when=each, witness=read.witness))
        return None

    def _where_members(
        self, frame: CommandFrame, np: NounPhrase, var: str, overrides: Overrides
    ) -> tuple[CommandFrame, NounPhrase]:
        """ "Discard every can in the kitchen.": a place phrase the command cannot take
        (discard has no "in") says where the members of the set are."""
        places = [a for a in frame.args if a.role and isinstance(a.value, NounPhrase)]
        sources = english().sources  # "everything out of the pantry"
        places = [
            a for a in places if a.role in self.interpreter.lexicon.relations or a.role in sources
        ]
        read = self._members_where(frame, np, var, overrides, places)
        if read[1] is np and len(places) > 1:  # "Put everything on the table in the garbage":
            read = self._members_where(frame, np, var, overrides, places[:-1])  # the last
        return read  # place is where they go

    def _members_where(
        self,
        frame: CommandFrame,
        np: NounPhrase,
        var: str,
        overrides: Overrides,
        places: list[FrameArg],
    ) -> tuple[CommandFrame, NounPhrase]:
        """The command without the places that say where the members are, and the set's
        phrase with them; the two unchanged when the command cannot do without them."""
        if not places:
            return frame, np
        ex = self.executive
        where = tuple(
            Restriction(a.role, a.value) for a in places if isinstance(a.value, NounPhrase)
        )
        kept = replace(np, where=np.where + where)
        one = members(self.interpreter, kept, var, ex.beliefs, overrides)
        if not isinstance(one, Reading):
            return frame, np
        told = {**overrides, np: one.witness[var]}  # any member, to read the command with
        bare = replace(frame, args=tuple(a for a in frame.args if a not in places))
        whole = self.interpreter.command(frame, ex.beliefs, told)
        without = self.interpreter.command(bare, ex.beliefs, told)
        same = isinstance(without, Command) and whole == without  # "Pick up every thing on
        if isinstance(whole, Command) and whole.kind != "new" and not same:  # the table."
            return frame, np
        kindless = np.head in english().structure.things and not np.modifiers  # "every thing
        if not isinstance(without, Command) or (without.kind == "new" and not kindless):  # on
            return frame, np  # the table": anything at all, but for where the place says
        args = tuple(FrameArg(a.role, kept) if a.value is np else a for a in bare.args)
        return replace(bare, args=args), kept

    def _from(
        self, frame: CommandFrame, thing: str, var: str, overrides: Overrides
    ) -> tuple[Literal, ...]:
        """ "an object from the table": where the thing is now, of the place it comes from."""
        beliefs = self.executive.beliefs
        out: list[Literal] = []
        for arg in frame.args:
            if arg.role != "from" or not isinstance(arg.value, NounPhrase):
                continue
            place = getattr(self.interpreter.ground(arg.value, beliefs, overrides), "entity", None)
            if not isinstance(place, str):
                continue
            for atom in beliefs:
                if len(atom.args) == 2 and atom.args == (thing, place):
                    out.append(Literal(Atom(atom.pred, (var, place))))
        return tuple(out)

    def _standing(
        self, body: CommandFrame | GoalFrame | StepsFrame, reading: Reading
    ) -> dict[NounPhrase, str]:
        """The phrases of what follows a condition that name what its variables stand for:
        "it", or the same kind ("a plate" ... "the plate"); else a pronoun is the first
        thing the condition names ("If the pantry is closed then open it.": the pantry),
        a person for "him" and "her"."""
        phrases: list[NounPhrase] = []
        if isinstance(body, StepsFrame):
            return {}  # each step is read on its own
        if isinstance(body, CommandFrame):
            phrases = [a.value for a in body.args if isinstance(a.value, NounPhrase)]
        else:
            for c in body.clauses:
                phrases += [c.subject] + ([c.object] if c.object is not None else [])
        out: dict[NounPhrase, str] = {}
        for np in phrases:
            for var, word in reading.words.items():
                if var in reading.witness and (
                    np.head == word or (np.head in PRONOUNS and np.determiner is None)
                ):
                    out[np] = reading.witness[var]
                    break
            else:
                named = self._named(reading, person=np.head in ("him", "her"))
                if np.determiner is None and np.head in PRONOUNS[:4] and named is not None:
                    out[np] = named
        return out

    def standing(self, body: CommandFrame, reading: Reading) -> dict[NounPhrase, str]:
        return self._standing(body, reading)

    def _named(self, reading: Reading, person: bool) -> str | None:
        """The first thing (or person) a condition names, in the order it names them."""
        entities = self.interpreter.entities
        for lit in reading.literals:
            for a in lit.atom.args:
                known = entities.get(a)
                if known is not None and a != SELF and (known.kind == "person") == person:
                    return a
        return None


def _general(test: Condition, binding: Mapping[str, str]) -> Condition:
    """A loop's condition over the task's slots ("while there is something on the table"
    of "Clear the table." is of whatever it clears), as the executive makes a branch's."""
    return general_condition(test, binding) or test
