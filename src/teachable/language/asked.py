"""Questions said in other words, put in the forms the answerer reads: "your hand" (or
gripper, english.toml's [asking] hands) is where the robot holds things, so "What is in your
hand?" asks what it holds and "Is your hand empty?" whether it holds anything; "Is anyone
here?" asks who is where it stands. Pure: frames in, frames out."""

from __future__ import annotations

from dataclasses import replace

from teachable.language import messages
from teachable.language.conditions import is_indefinite
from teachable.language.english import english
from teachable.language.frames import NounPhrase, QuestionFrame

HERE = NounPhrase("here", "here")
YOU = NounPhrase("you", "you")
# the kinds of question that name no one thing: the answerer grounds no subject for them
UNGROUNDED = (
    *("abilities", "doing", "holding", "task", "goal", "time", "visible", "where_speaker"),
    *("finished", "learned", "did_what", "did_last", "been", "remembered", "count", "whether"),
    *("did_thing", "did_before", "held_kind", "hand_empty", "holding_any", "learning", "next"),
    *("kind_in", "any_here", "holds_this", "did_first", "place_here"),
)
PLACING = ("in", "on", "inside", "into")


def is_hand(np: NounPhrase | None) -> bool:
    """ "your hand", "your gripper": the robot's own, where it holds a thing."""
    return np is not None and np.determiner == "your" and np.head in english().asking.hands


def is_here(np: NounPhrase | None) -> bool:
    """ "here", "this room", "this place": where the robot stands."""
    if np is None or np.part is not None or np.where:
        return False
    return np.head == "here" or (np.determiner == "this" and np.head in english().asking.places)


def _plural(np: NounPhrase) -> bool:
    """ "people", "blocks": a kind said in the plural, with no determiner."""
    return np.determiner is None and bool(messages.english().singular_noun(np.head))


def plainly(q: QuestionFrame) -> QuestionFrame:
    """The question as the answerer reads it; most are left as they are."""
    asking = english().asking
    if q.kind == "happened" and _is_you(q.subject):  # "Where did you go?"
        return QuestionFrame(q.text, "been")
    if q.kind in ("contents", "who") and (is_here(q.subject) or _is_you(q.subject)):
        return QuestionFrame(q.text, "known", HERE, "who" if q.kind == "who" else None)
    if q.kind == "holding" and q.subject is not None:  # "What do you have in ...?"
        held = is_hand(q.subject)
        return QuestionFrame(q.text, "holding") if held else replace(q, kind="contents")
    if q.kind == "contents" and is_hand(q.subject):  # "What is in your hand?"
        return QuestionFrame(q.text, "holding")
    if q.kind == "kind_in" and is_hand(q.object):  # "Which block is in your hand?"
        return QuestionFrame(q.text, "held_kind", q.subject, object=YOU)
    if q.kind == "kind_in" and is_here(q.object):
        return replace(q, object=HERE)
    if q.kind == "whether" and is_hand(q.subject) and q.relation in asking.empty:
        return QuestionFrame(q.text, "hand_empty", object=q.subject)  # "Is your hand empty?"
    if q.kind == "whether" and is_hand(q.subject) and q.relation in asking.full:
        return QuestionFrame(q.text, "holding_any")  # "Is your hand full?"
    if q.kind == "whether" and _is_you(q.subject) and not q.negated:
        if q.relation in asking.empty_handed:  # "Are you empty-handed?"
            return QuestionFrame(q.text, "hand_empty", object=NounPhrase("hand", "hand"))
        if q.relation in asking.learning:  # "Are you learning something?"
            return QuestionFrame(q.text, "learning")
        if q.relation in asking.busy:  # "Are you busy?", "Are you doing anything?"
            return QuestionFrame(q.text, "doing")
    if q.kind == "whether" and is_hand(q.object) and q.relation in PLACING and q.subject:
        q = replace(q, subject=YOU, relation="has", object=q.subject)
    anything = q.object is not None and q.object.determiner is None and is_indefinite(q.object)
    holds = q.kind == "whether" and _is_you(q.subject) and q.relation in asking.holding
    if holds and anything:
        return QuestionFrame(q.text, "holding_any")  # "Are you carrying anything?"
    if holds and q.object is not None and not is_indefinite(q.object) and not q.negated:
        return QuestionFrame(q.text, "holds_this", object=q.object)  # "... the mug?"
    np = q.subject
    if q.kind == "where_did":  # "Where did the soda go?": what became of the soda
        went = np is not None and np.head in asking.went and bool(np.modifiers) and not np.part
        if not went or np is None:
            return QuestionFrame(q.text, "unread")
        return QuestionFrame(q.text, "happened", _without_head(np))
    tasks = np is not None and np.determiner in ("any", "some") and not np.modifiers
    if q.kind == "known" and tasks and np and np.head in english().structure.steps:
        return QuestionFrame(q.text, "abilities")  # "Do you know any tasks?"
    step = np is not None and np.head in english().structure.steps and not np.part
    if q.kind == "known" and step and np and np.modifiers == ("next",) and not np.where:
        return QuestionFrame(q.text, "next")  # "What is the next step?"
    if q.kind == "known" and np and np.head in asking.holding and np.modifiers and not np.part:
        return QuestionFrame(
            q.text, "held_kind", object=_without_head(np)
        )  # "What is David holding?"
    if q.kind == "here" and np is not None and np.determiner is None and is_indefinite(np):
        people = np.head in english().structure.people  # "Is anyone here?"
        return QuestionFrame(q.text, "known", HERE, "who" if people else None)
    if q.kind == "here" and np is not None and (is_indefinite(np) or _plural(np)):
        kind = replace(np, determiner=None, text=" ".join(np.words))  # "Is there a mug here?"
        return QuestionFrame(q.text, "any_here", kind, "in", HERE)
    return q


def _is_you(np: NounPhrase | None) -> bool:
    return np is not None and np.head == "you" and not np.modifiers and np.determiner is None


def _without_head(np: NounPhrase) -> NounPhrase:
    """ "David holding" -> "David": the phrase without the word it took along."""
    words = np.text.split()[:-1]
    return NounPhrase(" ".join(words), np.modifiers[-1], np.modifiers[:-1], np.determiner)
