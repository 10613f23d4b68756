"""Layered states (a shared base plus a small part of their own) answer as plain frozensets
of the same atoms do: what changed between two, a step applied, and what relevance reads of
a state by entity."""

from __future__ import annotations

import pickle

from hypothesis import given, settings
from hypothesis import strategies as st

from teachable import Agent
from teachable.memory.codec import state_out
from teachable.reasoning.models import Step, after, remove_matching
from teachable.reasoning.search.entity_index import EntityIndex
from teachable.reasoning.search.relevance import rings
from teachable.world.atoms import WILDCARD, Atom
from teachable.world.calls import TaskCall
from teachable.world.entities import SELF
from teachable.world.layered import Layered, adding, changes, parts

THINGS = ["mug", "soda", "fridge", "kitchen", SELF]
ATOMS = st.one_of(
    st.builds(
        Atom, st.sampled_from(["in", "on", "near"]), st.tuples(*[st.sampled_from(THINGS)] * 2)
    ),
    st.builds(
        Atom,
        st.sampled_from(["open", "visible", "mug", "object"]),
        st.tuples(st.sampled_from(THINGS)),
    ),
    st.builds(Atom, st.sampled_from(["done"]), st.just(())),
)
STATES = st.frozensets(ATOMS, max_size=12)
BASE = frozenset(
    {Atom("object", ("mug",)), Atom("object", ("soda",)), Atom("in", ("mug", "fridge"))}
    | {Atom("connected", (f"room-{i}", f"room-{i + 1}")) for i in range(20)}
)


def _layered(extra: frozenset[Atom]) -> Layered:
    return Layered(BASE, extra)


@settings(max_examples=200, deadline=None)
@given(first=STATES, second=STATES)
def test_what_changed_between_layered_states_is_what_changed_between_the_sets(
    first: frozenset[Atom], second: frozenset[Atom]
) -> None:
    a, b = _layered(first), _layered(second)
    assert a == BASE | first and not a.extra & a.base
    assert changes(a, b) == (b - a, a - b)
    assert changes(frozenset(a), b) == (b - a, a - b)
    assert changes(a, a) == (frozenset(), frozenset())
    assert state_out(a) == state_out(frozenset(a)) and state_out(b) == state_out(frozenset(b))
    base, extra = parts(a)
    assert base is BASE and base | extra == a
    assert adding(a, second) == a | second and isinstance(adding(a, second), Layered)
    assert type(pickle.loads(pickle.dumps(a))) is frozenset and pickle.loads(pickle.dumps(a)) == a


@settings(max_examples=200, deadline=None)
@given(extra=STATES, delete=STATES, add=STATES, wild=st.booleans())
def test_a_step_applied_to_a_layered_state_gives_the_same_atoms(
    extra: frozenset[Atom], delete: frozenset[Atom], add: frozenset[Atom], wild: bool
) -> None:
    if wild:  # patterns with the wildcard, as near(self, _)
        delete = frozenset(Atom(d.pred, (d.args[0], WILDCARD)) if d.args else d for d in delete)
    state = _layered(extra)
    expected = remove_matching(frozenset(state), delete) | add
    assert after(state, delete, add) == expected
    step = Step(TaskCall("do", ()), (), add, delete)
    assert step.apply(state) == expected == step.apply(frozenset(state))


@settings(max_examples=200, deadline=None)
@given(extra=STATES, keep=st.sets(st.sampled_from([*THINGS, "room-3", "room-4"])))
def test_the_entity_index_reads_what_a_look_at_every_atom_reads(
    extra: frozenset[Atom], keep: set[str]
) -> None:
    for state in (_layered(extra), BASE | extra):
        index = EntityIndex(state)
        assert index.entities() == {x for a in state for x in a.args}
        for pred in ("object", "mug", "open", "in", "nothing"):
            assert index.unary(pred) == {
                a.args[0] for a in state if a.pred == pred and len(a.args) == 1
            }
        for x in [*THINGS, "room-3"]:
            assert index.neighbours(x) == {
                y for a in state if len(a.args) > 1 and x in a.args for y in a.args
            }
        assert index.selfish() == {x for a in state if SELF in a.args for x in a.args}
        assert index.restrict(keep) == frozenset(a for a in state if all(x in keep for x in a.args))
        assert list(rings(state, {"mug"}, 30)) == list(rings(frozenset(state), {"mug"}, 30))


def test_the_beliefs_are_the_static_facts_and_the_rest() -> None:
    agent = Agent(memory=":memory:")
    agent.tell("Go to the kitchen.")
    beliefs = agent.beliefs
    static = agent.executive.world.static_state()
    assert isinstance(beliefs, Layered) and beliefs.base is static
    assert beliefs.extra == frozenset(beliefs) - static


def test_what_is_made_of_an_object_is_kept_by_its_identity_for_the_last_few() -> None:
    from teachable.world.layered import ByIdentity

    made: list[frozenset[int]] = []

    def make(key: frozenset[int]) -> int:
        made.append(key)
        return len(made)

    kept = ByIdentity(make, size=2)
    a, b, c = frozenset({1}), frozenset({1}), frozenset({2})  # a == b, yet not the same
    assert [kept(a), kept(a), kept(b), kept(a)] == [1, 1, 2, 1]
    assert kept(c) == 3 and kept(b) == 2  # b and c were the last two made
    assert kept(a) == 4  # a was forgotten when c came
    assert made == [a, b, c, a]
