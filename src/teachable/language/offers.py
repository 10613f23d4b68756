"""A command read as another than it was said as: the task a new verb may mean ("Discrad the
mug.", "Chuck the mug.": do you mean discard?), two objects, a person first, as a task taught
"to" someone ("Deliver Bethany the soda."), and another thing for the verb before it ("Grab
the papers and the stapler.") refused when it would undo that step."""

from __future__ import annotations

import difflib
from collections.abc import Mapping, Sequence
from dataclasses import replace

from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase
from teachable.language.meanings import Command, Offer
from teachable.language.thesaurus import near
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import ActionModel
from teachable.tasks.tcn import TCN, identity_of
from teachable.world.atoms import State
from teachable.world.calls import TaskCall
from teachable.world.entities import Entity

Learned = Mapping[tuple[str, tuple[tuple[str, str], ...]], TCN]


def dative(call: TaskCall, entities: Mapping[str, Entity], learned: Learned) -> TaskCall | None:
    """The call of two objects, a person first, as the learned task that takes the
    other object and the person "to"."""
    if len(call.args) != 2 or any(a.role or a.kind != "entity" for a in call.args):
        return None
    person, thing = call.args
    known = entities.get(person.value)
    if known is None or known.kind != "person":
        return None
    shifted = replace(call, args=(thing, replace(person, role=english().dative)))
    return shifted if identity_of(shifted) in learned else None


def offered(frame: CommandFrame, call: TaskCall, learned: Learned) -> Offer | None:
    """A learned task the new verb may mean: near in meaning (WordNet) or in spelling,
    with the same kinds of arguments in the same roles."""
    word = frame.verb_phrase
    for tcn in learned.values():
        renamed = replace(call, name=tcn.name)
        if identity_of(renamed) != tcn.identity or tcn.name == call.name:
            continue
        spelled = difflib.SequenceMatcher(None, call.name, tcn.name).ratio() >= 0.8
        if spelled or near(call.name, tcn.name):
            said = tcn.name.replace("-", " ")
            return Offer(word, said, Command(renamed, "learned"), Command(call, "new"))
    return None


def undoing(
    models: Sequence[ActionModel], before: TaskCall | None, call: TaskCall, beliefs: State
) -> bool:
    """Whether `call` can't be done as well as `before`, just done ("Grab the papers and the
    stapler." with one arm): a precondition of its model that does not hold now, and that
    `before`'s model made false."""
    library = ModelLibrary(tuple(models))
    model = library.for_call(before) if before is not None else None
    binding = model.binding_for(before) if model is not None and before is not None else None
    required = library.required(call)
    if model is None or binding is None or required is None:
        return False
    undone = {a.substitute(binding) for a in model.delete}
    return any(lit.positive and lit.atom in undone and not lit.holds(beliefs) for lit in required)


def said_again(frame: CommandFrame) -> str:
    """ "grab the stapler": the command in the words it was said in."""
    things = [a.value.text for a in frame.args if isinstance(a.value, NounPhrase)]
    return " ".join([frame.verb_phrase, *things[:1]])
