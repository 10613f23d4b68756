"""What the agent knows of the things around it, for questions that name no one thing or
ask what a thing is: "Is anything in the garbage?", "Are you holding anything?", "How many
rooms are there?", "What is the mug?". From the beliefs alone; answering changes nothing."""

from __future__ import annotations

from teachable.language import messages
from teachable.language.conditions import Reading, describe, read_condition
from teachable.language.english import english
from teachable.language.frames import Clause, NounPhrase, QuestionFrame
from teachable.language.interpret import Interpreter, Problem, Which
from teachable.language.saying import Saying
from teachable.reasoning.match import match
from teachable.world.atoms import State
from teachable.world.entities import SELF, World


def whether_any(
    interpreter: Interpreter, saying: Saying, clause: Clause, beliefs: State
) -> str | None:
    """ "Are you holding anything?", "Is a mug on the table?": what makes the clause so;
    None when nothing does, as far as the beliefs say."""
    read = read_condition(interpreter, (clause,), beliefs, {})
    if not isinstance(read, Reading):
        return read.question if isinstance(read, Which) else read.text
    world = interpreter.world
    found = next((m for m in match(read.literals, beliefs) if _fits(world, read, m)), None)
    if found is None:
        return None
    return f"Yes: {saying.clause(read.literals[-1].substitute(found))}."


def which(interpreter: Interpreter, saying: Saying, np: NounPhrase, beliefs: State) -> str | None:
    """ "What is open?": the things in the state the word says; None when the phrase says
    no state."""
    if np.determiner is not None or np.modifiers or np.where:
        return None
    something = NounPhrase("something", "something")
    read = read_condition(interpreter, (Clause(something, np.head),), beliefs, {})
    if not isinstance(read, Reading) or len(read.literals) != 1:
        return None
    world = interpreter.world
    found = sorted({m[v] for m in match(read.literals, beliefs) for v in read.words})
    found = [e for e in found if world.entities[e].kind not in ("location", "robot")]
    if not found:
        return messages.say("nothing_is", state=np.head)
    named = messages.alternatives([saying.name(e) for e in found], "and")
    return f"{named[:1].upper()}{named[1:]} {'is' if len(found) == 1 else 'are'} {np.head}."


def _fits(world: World, read: Reading, binding: dict[str, str]) -> bool:
    """Whether "anyone" stands for a person, and "anything" for a thing that is none."""
    words = english().structure
    for var, head in read.words.items():
        if head not in words.indefinite:
            continue
        kind = world.entities[binding[var]].kind
        if (kind == "person") != (head in words.people) or kind in ("location", "robot"):
            return False
    return True


def count(interpreter: Interpreter, saying: Saying, np: NounPhrase, beliefs: State) -> str:
    """ "How many rooms are there?": the things of the kind it knows of."""
    kind = describe(interpreter, np, "?x")
    if isinstance(kind, Problem):
        return kind.text
    found = sorted({m["?x"] for m in match(kind, beliefs)} if kind else ())
    kinds = " ".join(np.words)
    if not found:
        return messages.say("counted_none", kinds=kinds)
    named = messages.alternatives([saying.name(e) for e in found], "and")
    return messages.say("counted", count=len(found), kinds=kinds, things=named)


def properties(world: World, entity: str, beliefs: State) -> list[str]:
    """What the beliefs say a thing is like ("green", "open"), its kinds aside."""
    kinds = {k for e in world.entities.values() for k in (e.kind, *e.categories)}
    thing = world.entities[entity]
    own = {*thing.names, "visible", *kinds}
    return sorted(
        a.pred.replace("-", " ") for a in beliefs if a.args == (entity,) and a.pred not in own
    )


def what(world: World, saying: Saying, entity: str, beliefs: State) -> str:
    """ "David is a person.", "The mug is an object (green, ...).", "I am a robot: ..."."""
    if entity == SELF:
        return messages.say("known_self")
    said = saying.name(entity)
    found = properties(world, entity, beliefs)
    return messages.say(
        "known_is",
        thing=said[:1].upper() + said[1:],
        kind=messages.indefinite([world.entities[entity].kind]),
        properties=f" ({', '.join(found)})" if found else "",
    )


def finished(q: QuestionFrame) -> bool:
    """Whether the question asks if the task at hand is over: "Are you done?"."""
    asking = english().asking
    you = q.subject is not None and q.subject.head in asking.subjects and not q.subject.modifiers
    return q.kind == "whether" and you and q.relation in asking.finished
