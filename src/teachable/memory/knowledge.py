"""What the agent has learned in its domain: the TCNs, the policy and proposal rules, and the
action models they give, read from the memory at start and kept in step with it.

A lesson is known at once; writing it to the memory file may have to wait (another process
holds the file locked): such lessons are kept in order and written at the next chance, and
the caller is told which happened. With a read-only memory, lessons are known only while the
agent runs.

The rules are read when first needed, those of one task when that task is: a memory of
thousands of tasks starts without decoding them. What is read is what the file held when it
was loaded (the rules numbered up to the last one then), with the lessons kept since."""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterable, Mapping, Sequence
from contextlib import suppress
from dataclasses import dataclass, replace

from teachable.errors import MemoryBusy, MemoryFileError
from teachable.learning.hierarchy import task_model
from teachable.memory import codec
from teachable.memory.learned import LearnedTasks
from teachable.memory.relevant import LearnedModels
from teachable.memory.store import Memory
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import ActionModel
from teachable.tasks.describe import describe
from teachable.tasks.editing import Change, Kind, Version
from teachable.tasks.episode import Episode, Lesson
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN, Signature
from teachable.world.atoms import Atom


class Kept(enum.Enum):
    """What became of a lesson in the memory file."""

    SAVED = "saved"
    WAITING = "waiting"  # the file is locked: it will be written later
    UNSAVED = "unsaved"  # read-only, or the write failed: known only while the agent runs


