"""The agent as the page sees it: pure functions from the agent's state and memory to the
models of `schema`. Words come from the core's text functions (tasks/rules.py,
tasks/describe.py), so the page says exactly what `teachable show` says."""

from __future__ import annotations

from collections.abc import Iterable

from teachable.agent import Agent
from teachable.memory.codec import tcn_out
from teachable.tasks.describe import conjunction, describe, subgoal_line
from teachable.tasks.graph import is_structured
from teachable.tasks.rules import (
    goal_text,
    policy_text,
    precondition_text,
    proposal_text,
    tcn_name,
    variables_in,
)
from teachable.tasks.tcn import TCN, Slot, identity_of
from teachable.web.goalgraph import nodes_out
from teachable.web.schema import (
    EntityOut,
    EventOut,
    GraphSlot,
    GraphSubgoal,
    GraphSubtask,
    Placement,
    PoseOut,
    Relation,
    RoomOut,
    RuleTexts,
    Scene,
    StandingOut,
    StateView,
    TaskDetail,
    TaskDetails,
    TaskGraph,
    TaskKind,
    TaskSummary,
)
from teachable.world.atoms import Literal, State, format_state
from teachable.world.calls import TaskCall
from teachable.world.clock import time_text
from teachable.world.entities import SELF, World

# -- the world -------------------------------------------------------------------------------


def _label(world: World, entity: str) -> str:
    e = world.entities.get(entity)
    if e is None:
        return entity
    return e.names[0] if e.names else e.id.replace("-", " ")


def _parents(state: State) -> dict[str, tuple[Relation, str]]:
    """What each thing is directly in or on, who holds it, or the robot's arm."""
    out: dict[str, tuple[Relation, str]] = {}
    for a in sorted(state):
        if a.pred in ("in", "on") and len(a.args) == 2:
            out.setdefault(a.args[0], ("in" if a.pred == "in" else "on", a.args[1]))
    for a in state:
        if a.pred == "holding" and len(a.args) == 2:
            out[a.args[1]] = ("holding", a.args[0])
    for a in state:
        if a.pred == "grabbed" and len(a.args) == 1:
            out[a.args[0]] = ("grabbed", SELF)
    return out


def _about(state: State, pred: str, subject: str | None = None) -> str | None:
    """The last argument of the first `pred` atom (about `subject`, if given):
    _about(s, "at", "self") is the robot's room, _about(s, "grabbed") what it holds."""
    for a in sorted(state):
        if a.pred == pred and a.args and (subject is None or a.args[0] == subject):
            return a.args[-1]
    return None


def scene(state: State, world: World) -> Scene:
    """What the map draws of one state: the robot, and where each object and person is."""
    parents = _parents(state)
    robot_room = _about(state, "at", SELF)

    def room_of(x: str) -> str | None:
        seen: set[str] = set()
        while x not in seen:
            seen.add(x)
            if x == SELF:
                return robot_room
            e = world.entities.get(x)
            if e is not None and e.kind == "location":
                return x
            if x not in parents:
                return None
            x = parents[x][1]
        return None

    things = sorted(e.id for e in world.entities.values() if e.kind in ("object", "person"))
    placements = [
        Placement(entity=x, relation=parents[x][0], parent=parents[x][1], room=room_of(x))
        for x in things
        if x in parents
    ]
    return Scene(
        atoms=format_state(state),
        robot_room=robot_room,
        grabbed=_about(state, "grabbed"),
        near=_about(state, "near", SELF),
        placements=placements,
        open=sorted(a.args[0] for a in state if a.pred == "open" and len(a.args) == 1),
        closed=sorted(a.args[0] for a in state if a.pred == "closed" and len(a.args) == 1),
        visible=sorted(a.args[0] for a in state if a.pred == "visible" and len(a.args) == 1),
        unplaced=[x for x in things if x not in parents],
    )


def _positions(world: World) -> dict[str, tuple[float, float]]:
    return dict(world.positions)


def _trail(agent: Agent) -> list[str]:
    """The rooms visited, in order."""
    return list(agent.simulator.trail)


def _examples(agent: Agent) -> list[str]:
    """A new task, its goal and a command, as the domain's lexicon words them."""
    given = agent.domain.lexicon.examples
    found = [given[k] for k in ("task", "goal", "command") if k in given]
    return [*dict.fromkeys(found), "You are done."]


