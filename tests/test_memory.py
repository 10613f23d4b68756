"""The SQLite memory: what it keeps, what it refuses, and that learning is all or nothing."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from conftest import DELIVER, TOUR, tell_all

from teachable import Agent
from teachable.errors import MemoryFileError
from teachable.memory.store import SCHEMA_VERSION, Memory


def test_memory_has_a_schema_version(memory_file: Path) -> None:
    Memory(memory_file).close()
    with sqlite3.connect(memory_file) as db:
        row = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    assert row == (str(SCHEMA_VERSION),)


def test_in_memory_keeps_nothing(tmp_path: Path) -> None:
    tell_all(Agent(memory=":memory:"), TOUR)
    assert Agent(memory=":memory:").learned_tasks() == []
    assert list(tmp_path.iterdir()) == []


def test_episodes_record_every_run_with_the_state_at_each_subtask(memory_file: Path) -> None:
    agent = Agent(memory=memory_file, without_models=["pick-up"])
    tell_all(agent, ["Say 'Hello.'", *DELIVER])
    episodes = Memory(memory_file).episodes("office")
    assert [e.task for e in episodes] == ["say", "deliver(entity, to:entity)"]
    deliver = episodes[1]
    assert [str(s.subtask) for s in deliver.steps] == [
        "pick-up(package)",
        "find(david)",
        "give(package, to: david)",
    ]
    assert deliver.start_state == deliver.steps[0].start_state
    give = deliver.steps[2]
    assert any(str(a) == "grabbed(package)" for a in give.start_state)
    assert any(str(a) == "visible(david)" for a in give.start_state)


def test_a_file_that_is_not_a_database_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "bad.sqlite"
    bad.write_bytes(b"\x00garbage" * 1000)
    with pytest.raises(MemoryFileError, match="not a usable teachable memory file"):
        Memory(bad)
    assert bad.read_bytes() == b"\x00garbage" * 1000


def test_another_programs_database_is_refused_and_left_alone(tmp_path: Path) -> None:
    other = tmp_path / "other.sqlite"
    with sqlite3.connect(other) as db:
        db.execute("CREATE TABLE songs (title TEXT)")
    with pytest.raises(MemoryFileError, match="not a teachable memory"):
        Memory(other)
    with sqlite3.connect(other) as db:
        assert db.execute("SELECT name FROM sqlite_master").fetchall() == [("songs",)]


def test_a_newer_schema_is_refused(memory_file: Path) -> None:
    Memory(memory_file).close()
    with sqlite3.connect(memory_file) as db:
        db.execute("UPDATE meta SET value='99' WHERE key='schema_version'")
    with pytest.raises(MemoryFileError, match="schema version 99"):
        Memory(memory_file)


# A child process that teaches tasks and stops dead in the middle of writing one: after
# the TCN and its rules are written, before the transaction commits.
CHILD = textwrap.dedent(
    """
    import os, sys, time
    from teachable import Agent
    from teachable.memory import store

    memory = store.Memory(sys.argv[1])
    original = store.Memory._add_episode

    def stall(self, domain, episode):
        original(self, domain, episode)
        if episode.task.startswith("patrol"):
            print("IN-TRANSACTION", flush=True)
            time.sleep(120)

    store.Memory._add_episode = stall
    agent = Agent(memory=memory)
    for line in ["Patrol the hallway.", "Go to the copy room.", "Go to the kitchen.",
                 "You are done."]:
        agent.tell(line)
    """
)


def test_a_process_killed_while_learning_leaves_memory_intact(memory_file: Path) -> None:
    tell_all(Agent(memory=memory_file), TOUR)
    before = Memory(memory_file)
    tasks_before = before.all_tcns()
    rules_before = before.proposals("office")
    before.close()
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD, str(memory_file)], stdout=subprocess.PIPE, text=True
    )
    assert child.stdout is not None
    assert child.stdout.readline().strip() == "IN-TRANSACTION"
    child.kill()
    child.wait(timeout=30)
    after = Memory(memory_file)  # readable: a damaged file would raise here
    assert after.all_tcns() == tasks_before
    assert after.proposals("office") == rules_before
    assert [e.task for e in after.episodes("office")] == ["lead(concept:tour)"]
    again = Agent(memory=after).tell("Lead a tour.")
    assert [e.type for e in again].count("action") == 4


def test_episode_starts_are_kept_as_changes_in_chains_that_read_back_whole(
    tmp_path: Path,
) -> None:
    """Each start is kept against the end of the episode before, a whole one every CHAIN
    episodes; an episode a rolled-back transaction took out is never kept against."""
    from teachable.memory import episodes as kept
    from teachable.tasks.episode import Episode
    from teachable.world.atoms import atom
    from teachable.world.calls import TaskCall

    world = frozenset(atom("in", f"thing-{i}", "kitchen") for i in range(50))
    memory = Memory(tmp_path / "m.sqlite")
    written = []
    for n in range(kept.CHAIN + 3):
        start = world | {atom("at", "self", f"room-{n}")}
        end = world | {atom("at", "self", f"room-{n + 1}")}
        episode = Episode("go-to", TaskCall("go-to"), start, (), end)
        memory.record("office", episode)
        written.append(episode)
    assert memory.episodes("office") == written
    starts = [r[0] for r in memory.db.execute("SELECT start_state FROM episode ORDER BY id")]
    whole = [n for n, text in enumerate(starts) if text.startswith("[")]
    assert whole == [0, kept.CHAIN]
    assert Memory(tmp_path / "m.sqlite", read_only=True).episodes("office")[-1] == written[-1]

    with pytest.raises(RuntimeError), memory.transaction():  # this episode is rolled back
        memory._add_episode("office", written[0])
        raise RuntimeError
    memory.record("office", written[1])
    assert memory.episodes("office") == [*written, written[1]]