class Knowledge:
    def __init__(
        self, memory: Memory, domain: str, primitives: tuple[ActionModel, ...], world: str = ""
    ) -> None:
        self.memory = memory
        self.domain = domain
        self.world = world  # the world whose things the facts told are about
        self.primitives = primitives  # the primitives' models, as this agent knows them
        self.tcns = LearnedTasks()
        self._policy: list[PolicyRule] | None = None  # all of them, once asked for
        self._proposals: list[ProposalRule] | None = None
        self._kept_policy: list[PolicyRule] = []  # the rules of the lessons kept since loading
        self._kept_proposals: list[ProposalRule] = []
        self._upto = 0  # the last rule the file held when it was loaded
        self.waiting: list[Lesson] = []  # known, not yet written: the file was locked
        self.write_error: str | None = None  # why the last write failed for good
        self._library: ModelLibrary | None = None
        self._excluding: dict[tuple[Signature, ...], ModelLibrary] = {}
        self.reload()

    def reload(self) -> None:
        """Read the learned tasks and rules of the domain from memory."""
        self.tcns = LearnedTasks(self.memory, self.domain)  # an index: TCNs read when used
        self._upto = self.memory.last_rule()
        self._policy, self._proposals = None, None
        self._kept_policy, self._kept_proposals = [], []
        self.synonyms: dict[str, str] = self.memory.synonyms(self.domain)
        self.facts: set[Atom] = set(self.memory.facts(self.domain, self.world))
        self.changes: list[Change] = self.memory.changes(self.domain)
        self.replacing: dict[str, Replacing] = {}  # tasks whose next lesson is a change
        self._forget_indexes()

    def _forget_indexes(self) -> None:
        self._library = None
        self._policy_by_task: dict[str, list[PolicyRule]] = {}
        self._proposals_by_task: dict[str, list[ProposalRule]] = {}

    @property
    def policy(self) -> list[PolicyRule]:
        """Every policy rule of the domain, in the order they were learned."""
        if self._policy is None:
            self._policy = self.memory.policy(self.domain, upto=self._upto) + self._kept_policy
        return self._policy

    @property
    def proposals(self) -> list[ProposalRule]:
        if self._proposals is None:
            found = self.memory.proposals(self.domain, upto=self._upto)
            self._proposals = found + self._kept_proposals
        return self._proposals

    def library(self, exclude: Iterable[Signature] = ()) -> ModelLibrary:
        """The models to plan with: the primitives', and those of the learned tasks (but
        the excluded ones: a task may not plan with itself or its callers)."""
        if self._library is None:
            learned = LearnedModels(self.tcns, task_model)  # made as they are asked for
            self._library = ModelLibrary(self.primitives, learned)
            self._excluding.clear()
        exclude = tuple(exclude)
        if not exclude:
            return self._library
        found = self._excluding.get(exclude)
        if found is None:  # kept, so that what a library works out once is reused
            found = self._excluding[exclude] = self._library.excluding(exclude)
        return found

    def policy_of(self, task: str) -> list[PolicyRule]:
        """The policy rules of one task, in the order they were learned (none while it is
        taught anew: what it is replacing is not used)."""
        if task in self.replacing and self.replacing[task].fresh:
            return []
        found = self._policy_by_task.get(task)
        if found is None:
            if self._policy is not None:
                found = [r for r in self._policy if r.task == task]
            else:
                found = self.memory.policy(self.domain, task, self._upto)
                found += [r for r in self._kept_policy if r.task == task]
            self._policy_by_task[task] = found
        return found

    def proposals_of(self, task: str) -> list[ProposalRule]:
        if task in self.replacing and self.replacing[task].fresh:
            return []
        found = self._proposals_by_task.get(task)
        if found is None:
            if self._proposals is not None:
                found = [r for r in self._proposals if r.task == task]
            else:
                found = self.memory.proposals(self.domain, task, self._upto)
                found += [r for r in self._kept_proposals if r.task == task]
            self._proposals_by_task[task] = found
        return found

    def learn(
        self,
        tcn: TCN,
        episode: Episode,
        binding: Mapping[str, str],
        exclude: Iterable[Signature],
        depth: int,
        kinds: Mapping[str, tuple[str, ...]],
        proposals: Sequence[ProposalRule],
        budget: int,
    ) -> Kept:
        """Learn from an episode of the task (retrospective learning, with the learned tasks
        but those in `exclude` as models) and keep the lesson."""
        from teachable.learning.lesson import learn  # on first use: start-up is faster

        lesson = learn(
            tcn,
            episode,
            binding,
            self.library(exclude),
            depth,
            kinds,
            self.policy_of(tcn.key),  # the lesson's rules are all of its task
            self.proposals_of(tcn.key),
            proposals,
            budget,
        )
        change = self.replacing.pop(tcn.key, None)
        if change is None:
            return self.keep(lesson)
        old = self.version(tcn.name, tcn.key)  # taught anew: the lesson replaces it all
        policy, proposals = lesson.policy, lesson.proposals
        if not change.fresh:  # a goal for one case: the rules of the others stay
            policy, proposals = (*old.policy, *policy), (*old.proposals, *proposals)
        new = Version((lesson.tcn,), policy, proposals, old.synonyms)
        kept = self.revise(Change(tcn.name, change.kind, change.said, old, new))
        self.record(lesson.episode)
        return kept

    def forget(self, name: str, said: str = "") -> Kept:
        """Forget the learned task (every form of it), its rules and its words: a change
        kept in memory, which can be undone."""
        return self.revise(Change(name, "forget", said, self.version(name), Version()))

    # -- changes -----------------------------------------------------------------------------

    def version(self, name: str, key: str | None = None) -> Version:
        """What is known of the task `name` (of its form `key` only, if given)."""
        named = sorted(self.tcns.named(name), key=lambda t: t.key)
        tcns = tuple(t for t in named if key in (None, t.key))
        keys = {t.key for t in tcns}
        return Version(
            tcns,
            tuple(r for r in self.policy if r.task in keys),
            tuple(r for r in self.proposals if r.task in keys),
            tuple((w, t) for w, t in sorted(self.synonyms.items()) if t == name and key is None),
        )

    def revise(self, change: Change, undoes: Change | None = None) -> Kept:
        """Make a change to a task (`undoes`: the change it takes back), and keep it with
        the task in memory, in one transaction, if it can."""
        before, after = change.before, change.after
        keys = before.keys | after.keys
        self.tcns.drop_keys(keys)
        self.tcns.update((t.identity, t) for t in after.tcns)
        self._policy = [r for r in self.policy if r.task not in keys] + list(after.policy)
        self._proposals = [r for r in self.proposals if r.task not in keys] + list(after.proposals)
        self._kept_policy = [r for r in self._kept_policy if r.task not in keys]
        self._kept_proposals = [r for r in self._kept_proposals if r.task not in keys]
        self._kept_policy += after.policy  # known whether the rules are loaded again or not
        self._kept_proposals += after.proposals
        for word, _ in before.synonyms:
            self.synonyms.pop(word, None)
        self.synonyms.update(after.synonyms)
        self._forget_indexes()
        kept, made = Kept.UNSAVED, replace(change, made=codec.now())
        if not self.memory.read_only:
            try:
                made = self.memory.change(self.domain, change, undoes.id if undoes else 0)
                kept = Kept.SAVED
            except MemoryFileError as e:
                self.write_error = str(e)
        self.changes.append(made)
        if undoes is not None:
            self.changes = [
                replace(c, undone=made.made) if c is undoes else c for c in self.changes
            ]
        return kept

    def last_change(self, name: str) -> Change | None:
        """The last change to the task `name` not taken back (an undo is no such change)."""
        for change in reversed(self.changes):
            if change.task == name and not change.undone and change.kind != "undo":
                return change
        return None

    def keep(self, lesson: Lesson) -> Kept:
        """Know what a task taught, and write it to memory (one transaction) if it can."""
        self.tcns[lesson.tcn.identity] = lesson.tcn
        self._kept_policy.extend(lesson.policy)
        self._kept_proposals.extend(lesson.proposals)
        if self._policy is not None:
            self._policy.extend(lesson.policy)
        if self._proposals is not None:
            self._proposals.extend(lesson.proposals)
        self._forget_indexes()
        if self.memory.read_only:
            return Kept.UNSAVED
        self.waiting.append(lesson)
        return self.flush()

    def flush(self) -> Kept:
        """Write the lessons that wait, oldest first."""
        while self.waiting:
            try:
                self.memory.learn(self.waiting[0])
            except MemoryBusy:
                return Kept.WAITING
            except MemoryFileError as e:
                self.write_error = str(e)
                self.waiting.clear()
                return Kept.UNSAVED
            self.waiting.pop(0)
        return Kept.SAVED

    def add_synonym(self, word: str, task: str) -> Kept:
        """Know `word` as another word for `task` (verb phrases, "toss" -> "discard")."""
        self.synonyms[word] = task
        if self.memory.read_only:
            return Kept.UNSAVED
        try:
            self.memory.add_synonym(self.domain, word, task)
        except MemoryFileError:
            return Kept.UNSAVED
        return Kept.SAVED

    def add_fact(self, fact: Atom) -> Kept:
        """Know a fact told of a thing that lasts ("The fork is a utensil.")."""
        self.facts.add(fact)
        return self._write(lambda: self.memory.add_fact(self.domain, self.world, fact))

    def forget_fact(self, fact: Atom) -> Kept:
        self.facts.discard(fact)
        return self._write(lambda: self.memory.forget_fact(self.domain, self.world, fact))

    def _write(self, write: Callable[[], None]) -> Kept:
        if self.memory.read_only:
            return Kept.UNSAVED
        try:
            write()
        except MemoryFileError:
            return Kept.UNSAVED
        return Kept.SAVED

    def record(self, episode: Episode) -> None:
        """Keep the episode of a run that taught nothing (a primitive command), if the file
        can take it now: it teaches nothing, so it is not worth waiting for."""
        if self.memory.read_only or self.waiting:
            return
        with suppress(MemoryFileError):
            self.memory.record(self.domain, episode)

    def learned_tasks(self) -> list[TCN]:
        return sorted(self.tcns.values(), key=lambda t: (t.name, t.key))

    def show(self, name: str) -> str | None:
        """The TCN and rules of every learned task with this name, or None."""
        found = [t for t in self.learned_tasks() if t.name == name]
        if not found:
            return None
        return "\n\n".join(describe(t, self.policy, self.proposals, t.key) for t in found)


@dataclass(frozen=True, slots=True)
class Replacing:
    """The next lesson of a task is a change to it, kept as one: "reteach" (taught anew)
    or "goal" (its goal corrected); `fresh`: what was learned before is not used."""

    said: str
    kind: Kind = "reteach"
    fresh: bool = True
