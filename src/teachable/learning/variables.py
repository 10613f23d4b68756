"""Variabilization: entities replaced by the slots they fill.

In a TCN's subtasks and subgoals, an entity that fills no slot stays a constant (the tour
goes to the main office, whatever tour it is). In a policy rule it becomes a variable of
the rule, described by what kind of thing it is (`block(?x1)`), so that the rule applies to
any such thing: "pick up what sits on the block to stack" rather than "pick up the yellow
block"."""

from __future__ import annotations

from collections import Counter
from collections.abc import Collection, Iterable, Mapping
from dataclasses import replace

from teachable.tasks.rules import ProposalRule
from teachable.tasks.tcn import Condition
from teachable.world.atoms import Atom, Literal
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import SELF, World


def inverse(binding: Mapping[str, str]) -> dict[str, str]:
    """entity -> slot, the first slot winning when one entity fills two; the robot itself
    is never a slot's value."""
    out: dict[str, str] = {}
    for var, value in binding.items():
        if value != SELF:
            out.setdefault(value, var)
    return out


def general_call(
    call: TaskCall, binding: Mapping[str, str], kinds: Mapping[str, str] | None = None
) -> TaskCall:
    """A subtask over slots: an argument that fills a slot (a value of the slot's kind,
    given by `kinds`: slot -> kind) becomes that slot; anything else (main-office, a text to
    say) stays a constant."""
    back = inverse(binding)

    def general(a: Arg) -> Arg:
        var = back.get(a.value)
        if var is None or (kinds is not None and kinds.get(var, a.kind) != a.kind):
            return a
        return Arg(a.role, var, a.kind)

    return TaskCall(call.name, tuple(general(a) for a in call.args))


def general_literals(
    literals: Iterable[Literal], binding: Mapping[str, str]
) -> tuple[Literal, ...]:
    back = inverse(binding)
    return tuple(sorted({lit.substitute(back) for lit in literals}))


def general_rule(
    conditions: Iterable[Literal],
    action: TaskCall,
    binding: Mapping[str, str],
    kinds: Mapping[str, tuple[str, ...]],
    slot_kinds: Mapping[str, str] | None = None,
    constants: Collection[str] = (),
) -> tuple[tuple[Literal, ...], TaskCall]:
    """A rule's conditions and action over slots and rule variables (`?x1`, ...): every
    entity that fills no slot becomes a variable, with what kind of thing it is (`kinds`:
    entity -> its kind and categories, such as ("object", "block")) as conditions, but the
    `constants` the subgoal itself names (the garbage of "put the mug in the garbage"): a
    rule that approaches any object would not serve it."""
    conditions = tuple(conditions)
    mapping = inverse(binding)
    extra: set[Literal] = set()
    entities = [e for lit in conditions for e in lit.atom.args] + [
        a.value for a in action.args if a.kind == "entity"
    ]
    count = 0
    for e in entities:
        if e in mapping or e == SELF or e not in kinds or e in constants:
            continue
        count += 1
        var = mapping[e] = f"?x{count}"
        extra.update(Literal(Atom(p, (var,))) for p in kinds[e])
    general = {lit.substitute(mapping) for lit in conditions} | extra
    others = {e: v for e, v in mapping.items() if v.startswith("?x")}
    return tuple(sorted(general)), general_call(action, binding, slot_kinds).substitute(others)


def rule_kinds(world: World) -> dict[str, tuple[str, ...]]:
    """What kind of thing each entity is, to describe a rule variable it becomes: its kind
    (object, person, location) and the categories it shares with other things (block,
    room). A category no other thing has is a name (milk, kitchen): a rule that required it
    would serve that one thing only."""
    things = [e for e in world.entities.values() if e.kind != "robot"]
    count = Counter(c for e in things for c in set(e.categories))
    return {e.id: (e.kind, *(c for c in e.categories if count[c] > 1)) for e in things}


def proposal(
    task: str,
    required: Iterable[Literal] | None,
    call: TaskCall,
    binding: Mapping[str, str],
    kinds: Mapping[str, str],
) -> ProposalRule:
    """The rule that proposes an instructed subtask of `task`, under what its own model
    requires, over the slots."""
    return ProposalRule(
        task, general_literals(required or (), binding), general_call(call, binding, kinds)
    )


def general_condition(when: Condition | None, binding: Mapping[str, str]) -> Condition | None:
    """A condition over the task's slots: "if David is a person" -> person(?arg2)."""
    if when is None:
        return None
    return replace(when, literals=general_literals(when.literals, binding))
