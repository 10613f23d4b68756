"""Retrospective policy learning (Algorithm 1 of the paper).

After a task, work backwards over the subtasks it executed (from episodic memory). For each,
simulate it from the state at its start and search for the subgoal it served; if that
works, regress the subtask and the plan to the conditions that mattered and keep a policy
rule over slots; if not (or there was no goal), put a procedural subgoal "perform this
subtask" in front of that subgoal. A pure function: memory is read and written by the
caller."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from teachable.learning.variables import general_call, general_literals, general_rule
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.limits import NODE_LIMIT
from teachable.reasoning.models import Step
from teachable.reasoning.regression import explain
from teachable.reasoning.search import search
from teachable.tasks.episode import Episode, EpisodeStep
from teachable.tasks.graph import insert_before, new_id, numbered
from teachable.tasks.rules import PolicyRule
from teachable.tasks.tcn import TCN, Subgoal
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall
from teachable.world.entities import SELF


@dataclass(frozen=True, slots=True)
class Learned:
    tcn: TCN
    policy: tuple[PolicyRule, ...]


def subgoal_target(
    subgoal: Subgoal, binding: Mapping[str, str], models: ModelLibrary
) -> tuple[Literal, ...]:
    """What a subgoal asks of the state: its predicates, or for a procedural subgoal the
    preconditions of its subtask (once they hold, the subtask can be performed)."""
    if subgoal.perform is None:
        return tuple(lit.substitute(binding) for lit in subgoal.atoms)
    return models.required(subgoal.perform.substitute(binding)) or ()


def explain_subtask(
    step: EpisodeStep,
    target: tuple[Literal, ...],
    models: ModelLibrary,
    depth: int,
    budget: int = NODE_LIMIT,
) -> tuple[tuple[Literal, ...], int] | None:
    """The conditions under which doing `step` and then searching reaches the target, and
    the length of that plan; None when the subtask cannot be explained."""
    first = models.step(step.subtask, step.start_state)
    if first is None or not target:
        return None
    after = first.apply(step.start_state)
    found = search(after, target, models.planning_for(target), depth, budget)
    if not found.found:
        return None
    trajectory: list[tuple[Step, State]] = [(first, step.start_state)]
    state = after
    for planned in found.plan:
        trajectory.append((planned, state))
        state = planned.apply(state)
    explanation = explain(target, trajectory)
    if explanation is None or not explanation.contributed[0]:
        return None
    return tuple(explanation.conditions), len(found.plan)


def learn_policy(
    tcn: TCN,
    episode: Episode,
    binding: Mapping[str, str],
    models: ModelLibrary,
    depth: int,
    kinds: Mapping[str, tuple[str, ...]],
    budget: int = NODE_LIMIT,
) -> Learned:
    """`kinds` says what kind of thing each entity is, for the variables of the rules;
    `budget` bounds each search that explains a step."""
    nodes: tuple[Subgoal, ...] = numbered(tcn.current_subgoals())
    by_tag = {sg.tag: sg for sg in nodes}
    slot_kinds = {s.var: s.kind for s in tcn.slots}
    front: dict[str | None, Subgoal] = {}  # the procedural subgoal now in front of each one
    performed: dict[int, int] = {}  # node id -> the step that performed it, when only one did
    rules: list[PolicyRule] = []
    key = tcn.key
    for i, step in reversed(list(enumerate(episode.steps))):
        at = dict(step.binding) or dict(binding)
        node = by_tag.get(step.subgoal or "")
        target = front.get(step.subgoal) or node
        subtask = general_call(step.subtask, at, slot_kinds)
        if node is not None and node.perform is not None and performs(node.perform, subtask):
            performed[node.id] = -1 if node.id in performed else i
            continue  # this was the procedural subgoal itself being performed
        # What the instructor named in a procedure is a step of it in its own right; what
        # the agent chose to make a procedural step possible is explained by that step.
        explicable = target is not None and not (target.procedural and step.instructed)
        wanted = subgoal_target(target, at, models) if target else ()
        explained = explain_subtask(step, wanted, models, depth, budget) if explicable else None
        if explained is not None and target is not None:
            conditions, distance = explained
            named = _constants(target)
            general, action = general_rule(conditions, step.subtask, at, kinds, slot_kinds, named)
            rules.append(
                PolicyRule(
                    task=key,
                    subgoal=target.key(),
                    conditions=general,
                    action=action,
                    distance=distance,
                    procedural_subgoal=target.procedural,
                )
            )
            continue
        new = Subgoal(perform=subtask, expect=observed(episode, i, subtask, at), id=new_id(nodes))
        if target is not None and target in nodes:
            nodes = insert_before(nodes, target.id, new)
        else:
            nodes = (new, *nodes)
        front[step.subgoal] = new
    # A step the instructor taught is done each time the task runs (a greeting is said
    # again, though it was heard before); only subgoals learned in front of another keep
    # what they were seen to bring about, to be skipped when it holds.
    subtasks = list(tcn.subtasks)
    for step in episode.steps:
        g = general_call(step.subtask, dict(step.binding) or binding, slot_kinds)
        if g not in subtasks:
            subtasks.append(g)
    return Learned(replace(tcn, subgoals=nodes, subtasks=tuple(subtasks)), tuple(rules))


def _constants(target: Subgoal) -> set[str]:
    """The entities a subgoal names as such (not over slots)."""
    args = [a.value for a in target.perform.args] if target.perform is not None else []
    args += [x for lit in target.atoms for x in lit.atom.args]
    return {x for x in args if not x.startswith("?")}


def performs(perform: TaskCall, subtask: TaskCall) -> bool:
    """Whether a step over slots is the procedural subgoal's subtask (its variables may
    stand for anything, as a loop's variable stands for a new thing each pass)."""
    if perform.name != subtask.name or len(perform.args) != len(subtask.args):
        return False
    return all(
        a.role == b.role and (a.value == b.value or a.value.startswith("?"))
        for a, b in zip(perform.args, subtask.args, strict=True)
    )


