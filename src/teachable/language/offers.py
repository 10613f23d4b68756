"""A command's verb read as a learned task it was not said as: the task a new verb may mean
("Discrad the mug.", "Chuck the mug.": do you mean discard?), and two objects, a person
first, as a task taught "to" someone ("Deliver Bethany the soda.")."""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import replace

from teachable.language.english import english
from teachable.language.frames import CommandFrame
from teachable.language.meanings import Command, Offer
from teachable.language.thesaurus import near
from teachable.tasks.tcn import TCN, identity_of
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
