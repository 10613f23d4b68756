"""Grounding: from lifted action models and a state to the ground steps a search can use.

Beliefs hold the static facts of every entity in the world, so the search works on fluents
only, the atoms some model changes: static atoms are checked once, here, when steps are
grounded, and each step is compiled to sets, so that applying it and testing its
preconditions are set operations. `Problem` is one search problem in that form.

`replay` goes the other way: it grounds a plan (models and bindings) again over a whole
state, step by step, and checks it reaches the goal; the focused search uses it for a plan
found over a subset of the entities, and `teachable.pddl` for an external planner's plan."""

from __future__ import annotations

import threading
from collections import OrderedDict, defaultdict
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, replace

from teachable.reasoning.match import StateIndex
from teachable.reasoning.models import ActionModel, Step, bindings, ground
from teachable.world.atoms import WILDCARD, Atom, Literal, State

Grounded = tuple[ActionModel, dict[str, str], Step]


def goal_holds(goal: Sequence[Literal], state: State) -> bool:
    return all(lit.holds(state) for lit in goal)


def ground_all(models: Iterable[ActionModel], state: State) -> list[Grounded]:
    """Every step reachable when deletes and negative preconditions are ignored, with the
    model and binding it came from (a plan over a subset is grounded again from them).

    The steps come in the order of the pass that first reached them, then of the models as
    given, then of their bindings' values: never of the state's hashing, so that the same
    problem gives the same plan in every process, whatever PYTHONHASHSEED is."""
    usable = [m for m in models if m.has_effects]
    reachable: set[Atom] = set(state)
    steps: dict[object, Grounded] = {}
    order: dict[object, tuple[int, int, tuple[tuple[str, str], ...]]] = {}
    grew: set[str] | None = None  # predicates that gained atoms in the last pass (None: all)
    passes = 0
    while grew is None or grew:
        index = StateIndex(frozenset(reachable))
        added: set[Atom] = set()
        for rank, model in enumerate(usable):
            if grew is not None and grew.isdisjoint(read_predicates(model)):
                continue  # nothing it matches changed: every binding and effect is known
            for binding in bindings(model, index, relaxed=True):
                values = tuple(sorted(binding.items()))
                key = model.name, model.signature, values
                known = steps.get(key)
                if known is not None and not model.conditional:
                    continue  # grounded again it would be the same step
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


def read_predicates(model: ActionModel) -> set[str]:
    """The predicates grounding the model matches against the state: its types, its
    preconditions and the conditions of its conditional effects."""
    preds = {t for p in (*model.params, *model.extra) for t in p.types}
    preds |= {lit.atom.pred for lit in model.pre}
    preds |= {lit.atom.pred for eff in model.conditional for lit in eff.when}
    return preds


def ground_reachable(models: Iterable[ActionModel], state: State) -> list[Step]:
    """Every step reachable when deletes and negative preconditions are ignored: the
    ground actions a search from `state` can ever use."""
    return [step for _, _, step in ground_all(models, state)]


def fluent_predicates(models: Iterable[ActionModel]) -> frozenset[str]:
    """Predicates some model adds or deletes; every other predicate never changes."""
    out: set[str] = set()
    for m in models:
        for a in (*m.add, *m.delete):
            out.add(a.pred)
        for eff in m.conditional:
            for a in (*eff.add, *eff.delete):
                out.add(a.pred)
    return frozenset(out)


# -- steps compiled to sets over fluents ------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Effect:
    """A conditional effect over fluents: fires when `pos` hold and none of `neg` does."""

    pos: frozenset[Atom]
    neg: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    patterns: tuple[Atom, ...]


