"""The agent: the thin front door that wires a world, its domain, a memory, the executive
(the impasse-driven loop over the task stack) and the dialog (hearing the instructor).

See docs/architecture.md for the path of one utterance through them."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path

from teachable.acting import Question
from teachable.dialog import Dialog
from teachable.domains import load_domain
from teachable.domains.worlds import DEFAULT_WORLD, find_world
from teachable.errors import DomainError, WorldFileError
from teachable.events import Event
from teachable.executive import Executive
from teachable.language.interpret import Interpreter
from teachable.language.phrasing import Phrasing
from teachable.learning.variables import rule_kinds
from teachable.memory.knowledge import Knowledge
from teachable.memory.learned import LearnedTasks
from teachable.memory.store import IN_MEMORY, Memory
from teachable.memory.working import WorkingMemory
from teachable.questioning import Clarification
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.limits import AGENT_BUDGET, DEFAULT_DEPTH
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.run import TaskRun
from teachable.tasks.tcn import TCN, Signature
from teachable.watching import Standing
from teachable.world.atoms import State
from teachable.world.entities import World
from teachable.world.worldfile import load_world


class Agent:
    """A teachable agent in a world, with a long-term memory.

    >>> agent = Agent()                       # the office world, a memory that keeps nothing
    >>> [e.text for e in agent.tell("Pick up the soda.")][1]
    'I pick up the soda.'
    """

    def __init__(
        self,
        world: str | Path | World = DEFAULT_WORLD,
        memory: str | Path | Memory = IN_MEMORY,
        without_models: Iterable[str] = (),
        search_depth: int = DEFAULT_DEPTH,
        search_budget: int = AGENT_BUDGET,
    ) -> None:
        self.world = world if isinstance(world, World) else load_world(find_world(str(world)))
        try:
            self.domain = load_domain(self.world.domain)
        except DomainError as e:
            raise WorldFileError(self.world.source, "domain", str(e)) from None
        missing = set(without_models) - self.domain.primitives
        if missing:
            raise DomainError(
                f"there is no primitive task '{sorted(missing)[0]}' to remove the model of; "
                f"the primitives are: {', '.join(sorted(self.domain.primitives))}"
            )
        self.without_models = frozenset(without_models)
        self.primitive_models = tuple(
            m.without_effects() if m.name in self.without_models else m for m in self.domain.models
        )
        self.primitive_signatures = frozenset(m.signature for m in self.domain.models)
        self.simulator = self.domain.make_simulator(self.world)
        self.kinds = rule_kinds(self.world)
        self.memory = memory if isinstance(memory, Memory) else Memory(memory)
        self.search_depth = max(0, search_depth)
        self.knowledge = Knowledge(
            self.memory, self.domain.name, self.primitive_models, self.world.name
        )
        self.phrasing = Phrasing(self.world, self.domain.lexicon, self.primitive_signatures)
        self.interpreter = Interpreter(
            self.world,
            self.domain.lexicon,
            self.domain.models,
            lambda: self.tcns,
            lambda: self.knowledge.synonyms,
            lambda: self.knowledge.facts,
        )
        self.dialog = Dialog(
            Executive(
                self.world,
                self.domain.name,
                self.simulator,
                self.knowledge,
                self.memory,
                self.primitive_models,
                self.phrasing,
                self.kinds,
                self.search_depth,
                lambda kind, text, call: self.dialog.emit(kind, text, call),
                max(1, search_budget),
            ),
            self.interpreter,
            self.domain.lexicon,
            self.phrasing,
        )
        self.executive = self.dialog.executive
        if self.knowledge.facts:  # what was told in an earlier session, believed at once
            self.executive.working_memory.know(self.knowledge.facts)
            self.executive.perceive()

    # -- what can be read ------------------------------------------------------------------

    @property
    def state(self) -> State:
        """The world's true state."""
        return self.simulator.true_state()

    @property
    def beliefs(self) -> State:
        """What the agent perceived last, and remembers of what is out of view (reading it
        perceives nothing: perception happens once per decision cycle)."""
        return self.executive.beliefs

    @property
    def working_memory(self) -> WorkingMemory:
        return self.executive.working_memory

    @property
    def waiting(self) -> bool:
        """Whether the agent is in the middle of a task, waiting for an answer."""
        return self.dialog.waiting

    @property
    def stack(self) -> list[TaskRun]:
        """The task runs under way, the innermost last."""
        return self.executive.stack

    @property
    def pending(self) -> Question | None:
        """The question waiting for its answer."""
        return self.dialog.pending

    @property
    def clarifying(self) -> Clarification | None:
        """An open "Which one do you mean?" question."""
        return self.dialog.clarifying

    @property
    def transcript(self) -> list[Event]:
        """Every event so far, in order."""
        return self.dialog.transcript

    @property
    def listeners(self) -> list[Callable[[Event], None]]:
        """Told of each event as it happens (append a function to listen)."""
        return self.dialog.listeners

    @property
    def tcns(self) -> LearnedTasks:
        """The learned tasks by identity (a mapping; each TCN read from memory when used)."""
        return self.knowledge.tcns

    @property
    def policy(self) -> list[PolicyRule]:
        return self.knowledge.policy

    @property
    def proposals(self) -> list[ProposalRule]:
        return self.knowledge.proposals

    def library(self, exclude: Iterable[Signature] = ()) -> ModelLibrary:
        return self.knowledge.library(exclude)

    def learned_tasks(self) -> list[TCN]:
        return self.knowledge.learned_tasks()

    def show(self, name: str) -> str | None:
        """The TCN and rules of every learned task with this name, or None."""
        return self.knowledge.show(name)

    def standing(self) -> list[tuple[Standing, str]]:
        """Kept goals, waits for the world, tasks set aside and triggers, in words."""
        return self.dialog.answerer.standing()

    @property
    def clock(self) -> int:
        """The world's simulated time: seconds since midnight of the first day."""
        return self.simulator.clock.now

    def reason(self) -> str | None:
        """Why the agent did its last action, as "Why?" is answered (None before any): from
        the rule, plan or instruction that chose it. Changes nothing."""
        return self.dialog.answerer.explainer.latest()

    def tell(self, text: str) -> list[Event]:
        """Hear one utterance; act, learn and answer. Returns what happened, in order."""
        return self.dialog.tell(text)
