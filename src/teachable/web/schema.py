"""The JSON the web API speaks, as pydantic models, so that /openapi.json documents it and the
page, the tests and other clients agree on one shape."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

MAX_TEXT = 10_000  # characters of one utterance sent to the server (the agent allows 1,000)


def unencodable(text: str) -> str | None:
    """Why `text` cannot be sent on as UTF-8, or None. Only a lone surrogate (U+D800 to
    U+DFFF, which JSON can write as an escape such as "\\ud800") cannot: it is half of a pair
    that UTF-16 needs, not a character, and neither the memory nor a page could take it."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as e:
        code = ord(text[e.start])
        return (
            f"That text cannot be encoded as UTF-8: character {e.start + 1} is U+{code:04X}, "
            "a lone surrogate, not a character. Send Unicode text."
        )
    return None


Relation = Literal["in", "on", "holding", "grabbed"]
TaskKind = Literal["goal", "procedural", "blended"]
NodeKind = Literal["goal", "perform", "loop", "branch"]
EdgeKind = Literal["next", "condition", "else"]


class EventOut(BaseModel):
    """One line of the transcript, as `Event.to_json()` gives it; `name` and `args` are set
    only for `action` events (the primitive executed), and so is `reason` (why it was done)
    in the transcript the pages get."""

    type: str = Field(
        description="instructor, question, message, action, world (a `!` line's change) or error"
    )
    text: str
    name: str | None = None
    args: list[str] | None = None
    reason: str | None = Field(None, description="why an action was done (on the websocket)")


class RoomOut(BaseModel):
    """A location; `x`, `y` are the world file's map coordinates (x right, y up)."""

    id: str
    label: str
    x: float | None
    y: float | None


class EntityOut(BaseModel):
    id: str
    kind: str = Field(description="object, person, location or robot")
    label: str = Field(description="the first of its names, as the map shows it")
    names: list[str]
    categories: list[str]
    properties: list[str]


class Placement(BaseModel):
    """Where one object or person is: directly `in` or `on` `parent`, held by the person
    `parent` (`holding`), or `grabbed` by the robot (`parent` is "self"). `room` is the room
    it is in, following its parents; null if they do not lead to a room."""

    entity: str
    relation: Relation
    parent: str
    room: str | None


class Scene(BaseModel):
    """One view of the world, the truth or the agent's beliefs: its atoms, and what the map
    draws from them."""

    atoms: list[str] = Field(description="every atom, sorted, in the form in(soda,garbage)")
    robot_room: str | None
    grabbed: str | None = Field(description="what the robot holds")
    near: str | None = Field(description="what the robot is near (approached)")
    placements: list[Placement]
    open: list[str]
    closed: list[str]
    visible: list[str]
    unplaced: list[str] = Field(
        description="objects and persons whose place this view does not know"
    )


class PoseOut(BaseModel):
    x: float
    y: float
    heading: float = Field(description="degrees, 0 = facing +x, counter-clockwise")


class StandingOut(BaseModel):
    """Something that lasts beyond the task at hand."""

    kind: Literal["keep", "world", "interrupted", "trigger"] = Field(
        description="keep: a kept goal it watches; world: a task waiting for the world to "
        "change; interrupted: a task set aside until 'Continue.'; trigger: a standing rule"
    )
    text: str


class StateView(BaseModel):
    """The world now: the truth and the beliefs, the robot and the map's layout."""

    world: str
    description: str
    robot_room: str | None
    trail: list[str] = Field(description="the rooms the robot has been in, in order")
    pose: PoseOut
    waiting: bool = Field(description="whether the agent is in a task and waits for an answer")
    clock: str = Field(description="the world's simulated time, as 8:15")
    standing: list[StandingOut] = Field(
        description="kept goals, waits for the world, tasks set aside, and triggers"
    )
    examples: list[str] = Field(description="sentences to try, in this domain's words")
    rooms: list[RoomOut]
    connections: list[tuple[str, str]]
    entities: list[EntityOut]
    truth: Scene
    beliefs: Scene


