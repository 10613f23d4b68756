"""Writing the PDDL texts: a domain and a problem from a state, a goal and action models.

`Writer` does the work of `teachable.pddl.export` (see there for the two profiles); the
`Export` it returns holds the texts and what `read_plan` needs to read a plan back."""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from teachable.errors import TooLarge
from teachable.reasoning.models import ActionModel, Param
from teachable.world.atoms import WILDCARD, Atom, Literal, State, is_variable

PROFILES = ("adl", "strips")
# Words PDDL gives a meaning to: an entity or predicate of that name gets a prefix.
_RESERVED = frozenset(
    {
        "and",
        "or",
        "not",
        "imply",
        "exists",
        "forall",
        "when",
        "either",
        "object",
        "number",
        "define",
        "domain",
        "problem",
        "increase",
        "total-cost",
    }
)


@dataclass(frozen=True, slots=True)
class ExportedAction:
    """A PDDL action and the teachable model it stands for: `fixed` are parameters the
    export grounded, `params` the variables of the PDDL parameters in order."""

    name: str
    model: ActionModel
    params: tuple[str, ...]
    fixed: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Export:
    domain: str
    problem: str
    profile: str
    actions: Mapping[str, ExportedAction]
    left_out: tuple[str, ...]  # the models the profile cannot express, with the reason
    entities: Mapping[str, str]  # PDDL name -> entity id


def _name(word: str) -> str:
    """A PDDL name for an id or predicate: PDDL's own words get a prefix."""
    return f"t-{word}" if word in _RESERVED or not word[:1].isalpha() else word


