"""The executive: an impasse-driven loop over a stack of task runs.

When the agent lacks knowledge to go on it first reasons internally (the policy it learned,
then a search with its models) and only then asks the instructor: `advance` returns the
question to ask, and the dialog asks it. When a task ends, the executive learns from the
episode (retrospective learning) and keeps the lesson in memory.

Perception happens once per decision cycle: at the start of an utterance (`perceive`) and
after each action in the world. `beliefs` only reads what was perceived last."""

from __future__ import annotations

import typing
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

from teachable.language import messages
from teachable.language.interpret import Command, Goal
from teachable.language.phrasing import Phrasing
from teachable.learning.variables import general_call, general_literals
from teachable.memory.knowledge import Kept, Knowledge
from teachable.memory.store import Memory
from teachable.memory.working import WorkingMemory
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.limits import AGENT_BUDGET
from teachable.reasoning.match import match
from teachable.reasoning.models import ActionModel, Step
from teachable.tasks.episode import Episode, EpisodeStep
from teachable.tasks.rules import ProposalRule
from teachable.tasks.run import Act, Decision, Impasse, Satisfied, TaskRun
from teachable.tasks.tcn import TCN, Signature, Subgoal, identity_of
from teachable.tasks.teaching import Unbound, add_goal, elaborate, new_tcn
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall
from teachable.world.entities import World
from teachable.world.simulator import Simulator

MAX_STEPS = 60  # steps the agent takes on its own before it stops to ask
Result = typing.Literal["done", "refused", "pushed"]  # what became of a subtask it did
Question = typing.Literal["goal", "next"]  # "What is the goal...?", "What do I do next?"
Emit = Callable[[str, str, TaskCall | None], None]  # kind, text, the primitive of an action


@dataclass(frozen=True, slots=True)
class Plan:
    """The rest of a plan being followed: to this target with these models, from the state
    its last step was to lead to (empty: nothing to follow)."""

    target: tuple[Literal, ...]
    models: tuple[ActionModel, ...]
    expected: State
    steps: tuple[Step, ...]

    def __bool__(self) -> bool:
        return bool(self.steps)