def observed(
    episode: Episode, i: int, subtask: TaskCall, binding: Mapping[str, str]
) -> tuple[Literal, ...]:
    """What step i was seen to bring about, over the slots: the atoms it made true that
    speak only of the slots, the robot and the subtask's own arguments."""
    step = episode.steps[i]
    made = episode.after(i) - step.start_state
    general = general_literals((Literal(a) for a in made), binding)
    known = {*binding, SELF, *(a.value for a in subtask.args)}
    return tuple(lit for lit in general if all(x in known for x in lit.atom.args))


def learn_preconditions(
    tcn: TCN, episode: Episode, binding: Mapping[str, str], models: ModelLibrary
) -> tuple[Literal, ...] | None:
    """When the task as a whole can be done: simulate it from its initial state with the
    models; if that reaches the goal, regress the goal to the start, and keep what it says
    of the task's slots. None when the models cannot explain the whole task (a procedure,
    or a blend with a missing model)."""
    if not tcn.goal or not episode.steps:
        return None
    goal = tuple(lit.substitute(binding) for lit in tcn.goal)
    state = episode.start_state
    trajectory: list[tuple[Step, State]] = []
    for step in episode.steps:
        simulated = models.step(step.subtask, state)
        if simulated is None:
            return None
        trajectory.append((simulated, state))
        state = simulated.apply(state)
    if not all(lit.holds(state) for lit in goal):
        return None
    explanation = explain(goal, trajectory)
    if explanation is None:
        return None
    # What the task needs of its own arguments: a condition on some other thing (the block
    # that happened to sit on the one to stack) is the policy's business, not the task's.
    # A step's guard (find needs the thing out of view, which it then brings into view)
    # says when the step is needed, not when the task can be done.
    made = {a for step, before in trajectory for a in step.effects_in(before)[0]}
    needed = (c for c in explanation.conditions if c.positive or c.atom not in made)
    general = general_literals(needed, binding)
    return tuple(lit for lit in general if all(a in binding or a == SELF for a in lit.atom.args))


def merge_rules(old: Sequence[PolicyRule], new: Sequence[PolicyRule]) -> tuple[PolicyRule, ...]:
    """The new rules that say something the old ones do not."""
    seen = set(old)
    out = []
    for r in new:
        if r not in seen:
            seen.add(r)
            out.append(r)
    return tuple(out)
