"""Grounding: from lifted action models and a state to the ground steps a search can use.

Beliefs hold the static facts of every entity in the world, so the search works on fluents
only, the atoms some model changes: static atoms are checked once, here, when steps are
grounded, and each step is compiled to sets, so that applying it and testing its
preconditions are set operations (`numbered` numbers those sets for the search itself).

`replay` goes the other way: it grounds a plan (models and bindings) again over a whole
state, step by step, and checks it reaches the goal; the focused search uses it for a plan
found over a subset of the entities, and `teachable.pddl` for an external planner's plan."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from itertools import chain

from teachable.reasoning.match import StateIndex
from teachable.reasoning.models import ActionModel, Step, bindings, ground
from teachable.world.atoms import WILDCARD, Atom, Literal, State

Grounded = tuple[ActionModel, dict[str, str], Step]


def goal_holds(goal: Sequence[Literal], state: State) -> bool:
    return all(lit.holds(state) for lit in goal)


Known = tuple[Sequence[Grounded], State]  # every step over a closed set, and that set


def ground_all(
    models: Iterable[ActionModel], state: State, before: Known | None = None
) -> list[Grounded]:
    """Every step reachable when deletes and negative preconditions are ignored, with the
    model and binding it came from (a plan over a subset is grounded again from them).

    The steps come in the order of the pass that first reached them, then of the models as
    given, then of their bindings' values: never of the state's hashing, so that the same
    problem gives the same plan in every process, whatever PYTHONHASHSEED is.

    Each pass after the first finds only the bindings that need an atom the last one added
    (semi-naive evaluation): the others were found before, and a conditional model's steps
    are grounded again only when the predicates of its conditions gained atoms. `before`
    is what this function gave for the same models and some state, with that state's
    closure, when the closure lies within `state` (a universe grown by a few fluents): its
    steps are those of the first pass that need none of the atoms outside it, so only the
    others are looked for (those of a model with a negative condition on an effect, whose
    effects may shrink as the state grows, are grounded whole). The answer is the same."""
    usable = [m for m in models if m.has_effects]
    reachable: set[Atom] = set(state)
    steps: dict[object, Grounded] = {}
    order: dict[object, tuple[int, int, tuple[tuple[str, str], ...]]] = {}
    # every binding found of each conditional model, by rank: grounded again when the
    # predicates of its conditions grow
    found: dict[int, dict[tuple[tuple[str, str], ...], dict[str, str]]] = defaultdict(dict)
    # what the last pass added, by predicate (None: the first pass, which matches everything)
    fresh: dict[str, list[Atom]] | None = None
    if before is not None and _distinct(usable) and before[1] <= state:
        fresh = _by_pred(state - before[1])
        ranks = {(m.name, m.signature): r for r, m in enumerate(usable)}
        for model, binding, step in before[0]:
            if not _shrinks(model):
                values = tuple(sorted(binding.items()))
                key = model.name, model.signature, values
                rank = ranks[model.name, model.signature]
                steps[key] = (model, binding, step)
                order[key] = (0, rank, values)
                if model.conditional:
                    found[rank][values] = binding
    passes = 0
    while passes == 0 or fresh:
        index = StateIndex(frozenset(reachable))
        added: set[Atom] = set()
        grew = {} if fresh is None else fresh
        for rank, model in enumerate(usable):
            whole = fresh is None or (passes == 0 and _shrinks(model))
            if not whole and grew.keys().isdisjoint(read_predicates(model)):
                continue  # nothing it matches changed: every binding and effect is known
            candidates: Iterable[dict[str, str]] = bindings(
                model, index, relaxed=True, using=None if whole else grew
            )
            if model.conditional and not whole and not grew.keys().isdisjoint(_conditions(model)):
                candidates = chain(list(found[rank].values()), candidates)
            for binding in candidates:
                values = tuple(sorted(binding.items()))
                key = model.name, model.signature, values
                known = steps.get(key)
                if model.conditional:
                    found[rank].setdefault(values, binding)
                elif known is not None:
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
        fresh = _by_pred(added)
        passes += 1
    return [steps[key] for key in sorted(steps, key=order.__getitem__)]


def _conditions(model: ActionModel) -> set[str]:
    """The predicates of the conditions of a model's conditional effects."""
    return {lit.atom.pred for eff in model.conditional for lit in eff.when}