class Writer:
    """One export: `run()` writes the texts; `limit` bounds the literals in actions."""

    def __init__(
        self,
        state: State,
        goal: tuple[Literal, ...],
        models: tuple[ActionModel, ...],
        profile: str,
        name: str,
        limit: int | None = None,
    ) -> None:
        self.limit = limit
        self.size = 0
        self.state = state
        self.goal = goal
        self.profile = profile
        self.title = _name(name)
        self.left_out: list[str] = []
        self.models: list[ActionModel] = []
        for m in models:
            if not m.has_effects:
                continue
            if any(p.kind != "entity" for p in (*m.params, *m.extra)):
                self.left_out.append(f"{m.name}: a parameter is not an entity")
            elif profile == "strips" and m.conditional:
                self.left_out.append(f"{m.name}: conditional effects")
            else:
                self.models.append(m)
        self.unary: dict[str, set[str]] = defaultdict(set)
        for a in state:
            if len(a.args) == 1:
                self.unary[a.pred].add(a.args[0])
        atoms = [*state, *(lit.atom for lit in goal)]
        for m in self.models:
            atoms += _model_atoms(m)
        self.arity: dict[str, int] = {}
        for a in atoms:
            self.arity.setdefault(a.pred, len(a.args))
        self.objects = sorted(
            {x for a in atoms for x in a.args if not is_variable(x) and x != WILDCARD}
        )
        self.entity_names = {_name(o): o for o in self.objects}
        self.negated: dict[str, set[tuple[str, ...]]] = {}
        if profile == "strips":
            self.negated = self._complement_domains()
        self.actions: dict[str, ExportedAction] = {}
        self.counter = itertools.count(1)
        self.constants: set[str] = set()  # entities named inside actions: declared by the domain

    # -- complements (strips) ---------------------------------------------------------

    def _candidates(self, model: ActionModel | None, term: str) -> set[str]:
        """The constants a term can stand for: itself, its parameter's types, or anything."""
        if not is_variable(term):
            return {term} if term != WILDCARD else set(self.objects)
        if model is not None:
            for p in (*model.params, *model.extra):
                if p.var == term and p.types:
                    return set().union(*(self.unary[t] for t in p.types))
        return set(self.objects)

    def _complement_domains(self) -> dict[str, set[tuple[str, ...]]]:
        """For each predicate used negatively, every argument tuple a negative literal can
        test: its complement must be right on all of them."""
        out: dict[str, set[tuple[str, ...]]] = defaultdict(set)
        uses: list[tuple[ActionModel | None, Literal]] = [(None, lit) for lit in self.goal]
        for m in self.models:
            uses += [(m, lit) for lit in m.pre]
        for model, lit in uses:
            if lit.positive:
                continue
            domains = [sorted(self._candidates(model, t)) for t in lit.atom.args]
            out[lit.atom.pred].update(itertools.product(*domains))
        return dict(out)

    # -- the texts ----------------------------------------------------------------------

    def run(self) -> Export:
        actions = []
        for m in self.models:
            actions += self._actions(m)
        preds = [
            f"({_name(p)}{''.join(f' ?a{i}' for i in range(n))})" for p, n in self.arity.items()
        ]
        preds += [
            f"(not-{_name(p)}{''.join(f' ?a{i}' for i in range(self.arity[p]))})"
            for p in sorted(self.negated)
        ]
        reqs = (
            ":strips"
            if self.profile == "strips"
            else (
                ":strips :negative-preconditions :disjunctive-preconditions "
                ":existential-preconditions :conditional-effects"
            )
        )
        comment = "".join(f"\n  ; left out: {why}" for why in self.left_out)
        constants = sorted(self.constants)
        declared = f"  (:constants {' '.join(_name(c) for c in constants)})\n" if constants else ""
        domain = (
            f"(define (domain {self.title}){comment}\n  (:requirements {reqs})\n{declared}"
            f"  (:predicates {' '.join(preds)})\n" + "\n".join(actions) + ")\n"
        )
        objects = [o for o in self.objects if o not in self.constants]
        init = [_atom(a) for a in sorted(self.state)]
        for pred, tuples in sorted(self.negated.items()):
            init += [
                _atom(Atom(f"not-{pred}", t))
                for t in sorted(tuples)
                if Atom(pred, t) not in self.state
            ]
        goal = " ".join(self._literal(None, lit, {}) for lit in self.goal)
        problem = (
            f"(define (problem {self.title}-problem) (:domain {self.title})\n"
            f"  (:objects {' '.join(_name(o) for o in objects)})\n"
            f"  (:init {' '.join(init)})\n"
            f"  (:goal (and {goal})))\n"
        )
        entities = {_name(o): o for o in self.objects}
        return Export(
            domain, problem, self.profile, dict(self.actions), tuple(self.left_out), entities
        )

    def _actions(self, model: ActionModel) -> list[str]:
        """The PDDL actions for one model: one, or (strips) one per combination of types of
        multi-type parameters and per value of a parameter that must be grounded."""
        params = [p for p in (*model.params, *model.extra)]
        if self.profile == "adl":
            return [self._action(model, params, {}, {})]
        typings = [
            [(p, t) for t in p.types] if len(p.types) > 1 else [(p, p.types[0] if p.types else "")]
            for p in params
        ]
        grounded = self._must_ground(model)
        out = []
        for typing in itertools.product(*typings):
            chosen = {p.var: t for p, t in typing}
            values = [sorted(self._typed(v, chosen.get(v, ""))) for v in grounded]
            for combo in itertools.product(*values):
                fixed = dict(zip(grounded, combo, strict=True))
                out.append(self._action(model, params, chosen, fixed))
        return out

    def _typed(self, var: str, type_: str) -> set[str]:
        return set(self.unary[type_]) if type_ else set(self.objects)

    def _must_ground(self, model: ActionModel) -> list[str]:
        """Variables of atoms the model adds while a wildcard delete of the same predicate,
        whose complement is kept, covers them: STRIPS lets the add win over the delete, so the
        complement would come out wrong unless the value is known in the action."""
        out: list[str] = []
        for d in model.delete:
            if WILDCARD not in d.args or d.pred not in self.negated:
                continue
            for a in model.add:
                if a.pred == d.pred and _covers(d, a):
                    out += [v for v in a.variables if v not in out]
        return out

    def _action(
        self,
        model: ActionModel,
        params: list[Param],
        chosen: Mapping[str, str],
        fixed: Mapping[str, str],
    ) -> str:
        base = _name(model.name) + "".join(f"-{p.role}" for p in model.params if p.role)
        suffix = [t for v, t in chosen.items() if t and len(_param(params, v).types) > 1]
        suffix += list(fixed.values())
        name = "-".join([base, *suffix]) if suffix else base
        while name in self.actions:
            name = f"{base}-{next(self.counter)}"
        free = [p.var for p in params if p.var not in fixed]
        self.actions[name] = ExportedAction(name, model, tuple(free), dict(fixed))
        pre: list[str] = []
        for p in params:
            if p.var in fixed:
                continue
            types = [chosen[p.var]] if chosen.get(p.var) else list(p.types)
            if len(types) == 1:
                pre.append(f"({_name(types[0])} {_var(p.var)})")
            elif types:
                pre.append("(or " + " ".join(f"({_name(t)} {_var(p.var)})" for t in types) + ")")
        pre += [self._literal(model, lit, fixed) for lit in model.pre]
        effects = self._effects(model, fixed)
        self.size += len(pre) + len(effects)
        if self.limit is not None and self.size > self.limit:
            raise TooLarge(f"the {self.profile} export has more than {self.limit} literals")
        for text in (*pre, *effects):
            self.constants.update(_constants_in(text, self.entity_names))
        head = " ".join(_var(v) for v in free)
        return (
            f"  (:action {name}\n    :parameters ({head})\n"
            f"    :precondition (and {' '.join(pre)})\n"
            f"    :effect (and {' '.join(effects)}))"
        )

    def _literal(self, model: ActionModel | None, lit: Literal, fixed: Mapping[str, str]) -> str:
        a = lit.atom.substitute(fixed)
        wild = [f"?w{i}" for i, x in enumerate(a.args) if x == WILDCARD]
        if wild:
            names = iter(wild)
            a = Atom(a.pred, tuple(next(names) if x == WILDCARD else x for x in a.args))
        if lit.positive:
            text = _atom(a)
            return f"(exists ({' '.join(wild)}) {text})" if wild else text
        if self.profile == "strips":
            if wild:
                raise ValueError(f"'{lit}' cannot be written in STRIPS")
            return _atom(Atom(f"not-{a.pred}", a.args))
        inner = _atom(a)
        return f"(not (exists ({' '.join(wild)}) {inner}))" if wild else f"(not {inner})"

    def _effects(self, model: ActionModel, fixed: Mapping[str, str]) -> list[str]:
        out: list[str] = []
        added = [a.substitute(fixed) for a in model.add]
        for a in added:
            out.append(_atom(a))
            if a.pred in self.negated:
                out.append(f"(not {_atom(Atom(f'not-{a.pred}', a.args))})")
        for d in model.delete:
            out += self._delete(model, d.substitute(fixed), added)
        for eff in model.conditional:  # adl only: strips leaves such models out
            cond = " ".join(self._literal(model, lit, fixed) for lit in eff.when)
            body = [_atom(a.substitute(fixed)) for a in eff.add]
            for d in eff.delete:
                body += self._delete(model, d.substitute(fixed), [])
            text = f"(when (and {cond}) (and {' '.join(body)}))"
            if eff.forall:
                text = f"(forall ({' '.join(_var(v) for v in eff.forall)}) {text})"
            out.append(text)
        return out

    def _delete(self, model: ActionModel, d: Atom, added: Sequence[Atom]) -> list[str]:
        """A delete: plain, or with wildcards a universal effect (adl) or the constants that
        can stand there (strips), with the complement kept right."""
        if WILDCARD not in d.args:
            out = [f"(not {_atom(d)})"]
            if d.pred in self.negated:
                out.append(_atom(Atom(f"not-{d.pred}", d.args)))
            return out
        if self.profile == "adl":
            names = iter(f"?w{i}" for i in range(len(d.args)))
            a = Atom(d.pred, tuple(next(names) if x == WILDCARD else x for x in d.args))
            wild = [x for x, y in zip(a.args, d.args, strict=True) if y == WILDCARD]
            return [f"(forall ({' '.join(wild)}) (not {_atom(a)}))"]
        out = []
        for a in self._instances(model, d):
            out.append(f"(not {_atom(a)})")
            if d.pred in self.negated and not any(_same(a, x) for x in added):
                out.append(_atom(Atom(f"not-{d.pred}", a.args)))
        return out

    def _instances(self, model: ActionModel, d: Atom) -> list[Atom]:
        """The atoms a wildcard delete can remove: the wildcard over every constant found
        in that position of the predicate (in the state, the complement domain, or what any
        model adds there)."""
        positions: list[set[str]] = [set() for _ in d.args]
        for a in self.state:
            if a.pred == d.pred:
                for i, x in enumerate(a.args):
                    positions[i].add(x)
        for t in self.negated.get(d.pred, ()):
            for i, x in enumerate(t):
                positions[i].add(x)
        for m in self.models:
            for a in (*m.add, *(x for eff in m.conditional for x in eff.add)):
                if a.pred == d.pred:
                    for i, x in enumerate(a.args):
                        positions[i] |= self._candidates(m, x)
        choices = [sorted(positions[i]) if x == WILDCARD else [x] for i, x in enumerate(d.args)]
        return [Atom(d.pred, combo) for combo in itertools.product(*choices)]


