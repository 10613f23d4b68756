"""Internal search: from a belief state to a goal with the agent's action models.

A pure function with no I/O: A* over belief states, guided by the length of a relaxed plan
(the FF heuristic), bounded by a maximum plan length (`--search-depth`). The answer is a
value (a plan, or why there is none), never an exception.

Beliefs hold the static facts of every entity in the world (kinds, categories, properties,
connections), so in a world of thousands of entities grounding every model over all of them
costs far more than the search itself. Three things keep the search fast there (see
docs/benchmarks.md for the measurements):

- Search states hold only fluents, the atoms some model changes; static atoms are checked
  once, when steps are grounded. Steps are compiled to sets, so that applying one and testing
  its preconditions are set operations.
- A problem over many entities is first solved over the few entities that matter: those a
  backward relevance analysis from the goal reaches within the search depth (when that set
  is small, the answer over it is exact, failures included), then rings of entities around
  the goal and the robot. A plan found over a subset is replayed over the whole state before
  it is returned, so it is always valid there; only when no subset has a plan is the whole
  problem searched.
- The relaxed-plan heuristic works on integer-indexed relaxed actions with precomputed
  precondition counters.

`strategy="greedy"` runs a lazy greedy best-first search with preferred operators (helpful
actions) instead of A*, for long plans where A* with an inadmissible heuristic drowns in
plateaus (gripper with forty balls); the agent always uses A*."""

from __future__ import annotations

import heapq
import itertools
from collections import defaultdict, deque
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from enum import Enum

from teachable.reasoning.match import StateIndex
from teachable.reasoning.models import ActionModel, Step, bindings, ground
from teachable.world.atoms import WILDCARD, Atom, Literal, State, is_variable
from teachable.world.entities import SELF

DEFAULT_DEPTH = 8
NODE_LIMIT = 200_000
SMALL_PROBLEM = 48  # entities: a problem this small is searched whole, as it always was
RELEVANT_BUDGET = 120  # entities a relevance set may hold before rings are used instead
RING_BUDGET = 400  # the largest ring of entities searched before the whole problem


class Status(Enum):
    FOUND = "found"
    NO_PLAN = "no plan"  # the goal cannot be reached with the models the agent has
    DEPTH = "depth"  # no plan within the search depth
    LIMIT = "limit"  # gave up after too many states


@dataclass(frozen=True, slots=True)
class SearchResult:
    status: Status
    plan: tuple[Step, ...] = ()
    expanded: int = 0

    @property
    def found(self) -> bool:
        return self.status is Status.FOUND


def goal_holds(goal: Sequence[Literal], state: State) -> bool:
    return all(lit.holds(state) for lit in goal)


# -- grounding ------------------------------------------------------------------------------

Grounded = tuple[ActionModel, dict[str, str], Step]


def _ground_all(models: Iterable[ActionModel], state: State) -> list[Grounded]:
    """Every step reachable when deletes and negative preconditions are ignored, with the
    model and binding it came from (a plan over a subset is grounded again from them)."""
    usable = [m for m in models if m.has_effects]
    reachable: set[Atom] = set(state)
    steps: dict[object, Grounded] = {}
    changed = True
    while changed:
        changed = False
        index = StateIndex(frozenset(reachable))
        for model in usable:
            for binding in bindings(model, index, relaxed=True):
                key = model.name, model.signature, tuple(sorted(binding.items()))
                known = steps.get(key)
                step = ground(model, binding, index)
                if known is not None and len(known[2].conditional) == len(step.conditional):
                    continue
                steps[key] = (model, binding, step)
                new = set(step.add).union(*(c_add for _, c_add, _ in step.conditional))
                if not new <= reachable:
                    reachable |= new
                    changed = True
    return list(steps.values())


def ground_reachable(models: Iterable[ActionModel], state: State) -> list[Step]:
    """Every step reachable when deletes and negative preconditions are ignored: the
    ground actions a search from `state` can ever use."""
    return [step for _, _, step in _ground_all(models, state)]


def _fluent_predicates(models: Iterable[ActionModel]) -> frozenset[str]:
    """Predicates some model adds or deletes; every other predicate never changes."""
    out: set[str] = set()
    for m in models:
        for a in (*m.add, *m.delete):
            out.add(a.pred)
        for eff in m.conditional:
            for a in (*eff.add, *eff.delete):
                out.add(a.pred)
    return frozenset(out)


