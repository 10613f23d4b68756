"""Commands to the agent's own memory and to people (the agent's mental steps, done by
mind.py): "Remember the current location as the starting location.", "Permanently remember
the fridge as the storage location of the milk.", "Recall the preferred drink of David.",
'Ask "Where should I store it?"', "Ask David the preferred drink."

A value is named by the words of its noun phrase ("the starting location" is
`starting-location`); "of" says whose ("the preferred drink of David"). A phrase that names
a value held in the task at hand ("the answer"), or one the domain computes ("the current
location", its lexicon's [values]), stays a name, so a learned task looks it up anew each
time it runs."""

from __future__ import annotations

from collections.abc import Collection

from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import CommandFrame, NounPhrase, Quoted
from teachable.language.goals import Reader
from teachable.language.grounding import Grounded
from teachable.language.meanings import Command, Overrides, Problem, Which
from teachable.world.atoms import State
from teachable.world.calls import Arg, TaskCall

KINDS = ("remember", "memorize", "recall", "ask", "describe")


def name_of(np: NounPhrase) -> str:
    """ "the starting location" -> starting-location."""
    return "-".join(np.words)


def mental_kind(frame: CommandFrame) -> str | None:
    verbs = english().mind
    return next((k for k in KINDS if frame.verb in verbs[k]), None)


def read_mental(
    reader: Reader,
    frame: CommandFrame,
    beliefs: State,
    overrides: Overrides,
    names: Collection[str],
) -> Command | Problem | Which | None:
    """The mental step a command says, or None if it says none. `names` are the values
    held in the task at hand and the domain's computed values."""
    kind = mental_kind(frame)
    if kind is None or frame.particle is not None:
        return None
    objects = [a.value for a in frame.args if not a.role]
    as_ = [a.value for a in frame.args if a.role == "as"]
    args: list[Arg] = []

    def thing(np: NounPhrase, role: str = "") -> Problem | Which | None:
        if np.determiner is not None and name_of(np) in names:
            args.append(Arg(role, name_of(np), "concept"))
            return None
        g = reader.ground(np, beliefs, overrides)
        if isinstance(g, Grounded):
            args.append(Arg(role, g.entity, "entity"))
            return None
        return reader.problem_of(g) or Problem(messages.say("unseen", what=np.text))

    if kind in ("remember", "memorize") and len(objects) == 1 and len(as_) == 1:
        what, named = objects[0], as_[0]
        if not isinstance(what, NounPhrase | Quoted) or not isinstance(named, NounPhrase):
            return None
        if isinstance(what, Quoted):  # 'Remember "Good morning" as the greeting.'
            args.append(Arg("", what.text, "text"))
        elif (problem := thing(what)) is not None:
            return problem
        target = named.part or named
        args.append(Arg("as", name_of(target), "concept"))
        if named.part is not None:  # "... as the storage location of the milk"
            problem = thing(named, "of")
            if problem is not None:
                return problem
        elif kind == "memorize":
            return Problem(messages.say("memorize_whose", name=named.text))
    elif kind == "recall" and len(objects) == 1 and isinstance(objects[0], NounPhrase):
        np = objects[0]
        if np.part is None:
            return Problem(messages.say("recall_whose", name=np.text))
        args.append(Arg("", name_of(np.part), "concept"))
        problem = thing(NounPhrase(np.text, np.head, np.modifiers, np.determiner, np.where), "of")
        if problem is not None:
            return problem
    elif kind == "describe" and len(objects) == 1 and isinstance(objects[0], NounPhrase):
        problem = thing(objects[0])
        if problem is not None:
            return problem
    elif kind == "ask" and len(objects) == 1 and isinstance(objects[0], Quoted):
        args.append(Arg("", objects[0].text, "text"))
    elif kind == "ask" and len(objects) == 2 and isinstance(objects[1], Quoted):
        person = objects[0]
        if not isinstance(person, NounPhrase):
            return None
        problem = thing(person, "to")  # 'Ask David "Do you want a soda?"'
        if problem is not None:
            return problem
        args.append(Arg("", objects[1].text, "text"))
    elif kind == "ask" and len(objects) == 2 and all(isinstance(o, NounPhrase) for o in objects):
        person, about = objects
        assert isinstance(person, NounPhrase) and isinstance(about, NounPhrase)
        problem = thing(person)
        if problem is not None:
            return problem
        args.append(Arg("about", name_of(about), "concept"))
    else:
        return None
    return Command(TaskCall(kind, tuple(args)), "primitive")
