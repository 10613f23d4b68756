"""Generated office worlds: valid world files of any size that the office dialogs run in."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from teachable import Agent
from teachable.cli import main
from teachable.domains.office.worldgen import (
    MIN_OBJECTS,
    MIN_PEOPLE,
    MIN_ROOMS,
    generate_world,
    split_entities,
    write_world,
)
from teachable.world.worldfile import load_world, parse_world

DIALOG_IDS = {"kitchen", "main-office", "copy-room", "soda", "garbage", "mug", "package"}
DIALOG_IDS |= {"david", "bethany"}
OFFICE_IDS = {"hallway", "conference-room", "table", "fridge", "milk", "pantry", "stapler"}


@settings(max_examples=40, deadline=None)
@given(
    rooms=st.integers(MIN_ROOMS, 12),
    objects=st.integers(MIN_OBJECTS, 40),
    people=st.integers(MIN_PEOPLE, 6),
    seed=st.integers(0, 10_000),
)
def test_every_generated_world_loads(
    tmp_path_factory: pytest.TempPathFactory, rooms: int, objects: int, people: int, seed: int
) -> None:
    path = tmp_path_factory.mktemp("w") / "world.toml"
    write_world(path, rooms, objects, people, seed)
    world = load_world(path)
    kinds = [e.kind for e in world.entities.values()]
    assert kinds.count("location") == rooms
    assert kinds.count("object") == objects
    assert kinds.count("person") == people
    assert set(world.entities) >= DIALOG_IDS
    assert world.domain == "office"


def test_the_same_seed_gives_the_same_world_and_another_seed_another() -> None:
    assert generate_world(8, 60, 4, seed=3) == generate_world(8, 60, 4, seed=3)
    assert generate_world(8, 60, 4, seed=3) != generate_world(8, 60, 4, seed=4)


def test_large_worlds_keep_the_whole_office_and_every_room_is_reachable() -> None:
    world = parse_world(generate_world(*split_entities(1000), seed=1), "big.toml")
    assert len(world.entities) == 1001  # the robot is not counted
    assert set(world.entities) >= DIALOG_IDS | OFFICE_IDS
    assert ("in", "milk", "fridge") in {(a.pred, *a.args) for a in world.initial}
    rooms = {e.id for e in world.entities.values() if e.kind == "location"}
    reached, todo = {"kitchen"}, ["kitchen"]
    while todo:
        here = todo.pop()
        for a, b in world.connections:
            for x, y in ((a, b), (b, a)):
                if x == here and y not in reached:
                    reached.add(y)
                    todo.append(y)
    assert reached == rooms


def test_the_dialog_words_name_one_entity_each() -> None:
    """Random entities never share a word with the dialogs' noun phrases."""
    world = parse_world(generate_world(*split_entities(2000), seed=5), "big.toml")
    for word in ("soda", "garbage", "mug", "package", "copy", "david", "bethany", "main"):
        named = [e.id for e in world.entities.values() if word in e.words]
        assert len(named) == 1, (word, named)


def test_the_office_dialogs_run_in_a_generated_world() -> None:
    world = parse_world(generate_world(*split_entities(300), seed=2), "w.toml")
    agent = Agent(world=world)
    agent.tell("Discard the soda.")
    events = agent.tell("The goal is that the soda is in the garbage.")
    assert [e.text for e in events if e.type == "action"][-1] == "I put the soda in the garbage."
    again = agent.tell("Discard the mug.")
    assert not [e for e in again if e.type == "question"]
    assert ("mug", "garbage") in {a.args for a in agent.state if a.pred == "in"}


def test_the_smallest_world_has_ten_entities_and_smaller_is_refused() -> None:
    assert sum(split_entities(10)) == 10
    parse_world(generate_world(*split_entities(10)), "tiny.toml")
    with pytest.raises(ValueError, match="at least"):
        split_entities(5)
    with pytest.raises(ValueError, match="at least 3 rooms"):
        generate_world(2, 10, 2)


def test_the_command_writes_a_world(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "gen.toml"
    options = ["--rooms", "6", "--objects", "40", "--people", "3", "--seed", "7"]
    code = main(["generate-world", *options, str(out)])
    assert code == 0
    assert "6 rooms, 40 objects, 3 people" in capsys.readouterr().out
    world = load_world(out)
    assert world.name == "gen"
    assert main(["generate-world", "--rooms", "1", str(tmp_path / "x.toml")]) == 2
    assert "at least 3 rooms" in capsys.readouterr().err
