"""Which entities matter: a problem over many entities is first solved over a few of them.

In a world of thousands of entities, grounding every model over all of them costs far more
than the search itself. So the search is first run over the entities a backward relevance
analysis from the goal reaches within the search depth (when that set is small, the answer
over it is exact, failures included), then over rings of entities around the goal and the
robot. A plan found over a subset is replayed over the whole state before it is returned, so
it is always valid there; only when no subset has a plan is the whole problem searched (see
docs/benchmarks.md for the measurements)."""

from __future__ import annotations

from collections import defaultdict, deque
from collections.abc import Iterator, Mapping, Sequence

from teachable.reasoning.models import ActionModel
from teachable.reasoning.search.best_first import SearchResult, Status, solve
from teachable.reasoning.search.entity_index import entity_index
from teachable.reasoning.search.grounding import fluent_predicates, read_predicates, replay
from teachable.world.atoms import WILDCARD, Atom, Literal, State, is_variable

RELEVANT_BUDGET = 120  # entities a relevance set may hold before rings are used instead
RING_BUDGET = 400  # the largest ring of entities searched before the whole problem


def relevant_models(goal: Sequence[Literal], models: Sequence[ActionModel]) -> list[ActionModel]:
    """The models that can contribute to the goal, in their order: those that add or delete
    a predicate the goal reads, or one that a relevant model reads (its types, its
    preconditions, the conditions of its effects). The others change only predicates that
    neither the goal nor any relevant model reads: a step of one, taken out of any plan,
    leaves a plan that still reaches the goal, at a lower cost, and leaves the estimate of
    every state as it was; so they are not grounded at all."""
    needed = {lit.atom.pred for lit in goal}
    chosen = [False] * len(models)
    changes = [fluent_predicates((m,)) for m in models]
    grew = True
    while grew:
        grew = False
        for i, m in enumerate(models):
            if not chosen[i] and not needed.isdisjoint(changes[i]):
                chosen[i] = grew = True
                needed |= read_predicates(m)
    return [m for m, c in zip(models, chosen, strict=True) if c]


def entities(state: State) -> set[str]:
    return entity_index(state).entities()


def entity_count(state: State) -> int:
    """How many entities the state names."""
    return entity_index(state).count()


def restrict(state: State, keep: set[str] | frozenset[str]) -> State:
    """The atoms of the state over the entities kept."""
    return entity_index(state).restrict(keep)


Need = tuple[bool, str, tuple[str | None, ...]]  # sign, predicate, arguments (None: any)
_Achiever = tuple[ActionModel, Atom, tuple[Literal, ...], tuple[str, ...]]


class Relevance:
    """Backward relevance from the goal over lifted models: the entities that steps of a
    plan of at most `depth` steps can involve. A step is relevant if it achieves a needed
    literal (adds a needed atom, deletes an atom that must not hold); its preconditions are
    needed in turn. Any plan within the depth can be shortened to one of relevant steps, so
    the search over these entities alone is exact; steps that need an atom that is false and
    that no model adds are not relevant (they can never be taken)."""

    def __init__(self, state: State, models: Sequence[ActionModel]) -> None:
        self.state = state
        self.unary = entity_index(state).unary  # the entities of a one-argument predicate
        self.fluent = fluent_predicates(models)
        self.adders: dict[str, list[_Achiever]] = defaultdict(list)
        self.deleters: dict[str, list[_Achiever]] = defaultdict(list)
        for m in models:
            for a in m.add:
                self.adders[a.pred].append((m, a, (), ()))
            for a in m.delete:
                self.deleters[a.pred].append((m, a, (), ()))
            for eff in m.conditional:
                for a in eff.add:
                    self.adders[a.pred].append((m, a, eff.when, eff.forall))
                for a in eff.delete:
                    self.deleters[a.pred].append((m, a, eff.when, eff.forall))

    def entities(
        self, goal: Sequence[Literal], depth: int, budget: int
    ) -> list[tuple[frozenset[str], int]]:
        """The relevant entities for plans of up to h steps, for h = 1, 2, ... while the set
        stays within the budget; the last h is `depth` when it always did."""
        out: list[tuple[frozenset[str], int]] = []
        found: set[str] = {x for lit in goal for x in lit.atom.args if constant(x)}
        frontier: set[Need] = {_need(lit, {}) for lit in goal}
        seen: set[Need] = set()
        for h in range(1, depth + 1):
            following: set[Need] = set()
            for need in frontier - seen:
                seen.add(need)
                positive, pred, args = need
                if pred not in self.fluent:
                    continue
                table = self.adders if positive else self.deleters
                for model, pattern, when, forall in table.get(pred, ()):
                    b = _bind(pattern.args, args)
                    if b is None or not self._possible(model, b):
                        continue
                    for var in (*(p.var for p in (*model.params, *model.extra)), *forall):
                        if var in b:
                            found.add(b[var])
                        else:
                            found |= self._candidates(model, var)
                    found |= _model_constants(model)
                    if len(found) > budget:
                        return out
                    for lit in (*model.pre, *when):
                        following.add(_need(lit, b))
            out.append((frozenset(found), h))
            frontier = following
            if not frontier - seen:
                break
        if out:
            out[-1] = (out[-1][0], depth)
        return out

    def _possible(self, model: ActionModel, b: Mapping[str, str]) -> bool:
        """Whether the types and static preconditions allow the binding, and no precondition
        is an atom that is false and that no model ever adds."""
        for p in (*model.params, *model.extra):
            if p.var in b and p.types and not any(b[p.var] in self.unary(t) for t in p.types):
                return False
        for lit in model.pre:
            if not all(v in b for v in lit.atom.variables) or WILDCARD in lit.atom.args:
                continue
            a = lit.atom.substitute(b)
            present = a in self.state
            if a.pred not in self.fluent:
                if present != lit.positive:
                    return False
            elif lit.positive and not present and not self.adders.get(a.pred):
                return False
        return True

    def _candidates(self, model: ActionModel, var: str) -> set[str]:
        """What an unbound variable may stand for: its types, narrowed by the one-argument
        static preconditions on it; every entity when nothing says."""
        options: set[str] | None = None
        for p in (*model.params, *model.extra):
            if p.var == var and p.types:
                options = set().union(*(self.unary(t) for t in p.types))
        for lit in model.pre:
            a = lit.atom
            if lit.positive and a.args == (var,) and a.pred not in self.fluent:
                unary = self.unary(a.pred)
                options = set(unary) if options is None else options & unary
        return options if options is not None else entities(self.state)


