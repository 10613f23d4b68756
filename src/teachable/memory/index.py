"""What each learned task's model changes and reads, kept beside the task (schema v8), so
that the library asks the memory only for the tasks that can serve a goal, before any TCN
is decoded.

A task's *shape* is a digest of its action model without its name: tasks of one shape are
one model renamed (the library plans with the first of them only). Each shape keeps the
predicates its model adds or deletes, those it deletes, and those it reads (what backward
relevance from a goal follows); `shape_change` lists the shapes that change each predicate.
A task whose shape is NULL is not indexed (its TCN could not be read when it was indexed):
it is decoded to be known. The shape is made by `task_model`: a change to what a task's
model is must come with a migration that indexes every task anew."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Iterable
from dataclasses import dataclass, replace
from hashlib import sha256

from teachable.learning.hierarchy import task_model
from teachable.reasoning.models import ActionModel
from teachable.tasks.tcn import TCN

NO_MODEL = "-"  # the shape of a task that has no model yet (no preconditions or goal)


@dataclass(frozen=True, slots=True)
class Shape:
    """A model without its name: its digest and the predicates search relevance reads."""

    digest: str
    changes: frozenset[str] = frozenset()  # added or deleted
    deletes: frozenset[str] = frozenset()
    reads: frozenset[str] = frozenset()


def shape_of(model: ActionModel | None) -> Shape:
    if model is None:
        return Shape(NO_MODEL)
    from teachable.reasoning.search.grounding import fluent_predicates, read_predicates

    text = repr(replace(model, name=""))  # tuples, strings and numbers only: stable
    return Shape(
        sha256(text.encode("utf-8")).hexdigest()[:32],
        fluent_predicates((model,)),
        frozenset(a.pred for a in model.delete),
        frozenset(read_predicates(model)),
    )


def shape_of_task(tcn: TCN) -> Shape:
    return shape_of(task_model(tcn))


def write(db: sqlite3.Connection, domain: str, tcn: TCN, body: str, updated: str) -> None:
    """Keep the task and its shape (inside the caller's transaction)."""
    old = shapes_of(db, domain, (tcn.key,))
    shape = shape_of_task(tcn)
    db.execute(
        "INSERT OR REPLACE INTO tcn (domain, key, name, body, updated, shape) "
        "VALUES (?, ?, ?, ?, ?, ?)",
        (domain, tcn.key, tcn.name, body, updated, shape.digest),
    )
    add_shape(db, domain, shape)
    drop_unused(db, domain, old - {shape.digest})


def index_task(db: sqlite3.Connection, domain: str, key: str, tcn: TCN) -> None:
    """Index a task already kept (a migration)."""
    shape = shape_of_task(tcn)
    db.execute("UPDATE tcn SET shape=? WHERE domain=? AND key=?", (shape.digest, domain, key))
    add_shape(db, domain, shape)


def add_shape(db: sqlite3.Connection, domain: str, shape: Shape) -> None:
    db.execute(
        "INSERT OR IGNORE INTO shape VALUES (?, ?, ?, ?, ?)",
        (domain, shape.digest, *(_dump(s) for s in (shape.changes, shape.deletes, shape.reads))),
    )
    for pred in shape.changes:
        db.execute(
            "INSERT OR IGNORE INTO shape_change VALUES (?, ?, ?)", (domain, pred, shape.digest)
        )


def shapes_of(db: sqlite3.Connection, domain: str, keys: Iterable[str]) -> set[str]:
    out = set()
    for key in keys:
        row = db.execute("SELECT shape FROM tcn WHERE domain=? AND key=?", (domain, key)).fetchone()
        if row is not None and row[0] is not None:
            out.add(str(row[0]))
    return out


def drop_unused(db: sqlite3.Connection, domain: str, digests: Iterable[str]) -> None:
    """Forget the shapes no task has any more: what the tasks change is read from them."""
    for digest in digests:
        used = db.execute(
            "SELECT 1 FROM tcn WHERE domain=? AND shape=? LIMIT 1", (domain, digest)
        ).fetchone()
        if used is None:
            db.execute("DELETE FROM shape WHERE domain=? AND shape=?", (domain, digest))
            db.execute("DELETE FROM shape_change WHERE domain=? AND shape=?", (domain, digest))


def read_shape(row: tuple[object, ...]) -> Shape:
    """A shape from its row (digest, changes, deletes, reads); ValueError if damaged."""
    digest, *sets = row
    changes, deletes, reads = (frozenset(str(p) for p in json.loads(str(s))) for s in sets)
    return Shape(str(digest), changes, deletes, reads)


def _dump(preds: frozenset[str]) -> str:
    return json.dumps(sorted(preds), ensure_ascii=False)


def reindex(db: sqlite3.Connection) -> None:
    """Index every task anew (a migration, or an index lost); one that cannot be read stays
    unindexed, and opening it names it."""
    from teachable.errors import TeachableError
    from teachable.memory import codec

    db.execute("DELETE FROM shape")
    db.execute("DELETE FROM shape_change")
    for domain, key, body in db.execute("SELECT domain, key, body FROM tcn").fetchall():
        try:
            tcn = codec.tcn_in(json.loads(body))
        except (ValueError, TypeError, KeyError, AttributeError, TeachableError):
            continue
        if tcn.key == key and tcn.domain == domain:
            index_task(db, domain, key, tcn)