@dataclass(frozen=True, slots=True)
class _Effect:
    """A conditional effect over fluents: fires when `pos` hold and none of `neg` does."""

    pos: frozenset[Atom]
    neg: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    patterns: tuple[Atom, ...]


@dataclass(frozen=True, slots=True)
class _Compiled:
    """A ground step over fluents only, as sets: its static conditions held when it was
    grounded and cannot change."""

    pre_pos: frozenset[Atom]
    pre_neg: frozenset[Atom]
    neg_patterns: tuple[Atom, ...]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    patterns: tuple[Atom, ...]  # deletes with wildcards: near(self, _)
    effects: tuple[_Effect, ...]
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


def _split(
    literals: Iterable[Literal], fluent: frozenset[str], static: State
) -> tuple[frozenset[Atom], frozenset[Atom], tuple[Atom, ...]] | None:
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


def _compile(step: Step, fluent: frozenset[str], static: State) -> _Compiled | None:
    pre = _split(step.pre, fluent, static)
    if pre is None:
        return None
    effects = []
    for when, c_add, c_del in step.conditional:
        cond = _split(when, fluent, static)
        if cond is None:
            continue
        effects.append(
            _Effect(
                cond[0],
                cond[1],
                c_add,
                frozenset(d for d in c_del if WILDCARD not in d.args),
                tuple(d for d in c_del if WILDCARD in d.args),
            )
        )
    return _Compiled(
        pre_pos=pre[0],
        pre_neg=pre[1],
        neg_patterns=pre[2],
        add=step.add,
        delete=frozenset(d for d in step.delete if WILDCARD not in d.args),
        patterns=tuple(d for d in step.delete if WILDCARD in d.args),
        effects=tuple(effects),
        cost=step.cost,
    )


# -- the relaxed problem: the FF heuristic -------------------------------------------------


class _Relaxation:
    """The relaxed problem (no deletes) over compiled steps, for the FF heuristic. Each
    conditional effect becomes a relaxed action of its own; `owner` maps a relaxed action
    back to its step (for preferred operators). Atoms are numbered once, so that the
    exploration run for every state hashes integers, not atoms."""

    def __init__(self, steps: Sequence[_Compiled], goal: Iterable[Atom]) -> None:
        self.ids: dict[Atom, int] = {}
        self.pre: list[tuple[int, ...]] = []
        self.add: list[tuple[int, ...]] = []
        self.owner: list[int] = []
        for a in goal:
            self._id(a)
        for i, st in enumerate(steps):
            pre = frozenset(st.pre_pos)
            self._action(pre, st.add, i)
            for eff in st.effects:
                self._action(pre | eff.pos, eff.add, i)
        self.needs: list[list[int]] = [[] for _ in self.ids]
        for i, p in enumerate(self.pre):
            for x in p:
                self.needs[x].append(i)
        self.unsat0 = [len(p) for p in self.pre]
        self.free = [i for i, n in enumerate(self.unsat0) if n == 0]

    def _id(self, a: Atom) -> int:
        found = self.ids.get(a)
        if found is None:
            found = self.ids[a] = len(self.ids)
        return found

    def _action(self, pre: Iterable[Atom], add: Iterable[Atom], owner: int) -> None:
        self.pre.append(tuple(self._id(a) for a in pre))
        self.add.append(tuple(self._id(a) for a in add))
        self.owner.append(owner)

    def estimate(
        self, state: State, positive: frozenset[Atom], negative_unmet: int
    ) -> tuple[int, set[int]] | None:
        """Length of a relaxed plan to the goal and the steps of it applicable now (the
        helpful actions), or None when the goal is unreachable even relaxed."""
        missing = positive - state
        if not missing:
            return negative_unmet, set()
        ids = self.ids
        now = [ids[a] for a in state if a in ids]
        infinite = 1 << 60
        cost = [infinite] * len(ids)
        for x in now:
            cost[x] = 0
        achiever = [-1] * len(ids)
        unsat = self.unsat0[:]
        pre_cost = [0] * len(self.pre)
        needs, add = self.needs, self.add
        heap: list[tuple[int, int, int]] = []
        for i in self.free:
            for e in add[i]:
                if cost[e]:
                    heap.append((1, e, i))
        for x in now:
            for i in needs[x]:
                unsat[i] -= 1
                if unsat[i] == 0:
                    for e in add[i]:
                        if cost[e]:
                            heap.append((1, e, i))
        heapq.heapify(heap)
        remaining = {ids[a] for a in missing}
        done = [False] * len(ids)
        for x in now:
            done[x] = True
        pop, push = heapq.heappop, heapq.heappush
        while heap and remaining:
            c, x, by = pop(heap)
            if done[x]:
                continue
            done[x] = True
            cost[x] = c
            achiever[x] = by
            remaining.discard(x)
            for i in needs[x]:
                unsat[i] -= 1
                pre_cost[i] += c
                if unsat[i] == 0:
                    nc = pre_cost[i] + 1
                    for e in add[i]:
                        if not done[e] and nc < cost[e]:
                            cost[e] = nc
                            push(heap, (nc, e, i))
        if remaining:
            return None
        chosen: set[int] = set()
        agenda = [ids[a] for a in missing]
        seen: set[int] = set()
        while agenda:
            x = agenda.pop()
            if x in seen or cost[x] == 0:
                continue
            seen.add(x)
            i = achiever[x]
            if i not in chosen:
                chosen.add(i)
                agenda.extend(self.pre[i])
        helpful = {self.owner[i] for i in chosen if all(cost[x] == 0 for x in self.pre[i])}
        return len(chosen) + negative_unmet, helpful


