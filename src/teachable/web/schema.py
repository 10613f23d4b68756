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


class EventOut(BaseModel):
    """One line of the transcript, as `Event.to_json()` gives it; `name` and `args` are set
    only for `action` events (the primitive executed)."""

    type: str = Field(
        description="instructor, question, message, action, world (a `!` line's change) or error"
    )
    text: str
    name: str | None = None
    args: list[str] | None = None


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


class StateView(BaseModel):
    """The world now: the truth and the beliefs, the robot and the map's layout."""

    world: str
    description: str
    robot_room: str | None
    trail: list[str] = Field(description="the rooms the robot has been in, in order")
    pose: PoseOut
    waiting: bool = Field(description="whether the agent is in a task and waits for an answer")
    examples: list[str] = Field(description="sentences to try, in this domain's words")
    rooms: list[RoomOut]
    connections: list[tuple[str, str]]
    entities: list[EntityOut]
    truth: Scene
    beliefs: Scene


class TaskSummary(BaseModel):
    name: str
    key: str = Field(description="name and argument structure, e.g. discard(entity)")
    kind: TaskKind
    head: str = Field(description="the task over its slots, e.g. discard(arg1)")
    subgoals: int


class GraphSlot(BaseModel):
    var: str = Field(description="the slot as the TCN names it: arg1")
    explicit: bool
    note: str = Field(description="its kind (explicit) or description (implicit)")


class GraphSubgoal(BaseModel):
    index: int = Field(description="1, 2, ...: the order of the subgoals")
    label: str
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
