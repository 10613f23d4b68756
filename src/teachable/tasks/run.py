"""One run of a task: the frame of the executive's task stack (the TCN, the binding of its
slots, the node of its goal graph at hand, the steps done so far), and what the executive
can decide about its next step."""

from __future__ import annotations

from dataclasses import dataclass, field

from teachable.reasoning.match import match
from teachable.tasks.episode import EpisodeStep
from teachable.tasks.graph import position
from teachable.tasks.reasons import Reason
from teachable.tasks.rules import ProposalRule
from teachable.tasks.tcn import NEXT, TCN, UNKNOWN, Subgoal
from teachable.world.atoms import State
from teachable.world.calls import TaskCall
from teachable.world.clock import DAY


@dataclass(frozen=True, slots=True)
class Satisfied:
    """The subgoal holds: nothing to do for it."""


@dataclass(frozen=True, slots=True)
class Act:
    """Do this subtask next; `completes` says whether doing it completes the subgoal (a
    procedural subgoal's own subtask) or only brings the goal nearer."""

    call: TaskCall
    completes: bool
    why: Reason | None = None  # the rule, plan or procedure that chose it


@dataclass(frozen=True, slots=True)
class Impasse:
    """Neither the policy nor search knows what to do: the instructor must say (`unknown`:
    a value the goal names is not known, as when "I don't know." was the answer)."""

    unknown: str = ""


Decision = Satisfied | Act | Impasse


@dataclass
class TaskRun:
    """One execution of a learned (or being-learned) task: the frame of the task stack."""

    tcn: TCN
    call: TaskCall
    binding: dict[str, str]
    start_state: State
    steps: list[EpisodeStep] = field(default_factory=list)
    index: int = 0  # the node at hand, by its place in the order of the graph
    proposals: list[ProposalRule] = field(default_factory=list)
    parent_subgoal: str | None = None
    advances_parent: bool = False  # finishing it satisfies the parent's procedural subgoal
    instructed: bool = False  # the instructor named it (else the agent chose it)
    seen: set[tuple[int, State]] = field(default_factory=set)  # to notice going in circles
    unknown_said: set[str] = field(default_factory=set)  # values its goal needs, said unknown
    # Teaching: the task is open while the instructor is still saying what it is (a new
    # task, or a learned one that met a case it was not taught); an open task that runs out
    # of nodes asks what comes next instead of ending.
    open: bool = False
    anonymous: bool = False  # a structure said outside any task ("Turn right four times.")
    lesson: bool = False  # a new task, taught in this run
    loops: list[int] = field(default_factory=list)  # heads of loops whose body is being taught
    closing: set[int] = field(default_factory=set)  # loops that close once their body is done
    entered: int | None = None  # the node whose condition held when it was reached
    taught_entered: bool = False  # whether the node taught last was entered when taught
    branch_taken: bool | None = None  # after "Otherwise": whether the first branch was
    skip_from: int = 0  # after "Otherwise": the first branch, to go past the second
    entered_any: bool = False  # whether any node with content was entered in this run
    counters: dict[int, int] = field(default_factory=dict)  # passes of counted conditions
    chosen: dict[int, set[tuple[str, ...]]] = field(default_factory=dict)  # "every"/"a new"
    reached: dict[int, int] = field(default_factory=dict)  # when a timed node was first reached
    heads: dict[int, State] = field(default_factory=dict)  # the beliefs at each loop head
    keeping: bool = False  # a kept goal of it has held: the agent watches it
    reflex: bool = False  # a trigger's response: given up, not asked about, if it fails

    def subgoals(self) -> tuple[Subgoal, ...]:
        return self.tcn.current_subgoals()

    def current(self) -> Subgoal | None:
        subgoals = self.subgoals()
        return subgoals[self.index] if self.index < len(subgoals) else None

    def current_key(self) -> str | None:
        """The tag of the node at hand, which the steps done for it are marked with."""
        node = self.current()
        return node.tag if node is not None else None

    def holds(self, subgoal: Subgoal, beliefs: State) -> bool:
        return all(lit.substitute(self.binding).holds(beliefs) for lit in subgoal.atoms)

    def go(self, target: int) -> None:
        """Follow an edge from the node at hand. Going on to the next node that serves the
        same one keeps its condition entered; any other edge leaves it."""
        nodes = self.subgoals()
        here = nodes[self.index] if self.index < len(nodes) else None
        self.index = position(nodes, target, self.index)
        there = nodes[self.index] if self.index < len(nodes) else None
        if (
            here is None
            or there is None
            or target != NEXT
            or (there.serves or there.id) != (here.serves or here.id)
        ):
            self.entered = None

    def due(self, node: Subgoal, now: int) -> int:
        """When a timed condition of the node comes to hold (seconds on the world's clock)."""
        condition = node.when
        assert condition is not None and condition.timed
        if condition.clock >= 0:
            return condition.clock + (now - now % DAY)  # a time of day: today
        return self.reached.setdefault(node.id, now) + condition.after

    def passes(self, node: Subgoal, beliefs: State, now: int = 0) -> bool:
        """Test the node's condition on reaching it; bind its variables when it holds.
        `now` is the world's clock, for a timed condition."""
        condition = node.when
        if condition is None:
            return True
        if condition.timed:
            held = now >= self.due(node, now)
            if held:
                self.reached.pop(node.id, None)  # "for ten minutes" is over, or waited for
            return held != condition.negated
        if condition.equals and not condition.literals:
            held = all(self.binding.get(var, UNKNOWN) == value for var, value in condition.equals)
            return held != condition.negated
        if condition.times:
            done = self.counters.get(node.id, 0)
            if done >= condition.times:
                self.counters[node.id] = 0  # the loop may be reached again later
                return False
            self.counters[node.id] = done + 1
            return True
        variables = condition.variables()
        # A condition's own variables (?c1: "a block") stand for what fits each time it is
        # tested; the slots keep their values.
        free = [v for v in variables if v.startswith("?c") or v not in self.binding]
        base = {k: v for k, v in self.binding.items() if k not in free}
        chosen = self.chosen.setdefault(node.id, set())
        # what fits, taken in the order of its names: never in the order the beliefs hash
        # in, which differs between processes ("Put all the blocks on the table.")
        fits = [  # a variable said only under "not" ("not holding anything") stays unbound
            (tuple(found.get(v, "") for v in free), found)
            for found in match(condition.literals, beliefs, base)
        ]
        if fits and condition.negated:
            return False
        for values, found in sorted(fits, key=lambda fit: fit[0]):
            if condition.each and values in chosen:
                continue
            chosen.add(values)
            self.binding.update({v: found[v] for v in free if v in found})
            return True
        if condition.each:
            chosen.clear()  # every one was done: the set may be gone through again later
        return condition.negated


def _owner(node: Subgoal) -> int:
    return node.serves or node.id