# -- one search over one (possibly restricted) state --------------------------------------


@dataclass(frozen=True, slots=True)
class _Outcome:
    status: Status
    plan: tuple[Grounded, ...] = ()
    expanded: int = 0


class _Problem:
    """A state, a goal and the ground steps over it, compiled to fluent sets."""

    def __init__(self, state: State, goal: Sequence[Literal], models: Sequence[ActionModel]):
        fluent = _fluent_predicates(models)
        self.static = frozenset(a for a in state if a.pred not in fluent)
        self.start: State = state - self.static
        self.grounded: list[Grounded] = []
        self.steps: list[_Compiled] = []
        for g in _ground_all(models, state):
            c = _compile(g[2], fluent, self.static)
            if c is not None:
                self.grounded.append(g)
                self.steps.append(c)
        split = _split(goal, fluent, self.static)
        self.possible = split is not None
        self.goal_pos, self.goal_neg, self.goal_patterns = split or (frozenset(), frozenset(), ())
        self.relaxed = _Relaxation(self.steps, self.goal_pos)
        self.by_atom: dict[Atom, list[int]] = defaultdict(list)
        self.unconditioned: list[int] = []
        for i, st in enumerate(self.steps):
            if st.pre_pos:
                self.by_atom[min(st.pre_pos)].append(i)
            else:
                self.unconditioned.append(i)

    def holds(self, s: State) -> bool:
        return (
            self.goal_pos <= s
            and self.goal_neg.isdisjoint(s)
            and not any(p.matches(a) for p in self.goal_patterns for a in s)
        )

    def estimate(self, s: State) -> tuple[int, set[int]] | None:
        unmet = len(self.goal_neg & s) + sum(
            1 for p in self.goal_patterns if any(p.matches(a) for a in s)
        )
        return self.relaxed.estimate(s, self.goal_pos, unmet)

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


def _astar(p: _Problem, max_depth: int, node_limit: int) -> _Outcome:
    first = p.estimate(p.start)
    if first is None:
        return _Outcome(Status.NO_PLAN)
    h0 = first[0]
    counter = itertools.count()
    # (cost so far + estimate, estimate, tie-breaker, cost so far, state, plan)
    frontier: list[tuple[int, int, int, int, State, tuple[int, ...]]] = [
        (h0, h0, next(counter), 0, p.start, ())
    ]
    best_g: dict[State, int] = {p.start: 0}
    expanded = 0
    cut_by_depth = False
    while frontier:
        _, h, _, g, current, plan = heapq.heappop(frontier)
        if best_g.get(current, g) < g:
            continue
        if h == 0 and p.holds(current):
            return _Outcome(Status.FOUND, p.plan(plan), expanded)
        expanded += 1
        if expanded > node_limit:
            return _Outcome(Status.LIMIT, expanded=expanded)
        if len(plan) >= max_depth:
            cut_by_depth = True
            continue
        for i in p.applicable(current):
            step = p.steps[i]
            nxt = step.apply(current)
            g_next = g + step.cost
            if best_g.get(nxt, g_next + 1) <= g_next:
                continue
            if p.holds(nxt):
                h_next = 0
            else:
                e = p.estimate(nxt)
                if e is None:
                    continue
                h_next = e[0]
            best_g[nxt] = g_next
            heapq.heappush(
                frontier, (g_next + h_next, h_next, next(counter), g_next, nxt, (*plan, i))
            )
    return _Outcome(Status.DEPTH if cut_by_depth else Status.NO_PLAN, expanded=expanded)