def _model_atoms(m: ActionModel) -> list[Atom]:
    atoms = [lit.atom for lit in m.pre] + [*m.add, *m.delete]
    for eff in m.conditional:
        atoms += [lit.atom for lit in eff.when] + [*eff.add, *eff.delete]
    atoms += [Atom(t, ("?",)) for p in (*m.params, *m.extra) for t in p.types]
    return atoms


def _param(params: Sequence[Param], var: str) -> Param:
    return next(p for p in params if p.var == var)


def _covers(pattern: Atom, a: Atom) -> bool:
    return len(pattern.args) == len(a.args) and all(
        p in (WILDCARD, x) for p, x in zip(pattern.args, a.args, strict=True)
    )


def _same(a: Atom, b: Atom) -> bool:
    return a.pred == b.pred and a.args == b.args


def _constants_in(text: str, entities: Mapping[str, str]) -> set[str]:
    """The entities a piece of PDDL names (words that are not variables or predicates)."""
    words = text.replace("(", " ").replace(")", " ").split()
    return {entities[w] for w in words if w in entities}


def _var(v: str) -> str:
    return v if v.startswith("?") else f"?{v}"


def _atom(a: Atom) -> str:
    args = " ".join(x if is_variable(x) else _name(x) for x in a.args)
    return f"({_name(a.pred)}{' ' + args if args else ''})"
