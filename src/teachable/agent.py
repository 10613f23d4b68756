"""The executive: an impasse-driven loop over a stack of task runs.

When the agent lacks knowledge to go on it first reasons internally (the policy it learned,
then a search with its models) and only then asks the instructor. When a task ends, it
learns from the episode (retrospective learning) and writes what it learned to memory."""

from __future__ import annotations

import logging
import typing
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from teachable.domains import load_domain
from teachable.domains.worlds import DEFAULT_WORLD, find_world
from teachable.errors import DomainError, ParseFailure
from teachable.events import Event
from teachable.language import messages
from teachable.language.frames import (
    CommandFrame,
    DoneFrame,
    Frame,
    GoalFrame,
    NounPhrase,
    StopFrame,
)
from teachable.language.grounding import Grounded, distinguishing, ground_noun_phrase
from teachable.language.interpret import Command, Interpreter, Overrides, Problem, Which
from teachable.language.parser import parse, parse_noun_phrase
from teachable.language.phrasing import Phrasing
from teachable.learning.retrospective import learn_policy, learn_preconditions, merge_rules
from teachable.learning.variables import general_call, general_literals, rule_kinds
from teachable.memory.knowledge import Knowledge
from teachable.memory.store import IN_MEMORY, Memory
from teachable.memory.working import WorkingMemory
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.match import match
from teachable.reasoning.search import DEFAULT_DEPTH, search
from teachable.tasks.episode import Episode, EpisodeStep, Lesson
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN, Signature, Subgoal, identity_of
from teachable.tasks.teaching import Unbound, add_goal, elaborate, new_tcn
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall
from teachable.world.entities import World
from teachable.world.worldfile import load_world

log = logging.getLogger(__name__)

MAX_LENGTH = 1000  # characters in one utterance
MAX_STEPS = 60  # steps the agent takes on its own before it stops to ask
SATISFIED = "satisfied"
Result = typing.Literal["done", "refused", "pushed"]  # what became of a subtask it did
Question = typing.Literal["goal", "next"]  # "What is the goal...?", "What do I do next?"


@dataclass
class TaskRun:
    """One execution of a learned (or being-learned) task: the frame of the task stack."""

    tcn: TCN
    call: TaskCall
    binding: dict[str, str]
    start_state: State
    steps: list[EpisodeStep] = field(default_factory=list)
    index: int = 0  # the current subgoal
    proposals: list[ProposalRule] = field(default_factory=list)
    parent_subgoal: str | None = None
    advances_parent: bool = False  # finishing it satisfies the parent's procedural subgoal
    instructed: bool = False  # the instructor named it (else the agent chose it)
    seen: set[tuple[int, State]] = field(default_factory=set)  # to notice going in circles

    def subgoals(self) -> tuple[Subgoal, ...]:
        return self.tcn.current_subgoals()

    def current_key(self) -> str | None:
        subgoals = self.subgoals()
        return subgoals[self.index].key() if self.index < len(subgoals) else None


