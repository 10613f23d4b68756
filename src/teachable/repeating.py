"""The last command again: as it was ("Do it again.", "Once more.") or with another thing in
place of its first ("Do the same with the mug.")."""

from __future__ import annotations

from dataclasses import replace

from teachable.executive import Executive
from teachable.language import messages
from teachable.language.frames import AgainFrame
from teachable.language.grounding import Grounded
from teachable.language.interpret import Command, Interpreter, Problem
from teachable.tasks.tcn import identity_of


def repeated(
    frame: AgainFrame, last: Command | None, interpreter: Interpreter, executive: Executive
) -> Command | str:
    """The command to do again, or what to say instead: nothing done yet, the thing not
    seen, or the task being taught itself ("Discard the soda." then "Again.": it is still
    being learned)."""
    if last is None:
        return messages.say("nothing_to_repeat")
    if frame.thing is None:
        if any(run.call == last.call for run in executive.stack):
            return messages.say("again_teaching")
        return _taught_since(last, interpreter)
    thing = interpreter.ground(frame.thing, executive.beliefs, {})
    args = list(last.call.args)
    first = next((i for i, a in enumerate(args) if a.kind == "entity"), None)
    if not isinstance(thing, Grounded):
        problem = interpreter.problem_of(thing)
        return problem.text if isinstance(problem, Problem) else messages.say("nothing_to_repeat")
    if first is None:
        return messages.say("nothing_to_repeat")
    args[first] = replace(args[first], value=thing.entity)
    return _taught_since(Command(replace(last.call, args=tuple(args)), last.kind), interpreter)


def _taught_since(command: Command, interpreter: Interpreter) -> Command:
    """A command of a task new when it was said, as the learned task it is now."""
    if command.kind == "new" and identity_of(command.call) in interpreter.learned():
        return Command(command.call, "learned")
    return command
