"""A command whose object is followed by the state it is to be in, read as a goal: "Keep
the fridge closed." is the kept goal that the fridge is always closed, "Leave the fridge
open." the goal that it is open, and "Don't leave the fridge open." the kept goal that it
never is. Read so, the state word is never dropped, nor taken for a place ("leave" is also
put-down). Any other command said with "don't" or "never" is refused with what can be said
instead: the agent takes no command to leave something undone.

The verbs are English (english.toml's [object_states]); which words are states is the
domain's: a relation word of its lexicon whose predicate has one argument."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import (
    Clause,
    CommandFrame,
    Frame,
    GoalFrame,
    NounPhrase,
    StepsFrame,
)
from teachable.language.lexicon import Lexicon
from teachable.language.meanings import Problem


def stated(frame: Frame, lexicon: Lexicon, arity: Mapping[str, int]) -> Frame | Problem:
    """The frame as the goal it states, when it is such a command; a Problem for another
    command said with "don't", and for such a goal said as a step among others (a goal is
    no step); otherwise the frame itself."""
    if isinstance(frame, StepsFrame):  # "Go to the kitchen and leave the fridge open."
        goals = [stated(step, lexicon, arity) for step in frame.steps]
        if any(not isinstance(g, CommandFrame) for g in goals):
            return Problem(messages.say("state_in_steps"))
        return frame
    if not isinstance(frame, CommandFrame):
        return frame
    words = english().object_states
    kept = frame.verb in words["kept"]
    clause = None
    if kept or frame.verb in words["reached"]:
        clause = _clause(frame, lexicon, arity)
    if clause is None:
        if frame.negated:
            return Problem(messages.say("not_negative"))
        return frame
    if frame.negated:  # "Don't leave it open": never open
        return GoalFrame(frame.text, (replace(clause, negated=True, lasting="never"),), only=True)
    if kept:
        return GoalFrame(frame.text, (replace(clause, lasting="always"),), only=True)
    return GoalFrame(frame.text, (clause,))


def _clause(frame: CommandFrame, lexicon: Lexicon, arity: Mapping[str, int]) -> Clause | None:
    """ "the fridge closed" (one noun phrase, its last word a state), "it" + "open" (a
    pronoun, then the state), or "the light" + "on" (the particle a state). A place is no
    state: "Keep the soda in the fridge." is a task of its own to learn, "Leave the mug in
    the kitchen." puts it down there."""
    args = frame.args
    if not args or args[0].role or not isinstance(args[0].value, NounPhrase):
        return None
    thing = args[0].value
    if len(args) == 1 and frame.particle is not None and _is_state(frame.particle, lexicon, arity):
        return Clause(thing, frame.particle)
    if len(args) == 1 and frame.particle is None and thing.modifiers and not thing.where:
        *modifiers, head = thing.modifiers
        if _is_state(thing.head, lexicon, arity):
            subject = NounPhrase(
                thing.text.rsplit(" ", 1)[0], head, tuple(modifiers), thing.determiner
            )
            return Clause(subject, thing.head)
    if len(args) == 2 and frame.particle is None and not args[1].role:  # "Leave it open."
        state = args[1].value
        bare = isinstance(state, NounPhrase) and not (state.determiner or state.modifiers)
        if bare and isinstance(state, NounPhrase) and _is_state(state.head, lexicon, arity):
            return Clause(thing, state.head)
    return None


def _is_state(word: str, lexicon: Lexicon, arity: Mapping[str, int]) -> bool:
    predicate = lexicon.states.get(word) or lexicon.relations.get(word)
    return predicate is not None and arity.get(predicate) == 1
