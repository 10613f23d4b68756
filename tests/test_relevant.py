"""The learned tasks' models as the library asks for them (memory/relevant.py): what a
search for a goal is given chooses the models every model would, in the same order, with
the same fluents, for every goal and exclusion; one call's model, and what models delete,
are what the list of them all says. And the memory's check for damage: a file teachable
wrote last is not read whole at every open; any other is."""

from __future__ import annotations

import itertools
import sqlite3
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import DELIVER, DISCARD, TOUR, questions, tell_all

from teachable.agent import Agent
from teachable.errors import MemoryFileError
from teachable.memory.schema import known_intact
from teachable.memory.store import Memory
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.search.grounding import fluent_predicates
from teachable.reasoning.search.relevance import relevant_models
from teachable.tasks.episode import Lesson
from teachable.world.atoms import Literal, parse_atom


def _taught(path: Path) -> Agent:
    agent = Agent(memory=path)
    tell_all(agent, [*DISCARD, *TOUR, *DELIVER])
    memory = agent.memory
    discard = next(t for t in memory.tcns("office") if t.name == "discard")
    episode = memory.episodes("office", discard.key)[0]
    for i in range(4):  # renamed copies, before and after discard in the order
        copy = replace(discard, name=f"{'ab'[i % 2]}chore-{i}")
        memory.learn(Lesson(copy, (), (), replace(episode, task=copy.key)))
    return Agent(memory=path)


GOALS = [
    ("in(mug,garbage)",),
    ("holding(david,package)",),
    ("in(mug,garbage)", "holding(david,package)"),
    ("at(self,kitchen)",),
    ("grabbed(soda)",),
    ("not closed(fridge)",),
]


def _goal(texts: tuple[str, ...]) -> tuple[Literal, ...]:
    return tuple(
        Literal(parse_atom(t.removeprefix("not ")), not t.startswith("not ")) for t in texts
    )


def test_a_search_is_given_what_every_model_would_give_it(tmp_path: Path) -> None:
    agent = _taught(tmp_path / "m.sqlite")
    agent.tell("Discard the soda.")  # a lesson kept this session, after the file's tasks
    signatures = [t.signature for t in agent.learned_tasks()]
    for exclude in (*([s] for s in signatures), [], signatures[:2]):
        lazy = agent.knowledge.library(exclude)
        eager = ModelLibrary(lazy.models)
        assert lazy.models == eager.models
        for texts in GOALS:
            goal = _goal(texts)
            given, every = lazy.planning_for(goal), eager.planning
            assert relevant_models(goal, given) == relevant_models(goal, every)
            assert fluent_predicates(given) == fluent_predicates(every)
        assert lazy._undone == eager._undone
        for model in eager.models:
            assert lazy.for_call(model.call({p.var: "x" for p in model.params})) == (
                eager.for_call(model.call({p.var: "x" for p in model.params}))
            )


def test_a_read_only_memory_of_a_version_without_the_index_searches_with_every_model(
    tmp_path: Path,
) -> None:
    path = tmp_path / "m.sqlite"
    _taught(path)
    with sqlite3.connect(path) as db:  # as if the index were never made
        db.execute("DROP TABLE shape_change")
    memory = Memory(path, read_only=True)
    assert not memory.indexed
    agent = Agent(memory=memory)
    library = agent.knowledge.library()
    for texts in GOALS:
        assert library.planning_for(_goal(texts)) == library.planning
    assert questions(agent.tell("Discard the mug.")) == []


def test_a_lost_index_is_made_anew(tmp_path: Path) -> None:
    path = tmp_path / "m.sqlite"
    _taught(path)
    with sqlite3.connect(path) as db:
        before = db.execute("SELECT * FROM shape ORDER BY shape").fetchall()
        db.execute("DROP TABLE shape")
    assert Memory(path).problems == []  # nothing learned was lost with it
    with sqlite3.connect(path) as db:
        assert db.execute("SELECT * FROM shape ORDER BY shape").fetchall() == before


def _intact(path: Path) -> bool:
    with sqlite3.connect(path) as db:
        return known_intact(db, str(path))


def test_a_file_another_program_wrote_is_checked_whole_at_open(tmp_path: Path) -> None:
    path = tmp_path / "m.sqlite"
    tell_all(Agent(memory=path), DISCARD)
    assert _intact(path)  # teachable wrote it last: not read whole at open
    assert Memory(path, read_only=True).tcns("office")
    with sqlite3.connect(path) as db:
        db.execute("UPDATE tcn SET updated = 'then'")
    assert not _intact(path)
    data = bytearray(path.read_bytes())
    page = int.from_bytes(data[16:18], "big")
    for at in range(len(data) - page, len(data) - page + 64):  # the last page, damaged
        data[at] = 0xFF
    path.write_bytes(bytes(data))
    for read_only in (False, True):
        with pytest.raises(MemoryFileError, match="is damaged"):
            Memory(path, read_only=read_only)
    assert path.read_bytes() == bytes(data)  # nothing was written to it
    cut = tmp_path / "cut.sqlite"  # cut short by a copy that failed: the length says so
    tell_all(Agent(memory=cut), DISCARD)
    cut.write_bytes(cut.read_bytes()[:-4096])
    assert not _intact(cut)


def test_every_exclusion_of_two_gives_the_same_plan_models(tmp_path: Path) -> None:
    agent = _taught(tmp_path / "m.sqlite")
    signatures = [t.signature for t in agent.learned_tasks()]
    for pair in itertools.combinations(signatures, 2):
        lazy = agent.knowledge.library(pair)
        eager = ModelLibrary(lazy.models)
        goal = _goal(GOALS[2])
        given = lazy.planning_for(goal)
        assert relevant_models(goal, given) == relevant_models(goal, eager.planning)