def _greedy(p: _Problem, max_depth: int, node_limit: int) -> _Outcome:
    """Lazy greedy best-first search with preferred operators, as Fast Downward's
    lazy_greedy([ff()], preferred=[ff()]): a successor is queued with its parent's estimate
    and evaluated when taken; successors by helpful actions go to a second queue, which is
    taken from as often as the first."""
    if p.holds(p.start):
        return _Outcome(Status.FOUND)
    counter = itertools.count()
    Entry = tuple[int, int, State, tuple[int, ...]]
    queues: tuple[list[Entry], list[Entry]] = ([], [])
    queues[0].append((0, next(counter), p.start, ()))
    closed: set[State] = set()
    expanded = 0
    cut_by_depth = False
    turn = 0
    while queues[0] or queues[1]:
        turn ^= 1
        queue = queues[turn] if queues[turn] else queues[1 - turn]
        _, _, current, plan = heapq.heappop(queue)
        if current in closed:
            continue
        closed.add(current)
        if p.holds(current):
            return _Outcome(Status.FOUND, p.plan(plan), expanded)
        e = p.estimate(current)
        if e is None:
            continue
        expanded += 1
        if expanded > node_limit:
            return _Outcome(Status.LIMIT, expanded=expanded)
        if len(plan) >= max_depth:
            cut_by_depth = True
            continue
        h, helpful = e
        for i in p.applicable(current):
            nxt = p.steps[i].apply(current)
            if nxt in closed:
                continue
            entry = (h, next(counter), nxt, (*plan, i))
            heapq.heappush(queues[1 if i in helpful else 0], entry)
            if i in helpful:
                heapq.heappush(queues[0], entry)
    return _Outcome(Status.DEPTH if cut_by_depth else Status.NO_PLAN, expanded=expanded)


def _solve(
    state: State,
    goal: Sequence[Literal],
    models: Sequence[ActionModel],
    max_depth: int,
    node_limit: int,
    strategy: str,
) -> _Outcome:
    p = _Problem(state, goal, models)
    if not p.possible:
        return _Outcome(Status.NO_PLAN)
    if strategy == "greedy":
        return _greedy(p, max_depth, node_limit)
    return _astar(p, max_depth, node_limit)


# -- which entities matter ------------------------------------------------------------------


def _entities(state: State) -> set[str]:
    return {x for a in state for x in a.args}


def _restrict(state: State, keep: set[str] | frozenset[str]) -> State:
    return frozenset(a for a in state if all(x in keep for x in a.args))


_Need = tuple[bool, str, tuple[str | None, ...]]  # sign, predicate, arguments (None: any)


class _Relevance:
    """Backward relevance from the goal over lifted models: the entities that steps of a
    plan of at most `depth` steps can involve. A step is relevant if it achieves a needed
    literal (adds a needed atom, deletes an atom that must not hold); its preconditions are
    needed in turn. Any plan within the depth can be shortened to one of relevant steps, so
    the search over these entities alone is exact; steps that need an atom that is false and
    that no model adds are not relevant (they can never be taken)."""

    def __init__(self, state: State, models: Sequence[ActionModel]) -> None:
        self.state = state
        self.unary: dict[str, set[str]] = defaultdict(set)
        for a in state:
            if len(a.args) == 1:
                self.unary[a.pred].add(a.args[0])
        self.fluent = _fluent_predicates(models)
        self.adders: dict[str, list[tuple[ActionModel, Atom, tuple[Literal, ...], tuple[str, ...]]]]
        self.adders = defaultdict(list)
        self.deleters: dict[
            str, list[tuple[ActionModel, Atom, tuple[Literal, ...], tuple[str, ...]]]
        ] = defaultdict(list)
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
        found: set[str] = {x for lit in goal for x in lit.atom.args if _constant(x)}
        frontier: set[_Need] = {_need(lit, {}) for lit in goal}
        seen: set[_Need] = set()
        for h in range(1, depth + 1):
            following: set[_Need] = set()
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
            if p.var in b and p.types and not any(b[p.var] in self.unary[t] for t in p.types):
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
                options = set().union(*(self.unary[t] for t in p.types))
        for lit in model.pre:
            a = lit.atom
            if lit.positive and a.args == (var,) and a.pred not in self.fluent:
                options = (
                    set(self.unary[a.pred]) if options is None else options & self.unary[a.pred]
                )
        return options if options is not None else _entities(self.state)


