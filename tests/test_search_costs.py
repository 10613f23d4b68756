"""The FF estimate when relaxed costs grow past what its packed counters hold at first: the
exploration starts again with a wider unit, and the search still finds the plan."""

from __future__ import annotations

from teachable.reasoning.models import ActionModel, Param
from teachable.reasoning.search import Status, forget_groundings, search
from teachable.reasoning.search.heuristic import _UNIT
from teachable.world.atoms import Atom, parse_literal

LAYERS = 14


def _chain() -> tuple[frozenset[Atom], ActionModel]:
    """Layers of three atoms, each layer reached by one step that needs the three of the
    layer before: the h_add cost of a layer is three times the last one's plus one."""
    model = ActionModel(
        "climb",
        (Param("?k", types=("layer",)), Param("?n", role="to", types=("layer",))),
        pre=tuple(parse_literal(t) for t in ("a(?k)", "b(?k)", "c(?k)", "next(?k, ?n)")),
        add=tuple(parse_literal(t).atom for t in ("a(?n)", "b(?n)", "c(?n)")),
    )
    state = {Atom(p, ("l0",)) for p in ("a", "b", "c")}
    for k in range(LAYERS + 1):
        state.add(Atom("layer", (f"l{k}",)))
    for k in range(LAYERS):
        state.add(Atom("next", (f"l{k}", f"l{k + 1}")))
    return frozenset(state), model


def test_costs_past_the_first_unit_are_explored_again_with_a_wider_one() -> None:
    assert 3**LAYERS > _UNIT  # the last layer's cost does not fit the first unit
    state, model = _chain()
    forget_groundings()
    for strategy in ("astar", "greedy"):
        result = search(state, [parse_literal(f"a(l{LAYERS})")], [model], 20, strategy=strategy)
        assert result.status is Status.FOUND
        assert [s.call.name for s in result.plan] == ["climb"] * LAYERS
