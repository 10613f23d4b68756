"""Working memory keeps its memories indexed by what they are about, and drops only those
about what perception shows; it believes exactly what a pass over every memory believed.
Layered states made in one copy of their base, and an episode's whole state written from
the kept JSON of its base, are the same as before too."""

from __future__ import annotations

from collections.abc import Iterable

from hypothesis import given, settings
from hypothesis import strategies as st

from teachable.memory.codec import dump, state_out, state_text
from teachable.memory.working import HELD, PLACING, WorkingMemory
from teachable.world.atoms import Atom, State
from teachable.world.entities import SELF
from teachable.world.layered import Layered, _scratch

THINGS = ["mug", "soda", "fridge", "box", "david", "meeting"]
PLACES = ["kitchen", "office", "fridge", "box", "table"]
DYNAMIC = st.one_of(
    st.builds(
        Atom,
        st.sampled_from(["in", "on"]),
        st.tuples(st.sampled_from(THINGS), st.sampled_from(PLACES)),
    ),
    st.builds(
        Atom,
        st.just("holding"),
        st.tuples(st.sampled_from(["david", "box"]), st.sampled_from(THINGS)),
    ),
    st.builds(
        Atom,
        st.sampled_from(["visible", "closed", "open"]),
        st.tuples(st.sampled_from(THINGS + PLACES)),
    ),
    st.builds(
        Atom, st.just("at"), st.tuples(st.sampled_from([SELF, "david"]), st.sampled_from(PLACES))
    ),
    st.builds(Atom, st.just("starts"), st.tuples(st.just("meeting"), st.sampled_from(["9", "10"]))),
    st.builds(
        Atom, st.just("heard"), st.tuples(st.just("david"), st.sampled_from(["hi", 'a "b"']))
    ),
)
STATIC = frozenset(
    {Atom("event", ("meeting",)), Atom("location", ("kitchen",)), Atom("location", ("office",))}
    | {Atom("object", (x,)) for x in THINGS[:4]}
    | {Atom("in", ("table", "kitchen")), Atom("closed", ("box",))}
)
PATTERNS = st.builds(
    Atom,
    st.sampled_from(["in", "on", "holding"]),
    st.tuples(st.sampled_from([*THINGS, "_"]), st.sampled_from([*PLACES, "_"])),
)


class OldWorkingMemory:
    """Working memory as it was: every memory looked at on each perception."""

    def __init__(self, static: State) -> None:
        self.static = static
        self.remembered: frozenset[Atom] = frozenset()
        self.known: frozenset[Atom] = frozenset()
        self.told: frozenset[Atom] = frozenset()
        self._looked = frozenset(a for a in static if a.pred in ("visible", "at", "closed"))
        self.events = frozenset(a.args[0] for a in static if a.pred == "event")

    def believed(self, perceived: State) -> State:
        dynamic = (perceived - self.static) | (self._looked & perceived)
        visible = {a.args[0] for a in dynamic if a.pred == "visible"}
        here = {a.args[1] for a in dynamic if a.pred == "at" and a.args[0] == SELF}
        closed = {a.args[0] for a in dynamic if a.pred == "closed"}

        def still_believed(a: Atom) -> bool:
            if a.args[0] in self.events:
                return a in self.told
            if a.args[0] in visible or (a.pred == HELD and a.args[1] in visible):
                return False
            if a.pred in PLACING and len(a.args) == 2:
                place = a.args[1]
                looked = place in here or (place in visible and place not in closed)
                return not looked
            return True

        fresh = {
            a
            for a in dynamic
            if a not in self.static and a.pred != "visible" and SELF not in a.args and a.args
        }
        self.remembered = frozenset(fresh | {a for a in self.remembered if still_believed(a)})
        self.told = (self.told & self.remembered) - fresh
        return perceived | self.remembered | self.known

    def tell(self, add: Iterable[Atom], retract: Iterable[Atom]) -> None:
        patterns = list(retract)
        kept = {a for a in self.remembered if not any(p.matches(a) for p in patterns)}
        self.remembered = frozenset(kept | set(add))
        self.told = (self.told & self.remembered) | frozenset(add)