def _shrinks(model: ActionModel) -> bool:
    """Whether some conditional effect of the model has a negative condition."""
    return any(not lit.positive for eff in model.conditional for lit in eff.when)


def _by_pred(atoms: Iterable[Atom]) -> dict[str, list[Atom]]:
    out: dict[str, list[Atom]] = defaultdict(list)
    for a in atoms:
        out[a.pred].append(a)
    return dict(out)


def _distinct(models: Sequence[ActionModel]) -> bool:
    """Whether no two models share a name and signature: the steps of two such models share
    keys, and which one keeps a key depends on the pass each first reached it in."""
    return len({(m.name, m.signature) for m in models}) == len(models)


def read_predicates(model: ActionModel) -> frozenset[str]:
    """The predicates grounding the model matches against the state: its types, its
    preconditions and the conditions of its conditional effects."""
    return model.reads()


def ground_reachable(models: Iterable[ActionModel], state: State) -> list[Step]:
    """Every step reachable when deletes and negative preconditions are ignored: the
    ground actions a search from `state` can ever use."""
    return [step for _, _, step in ground_all(models, state)]


def fluent_predicates(models: Iterable[ActionModel]) -> frozenset[str]:
    """Predicates some model adds or deletes; every other predicate never changes."""
    changes = [m.changes() for m in models]
    if len(changes) == 1:
        return changes[0]
    return frozenset().union(*changes)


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


class Fluents:
    """Every fluent some state of a universe can hold, by predicate: a wildcard pattern
    (`near(self, _)`) stands for the atoms of it that match, so that testing and applying a
    step with one are set operations over states that lie within."""

    def __init__(self, atoms: State) -> None:
        self.by_pred: dict[str, list[Atom]] = defaultdict(list)
        for a in atoms:
            self.by_pred[a.pred].append(a)
        # each fluent's number: a search's states are sets of these (see `numbered`)
        self.ids: dict[Atom, int] = {a: i for i, a in enumerate(atoms)}
        # what each pattern and each step's patterns match, found once: the steps of a
        # universe share a few patterns (every step that moves the robot deletes
        # near(self, _)), and a set kept is merged into others without hashing its atoms
        self.matched: dict[Atom, tuple[Atom, ...]] = {}
        self.sets: dict[tuple[Atom, ...], frozenset[Atom]] = {}
        self.arg_index: dict[tuple[str, int], dict[str, list[Atom]]] = {}

    def matching(self, patterns: Sequence[Atom]) -> frozenset[Atom]:
        key = tuple(patterns)
        found = self.sets.get(key)
        if found is None:
            found = self.sets[key] = frozenset(a for p in key for a in self._matching(p))
        return found

    def _matching(self, p: Atom) -> tuple[Atom, ...]:
        found = self.matched.get(p)
        if found is None:
            atoms: Sequence[Atom] = self.by_pred.get(p.pred, ())
            at = next((i for i, x in enumerate(p.args) if x != WILDCARD), None)
            if at is not None:  # only atoms with that argument there can match (in(soda, _))
                atoms = self._by_arg(p.pred, at).get(p.args[at], ())
            found = self.matched[p] = tuple(a for a in atoms if p.matches(a))
        return found

    def _by_arg(self, pred: str, at: int) -> dict[str, list[Atom]]:
        """The atoms of a predicate by their argument at `at`, in their order."""
        found = self.arg_index.get((pred, at))
        if found is None:
            found = self.arg_index[pred, at] = defaultdict(list)
            for a in self.by_pred.get(pred, ()):
                if len(a.args) > at:
                    found[a.args[at]].append(a)
        return found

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
