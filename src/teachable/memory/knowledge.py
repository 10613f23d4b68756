"""What the agent has learned in its domain: the TCNs, the policy and proposal rules, and the
action models they give, read from the memory at start and kept in step with it."""

from __future__ import annotations

from collections.abc import Iterable

from teachable.learning.hierarchy import task_model
from teachable.memory.store import Memory
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import ActionModel
from teachable.tasks.describe import describe
from teachable.tasks.episode import Lesson
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN, Signature


class Knowledge:
    def __init__(self, memory: Memory, domain: str, primitives: tuple[ActionModel, ...]) -> None:
        self.memory = memory
        self.domain = domain
        self.primitives = primitives  # the primitives' models, as this agent knows them
        self.tcns: dict[Signature, TCN] = {}
        self.policy: list[PolicyRule] = []
        self.proposals: list[ProposalRule] = []
        self._library: ModelLibrary | None = None
        self.reload()

    def reload(self) -> None:
        """Read the learned tasks and rules of the domain from memory."""
        self.tcns = {t.identity: t for t in self.memory.tcns(self.domain)}
        self.policy = self.memory.policy(self.domain)
        self.proposals = self.memory.proposals(self.domain)
        self._library = None

    def library(self, exclude: Iterable[Signature] = ()) -> ModelLibrary:
        """The models to plan with: the primitives', and those of the learned tasks (but
        the excluded ones: a task may not plan with itself or its callers)."""
        if self._library is None:
            learned = (task_model(t) for t in self.tcns.values())
            self._library = ModelLibrary((*self.primitives, *(m for m in learned if m)))
        exclude = tuple(exclude)
        return self._library.excluding(exclude) if exclude else self._library

    def keep(self, lesson: Lesson) -> None:
        """Write what a task taught to memory (one transaction), then know it."""
        self.memory.learn(lesson)
        self.tcns[lesson.tcn.identity] = lesson.tcn
        self.policy.extend(lesson.policy)
        self.proposals.extend(lesson.proposals)
        self._library = None

    def learned_tasks(self) -> list[TCN]:
        return sorted(self.tcns.values(), key=lambda t: (t.name, t.key))

    def show(self, name: str) -> str | None:
        """The TCN and rules of every learned task with this name, or None."""
        found = [t for t in self.learned_tasks() if t.name == name]
        if not found:
            return None
        return "\n\n".join(describe(t, self.policy, self.proposals, t.key) for t in found)
