"""The agent's long-term memory in one SQLite database.

Semantic memory holds TCNs and what was told of things that lasts, procedural memory the
learned rules, episodic memory every task run (the state at its start, and each subtask with
the state at its start). What one task teaches is written in one transaction, so a process
killed while learning leaves the memory as it was before that task."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager, suppress
from dataclasses import replace
from pathlib import Path
from typing import Any, TypeVar

from platformdirs import user_data_dir

from teachable.errors import MemoryBusy, MemoryFileError, MemoryReadOnly, TeachableError
from teachable.memory import codec, episodes, index, schema
from teachable.memory.schema import BUSY_WAIT, SCHEMA_VERSION
from teachable.tasks.editing import Change
from teachable.tasks.episode import Episode, Lesson
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN
from teachable.world.atoms import Atom, parse_atom

IN_MEMORY = ":memory:"
__all__ = ["IN_MEMORY", "SCHEMA_VERSION", "Memory", "default_memory_path"]
R = TypeVar("R")


def default_memory_path() -> Path:
    return Path(user_data_dir("teachable", appauthor=False)) / "memory.sqlite"


class Memory:
    """A teachable memory file (or `:memory:`, which keeps nothing).

    `read_only` opens an existing memory to use what it holds without writing to it (the
    agent then keeps what it learns only while it runs). `problems` lists what was found
    damaged and worked around; `notices` what was done on the user's behalf."""

    def __init__(
        self, path: str | Path = IN_MEMORY, read_only: bool = False, busy_wait: float = BUSY_WAIT
    ) -> None:
        self.path = str(path) if str(path) == IN_MEMORY else str(Path(path).expanduser())
        self.read_only = read_only and self.path != IN_MEMORY
        self.problems: list[str] = []
        self.notices: list[str] = []
        if self.path != IN_MEMORY and not self.read_only:
            parent = Path(self.path).parent
            if not parent.exists():
                try:
                    parent.mkdir(parents=True)
                except OSError as e:
                    raise MemoryFileError(
                        f"cannot create the folder {parent} for memory: {e.strerror or e}"
                    ) from e
                self.notices.append(f"I created the folder {parent} for the memory file.")
        self.db = schema.connect(self.path, self.read_only, busy_wait)
        self.problems.extend(schema.restore_tables(self.db, self.read_only, self.path))
        self.indexed = schema.indexed(self.db)  # the tasks are indexed (memory/index.py)
        self._links: dict[str, episodes.Link] = {}  # the last episode written, by domain

    @contextmanager
    def transaction(self) -> Iterator[None]:
        """One write, all or nothing; a lock held by another process is MemoryBusy."""
        if self.read_only:
            raise MemoryReadOnly(f"{self.path} was opened read-only")
        try:
            self.db.execute("BEGIN IMMEDIATE")
        except sqlite3.OperationalError as e:
            raise _write_error(self.path, e) from e
        try:
            schema.mark_intact(self.db, self.path)  # checked at open unless teachable wrote last
            yield
            self.db.execute("COMMIT")
        except BaseException as e:
            with suppress(sqlite3.Error):
                self.db.execute("ROLLBACK")
            if isinstance(e, sqlite3.OperationalError):
                raise _write_error(self.path, e) from e
            if isinstance(e, sqlite3.DatabaseError):  # a malformed page met while writing
                raise MemoryFileError(f"{self.path} is damaged ({e}). Restore a copy.") from e
            raise

    def close(self) -> None:
        self.db.close()

    # -- semantic and procedural memory --------------------------------------------------

    def tcns(self, domain: str) -> list[TCN]:
        return self._tcns("WHERE domain=? ORDER BY name, key", (domain,))

    def all_tcns(self) -> list[TCN]:
        return self._tcns("ORDER BY domain, name, key", ())

    def tcn(self, domain: str, key: str, upto: int | None = None) -> TCN | None:
        """The TCN of one task (written at most as the rowid `upto`), or None (named in
        `problems` if it cannot be read)."""
        query = "SELECT body FROM tcn WHERE domain=? AND key=?"
        params: list[object] = [domain, key]
        if upto is not None:
            query += " AND rowid<=?"
            params.append(upto)
        rows = self.rows(query, params)
        return self._tcn(domain, key, rows[0][0]) if rows else None

    def _tcns(self, where: str, params: Sequence[str]) -> list[TCN]:
        """The TCNs that can be read; each one that cannot is named in `problems`."""
        rows = self.rows(f"SELECT domain, key, body FROM tcn {where}", params)
        return [t for t in (self._tcn(d, k, b) for d, k, b in rows) if t is not None]

    def _tcn(self, domain: str, key: str, body: str) -> TCN | None:
        try:
            tcn = codec.tcn_in(json.loads(body))
            if tcn.key != key or tcn.domain != domain:
                raise ValueError("its description does not match its name")
        except (ValueError, TypeError, KeyError, AttributeError, TeachableError) as e:
            self._damaged(f"the learned task {key} ({domain}) is damaged ({_fault(e)})")
            return None
        return tcn

    def policy(
        self, domain: str, task: str | None = None, upto: int | None = None
    ) -> list[PolicyRule]:
        """The policy rules of the domain (of one task, and numbered at most `upto`)."""
        return self._decoded(domain, "policy", codec.policy_in, task, upto)

    def proposals(
        self, domain: str, task: str | None = None, upto: int | None = None
    ) -> list[ProposalRule]:
        return self._decoded(domain, "proposal", codec.proposal_in, task, upto)

    def last_rule(self) -> int:
        """The number of the last rule written (0 when there is none)."""
        rows = self.rows("SELECT max(id) FROM rule", ())
        return int(rows[0][0] or 0) if rows else 0

    def _decoded(
        self,
        domain: str,
        kind: str,
        decode: Callable[[codec.JSON], R],
        task: str | None = None,
        upto: int | None = None,
    ) -> list[R]:
        out = []
        for body in self._rules(domain, kind, task, upto):
            try:
                out.append(decode(body))
            except (ValueError, TypeError, KeyError, AttributeError, TeachableError) as e:
                self._damaged(f"a {kind} rule is damaged ({_fault(e)})")
        return out

    def _rules(
        self, domain: str, kind: str, task: str | None = None, upto: int | None = None
    ) -> list[codec.JSON]:
        query = "SELECT id, task, body FROM rule WHERE domain=? AND kind=?"
        params: list[object] = [domain, kind]
        if task is not None:
            query += " AND task=?"
            params.append(task)
        if upto is not None:
            query += " AND id<=?"
            params.append(upto)
        rows = self.rows(query + " ORDER BY id", params)
        out = []
        for rid, name, body in rows:
            try:
                data = json.loads(body)
            except ValueError as e:
                self._damaged(f"a {kind} rule of {name} (number {rid}) is damaged ({_fault(e)})")
                continue
            out.append(data)
        return out

    def rows(self, query: str, params: Sequence[object]) -> list[tuple[Any, ...]]:
        try:
            return self.db.execute(query, params).fetchall()
        except sqlite3.DatabaseError as e:
            self._damaged(f"part of the memory cannot be read ({e})")
            return []

    def _damaged(self, problem: str) -> None:
        if problem not in self.problems:
            self.problems.append(problem)

    def learn(self, lesson: Lesson) -> None:
        """Write a task's TCN, its new rules and its episode in one transaction."""
        tcn = lesson.tcn
        with self.transaction():
            index.write(self.db, tcn.domain, tcn, codec.dump(codec.tcn_out(tcn)), codec.now())
            for rule in lesson.policy:
                self._add_rule(tcn.domain, rule.task, "policy", codec.policy_out(rule))
            for prop in lesson.proposals:
                self._add_rule(tcn.domain, prop.task, "proposal", codec.proposal_out(prop))
            self._add_episode(tcn.domain, lesson.episode)

    def synonyms(self, domain: str) -> dict[str, str]:
        """The verbs taught as other words for tasks: word -> task name."""
        rows = self.rows("SELECT word, task FROM synonym WHERE domain=? ORDER BY word", (domain,))
        return {str(word): str(task) for word, task in rows}

    def forget(self, domain: str, name: str, keys: Sequence[str]) -> None:
        """A learned task leaves memory, in one transaction: its TCNs (every form of it),
        their rules, and the words taught for it; its episodes stay, as what happened."""
        with self.transaction():
            self._drop(domain, keys)
            self.db.execute("DELETE FROM synonym WHERE domain=? AND task=?", (domain, name))

    def _drop(self, domain: str, keys: Iterable[str]) -> None:
        """Take tasks out, with their rules (and the shapes no task has any more)."""
        shapes = index.shapes_of(self.db, domain, keys)
        for key in keys:
            self.db.execute("DELETE FROM tcn WHERE domain=? AND key=?", (domain, key))
            self.db.execute("DELETE FROM rule WHERE domain=? AND task=?", (domain, key))
        index.drop_unused(self.db, domain, shapes)

    # -- changes to learned tasks (episodic memory) --------------------------------------

    def change(self, domain: str, change: Change, undoes: int = 0) -> Change:
        """Make a change to a task in one transaction: what `before` holds leaves memory,
        what `after` holds takes its place, and the change is kept (marking the one it
        undoes, if any). Returns the change as kept, with its number and time."""
        made = codec.now()
        with self.transaction():
            self._drop(domain, sorted(change.before.keys | change.after.keys))
            for word, _ in change.before.synonyms:
                self.db.execute("DELETE FROM synonym WHERE domain=? AND word=?", (domain, word))
            for tcn in change.after.tcns:
                index.write(self.db, domain, tcn, codec.dump(codec.tcn_out(tcn)), made)
            for rule in change.after.policy:
                self._add_rule(domain, rule.task, "policy", codec.policy_out(rule))
            for prop in change.after.proposals:
                self._add_rule(domain, prop.task, "proposal", codec.proposal_out(prop))
            for word, task in change.after.synonyms:
                self.db.execute(
                    "INSERT OR REPLACE INTO synonym VALUES (?, ?, ?)", (domain, word, task)
                )
            cur = self.db.execute(
                "INSERT INTO change (domain, task, kind, said, who, made, before, after) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    domain,
                    change.task,
                    change.kind,
                    change.said,
                    change.who,
                    made,
                    codec.dump(codec.version_out(change.before)),
                    codec.dump(codec.version_out(change.after)),
                ),
            )
            if undoes:
                self.db.execute("UPDATE change SET undone=? WHERE id=?", (made, undoes))
        return replace(change, id=int(cur.lastrowid or 0), made=made)

    def changes(self, domain: str) -> list[Change]:
        """The changes made to the domain's tasks, oldest first; one that cannot be read is
        named in `problems`."""
        out = []
        query = (
            "SELECT id, task, kind, said, who, made, before, after, undone FROM change "
            "WHERE domain=? ORDER BY id"
        )
        for cid, task, kind, said, who, made, before, after, undone in self.rows(query, (domain,)):
            try:
                old, new = (codec.version_in(json.loads(v)) for v in (before, after))
            except (ValueError, TypeError, KeyError, AttributeError, TeachableError) as e:
                self._damaged(f"the change number {cid} to {task} is damaged ({_fault(e)})")
                continue
            out.append(Change(task, kind, said, old, new, who, made, int(cid), undone))
        return out

    def add_synonym(self, domain: str, word: str, task: str) -> None:
        with self.transaction():
            self.db.execute("INSERT OR REPLACE INTO synonym VALUES (?, ?, ?)", (domain, word, task))

    def facts(self, domain: str, world: str) -> list[Atom]:
        """What the instructor told of the things of a world that lasts (semantic memory:
        "The fork is a utensil." is utensil(fork)); a fact that cannot be read is named in
        `problems`."""
        out = []
        query = "SELECT atom FROM fact WHERE domain=? AND world=? ORDER BY atom"
        for (text,) in self.rows(query, (domain, world)):
            try:
                out.append(parse_atom(str(text)))
            except ValueError as e:
                self._damaged(f"a fact told about the {world} world is damaged ({_fault(e)})")
        return out

    def add_fact(self, domain: str, world: str, fact: Atom) -> None:
        with self.transaction():
            self.db.execute(
                "INSERT OR REPLACE INTO fact VALUES (?, ?, ?, ?)",
                (domain, world, str(fact), codec.now()),
            )

    def forget_fact(self, domain: str, world: str, fact: Atom) -> None:
        with self.transaction():
            self.db.execute(
                "DELETE FROM fact WHERE domain=? AND world=? AND atom=?", (domain, world, str(fact))
            )

    def record(self, domain: str, episode: Episode) -> None:
        """Keep the episode of a run that teaches nothing (a primitive command)."""
        with self.transaction():
            self._add_episode(domain, episode)

    def _add_rule(self, domain: str, task: str, kind: str, body: codec.JSON) -> None:
        self.db.execute(
            "INSERT OR IGNORE INTO rule (domain, task, kind, body) VALUES (?, ?, ?, ?)",
            (domain, task, kind, codec.dump(body)),
        )

    def _add_episode(self, domain: str, episode: Episode) -> None:
        self._links[domain] = episodes.write(self.db, domain, episode, self._links.get(domain))

    # -- episodic memory ------------------------------------------------------------------

    def episodes(self, domain: str, task: str | None = None) -> list[Episode]:
        return episodes.read(self.db, domain, task)


def _write_error(path: str, e: sqlite3.OperationalError) -> MemoryFileError:
    if "locked" in str(e) or "busy" in str(e):
        return MemoryBusy(f"{path} is locked by another process")
    return MemoryReadOnly(f"{path} cannot be written ({e})")


def _fault(e: Exception) -> str:
    text = str(e)
    return f"{type(e).__name__}: {text}" if text else type(e).__name__
