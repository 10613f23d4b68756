"""Semi-naive grounding, its join and grown universes give the steps the plain fixpoint
gives, in its order (the order decides ties in search): compared here with the fixpoint as
it was, which matched every model against the whole reachable set in each pass, with
`match`. The order of a step's conditional effects is that of matching over a set, which
follows the hashing of strings (it differs between processes already): those are compared
as sets."""

from __future__ import annotations

import random
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import replace

import pytest

from teachable.agent import Agent
from teachable.domains.office.worldgen import generate_world, split_entities
from teachable.domains.worlds import find_world
from teachable.memory.store import Memory
from teachable.reasoning.match import StateIndex, match
from teachable.reasoning.models import (
    TEXT,
    ActionModel,
    ConditionalEffect,
    Param,
    ground,
    type_literals,
)
from teachable.reasoning.search.grounding import Grounded, fluent_predicates, ground_all
from teachable.reasoning.search.problem import Universe
from teachable.reasoning.search.relevance import relevant_models
from teachable.world.atoms import Atom, State, parse_literal
from teachable.world.worldfile import load_world, parse_world


def plain_bindings(model: ActionModel, index: StateIndex) -> Iterator[dict[str, str]]:
    """`bindings(model, index, relaxed=True)` as it was: `match` over every literal."""
    params = (*model.params, *model.extra)
    literals = [*type_literals(params), *(lit for lit in model.pre if lit.positive)]
    bound = {v for lit in literals for v in lit.atom.variables}
    seeds: list[dict[str, str]] = [{}]
    for p in params:
        if p.kind == "text" and p.var not in bound:
            texts = index.candidates(Atom(TEXT, ("?",)))
            seeds = [{**seed, p.var: a.args[0]} for seed in seeds for a in texts]
            continue
        if p.var in bound or p.kind != "entity":
            continue
        if not p.types:
            return
        typed = [a for t in p.types for a in index.candidates(Atom(t, ("?",)))]
        seeds = [{**seed, p.var: a.args[0]} for seed in seeds for a in typed]
    for seed in seeds:
        for b in match(literals, index, seed):
            if len(b) == len(params) and all(
                any(Atom(t, (b[p.var],)) in index.state for t in p.types)
                for p in params
                if len(p.types) > 1
            ):
                yield b


def plain_ground_all(models: Iterable[ActionModel], state: State) -> list[Grounded]:
    """`ground_all` before semi-naive evaluation and its own join: each pass matches the
    models whose predicates grew against the whole reachable set, with `match`."""
    usable = [m for m in models if m.has_effects]
    reachable: set[Atom] = set(state)
    steps: dict[object, Grounded] = {}
    order: dict[object, tuple[int, int, tuple[tuple[str, str], ...]]] = {}
    grew: set[str] | None = None
    passes = 0
    while grew is None or grew:
        index = StateIndex(frozenset(reachable))
        added: set[Atom] = set()
        for rank, model in enumerate(usable):
            reads = {t for p in (*model.params, *model.extra) for t in p.types}
            reads |= {lit.atom.pred for lit in model.pre}
            reads |= {lit.atom.pred for e in model.conditional for lit in e.when}
            if grew is not None and grew.isdisjoint(reads):
                continue
            for binding in plain_bindings(model, index):
                values = tuple(sorted(binding.items()))
                key = model.name, model.signature, values
                known = steps.get(key)
                if known is not None and not model.conditional:
                    continue
                step = ground(model, binding, index)
                if known is not None and len(known[2].conditional) == len(step.conditional):
                    continue
                steps[key] = (model, binding, step)
                order.setdefault(key, (passes, rank, values))
                new = set(step.add).union(*(c_add for _, c_add, _ in step.conditional))
                if not new <= reachable:
                    added |= new - reachable
                    reachable |= new
        grew = {a.pred for a in added}
        passes += 1
    return [steps[key] for key in sorted(steps, key=order.__getitem__)]


def same(steps: Iterable[Grounded]) -> list[Grounded]:
    """The steps with their conditional effects in one order."""
    return [
        (m, b, replace(s, conditional=tuple(sorted(s.conditional, key=repr)))) for m, b, s in steps
    ]


def _agent(world_text: str | None = None) -> Agent:
    world = load_world(find_world("office")) if world_text is None else None
    world = world or parse_world(world_text or "", "generated.toml")
    return Agent(world=world, memory=Memory())


def _worlds() -> list[Agent]:
    agents = [_agent()]
    for size, seed in ((10, 1), (30, 2)):
        rooms, objects, people = split_entities(size)
        agents.append(_agent(generate_world(rooms, objects, people, seed)))
    return agents


AGENTS = _worlds()


# a model whose effects shrink as the state grows: a negative condition on an effect
LOOK_IN = ActionModel(
    "look-in",
    (Param("?x", types=("object",)),),
    pre=(parse_literal("near(self, ?x)"),),
    conditional=(
        ConditionalEffect(
            ("?y",),
            (parse_literal("in(?y, ?x)"), parse_literal("not visible(?y)")),
            add=(parse_literal("visible(?y)").atom,),
        ),
    ),
)