@dataclass(frozen=True, slots=True)
class Compiled:
    """A ground step over fluents only, as sets: its static conditions held when it was
    grounded and cannot change."""

    pre_pos: frozenset[Atom]
    pre_neg: frozenset[Atom]
    neg_patterns: tuple[Atom, ...]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    patterns: tuple[Atom, ...]  # deletes with wildcards: near(self, _)
    effects: tuple[Effect, ...]
    cost: int

    def applicable(self, s: State) -> bool:
        if not self.pre_pos <= s or not self.pre_neg.isdisjoint(s):
            return False
        return not any(p.matches(a) for p in self.neg_patterns for a in s)

    def apply(self, s: State) -> State:
        add, delete, patterns = self.add, self.delete, self.patterns
        for eff in self.effects:
            if eff.pos <= s and eff.neg.isdisjoint(s):
                add = add | eff.add
                delete = delete | eff.delete
                patterns = patterns + eff.patterns
        kept = s - delete
        if patterns:
            kept = frozenset(a for a in kept if not any(p.matches(a) for p in patterns))
        return kept | add


Split = tuple[frozenset[Atom], frozenset[Atom], tuple[Atom, ...]]


def split(literals: Iterable[Literal], fluent: frozenset[str], static: State) -> Split | None:
    """Fluent positive atoms, fluent negative atoms and negative wildcard patterns of some
    literals; None if a static literal among them is false (it stays false)."""
    pos: set[Atom] = set()
    neg: set[Atom] = set()
    patterns: list[Atom] = []
    for lit in literals:
        a = lit.atom
        if a.pred not in fluent:
            if not lit.holds(static):
                return None
        elif lit.positive:
            pos.add(a)
        elif WILDCARD in a.args:
            patterns.append(a)
        else:
            neg.add(a)
    return frozenset(pos), frozenset(neg), tuple(patterns)


def compile_step(step: Step, fluent: frozenset[str], static: State) -> Compiled | None:
    """The step over fluents, or None when a static precondition is false."""
    pre = split(step.pre, fluent, static)
    if pre is None:
        return None
    effects = []
    for when, c_add, c_del in step.conditional:
        cond = split(when, fluent, static)
        if cond is None:
            continue
        effects.append(
            Effect(
                cond[0],
                cond[1],
                c_add,
                frozenset(d for d in c_del if WILDCARD not in d.args),
                tuple(d for d in c_del if WILDCARD in d.args),
            )
        )
    return Compiled(
        pre_pos=pre[0],
        pre_neg=pre[1],
        neg_patterns=pre[2],
        add=step.add,
        delete=frozenset(d for d in step.delete if WILDCARD not in d.args),
        patterns=tuple(d for d in step.delete if WILDCARD in d.args),
        effects=tuple(effects),
        cost=step.cost,
    )


class Grounding:
    """The ground steps of some models over a state, compiled to fluent sets and indexed by
    a precondition atom: what every search from that state with those models shares,
    whatever its goal."""

    def __init__(
        self,
        fluent: frozenset[str],
        static: State,
        start: State,
        grounded: list[Grounded],
        steps: list[Compiled],
    ) -> None:
        self.fluent, self.static, self.start = fluent, static, start
        self.grounded, self.steps = grounded, steps
        self.within: Fluents | None = None  # the fluents its states lie within, when known
        self.by_atom: dict[Atom, list[int]] = defaultdict(list)
        self.unconditioned: list[int] = []
        for i, st in enumerate(self.steps):
            if st.pre_pos:
                self.by_atom[min(st.pre_pos)].append(i)
            else:
                self.unconditioned.append(i)


class Fluents:
    """Every fluent some state of a universe can hold, by predicate: a wildcard pattern
    (`near(self, _)`) stands for the atoms of it that match, so that testing and applying a
    step with one are set operations over states that lie within."""

    def __init__(self, atoms: State) -> None:
        self.by_pred: dict[str, list[Atom]] = defaultdict(list)
        for a in atoms:
            self.by_pred[a.pred].append(a)

    def matching(self, patterns: Iterable[Atom]) -> frozenset[Atom]:
        return frozenset(a for p in patterns for a in self.by_pred.get(p.pred, ()) if p.matches(a))

    def expand(self, c: Compiled) -> Compiled:
        """The step with its patterns replaced by the atoms they match."""
        if not c.patterns and not c.neg_patterns and not any(e.patterns for e in c.effects):
            return c
        effects = tuple(
            replace(e, delete=e.delete | self.matching(e.patterns), patterns=())
            if e.patterns
            else e
            for e in c.effects
        )
        return replace(
            c,
            pre_neg=c.pre_neg | self.matching(c.neg_patterns),
            neg_patterns=(),
            delete=c.delete | self.matching(c.patterns),
            patterns=(),
            effects=effects,
        )