def state_view(agent: Agent) -> StateView:
    world = agent.world
    positions = _positions(world)
    truth = scene(agent.state, world)
    pose = agent.simulator.pose
    return StateView(
        world=world.name,
        description=world.description,
        robot_room=truth.robot_room,
        trail=_trail(agent),
        pose=PoseOut(x=pose.x, y=pose.y, heading=pose.heading),
        waiting=agent.waiting,
        clock=time_text(agent.clock),
        standing=[StandingOut(kind=k, text=t) for k, t in agent.standing()],
        examples=_examples(agent),
        rooms=[
            RoomOut(
                id=e.id,
                label=_label(world, e.id),
                x=positions[e.id][0] if e.id in positions else None,
                y=positions[e.id][1] if e.id in positions else None,
            )
            for e in world.entities.values()
            if e.kind == "location"
        ],
        connections=sorted({(min(a, b), max(a, b)) for a, b in world.connections}),
        entities=[
            EntityOut(
                id=e.id,
                kind=e.kind,
                label=_label(world, e.id),
                names=list(e.names),
                categories=list(e.categories),
                properties=list(e.properties),
            )
            for e in world.entities.values()
        ],
        truth=truth,
        beliefs=scene(agent.beliefs, world),
    )


def events_out(events: Iterable[dict[str, object]]) -> list[EventOut]:
    return [EventOut.model_validate(e) for e in events]


# -- the learned tasks -----------------------------------------------------------------------


def task_kind(tcn: TCN) -> TaskKind:
    kind = tcn.kind
    assert kind in ("goal", "procedural", "blended")
    return kind  # type: ignore[return-value]


def summary(tcn: TCN) -> TaskSummary:
    return TaskSummary(
        name=tcn.name,
        key=tcn.key,
        kind=task_kind(tcn),
        head=tcn.head().readable(tcn_name),
        subgoals=len(tcn.subgoals),
        nodes=nodes_out(tcn.subgoals),
    )


def _slot_note(slot: Slot) -> str:
    if slot.explicit:
        return slot.kind + (f", after '{slot.role}'" if slot.role else "")
    return " and ".join(slot.description) or "implicit"


def _mentions(
    tcn: TCN, literals: Iterable[Literal] = (), calls: Iterable[TaskCall] = ()
) -> list[str]:
    """The slots (as the TCN names them) that the literals and calls speak of."""
    mentioned = variables_in(literals, calls)
    return sorted({tcn_name(s.var) for s in tcn.slots if s.var in mentioned})


def graph(tcn: TCN, learned: Iterable[tuple[str, tuple[tuple[str, str], ...]]]) -> TaskGraph:
    """The TCN as nodes: slots, subgoals in order (a procedural one linked to its subtask),
    and the subtasks used."""
    learned_signatures = set(learned)
    calls: list[TaskCall] = list(tcn.subtasks)
    for sg in tcn.subgoals:
        if sg.perform is not None and sg.perform not in calls:
            calls.append(sg.perform)
    structured = is_structured(tcn.subgoals)
    subgoals = []
    for sg, node in zip(tcn.subgoals, nodes_out(tcn.subgoals), strict=True):
        if sg.perform is not None:
            mentions = _mentions(tcn, calls=[sg.perform])
        else:
            mentions = _mentions(tcn, literals=(*sg.atoms, *sg.expect))
        subgoals.append(
            GraphSubgoal(
                **node.model_dump(),
                text=subgoal_line(sg, structured),
                procedural=sg.procedural,
                subtask=calls.index(sg.perform) if sg.perform is not None else None,
                slots=mentions,
            )
        )
    goal = conjunction(tcn.goal) if tcn.goal else None
    return TaskGraph(
        task=tcn.head().readable(tcn_name),
        structured=structured,
        slots=[
            GraphSlot(var=tcn_name(s.var), explicit=s.explicit, note=_slot_note(s))
            for s in tcn.slots
        ],
        goal=goal,
        subgoals=subgoals,
        subtasks=[
            GraphSubtask(
                label=c.readable(tcn_name),
                learned=identity_of(c) in learned_signatures,
                slots=_mentions(tcn, calls=[c]),
            )
            for c in calls
        ],
    )


def detail(agent: Agent, tcn: TCN) -> TaskDetail:
    key = tcn.key
    mine = sorted(
        (r for r in agent.policy if r.task == key),
        key=lambda r: (r.subgoal, r.distance, str(r.action)),
    )
    return TaskDetail(
        summary=summary(tcn),
        tcn=tcn_out(tcn),
        rules=RuleTexts(
            goal=goal_text(tcn),
            preconditions=precondition_text(tcn),
            policy=[policy_text(r, tcn) for r in mine],
            proposals=[proposal_text(p, tcn) for p in agent.proposals if p.task == key],
        ),
        text=describe(tcn, agent.policy, agent.proposals, key),
        graph=graph(tcn, agent.tcns.keys()),
    )


def task_details(agent: Agent) -> dict[str, TaskDetails]:
    """Every learned task by name."""
    out: dict[str, TaskDetails] = {}
    for tcn in agent.learned_tasks():
        out.setdefault(tcn.name, TaskDetails(name=tcn.name, tasks=[])).tasks.append(
            detail(agent, tcn)
        )
    return out