def _constant(term: str) -> bool:
    return not is_variable(term) and term != WILDCARD


def _need(lit: Literal, b: Mapping[str, str]) -> _Need:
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
    return {x for a in atoms for x in a.args if _constant(x)}


def _rings(state: State, seeds: set[str], budget: int) -> Iterator[frozenset[str]]:
    """Growing sets of entities around the seeds: each adds those one relation away (in,
    on, at, connected ...), until the set would exceed the budget or stops growing."""
    neighbours: dict[str, set[str]] = defaultdict(set)
    for a in state:
        if len(a.args) > 1:
            for x in a.args:
                neighbours[x].update(a.args)
    ring = set(seeds)
    edge = deque(ring)
    while edge:
        nxt: set[str] = set()
        for x in edge:
            nxt |= neighbours.get(x, set()) - ring
        if not nxt or len(ring) + len(nxt) > budget:
            return
        ring |= nxt
        edge = deque(nxt)
        yield frozenset(ring)


def _regrounded(
    state: State, goal: Sequence[Literal], plan: Sequence[Grounded]
) -> tuple[Step, ...] | None:
    """The plan grounded again over the whole state, step by step; None if a step is not
    applicable there or the goal does not hold at the end."""
    out: list[Step] = []
    current = state
    for model, binding, _ in plan:
        step = ground(model, binding, current)
        if not step.applicable(current):
            return None
        out.append(step)
        current = step.apply(current)
    return tuple(out) if goal_holds(goal, current) else None


def search(
    state: State,
    goal: Sequence[Literal],
    models: Iterable[ActionModel],
    max_depth: int = DEFAULT_DEPTH,
    node_limit: int = NODE_LIMIT,
    *,
    strategy: str = "astar",
) -> SearchResult:
    """A cheapest-first plan from `state` to a state where every goal literal holds, of at
    most `max_depth` steps (a primitive costs 1, a learned task the subtasks it stands for).

    `strategy` is "astar" (the default, and what the agent uses) or "greedy" (see the module
    text)."""
    if strategy not in ("astar", "greedy"):
        raise ValueError(f"unknown search strategy {strategy!r}; use 'astar' or 'greedy'")
    if goal_holds(goal, state):
        return SearchResult(Status.FOUND)
    usable = [m for m in models if m.has_effects]
    everyone = _entities(state)
    if len(everyone) > SMALL_PROBLEM:
        focused = _focused(state, goal, usable, everyone, max_depth, node_limit, strategy)
        if focused is not None:
            return focused
    outcome = _solve(state, goal, usable, max_depth, node_limit, strategy)
    return SearchResult(
        outcome.status, tuple(step for _, _, step in outcome.plan), outcome.expanded
    )


def _focused(
    state: State,
    goal: Sequence[Literal],
    models: Sequence[ActionModel],
    everyone: set[str],
    max_depth: int,
    node_limit: int,
    strategy: str,
) -> SearchResult | None:
    """The answer over the entities that matter, or None when only the whole problem can
    give it. Exact answers (failures included) come from a complete relevance set; a plan
    from a smaller set is returned once it has been replayed over the whole state."""
    sets = _Relevance(state, models).entities(goal, max_depth, RELEVANT_BUDGET)
    levels = [(keep, h >= max_depth) for keep, h in sets]
    seeds = {x for lit in goal for x in lit.atom.args if _constant(x)}
    seeds |= sets[-1][0] if sets else set()
    seeds |= {x for a in state for x in a.args if SELF in a.args}
    levels += [(ring, False) for ring in _rings(state, seeds, RING_BUDGET)]
    levels.sort(key=lambda level: (len(level[0]), not level[1]))
    expanded = 0
    tried: set[frozenset[str]] = set()
    for keep, exact in levels:
        if keep in tried or len(keep) >= len(everyone):
            continue
        tried.add(keep)
        outcome = _solve(_restrict(state, keep), goal, models, max_depth, node_limit, strategy)
        expanded += outcome.expanded
        if outcome.status is Status.FOUND:
            plan = _regrounded(state, goal, outcome.plan)
            if plan is not None:
                return SearchResult(Status.FOUND, plan, expanded)
        elif exact or outcome.status is Status.LIMIT:
            return SearchResult(outcome.status, expanded=expanded)
    return None
