"""One agent shared by every open page.

The agent is synchronous and not thread-safe, so utterances are handled one at a time, in the
order they arrive (an asyncio lock, which is fair), each in a worker thread so that the event
loop keeps serving pages meanwhile. The agent tells its listeners of each event as it
happens; the session hands each one to the event loop, with the state after every action, so
the pages see the robot act step by step. Publishing is synchronous on the event loop (no
await between the transcript and the queues), so a page that connects gets a snapshot and then
exactly the messages after it, never one twice.

Readers (the JSON API) get the snapshot taken after the last utterance, never the agent while
a worker thread changes it.

Each page's queue is bounded: a page that falls `queue_limit` messages behind (it does not
read, or reads too slowly) is dropped. Its queue is emptied and forgotten at once, and its
`dropped` event tells the server to close its connection; the page can reconnect and get
the transcript again."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

from teachable.agent import Agent
from teachable.events import Event
from teachable.web import views
from teachable.web.schema import StateView, TaskDetails, TaskSummary

Message = dict[str, Any]
A = TypeVar("A")
R = TypeVar("R")
QUEUE_LIMIT = 1_000  # messages a page may have waiting before it is dropped


@dataclass(frozen=True)
class Snapshot:
    """What the agent looked like after the last utterance."""

    state: StateView
    tasks: list[TaskSummary]
    details: dict[str, TaskDetails]

    @classmethod
    def of(cls, agent: Agent) -> Snapshot:
        details = views.task_details(agent)
        tasks = [d.summary for group in details.values() for d in group.tasks]
        return cls(views.state_view(agent), tasks, details)

    def message(self, final: bool = True) -> Message:
        """`final` is false for the state after an action while an utterance goes on."""
        return {
            "type": "state",
            "final": final,
            "state": self.state.model_dump(mode="json"),
            "tasks": [t.model_dump(mode="json") for t in self.tasks],
        }


@dataclass(eq=False)
class Page:
    """One connected page: the messages waiting for it (at most the session's queue limit),
    and whether it was dropped for falling that far behind."""

    queue: asyncio.Queue[Message]
    dropped: asyncio.Event = field(default_factory=asyncio.Event)


class Session:
    """The agent, its published transcript, and the queues of the connected pages."""

    def __init__(self, agent: Agent, queue_limit: int = QUEUE_LIMIT) -> None:
        if queue_limit < 2:
            raise ValueError("a page's queue must hold at least the transcript and the state")
        self.agent = agent
        self.queue_limit = queue_limit
        self.transcript: list[dict[str, Any]] = [e.to_json() for e in agent.transcript]
        self.snapshot = Snapshot.of(agent)
        self._lock = asyncio.Lock()
        self._agent_lock = threading.Lock()
        self._pages: set[Page] = set()

    # -- pages -------------------------------------------------------------------------------

    @property
    def pages(self) -> frozenset[Page]:
        """The connected pages, not counting those that left or were dropped."""
        return frozenset(self._pages)

    def join(self) -> Page:
        """A new page, whose queue holds first the transcript so far and the state."""
        page = Page(asyncio.Queue(maxsize=self.queue_limit))
        page.queue.put_nowait({"type": "transcript", "events": list(self.transcript)})
        page.queue.put_nowait(self.snapshot.message())
        self._pages.add(page)
        return page

    def leave(self, page: Page) -> None:
        self._pages.discard(page)

    def send(self, page: Page, message: Message) -> None:
        """Give one page a message (such as an error about what it sent); a page whose queue
        is full is dropped instead."""
        if page.dropped.is_set():
            return
        try:
            page.queue.put_nowait(message)
        except asyncio.QueueFull:
            self._drop(page)

    def _drop(self, page: Page) -> None:
        """Forget a page that fell behind, and the messages it did not read."""
        self._pages.discard(page)
        while not page.queue.empty():
            page.queue.get_nowait()
        page.dropped.set()

    def _publish(self, message: Message) -> None:
        for page in list(self._pages):
            self.send(page, message)

    # -- utterances --------------------------------------------------------------------------

    async def tell(self, text: str) -> list[Event]:
        """Hand one utterance to the agent after those before it; publish each event as it
        happens, and the state after each action and at the end."""
        async with self._lock:
            loop = asyncio.get_running_loop()

            def on_event(event: Event) -> None:  # in the worker thread, inside Agent.tell
                state = Snapshot.of(self.agent) if event.type == "action" else None
                loop.call_soon_threadsafe(
                    self._publish_event, with_reason(self.agent, event), state
                )

            self.agent.listeners.append(on_event)
            try:
                events = await asyncio.to_thread(self._locked, self.agent.tell, text)
            finally:
                self.agent.listeners.remove(on_event)
            self.snapshot = await asyncio.to_thread(self._locked, Snapshot.of, self.agent)
            self._publish(self.snapshot.message())
            return events

    def _publish_event(self, data: dict[str, Any], state: Snapshot | None) -> None:
        self.transcript.append(data)
        self._publish({"type": "event", "index": len(self.transcript) - 1, "event": data})
        if state is not None:
            self.snapshot = state
            self._publish(state.message(final=False))

    def _locked(self, work: Callable[[A], R], arg: A) -> R:
        """In a worker thread: use the agent, which only one thread may do at a time (held
        even when the awaiting task is cancelled, at shutdown)."""
        with self._agent_lock:
            return work(arg)


def with_reason(agent: Agent, event: Event) -> dict[str, Any]:
    """An event as the pages get it: an action with its reason, as "Why?" answers it right
    after the action (the page shows it on a click)."""
    data = event.to_json()
    if event.type == "action":
        data["reason"] = agent.reason()
    return data