class Executive:
    """The task stack and the decision cycle over it, in one world, with one memory."""

    def __init__(
        self,
        world: World,
        domain: str,
        simulator: Simulator,
        knowledge: Knowledge,
        memory: Memory,
        primitive_models: tuple[ActionModel, ...],
        phrasing: Phrasing,
        kinds: Mapping[str, tuple[str, ...]],
        search_depth: int,
        emit: Emit,
        search_budget: int = AGENT_BUDGET,
    ) -> None:
        self.world = world
        self.domain = domain
        self.simulator = simulator
        self.knowledge = knowledge
        self.memory = memory
        self.primitive_models = primitive_models
        self.primitive_signatures = frozenset(m.signature for m in primitive_models)
        self.phrasing = phrasing
        self.kinds = kinds
        self.search_depth = search_depth
        self.search_budget = search_budget  # states one search may expand
        self.emit = emit
        self.working_memory = WorkingMemory(world.static_state())
        self.stack: list[TaskRun] = []
        self.beliefs: State = frozenset()
        self.plan: Plan | None = None
        self.perceive()

    def perceive(self) -> State:
        """Look at the world and update working memory: the beliefs of this cycle."""
        self.beliefs = self.working_memory.update(self.simulator.perceive())
        return self.beliefs

    def library(self, exclude: Sequence[Signature] = ()) -> ModelLibrary:
        return self.knowledge.library(exclude)

    def _stack_signatures(self) -> list[Signature]:
        return [r.tcn.signature for r in self.stack]

    # -- what the instructor says -------------------------------------------------------------

    def set_goal(self, goal: Goal) -> Question | None:
        """The goal of the task on top of the stack (it replaces one said before)."""
        run = self.stack[-1]
        tcn, binding = add_goal(
            replace(run.tcn, subgoals=()),
            run.binding,
            goal.literals,
            goal.phrases,
            self.world.static_state(),
            {e.id: e.categories for e in self.world.entities.values()},
        )
        run.tcn, run.binding, run.index = tcn, binding, 0
        run.seen.clear()
        # What was done before the goal was given served the goal all along.
        key = run.current_key()
        run.steps = [s if s.subgoal is not None else replace(s, subgoal=key) for s in run.steps]
        return self.advance()

    def unsee(self) -> None:
        """Forget the states each run has been in: after an instruction (new knowledge)
        they may be revisited without going in circles."""
        for r in self.stack:
            r.seen.clear()

    def instruct(self, command: Command) -> Question | typing.Literal["refused"] | None:
        """Do a command: a primitive now (in the task at hand, if any), or start a task.
        "refused" when a learned task cannot start here (the reason is said)."""
        run = self.stack[-1] if self.stack else None
        if command.kind == "primitive":
            if run is None:
                self._top_level_primitive(command.call)
                return None
            self._note_proposal(run, command.call)
            self._with_prerequisites(run, command.call, run.current_key())
            return self.advance()
        if not self._push(command, run.current_key() if run else None, False, True):
            return "refused"
        return self.advance()

    def done(self) -> Question | None:
        """ "You are done.": the task on top ends now."""
        self.finish(self.stack[-1])
        return self.advance()

    def stop(self) -> TaskRun:
        """Give up every task at hand, learning nothing from them; the outermost is returned."""
        top = self.stack[0]
        self.stack.clear()
        return top

    # -- running tasks -----------------------------------------------------------------------

    def _push(
        self, command: Command, parent_key: str | None, advances: bool, instructed: bool
    ) -> bool:
        """Start a task run on top of the stack; False (with the reason said) if a slot
        cannot be filled here."""
        beliefs = self.beliefs
        if command.kind == "new":
            tcn, binding = new_tcn(command.call, self.domain)
        else:
            tcn = self.knowledge.tcns[identity_of(command.call)]
            bound = elaborate(tcn, command.call, beliefs)
            if isinstance(bound, Unbound):
                what = " ".join(bound.slot.description)
                phrase = self.phrasing.phrase(command.call)
                self.emit("error", messages.say("no_such", what=what, phrase=phrase), None)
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

    def advance(self) -> Question | None:
        """Work on the task on top of the stack until it needs the instructor: the question
        to ask, or None when every task is over."""
        taken = 0
        while self.stack:
            run = self.stack[-1]
            subgoals = run.subgoals()
            if not subgoals:
                return "goal" if not run.steps else "next"
            if run.index >= len(subgoals):
                self.finish(run)
                continue
            if taken >= MAX_STEPS:
                self.emit("message", messages.say("circles", count=taken), None)
                return "next"
            subgoal = subgoals[run.index]
            beliefs = self.beliefs
            if subgoal.perform is None:
                if (run.index, beliefs) in run.seen:
                    self.emit("message", messages.say("loop"), None)
                    return "next"
                run.seen.add((run.index, beliefs))
            decision = self.decide(run, subgoal, beliefs)
            if isinstance(decision, Satisfied):
                run.index += 1
                continue
            if isinstance(decision, Impasse):
                return "next"
            taken += 1
            result = self._do(run, decision.call, subgoal.key(), decision.completes)
            if result == "refused":
                return "next"
            if result == "done" and decision.completes:
                run.index += 1
        return None

    def decide(self, run: TaskRun, subgoal: Subgoal, beliefs: State) -> Decision:
        """The next subtask for the current subgoal: by policy, then by search."""
        key = subgoal.key()
        if subgoal.perform is None:
            if run.holds(subgoal, beliefs):
                return Satisfied()
            target = tuple(lit.substitute(run.binding) for lit in subgoal.atoms)
            call = self._by_policy(run, key, beliefs) or self._by_search(target, beliefs)
            return Act(call, False) if call else Impasse()
        wanted = subgoal.perform.substitute(run.binding)
        seen_before = [lit.substitute(run.binding) for lit in subgoal.expect]
        if seen_before and all(lit.holds(beliefs) for lit in seen_before):
            return Satisfied()  # what performing it brought about last time holds already
        if self.library().achieved(wanted, beliefs):
            return Satisfied()  # e.g. go to the main office when already there
        required = self.library().required(wanted)
        if required is None or all(lit.holds(beliefs) for lit in required):
            return Act(wanted, True)
        helper = self._by_policy(run, key, beliefs) or self._by_search(required, beliefs)
        return Act(helper, False) if helper else Act(wanted, True)

    def _by_policy(self, run: TaskRun, key: str, beliefs: State) -> TaskCall | None:
        """The applicable policy rule nearest the subgoal."""
        best: tuple[int, str, TaskCall] | None = None
        for rule in self.knowledge.policy_of(run.tcn.key):
            if rule.subgoal != key:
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

    def _by_search(self, target: Sequence[Literal], beliefs: State) -> TaskCall | None:
        return self._planned(target, self.library(self._stack_signatures()).planning, beliefs)

    def _planned(
        self, target: Sequence[Literal], models: Sequence[ActionModel], beliefs: State
    ) -> TaskCall | None:
        """The first step of a plan to the target: the next one of the plan being followed
        while the world does what the models predicted (same target and models, and the
        beliefs are the state its last step was to lead to), else of a new search."""
        goal, usable, plan = tuple(target), tuple(models), self.plan
        if not plan or (plan.target, plan.models, plan.expected) != (goal, usable, beliefs):
            from teachable.reasoning.search import search  # on first use: start-up is faster

            found = search(beliefs, goal, usable, self.search_depth, self.search_budget)
            plan = Plan(goal, usable, beliefs, found.plan) if found.found else None
        if not plan:
            self.plan = None
            return None
        step = plan.steps[0]
        self.plan = Plan(goal, usable, step.apply(beliefs), plan.steps[1:])
        return step.call

    def _do(
        self,
        run: TaskRun | None,
        call: TaskCall,
        key: str | None,
        completes: bool,
        instructed: bool = False,
    ) -> Result:
        """Execute a primitive in the world, or push a learned task."""
        if call.signature not in self.primitive_signatures:
            if identity_of(call) not in self.knowledge.tcns:
                reason = "I don't know how"
                self.emit("error", self._cannot(call, reason), None)
                return "refused"
            if not self._push(Command(call, "learned"), key, completes, instructed):
                return "refused"
            return "pushed"
        before = self.beliefs
        outcome = self.simulator.execute(call)
        if not outcome.ok:
            self.emit("error", self._cannot(call, outcome.reason), None)
            return "refused"
        self.perceive()
        self.emit("action", self.phrasing.action(call), call)
        if run is not None:
            run.steps.append(EpisodeStep(call, key, before, instructed))
        return "done"

    def _cannot(self, call: TaskCall, reason: str) -> str:
        return messages.say("cannot", phrase=self.phrasing.phrase(call), reason=reason)

    def _with_prerequisites(self, run: TaskRun | None, call: TaskCall, key: str | None) -> Result:
        """Do an instructed primitive; first, if its preconditions do not hold yet, what
        makes them hold (approach the fridge before opening it), found by search."""
        primitives = ModelLibrary(self.primitive_models)
        if primitives.achieved(call, self.beliefs):  # "Close the fridge." when it is closed
            return self._do(run, call, key, False, instructed=True)
        for _ in range(self.search_depth + 1):
            beliefs = self.beliefs
            required = primitives.required(call)
            if required is None or all(lit.holds(beliefs) for lit in required):
                break
            helper = self._planned(required, primitives.planning, beliefs)
            if helper is None:
                break
            if self._do(run, helper, key, False) != "done":
                return "refused"
        return self._do(run, call, key, False, instructed=True)

    def _top_level_primitive(self, call: TaskCall) -> None:
        """A primitive commanded outside any task is done, after what its preconditions
        need (approach the pantry before opening it), or refused with the reason."""
        start = self.beliefs
        scratch = TaskRun(TCN(call.name, self.domain, ()), call, {}, start)
        self._with_prerequisites(scratch, call, None)
        episode = Episode(call.name, call, start, tuple(scratch.steps), self.beliefs)
        self.knowledge.record(episode)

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

    def finish(self, run: TaskRun) -> None:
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
            self.emit("message", messages.say("ready"), None)

    def _learn(self, run: TaskRun) -> bool:
        """Learn from the run and keep it in memory; False if there was nothing to learn."""
        episode = Episode(run.tcn.key, run.call, run.start_state, tuple(run.steps), self.beliefs)
        if not run.steps and not run.tcn.subgoals and not run.tcn.goal:
            self.knowledge.record(episode)
            return False
        from teachable.learning.lesson import learn  # on first use: start-up is faster

        library = self.library([*self._stack_signatures(), run.tcn.signature])
        lesson = learn(
            run.tcn,
            episode,
            run.binding,
            library,
            self.search_depth,
            self.kinds,
            self.knowledge.policy_of(run.tcn.key),  # the lesson's rules are all of its task
            self.knowledge.proposals_of(run.tcn.key),
            run.proposals,
            self.search_budget,
        )
        self._say_kept(self.knowledge.keep(lesson), run.call)
        return True

    def _say_kept(self, kept: Kept, call: TaskCall) -> None:
        """Tell the instructor when a lesson is not (yet) in the memory file."""
        phrase = self.phrasing.phrase(call)
        if kept is Kept.WAITING:
            self.emit("message", messages.say("memory_busy", phrase=phrase), None)
        elif kept is Kept.UNSAVED and self.memory.read_only:
            self.emit("message", messages.say("memory_read_only", phrase=phrase), None)
        elif kept is Kept.UNSAVED:
            error = self.knowledge.write_error or "the write failed"
            self.emit("error", messages.say("memory_failed", phrase=phrase, error=error), None)