@dataclass
class Clarification:
    """An open "Which one do you mean?" question and the sentence it holds up."""

    frame: Frame
    phrase: NounPhrase
    candidates: tuple[str, ...]
    question: str
    overrides: dict[NounPhrase, str]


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
    ) -> None:
        self.world = world if isinstance(world, World) else load_world(find_world(str(world)))
        self.domain = load_domain(self.world.domain)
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
        self.working_memory = WorkingMemory(self.world.static_state())
        self.kinds = rule_kinds(self.world)
        self.memory = memory if isinstance(memory, Memory) else Memory(memory)
        self.search_depth = max(0, search_depth)
        self.knowledge = Knowledge(self.memory, self.domain.name, self.primitive_models)
        self.phrasing = Phrasing(self.world, self.domain.lexicon, self.primitive_signatures)
        self.interpreter = Interpreter(
            self.world, self.domain.lexicon, self.domain.models, lambda: self.tcns
        )
        self.stack: list[TaskRun] = []
        self.pending: Question | None = None  # the question waiting for its answer
        self.clarifying: Clarification | None = None
        self.transcript: list[Event] = []
        self.listeners: list[Callable[[Event], None]] = []  # told of each event as it happens
        self._events: list[Event] = []

    # -- what can be read ------------------------------------------------------------------

    @property
    def state(self) -> State:
        """The world's true state."""
        return self.simulator.true_state()

    @property
    def beliefs(self) -> State:
        """What the agent perceives now, and remembers of what is out of view."""
        return self.working_memory.update(self.simulator.perceive())

    @property
    def waiting(self) -> bool:
        """Whether the agent is in the middle of a task, waiting for an answer."""
        return bool(self.stack) or self.clarifying is not None

    @property
    def tcns(self) -> dict[Signature, TCN]:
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

    # -- the dialog --------------------------------------------------------------------------

    def tell(self, text: str) -> list[Event]:
        """Hear one utterance; act, learn and answer. Returns what happened, in order."""
        self._events = []
        self._emit("instructor", text)
        try:
            self._hear(text)
        except Exception:  # the last guard: a bug must not end the session
            log.exception("internal error on %r", text)
            self.stack.clear()
            self.pending = None
            self.clarifying = None
            self._emit(
                "error",
                "Something went wrong inside me while I handled that; I have stopped the task. "
                "What I learned before is safe. Please give me a new task.",
            )
        self.transcript.extend(self._events)
        return self._events

    def _emit(self, kind: str, text: str, call: TaskCall | None = None) -> None:
        if call is None:
            event = Event(kind, text)
        else:
            event = Event(kind, text, call.name, tuple(a.value for a in call.args))
        self._events.append(event)
        for listener in self.listeners:
            listener(event)

    def _hear(self, text: str) -> None:
        stripped = text.strip()
        if not stripped:
            self._emit("error", messages.say("empty", **self.domain.lexicon.examples))
            return self._repeat_question()
        if len(stripped) > MAX_LENGTH:
            self._emit("error", messages.say("too_long", length=len(stripped), limit=MAX_LENGTH))
            return self._repeat_question()
        if self.clarifying is not None and not _is_stop(stripped) and self._clarify(stripped):
            return None
        try:
            frame = parse(stripped)
        except ParseFailure as e:
            shown = stripped if len(stripped) <= 80 else stripped[:77] + "..."
            if e.word:
                self._emit(
                    "error",
                    messages.say(
                        "not_understood_at", text=shown, word=e.word, **self.domain.lexicon.examples
                    ),
                )
            else:
                self._emit(
                    "error",
                    messages.say("not_understood", text=shown, **self.domain.lexicon.examples),
                )
            return self._repeat_question()
        self.clarifying = None
        self._dispatch(frame, {})
        return None

    def _repeat_question(self) -> None:
        if self.clarifying is not None:
            self._emit("question", self.clarifying.question)
        elif self.pending is not None:
            self._ask(self.pending)

    def _ask(self, kind: Question) -> None:
        self.pending = kind
        self._emit("question", messages.say("ask_goal" if kind == "goal" else "ask_next"))

    def _clarify(self, text: str) -> bool:
        """Take the answer to "Which one do you mean?"; False if it is not an answer."""
        c = self.clarifying
        assert c is not None
        try:
            np = parse_noun_phrase(text)
        except ParseFailure:
            return False
        g = ground_noun_phrase(
            np, self.world.entities, set(), self.interpreter.vocabulary, among=c.candidates
        )
        if not isinstance(g, Grounded):
            options = messages.alternatives(
                distinguishing(c.candidates, self.world.entities, self.interpreter.affordances)
            )
            self._emit("question", messages.say("still_which", options=options))
            return True
        self.clarifying = None
        self._dispatch(c.frame, {**c.overrides, c.phrase: g.entity})
        return True

    def _problem(self, outcome: Problem | Which, frame: Frame, overrides: Overrides) -> None:
        if isinstance(outcome, Which):
            self.clarifying = Clarification(
                frame, outcome.phrase, outcome.candidates, outcome.question, dict(overrides)
            )
            self._emit("question", outcome.question)
        else:
            self._emit("error", outcome.text)
            self._repeat_question()

    def _dispatch(self, frame: Frame, overrides: Overrides) -> None:
        if isinstance(frame, StopFrame):
            self._stop()
        elif isinstance(frame, DoneFrame):
            if not self.stack:
                self._emit("message", messages.say("no_task", **self.domain.lexicon.examples))
                return
            self._finish(self.stack[-1])
            self._advance()
        elif isinstance(frame, GoalFrame):
            self._hear_goal(frame, overrides)
        else:
            self._hear_command(frame, overrides)

    def _stop(self) -> None:
        """Give up every task at hand, learning nothing from them."""
        if not self.stack:
            self._emit("message", messages.say("no_task", **self.domain.lexicon.examples))
            return
        top = self.stack[0]
        self.stack.clear()
        self.pending = None
        self._emit("message", messages.say("stopped", phrase=self.phrasing.phrase(top.call)))

    def _hear_goal(self, frame: GoalFrame, overrides: Overrides) -> None:
        if not self.stack:
            self._emit("error", messages.say("goal_no_task"))
            return
        goal = self.interpreter.goal(frame, self.beliefs, overrides)
        if isinstance(goal, Problem | Which):
            return self._problem(goal, frame, overrides)
        run = self.stack[-1]
        tcn, binding = add_goal(
            replace(run.tcn, subgoals=()),
            run.binding,
            goal.literals,
            goal.phrases,
            self.world.static_state(),
        )
        run.tcn, run.binding, run.index = tcn, binding, 0
        run.seen.clear()
        # What was done before the goal was given served the goal all along.
        key = run.current_key()
        run.steps = [s if s.subgoal is not None else replace(s, subgoal=key) for s in run.steps]
        self._advance()
        return None

    def _hear_command(self, frame: CommandFrame, overrides: Overrides) -> None:
        for r in self.stack:
            r.seen.clear()  # an instruction is new knowledge: earlier states may be revisited
        command = self.interpreter.command(frame, self.beliefs, overrides)
        if isinstance(command, Problem | Which):
            return self._problem(command, frame, overrides)
        run = self.stack[-1] if self.stack else None
        if command.kind == "primitive":
            if run is None:
                self._top_level_primitive(command.call)
            else:
                self._note_proposal(run, command.call)
                self._with_prerequisites(run, command.call, run.current_key())
                self._advance()
            return None
        if not self._push(command, run.current_key() if run else None, False, True):
            return self._repeat_question()
        self._advance()
        return None

    # -- running tasks -----------------------------------------------------------------------

    def _push(
        self, command: Command, parent_key: str | None, advances: bool, instructed: bool
    ) -> bool:
        """Start a task run on top of the stack; False (with the reason said) if a slot
        cannot be filled here."""
        beliefs = self.beliefs
        if command.kind == "new":
            tcn, binding = new_tcn(command.call, self.domain.name)
        else:
            tcn = self.tcns[identity_of(command.call)]
            bound = elaborate(tcn, command.call, beliefs)
            if isinstance(bound, Unbound):
                what = " ".join(bound.slot.description)
                self._emit(
                    "error",
                    messages.say("no_such", what=what, phrase=self.phrasing.phrase(command.call)),
                )
                return False
            binding = bound
        self.stack.append(
            TaskRun(
                tcn,
                command.call,
                binding,
                beliefs,
                parent_subgoal=parent_key,
                advances_parent=advances,
                instructed=instructed,
            )
        )
        return True

    def _advance(self) -> None:
        """Work on the task on top of the stack until it needs the instructor."""
        taken = 0
        while self.stack:
            run = self.stack[-1]
            subgoals = run.subgoals()
            if not subgoals:
                return self._ask("goal" if not run.steps else "next")
            if run.index >= len(subgoals):
                self._finish(run)
                continue
            if taken >= MAX_STEPS:
                self._emit("message", messages.say("circles", count=taken))
                return self._ask("next")
            subgoal = subgoals[run.index]
            beliefs = self.beliefs
            if subgoal.perform is None:
                if (run.index, beliefs) in run.seen:
                    self._emit("message", messages.say("loop"))
                    return self._ask("next")
                run.seen.add((run.index, beliefs))
            chosen = self._decide(run, subgoal, beliefs)
            if chosen == SATISFIED:
                run.index += 1
                continue
            if chosen is None:
                return self._ask("next")
            assert not isinstance(chosen, str)
            call, completes = chosen
            taken += 1
            result = self._do(run, call, subgoal.key(), completes)
            if result == "refused":
                return self._ask("next")
            if result == "done" and completes:
                run.index += 1
        self.pending = None
        return None

    def _holds(self, run: TaskRun, subgoal: Subgoal, beliefs: State) -> bool:
        return all(lit.substitute(run.binding).holds(beliefs) for lit in subgoal.atoms)

    def _decide(
        self, run: TaskRun, subgoal: Subgoal, beliefs: State
    ) -> tuple[TaskCall, bool] | str | None:
        """The next subtask for the current subgoal and whether doing it completes the
        subgoal; SATISFIED when there is nothing to do; None when the agent does not know."""
        key = subgoal.key()
        if subgoal.perform is None:
            if self._holds(run, subgoal, beliefs):
                return SATISFIED
            target = tuple(lit.substitute(run.binding) for lit in subgoal.atoms)
            call = self._by_policy(run, key, beliefs) or self._by_search(run, target, beliefs)
            return (call, False) if call else None
        wanted = subgoal.perform.substitute(run.binding)
        seen_before = [lit.substitute(run.binding) for lit in subgoal.expect]
        if seen_before and all(lit.holds(beliefs) for lit in seen_before):
            return SATISFIED  # what performing it brought about last time holds already
        if self.library().achieved(wanted, beliefs):
            return SATISFIED  # e.g. go to the main office when already there
        required = self.library().required(wanted)
        if required is None or all(lit.holds(beliefs) for lit in required):
            return wanted, True
        helper = self._by_policy(run, key, beliefs) or self._by_search(run, required, beliefs)
        return (helper, False) if helper else (wanted, True)

    def _stack_signatures(self) -> list[Signature]:
        return [r.tcn.signature for r in self.stack]

    def _by_policy(self, run: TaskRun, key: str, beliefs: State) -> TaskCall | None:
        """The applicable policy rule nearest the subgoal."""
        best: tuple[int, str, TaskCall] | None = None
        task = run.tcn.key
        for rule in self.policy:
            if rule.task != task or rule.subgoal != key:
                continue
            for b in match(rule.conditions, beliefs, run.binding):
                call = rule.action.substitute(b)
                if self._useful(call, beliefs):
                    candidate = (rule.distance, str(call), call)
                    best = candidate if best is None or candidate < best else best
                    break
        return best[2] if best else None

    def _useful(self, call: TaskCall, beliefs: State) -> bool:
        """Whether the models expect the call to be possible and to change something."""
        library = self.library(self._stack_signatures())
        model = library.for_call(call)
        if model is None:
            return call.signature not in self._stack_signatures()
        step = library.step(call, beliefs)
        if step is None:
            return False
        return not model.has_effects or step.apply(beliefs) != beliefs

    def _by_search(
        self, run: TaskRun, target: Sequence[Literal], beliefs: State
    ) -> TaskCall | None:
        library = self.library(self._stack_signatures())
        found = search(beliefs, target, library.models, self.search_depth)
        return found.plan[0].call if found.found and found.plan else None

    def _do(
        self,
        run: TaskRun | None,
        call: TaskCall,
        key: str | None,
        completes: bool,
        instructed: bool = False,
    ) -> Result:
        """Execute a primitive in the world, or push a learned task: "done", "refused" or
        "pushed"."""
        if call.signature not in self.primitive_signatures:
            learned = identity_of(call) in self.tcns
            if not learned:
                self._emit(
                    "error",
                    messages.say(
                        "cannot", phrase=self.phrasing.phrase(call), reason="I don't know how"
                    ),
                )
                return "refused"
            if not self._push(Command(call, "learned"), key, completes, instructed):
                return "refused"
            return "pushed"
        before = self.beliefs
        outcome = self.simulator.execute(call)
        if not outcome.ok:
            self._emit(
                "error",
                messages.say("cannot", phrase=self.phrasing.phrase(call), reason=outcome.reason),
            )
            return "refused"
        self._emit("action", self.phrasing.action(call), call)
        if run is not None:
            run.steps.append(EpisodeStep(call, key, before, instructed))
        return "done"

    def _with_prerequisites(self, run: TaskRun | None, call: TaskCall, key: str | None) -> Result:
        """Do an instructed primitive; first, if its preconditions do not hold yet, what
        makes them hold (approach the fridge before opening it), found by search."""
        primitives = ModelLibrary(self.primitive_models)
        for _ in range(self.search_depth + 1):
            beliefs = self.beliefs
            required = primitives.required(call)
            if required is None or all(lit.holds(beliefs) for lit in required):
                break
            found = search(beliefs, required, primitives.models, self.search_depth)
            if not found.found or not found.plan:
                break
            if self._do(run, found.plan[0].call, key, False) != "done":
                return "refused"
        return self._do(run, call, key, False, instructed=True)

    def _top_level_primitive(self, call: TaskCall) -> None:
        """A primitive commanded outside any task is done as it is, or refused with the
        reason: with no task there is no goal to serve by doing other things first."""
        start = self.beliefs
        scratch = TaskRun(TCN(call.name, self.domain.name, ()), call, {}, start)
        self._do(scratch, call, None, False, instructed=True)
        episode = Episode(call.name, call, start, tuple(scratch.steps), self.beliefs)
        self.memory.record(self.domain.name, episode)

    def _note_proposal(self, run: TaskRun, call: TaskCall) -> None:
        """Keep the instructed subtask with the constraints its own model puts on it."""
        required = self.library().required(call) or ()
        rule = ProposalRule(
            run.tcn.key,
            general_literals(required, run.binding),
            general_call(call, run.binding, {s.var: s.kind for s in run.tcn.slots}),
        )
        if rule not in run.proposals:
            run.proposals.append(rule)

    def _finish(self, run: TaskRun) -> None:
        """The task is over: learn from it, and return to the task that called it."""
        self.stack.remove(run)
        learned = self._learn(run)
        if self.stack:
            parent = self.stack[-1]
            if learned:  # a subtask that did and taught nothing is no step of its parent
                parent.steps.append(
                    EpisodeStep(run.call, run.parent_subgoal, run.start_state, run.instructed)
                )
            if run.advances_parent:
                parent.index += 1
        else:
            self.pending = None
            self._emit("message", messages.say("ready"))

    def _learn(self, run: TaskRun) -> bool:
        """Learn from the run and keep it in memory; False if there was nothing to learn."""
        episode = Episode(run.tcn.key, run.call, run.start_state, tuple(run.steps), self.beliefs)
        if not run.steps and not run.tcn.subgoals and not run.tcn.goal:
            self.memory.record(self.domain.name, episode)
            return False
        library = self.library([*self._stack_signatures(), run.tcn.signature])
        learned = learn_policy(
            run.tcn, episode, run.binding, library, self.search_depth, self.kinds
        )
        tcn = learned.tcn
        pre = learn_preconditions(tcn, episode, run.binding, library)
        if pre is not None and tcn.preconditions is not None:
            # Each run shows conditions enough for the task; what they share is needed.
            pre = tuple(lit for lit in tcn.preconditions if lit in set(pre))
        tcn = replace(tcn, preconditions=pre if pre is not None else tcn.preconditions)
        rules = merge_rules(self.policy, learned.policy)
        proposals = tuple(p for p in run.proposals if p not in self.proposals)
        self.knowledge.keep(Lesson(tcn, rules, proposals, episode))
        return True


def _is_stop(text: str) -> bool:
    try:
        return isinstance(parse(text), StopFrame)
    except ParseFailure:
        return False
