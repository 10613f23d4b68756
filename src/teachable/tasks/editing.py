"""Edits of a learned task, as values: a step of its procedure added or dropped, and the
record of every change made to what the agent knows of a task (who changed it, when, what
was said, and the task as it was before and after), from which a change can be undone.

Pure values and functions; memory/store.py keeps the changes (episodic memory), and
revising.py hears the sentences that make them."""

from __future__ import annotations

import typing
from collections.abc import Sequence
from dataclasses import dataclass, replace

from teachable.tasks.graph import is_structured, new_id
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import END, NEXT, TCN, Subgoal
from teachable.world.calls import TaskCall

# edit: a step added or dropped; reteach: taught anew; forget: forgotten; undo: a change
# taken back (the change it takes back is marked undone); goal: its goal corrected.
Kind = typing.Literal["edit", "reteach", "forget", "undo", "goal"]
ORDINALS = {"first": 0, "second": 1, "third": 2, "fourth": 3, "fifth": 4, "last": -1}


@dataclass(frozen=True, slots=True)
class Version:
    """What memory holds of one task at one time: its TCNs (every form of it), their rules,
    and the words taught for it (word, task)."""

    tcns: tuple[TCN, ...] = ()
    policy: tuple[PolicyRule, ...] = ()
    proposals: tuple[ProposalRule, ...] = ()
    synonyms: tuple[tuple[str, str], ...] = ()

    @property
    def keys(self) -> frozenset[str]:
        return frozenset(t.key for t in self.tcns)


@dataclass(frozen=True, slots=True)
class Change:
    """One change to what is known of the task `task` (its name): `before` is replaced by
    `after`. `said` is the instructor's sentence; `made` when (ISO time, UTC); `undone`
    when it was taken back ("" if it was not)."""

    task: str
    kind: Kind
    said: str
    before: Version
    after: Version
    who: str = "the instructor"
    made: str = ""
    id: int = 0
    undone: str = ""

    def undoing(self, said: str) -> Change:
        """The change that takes this one back."""
        return Change(self.task, "undo", said, self.after, self.before, self.who)


def steps(tcn: TCN) -> tuple[Subgoal, ...]:
    """The steps of the task: its procedural subgoals, in order."""
    return tuple(n for n in tcn.subgoals if n.perform is not None)


def editable(tcn: TCN) -> bool:
    """Whether the task's steps can be edited one by one: its graph is a list (no branch or
    loop), and it has one."""
    return bool(tcn.subgoals) and not is_structured(tcn.subgoals)


def by_ordinal(tcn: TCN, word: str) -> Subgoal | None:
    """The step an ordinal names ("the last step"), or None if there is no such step."""
    found = steps(tcn)
    at = ORDINALS.get(word)
    if at is None or not found or at >= len(found):
        return None
    return found[at]


def with_step(tcn: TCN, call: TaskCall, place: str, anchor: Subgoal | None) -> TCN:
    """The task with a step that performs `call`: first, last, or after or before the step
    `anchor`."""
    nodes = list(tcn.subgoals)
    node = Subgoal(perform=call, id=new_id(nodes))
    if place == "first":
        at = 0
    elif place in ("after", "before") and anchor is not None:
        at = next(i for i, n in enumerate(nodes) if n.id == anchor.id)
        if place == "after":  # after the part of the task the step names a thing of
            at += 1
            while at < len(nodes) and not _names_a_thing(nodes[at]):
                at += 1
    else:
        at = len(nodes)
    nodes.insert(at, node)
    subtasks = tcn.subtasks if call in tcn.subtasks else (*tcn.subtasks, call)
    return replace(tcn, subgoals=_listed(nodes, tcn.subgoals), subtasks=subtasks)


def _names_a_thing(node: Subgoal) -> bool:
    """Whether a step is about a thing (a place, an object, a person): the steps after it
    that name none (say, wait) belong to its part of the task."""
    return node.perform is None or any(a.kind == "entity" for a in node.perform.args)


def without_step(tcn: TCN, node: Subgoal) -> TCN:
    """The task without the step `node`."""
    nodes = [n for n in tcn.subgoals if n.id != node.id]
    return replace(tcn, subgoals=_listed(nodes, tcn.subgoals))


def _listed(nodes: Sequence[Subgoal], old: Sequence[Subgoal]) -> tuple[Subgoal, ...]:
    """The nodes of a list in order, each going on to the next; the last ends the task as
    the old list's last did."""
    last = old[-1].goto if old else END
    return tuple(
        replace(n, goto=last if i == len(nodes) - 1 else NEXT) for i, n in enumerate(nodes)
    )


def matching(tcn: TCN, call: TaskCall) -> Subgoal | None:
    """The step that performs the call (the last such step), if any."""
    found = [n for n in steps(tcn) if n.perform == call]
    return found[-1] if found else None


def naming(tcn: TCN, value: str) -> Subgoal | None:
    """The first step whose subtask names the value (a thing, a text): "the main office"
    names go-to(main-office)."""
    return next((n for n in steps(tcn) if n.perform and value in _values(n.perform)), None)


def _values(call: TaskCall) -> tuple[str, ...]:
    return tuple(a.value for a in call.args)


def proposals_without(version: Version, call: TaskCall) -> tuple[ProposalRule, ...]:
    """The proposals of a version but those of a step dropped."""
    return tuple(p for p in version.proposals if p.action != call)


def calls(tcn: TCN) -> tuple[TaskCall, ...]:
    """The subtasks the steps of the task perform."""
    return tuple(n.perform for n in steps(tcn) if n.perform is not None)


def task_name(tcn: TCN) -> str:
    """The task as an edit names it: "the tour" (by its concept), else its verb."""
    concept = next((s.concept for s in tcn.explicit_slots if s.concept), "")
    return f"the {concept}" if concept else tcn.name.replace("-", " ")
