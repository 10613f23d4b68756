"""The end of a lesson said with the task's own noun: "The cleaning is finished." while the
agent is taught to clean the kitchen, "The tour is over." while it is taught to lead a tour.
The grammar reads such a sentence as a fact (its subject could be any thing: "The soda is
finished."); it is the end of the task at hand only when its noun names that task, by the
verb said as "-ing" or by a word of the task's name or of a word it was given ("a tour").
The states that say it is over are english.toml's `[ending] states`."""

from __future__ import annotations

from collections.abc import Sequence

from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import DoneFrame, FactFrame, Frame
from teachable.language.verbs import participle
from teachable.tasks.run import TaskRun

DETERMINERS = (None, "the", "this", "our", "my", "your")  # "Cleaning is done." too


def ended_task(frame: Frame, stack: Sequence[TaskRun]) -> Frame:
    """The frame as "You are done." when it says the task at hand is over; else as it was."""
    if not isinstance(frame, FactFrame) or not stack or len(frame.clauses) != 1:
        return frame
    clause = frame.clauses[0]
    subject = clause.subject
    if (
        clause.negated
        or clause.object is not None
        or clause.relation not in english().ending_states
        or subject.determiner not in DETERMINERS
        or subject.where
    ):
        return frame
    run = stack[-1]
    said = subject.head in _nouns(run) and set(subject.modifiers) <= _of_arguments(run)
    return DoneFrame(frame.text) if said else frame


def _nouns(run: TaskRun) -> frozenset[str]:
    """The nouns that name the task: "cleaning" for clean, "tour" for lead a tour."""
    call = run.call
    words = [*call.name.split("-"), *(a.value for a in call.args if a.kind == "concept")]
    verb = call.name.split("-")[0]
    ing = participle(verb) or messages.english().present_participle(verb)
    return frozenset((*words, ing) if isinstance(ing, str) and ing else words)


def _of_arguments(run: TaskRun) -> frozenset[str]:
    """The words of what the task was given, which may say whose it is: "the kitchen
    cleaning" of clean the kitchen."""
    return frozenset(w for a in run.call.args for w in a.value.split("-"))
