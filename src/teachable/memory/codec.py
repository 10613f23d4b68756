"""JSON forms of the values kept in memory. Plain text forms are used where the value has
one (atoms, literals), so that the database stays readable with the sqlite3 shell."""

from __future__ import annotations

import bisect
import json
from collections.abc import Iterable
from dataclasses import replace
from datetime import UTC, datetime
from typing import Any

from teachable.tasks.editing import Version
from teachable.tasks.graph import numbered
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import NEXT, TCN, Condition, Slot, Subgoal
from teachable.world.atoms import Atom, Literal, parse_literal
from teachable.world.calls import Arg, TaskCall
from teachable.world.layered import ByIdentity, Layered, changes

JSON = dict[str, Any]


def dump(data: object) -> str:
    """The text a value is kept as: JSON, keys sorted, readable in the sqlite3 shell."""
    return json.dumps(data, sort_keys=True, ensure_ascii=False)


def now() -> str:
    """When something is kept or changed, to the second, in UTC."""
    return datetime.now(UTC).isoformat(timespec="seconds")


def literals_out(lits: Iterable[Literal]) -> list[str]:
    return [str(lit) for lit in lits]


def literals_in(data: Iterable[str]) -> tuple[Literal, ...]:
    return tuple(parse_literal(t) for t in data)


def state_out(state: Iterable[Atom]) -> list[str]:
    """The atoms' texts, sorted. Of a layered state, the texts of its base are written once
    per base and sorted with the few of its own (a world of 10,000 things has 32,000 static
    facts, and each episode kept whole wrote every one of them again)."""
    if isinstance(state, Layered):
        return sorted([*_texts_of(state.base), *(str(a) for a in state.extra)])
    return sorted(str(a) for a in state)


def state_text(state: Iterable[Atom]) -> str:
    """`dump(state_out(state))`: of a layered state, from the JSON forms of its base's
    texts, kept once per base, with the few of its own put in their places (an episode kept
    whole in a world of 10,000 things wrote 32,000 texts in JSON each time, 4 ms)."""
    if not isinstance(state, Layered):
        return dump(state_out(state))
    texts, written = _texts_of(state.base), _written_of(state.base)
    pieces: list[str] = []
    at = 0
    for text in sorted(str(a) for a in state.extra):
        i = bisect.bisect_right(texts, text, at)
        pieces += written[at:i]
        pieces.append(json.dumps(text, ensure_ascii=False))
        at = i
    pieces += written[at:]
    return "[" + ", ".join(pieces) + "]"  # as json.dumps writes a list


def _sorted_texts(base: frozenset[Atom]) -> list[str]:
    return sorted(str(a) for a in base)


def _written(base: frozenset[Atom]) -> list[str]:
    return [json.dumps(t, ensure_ascii=False) for t in _texts_of(base)]


_texts_of: ByIdentity[frozenset[Atom], list[str]] = ByIdentity(_sorted_texts, size=1)
_written_of: ByIdentity[frozenset[Atom], list[str]] = ByIdentity(_written, size=1)  # in JSON


def state_in(data: Iterable[str]) -> frozenset[Atom]:
    return frozenset(parse_literal(t).atom for t in data)


def change_out(before: frozenset[Atom], after: frozenset[Atom]) -> JSON:
    """A state as what changed since the state before it: the atoms added and removed."""
    added, removed = changes(before, after)  # of the small parts, when both are layered
    return {"added": state_out(added), "removed": state_out(removed)}


def state_after(before: frozenset[Atom], data: Any) -> frozenset[Atom]:
    """A state kept whole (a list, as every memory before version 7 keeps them) or as what
    changed since `before` (`change_out`)."""
    if isinstance(data, dict):
        return (before - state_in(data["removed"])) | state_in(data["added"])
    return state_in(data)


def call_out(call: TaskCall) -> JSON:
    return {"name": call.name, "args": [[a.role, a.value, a.kind] for a in call.args]}


def call_in(data: JSON) -> TaskCall:
    return TaskCall(data["name"], tuple(Arg(r, v, k) for r, v, k in data["args"]))


def condition_out(c: Condition) -> JSON:
    out: JSON = {
        "literals": literals_out(c.literals),
        "negated": c.negated,
        "times": c.times,
        "each": c.each,
    }
    if c.equals:
        out["equals"] = [list(pair) for pair in c.equals]
    if c.clock >= 0:
        out["clock"] = c.clock
    if c.after:
        out["after"] = c.after
    if c.wait:
        out["wait"] = True
    return out


def condition_in(data: JSON) -> Condition:
    equals = tuple((str(var), str(value)) for var, value in data.get("equals", []))
    return Condition(
        literals_in(data["literals"]),
        bool(data["negated"]),
        int(data["times"]),
        bool(data["each"]),
        equals,
        int(data.get("clock", -1)),
        int(data.get("after", 0)),
        bool(data.get("wait", False)),
    )


def subgoal_out(sg: Subgoal) -> JSON:
    """A node of the goal graph; its edges only where they are not the plain next one."""
    out: JSON = (
        {"perform": call_out(sg.perform), "expect": literals_out(sg.expect)}
        if sg.perform is not None
        else {"atoms": literals_out(sg.atoms)}
    )
    out["id"] = sg.id
    if sg.when is not None:
        out["when"] = condition_out(sg.when)
    if sg.otherwise != NEXT:
        out["otherwise"] = sg.otherwise
    if sg.goto != NEXT:
        out["goto"] = sg.goto
    if sg.serves:
        out["serves"] = sg.serves
    if sg.keep:
        out["keep"] = True
    return out


def subgoal_in(data: JSON) -> Subgoal:
    node = Subgoal(
        id=int(data.get("id", 0)),
        when=condition_in(data["when"]) if "when" in data else None,
        otherwise=int(data.get("otherwise", NEXT)),
        goto=int(data.get("goto", NEXT)),
        serves=int(data.get("serves", 0)),
        keep=bool(data.get("keep", False)),
    )
    if "perform" in data:
        return replace(node, perform=call_in(data["perform"]), expect=literals_in(data["expect"]))
    return replace(node, atoms=literals_in(data["atoms"]))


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
        subgoals=numbered([subgoal_in(sg) for sg in data["subgoals"]]),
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


def version_out(v: Version) -> JSON:
    """What memory held of a task at one time (an edit's before or after), as JSON."""
    return {
        "tcns": [tcn_out(t) for t in v.tcns],
        "policy": [policy_out(r) for r in v.policy],
        "proposals": [proposal_out(r) for r in v.proposals],
        "synonyms": [list(pair) for pair in v.synonyms],
    }


def version_in(data: JSON) -> Version:
    return Version(
        tuple(tcn_in(t) for t in data["tcns"]),
        tuple(policy_in(r) for r in data["policy"]),
        tuple(proposal_in(r) for r in data["proposals"]),
        tuple((str(w), str(t)) for w, t in data["synonyms"]),
    )
