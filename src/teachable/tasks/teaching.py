"""Building a TCN from what the instructor says: the task structure from the command, the
goal from "The goal is that ...", and the goal elaboration that binds the slots again for
any new arguments."""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

from teachable.reasoning.match import facts, match
from teachable.tasks.tcn import TCN, Slot, Subgoal
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import TaskCall
from teachable.world.entities import SELF


def new_tcn(call: TaskCall, domain: str) -> tuple[TCN, dict[str, str]]:
    """A TCN with one explicit slot per argument of the command, and the binding."""
    slots = tuple(
        Slot(
            var=f"?arg{i}",
            kind=a.kind,
            role=a.role,
            explicit=True,
            concept=a.value if a.kind == "concept" else "",
        )
        for i, a in enumerate(call.args, start=1)
    )
    return TCN(call.name, domain, slots), {
        s.var: a.value for s, a in zip(slots, call.args, strict=True)
    }


def description(
    entity: str, words: Sequence[str], static: State, categories: Sequence[str] = ()
) -> tuple[str, ...]:
    """The words that described an implicit parameter, as predicates true of it:
    "the garbage" -> (garbage,); "the green mug" -> (green, mug). A thing named by another
    of its names ("the trash") is described by its categories (garbage)."""
    words = list(words)
    candidates = [*words, "-".join(words)]
    found = tuple(dict.fromkeys(w for w in candidates if Atom(w, (entity,)) in static))
    if found or not words:
        return found
    return tuple(c for c in categories if Atom(c, (entity,)) in static)


def add_goal(
    tcn: TCN,
    binding: Mapping[str, str],
    goal: tuple[Literal, ...],
    phrases: Mapping[str, Sequence[str]],
    static: State,
    categories: Mapping[str, Sequence[str]] | None = None,
) -> tuple[TCN, dict[str, str]]:
    """The whole goal over slots. A goal said again replaces the one before, slots and all."""
    explicit = replace(tcn, slots=tcn.explicit_slots)
    kept = {s.var: binding[s.var] for s in tcn.explicit_slots}
    kept |= {v: e for v, e in binding.items() if is_held(v)}  # "the starting location"
    taught, out, general = goal_over_slots(explicit, kept, goal, phrases, static, categories)
    return taught.with_goal(general, taught.implicit_slots), out


def goal_over_slots(
    tcn: TCN,
    binding: Mapping[str, str],
    goal: tuple[Literal, ...],
    phrases: Mapping[str, Sequence[str]],
    static: State,
    categories: Mapping[str, Sequence[str]] | None = None,
) -> tuple[TCN, dict[str, str], tuple[Literal, ...]]:
    """A goal over slots (and the variables of a condition, in `binding` too): the TCN with
    any new implicit slots, the binding of every slot, and the goal. Parameters that are
    arguments of the command are explicit; the others become implicit slots described by
    the words that named them, or stay constants when no such words describe them (a room
    named by its name)."""
    out = dict(binding)
    back: dict[str, str] = {}
    for var, value in binding.items():
        back.setdefault(value, var)
    slots = list(tcn.slots)
    n = len(slots)
    for lit in goal:
        for e in lit.atom.args:
            if e in back or e == SELF:
                continue
            desc = description(e, phrases.get(e, ()), static, (categories or {}).get(e, ()))
            if desc:
                n += 1
                slot = Slot(var=f"?arg{n}", explicit=False, description=desc)
                slots.append(slot)
                back[e] = slot.var
                out[slot.var] = e
    general = tuple(lit.substitute(back) for lit in goal)
    return replace(tcn, slots=tuple(slots)), out, general


@dataclass(frozen=True, slots=True)
class Unbound:
    """No entity fits an implicit slot's description."""

    slot: Slot


