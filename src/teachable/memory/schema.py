"""Opening a memory file: knowing it for a teachable memory, creating it, migrating it from
an older schema, and saying plainly when it cannot be used.

A teachable memory is marked with SQLite's `application_id`. A file that is neither marked
nor empty is another program's and is refused unchanged, with one exception: memories of
schema version 1 predate the mark and are known by their tables and version, then migrated.
Every open checks, in this order, that the file is a database, that it is ours, that it is
not locked by another process, that it can be written (unless opened read-only on purpose),
and that its tables are all there."""

from __future__ import annotations

import json
import sqlite3
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from teachable.errors import MemoryBusy, MemoryFileError, MemoryReadOnly

APPLICATION_ID = 0x54544348  # "TTCH": what marks a teachable memory
SCHEMA_VERSION = 9
BUSY_WAIT = 10.0  # seconds to wait for another process that holds the file locked

TABLES = {
    "meta": "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "tcn": """CREATE TABLE tcn (
        domain TEXT NOT NULL, key TEXT NOT NULL, name TEXT NOT NULL, body TEXT NOT NULL,
        updated TEXT NOT NULL, shape TEXT, PRIMARY KEY (domain, key))""",
    "rule": """CREATE TABLE rule (
        id INTEGER PRIMARY KEY, domain TEXT NOT NULL, task TEXT NOT NULL, kind TEXT NOT NULL,
        body TEXT NOT NULL, UNIQUE (domain, task, kind, body))""",
    "episode": """CREATE TABLE episode (
        id INTEGER PRIMARY KEY, domain TEXT NOT NULL, task TEXT NOT NULL, call TEXT NOT NULL,
        started TEXT NOT NULL, start_state TEXT NOT NULL, end_state TEXT NOT NULL)""",
    "episode_step": """CREATE TABLE episode_step (
        episode INTEGER NOT NULL REFERENCES episode(id), seq INTEGER NOT NULL,
        subtask TEXT NOT NULL, subgoal TEXT, start_state TEXT NOT NULL,
        instructed INTEGER NOT NULL, PRIMARY KEY (episode, seq))""",
    "synonym": """CREATE TABLE synonym (
        domain TEXT NOT NULL, word TEXT NOT NULL, task TEXT NOT NULL,
        PRIMARY KEY (domain, word))""",
    "fact": """CREATE TABLE fact (
        domain TEXT NOT NULL, world TEXT NOT NULL, atom TEXT NOT NULL, told TEXT NOT NULL,
        PRIMARY KEY (domain, world, atom))""",
    "change": """CREATE TABLE change (
        id INTEGER PRIMARY KEY, domain TEXT NOT NULL, task TEXT NOT NULL, kind TEXT NOT NULL,
        said TEXT NOT NULL, who TEXT NOT NULL, made TEXT NOT NULL, before TEXT NOT NULL,
        after TEXT NOT NULL, undone TEXT NOT NULL DEFAULT '')""",
    "shape": """CREATE TABLE shape (
        domain TEXT NOT NULL, shape TEXT NOT NULL, changes TEXT NOT NULL, deletes TEXT NOT NULL,
        reads TEXT NOT NULL, PRIMARY KEY (domain, shape))""",
    "shape_change": """CREATE TABLE shape_change (
        domain TEXT NOT NULL, pred TEXT NOT NULL, shape TEXT NOT NULL,
        PRIMARY KEY (domain, pred, shape))""",
}
WHAT = {
    "tcn": "the learned tasks",
    "rule": "the learned rules",
    "episode": "the episodes",
    "episode_step": "the steps of the episodes",
    "synonym": "the verbs taught as other words for tasks",
    "fact": "the facts told about things (their categories, properties and owners)",
    "change": "the changes made to learned tasks",
    "shape": "the index of what the learned tasks change and read",
    "shape_change": "the index of the learned tasks by what they change",
}
INDEXES = ("CREATE INDEX IF NOT EXISTS rule_by_domain ON rule (domain, kind)",)
TASK_INDEXES = (  # version 8: the tasks by name and by shape (memory/index.py), the rules by task
    "CREATE INDEX IF NOT EXISTS tcn_by_name ON tcn (domain, name, key)",
    "CREATE INDEX IF NOT EXISTS tcn_by_shape ON tcn (domain, shape, name, key)",
    "CREATE INDEX IF NOT EXISTS rule_by_task ON rule (domain, task, kind)",
)


def _v1_to_v2(db: sqlite3.Connection) -> None:
    """Version 2 marks the file as teachable's and indexes the rules by domain."""
    for statement in INDEXES:
        db.execute(statement)


def _v2_to_v3(db: sqlite3.Connection) -> None:
    """Version 3 keeps the verbs taught as other words for tasks ("Toss means discard.")."""
    db.execute(TABLES["synonym"])


def _v3_to_v4(db: sqlite3.Connection) -> None:
    """Version 4 keeps each task's subgoals as the nodes of a goal graph: each is numbered,
    in order (its edges, where there are none, lead to the next)."""
    rows = db.execute("SELECT domain, key, body FROM tcn").fetchall()
    for domain, key, body in rows:
        try:
            data = json.loads(body)
            for i, node in enumerate(data.get("subgoals", []), start=1):
                node.setdefault("id", i)
        except (ValueError, AttributeError, TypeError):
            continue  # a damaged task stays as it is: opening it names it (store.py)
        db.execute(
            "UPDATE tcn SET body = ? WHERE domain = ? AND key = ?",
            (json.dumps(data, sort_keys=True, ensure_ascii=False), domain, key),
        )


def _v4_to_v5(db: sqlite3.Connection) -> None:
    """Version 5 keeps what the instructor told of things that lasts: "The fork is a
    utensil.", "The mug is David's." (semantic memory, by domain and world)."""
    db.execute(TABLES["fact"])


def _v5_to_v6(db: sqlite3.Connection) -> None:
    """Version 6 keeps every change made to a learned task (an edit of its steps, teaching
    it anew, forgetting it): who made it, when, what was said, and the task before and
    after, so that a change can be undone (episodic memory)."""
    db.execute(TABLES["change"])


def _v6_to_v7(db: sqlite3.Connection) -> None:
    """Version 7 keeps the state at each step of an episode, and at its end, as what changed
    since the state before (`{"added": [...], "removed": [...]}`), not whole: at 10,000
    things a whole state is 30,000 atoms a step. The episodes already kept stay as they are
    (a whole state, a list, is read as ever); a teachable that reads up to version 6 would
    misread the new ones, hence the version."""


def _v7_to_v8(db: sqlite3.Connection) -> None:
    """Version 8 indexes the learned tasks by name, and by what their models change and read
    (memory/index.py), and the rules by task, so that a memory of thousands of tasks is read
    only where a name or a goal needs it. A task that cannot be read stays unindexed."""
    from teachable.memory import index

    db.execute("ALTER TABLE tcn ADD COLUMN shape TEXT")
    for name in ("shape", "shape_change"):
        db.execute(TABLES[name])
    for statement in TASK_INDEXES:
        db.execute(statement)
    index.reindex(db)


def _v8_to_v9(db: sqlite3.Connection) -> None:
    """Version 9 keeps the start state of an episode as what changed since the end of an
    earlier one (`{"since": id, "added": [...], "removed": [...]}`, memory/episodes.py),
    not whole. The episodes already kept stay as they are; a teachable that reads up to
    version 8 would misread the new ones, hence the version."""


MIGRATIONS: dict[int, Callable[[sqlite3.Connection], None]] = {
    1: _v1_to_v2,
    2: _v2_to_v3,
    3: _v3_to_v4,
    4: _v4_to_v5,
    5: _v5_to_v6,
    6: _v6_to_v7,
    7: _v7_to_v8,
    8: _v8_to_v9,
}


def connect(path: str, read_only: bool, busy_wait: float) -> sqlite3.Connection:
    """The connection to a memory file (or ":memory:"), checked, created or migrated;
    raises MemoryFileError (MemoryBusy, MemoryReadOnly) saying what to do otherwise."""
    try:
        if read_only:
            uri = Path(path).resolve().as_uri() + "?mode=ro"
            db = sqlite3.connect(uri, uri=True, isolation_level=None, check_same_thread=False)
        else:
            db = sqlite3.connect(path, isolation_level=None, check_same_thread=False)
    except sqlite3.Error as e:
        raise MemoryFileError(f"{path} cannot be opened as a memory file ({e}).") from e
    deadline = time.monotonic() + busy_wait
    while True:
        try:
            db.execute(f"PRAGMA busy_timeout = {int(min(busy_wait, 1.0) * 1000)}")
            db.execute("PRAGMA cell_size_check = ON")  # each page read is checked
            _check(db, path, read_only)
            db.execute(f"PRAGMA busy_timeout = {int(min(busy_wait, 2.0) * 1000)}")
            return db
        except sqlite3.OperationalError as e:
            if not _busy(e):
                db.close()
                raise _unusable(path, e) from e
            if time.monotonic() >= deadline:
                db.close()
                raise MemoryBusy(
                    f"{path} is in use: another process has held it locked for "
                    f"{busy_wait:g} s. Close the other program that uses it (another "
                    "teachable?), or name another file with --memory."
                ) from e
            time.sleep(0.05)
        except sqlite3.DatabaseError as e:
            db.close()
            raise _unusable(path, e) from e
        except MemoryFileError:
            db.close()
            raise


def _busy(e: sqlite3.OperationalError) -> bool:
    return "locked" in str(e) or "busy" in str(e)


def _unusable(path: str, e: sqlite3.Error) -> MemoryFileError:
    return MemoryFileError(
        f"{path} is not a usable teachable memory file ({e}). "
        "Name another file with --memory, or move this one away to start afresh."
    )


def _check(db: sqlite3.Connection, path: str, read_only: bool) -> None:
    objects = db.execute("SELECT type, name FROM sqlite_master").fetchall()
    tables = {name for kind, name in objects if kind == "table"}
    app_id = db.execute("PRAGMA application_id").fetchone()[0]
    user_version = db.execute("PRAGMA user_version").fetchone()[0]
    version = _version(db) if "meta" in tables else None
    legacy = app_id == 0 and version == 1 and {"meta", "tcn"} <= tables
    if app_id != APPLICATION_ID and not legacy:
        if objects or app_id or user_version:
            held = ", ".join(sorted(f"{k} {n}" for k, n in objects)) or "no tables"
            raise MemoryFileError(
                f"{path} is an SQLite database, but not a teachable memory (it holds {held}"
                f"{f', application id {app_id}' if app_id else ''}). "
                "Name another file with --memory."
            )
        if read_only:
            raise MemoryFileError(f"{path} is empty, and read-only: there is nothing to use.")
        return _create(db, path)
    if version is None or version > SCHEMA_VERSION:
        shown = "unknown" if version is None else str(version)
        raise MemoryFileError(
            f"{path} has memory schema version {shown}, and this teachable reads versions "
            f"up to {SCHEMA_VERSION}. Use a newer teachable, or name another file with --memory."
        )
    if not known_intact(db, path):
        check_intact(db, path)
    if read_only:
        return None
    _probe_write(db, path)
    if version < SCHEMA_VERSION:
        _migrate(db, version, path)
    return None


# -- damage --------------------------------------------------------------------------------
# A damaged file is refused at open, before anything is written to it, but not by reading
# the whole file every time (`PRAGMA quick_check`: 50 ms of a 56 ms start at 10,000 tasks).
# Each write transaction of teachable notes, in the file, the change counter SQLite will give
# it on commit (the header's bytes 24 to 28, one more at each commit in rollback-journal
# mode). A file whose counter is the one noted, and whose length is the one its header says,
# was last written by teachable, which had checked or made it: it is not checked again. A
# file another program wrote to (the counter moved), cut short or grown is checked in full.
# SQLite checks each page it reads (`cell_size_check`), and a write that meets a malformed
# page is rolled back and named (store.py).


def check_intact(db: sqlite3.Connection, path: str) -> None:
    """Raise MemoryFileError if the file is damaged."""
    check = db.execute("PRAGMA quick_check").fetchone()
    if check is None or check[0] != "ok":
        raise MemoryFileError(f"{path} is damaged ({check[0] if check else '?'}). Restore a copy.")


def known_intact(db: sqlite3.Connection, path: str) -> bool:
    """Whether the file is as teachable last wrote it (see above); ":memory:" always is."""
    if path == ":memory:":
        return True
    head = _header(path)
    if head is None:
        return False
    counter, valid_for, pages, page_size = head
    try:
        size = Path(path).stat().st_size
        row = db.execute("SELECT value FROM meta WHERE key='intact'").fetchone()
    except (OSError, sqlite3.DatabaseError):
        return False
    return (
        row is not None
        and str(row[0]) == str(counter)
        and valid_for == counter
        and (size == pages * page_size)
    )


def mark_intact(db: sqlite3.Connection, path: str) -> None:
    """Inside a write transaction: note the change counter its commit will give the file."""
    head = _header(path) if path != ":memory:" else None
    counter = head[0] + 1 if head is not None else 1
    db.execute("INSERT OR REPLACE INTO meta VALUES ('intact', ?)", (str(counter),))


def _header(path: str) -> tuple[int, int, int, int] | None:
    """The change counter, the counter the size is valid for, the size in pages and the
    page size, from the file's header; None if it cannot be read."""
    try:
        with open(path, "rb") as f:
            head = f.read(100)
    except OSError:
        return None
    if len(head) < 100:
        return None
    page_size = int.from_bytes(head[16:18], "big")
    counter, pages = int.from_bytes(head[24:28], "big"), int.from_bytes(head[28:32], "big")
    valid_for = int.from_bytes(head[92:96], "big")
    return counter, valid_for, pages, 65536 if page_size == 1 else page_size


def _version(db: sqlite3.Connection) -> int | None:
    try:
        row = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    except sqlite3.DatabaseError:
        return None
    return int(row[0]) if row and str(row[0]).isdigit() else None


def _probe_write(db: sqlite3.Connection, path: str) -> None:
    """Write and take it back, so that a file that cannot be written is known now, before
    anything is taught, rather than when a lesson is lost."""
    try:
        db.execute("BEGIN IMMEDIATE")
        try:
            db.execute("INSERT OR REPLACE INTO meta VALUES ('write-probe', '1')")
        finally:
            db.execute("ROLLBACK")
    except sqlite3.OperationalError as e:
        if _busy(e):
            raise
        raise MemoryReadOnly(
            f"{path} cannot be written ({e}): what I learn would be lost. Make the file and "
            "its folder writable, name another file with --memory, or pass --read-only to "
            "use its tasks without keeping anything new."
        ) from e


@contextmanager
def _writing(db: sqlite3.Connection) -> Iterator[None]:
    """One write transaction: all of it, or (on any error) none of it."""
    db.execute("BEGIN IMMEDIATE")
    try:
        yield
    except BaseException:
        db.execute("ROLLBACK")
        raise
    db.execute("COMMIT")


def _create(db: sqlite3.Connection, path: str) -> None:
    with _writing(db):
        for statement in (*TABLES.values(), *INDEXES, *TASK_INDEXES):
            db.execute(statement)
        db.execute("INSERT INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
        db.execute(f"PRAGMA application_id = {APPLICATION_ID}")
        mark_intact(db, path)


def _migrate(db: sqlite3.Connection, version: int, path: str) -> None:
    """Bring an older memory up to this schema in one transaction."""
    with _writing(db):
        mark_intact(db, path)
        for v in range(version, SCHEMA_VERSION):
            MIGRATIONS[v](db)
        db.execute("UPDATE meta SET value=? WHERE key='schema_version'", (str(SCHEMA_VERSION),))
        db.execute(f"PRAGMA application_id = {APPLICATION_ID}")


def restore_tables(db: sqlite3.Connection, read_only: bool, path: str) -> list[str]:
    """Make anew (empty) any table a damaged memory has lost, and say what was lost; the
    index of the tasks is made anew from the tasks when it, or they, were lost."""
    tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    lost = [name for name in TABLES if name not in tables]
    problems = []
    for name in lost:
        if name in ("shape", "shape_change"):
            continue  # an index, made anew below: nothing that was learned is lost with it
        what = WHAT.get(name, name)
        if read_only:
            problems.append(f"the memory has lost its table of {what}")
        else:
            problems.append(f"the memory had lost its table of {what}; I made it anew, empty")
    if read_only or not lost:
        return problems
    from teachable.memory import index

    with _writing(db):
        mark_intact(db, path)
        for name in lost:
            db.execute(TABLES[name])
        for statement in (*INDEXES, *TASK_INDEXES):
            db.execute(statement)
        if {"tcn", "shape", "shape_change"} & set(lost):
            index.reindex(db)
    return problems


def indexed(db: sqlite3.Connection) -> bool:
    """Whether the learned tasks are indexed (schema v8, the index whole): a memory of an
    older version opened read-only is not, and its tasks are all read to be known."""
    tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    columns = {r[1] for r in db.execute("PRAGMA table_info(tcn)")}
    return {"shape", "shape_change"} <= tables and "shape" in columns
