"""The end of a loop's body being taught ("Repeat."), said where the teacher means it: in a
sub-lesson opened by a step of the loop that named a task not known yet ("Move a block from
the table into the pantry." inside "Repeat the following until the table is clear."), the
sub-lesson ends as "You are done." would end it (its steps are learned), and the loop it
belongs to goes round. A sub-lesson taught nothing yet cannot end so: the agent says what it
is still learning and how to go on, rather than that there is no loop."""

from __future__ import annotations

from teachable.acting import Question
from teachable.executive import Executive
from teachable.language import messages
from teachable.tasks import shaping
from teachable.tasks.run import TaskRun


def repeat(executive: Executive) -> tuple[str, Question | None]:
    """ "Repeat.": the innermost loop being taught goes back to its head, and the sub-lessons
    above it end; an error said (with the question to ask again) when it cannot."""
    stack = executive.stack
    at = next((i for i in range(len(stack) - 1, -1, -1) if stack[i].loops), None)
    above = stack[at + 1 :] if at is not None else []
    if at is None or not all(run.lesson for run in above):
        return messages.say("no_loop"), None
    for run in reversed(above):
        if not taught(run):
            said = executive.phrasing.phrase(run.call)
            return messages.say("loop_in_lesson", phrase=said), None
    for run in reversed(above):
        executive.finish(run)
    shaping.end_loop(stack[at])
    return "", executive.advance()


def taught(run: TaskRun) -> bool:
    """Whether a lesson has been taught a step or a goal yet."""
    return bool(run.steps or run.tcn.subgoals or run.tcn.goal)
