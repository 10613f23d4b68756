"""The pure parts: matching, search and regression, on hand-made belief states."""

from pathlib import Path

import pytest

from teachable.domains import load_models, office
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.match import match
from teachable.reasoning.regression import explain, regress_step
from teachable.reasoning.search import Status, search
from teachable.world.atoms import Literal, atom, parse_literal

MODELS = load_models(Path(office.__file__).resolve().parent / "models.toml")
LIB = ModelLibrary(MODELS)


def state(*texts: str) -> frozenset:
    return frozenset(parse_literal(t).atom for t in texts)


KITCHEN = state(
    "object(soda)",
    "soda(soda)",
    "grabbable(soda)",
    "visible(soda)",
    "in(soda, kitchen)",
    "object(garbage)",
    "garbage(garbage)",
    "receptacle(garbage)",
    "visible(garbage)",
    "object(fridge)",
    "openable(fridge)",
    "receptacle(fridge)",
    "visible(fridge)",
    "closed(fridge)",
    "person(david)",
    "location(kitchen)",
    "location(hallway)",
    "at(self, kitchen)",
    "arm-free(self)",
)


def goal(*texts: str) -> tuple[Literal, ...]:
    return tuple(parse_literal(t) for t in texts)


def names(plan) -> list[str]:
    return [str(s.call) for s in plan]


def test_match_binds_variables_and_tests_negations() -> None:
    found = list(match(goal("visible(?x)", "grabbable(?x)", "not grabbed(?x)"), KITCHEN))
    assert found == [{"?x": "soda"}]


def test_search_plans_discard_in_three_steps() -> None:
    result = search(KITCHEN, goal("in(soda, garbage)"), MODELS, max_depth=8)
    assert result.status is Status.FOUND
    assert sorted(names(result.plan)) == sorted(
        ["pick-up(soda)", "approach(garbage)", "put-down(soda, in: garbage)"]
    )
    assert names(result.plan)[-1] == "put-down(soda, in: garbage)"


def test_search_depth_bounds_the_plan() -> None:
    assert search(KITCHEN, goal("in(soda, garbage)"), MODELS, max_depth=2).status is Status.DEPTH


def test_search_without_pick_up_effects_finds_no_plan() -> None:
    blind = [m.without_effects() if m.name == "pick-up" else m for m in MODELS]
    result = search(KITCHEN, goal("in(soda, garbage)"), blind, max_depth=8)
    assert not result.found
    assert result.status is Status.NO_PLAN


def test_search_uses_conditional_effects_of_open() -> None:
    s = KITCHEN | state("in(milk, fridge)", "object(milk)", "grabbable(milk)")
    result = search(s, goal("visible(milk)"), [m for m in MODELS if m.name != "find"], 8)
    assert names(result.plan) == ["approach(fridge)", "open(fridge)"]


def test_goal_that_holds_needs_the_empty_plan() -> None:
    result = search(KITCHEN, goal("visible(soda)"), MODELS)
    assert result.found and result.plan == ()


def test_regression_through_give_keeps_what_mattered() -> None:
    s = state("grabbed(package)", "visible(david)", "person(david)", "object(package)")
    give = LIB.step(
        next(st.call for st in search(s, goal("holding(david, package)"), MODELS).plan),
        s,
    )
    assert give is not None
    conditions, used = regress_step(frozenset(goal("holding(david, package)")), give, s)
    assert used
    assert {str(c) for c in conditions} == {"grabbed(package)", "visible(david)"}


def test_explanation_of_find_then_give() -> None:
    s = state("grabbed(package)", "person(david)", "object(package)")
    plan = search(s, goal("holding(david, package)"), MODELS).plan
    assert names(plan) == ["find(david)", "give(package, to: david)"]
    trajectory, current = [], s
    for step in plan:
        trajectory.append((step, current))
        current = step.apply(current)
    exp = explain(goal("holding(david, package)"), trajectory)
    assert exp is not None and exp.explains_all
    assert {str(c) for c in exp.conditions} == {"grabbed(package)", "not visible(david)"}


