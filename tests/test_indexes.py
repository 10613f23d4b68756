"""The indexes that let a large world answer quickly give the answers a look at every atom
or entity gives: the beliefs' index made from the last one's, and the words of entities."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from teachable import Agent
from teachable.domains.office.worldgen import generate_world
from teachable.language.grounding import _described_by, _fits
from teachable.reasoning.match import StateIndex, facts, index_of
from teachable.world.atoms import Atom
from teachable.world.worldfile import parse_world

ATOMS = st.builds(
    Atom,
    st.sampled_from(["in", "on", "open", "visible", "holding"]),
    st.tuples(st.sampled_from(["mug", "soda", "fridge", "kitchen"])),
)
STATES = st.frozensets(ATOMS, max_size=20)


def _by_pred(index: StateIndex) -> dict[str, set[Atom]]:
    return {p: set(atoms) for p, atoms in index.by_pred.items() if atoms}


BASE = frozenset(Atom("in", (f"thing-{i}", "kitchen")) for i in range(100))


@settings(max_examples=200, deadline=None)
@given(first=STATES, changes=st.lists(STATES, min_size=1, max_size=4))
def test_an_index_made_from_the_last_one_is_the_index_made_whole(
    first: frozenset[Atom], changes: list[frozenset[Atom]]
) -> None:
    """States that share most of their atoms (as a large world's beliefs do), and some
    that share few (made whole again)."""
    index = StateIndex(BASE | first)
    for n, change in enumerate(changes):
        state = change if n == 2 else BASE - {Atom("in", (f"thing-{n}", "kitchen"))} | change
        index = index.changed(state)
        assert index.state is state
        assert _by_pred(index) == _by_pred(StateIndex(state))
        assert all(atoms for atoms in index.by_pred.values())


def test_the_beliefs_come_with_their_index_and_facts_reads_it() -> None:
    agent = Agent(memory=":memory:")
    agent.tell("Go to the kitchen.")
    beliefs = agent.beliefs
    assert index_of(beliefs).state is beliefs
    assert set(facts(beliefs, "visible")) == {a for a in beliefs if a.pred == "visible"}
    stranger = frozenset({Atom("visible", ("mug",)), Atom("in", ("mug", "kitchen"))})
    assert facts(stranger, "visible") == [Atom("visible", ("mug",))]  # no index kept for it


def test_the_words_of_entities_find_what_a_look_at_every_entity_finds() -> None:
    world = parse_world(generate_world(8, 300, 5, seed=4), "generated")
    entities = world.entities
    phrases = {tuple(sorted(e.words))[:k] for e in entities.values() for k in (1, 2)}
    phrases |= {(), ("no-such-word",), ("red", "mug")}
    for words in sorted(phrases):
        expected = [e for e in entities.values() if e.kind != "robot" and _fits(e, words)]
        assert _described_by(entities, words) == expected, words


def test_the_same_perception_gives_the_same_beliefs_until_something_is_told() -> None:
    agent = Agent(memory=":memory:")
    executive = agent.executive
    first = executive.perceive()
    assert executive.simulator.perceive() is executive.simulator.perceive()
    assert executive.perceive() is first  # the world did not change: nothing to do again
    milk = Atom("in", ("milk", "conference-room"))  # not so: believed only as told
    executive.working_memory.tell([milk], [Atom("in", ("milk", "_"))])
    told = executive.perceive()
    assert told is not first and milk in told and index_of(told).state is told
    agent.tell("Go to the conference room.")
    assert agent.beliefs is not told and Atom("at", ("self", "conference-room")) in agent.beliefs


@settings(max_examples=100, deadline=None)
@given(
    changes=st.lists(
        st.tuples(
            st.frozensets(ATOMS, max_size=4), st.frozensets(ATOMS, max_size=4), st.booleans()
        ),
        max_size=6,
    )
)
def test_the_simulators_indexes_of_facts_follow_each_change(
    changes: list[tuple[frozenset[Atom], frozenset[Atom], bool]],
) -> None:
    """`_change` indexes the dynamic facts from what it deleted and added; they are the
    facts of each predicate and of each first argument of the state it made."""
    from teachable.domains.office.dynamics import OfficeSimulator
    from teachable.domains.worlds import find_world
    from teachable.world.worldfile import load_world

    sim = OfficeSimulator(load_world(find_world("office")))
    for delete, add, wild in changes:
        patterns = [Atom(d.pred, ("_",)) for d in delete] if wild else list(delete)
        before = sim._state
        sim._change(delete=patterns, add=add)
        gone = {a for a in before if any(p.matches(a) for p in patterns)}
        assert sim._state == (before - gone) | add
        assert {p: set(v) for p, v in sim._by_pred.items()} == _grouped(sim._state, 0)
        assert {x: set(v) for x, v in sim._about.items()} == _grouped(sim._state, 1)


def _grouped(state: frozenset[Atom], by_subject: int) -> dict[str, set[Atom]]:
    out: dict[str, set[Atom]] = {}
    for a in state:
        key = (a.args[0] if a.args else "") if by_subject else a.pred
        out.setdefault(key, set()).add(a)
    return out
