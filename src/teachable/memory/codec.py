"""JSON forms of the values kept in memory. Plain text forms are used where the value has
one (atoms, literals), so that the database stays readable with the sqlite3 shell."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN, Slot, Subgoal
from teachable.world.atoms import Atom, Literal, parse_literal
from teachable.world.calls import Arg, TaskCall

JSON = dict[str, Any]


def literals_out(lits: Iterable[Literal]) -> list[str]:
    return [str(lit) for lit in lits]


def literals_in(data: Iterable[str]) -> tuple[Literal, ...]:
    return tuple(parse_literal(t) for t in data)


def state_out(state: Iterable[Atom]) -> list[str]:
    return sorted(str(a) for a in state)


def state_in(data: Iterable[str]) -> frozenset[Atom]:
    return frozenset(parse_literal(t).atom for t in data)


def call_out(call: TaskCall) -> JSON:
    return {"name": call.name, "args": [[a.role, a.value, a.kind] for a in call.args]}


def call_in(data: JSON) -> TaskCall:
    return TaskCall(data["name"], tuple(Arg(r, v, k) for r, v, k in data["args"]))


def subgoal_out(sg: Subgoal) -> JSON:
    if sg.perform is not None:
        return {"perform": call_out(sg.perform), "expect": literals_out(sg.expect)}
    return {"atoms": literals_out(sg.atoms)}


def subgoal_in(data: JSON) -> Subgoal:
    if "perform" in data:
        return Subgoal(perform=call_in(data["perform"]), expect=literals_in(data["expect"]))
    return Subgoal(atoms=literals_in(data["atoms"]))


def tcn_out(tcn: TCN) -> JSON:
    return {
        "name": tcn.name,
        "domain": tcn.domain,
        "slots": [
            {
                "var": s.var,
                "kind": s.kind,
                "role": s.role,
                "explicit": s.explicit,
                "description": list(s.description),
                "concept": s.concept,
            }
            for s in tcn.slots
        ],
        "goal": None if tcn.goal is None else literals_out(tcn.goal),
        "subgoals": [subgoal_out(sg) for sg in tcn.subgoals],
        "subtasks": [call_out(c) for c in tcn.subtasks],
        "preconditions": None if tcn.preconditions is None else literals_out(tcn.preconditions),
    }


def tcn_in(data: JSON) -> TCN:
    return TCN(
        name=data["name"],
        domain=data["domain"],
        slots=tuple(
            Slot(
                s["var"], s["kind"], s["role"], s["explicit"], tuple(s["description"]), s["concept"]
            )
            for s in data["slots"]
        ),
        goal=None if data["goal"] is None else literals_in(data["goal"]),
        subgoals=tuple(subgoal_in(sg) for sg in data["subgoals"]),
        subtasks=tuple(call_in(c) for c in data["subtasks"]),
        preconditions=None if data["preconditions"] is None else literals_in(data["preconditions"]),
    )


def policy_out(rule: PolicyRule) -> JSON:
    return {
        "task": rule.task,
        "subgoal": rule.subgoal,
        "conditions": literals_out(rule.conditions),
        "action": call_out(rule.action),
        "distance": rule.distance,
        "procedural_subgoal": rule.procedural_subgoal,
    }


def policy_in(data: JSON) -> PolicyRule:
    return PolicyRule(
        task=data["task"],
        subgoal=data["subgoal"],
        conditions=literals_in(data["conditions"]),
        action=call_in(data["action"]),
        distance=int(data["distance"]),
        procedural_subgoal=bool(data["procedural_subgoal"]),
    )


def proposal_out(rule: ProposalRule) -> JSON:
    return {
        "task": rule.task,
        "conditions": literals_out(rule.conditions),
        "action": call_out(rule.action),
    }


def proposal_in(data: JSON) -> ProposalRule:
    return ProposalRule(data["task"], literals_in(data["conditions"]), call_in(data["action"]))
