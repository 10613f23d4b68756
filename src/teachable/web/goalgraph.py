"""A task's goal graph (tasks/graph.py) as the page draws it: each node with its kind, its
condition in the words of `teachable show` (tasks/describe.py), and its edges resolved to a
node's id or "end", each labelled. Pure functions of the TCN."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from teachable.tasks.describe import condition_text, subgoal_text
from teachable.tasks.graph import owner, position
from teachable.tasks.rules import tcn_name
from teachable.tasks.tcn import Subgoal
from teachable.web.schema import EdgeKind, GraphEdge, GraphNode, NodeKind


def edge(
    nodes: Sequence[Subgoal], target: int, at: int, kind: EdgeKind, said: str, start: int
) -> GraphEdge:
    """The edge to `target` (NEXT, END, OPEN or an id) followed from the node at index `at`,
    for the node at index `start` (they differ for the otherwise edge of a node that serves
    another: the run goes back to the node it serves and on from there)."""
    found = position(nodes, target, at)
    back = found < len(nodes) and found <= start
    label = ", ".join(part for part in (said, "again" if back else "") if part)
    to: int | Literal["end"] = nodes[found].id if found < len(nodes) else "end"
    return GraphEdge(to=to, kind=kind, label=label, back=back)


def node_kind(nodes: Sequence[Subgoal], i: int) -> NodeKind:
    """goal, perform, or for a node without content a loop's head (it counts or goes
    through a set, or an edge comes back to it) or a branch point."""
    node = nodes[i]
    if node.procedural:
        return "perform"
    if not node.empty:
        return "goal"
    when = node.when
    if when is not None and (when.times or when.each):
        return "loop"
    back = any(
        position(nodes, target, j) == i
        for j in range(i, len(nodes))
        for target in (nodes[j].goto, nodes[j].otherwise)
    )
    return "loop" if back else "branch"


def node_label(node: Subgoal, kind: NodeKind) -> str:
    """What the node is: the subtask it performs, the goal it reaches, or "loop"/"branch"."""
    if node.perform is not None:
        return node.perform.readable(tcn_name)
    return subgoal_text(node, tcn_name) if not node.empty else kind


def nodes_out(nodes: Sequence[Subgoal]) -> list[GraphNode]:
    """Every node of the goal graph, in order, with its edges."""
    out = []
    for i, node in enumerate(nodes):
        at, own = owner(nodes, node)
        kind = node_kind(nodes, i)
        if own.when is None:
            nxt = edge(nodes, node.goto, i, "next", "", i)
            otherwise = None
        else:
            nxt = edge(nodes, node.goto, i, "condition", condition_text(own.when), i)
            otherwise = edge(nodes, own.otherwise, at, "else", "else", i)
        out.append(
            GraphNode(
                id=node.id,
                index=i + 1,
                kind=kind,
                label=node_label(node, kind),
                condition=condition_text(node.when) if node.when is not None else None,
                serves=node.serves or None,
                next=nxt,
                otherwise=otherwise,
            )
        )
    return out
