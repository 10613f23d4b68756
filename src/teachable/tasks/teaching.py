"""Building a TCN from what the instructor says: the task structure from the command, the
goal from "The goal is that ...", and the goal elaboration that binds the slots again for
any new arguments."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from teachable.language.frames import NounPhrase
from teachable.reasoning.match import match
from teachable.tasks.tcn import TCN, Slot
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import TaskCall
from teachable.world.entities import SELF


def new_tcn(call: TaskCall, domain: str) -> tuple[TCN, dict[str, str]]:
    """A TCN with one explicit slot per argument of the command, and the binding."""
    slots = tuple(
        Slot(var=f"?arg{i}", kind=a.kind, role=a.role, explicit=True)
        for i, a in enumerate(call.args, start=1)
    )
    return TCN(call.name, domain, slots), {
        s.var: a.value for s, a in zip(slots, call.args, strict=True)
    }


def description(entity: str, phrase: NounPhrase | None, static: State) -> tuple[str, ...]:
    """The words that described an implicit parameter, as predicates true of it:
    "the garbage" -> (garbage,); "the green mug" -> (green, mug)."""
    if phrase is None:
        return ()
    words = list(phrase.words)
    candidates = [*words, "-".join(words)]
    return tuple(dict.fromkeys(w for w in candidates if Atom(w, (entity,)) in static))


def add_goal(
    tcn: TCN,
    binding: Mapping[str, str],
    goal: tuple[Literal, ...],
    phrases: Mapping[str, NounPhrase],
    static: State,
) -> tuple[TCN, dict[str, str]]:
    """The goal over slots. Parameters that are arguments of the command are explicit; the
    others become implicit slots described by the words that named them, or stay constants
    when no such words describe them (a room named by its name)."""
    explicit = tcn.explicit_slots
    out = {s.var: binding[s.var] for s in explicit}
    back = {out[s.var]: s.var for s in reversed(explicit) if s.kind == "entity"}
    implicit: list[Slot] = []  # a goal said again replaces the one before, slots and all
    n = len(explicit)
    for lit in goal:
        for e in lit.atom.args:
            if e in back or e == SELF:
                continue
            desc = description(e, phrases.get(e), static)
            if desc:
                n += 1
                slot = Slot(var=f"?arg{n}", explicit=False, description=desc)
                implicit.append(slot)
                back[e] = slot.var
                out[slot.var] = e
    general = tuple(lit.substitute(back) for lit in goal)
    return tcn.with_goal(general, tuple(implicit)), out


@dataclass(frozen=True, slots=True)
class Unbound:
    """No entity fits an implicit slot's description."""

    slot: Slot


def elaborate(tcn: TCN, call: TaskCall, beliefs: State) -> dict[str, str] | Unbound:
    """The binding of every slot for a call: explicit slots from the arguments, implicit
    ones by matching their descriptions against the beliefs. Where several things fit, one
    that already satisfies the goal wins, then one in view."""
    binding = {s.var: a.value for s, a in zip(tcn.explicit_slots, call.args, strict=True)}
    visible = {a.args[0] for a in beliefs if a.pred == "visible"}
    for slot in tcn.implicit_slots:
        options = sorted(
            {b[slot.var] for b in match(slot.description_literals(), beliefs, binding)}
        )
        if not options:
            return Unbound(slot)

        def rank(e: str, slot: Slot = slot) -> tuple[bool, bool, str]:
            trial = {**binding, slot.var: e}
            satisfied = tcn.goal is not None and all(
                lit.substitute(trial).holds(beliefs)
                for lit in tcn.goal
                if slot.var in lit.atom.args
            )
            return (not satisfied, e not in visible, e)

        binding[slot.var] = min(options, key=rank)
    return binding