def _compiled(
    found: Iterable[Grounded], fluent: frozenset[str], static: State
) -> tuple[list[Grounded], list[Compiled | None]]:
    grounded = list(found)
    return grounded, [compile_step(g[2], fluent, static) for g in grounded]


_Relaxed = tuple[frozenset[Atom], frozenset[Atom]]  # a conditional effect: fluent conditions, adds


class Universe:
    """Every step the models can reach from any state with these static facts whose fluents
    lie in `fluents`, a set closed under the relaxed steps: the grounding of one such state
    is the part of it reachable from that state's fluents (deletes and negative
    preconditions ignored, as `ground_all` grounds), so states that differ only in fluents
    (each decision of a task run, each step retrospective learning explains) share one
    grounding. Conditional effects are kept where their conditions are reachable."""

    def __init__(self, models: Sequence[ActionModel], static: State, fluents: State) -> None:
        self.fluent = fluent_predicates(models)
        self.static = static
        self.grounded, self.compiled = _compiled(
            ground_all(models, static | fluents), self.fluent, static
        )
        reached = set(fluents)
        self.relaxed: list[tuple[frozenset[Atom], frozenset[Atom], list[_Relaxed]]] = []
        for _, _, step in self.grounded:
            pre = frozenset(lit.atom for lit in step.pre if lit.positive)
            effects = []
            for when, c_add, _ in step.conditional:
                effects.append((frozenset(lit.atom for lit in when) - static, c_add))
                reached |= c_add
            self.relaxed.append((pre - static, step.add, effects))
            reached |= step.add
        self.fluents = frozenset(a for a in reached if a.pred in self.fluent)
        self.within = Fluents(self.fluents)
        self.compiled = [None if c is None else self.within.expand(c) for c in self.compiled]

    def ground(self, start: State) -> Grounding:
        """The grounding of the state with these static facts whose fluents are `start`."""
        reach = set(start)
        fired = [False] * len(self.relaxed)
        changed = True
        while changed:
            changed = False
            for i, (pre, add, effects) in enumerate(self.relaxed):
                if not fired[i]:
                    if not pre <= reach:
                        continue
                    fired[i] = True
                    if not add <= reach:
                        reach |= add
                        changed = True
                for when, c_add in effects:
                    if when <= reach and not c_add <= reach:
                        reach |= c_add
                        changed = True
        grounded: list[Grounded] = []
        steps: list[Compiled] = []
        for i, g in enumerate(self.grounded):
            if not fired[i]:
                continue
            c = self.compiled[i]
            effects = self.relaxed[i][2]
            if any(not when <= reach for when, _ in effects):
                kept = tuple(
                    e
                    for e, (when, _) in zip(g[2].conditional, effects, strict=True)
                    if when <= reach
                )
                g = (g[0], g[1], replace(g[2], conditional=kept))
                c = compile_step(g[2], self.fluent, self.static)
                c = None if c is None else self.within.expand(c)
            if c is not None:
                grounded.append(g)
                steps.append(c)
        found = Grounding(self.fluent, self.static, frozenset(start), grounded, steps)
        found.within = self.within
        return found


GROUNDINGS = 16  # the universes kept, the most recently used
_universes: OrderedDict[tuple[tuple[ActionModel, ...], State], Universe] = OrderedDict()
_lock = threading.Lock()


def forget_groundings() -> None:
    """Drop every kept grounding (a benchmark times a search with its grounding)."""
    with _lock:
        _universes.clear()


