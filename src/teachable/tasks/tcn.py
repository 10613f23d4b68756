"""The Task Concept Network (TCN) of a learned task, its slots and its subgoals.

Slots are variables `?arg1`, `?arg2`, ...: the explicit ones are filled by the command's
arguments, the implicit ones (a parameter that appears only in the goal, such as the garbage
of discard) by matching their description (`garbage(?arg2)`) against the beliefs."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

from teachable.world.atoms import Atom, Literal
from teachable.world.calls import Arg, TaskCall

Signature = tuple[str, tuple[tuple[str, str], ...]]

# Where a next edge of the goal graph leads (graph.py), besides a node's id:
NEXT = 0  # the node after this one in order
END = -1  # the task is over
OPEN = -2  # while teaching: the node taught next (the task is over if none is)
UNKNOWN = "unknown"  # what a value not held equals ("If the preferred drink is unknown ...")


@dataclass(frozen=True, slots=True)
class Condition:
    """What must hold for a node to be entered. Variables of the literals that are no slot
    (`?c1`) are bound by the match, for the node and the nodes after it ("If a plate is on
    the table then move the plate into the sink.")."""

    literals: tuple[Literal, ...] = ()
    negated: bool = False  # holds when the literals do not ("until ...", "if not ...")
    times: int = 0  # holds for the first `times` passes ("three times")
    each: bool = False  # holds while a thing not chosen before fits ("every can")
    # Values the task holds, tested by what they are: ("?answer", "yes"); UNKNOWN: not held.
    equals: tuple[tuple[str, str], ...] = ()
    # The clock (world/clock.py): holds once the time of day `clock` has come ("until 9:00",
    # "At 8:15, ..."), or `after` seconds since the node was first reached ("for ten
    # minutes", "After five minutes, ..."); `wait`: the agent waits for it to hold.
    clock: int = -1
    after: int = 0
    wait: bool = False

    @property
    def timed(self) -> bool:
        return self.clock >= 0 or self.after > 0

    def variables(self) -> tuple[str, ...]:
        return tuple(
            dict.fromkeys(a for lit in self.literals for a in lit.atom.args if a.startswith("?"))
        )


@dataclass(frozen=True, slots=True)
class Slot:
    var: str  # "?arg1"
    kind: str = "entity"  # entity | concept | text | number
    role: str = ""  # the command's preposition for an explicit slot
    explicit: bool = True
    description: tuple[str, ...] = ()  # implicit slots: one-argument predicates to match
    concept: str = ""  # a concept slot's word ("tour"): part of what names the task

    def description_literals(self) -> tuple[Literal, ...]:
        return tuple(Literal(Atom(p, (self.var,))) for p in self.description)


@dataclass(frozen=True, slots=True)
class Subgoal:
    """A node of the task's goal graph (graph.py): a set of predicates to reach, or a
    procedural subgoal: perform one subtask; with no content, a branch or loop point."""

    atoms: tuple[Literal, ...] = ()
    perform: TaskCall | None = None
    # What performing the subtask was seen to bring about: when it already holds, there is
    # nothing to perform (the package is already grabbed), even without a model.
    expect: tuple[Literal, ...] = ()
    id: int = 0  # stable within the TCN: what edges and episode steps name the node by
    when: Condition | None = None  # tested each time the node is reached
    otherwise: int = NEXT  # where to go when `when` fails
    goto: int = NEXT  # where to go once the node is done
    serves: int = 0  # a procedural subgoal learned in front of this node: its condition holds
    # A goal that is kept, not reached once ("The only goal is that the soda is always in the
    # fridge."): once it holds the agent watches, and restores it each time it is broken.
    keep: bool = False

    @property
    def tag(self) -> str:
        """What the steps done for this node are marked with in the episode."""
        return f"#{self.id}"

    @property
    def empty(self) -> bool:
        return not self.atoms and self.perform is None

    @property
    def procedural(self) -> bool:
        return self.perform is not None

    def key(self) -> str:
        """A stable text that names the subgoal, used by the rules learned under it."""
        if self.perform is not None:
            return f"perform {self.perform}"
        return " and ".join(sorted(lit.readable() for lit in self.atoms))


@dataclass(frozen=True, slots=True)
class TCN:
    """What the agent knows of a learned task."""

    name: str
    domain: str
    slots: tuple[Slot, ...]
    goal: tuple[Literal, ...] | None = None  # the goal as taught; also the postconditions
    subgoals: tuple[Subgoal, ...] = ()
    subtasks: tuple[TaskCall, ...] = ()  # every subtask used, over slots
    preconditions: tuple[Literal, ...] | None = None  # learned; None = not (yet) known

    @property
    def signature(self) -> Signature:
        """Name and argument structure, as an action model of the task has it."""
        return self.name, tuple((s.role, s.kind) for s in self.explicit_slots)

    @property
    def identity(self) -> Signature:
        """What names the task: the signature, with the word of each concept argument.
        "Lead a tour." and "Lead a visit." are two tasks, as "lead" alone says nothing."""
        return self.name, tuple(
            (s.role, f"concept:{s.concept}" if s.kind == "concept" else s.kind)
            for s in self.explicit_slots
        )

    @property
    def key(self) -> str:
        """The task's name and argument structure as text: `deliver(entity, to:entity)`,
        `lead(concept:tour)`; what rules and episodes name the task by."""
        return signature_key(*self.identity)

    @property
    def explicit_slots(self) -> tuple[Slot, ...]:
        return tuple(s for s in self.slots if s.explicit)

    @property
    def implicit_slots(self) -> tuple[Slot, ...]:
        return tuple(s for s in self.slots if not s.explicit)

    @property
    def kind(self) -> str:
        """goal (every subgoal a state), procedural (no goal) or blended (a goal reached
        partly by procedure, where the models could not explain every step)."""
        if not self.goal:
            return "procedural"
        return "blended" if any(sg.procedural for sg in self.subgoals) else "goal"

    def current_subgoals(self) -> tuple[Subgoal, ...]:
        """The subgoals to work through: those learned, or before any are learned the goal
        as the one subgoal (none for a task taught without a goal)."""
        if self.subgoals:
            return self.subgoals
        return (Subgoal(atoms=self.goal, id=1, goto=END),) if self.goal else ()

    def head(self) -> TaskCall:
        """The task over its explicit slots: `deliver(?arg1, to: ?arg2)`."""
        return TaskCall(self.name, tuple(Arg(s.role, s.var, s.kind) for s in self.explicit_slots))

    def with_goal(self, goal: tuple[Literal, ...], implicit: tuple[Slot, ...]) -> TCN:
        return replace(self, goal=goal, slots=(*self.explicit_slots, *implicit))


def identity_of(call: TaskCall) -> Signature:
    """The identity of the task a call names (see TCN.identity)."""
    return call.name, tuple(
        (a.role, f"concept:{a.value}" if a.kind == "concept" else a.kind) for a in call.args
    )


def signature_key(name: str, roles: tuple[tuple[str, str], ...]) -> str:
    """`deliver(entity, to:entity)` for the name and the (role, kind) of each argument."""
    return f"{name}({', '.join(f'{r}:{k}' if r else k for r, k in roles)})"


def tasks_named(tcns: Mapping[Signature, TCN], name: str) -> list[TCN]:
    """The tasks of this name, in order: a memory's index of tasks (which has `named`)
    decodes only those; any other mapping is scanned."""
    named = getattr(tcns, "named", None)
    if named is not None:
        return list(named(name))
    return [t for t in tcns.values() if t.name == name]
