"""The shape of the house (docs/architecture.md): no import cycles between modules or rooms,
arrows only downwards, the core imports no robot's domain, and no module grows past what a
reader holds in mind at once."""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import teachable

SRC = Path(teachable.__file__).resolve().parent
MAX_LINES = 420  # "modules that stay under ~400 lines"

# The rooms from the bottom up: a room may import only rooms below it. The front ends (cli,
# web) and the domains, which plug robots in, sit on top.
LAYERS = [
    {"errors", "events", "kept", "collector"},
    {"world"},
    {"reasoning"},
    {"tasks"},
    {"learning"},
    {"memory"},
    {"language"},
    {"deciding"},
    {"mind", "finding"},
    {"acting"},
    {"watching"},
    {"executive"},
    {"explaining"},
    {"answers", "structure", "telling", "correcting", "revising"},
    {"recalling", "questioning", "lasting", "instead", "repeating", "loop_ends"},
    {"adding"},
    {"conversation"},
    {"dialog"},
    {"domains"},
    {"agent", "pddl"},
    {"teachable"},
    {"web", "cli", "__main__"},
]
FRONT_ENDS = {"cli", "web", "__main__"}


def _modules() -> dict[str, Path]:
    out = {}
    for path in SRC.rglob("*.py"):
        parts = path.relative_to(SRC.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


def _imports(path: Path, modules: dict[str, Path]) -> set[str]:
    """Every teachable module the file imports, at the top or inside a function."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for alias in node.names:
                full = f"{node.module}.{alias.name}"
                found.add(full if full in modules else node.module)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
    return {m for m in found if m in modules}


def _room(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "teachable"


MODULES = _modules()
GRAPH = {name: _imports(path, MODULES) for name, path in MODULES.items()}


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    trail: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        trail.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return [*trail[trail.index(nxt) :], nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        state[node] = 2
        trail.pop()
        return None

    for node in sorted(graph):
        if node not in state and (found := visit(node)):
            return found
    return None


def test_no_module_imports_itself_back() -> None:
    assert _cycle(GRAPH) is None


def test_no_two_rooms_import_each_other() -> None:
    rooms: dict[str, set[str]] = defaultdict(set)
    for module, targets in GRAPH.items():
        rooms[_room(module)].update(_room(t) for t in targets if _room(t) != _room(module))
    assert _cycle(rooms) is None


def test_rooms_import_only_rooms_below_them() -> None:
    level = {room: i for i, layer in enumerate(LAYERS) for room in layer}
    upward = sorted(
        f"{module} -> {target}"
        for module, targets in GRAPH.items()
        for target in targets
        if _room(target) != _room(module) and level[_room(target)] > level[_room(module)]
    )
    assert upward == []
    assert {_room(m) for m in MODULES} <= set(level), "a new room needs a place in LAYERS"


def test_the_core_imports_no_domain() -> None:
    """Only a domain's own package (and the front ends' tools) names a domain."""
    domains = {p.parent.name for p in (SRC / "domains").glob("*/__init__.py")}

    def domain_of(module: str) -> str | None:
        parts = module.split(".")
        return (
            parts[2] if parts[1:2] == ["domains"] and parts[2:3] and parts[2] in domains else None
        )

    found = sorted(
        f"{module} -> {target}"
        for module, targets in GRAPH.items()
        for target in targets
        if domain_of(target) not in (None, domain_of(module)) and _room(module) not in FRONT_ENDS
    )
    assert domains >= {"office", "tabletop"}
    assert found == []


def test_no_module_is_too_long_to_read() -> None:
    long = {
        name: n
        for name, path in MODULES.items()
        if (n := len(path.read_text(encoding="utf-8").splitlines())) > MAX_LINES
    }
    assert long == {}