STEPS = st.lists(
    st.one_of(
        st.tuples(st.just("see"), st.frozensets(DYNAMIC, max_size=10), st.booleans()),
        st.tuples(
            st.just("tell"),
            st.frozensets(DYNAMIC.filter(lambda a: a.pred != "visible"), max_size=3),
            st.lists(PATTERNS, max_size=2),
        ),
        st.tuples(st.just("know"), st.frozensets(DYNAMIC, max_size=2), st.just(None)),
    ),
    max_size=14,
)


@settings(max_examples=300, deadline=None)
@given(steps=STEPS)
def test_working_memory_believes_what_a_pass_over_every_memory_believed(steps: list) -> None:
    new, old = WorkingMemory(STATIC), OldWorkingMemory(STATIC)
    for kind, atoms, arg in steps:
        if kind == "see":
            perceived = Layered(STATIC, atoms) if arg else STATIC | atoms
            beliefs = new.update(perceived)
            assert beliefs == old.believed(perceived)
            assert new.remembered == old.remembered and new.told == old.told
        elif kind == "tell":
            new.tell(atoms, arg)
            old.tell(atoms, arg)
        else:
            new.know(atoms)
            old.known = frozenset(atoms)


@settings(max_examples=200, deadline=None)
@given(extras=st.lists(st.frozensets(DYNAMIC, max_size=8), max_size=6))
def test_layered_states_made_from_the_kept_copy_of_their_base_are_base_and_extra(
    extras: list[frozenset[Atom]],
) -> None:
    made = [Layered(STATIC, extra) for extra in extras]
    for state, extra in zip(made, extras, strict=True):
        assert state == STATIC | extra and state.extra == extra - STATIC
        assert state.base is STATIC
    assert _scratch(STATIC) == STATIC  # what each took away again


TEXTS = st.text(alphabet=st.sampled_from('ab(),"\\é\n _'), max_size=6)


@settings(max_examples=200, deadline=None)
@given(
    extra=st.frozensets(
        st.one_of(DYNAMIC, st.builds(Atom, st.just("heard"), st.tuples(st.just("david"), TEXTS))),
        max_size=10,
    )
)
def test_a_state_written_whole_is_the_json_of_its_sorted_texts(extra: frozenset[Atom]) -> None:
    layered = Layered(STATIC, extra)
    assert state_text(layered) == dump(state_out(frozenset(layered)))
    assert state_text(STATIC | extra) == dump(state_out(STATIC | extra))


@settings(max_examples=100, deadline=None)
@given(extra=st.frozensets(DYNAMIC, max_size=10))
def test_the_entities_a_state_names_are_counted_as_the_set_has_them(
    extra: frozenset[Atom],
) -> None:
    from teachable.reasoning.search.entity_index import EntityIndex

    for state in (Layered(STATIC, extra), STATIC | extra):
        index = EntityIndex(state)
        assert index.count() == len(index.entities()) == len({x for a in state for x in a.args})


OFFICE_THINGS = ["soda", "mug", "package", "stapler", "fridge", "table", "david", "kitchen"]
PLACED = st.one_of(
    st.builds(
        Atom,
        st.sampled_from(["in", "on", "holding"]),
        st.tuples(st.sampled_from(OFFICE_THINGS), st.sampled_from(OFFICE_THINGS)),
    ),
    st.builds(Atom, st.just("grabbed"), st.tuples(st.sampled_from(OFFICE_THINGS))),
)


def _links_from_every_fact(state: State) -> dict[str, str]:
    """Building._links as it is made from every fact of the state."""
    links: dict[str, str] = {}
    for a in state:
        if a.pred == "holding":
            links[a.args[1]] = a.args[0]
    for a in state:
        if a.pred in ("in", "on"):
            links[a.args[0]] = a.args[1]
    for a in state:
        if a.pred == "grabbed":
            links[a.args[0]] = SELF
    return links


