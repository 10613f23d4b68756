"""The executive's hands: doing one subtask, in the world or in the agent's mind, or
starting the learned task it names; an instructed primitive after what its preconditions
need; a primitive commanded outside any task; going to see what a condition is about.

`Acting` is the half of the `Executive` (executive.py) that acts; the other half follows
the goal graph and decides what to do."""

from __future__ import annotations

import abc
import typing
from collections.abc import Callable, Sequence

from teachable.deciding import Decider
from teachable.finding import Finder
from teachable.language import messages
from teachable.language.english import english
from teachable.language.interpret import Command
from teachable.language.phrasing import Phrasing
from teachable.language.saying import Saying
from teachable.learning.variables import proposal
from teachable.memory.knowledge import Knowledge
from teachable.mind import Mind
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import ActionModel
from teachable.tasks.episode import Episode, EpisodeStep
from teachable.tasks.reasons import Reason
from teachable.tasks.run import TaskRun
from teachable.tasks.tcn import TCN, Condition, Signature, identity_of
from teachable.world.atoms import Literal, State
from teachable.world.calls import TaskCall

Result = typing.Literal["done", "refused", "pushed", "asked", "help"]  # what became of a subtask
# "What is the goal...?", "What do I do next?", "What is the next goal or subtask of ...?"
Question = typing.Literal["goal", "next", "more", "answer", "help"]  # a step's; "can you help?"
Asking = Question | typing.Literal["refused"] | None  # what an instruction comes to
Emit = Callable[[str, str, TaskCall | None], None]  # kind, text, the primitive of an action


class Acting(abc.ABC):
    """Doing subtasks; the executive's state it works on is declared here."""

    domain: str
    knowledge: Knowledge
    primitive_models: tuple[ActionModel, ...]
    primitive_signatures: frozenset[Signature]
    phrasing: Phrasing
    search_depth: int
    emit: Emit
    beliefs: State
    decider: Decider
    mind: Mind
    finder: Finder
    saying: Saying
    stack: list[TaskRun]

    @abc.abstractmethod
    def perceive(self) -> State:
        """Look at the world: the beliefs after an action."""

    @abc.abstractmethod
    def _push(
        self, command: Command, parent_key: str | None, advances: bool, instructed: bool
    ) -> bool:
        """Start a run of a learned task on the stack."""

    @abc.abstractmethod
    def _paused(self, result: Result, resume: Callable[[], Asking]) -> Question:
        """The question a step asked, and the work it paused."""

    def see_to(self, run: TaskRun, when: Condition | None) -> None:
        """A condition about what the agent has not seen is not taken as false: it goes and
        sees first, and says so ("If David is in the main office ...", David not seen)."""
        if when is None or when.timed or when.times or not when.literals:
            return
        literals = [lit.substitute(run.binding) for lit in when.literals]
        unknown = self.finder.unknown(literals, self.beliefs)
        if not unknown:
            return
        said = [Literal(lit.atom) for lit in unknown]  # "whether David is in the kitchen"
        some = english().explaining.any_of("default")  # "whether something is on the desk"
        names = {x: some for lit in said for x in lit.atom.args if x.startswith("?")}
        self.emit("message", messages.say("go_see", what=self.saying.clauses(said, names)), None)
        self.go_see(unknown)
        for lit in self.finder.unknown(said, self.beliefs, again=True):
            what = self.saying.clause(lit, names)
            self.emit("message", messages.say("not_seen_so", what=what), None)

    def go_see(self, literals: Sequence[Literal]) -> None:
        said = tuple(Literal(lit.atom) for lit in literals)
        why = Reason("seeing", target=said)  # to see whether they hold

        def moved(call: TaskCall, before: State) -> None:  # its own action, reported
            self.decider.journal.note(call, self.stack, before, False, why)
            self.emit("action", self.phrasing.action(call), call)

        self.finder.look(literals, self.beliefs, moved)
        self.perceive()

    def _do(
        self,
        run: TaskRun | None,
        call: TaskCall,
        key: str | None,
        completes: bool,
        instructed: bool = False,
    ) -> Result:
        """Execute a primitive in the world (or in the agent's mind), or push a learned task."""
        unknown = [a.value[1:].replace("-", " ") for a in call.args if a.value.startswith("?")]
        if unknown:  # "I don't know." was the answer: a value the step needs is not known
            self.emit("error", messages.say("unknown_value", name=unknown[0]), None)
            return "refused"
        if run is not None and self.mind.knows(call):
            done = self.mind.do(run, call, self.beliefs)
            if done != "refused":
                run.steps.append(EpisodeStep(call, key, self.beliefs, instructed))
            return done
        if call.signature not in self.primitive_signatures:
            if identity_of(call) not in self.knowledge.tcns:
                self.emit("error", self._cannot(call, "I don't know how"), None)
                return "refused"
            if not self._push(Command(call, "learned"), key, completes, instructed):
                return "refused"
            return "pushed"
        before = self.beliefs
        outcome = self.finder.execute(call, before)  # a find looks for its thing
        if outcome.missing:  # nowhere to be seen: "I can't find the apple, can you help?"
            self.mind.put(messages.say("find_help", what=self.phrasing.entity(outcome.missing)))
            return "help"
        if not outcome.ok:
            if outcome.reason:
                self.emit("error", self._cannot(call, outcome.reason), None)
            return "refused"
        self.perceive()
        self.decider.note(call, self.stack, before, instructed)
        self.emit("action", self.phrasing.action(call), call)
        if run is not None:
            run.steps.append(EpisodeStep(call, key, before, instructed, tuple(run.binding.items())))
        return "done"

    def _cannot(self, call: TaskCall, why: str) -> str:
        return messages.say("cannot", phrase=self.phrasing.phrase(call), reason=why)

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
            helper = self.decider.planned(required, primitives.planning, beliefs, call)
            if helper is None:
                break
            if (result := self._do(run, helper, key, False)) != "done":
                return "help" if result == "help" else "refused"
        return self._do(run, call, key, False, instructed=True)

    def _top_level_primitive(self, call: TaskCall) -> Question | None:
        """A primitive commanded outside any task is done, after what its preconditions
        need (approach the pantry before opening it), or refused with the reason."""
        start = self.beliefs
        scratch = TaskRun(TCN(call.name, self.domain, ()), call, {}, start)
        if self._with_prerequisites(scratch, call, None) == "help":
            return self._paused("help", lambda: self._top_level_primitive(call))
        self.knowledge.record(Episode(call.name, call, start, tuple(scratch.steps), self.beliefs))
        return None

    def _note_proposal(self, run: TaskRun, call: TaskCall) -> None:
        """Keep the instructed subtask with the constraints its own model puts on it."""
        kinds = {s.var: s.kind for s in run.tcn.slots}
        required = self.knowledge.library().required(call)
        rule = proposal(run.tcn.key, required, call, run.binding, kinds)
        if rule not in run.proposals:
            run.proposals.append(rule)
