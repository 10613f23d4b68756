"""The agent's long-term memory in one SQLite database.

Semantic memory holds TCNs, procedural memory the learned rules, episodic memory every task
run (the state at its start, and each subtask with the state at its start). What one task
teaches is written in one transaction, so a process killed while learning leaves the memory
as it was before that task."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path

from platformdirs import user_data_dir

from teachable.errors import MemoryFileError
from teachable.memory import codec
from teachable.tasks.episode import Episode, EpisodeStep, Lesson
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN

SCHEMA_VERSION = 1
IN_MEMORY = ":memory:"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS tcn (
    domain TEXT NOT NULL, key TEXT NOT NULL, name TEXT NOT NULL, body TEXT NOT NULL,
    updated TEXT NOT NULL, PRIMARY KEY (domain, key));
CREATE TABLE IF NOT EXISTS rule (
    id INTEGER PRIMARY KEY, domain TEXT NOT NULL, task TEXT NOT NULL, kind TEXT NOT NULL,
    body TEXT NOT NULL, UNIQUE (domain, task, kind, body));
CREATE TABLE IF NOT EXISTS episode (
    id INTEGER PRIMARY KEY, domain TEXT NOT NULL, task TEXT NOT NULL, call TEXT NOT NULL,
    started TEXT NOT NULL, start_state TEXT NOT NULL, end_state TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS episode_step (
    episode INTEGER NOT NULL REFERENCES episode(id), seq INTEGER NOT NULL,
    subtask TEXT NOT NULL, subgoal TEXT, start_state TEXT NOT NULL, instructed INTEGER NOT NULL,
    PRIMARY KEY (episode, seq));
"""


def default_memory_path() -> Path:
    return Path(user_data_dir("teachable", appauthor=False)) / "memory.sqlite"


