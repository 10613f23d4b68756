"""Teaching the structure of a task as the instructor speaks: each step, goal, branch or
loop said in a task is a node added at the end of its goal graph (graph.py), entered at once
when it applies now, so that the task is done as it is taught. Operations on one run of
the task stack; no I/O."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from teachable.tasks.episode import EpisodeStep
from teachable.tasks.graph import append, close_loop, owner
from teachable.tasks.run import TaskRun
from teachable.tasks.tcn import (
    END,
    NEXT,
    OPEN,
    TCN,
    Condition,
    Signature,
    Subgoal,
    identity_of,
    tasks_named,
)
from teachable.tasks.teaching import Unbound, add_goal, elaborate, goal_over_slots, new_tcn, variant
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall

__all__ = ["owner"]

Phrases = Mapping[str, Sequence[str]]
Kinds = Mapping[str, Sequence[str]]


def whole_goal(
    run: TaskRun, goal: tuple[Literal, ...], phrases: Phrases, static: State, kinds: Kinds
) -> None:
    """The paper's "The goal is ...", said of a task with no structure yet: its whole goal.
    It replaces one said before, and what was done before it served it all along."""
    tcn, binding = add_goal(
        replace(run.tcn, subgoals=()), run.binding, goal, phrases, static, kinds
    )
    new = {k: v for k, v in binding.items() if k not in run.binding}
    run.tcn, run.binding, run.index, run.open = tcn, binding, 0, False
    run.seen.clear()
    key = run.current_key()
    run.steps = [replace(s, subgoal=key) for s in run.steps]
    _bound_throughout(run, new)


def goal_node(
    run: TaskRun,
    goal: tuple[Literal, ...],
    phrases: Phrases,
    static: State,
    kinds: Kinds,
    witness: Mapping[str, str] | None = None,
) -> Subgoal:
    """A goal as a node of the graph, over the slots (new implicit ones added to the task)
    and the variables of its condition (`witness`: what each stood for when it was said)."""
    if not run.tcn.subgoals and run.tcn.goal:  # a second goal after the paper's one
        run.tcn = replace(run.tcn, subgoals=run.tcn.current_subgoals())
    over = {**run.binding, **(witness or {})}
    tcn, binding, literals = goal_over_slots(run.tcn, over, goal, phrases, static, kinds)
    run.tcn, run.binding = tcn, {**run.binding, **binding}
    return Subgoal(atoms=literals)


def entered_now(run: TaskRun, when: Condition | None, beliefs: State, now: int = 0) -> bool:
    """Whether a node taught now is entered now: its condition holds (binding its
    variables), and it is not the other branch of one that was entered."""
    branch, run.branch_taken = run.branch_taken, None
    if branch is not None:
        return not branch
    if when is None:
        return True
    probe = Subgoal(when=when, id=0)
    entered = run.passes(probe, beliefs, now)
    run.counters.pop(0, None)
    run.reached.pop(0, None)
    run.chosen.pop(0, None)
    return entered


@dataclass(frozen=True, slots=True)
class Untaught:
    """A task being taught as it was before a node was taught: to take that node back when
    the world refuses its step the first time (a step that cannot be done is not learned)."""

    tcn: TCN
    index: int
    entered: int | None
    taught_entered: bool
    entered_any: bool

    @staticmethod
    def of(run: TaskRun) -> Untaught:
        return Untaught(run.tcn, run.index, run.entered, run.taught_entered, run.entered_any)

    def restore(self, run: TaskRun) -> None:
        run.tcn, run.index, run.entered = self.tcn, self.index, self.entered
        run.taught_entered, run.entered_any = self.taught_entered, self.entered_any


def teach(run: TaskRun, node: Subgoal, now: bool) -> Subgoal:
    """Add a node to the graph of the task being taught and make it the one at hand, or,
    when it is not entered now, go past it."""
    nodes, node = append(run.tcn.subgoals, node)
    if run.skip_from:  # the first branch of "Otherwise" goes past the second one
        nodes = tuple(replace(n, goto=OPEN) if n.id == run.skip_from else n for n in nodes)
        run.skip_from = 0
    run.tcn = replace(run.tcn, subgoals=nodes)
    run.open = True
    run.seen.clear()
    run.taught_entered = now
    run.index = len(nodes) - 1 if now else len(nodes)
    run.entered = node.id if now else None
    run.entered_any = run.entered_any or now
    if now and node.when is not None and node.when.each:  # the thing it was taught with
        chosen = tuple(run.binding.get(v, "") for v in _own(node.when, run.binding))
        run.chosen.setdefault(node.id, set()).add(chosen)
    return node


def otherwise(run: TaskRun) -> bool:
    """ "Otherwise ...": what is taught next is the branch taken when the condition of the
    node taught last fails. False when that node has no condition."""
    nodes = run.tcn.subgoals
    last = nodes[-1] if nodes else None
    owner = next((n for n in nodes if last is not None and n.id == last.serves), last)
    if owner is None or owner.when is None or owner.when.times or not run.open:
        return False
    run.skip_from = nodes[-1].id
    run.branch_taken = run.taught_entered
    return True


def begin_loop(run: TaskRun, when: Condition, witness: Mapping[str, str] | None = None) -> None:
    """The head of a loop; what is taught next is its body, done as it is taught for the
    first pass (over `witness`, for a loop over a set), until the loop is closed."""
    head = teach(run, Subgoal(when=when), now=True)
    if when.times:
        run.counters[head.id] = 1
    if when.each and witness:
        own = _own(when, {k: v for k, v in run.binding.items() if k not in witness})
        run.chosen[head.id] = {tuple(witness.get(v, run.binding.get(v, "")) for v in own)}
        run.binding.update(witness)
    run.loops.append(head.id)
    run.index = len(run.subgoals())


def end_loop(run: TaskRun) -> None:
    """The body of the innermost loop is complete: go back to its head."""
    head = run.loops.pop()
    run.closing.discard(head)
    run.tcn = replace(run.tcn, subgoals=close_loop(run.tcn.subgoals, head))
    run.go(head)


def subtask_over(parent: TaskRun, run: TaskRun, learned: bool) -> None:
    """The run of a subtask is over: it is a step of its parent (unless it did and taught
    nothing), and the parent goes past the node it served when it was that node's own."""
    if learned:
        step = EpisodeStep(
            run.call,
            run.parent_subgoal,
            run.start_state,
            run.instructed,
            tuple(parent.binding.items()),
        )
        parent.steps.append(step)
    nodes = parent.tcn.subgoals
    if not learned and run.instructed and nodes and nodes[-1].tag == run.parent_subgoal:
        parent.tcn = replace(parent.tcn, subgoals=nodes[:-1])  # no step after all
        parent.index = len(nodes) - 1
    elif run.advances_parent:
        node = parent.current()
        parent.go(node.goto if node is not None else NEXT)