@settings(max_examples=150, deadline=None)
@given(
    changes=st.lists(
        st.tuples(
            st.frozensets(PLACED, max_size=3), st.frozensets(PLACED, max_size=3), st.booleans()
        ),
        max_size=8,
    )
)
def test_what_is_in_or_on_what_follows_each_change_as_if_found_again(
    changes: list[tuple[frozenset[Atom], frozenset[Atom], bool]],
) -> None:
    from teachable.domains.office.dynamics import OfficeSimulator
    from teachable.domains.worlds import find_world
    from teachable.world.worldfile import load_world

    sim = OfficeSimulator(load_world(find_world("office")))
    for delete, add, wild in changes:
        sim._links_below()  # made, so that the change follows it
        patterns = [Atom(d.pred, (d.args[0], "_")) for d in delete] if wild else list(delete)
        sim._change(delete=patterns, add=add)
        state = sim._state
        several = any(
            len([a for a in state if a.pred in ("in", "on") and a.args[0] == x]) > 1
            or len([a for a in state if a.pred == "holding" and a.args[1] == x]) > 1
            for x in OFFICE_THINGS
        )
        links = sim._links()
        if not several:  # else which one `_links` takes depends on the order of the facts
            assert links == _links_from_every_fact(state)
        below: dict[str, set[str]] = {}
        for x, up in links.items():
            if x != SELF:
                below.setdefault(up, set()).add(x)
        assert {k: set(v) for k, v in sim._links_below().items()} == below


def test_a_large_state_is_left_to_reference_counting_and_freed_by_it() -> None:
    import gc
    import sys

    from teachable.world.layered import UNTRACKED_FROM

    base = frozenset(Atom("object", (f"thing-{i}",)) for i in range(UNTRACKED_FROM))
    mine = Atom("visible", ("thing-0",))
    held = sys.getrefcount(mine)
    state = Layered(base, [mine])
    assert not gc.is_tracked(state) and gc.is_tracked(Layered(STATIC, [mine]))
    assert state == base | {mine} and sys.getrefcount(mine) > held
    del state
    assert sys.getrefcount(mine) == held  # freed, though the collector never saw it


@settings(max_examples=300, deadline=None)
@given(
    extra=st.frozensets(DYNAMIC, max_size=8),
    add=st.frozensets(st.one_of(DYNAMIC, st.sampled_from(sorted(STATIC))), max_size=3),
    delete=st.frozensets(DYNAMIC, max_size=3),
    static=st.frozensets(st.sampled_from(sorted(STATIC)), max_size=2),
    wild=st.booleans(),
    when=st.frozensets(DYNAMIC, max_size=1),
)
def test_whether_a_step_changes_a_state_is_whether_the_state_after_differs(
    extra: frozenset[Atom],
    add: frozenset[Atom],
    delete: frozenset[Atom],
    static: frozenset[Atom],
    wild: bool,
    when: frozenset[Atom],
) -> None:
    delete |= static  # deletes of the static facts too (of the base of a layered state)
    from teachable.reasoning.models import Step
    from teachable.world.atoms import Literal
    from teachable.world.calls import TaskCall

    if wild:  # patterns with the wildcard, as near(self, _)
        delete = frozenset(
            Atom(d.pred, (d.args[0], "_")) if len(d.args) == 2 else d for d in delete
        )
    conditional = ((tuple(Literal(a) for a in when), add, frozenset()),)
    for step in (
        Step(TaskCall("do", ()), (), add, delete),
        Step(TaskCall("do", ()), (), frozenset(), delete, conditional),
    ):
        for state in (Layered(STATIC, extra), STATIC | extra):
            assert step.changes(state) == (step.apply(state) != state)


@settings(max_examples=100, deadline=None)
@given(atoms=st.frozensets(st.one_of(DYNAMIC, st.sampled_from(sorted(STATIC))), max_size=12))
def test_what_a_base_has_is_what_its_one_argument_atoms_say(atoms: frozenset[Atom]) -> None:
    from teachable.world.layered import having

    for pred in ("visible", "closed", "object", "in", "event", "nothing"):
        assert having(atoms, pred) == {
            a.args[0] for a in atoms if a.pred == pred and len(a.args) == 1
        }