class Memory:
    """A teachable memory file (or `:memory:`, which keeps nothing)."""

    def __init__(self, path: str | Path = IN_MEMORY) -> None:
        self.path = str(path) if str(path) == IN_MEMORY else str(Path(path).expanduser())
        if self.path != IN_MEMORY:
            parent = Path(self.path).expanduser().parent
            try:
                parent.mkdir(parents=True, exist_ok=True)
            except OSError as e:
                raise MemoryFileError(f"cannot create the folder {parent} for memory: {e}") from e
        try:
            self.db = sqlite3.connect(self.path, isolation_level=None, check_same_thread=False)
            self.db.execute("PRAGMA busy_timeout = 5000")
            self._check_and_create()
        except sqlite3.DatabaseError as e:
            raise MemoryFileError(
                f"{self.path} is not a usable teachable memory file ({e}). "
                "Name another file with --memory, or move this one away to start afresh."
            ) from e

    def _check_and_create(self) -> None:
        tables = {
            r[0] for r in self.db.execute("SELECT name FROM sqlite_master WHERE type='table'")
        }
        if tables and "meta" not in tables:
            raise MemoryFileError(
                f"{self.path} is an SQLite database, but not a teachable memory "
                f"(it holds the tables {', '.join(sorted(tables))}). "
                "Name another file with --memory."
            )
        if "meta" in tables:
            row = self.db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
            version = int(row[0]) if row and str(row[0]).isdigit() else None
            if version != SCHEMA_VERSION:
                raise MemoryFileError(
                    f"{self.path} has memory schema version {version}, and this teachable "
                    f"reads version {SCHEMA_VERSION}. Name another file with --memory."
                )
            check = self.db.execute("PRAGMA quick_check").fetchone()
            if check is None or check[0] != "ok":
                raise MemoryFileError(f"{self.path} is damaged ({check}). Restore a copy.")
            return
        with self.transaction():
            for statement in _SCHEMA.split(";"):
                if statement.strip():
                    self.db.execute(statement)
            self.db.execute("INSERT INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))

    @contextmanager
    def transaction(self) -> Iterator[None]:
        self.db.execute("BEGIN IMMEDIATE")
        try:
            yield
        except BaseException:
            self.db.execute("ROLLBACK")
            raise
        self.db.execute("COMMIT")

    def close(self) -> None:
        self.db.close()

    # -- semantic and procedural memory --------------------------------------------------

    def tcns(self, domain: str) -> list[TCN]:
        rows = self.db.execute("SELECT body FROM tcn WHERE domain=? ORDER BY name, key", (domain,))
        return [codec.tcn_in(json.loads(r[0])) for r in rows]

    def all_tcns(self) -> list[TCN]:
        rows = self.db.execute("SELECT body FROM tcn ORDER BY domain, name, key")
        return [codec.tcn_in(json.loads(r[0])) for r in rows]

    def policy(self, domain: str) -> list[PolicyRule]:
        return [codec.policy_in(b) for b in self._rules(domain, "policy")]

    def proposals(self, domain: str) -> list[ProposalRule]:
        return [codec.proposal_in(b) for b in self._rules(domain, "proposal")]

    def _rules(self, domain: str, kind: str) -> list[codec.JSON]:
        rows = self.db.execute(
            "SELECT body FROM rule WHERE domain=? AND kind=? ORDER BY id", (domain, kind)
        )
        return [json.loads(r[0]) for r in rows]

    def learn(self, lesson: Lesson) -> None:
        """Write a task's TCN, its new rules and its episode in one transaction."""
        tcn = lesson.tcn
        with self.transaction():
            self.db.execute(
                "INSERT OR REPLACE INTO tcn VALUES (?, ?, ?, ?, ?)",
                (tcn.domain, tcn.key, tcn.name, _dump(codec.tcn_out(tcn)), _now()),
            )
            for rule in lesson.policy:
                self._add_rule(tcn.domain, rule.task, "policy", codec.policy_out(rule))
            for prop in lesson.proposals:
                self._add_rule(tcn.domain, prop.task, "proposal", codec.proposal_out(prop))
            self._add_episode(tcn.domain, lesson.episode)

    def record(self, domain: str, episode: Episode) -> None:
        """Keep the episode of a run that teaches nothing (a primitive command)."""
        with self.transaction():
            self._add_episode(domain, episode)

    def _add_rule(self, domain: str, task: str, kind: str, body: codec.JSON) -> None:
        self.db.execute(
            "INSERT OR IGNORE INTO rule (domain, task, kind, body) VALUES (?, ?, ?, ?)",
            (domain, task, kind, _dump(body)),
        )

    def _add_episode(self, domain: str, episode: Episode) -> None:
        cur = self.db.execute(
            "INSERT INTO episode (domain, task, call, started, start_state, end_state) "
            "VALUES (?, ?, ?, ?, ?, ?)",
            (
                domain,
                episode.task,
                _dump(codec.call_out(episode.call)),
                _now(),
                _dump(codec.state_out(episode.start_state)),
                _dump(codec.state_out(episode.end_state)),
            ),
        )
        for seq, step in enumerate(episode.steps):
            self.db.execute(
                "INSERT INTO episode_step VALUES (?, ?, ?, ?, ?, ?)",
                (
                    cur.lastrowid,
                    seq,
                    _dump(codec.call_out(step.subtask)),
                    step.subgoal,
                    _dump(codec.state_out(step.start_state)),
                    int(step.instructed),
                ),
            )

    # -- episodic memory ------------------------------------------------------------------

    def episodes(self, domain: str, task: str | None = None) -> list[Episode]:
        query = "SELECT id, task, call, start_state, end_state FROM episode WHERE domain=?"
        params: Sequence[str] = (domain,)
        if task is not None:
            query += " AND task=?"
            params = (domain, task)
        out = []
        rows = self.db.execute(query + " ORDER BY id", params).fetchall()
        for eid, name, call, start, end in rows:
            steps = tuple(
                EpisodeStep(
                    codec.call_in(json.loads(sub)),
                    goal,
                    codec.state_in(json.loads(state)),
                    bool(instructed),
                )
                for sub, goal, state, instructed in self.db.execute(
                    "SELECT subtask, subgoal, start_state, instructed FROM episode_step "
                    "WHERE episode=? ORDER BY seq",
                    (eid,),
                )
            )
            out.append(
                Episode(
                    name,
                    codec.call_in(json.loads(call)),
                    codec.state_in(json.loads(start)),
                    steps,
                    codec.state_in(json.loads(end)),
                )
            )
        return out


def _dump(data: object) -> str:
    return json.dumps(data, sort_keys=True, ensure_ascii=False)


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")