def test_a_step_that_achieves_nothing_is_not_explained() -> None:
    s = KITCHEN
    go = LIB.step(next(st.call for st in search(s, goal("at(self, hallway)"), MODELS).plan), s)
    assert go is not None
    exp = explain(goal("closed(fridge)"), [(go, s)])
    assert exp is not None and exp.contributed == (False,)


def test_regression_fails_when_a_step_destroys_the_goal() -> None:
    s = KITCHEN | state("near(self, garbage)")
    approach = LIB.step(
        next(st.call for st in search(s, goal("near(self, fridge)"), MODELS).plan), s
    )
    assert approach is not None
    assert regress_step(frozenset(goal("near(self, garbage)")), approach, s) is None


@pytest.mark.parametrize("text", ["in(a,b)", "not visible(x)", "arm-free(self)"])
def test_literals_round_trip(text: str) -> None:
    assert str(parse_literal(text)) == text.replace(", ", ",")


@pytest.mark.parametrize(
    "said", ["Hello, David.", "Lunch (soup) is ready.", 'She said "hi".', "I don't know.", " x"]
)
def test_an_atom_over_a_text_reads_back_as_itself(said: str) -> None:
    """Something said is a term like any other (heard(bethany, text)): its text form quotes
    it, so that a stored state or rule reads back the same."""
    heard = atom("heard", "bethany", said)
    assert parse_literal(str(heard)).atom == heard
    assert parse_literal(f"not {heard.readable()}") == Literal(heard, positive=False)
    assert str(atom("heard", "?p", "?t")) == "heard(?p,?t)"  # words are written as they are


@pytest.mark.parametrize("text", ["p(a(b))", "p(a,)", 'p("x" y)', 'p(a"b)', 'p("open'])
def test_a_malformed_atom_is_refused(text: str) -> None:
    with pytest.raises(ValueError):
        parse_literal(text)


def test_atom_helper() -> None:
    assert str(atom("in", "soda", "garbage")) == "in(soda,garbage)"


def test_a_model_keeps_what_it_makes_of_itself_outside_its_fields() -> None:
    """The hash, the nameless copy and the predicates changed and read are made once and
    kept in slots outside the fields: the hash is the dataclass's (so sets and dicts of
    models iterate as before), and `replace` and pickles carry none of them (a pickle read
    by another process, under another hash seed, makes the hash again)."""
    import dataclasses
    import pickle

    fresh = load_models(Path(office.__file__).resolve().parent / "models.toml")
    for m in (*MODELS, *(dataclasses.replace(m, name="") for m in fresh)):
        fields = tuple(getattr(m, f.name) for f in dataclasses.fields(m))
        assert hash(m) == hash(fields) == hash(m)
        assert [f.name for f in dataclasses.fields(m)] == list(type(m).__slots__)
        copy = pickle.loads(pickle.dumps(m))
        assert copy == m and not hasattr(copy, "_hash") and hash(copy) == hash(m)
        renamed = dataclasses.replace(m, name=m.name + "-again")
        assert hash(renamed) == hash((renamed.name, *fields[1:]))
        assert m.nameless() == dataclasses.replace(m, name="") and m.nameless() is m.nameless()
        assert renamed.nameless() == m.nameless() and hash(renamed.nameless()) == hash(m.nameless())
        effects = (*m.add, *m.delete, *(a for e in m.conditional for a in (*e.add, *e.delete)))
        assert m.changes() == {a.pred for a in effects} and m.changes() is m.changes()
        when = (lit for e in m.conditional for lit in e.when)
        types = (t for p in (*m.params, *m.extra) for t in p.types)
        assert m.reads() == {*types, *(lit.atom.pred for lit in (*m.pre, *when))}