class GraphEdge(BaseModel):
    """An edge of the goal graph: where the task goes from a node."""

    to: int | Literal["end"] = Field(
        description='the id of the node it leads to, or "end": the task is over there'
    )
    kind: EdgeKind = Field(
        description="next: a plain next edge; condition: the edge of a node entered under a "
        "condition, taken once the node is done (for a loop's head, into its body); else: "
        "taken when the condition fails as the node is reached"
    )
    label: str = Field(
        description='"" for a plain next edge; else the condition ("if closed(fridge)", '
        '"unless clear(table)", "2 times", "for each can(?c1)") or "else", with "again" for '
        'an edge back to a loop\'s head ("again", "else, again")'
    )
    back: bool = Field(description="it leads back to this node or one before it: a loop")


class GraphNode(BaseModel):
    """A node of the task's goal graph (tasks/graph.py), with its edges."""

    id: int = Field(description="the node's id, which edges name; stable within the TCN")
    index: int = Field(description="1, 2, ...: the order of the subgoals")
    kind: NodeKind = Field(
        description="goal (predicates to reach), perform (a procedural subgoal), loop (a "
        "loop's head) or branch (a branch point, with no content)"
    )
    label: str = Field(description="what the node is, without its condition or edges")
    condition: str | None = Field(
        description="the condition tested when the node is reached, as `teachable show` "
        'says it ("if closed(fridge)", "2 times"); null if none'
    )
    serves: int | None = Field(
        description="the id of the conditional node this procedural subgoal was learned in "
        "front of: it is entered under that node's condition; null if none"
    )
    next: GraphEdge = Field(description="where the task goes once the node is done")
    otherwise: GraphEdge | None = Field(
        description="where it goes when the condition fails (its own, or that of the node "
        "it serves); null for a node without one"
    )


class TaskSummary(BaseModel):
    name: str
    key: str = Field(description="name and argument structure, e.g. discard(entity)")
    kind: TaskKind
    head: str = Field(description="the task over its slots, e.g. discard(arg1)")
    subgoals: int = Field(description="how many nodes its goal graph has")
    nodes: list[GraphNode] = Field(description="the goal graph: its nodes in order, with edges")


class GraphSlot(BaseModel):
    var: str = Field(description="the slot as the TCN names it: arg1")
    explicit: bool
    note: str = Field(description="its kind (explicit) or description (implicit)")


class GraphSubgoal(GraphNode):
    """A node of the goal graph as the page draws it, with its slots and subtask."""

    text: str = Field(description="the node's line in `teachable show`, condition and edges")
    procedural: bool
    subtask: int | None = Field(description="for a procedural subgoal, its subtask's index")
    slots: list[str]


class GraphSubtask(BaseModel):
    label: str
    learned: bool = Field(description="a learned task, not a primitive")
    slots: list[str]


class TaskGraph(BaseModel):
    """The TCN as the page draws it (after Figures 3 and 4 of the paper)."""

    task: str
    structured: bool = Field(
        description="the goal graph is more than a list: a condition or an edge that jumps"
    )
    slots: list[GraphSlot]
    goal: str | None
    subgoals: list[GraphSubgoal]
    subtasks: list[GraphSubtask]


class RuleTexts(BaseModel):
    """The learned rules in the paper's readable form (tasks/rules.py)."""

    goal: str | None
    preconditions: str | None
    policy: list[str]
    proposals: list[str]


class TaskDetail(BaseModel):
    summary: TaskSummary
    tcn: dict[str, Any] = Field(description="the TCN as memory keeps it (memory/codec.py)")
    rules: RuleTexts
    text: str = Field(description="everything above as `teachable show` prints it")
    graph: TaskGraph


class TaskDetails(BaseModel):
    """Every learned task of that name (one per argument structure, usually one)."""

    name: str
    tasks: list[TaskDetail]


class ErrorOut(BaseModel):
    error: str


class TellIn(BaseModel):
    """pydantic refuses a text that `unencodable` refuses (error type "string_unicode")."""

    text: str = Field(max_length=MAX_TEXT, description="one utterance of the instructor")


class TellOut(BaseModel):
    events: list[EventOut]
    state: StateView
