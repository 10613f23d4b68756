"""The goal graph of a task: its subgoals are nodes, in the order they were taught, joined
by next edges that may carry conditions (Rosie's task structures).

A node is a `Subgoal`. Once it is done the task goes on to `goto` (NEXT: the node after it in
order; END: the task is over; else a node's id). A node with a condition `when` is tested
each time it is reached: when the condition fails the task goes to `otherwise` instead. This
is enough for every structure the instructor can teach:
- several goals in turn: goal nodes one after the other; "the only goal" goes to END;
- a conditional goal or step ("If the fridge is closed then open it."): a node with `when`;
  "Otherwise ...": the node after it, which the first one skips with its `goto`;
- a loop: a head node without content whose condition counts the passes or tests the state
  ("three times", "until the table is clear"), the last node of its body going back to it;
- a set ("every can in the kitchen") or a new thing each time ("an object on the table"): a
  node whose condition binds a variable to a thing not chosen before, going back to itself.

Pure values and functions over them; the executive runs the graph, learning inserts the
procedural subgoals it finds in front of the node they served."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from teachable.tasks.tcn import END, NEXT, OPEN, Condition, Subgoal

__all__ = ["END", "NEXT", "OPEN", "Condition", "Subgoal"]


def position(nodes: Sequence[Subgoal], target: int, after: int) -> int:
    """The index of the node an edge leads to, from the node at index `after`; past the end
    (len(nodes)) for END."""
    if target == NEXT:
        return after + 1
    if target in (END, OPEN):
        return len(nodes)
    for i, node in enumerate(nodes):
        if node.id == target:
            return i
    return len(nodes)  # an edge to a node that is gone ends the task


def new_id(nodes: Sequence[Subgoal]) -> int:
    return max((n.id for n in nodes), default=0) + 1


def numbered(nodes: Sequence[Subgoal]) -> tuple[Subgoal, ...]:
    """The nodes with ids, for subgoals kept before the graph (ids 1, 2, ... in order)."""
    if all(n.id for n in nodes):
        return tuple(nodes)
    return tuple(replace(n, id=i) for i, n in enumerate(nodes, start=1))


def insert_before(nodes: Sequence[Subgoal], target: int, new: Subgoal) -> tuple[Subgoal, ...]:
    """`new` in front of the node `target`: every edge that led to the target leads to it,
    and it serves the target (or what the target serves) when that has a condition, so the
    condition is tested once, before the whole of what the target needs."""
    at = next((n for n in nodes if n.id == target), None)
    owner = next((n for n in nodes if at is not None and n.id == (at.serves or at.id)), None)
    new = replace(new, serves=owner.id if owner is not None and owner.when else 0)
    out: list[Subgoal] = []
    for node in nodes:
        if node.id == target:
            out.append(new)
        out.append(
            replace(
                node,
                goto=new.id if node.goto == target else node.goto,
                otherwise=new.id if node.otherwise == target else node.otherwise,
            )
        )
    return tuple(out)


def owner(nodes: Sequence[Subgoal], node: Subgoal) -> tuple[int, Subgoal]:
    """The index and node whose condition applies to `node`: itself, or the node it serves."""
    if node.serves:
        for i, n in enumerate(nodes):
            if n.id == node.serves:
                return i, n
    return next(i for i, n in enumerate(nodes) if n.id == node.id), node


def replaced(nodes: Sequence[Subgoal], node: Subgoal) -> tuple[Subgoal, ...]:
    """The nodes with the one of the same id replaced."""
    return tuple(node if n.id == node.id else n for n in nodes)


def is_structured(nodes: Sequence[Subgoal]) -> bool:
    """Whether the graph is more than a list: a condition or an edge that jumps."""
    last = len(nodes) - 1
    return any(
        n.when is not None or n.serves or (n.goto != NEXT and not (i == last and n.goto == END))
        for i, n in enumerate(nodes)
    )


# -- teaching: the graph grows at its end as the instructor speaks ---------------------------


def append(nodes: Sequence[Subgoal], node: Subgoal) -> tuple[tuple[Subgoal, ...], Subgoal]:
    """The graph with `node` taught next (given an id), and the node: every edge left open
    for what would be taught next now leads to it."""
    node = replace(node, id=new_id(nodes))
    patched = [
        replace(
            n,
            goto=node.id if n.goto == OPEN else n.goto,
            otherwise=node.id if n.otherwise == OPEN else n.otherwise,
        )
        for n in nodes
    ]
    return (*patched, node), node


def close_loop(nodes: Sequence[Subgoal], head: int) -> tuple[Subgoal, ...]:
    """End the body of the loop at `head`: whatever leaves the body goes back to the head,
    and the head, once its condition fails, goes on to what is taught next."""
    start = position(nodes, head, -1)
    last = len(nodes) - 1
    out = list(nodes)
    for i in range(start + 1, len(nodes)):
        n = out[i]
        goto = head if n.goto == OPEN or (i == last and n.goto == NEXT) else n.goto
        otherwise = (
            head if n.otherwise == OPEN or (i == last and n.otherwise == NEXT) else (n.otherwise)
        )
        out[i] = replace(n, goto=goto, otherwise=otherwise)
    if start == last:  # no body: the loop is over at once
        out[start] = replace(out[start], when=None)
    else:
        out[start] = replace(out[start], otherwise=OPEN)
    return tuple(out)


def loops_around(nodes: Sequence[Subgoal], index: int) -> list[int]:
    """The places of the heads of the loops whose body holds the node at `index`,
    innermost first: a head before it that a node at or after it goes back to."""
    heads = []
    for at in range(index - 1, -1, -1):
        head = nodes[at]
        if head.empty and head.when is not None:
            back = any(n.goto == head.id or n.otherwise == head.id for n in nodes[index:])
            if back:
                heads.append(at)
    return heads


def sealed(nodes: Sequence[Subgoal]) -> tuple[Subgoal, ...]:
    """The graph as it is kept: edges left open for what was never taught end the task."""
    return tuple(
        replace(
            n,
            goto=END if n.goto == OPEN else n.goto,
            otherwise=END if n.otherwise == OPEN else n.otherwise,
        )
        for n in nodes
    )