def _model_sets(agent: Agent, rng: random.Random) -> list[list[ActionModel]]:
    models = [m for m in agent.library().models if m.has_effects]
    sets = [models, [m for m in models if m.name != "pick-up"], [*models, LOOK_IN]]
    sets += [rng.sample(models, rng.randint(1, len(models))) for _ in range(3)]
    goals = ["in(soda, garbage)", "holding(david, package)", "closed(fridge)", "open(fridge)"]
    sets += [relevant_models([parse_literal(g)], models) for g in goals]
    return [s for s in sets if s]


def _states(agent: Agent, models: Sequence[ActionModel], rng: random.Random) -> list[State]:
    """The agent's beliefs, some with fluents taken away, some with fluents no model of the
    set reaches (a person who moved, a thing held without the pick-up model)."""
    beliefs = agent.beliefs
    fluent = fluent_predicates(models)
    start = sorted((a for a in beliefs if a.pred in fluent), key=str)
    closure = {a for _, _, s in plain_ground_all(models, beliefs) for a in s.add}
    unreached = sorted(
        {a for _, _, s in plain_ground_all(agent.library().models, beliefs) for a in s.add}
        - closure
        - beliefs,
        key=str,
    )
    states = [beliefs]
    for _ in range(3):
        dropped = set(rng.sample(start, rng.randint(0, len(start))))
        extra = set(rng.sample(unreached, min(len(unreached), rng.randint(0, 4))))
        states.append((beliefs - dropped) | extra)
    return states


@pytest.mark.parametrize("which", range(len(AGENTS)))
def test_semi_naive_grounding_gives_the_plain_fixpoints_steps_in_its_order(which: int) -> None:
    agent = AGENTS[which]
    rng = random.Random(which)
    for models in _model_sets(agent, rng):
        for state in _states(agent, models, rng):
            assert same(ground_all(models, state)) == same(plain_ground_all(models, state))


@pytest.mark.parametrize("which", range(len(AGENTS)))
def test_a_grown_universe_is_the_universe_made_whole(which: int) -> None:
    agent = AGENTS[which]
    rng = random.Random(100 + which)
    for models in _model_sets(agent, rng):
        fluent = fluent_predicates(agent.library().models)
        states = _states(agent, models, rng)
        static = frozenset(a for a in states[0] if a.pred not in fluent)
        universe = Universe(models, static, states[0] - static, fluent)
        for state in states[1:]:
            start = state - static
            fluents = start | universe.fluents
            grown = Universe(models, static, fluents, fluent, universe)
            assert same(grown.grounded) == same(plain_ground_all(models, static | fluents))
            whole = Universe(models, static, fluents, fluent)
            assert grown.fluents == whole.fluents
            assert same(grown.ground(start).grounded) == same(whole.ground(start).grounded)
            universe = grown


def _keys(steps: Iterable[Grounded]) -> list[tuple[str, tuple[tuple[str, str], ...]]]:
    return [(m.name, tuple(sorted(b.items()))) for m, b, _ in steps]


@pytest.mark.parametrize("which", range(len(AGENTS)))
def test_a_states_grounding_is_its_own_whatever_the_universe_grew_from(which: int) -> None:
    """A state's grounding has the steps `ground_all` gives from that state, in the order
    of their models and then of their bindings (the order decides ties in search), whichever
    states its universe grew from: a plan does not depend on what was searched before in
    the process."""
    agent = AGENTS[which]
    rng = random.Random(200 + which)
    fluent = fluent_predicates(agent.library().models)
    for models in _model_sets(agent, rng):
        states = _states(agent, models, rng)
        static = frozenset(a for a in states[0] if a.pred not in fluent)
        universe = Universe(models, static, states[0] - static, fluent)
        for state in [*states[1:], states[0]]:
            start = state - static
            universe = Universe(models, static, start | universe.fluents, fluent, universe)
            grounding = universe.ground(start).grounded
            mine = _keys(grounding)
            alone = _keys(Universe(models, static, start, fluent).ground(start).grounded)
            assert mine == alone
            rank = {id(m): r for r, m in enumerate(models)}
            order = [(rank[id(m)], tuple(sorted(b.items()))) for m, b, _ in grounding]
            assert order == sorted(order)
            fresh = _keys(ground_all(models, static | start))
            assert set(mine) <= set(fresh)


@pytest.mark.parametrize("which", range(len(AGENTS)))
def test_a_universe_grows_from_one_made_with_equal_models_that_are_other_objects(
    which: int,
) -> None:
    """Universes are kept by the value of their models: a search with models equal to those
    of an earlier one but made anew (a task's models rebuilt, as a kept goal does) grows that
    universe, and its steps keep the order of their models."""
    agent = AGENTS[which]
    rng = random.Random(300 + which)
    fluent = fluent_predicates(agent.library().models)
    for models in _model_sets(agent, rng):
        states = _states(agent, models, rng)
        static = frozenset(a for a in states[0] if a.pred not in fluent)
        first = Universe(models, static, states[0] - static, fluent)
        copies = [replace(m) for m in models]  # equal, not the same objects
        assert copies == models and all(c is not m for c, m in zip(copies, models, strict=True))
        for state in states[1:]:
            start = state - static
            grown = Universe(copies, static, start | first.fluents, fluent, first)
            alone = Universe(copies, static, start | first.fluents, fluent)
            assert _keys(grown.ground(start).grounded) == _keys(alone.ground(start).grounded)
