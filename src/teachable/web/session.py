"""One agent shared by every open page.

The agent is synchronous and not thread-safe, so utterances are handled one at a time, in the
order they arrive (an asyncio lock, which is fair), each in a worker thread so that the event
loop keeps serving pages meanwhile. The agent tells its listeners of each event as it
happens; the session hands each one to the event loop, with the state after every action, so
the pages see the robot act step by step. Publishing is synchronous on the event loop (no
await between the transcript and the queues), so a page that connects gets a snapshot and then
exactly the messages after it, never one twice.

Readers (the JSON API) get the snapshot taken after the last utterance, never the agent while
a worker thread changes it."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from teachable.agent import Agent
from teachable.events import Event
from teachable.web import views
from teachable.web.schema import StateView, TaskDetails, TaskSummary

Message = dict[str, Any]
A = TypeVar("A")
R = TypeVar("R")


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


class Session:
    """The agent, its published transcript, and the queues of the connected pages."""

    def __init__(self, agent: Agent) -> None:
        self.agent = agent
        self.transcript: list[dict[str, Any]] = [e.to_json() for e in agent.transcript]
        self.snapshot = Snapshot.of(agent)
        self._lock = asyncio.Lock()
        self._agent_lock = threading.Lock()
        self._queues: set[asyncio.Queue[Message]] = set()

    # -- pages -------------------------------------------------------------------------------

    def join(self) -> asyncio.Queue[Message]:
        """A queue for a new page, holding first the transcript so far and the state."""
        queue: asyncio.Queue[Message] = asyncio.Queue()
        queue.put_nowait({"type": "transcript", "events": list(self.transcript)})
        queue.put_nowait(self.snapshot.message())
        self._queues.add(queue)
        return queue

    def leave(self, queue: asyncio.Queue[Message]) -> None:
        self._queues.discard(queue)

    def _publish(self, message: Message) -> None:
        for queue in self._queues:
            queue.put_nowait(message)

    # -- utterances --------------------------------------------------------------------------

    async def tell(self, text: str) -> list[Event]:
        """Hand one utterance to the agent after those before it; publish each event as it
        happens, and the state after each action and at the end."""
        async with self._lock:
            loop = asyncio.get_running_loop()

            def on_event(event: Event) -> None:  # in the worker thread, inside Agent.tell
                state = Snapshot.of(self.agent) if event.type == "action" else None
                loop.call_soon_threadsafe(self._publish_event, event.to_json(), state)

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