def constant(term: str) -> bool:
    return not is_variable(term) and term != WILDCARD


def _need(lit: Literal, b: Mapping[str, str]) -> Need:
    args = tuple(
        b.get(a) if is_variable(a) else (None if a == WILDCARD else a) for a in lit.atom.args
    )
    return lit.positive, lit.atom.pred, args


def _bind(pattern: Sequence[str], args: Sequence[str | None]) -> dict[str, str] | None:
    """The binding under which a model's atom covers a needed one (None args are free)."""
    if len(pattern) != len(args):
        return None
    out: dict[str, str] = {}
    for p, a in zip(pattern, args, strict=True):
        if p == WILDCARD or a is None:
            continue
        if is_variable(p):
            if out.setdefault(p, a) != a:
                return None
        elif p != a:
            return None
    return out


def _model_constants(model: ActionModel) -> set[str]:
    atoms = [lit.atom for lit in model.pre] + [*model.add, *model.delete]
    for eff in model.conditional:
        atoms += [lit.atom for lit in eff.when] + [*eff.add, *eff.delete]
    return {x for a in atoms for x in a.args if constant(x)}


def rings(state: State, seeds: set[str], budget: int) -> Iterator[frozenset[str]]:
    """Growing sets of entities around the seeds: each adds those one relation away (in,
    on, at, connected ...), until the set would exceed the budget or stops growing."""
    neighbours = entity_index(state).neighbours
    ring = set(seeds)
    edge = deque(ring)
    while edge:
        nxt: set[str] = set()
        for x in edge:
            nxt |= neighbours(x) - ring
        if not nxt or len(ring) + len(nxt) > budget:
            return
        ring |= nxt
        edge = deque(nxt)
        yield frozenset(ring)


def focused(
    state: State,
    goal: Sequence[Literal],
    models: Sequence[ActionModel],
    everyone: int,
    max_depth: int,
    node_limit: int,
    strategy: str,
    fluent: frozenset[str] | None = None,
) -> SearchResult | None:
    """The answer over the entities that matter, or None when only the whole problem can
    give it. Exact answers (failures included) come from a complete relevance set; a plan
    from a smaller set is returned once it has been replayed over the whole state."""
    sets = Relevance(state, models).entities(goal, max_depth, RELEVANT_BUDGET)
    levels = [(keep, h >= max_depth) for keep, h in sets]
    seeds = {x for lit in goal for x in lit.atom.args if constant(x)}
    seeds |= sets[-1][0] if sets else set()
    seeds |= entity_index(state).selfish()
    levels += [(ring, False) for ring in rings(state, seeds, RING_BUDGET)]
    levels.sort(key=lambda level: (len(level[0]), not level[1]))
    expanded = 0
    tried: set[frozenset[str]] = set()
    for keep, exact in levels:
        if keep in tried or len(keep) >= everyone:
            continue
        tried.add(keep)
        outcome = solve(
            restrict(state, keep), goal, models, max_depth, node_limit, strategy, fluent
        )
        expanded += outcome.expanded
        if outcome.status is Status.FOUND:
            plan = replay(state, goal, ((model, binding) for model, binding, _ in outcome.plan))
            if plan is not None:
                return SearchResult(Status.FOUND, plan, expanded)
        elif exact or outcome.status is Status.LIMIT:
            return SearchResult(outcome.status, expanded=expanded)
    return None