def started(
    call: TaskCall,
    new: bool,
    tcns: Mapping[Signature, TCN],
    beliefs: State,
    relations: Mapping[str, str],
    domain: str,
) -> TaskRun | Unbound:
    """The run a command starts: a new task, open while it is taught, when no learned one
    fits; else a learned task, or one in another form (its goal's relation from "into"),
    its slots bound in the beliefs (Unbound: a slot finds nothing here)."""
    derived = variant(tasks_named(tcns, call.name), call, relations)
    if new and derived is None:
        tcn, binding = new_tcn(call, domain)
        return TaskRun(tcn, call, binding, beliefs, open=True, lesson=True)
    tcn = derived if new and derived else tcns[identity_of(call)]
    bound = elaborate(tcn, call, beliefs)
    return bound if isinstance(bound, Unbound) else TaskRun(tcn, call, bound, beliefs)


def anonymous(domain: str, beliefs: State) -> TaskRun:
    """A structure said outside any task ("Turn right four times.") runs in a task of its
    own, which is not learned."""
    return TaskRun(TCN("", domain, ()), TaskCall("", ()), {}, beliefs, anonymous=True)


def joined(run: TaskRun, first: Subgoal, last_of_block: bool) -> None:
    """The step just taught is part of the block `first` heads; when the block is complete,
    the first step's condition failing goes past all of it."""
    nodes = list(run.tcn.subgoals)
    step = nodes[-1]
    if step.id != first.id:
        nodes[-1] = replace(step, serves=first.id)
    if last_of_block:
        nodes = [replace(n, otherwise=OPEN) if n.id == first.id else n for n in nodes]
    run.tcn = replace(run.tcn, subgoals=tuple(nodes))


def reopened(run: TaskRun, branch: bool = False) -> TaskRun:
    """A task that ended with its goal, taught further: "The next goal is ..." said right
    after (its goal is no longer the whole of it: what is said next follows it), or
    "Otherwise ..." after a branch that was its whole goal (`branch`: the other branch)."""
    nodes = run.tcn.current_subgoals()
    last = nodes[-1] if nodes else None
    if last is not None and last.goto == END and not branch:
        nodes = (*nodes[:-1], replace(last, goto=NEXT))
    run.tcn = replace(run.tcn, subgoals=nodes)
    run.open, run.index, run.entered = True, len(nodes), None
    return run


def extended(
    run: TaskRun, goal: tuple[Literal, ...], phrases: Phrases, static: State, kinds: Kinds
) -> None:
    """A task just taught, given one more goal ("The goal is also that ..."): a whole goal
    becomes both together; a task with structure gets it as its last node, which ends it.
    The run is ready to go on and reach it, to be learned again with every goal."""
    before = set(run.binding)
    if run.tcn.goal and not run.tcn.subgoals:
        tcn, binding, general = goal_over_slots(run.tcn, run.binding, goal, phrases, static, kinds)
        both = tuple(dict.fromkeys((*run.tcn.goal, *general)))
        run.tcn, run.binding = tcn.with_goal(both, tcn.implicit_slots), binding
        run.open, run.index, run.entered = False, 0, None
        run.seen.clear()
    else:
        reopened(run)
        node = goal_node(run, goal, phrases, static, kinds)
        teach(run, replace(node, goto=END), True)
    _bound_throughout(run, {k: v for k, v in run.binding.items() if k not in before})


def _bound_throughout(run: TaskRun, new: Mapping[str, str]) -> None:
    """The slots a goal said later added (the light of "The light should be on too.") were
    the same things during the steps done before it: each step's binding has them, so that
    learning explains those steps by the whole goal, as if it had been said at once."""
    if new:
        run.steps = [
            replace(s, binding=(*s.binding, *new.items())) if s.binding else s for s in run.steps
        ]


def _own(when: Condition, binding: Mapping[str, str]) -> list[str]:
    """The condition's own variables, as TaskRun.holds takes them: those it binds anew each
    time (?c1: "every thing on the table"), not the task's slots ("the table" it was taught
    with, ?arg1), which keep their values."""
    return [v for v in when.variables() if v.startswith("?c") or v not in binding]