def elaborate(tcn: TCN, call: TaskCall, beliefs: State) -> dict[str, str] | Unbound:
    """The binding of every slot for a call: explicit slots from the arguments, implicit
    ones by matching their descriptions against the beliefs, all together. Where several
    things fit, a choice under which the goal already holds wins, then one with more of
    its things in view."""
    binding = {s.var: a.value for s, a in zip(tcn.explicit_slots, call.args, strict=True)}
    implicit = tcn.implicit_slots
    if not implicit:
        return binding
    for slot in implicit:  # say which slot fits nothing, when one does
        if next(match(slot.description_literals(), beliefs, binding), None) is None:
            return Unbound(slot)
    described = [lit for slot in implicit for lit in slot.description_literals()]
    choices = list(itertools.islice(match(described, beliefs, binding), MAX_CHOICES))
    if not choices:
        return Unbound(implicit[0])
    visible = {a.args[0] for a in facts(beliefs, "visible")}
    goal = tcn.goal or ()

    def rank(choice: dict[str, str]) -> tuple[bool, int, list[str]]:
        satisfied = bool(goal) and all(lit.substitute(choice).holds(beliefs) for lit in goal)
        unseen = sum(1 for s in implicit if choice[s.var] not in visible)
        return (not satisfied, unseen, [choice[s.var] for s in implicit])

    return min(choices, key=rank)


MAX_CHOICES = 1000  # bindings of the implicit slots considered


def variant(tcns: Iterable[TCN], call: TaskCall, relations: Mapping[str, str]) -> TCN | None:
    """A learned task the call names in another form: with other prepositions that name
    relations ("Move the fork into the drawer." after "Move the fork onto the table.": the
    relation of its goal comes from the preposition, a predicate slot), or without an
    argument its goal does without ("Fetch a stapler." after "Fetch a stapler from the copy
    room.": an optional slot). The task for this call, its goal reused and its way of
    reaching it left to search and learning; None when no learned task fits."""
    for tcn in tcns:
        if tcn.name == call.name and (tcn.goal or any(n.atoms for n in tcn.subgoals)):
            derived = _fitted(tcn, call, relations)
            if derived is not None:
                return derived
    return None


def _fitted(tcn: TCN, call: TaskCall, relations: Mapping[str, str]) -> TCN | None:
    free = list(tcn.explicit_slots)
    kept: list[Slot] = []
    renamed: dict[tuple[str, str], str] = {}  # (relation, slot) -> the relation it becomes
    for arg in call.args:  # a slot of the same role first, else the next of the same kind
        same = [s for s in free if s.kind == arg.kind and s.role == arg.role]
        kind = [s for s in free if s.kind == arg.kind and relations.get(s.role)]
        if not (same or kind):
            return None
        slot = (same or kind)[0]
        free = free[free.index(slot) + 1 :] if not same else [s for s in free if s != slot]
        if slot.role != arg.role:
            old, new = relations.get(slot.role), relations.get(arg.role)
            if old is None or new is None or (slot.kind == "concept" and slot.concept != arg.value):
                return None
            renamed[(old, slot.var)] = new
        kept.append(replace(slot, role=arg.role))
    dropped = {s.var for s in tcn.explicit_slots} - {s.var for s in kept}
    goals = [lit for n in tcn.current_subgoals() for lit in n.atoms]
    if (not renamed and not dropped) or any(v in dropped for lit in goals for v in lit.atom.args):
        return None

    def moved(lit: Literal) -> Literal:
        for (old, var), new in renamed.items():
            if lit.atom.pred == old and var in lit.atom.args:
                return Literal(Atom(new, lit.atom.args), lit.positive)
        return lit

    def node(n: Subgoal) -> Subgoal:
        when = n.when and replace(n.when, literals=tuple(moved(x) for x in n.when.literals))
        return replace(n, atoms=tuple(moved(x) for x in n.atoms), when=when)

    # The goals are kept (over the new relation); the steps of a procedure that served them
    # are left to search and learning, but for the nodes of the graph itself.
    nodes = tuple(node(n) for n in tcn.subgoals if not n.serves and (n.atoms or n.when))
    return TCN(
        tcn.name,
        tcn.domain,
        (*kept, *tcn.implicit_slots),
        goal=tuple(moved(lit) for lit in tcn.goal) if tcn.goal else None,
        subgoals=() if tcn.goal and len(nodes) <= 1 and not any(n.when for n in nodes) else nodes,
    )


def is_held(var: str) -> bool:
    """Whether a variable of a run's binding holds a value the task remembered or was told
    (`?starting-location`, `?answer`), not a slot (`?arg1`) or a condition's (`?c1`)."""
    return re.fullmatch(r"\?(arg|c)\d+", var) is None
