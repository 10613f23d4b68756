"""Questions said in other words, put in the forms the answerer reads: "your hand" (or
gripper, english.toml's [asking] hands) is where the robot holds things, so "What is in your
hand?" asks what it holds and "Is your hand empty?" whether it holds anything; "Is anyone
here?" asks who is where it stands. Pure: frames in, frames out."""

from __future__ import annotations

from dataclasses import replace

from teachable.language.conditions import is_indefinite
from teachable.language.english import english
from teachable.language.frames import NounPhrase, QuestionFrame

HERE = NounPhrase("here", "here")
PLACING = ("in", "on", "inside", "into")


def is_hand(np: NounPhrase | None) -> bool:
    """ "your hand", "your gripper": the robot's own, where it holds a thing."""
    return np is not None and np.determiner == "your" and np.head in english().asking.hands


def plainly(q: QuestionFrame) -> QuestionFrame:
    """The question as the answerer reads it; most are left as they are."""
    asking = english().asking
    if q.kind == "holding" and q.subject is not None:  # "What do you have in ...?"
        return (
            QuestionFrame(q.text, "holding") if is_hand(q.subject) else replace(q, kind="contents")
        )
    if q.kind == "contents" and is_hand(q.subject):  # "What is in your hand?"
        return QuestionFrame(q.text, "holding")
    if q.kind == "whether" and is_hand(q.subject) and q.relation in asking.empty:
        return QuestionFrame(q.text, "hand_empty", object=q.subject)  # "Is your hand empty?"
    if q.kind == "whether" and is_hand(q.object) and q.relation in PLACING and q.subject:
        q = replace(q, subject=NounPhrase("you", "you"), relation="has", object=q.subject)
    you = q.subject is not None and q.subject.head == "you" and not q.subject.modifiers
    anything = q.object is not None and q.object.determiner is None and is_indefinite(q.object)
    if q.kind == "whether" and you and q.relation in asking.holding and anything:
        return QuestionFrame(
            q.text, "holding_any", negated=q.negated
        )  # "Are you carrying anything?"
    np = q.subject
    if q.kind == "known" and np and np.head in asking.holding and np.modifiers and not np.part:
        words = np.text.split()[:-1]  # "What is David holding?": what David holds
        holder = NounPhrase(" ".join(words), np.modifiers[-1], np.modifiers[:-1], np.determiner)
        return QuestionFrame(q.text, "held_kind", object=holder)
    if q.kind == "here" and q.subject is not None and is_indefinite(q.subject):
        people = q.subject.head in english().structure.people  # "Is anyone here?"
        return QuestionFrame(q.text, "known", HERE, "who" if people else None)
    return q
