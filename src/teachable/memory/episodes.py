"""Episodic memory in the database: writing an episode and reading episodes back.

Each step's state, and the end state, are kept as what changed since the state before
(version 7). The start state of an episode is kept whole, or (version 9) as what changed
since the end of an earlier episode: `{"since": id, "added": [...], "removed": [...]}`. In
a world of 10,000 things a whole state is 30,000 atoms, and a one-step command, which keeps
an episode, wrote all of them each time; from one command to the next a few change. A
chain of such starts is cut every `CHAIN` episodes by a whole one, so that reading an
episode reads at most that many others."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Sequence
from dataclasses import dataclass

from teachable.memory import codec
from teachable.tasks.episode import Episode, EpisodeStep
from teachable.world.atoms import Atom
from teachable.world.layered import changes

CHAIN = 32  # episodes whose start is kept as a change, before one is kept whole again


@dataclass(frozen=True)
class Link:
    """The last episode written in a domain, which the next one's start is kept against."""

    episode: int
    end_state: frozenset[Atom]
    length: int  # episodes since the last start kept whole


def write(db: sqlite3.Connection, domain: str, episode: Episode, last: Link | None) -> Link:
    """Insert the episode and its steps (in the caller's transaction); the link for the
    next episode of the domain."""
    start = episode.start_state
    since = last if last is not None and _usable(db, last, start) else None
    kept = (
        codec.state_text(start)
        if since is None
        else codec.dump({"since": since.episode, **codec.change_out(since.end_state, start)})
    )
    cur = db.execute(
        "INSERT INTO episode (domain, task, call, started, start_state, end_state) "
        "VALUES (?, ?, ?, ?, ?, ?)",
        (
            domain,
            episode.task,
            codec.dump(codec.call_out(episode.call)),
            codec.now(),
            kept,
            codec.dump(codec.change_out(last_state(episode), episode.end_state)),
        ),
    )
    before = start  # each step's state is kept as what changed since
    for seq, step in enumerate(episode.steps):
        db.execute(
            "INSERT INTO episode_step VALUES (?, ?, ?, ?, ?, ?)",
            (
                cur.lastrowid,
                seq,
                codec.dump(codec.call_out(step.subtask)),
                step.subgoal,
                codec.dump(codec.change_out(before, step.start_state)),
                int(step.instructed),
            ),
        )
        before = step.start_state
    assert cur.lastrowid is not None
    length = since.length + 1 if since is not None else 0
    return Link(cur.lastrowid, episode.end_state, length)


def _usable(db: sqlite3.Connection, last: Link, start: frozenset[Atom]) -> bool:
    """Whether the start can be kept against the last episode: the chain is not too long,
    the two states share most of their atoms, and the episode is still in the file (a
    transaction rolled back takes it out)."""
    if last.length + 1 >= CHAIN:
        return False
    added, removed = changes(last.end_state, start)
    if len(added) + len(removed) > len(start) // 2:
        return False
    return db.execute("SELECT 1 FROM episode WHERE id=?", (last.episode,)).fetchone() is not None


def read(db: sqlite3.Connection, domain: str, task: str | None = None) -> list[Episode]:
    """The episodes of the domain (of one task, when given), oldest first."""
    query = "SELECT id, task, call, start_state, end_state FROM episode WHERE domain=?"
    params: Sequence[str] = (domain,) if task is None else (domain, task)
    if task is not None:
        query += " AND task=?"
    ends: dict[int, frozenset[Atom]] = {}
    out = []
    for eid, name, call, start, end in db.execute(query + " ORDER BY id", params).fetchall():
        episode = _episode(db, eid, name, call, start, end, ends)
        out.append(episode)
    return out


def _episode(
    db: sqlite3.Connection,
    eid: int,
    name: str,
    call: str,
    start: str,
    end: str,
    ends: dict[int, frozenset[Atom]],
) -> Episode:
    kept = json.loads(start)
    if isinstance(kept, dict) and "since" in kept:
        first = codec.state_after(_end_of(db, int(kept["since"]), ends), kept)
    else:
        first = codec.state_in(kept)
    state, steps = first, []
    for sub, goal, step_state, instructed in db.execute(
        "SELECT subtask, subgoal, start_state, instructed FROM episode_step "
        "WHERE episode=? ORDER BY seq",
        (eid,),
    ):
        state = codec.state_after(state, json.loads(step_state))
        steps.append(EpisodeStep(codec.call_in(json.loads(sub)), goal, state, bool(instructed)))
    last = codec.state_after(state, json.loads(end))
    ends[eid] = last
    return Episode(name, codec.call_in(json.loads(call)), first, tuple(steps), last)


def _end_of(db: sqlite3.Connection, eid: int, ends: dict[int, frozenset[Atom]]) -> frozenset[Atom]:
    """The end state of an earlier episode, which a later one's start is kept against."""
    if eid not in ends:
        row = db.execute(
            "SELECT id, task, call, start_state, end_state FROM episode WHERE id=?", (eid,)
        ).fetchone()
        if row is None:
            raise sqlite3.DatabaseError(
                f"episode {eid}, which a later one is kept against, is gone"
            )
        _, name, call, start, end = row
        _episode(db, eid, name, call, start, end, ends)
    return ends[eid]


def last_state(episode: Episode) -> frozenset[Atom]:
    """The state the episode's end is kept against: that of its last step, or its start."""
    return episode.steps[-1].start_state if episode.steps else episode.start_state
