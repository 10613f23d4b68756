"""The learned tasks read on demand (memory/learned.py): the mapping holds what reading every
TCN at start would hold, in the same order, decodes a task only when it is used, and gives
the models of tasks stored alike without decoding them."""

from __future__ import annotations

import sqlite3
from dataclasses import replace
from pathlib import Path

from conftest import DISCARD, TOUR, tell_all

from teachable.agent import Agent
from teachable.learning.hierarchy import task_model
from teachable.memory.learned import LearnedTasks
from teachable.memory.store import Memory
from teachable.tasks.episode import Lesson


def _taught(path: Path, copies: int = 0) -> Memory:
    tell_all(Agent(memory=path), [*DISCARD, *TOUR])
    memory = Memory(path)
    discard = next(t for t in memory.tcns("office") if t.name == "discard")
    rules = memory.policy("office", discard.key)
    for i in range(copies):
        copy = replace(discard, name=f"chore-{i}")
        policy = tuple(replace(r, task=copy.key) for r in rules)
        memory.learn(Lesson(copy, policy, (), memory.episodes("office", discard.key)[0]))
    return memory


def test_the_index_holds_what_an_eager_read_holds_and_decodes_on_demand(tmp_path: Path) -> None:
    memory = _taught(tmp_path / "m.sqlite", copies=3)
    eager = {t.identity: t for t in memory.tcns("office")}
    lazy = LearnedTasks(memory, "office")
    assert not lazy._decoded  # nothing read yet
    discard = next(i for i in eager if i[0] == "discard")
    assert discard in lazy and lazy[discard] == eager[discard]
    assert len(lazy._decoded) == 1
    assert [t.name for t in lazy.named("chore-1")] == ["chore-1"] and len(lazy._decoded) == 2
    assert list(lazy) == list(eager) and dict(lazy) == eager
    assert ("discard", (("", "number"),)) not in lazy and lazy.get(("nothing", ())) is None


def test_the_models_of_tasks_stored_alike_are_made_once(tmp_path: Path) -> None:
    memory = _taught(tmp_path / "m.sqlite", copies=5)
    expected = [m for m in (task_model(t) for t in memory.tcns("office")) if m is not None]
    lazy = LearnedTasks(memory, "office")
    assert lazy.models(task_model) == expected
    assert len(lazy._decoded) == 2  # the first chore (discard and the others are alike), the tour


def test_a_damaged_task_is_not_there_once_read(tmp_path: Path) -> None:
    memory = _taught(tmp_path / "m.sqlite", copies=2)
    with sqlite3.connect(memory.path) as db:
        db.execute("UPDATE tcn SET body='{not json' WHERE key='chore-0(entity)'")
    eager = Memory(memory.path)
    expected = {t.identity: t for t in eager.tcns("office")}
    lazy_memory = Memory(memory.path)
    lazy = LearnedTasks(lazy_memory, "office")
    assert lazy.named("chore-0") == [] and ("chore-0", (("", "entity"),)) not in lazy
    assert dict(lazy) == expected
    assert lazy.models(task_model) == [
        m for m in (task_model(t) for t in expected.values()) if m is not None
    ]
    assert lazy_memory.problems == eager.problems


def test_changes_keep_the_order_a_dict_keeps(tmp_path: Path) -> None:
    memory = _taught(tmp_path / "m.sqlite", copies=2)
    eager = {t.identity: t for t in memory.tcns("office")}
    lazy = LearnedTasks(memory, "office")
    first = next(iter(eager))
    renewed = replace(eager[first], preconditions=())
    eager[first] = lazy[first] = renewed
    new = replace(renewed, name="zzz")
    eager[new.identity] = lazy[new.identity] = new
    del eager[first]
    lazy.drop_keys([renewed.key])
    assert list(lazy) == list(eager) and dict(lazy) == eager
