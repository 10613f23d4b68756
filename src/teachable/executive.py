"""The executive: an impasse-driven loop over a stack of task runs.

When the agent lacks knowledge to go on it first reasons internally (the policy it learned,
then a search with its models) and only then asks the instructor: `advance` returns the
question to ask, and the dialog asks it. When a task ends, the executive learns from the
episode (retrospective learning) and keeps the lesson in memory.

Perception happens once per decision cycle: at the start of an utterance (`perceive`) and
after each action in the world. `beliefs` only reads what was perceived last."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace

from teachable.acting import Acting, Asking, Emit, Question, Result
from teachable.deciding import Decider
from teachable.finding import Finder
from teachable.language import messages
from teachable.language.interpret import Command, Goal
from teachable.language.phrasing import Phrasing
from teachable.language.saying import Saying
from teachable.learning.variables import general_call, general_condition
from teachable.memory.knowledge import Knowledge
from teachable.memory.store import Memory
from teachable.memory.working import WorkingMemory
from teachable.mind import Mind
from teachable.reasoning.limits import AGENT_BUDGET
from teachable.reasoning.models import ActionModel
from teachable.tasks import shaping
from teachable.tasks.episode import Episode
from teachable.tasks.graph import sealed
from teachable.tasks.run import Impasse, Satisfied, TaskRun
from teachable.tasks.tcn import END, NEXT, Condition, Signature, Subgoal, identity_of
from teachable.tasks.teaching import Unbound
from teachable.watching import Parked, Trigger, Watching
from teachable.world.atoms import State
from teachable.world.entities import World
from teachable.world.simulator import Simulator

MAX_STEPS = 60  # steps the agent takes on its own before it stops to ask


class Executive(Acting, Watching):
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
        self.categories = {e.id: e.categories for e in world.entities.values()}
        self.stack: list[TaskRun] = []
        self.finished: TaskRun | None = None  # the task that just ended: "The next goal is"
        self.given_up: list[TaskRun] = []  # the lesson "Stop." gave up, for "You are done."
        self.beliefs: State = frozenset()
        self.decider = Decider(knowledge, search_depth, search_budget, self.primitive_signatures)
        self.mind = Mind(knowledge, phrasing.lexicon.values, phrasing.entity, emit)
        self.finder = Finder(simulator, primitive_models, self.perceive)
        self.paused: Callable[[], Asking] | None = None  # what "can you help?" paused
        self.parked: list[Parked] = []  # kept goals, waits for the world, interrupted tasks
        self.triggers: list[Trigger] = []  # "Whenever you see ..., ...", for the session
        self.floor, self.slot = 0, None
        self.saying = Saying(phrasing.lexicon, phrasing, lambda: world.entities)
        self.perceive()

    def perceive(self) -> State:
        """Look at the world and update working memory: the beliefs of this cycle."""
        self.beliefs = self.working_memory.update(self.simulator.perceive())
        return self.beliefs

    def _stack_signatures(self) -> list[Signature]:
        return [r.tcn.signature for r in self.stack]

    # -- what the instructor says -------------------------------------------------------------

    def set_goal(
        self,
        goal: Goal,
        whole: bool = True,
        when: Condition | None = None,
        witness: Mapping[str, str] | None = None,
        keep: bool = False,
    ) -> Question | None:
        """A goal of the task on top of the stack (`keep`: a goal kept, not reached once).
        The paper's "The goal is ..." said of a task with no structure yet is its whole
        goal: it replaces one said before, and what was done before it served it all
        along. Otherwise the goal is the next node of the task's graph: a goal in turn
        ("The next goal is ..."), or a branch ("If ... then the only goal is ...");
        `whole` says the task is over once it holds. `witness` says which thing the goal
        was said of for each variable of the condition."""
        run = self.task_at_hand()
        when = general_condition(when, run.binding)
        static, kinds = self.world.static_state(), self.categories
        if self.working_memory.known:  # a copy of every static fact, only when it adds some
            static = static | self.working_memory.known
        simple = whole and when is None and not run.loops and not keep
        if simple and all(n.perform for n in run.tcn.subgoals):
            shaping.whole_goal(run, goal.literals, goal.phrases, static, kinds)
        else:
            node = shaping.goal_node(run, goal.literals, goal.phrases, static, kinds, witness)
            node = replace(node, when=when, goto=END if whole else NEXT, keep=keep)
            if keep and whole and when is None and run.tcn.goal is None:  # its postcondition
                run.tcn = replace(run.tcn, goal=node.atoms)
            self.see_to(run, when)
            shaping.teach(run, node, shaping.entered_now(run, when, self.beliefs))
        return self.advance()

    def task_at_hand(self) -> TaskRun:
        """The run on top of the stack (a task of its own, not learned, if there is none)."""
        if not self.stack:
            self.stack.append(shaping.anonymous(self.domain, self.beliefs))
        return self.stack[-1]

    def unsee(self) -> None:
        """Forget the states each run has been in: after an instruction they may be revisited."""
        for r in self.stack:
            r.seen.clear()
        self.finder.forget_lost()

    def instruct(
        self,
        command: Command,
        when: Condition | None = None,
        repeat: Condition | None = None,
        witness: Mapping[str, str] | None = None,
    ) -> Asking:
        """Do a command: a primitive now (in the task at hand, if any), or start a task.
        "refused" when a learned task cannot start here (the reason is said). In a task, the
        command is a step of it: a node of its graph, entered now if `when` holds now (and
        if it is not the other branch of one that was). `repeat` makes it a loop of one
        step ("... three times", "... until ...", "every can"); `witness` says which thing
        the command was said of for each variable of a condition."""
        # A learned task asked for again while its rerun waits at an impasse for a step (not
        # for an answer or for help) is the new request, never a step of itself.
        asked = identity_of(command.call)
        impasse = self.paused is None and self.finder.waiting is None and self.mind.asked is None
        stuck = [r for r in self.stack if impasse and not r.lesson and r.tcn.identity == asked]
        if command.kind == "learned" and stuck:
            old, new = (self.phrasing.phrase(c) for c in (stuck[0].call, command.call))
            self.emit("message", messages.say("stopped_for", old=old, new=new), None)
            self.stop()
        run = self.stack[-1] if self.stack else None
        if run is None and when is None and repeat is None and not self.mind.knows(command.call):
            if command.kind == "primitive":
                return self._top_level_primitive(command.call)
            return self._step(None, command, None, False)
        at_hand = run.current() if run is not None else None
        if run is not None and at_hand is not None and when is None and repeat is None:
            # Said at an impasse of the node at hand: a step towards it, as in the paper.
            return self._step(run, command, at_hand.tag, False)
        run = self.task_at_hand()
        when, repeat = general_condition(when, run.binding), general_condition(repeat, run.binding)
        if repeat is not None:
            shaping.begin_loop(run, repeat, witness)
            if repeat.after:  # "for ten minutes": from now
                run.reached[run.loops[-1]] = self.now
        if when is not None and when.wait and when.timed:  # "At 8:15, ...": wait for it
            self.wait_until(run.due(Subgoal(when=when), self.now))
        self.see_to(run, when)
        now = shaping.entered_now(run, when, self.beliefs, self.now)
        general = general_call(command.call, {**(witness or {}), **run.binding})
        before = shaping.Untaught.of(run) if when is None and repeat is None else None
        taught = shaping.teach(run, Subgoal(perform=general, when=when), now)
        if repeat is not None:
            run.closing.add(run.loops[-1])
        if not now or (repeat is not None and repeat.each and command.kind != "new"):
            return self.advance()  # "every block": each member in turn, as the loop takes it
        return self._step(run, command, taught.tag, True, before)

    def _step(
        self,
        run: TaskRun | None,
        command: Command,
        tag: str | None,
        node: bool,
        untaught: shaping.Untaught | None = None,
    ) -> Asking:
        """Do an instructed subtask in the run (marking its steps with `tag`); `node` says
        it is a node of the run's graph, done once the subtask is. A step taught now that
        the world refuses (`untaught`: the task as it was before it) is not kept: the reason
        is said, and what to do next is asked again."""
        if command.kind != "primitive":
            if not self._push(command, tag, node, True):
                return "refused"
            return self.advance()
        assert run is not None
        proposals = len(run.proposals)
        self._note_proposal(run, command.call)
        result = self._with_prerequisites(run, command.call, tag)
        if result in ("asked", "help"):
            return self._paused(result, lambda: self._step(run, command, tag, node, untaught))
        if result == "refused" and untaught is not None:
            untaught.restore(run)
            del run.proposals[proposals:]
            return self.advance()
        done = run.current()
        if node and done is not None:
            run.go(done.goto)
        return self.advance()

    def answer(self, value: str | None) -> Question | None:
        """The answer to the question a step asked ("Where should I store it?")."""
        run, node, asking = self.stack[-1], self.stack[-1].current(), self.mind.asking
        if asking is not None:  # the ask step: a node of its own, or a step towards one
            self.mind.answered(run, asking, value)
        if node is not None and node.perform is not None and node.perform.name == "ask":
            run.go(node.goto)
        return self.advance()

    def helped(self, known: bool) -> Question | None:
        """ "I can't find the apple, can you help?" answered: told where it is (believed
        already), or "I don't know" (a find of it is refused). The paused work goes on."""
        self.finder.answered(known)
        self.mind.asked, resume, self.paused = None, self.paused or self.advance, None
        return None if (question := resume()) == "refused" else question

    def _paused(self, result: Result, resume: Callable[[], Asking]) -> Question:
        """The question a step asked: "answer" (an ask step), or "help" (and what it paused)."""
        self.paused = resume if result == "help" else self.paused
        return "help" if result == "help" else "answer"

    def taken_up(self) -> bool:
        """ "Stop." then "You are done.": the lesson given up is taken up again, to end it."""
        self.stack, self.given_up = self.stack or self.given_up, []
        return bool(self.stack)

    def done(self) -> Question | None:
        """ "You are done.": the task on top ends now (or the body of the loop being taught)."""
        run = self.stack[-1]
        if run.loops:  # "You are done." with the body of a loop: the loop is complete
            shaping.end_loop(run)
            return self.advance()
        self.finish(run)
        return self.advance()

    def stop(self) -> TaskRun | None:
        """Give up every task at hand, learning nothing from them; the outermost is returned.
        A lesson of a new task that taught something, given up, is kept aside for "You are
        done." said next (`taken_up`)."""
        top, self.finished = (self.stack[0] if self.stack else None), None
        taught = top is not None and top.lesson and bool(top.steps or top.tcn.subgoals)
        taught = taught and top is not None and top.tcn.identity not in self.knowledge.tcns
        self.given_up = list(self.stack) if taught else []
        self.stack.clear()
        self.finder.waiting, self.paused = None, None
        return top

    # -- running tasks -----------------------------------------------------------------------

    def _push(
        self, command: Command, parent_key: str | None, advances: bool, instructed: bool
    ) -> bool:
        """Start a task run; False (with the reason said) if a slot cannot be filled here."""
        call, new = command.call, command.kind == "new"
        relations = self.phrasing.lexicon.relations
        run = shaping.started(call, new, self.knowledge.tcns, self.beliefs, relations, self.domain)
        if isinstance(run, Unbound):
            what, phrase = " ".join(run.slot.description), self.phrasing.phrase(call)
            self.emit("error", messages.say("no_such", what=what, phrase=phrase), None)
            return False
        run.parent_subgoal, run.advances_parent, run.instructed = parent_key, advances, instructed
        self.decider.note(call, self.stack, self.beliefs, instructed)
        self.stack.append(run)
        return True

    def advance(self, floor: int = 0) -> Question | None:
        """Work on the task on top of the stack until it needs the instructor: the question
        to ask, or None when every task above `floor` is over (or waits: a kept goal that
        holds, a loop waiting for the world). The task goes from node to node of its goal
        graph; a node's condition is tested once, when the node is reached."""
        taken, self.floor = 0, floor
        while len(self.stack) > floor:
            if self.triggers and self._fire():
                continue
            run = self.stack[-1]
            subgoals = run.subgoals()
            if run.index >= len(subgoals):
                question = self._at_end(run)
                if question is not None:
                    return question
                continue
            if taken >= MAX_STEPS:
                self.emit("message", messages.say("circles", count=taken), None)
                return "next"
            node = subgoals[run.index]
            beliefs = self.beliefs
            at, owner = shaping.owner(subgoals, node)
            if run.entered != owner.id:
                if node.empty and self._idle(run, node, beliefs):
                    return None  # a pass changed nothing: it waits for the world
                self._waits(run, owner)
                self.see_to(run, owner.when)
                if not run.passes(owner, self.beliefs, self.now):
                    run.heads.pop(owner.id, None)
                    run.index = at
                    run.go(owner.otherwise)
                    continue
                run.entered = owner.id
                if node.empty:
                    run.seen.clear()  # a loop's head: a new pass may see the same states
                else:
                    run.entered_any = True
            if node.perform is None and not node.empty:
                if (run.index, beliefs) in run.seen:
                    self.emit("message", messages.say("loop"), None)
                    return "next"
                run.seen.add((run.index, beliefs))
            decision = self.decider.decide(run, node, beliefs, self._stack_signatures())
            if isinstance(decision, Satisfied):
                if node.keep:  # a kept goal holds: watch it
                    self.keeping(run, node)
                    continue
                if node.goto == END:
                    run.open = False  # "the only goal" holds: the task is over
                run.go(node.goto)
                continue
            if isinstance(decision, Impasse):
                if decision.unknown and decision.unknown not in run.unknown_said:
                    run.unknown_said.add(decision.unknown)  # said once, not after every step
                    self.emit("error", messages.say("unknown_goal", name=decision.unknown), None)
                if run.reflex:  # a trigger's response that cannot go on is given up
                    self.stack.remove(run)
                    continue
                return "next"
            taken += 1
            result = self._do(run, decision.call, node.tag, decision.completes)
            if result == "refused":
                if run.reflex:
                    self.stack.remove(run)
                    continue
                return "next"
            if result in ("asked", "help"):
                return self._paused(result, self.advance)
            if result == "done" and decision.completes:
                run.go(node.goto)
        return None

    def _at_end(self, run: TaskRun) -> Question | None:
        """The run has no node left: a loop's body said in one sentence closes; a task being
        taught asks what comes next; a learned task none of whose goal branches applied met
        a case it was not taught, and asks; any other ends (None)."""
        if run.loops and run.loops[-1] in run.closing:
            shaping.end_loop(run)
            return None
        nodes = run.subgoals()
        if run.open and not (run.anonymous and not run.loops):
            if not nodes and not run.steps:
                return "goal"
            return "more" if any(n.atoms for n in nodes) else "next"
        if any(n.when and n.atoms for n in nodes) and not (run.entered_any or run.anonymous):
            run.open = True
            return "more"
        self.finish(run)
        return None

    def finish(self, run: TaskRun) -> None:
        """The task is over: learn from it, and return to the task that called it."""
        self.stack.remove(run)
        run.tcn = replace(run.tcn, subgoals=sealed(run.tcn.subgoals))
        learned = False if run.anonymous else self._learn(run)
        self.finished = None if self.stack or run.anonymous else run
        if self.stack:
            shaping.subtask_over(self.stack[-1], run, learned)
        else:
            self.emit("message", messages.say("ready"), None)

    def learn_so_far(self, run: TaskRun) -> None:
        run.tcn = replace(run.tcn, subgoals=sealed(run.tcn.subgoals))
        self._learn(run)

    def _learn(self, run: TaskRun) -> bool:
        """Learn from the run and keep it in memory; False if there was nothing to learn."""
        episode = Episode(run.tcn.key, run.call, run.start_state, tuple(run.steps), self.beliefs)
        if not run.steps and not run.tcn.subgoals and not run.tcn.goal:
            self.knowledge.record(episode)
            return False
        exclude = [*self._stack_signatures(), run.tcn.signature]
        kept = self.knowledge.learn(
            run.tcn, episode, run.binding, exclude, self.search_depth, self.kinds,
            run.proposals, self.search_budget,
        )  # fmt: skip
        phrase, error = self.phrasing.phrase(run.call), self.knowledge.write_error
        said = messages.kept(kept, phrase, self.memory.read_only, error)  # when not (yet) kept
        if said is not None:
            self.emit(*said, None)
        return True