def _shareable(models: Sequence[ActionModel]) -> bool:
    """Whether the models' groundings can be shared: a negative condition of a conditional
    effect would hold over a small reachable set and not over a larger one, and a wildcard
    in a positive condition matches no one atom."""
    conditions = [
        lit for m in models for lit in (*m.pre, *(c for e in m.conditional for c in e.when))
    ]
    negative_when = any(not c.positive for m in models for e in m.conditional for c in e.when)
    return not negative_when and not any(
        lit.positive and WILDCARD in lit.atom.args for lit in conditions
    )


def grounding(state: State, models: Sequence[ActionModel]) -> Grounding:
    """The grounding of the models over the state, from the universe of its static facts
    (made once, grown when a state has fluents it never reached)."""
    usable = tuple(models)
    fluent = fluent_predicates(usable)
    static = frozenset(a for a in state if a.pred not in fluent)
    start = state - static
    if not _shareable(usable):
        grounded, compiled = _compiled(ground_all(usable, state), fluent, static)
        pairs = [(g, c) for g, c in zip(grounded, compiled, strict=True) if c is not None]
        return Grounding(fluent, static, start, [g for g, _ in pairs], [c for _, c in pairs])
    key = (usable, static)
    with _lock:
        universe = _universes.get(key)
    if universe is None or not start <= universe.fluents:
        fluents = start | universe.fluents if universe is not None else start
        universe = Universe(usable, static, fluents)
    with _lock:  # agents of the web server may search in several threads
        _universes[key] = universe
        _universes.move_to_end(key)
        while len(_universes) > GROUNDINGS:
            _universes.popitem(last=False)
    return universe.ground(start)


class Problem:
    """A state, a goal and the ground steps over it, compiled to fluent sets. `possible` is
    False when a static goal literal is false: no plan can change it."""

    def __init__(
        self, state: State, goal: Sequence[Literal], models: Sequence[ActionModel]
    ) -> None:
        g = grounding(state, models)
        self.static, self.start = g.static, g.start
        self.grounded, self.steps = g.grounded, g.steps
        self.by_atom, self.unconditioned = g.by_atom, g.unconditioned
        parts = split(goal, g.fluent, self.static)
        self.possible = parts is not None
        self.goal_pos, self.goal_neg, self.goal_patterns = parts or (frozenset(), frozenset(), ())
        # each negative pattern as the atoms it matches, where the states' fluents are known
        self.matched = (
            tuple(g.within.matching((p,)) for p in self.goal_patterns)
            if g.within is not None
            else None
        )

    def _violated(self, s: State) -> Iterator[bool]:
        if self.matched is not None:
            return (not m.isdisjoint(s) for m in self.matched)
        return (any(p.matches(a) for a in s) for p in self.goal_patterns)

    def holds(self, s: State) -> bool:
        return self.goal_pos <= s and self.goal_neg.isdisjoint(s) and not any(self._violated(s))

    def negative_unmet(self, s: State) -> int:
        """How many negative goal literals `s` violates (a relaxed plan cannot fix those)."""
        return len(self.goal_neg & s) + sum(1 for v in self._violated(s) if v)

    def applicable(self, s: State) -> Iterator[int]:
        """Steps whose preconditions hold: only those indexed under an atom of `s` can."""
        candidates = list(self.unconditioned)
        for a in s:
            candidates.extend(self.by_atom.get(a, ()))
        for i in sorted(candidates):
            if self.steps[i].applicable(s):
                yield i

    def plan(self, indices: Iterable[int]) -> tuple[Grounded, ...]:
        return tuple(self.grounded[i] for i in indices)


# -- a plan grounded again over a state -------------------------------------------------------


def replay(
    state: State,
    goal: Sequence[Literal],
    plan: Iterable[tuple[ActionModel, Mapping[str, str]]],
) -> tuple[Step, ...] | None:
    """The plan as steps grounded over `state`, each in the state the ones before it lead
    to, when each is applicable in turn and the goal holds at the end; None otherwise."""
    current = state
    steps: list[Step] = []
    for model, binding in plan:
        step = ground(model, binding, current)
        if not step.applicable(current):
            return None
        steps.append(step)
        current = step.apply(current)
    return tuple(steps) if goal_holds(goal, current) else None
