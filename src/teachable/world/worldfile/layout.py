"""A plain map of the rooms, for a world file that gives no positions."""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable


def default_layout(
    start: str, rooms: list[str], connections: Iterable[tuple[str, str]]
) -> dict[str, tuple[float, float]]:
    """A plain map: each room in a column by its distance (in rooms) from the start room,
    stacked in file order within the column; rooms not reachable go one column further."""
    neighbours: dict[str, list[str]] = {r: [] for r in rooms}
    for a, b in connections:
        neighbours[a].append(b)
        neighbours[b].append(a)
    order = {r: i for i, r in enumerate(rooms)}
    depth = {start: 0}
    queue = deque([start])
    while queue:
        here = queue.popleft()
        for nxt in sorted(neighbours[here], key=order.__getitem__):
            if nxt not in depth:
                depth[nxt] = depth[here] + 1
                queue.append(nxt)
    far = max(depth.values()) + 1
    rows: dict[int, int] = {}
    out: dict[str, tuple[float, float]] = {}
    for r in sorted(rooms, key=lambda r: (depth.get(r, far), order[r])):
        column = depth.get(r, far)
        row = rows.get(column, 0)
        rows[column] = row + 1
        out[r] = (float(column), float(-row))
    return out
