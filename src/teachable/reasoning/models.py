"""Action models: what the agent knows of each task's preconditions and effects.

A model is kept as data (a domain's models.toml, or a learned task's pre/postconditions),
apart from the simulator that holds the world's true dynamics; a model may be missing or
incomplete while the world still works."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any, TypeVar

from teachable.errors import ModelError
from teachable.reasoning.effects import after, changed_by, remove_matching
from teachable.reasoning.match import StateIndex, index_of, match, unify
from teachable.world.atoms import WILDCARD, Atom, Literal, State, is_variable, parse_literal
from teachable.world.calls import Arg, TaskCall

__all__ = ["ActionModel", "Param", "Step", "after", "ground", "model_from_data", "remove_matching"]

_T = TypeVar("_T")


@dataclass(frozen=True, slots=True)
class ConditionalEffect:
    """For every binding of `forall` under which `when` holds before the step: add, delete.

    open(x) makes visible every y with in(y, x): forall ?y when in(?y, ?x) add visible(?y)."""

    forall: tuple[str, ...]
    when: tuple[Literal, ...]
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()


@dataclass(frozen=True, slots=True)
class Param:
    """A parameter of a task: its variable, its role in the command ("" or a preposition),
    the kind of value, and the types (one-argument predicates, any of which will do)."""

    var: str
    role: str = ""
    kind: str = "entity"
    types: tuple[str, ...] = ()


class _Kept:
    """Slots for what a model makes of itself once, outside its dataclass fields: not
    compared, copied by `replace` or pickled (a pickle read by another process, under
    another hash seed, makes its hash again)."""

    __slots__ = ("_changes", "_hash", "_nameless", "_reads")
    _hash: int


@dataclass(frozen=True, slots=True)
class ActionModel(_Kept):
    """Preconditions and effects of a task over its parameters (variables start with "?").

    `extra` are variables bound by the preconditions but absent from the command, such as
    the room in which put-down(o) leaves o."""

    name: str
    params: tuple[Param, ...]
    pre: tuple[Literal, ...] = ()
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()
    conditional: tuple[ConditionalEffect, ...] = ()
    extra: tuple[Param, ...] = ()
    cost: int = 1  # what a plan pays for the step: a learned task costs its subtasks

    def _once(self, slot: str, make: Callable[[ActionModel], _T]) -> _T:
        try:
            found: _T = getattr(self, slot)
            return found
        except AttributeError:
            made = make(self)
            object.__setattr__(self, slot, made)
            return made

    def __hash__(self) -> int:
        """The hash a frozen dataclass makes of its fields, made once: models are hashed
        each time kept groundings and the library's choices are looked up, and hashing one
        goes down through all its literals and atoms."""
        try:
            return self._hash
        except AttributeError:
            return self._once("_hash", lambda m: hash(tuple(getattr(m, f) for f in _FIELDS)))

    def nameless(self) -> ActionModel:
        """The model under the empty name: of models that differ only in their names
        (learned tasks that do the same thing), a search keeps the first."""
        return self._once("_nameless", lambda m: replace(m, name="") if m.name else m)

    def changes(self) -> frozenset[str]:
        """The predicates the model adds or deletes, in its conditional effects too."""
        return self._once("_changes", _changes)

    def reads(self) -> frozenset[str]:
        """The predicates grounding matches against the state: the types of its parameters,
        its preconditions and the conditions of its conditional effects."""
        return self._once("_reads", _reads)

    @property
    def signature(self) -> tuple[str, tuple[tuple[str, str], ...]]:
        return self.name, tuple((p.role, p.kind) for p in self.params)

    @property
    def has_effects(self) -> bool:
        return bool(self.add or self.delete or self.conditional)

    def without_effects(self) -> ActionModel:
        """The model minus what the task changes: the agent still knows when it can act."""
        return replace(self, add=(), delete=(), conditional=())

    def binding_for(self, call: TaskCall) -> dict[str, str] | None:
        """The parameter binding a call gives, or None if the call does not fit."""
        if call.signature != self.signature:
            return None
        return {p.var: a.value for p, a in zip(self.params, call.args, strict=True)}

    def call(self, binding: Mapping[str, str]) -> TaskCall:
        return TaskCall(self.name, tuple(Arg(p.role, binding[p.var], p.kind) for p in self.params))


_FIELDS = tuple(f.name for f in fields(ActionModel))  # what its hash is made of, in order


def _changes(m: ActionModel) -> frozenset[str]:
    effects = (*m.add, *m.delete, *(a for e in m.conditional for a in (*e.add, *e.delete)))
    return frozenset(a.pred for a in effects)


def _reads(m: ActionModel) -> frozenset[str]:
    types = (t for p in (*m.params, *m.extra) for t in p.types)
    when = (lit for eff in m.conditional for lit in eff.when)
    return frozenset((*types, *(lit.atom.pred for lit in (*m.pre, *when))))


@dataclass(frozen=True, slots=True)
class Step:
    """A ground action: a call with its ground preconditions and effects."""

    call: TaskCall
    pre: tuple[Literal, ...]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    conditional: tuple[tuple[tuple[Literal, ...], frozenset[Atom], frozenset[Atom]], ...] = ()
    cost: int = 1

    def applicable(self, state: State) -> bool:
        return all(lit.holds(state) for lit in self.pre)

    def effects_in(
        self, state: State
    ) -> tuple[frozenset[Atom], frozenset[Atom], tuple[Literal, ...]]:
        """The adds and deletes that happen when applied in `state`, and the conditions of the
        conditional effects that fired (they matter to an explanation)."""
        add, delete = set(self.add), set(self.delete)
        used: list[Literal] = []
        for when, c_add, c_del in self.conditional:
            if all(lit.holds(state) for lit in when):
                add |= c_add
                delete |= c_del
                used.extend(when)
        return frozenset(add), frozenset(delete), tuple(used)

    def apply(self, state: State) -> State:
        add, delete, _ = self.effects_in(state)
        return after(state, delete, add)

    def changes(self, state: State) -> bool:
        """Whether `apply(state) != state`, without making the state after (the beliefs of
        a large world are 32,000 atoms, copied and compared for each rule a decision tried)."""
        add, delete, _ = self.effects_in(state)
        return changed_by(state, delete, add)


def ground(model: ActionModel, binding: Mapping[str, str], state: State | StateIndex) -> Step:
    """The step for one full binding; conditional effects are expanded over the state."""
    conditional = []
    if model.conditional:  # the index costs a pass over the state: build it only if needed
        index = index_of(state)
    for eff in model.conditional:
        for b in match([lit.substitute(binding) for lit in eff.when], index):
            full = {**binding, **b}
            conditional.append(
                (
                    tuple(lit.substitute(full) for lit in eff.when),
                    frozenset(a.substitute(full) for a in eff.add),
                    frozenset(a.substitute(full) for a in eff.delete),
                )
            )
    return Step(
        call=model.call(binding),
        pre=tuple(lit.substitute(binding) for lit in model.pre),
        add=frozenset(a.substitute(binding) for a in model.add),
        delete=frozenset(a.substitute(binding) for a in model.delete),
        conditional=tuple(conditional),
        cost=model.cost,
    )


TEXT = "text"  # texts a search may use: `text(t)` in its start state


def type_literals(params: Sequence[Param]) -> list[Literal]:
    """Single-type parameters as literals to match; multi-type ones are checked apart."""
    return [Literal(Atom(p.types[0], (p.var,))) for p in params if len(p.types) == 1]


def _typed(params: Sequence[Param], binding: Mapping[str, str], state: StateIndex) -> bool:
    return all(
        any(Atom(t, (binding[p.var],)) in state.state for t in p.types)
        for p in params
        if len(p.types) > 1
    )


def bindings(
    model: ActionModel,
    state: State | StateIndex,
    relaxed: bool = False,
    using: Mapping[str, Sequence[Atom]] | None = None,
) -> Iterator[dict[str, str]]:
    """Every binding of the model's variables under which its types and preconditions hold
    (with `relaxed`, its positive preconditions only: what a relaxed search may reach).

    With `using` (atoms of the state by predicate), only the bindings that need one of those
    atoms, possibly more than once, and possibly others (all of them when a type or text
    that is not matched as a literal is among them): a fixpoint that grounds again after
    the state grew finds only what the new atoms allow (semi-naive evaluation)."""
    index = index_of(state)
    params = (*model.params, *model.extra)
    pre = [lit for lit in model.pre if lit.positive or not relaxed]
    literals = [*type_literals(params), *pre]
    bound_by_literals = {v for lit in literals if lit.positive for v in lit.atom.variables}
    seeds: list[dict[str, str]] = [{}]
    apart: set[str] = set()  # predicates read other than by matching a literal
    for p in params:
        if len(p.types) > 1:
            apart.update(p.types)
        if p.kind == "text" and p.var not in bound_by_literals:
            # A text is any of those the state holds as texts (`text(t)`: what the task at
            # hand was given to say), for a search that chooses what to say.
            apart.add(TEXT)
            seeds = [
                {**seed, p.var: a.args[0]}
                for seed in seeds
                for a in index.candidates(Atom(TEXT, ("?",)))
            ]
            continue
        if p.var in bound_by_literals or p.kind != "entity":
            continue
        if not p.types:
            return  # nothing says what the variable may be: the model cannot be grounded
        apart.update(p.types)
        seeds = [
            {**seed, p.var: a.args[0]}
            for seed in seeds
            for t in p.types
            for a in index.candidates(Atom(t, ("?",)))
        ]
    if using is not None and apart.isdisjoint(using):
        yield from _bindings_using(literals, params, seeds, index, using)
        return
    for seed in seeds:
        for b in _matched(literals, index, seed):
            if len(b) == len(params) and _typed(params, b, index):
                yield b


def _matched(
    literals: Sequence[Literal], index: StateIndex, binding: dict[str, str]
) -> Iterator[dict[str, str]]:
    """`match`, with a join of its own for positive literals (what relaxed grounding
    matches): the same bindings, found with fewer candidates tried."""
    if all(lit.positive for lit in literals):
        return _join([lit.atom for lit in literals], index, binding)
    return match(literals, index, binding)


def _join(
    atoms: list[Atom], index: StateIndex, binding: dict[str, str]
) -> Iterator[dict[str, str]]:
    """Every extension of `binding` under which all the atoms hold: the atoms ground under
    it are tested first, then the one of the fewest candidates is matched (`match` takes
    them in a fixed order, the relations first: near(self, ?d) before receptacle(?d))."""
    open_: list[Atom] = []
    for a in atoms:
        if any(x == WILDCARD or (x not in binding and is_variable(x)) for x in a.args):
            open_.append(a)
        elif a.substitute(binding) not in index.state:
            return
    if not open_:
        yield binding
        return
    chosen = min(open_, key=lambda a: len(index.candidates(a)))
    rest = [a for a in open_ if a is not chosen]
    for ground in index.candidates(chosen):
        extended = unify(chosen, ground, binding)
        if extended is not None:
            yield from _join(rest, index, extended)


def _bindings_using(
    literals: list[Literal],
    params: Sequence[Param],
    seeds: list[dict[str, str]],
    index: StateIndex,
    using: Mapping[str, Sequence[Atom]],
) -> Iterator[dict[str, str]]:
    """The bindings under which some positive literal is matched by an atom of `using`:
    that literal is matched against those atoms alone, the others against the state."""
    for i, lit in enumerate(literals):
        if not lit.positive or lit.atom.pred not in using:
            continue
        rest = literals[:i] + literals[i + 1 :]
        for seed in seeds:
            for atom in using[lit.atom.pred]:
                start = unify(lit.atom, atom, seed)
                if start is None:
                    continue
                for b in _matched(rest, index, start):
                    if len(b) == len(params) and _typed(params, b, index):
                        yield b


# -- reading models from data (a domain's models.toml) ------------------------------------


def _literals(raw: object, where: str, variables: set[str]) -> tuple[Literal, ...]:
    if not isinstance(raw, list) or not all(isinstance(x, str) for x in raw):
        raise ModelError(f'{where}: expected a list of atoms such as "visible(?o)"')
    out = []
    for text in raw:
        try:
            lit = parse_literal(text)
        except ValueError as e:
            raise ModelError(f"{where}: {e}") from None
        unknown = [v for v in lit.atom.variables if v not in variables]
        if unknown:
            raise ModelError(f"{where}: '{text}' uses {unknown[0]}, which is not a parameter")
        out.append(lit)
    return tuple(out)


def _atoms(raw: object, where: str, variables: set[str]) -> tuple[Atom, ...]:
    lits = _literals(raw, where, variables)
    if not all(lit.positive for lit in lits):
        raise ModelError(f"{where}: effects are plain atoms; use 'delete' to remove one")
    return tuple(lit.atom for lit in lits)


def _params(raw: object, where: str) -> tuple[Param, ...]:
    if not isinstance(raw, list):
        raise ModelError(f"{where}: expected a list of parameters")
    out = []
    for item in raw:
        if not isinstance(item, dict) or not isinstance(item.get("var"), str):
            raise ModelError(f"{where}: each parameter is a table with at least 'var'")
        types = item.get("type", [])
        types = [types] if isinstance(types, str) else types
        out.append(
            Param(
                var=item["var"],
                role=str(item.get("role", "")),
                kind=str(item.get("kind", "entity")),
                types=tuple(types),
            )
        )
    return tuple(out)


def model_from_data(name: str, data: Mapping[str, Any]) -> ActionModel:
    """One primitive's model from its table in models.toml (see docs/domains.md)."""
    where = f"model '{name}'"
    params = _params(data.get("params", []), where)
    extra = _params(data.get("extra", []), where)
    variables = {p.var for p in (*params, *extra)}
    conditional = []
    for i, eff in enumerate(data.get("when", [])):
        w = f"{where} conditional effect {i + 1}"
        forall = tuple(eff.get("forall", []))
        scope = variables | set(forall)
        conditional.append(
            ConditionalEffect(
                forall=forall,
                when=_literals(eff.get("if", []), w, scope),
                add=_atoms(eff.get("add", []), w, scope),
                delete=_atoms(eff.get("delete", []), w, scope),
            )
        )
    return ActionModel(
        name=str(data.get("task", name)),
        params=params,
        pre=_literals(data.get("pre", []), where, variables),
        add=_atoms(data.get("add", []), where, variables),
        delete=_atoms(data.get("delete", []), where, variables),
        conditional=tuple(conditional),
        extra=extra,
    )
