"""Memory files as a careless user or another program leaves them: older versions, other
programs' databases, read-only, locked and damaged files. None of them costs a lesson in
silence, and none is changed unless it is a teachable memory."""

from __future__ import annotations

import contextlib
import io
import json
import os
import pickle
import shutil
import sqlite3
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from conftest import DISCARD, TOUR, actions, questions, tell_all

from teachable import Agent
from teachable.cli import main
from teachable.errors import MemoryBusy, MemoryFileError, MemoryReadOnly
from teachable.memory.schema import APPLICATION_ID, SCHEMA_VERSION
from teachable.memory.store import Memory
from teachable.world.atoms import atom
from teachable.world.entities import SELF

V1 = Path(__file__).resolve().parent / "fixtures" / "memory-v1.sqlite"


def copy_v1(tmp_path: Path) -> Path:
    path = tmp_path / "old.sqlite"
    shutil.copyfile(V1, path)
    return path


def header(path: Path) -> tuple[int, str]:
    with sqlite3.connect(path) as db:
        app = db.execute("PRAGMA application_id").fetchone()[0]
        version = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()[0]
    return app, version


# -- versions ----------------------------------------------------------------------------------


def test_a_version_1_memory_opens_is_migrated_and_keeps_working(tmp_path: Path) -> None:
    path = copy_v1(tmp_path)
    assert header(path) == (0, "1")
    agent = Agent(memory=path)
    assert [t.key for t in agent.learned_tasks()] == [
        "deliver(entity, to:entity)",
        "discard(entity)",
        "lead(concept:tour)",
    ]
    assert header(path) == (APPLICATION_ID, str(SCHEMA_VERSION))
    tour = agent.tell("Lead a tour.")
    assert questions(tour) == [] and actions(tour).count("say") == 0
    assert [a.split("(")[0] for a in actions(tour)] == ["go-to", "say", "go-to", "say"]
    discard = agent.tell("Discard the mug.")
    assert questions(discard) == []
    assert "put-down(mug,garbage)" in actions(discard)
    tell_all(agent, ["Patrol the hallway.", "Go to the copy room.", "You are done."])
    again = Agent(memory=path)
    assert "patrol(entity)" in [t.key for t in again.learned_tasks()]
    assert Agent(world="tabletop", memory=path).learned_tasks()[0].name == "stack"


def test_the_v1_fixture_itself_is_never_changed() -> None:
    assert header(V1) == (0, "1")


V6 = V1.with_name("memory-v6.sqlite")  # discard and the tour taught, run, the tour edited


def test_a_version_6_memory_keeps_its_whole_states_and_adds_changes(tmp_path: Path) -> None:
    """Version 7 keeps each step's state as what changed; the episodes a version 6 file
    kept whole read as they did, opened read-only (not migrated) or migrated."""
    before = Memory(V6, read_only=True).episodes("office")
    assert [(e.task, len(e.steps)) for e in before] == [
        ("discard(entity)", 3),
        ("lead(concept:tour)", 4),
        ("discard(entity)", 4),
        ("go-to", 1),
    ]
    path = tmp_path / "v6.sqlite"
    shutil.copyfile(V6, path)
    agent = Agent(memory=path)
    assert header(path) == (APPLICATION_ID, str(SCHEMA_VERSION))
    assert Memory(path).episodes("office") == before
    assert questions(agent.tell("Discard the soda.")) == []
    assert len(actions(agent.tell("Lead a tour."))) == 3  # as edited in version 6
    after = Memory(path).episodes("office")
    assert after[:4] == before
    assert [str(s.subtask) for s in after[4].steps][-1] == "put-down(soda, in: garbage)"
    with sqlite3.connect(path) as db:
        kept = [json.loads(r[0]) for r in db.execute("SELECT start_state FROM episode_step")]
    assert all(isinstance(k, list) for k in kept[:12]) and all("added" in k for k in kept[12:])
    again = Memory(tmp_path / "v7.sqlite")  # the old episodes, kept as changes, read the same
    for episode in before:
        again.record("office", episode)
    assert again.episodes("office") == before


def test_the_v6_fixture_itself_is_never_changed() -> None:
    assert header(V6) == (APPLICATION_ID, "6")


V7 = V1.with_name("memory-v7.sqlite")  # discard, the tour, deliver; toss, a fact, an edit


def test_a_version_7_memory_opens_read_only_and_migrates_with_its_tasks_indexed(
    tmp_path: Path,
) -> None:
    """Version 8 indexes the tasks by name and by what their models change (memory/index.py);
    a version 7 file works read-only, unindexed, and migrated, indexed, the same."""
    keys = ["deliver(entity, to:entity)", "discard(entity)", "lead(concept:tour)"]
    old = Agent(memory=Memory(V7, read_only=True))
    assert not old.memory.indexed and [t.key for t in old.learned_tasks()] == keys
    tossed = ["pick-up(mug)", "approach(garbage)", "put-down(mug,garbage)"]
    assert actions(old.tell("Toss the mug.")) == tossed
    path = tmp_path / "v7.sqlite"
    shutil.copyfile(V7, path)
    agent = Agent(memory=path)
    assert header(path) == (APPLICATION_ID, str(SCHEMA_VERSION)) and agent.memory.indexed
    with sqlite3.connect(path) as db:
        shapes = dict(db.execute("SELECT key, shape FROM tcn").fetchall())
        kept = {r[0] for r in db.execute("SELECT shape FROM shape")}
    assert sorted(shapes) == keys and set(shapes.values()) == kept and None not in kept
    assert [t.key for t in agent.learned_tasks()] == keys
    assert agent.knowledge.facts and agent.knowledge.synonyms == {"toss": "discard"}
    assert actions(agent.tell("Toss the mug.")) == tossed
    assert len(actions(agent.tell("Lead a tour."))) == 3  # as edited in version 7
    tell_all(agent, ["Patrol the hallway.", "Go to the copy room.", "You are done."])
    assert "patrol(entity)" in [t.key for t in Agent(memory=path).learned_tasks()]


def test_the_v7_fixture_itself_is_never_changed() -> None:
    assert header(V7) == (APPLICATION_ID, "7")


V8 = V1.with_name("memory-v8.sqlite")  # discard taught and run, then five one-step commands


def test_a_version_8_memory_keeps_its_whole_starts_and_chains_new_ones(tmp_path: Path) -> None:
    """Version 9 keeps an episode's start as what changed since the end of the episode
    before; the episodes a version 8 file kept whole read as they did, read-only or
    migrated, and the new ones written after them read back as they were."""
    before = Memory(V8, read_only=True).episodes("office")
    tasks = ["discard(entity)", "go-to", "approach", "open", "close", "go-to"]
    assert [e.task for e in before] == tasks
    path = tmp_path / "v8.sqlite"
    shutil.copyfile(V8, path)
    agent = Agent(memory=path)
    assert header(path) == (APPLICATION_ID, str(SCHEMA_VERSION))
    assert Memory(path).episodes("office") == before
    assert questions(agent.tell("Discard the mug.")) == []
    agent.tell("Go to the kitchen.")
    agent.tell("Go to the main office.")
    after = Memory(path).episodes("office")
    assert after[: len(before)] == before
    assert [e.task for e in after[len(before) :]] == ["discard(entity)", "go-to", "go-to"]
    assert atom("at", SELF, "main-office") in after[-1].end_state
    assert atom("at", SELF, "kitchen") in after[-1].start_state
    with sqlite3.connect(path) as db:
        starts = [json.loads(r[0]) for r in db.execute("SELECT start_state FROM episode")]
    assert all(isinstance(s, list) for s in starts[: len(before)])
    assert isinstance(starts[len(before)], list)  # the first of a process is whole
    assert all(s["since"] for s in starts[len(before) + 1 :])  # then changes since the last
    assert Memory(path, read_only=True).episodes("office", "go-to")[-1] == after[-1]


def test_the_v8_fixture_itself_is_never_changed() -> None:
    assert header(V8) == (APPLICATION_ID, "8")


# -- other programs' databases --------------------------------------------------------------


def other_database(tmp_path: Path, *statements: str) -> Path:
    path = tmp_path / "other.sqlite"
    with sqlite3.connect(path) as db:
        for statement in statements:
            db.execute(statement)
    return path


@pytest.mark.parametrize(
    "statements",
    [
        ["CREATE VIEW answer AS SELECT 42"],
        ["PRAGMA user_version = 7"],
        ["PRAGMA application_id = 1234"],
        ["CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)"],
    ],
    ids=["a view", "user_version", "application_id", "a meta table"],
)
def test_another_programs_database_is_refused_unchanged(
    tmp_path: Path, statements: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    path = other_database(tmp_path, *statements)
    before = path.read_bytes()
    with pytest.raises(MemoryFileError, match="not a teachable memory"):
        Memory(path)
    for command in (["tasks"], ["run", str(tmp_path / "script.txt")]):
        (tmp_path / "script.txt").write_text("Go to the kitchen.\n")
        assert main([*command, "--memory", str(path)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "not a teachable memory" in err
    assert path.read_bytes() == before


# -- read-only files and folders -------------------------------------------------------------


OFFICE = Agent().world  # read here: the child may not be able to read the package's files


def _warm() -> None:
    """Read, before the child loses its rights, what the agent reads on first use (the
    parser, the word lists, the English data), as a real session would have."""
    agent = Agent(world=OFFICE)
    tell_all(agent, [*DISCARD, "Discard the mug.", *TOUR, "Could you go to the kitchen?"])


def unprivileged(work: Callable[[], Any]) -> Any:
    """Run `work` in a child process that cannot write what its owner may not (root would
    write anyway, so as root the child becomes nobody); return what it returned."""
    _warm()
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child
        os.close(read)
        try:
            if os.geteuid() == 0:
                os.setgid(65534)
                os.setuid(65534)
            result: Any = ("ok", work())
        except BaseException as e:
            result = ("raised", type(e).__name__, str(e))
        with os.fdopen(write, "wb") as out:
            pickle.dump(result, out)
        os._exit(0)
    os.close(write)
    with os.fdopen(read, "rb") as inp:
        data = inp.read()
    os.waitpid(pid, 0)
    return pickle.loads(data)


@pytest.fixture
def open_dir() -> Iterator[Path]:
    """A folder that anyone may enter (pytest's own are only for their owner), so that the
    unprivileged child reaches the files in it."""
    folder = Path(tempfile.mkdtemp(prefix="teachable-test-"))
    folder.chmod(0o755)
    yield folder
    for sub in folder.rglob("*"):
        with contextlib.suppress(OSError):
            sub.chmod(0o755 if sub.is_dir() else 0o644)
    shutil.rmtree(folder, ignore_errors=True)


def taught_memory(folder: Path) -> Path:
    folder.mkdir()
    path = folder / "memory.sqlite"
    tell_all(Agent(memory=path), DISCARD)
    return path


def test_a_read_only_file_is_refused_at_start_unless_read_only_is_asked(open_dir: Path) -> None:
    tmp_path = open_dir
    path = taught_memory(tmp_path / "m")
    path.parent.chmod(0o755)
    path.chmod(0o444)
    before = path.read_bytes()

    def refuse() -> str:
        try:
            Memory(path)
        except MemoryReadOnly as e:
            return str(e)
        return "opened"

    said = unprivileged(refuse)
    assert said[0] == "ok" and "cannot be written" in said[1] and "--read-only" in said[1]

    def use() -> tuple[list[str], list[str]]:
        agent = Agent(world=OFFICE, memory=Memory(path, read_only=True))
        repeat = agent.tell("Discard the mug.")
        taught = tell_all(agent, TOUR)
        return actions(repeat), [e.text for e in taught if e.type == "message"]

    result = unprivileged(use)
    assert result[0] == "ok", result
    repeated, messages = result[1]
    assert "put-down(mug,garbage)" in repeated
    assert any("read-only" in m and "lead a tour" in m for m in messages)
    assert path.read_bytes() == before


def test_a_memory_in_a_read_only_folder_is_refused_at_start(open_dir: Path) -> None:
    tmp_path = open_dir
    path = taught_memory(tmp_path / "m")
    path.chmod(0o666)
    path.parent.chmod(0o555)  # the file may be written, but no journal can be made beside it
    try:
        result = unprivileged(lambda: Memory(path))
    finally:
        path.parent.chmod(0o755)
    assert result[0] == "raised" and result[1] == "MemoryReadOnly", result


def test_the_cli_refuses_a_read_only_memory_in_one_line(open_dir: Path) -> None:
    tmp_path = open_dir
    path = taught_memory(tmp_path / "m")
    path.parent.chmod(0o755)
    path.chmod(0o444)
    script = tmp_path / "script.txt"
    script.write_text("Discard the mug.\n")
    script.chmod(0o444)
    world = tmp_path / "office.toml"  # where the child can read it
    shutil.copyfile(OFFICE.source, world)
    world.chmod(0o444)

    def run(*extra: str) -> tuple[int, str, str]:
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(["run", str(script), "--world", str(world), "--memory", str(path), *extra])
        return code, out.getvalue(), err.getvalue()

    refused = unprivileged(run)
    assert refused[0] == "ok"
    code, out, err = refused[1]
    assert code == 2 and out == "" and err.count("\n") == 1 and "--read-only" in err
    used = unprivileged(lambda: run("--read-only"))
    code, out, err = used[1]
    assert code == 0 and "(I put the mug in the garbage.)" in out and "read-only" in err


# -- locked files --------------------------------------------------------------------------


def test_a_locked_memory_is_waited_for_then_refused_with_the_right_advice(tmp_path: Path) -> None:
    path = taught_memory(tmp_path / "m")
    other = sqlite3.connect(path, isolation_level=None)
    other.execute("BEGIN EXCLUSIVE")
    try:
        with pytest.raises(MemoryBusy, match="in use: another process") as caught:
            Memory(path, busy_wait=0.3)
        assert "move this one away" not in str(caught.value)
    finally:
        other.execute("ROLLBACK")
        other.close()
    assert len(Memory(path, busy_wait=0.3).tcns("office")) == 1


def test_a_lesson_learned_while_the_file_is_locked_is_kept_and_written_later(
    tmp_path: Path,
) -> None:
    path = taught_memory(tmp_path / "m")
    agent = Agent(memory=Memory(path, busy_wait=0.2))
    other = sqlite3.connect(path, isolation_level=None)
    other.execute("BEGIN IMMEDIATE")  # another writer holds the file
    try:
        events = tell_all(agent, TOUR)
        said = [e.text for e in events if e.type == "message"]
        assert any("locked" in m and "lead a tour" in m for m in said)
        repeat = agent.tell("Lead a tour.")  # known already, though not yet written
        assert questions(repeat) == [] and len(actions(repeat)) == 4
    finally:
        other.execute("ROLLBACK")
        other.close()
    later = agent.tell("Go to the kitchen.")
    assert "I have now written what I learned to the memory file." in [e.text for e in later]
    assert "lead(concept:tour)" in [t.key for t in Memory(path).tcns("office")]


# -- damaged contents ------------------------------------------------------------------------


def test_a_lost_rule_table_is_made_anew_and_said(tmp_path: Path) -> None:
    path = taught_memory(tmp_path / "m")
    with sqlite3.connect(path) as db:
        db.execute("DROP TABLE rule")
    memory = Memory(path)
    assert any("learned rules" in p for p in memory.problems)
    agent = Agent(memory=memory)
    assert [t.name for t in agent.learned_tasks()] == ["discard"]
    events = agent.tell("Discard the mug.")
    assert "put-down(mug,garbage)" in actions(events)  # search still knows how


@pytest.mark.parametrize("body", ["{not json", '{"name": 5}', "[]"])
def test_a_damaged_task_is_named_and_the_others_go_on(
    tmp_path: Path, body: str, capsys: pytest.CaptureFixture[str]
) -> None:
    path = taught_memory(tmp_path / "m")
    tell_all(Agent(memory=path), TOUR)
    with sqlite3.connect(path) as db:
        db.execute("UPDATE tcn SET body=? WHERE key='discard(entity)'", (body,))
    memory = Memory(path)
    assert [t.key for t in memory.tcns("office")] == ["lead(concept:tour)"]
    assert any("discard(entity)" in p and "damaged" in p for p in memory.problems)
    agent = Agent(memory=memory)
    assert len(actions(agent.tell("Lead a tour."))) == 4
    assert main(["tasks", "--memory", str(path)]) == 0
    out, err = capsys.readouterr()
    assert "lead(concept:tour)" in out and "discard(entity)" in err and "damaged" in err
    assert main(["show", "lead", "--memory", str(path)]) == 0


# -- text that cannot be stored ---------------------------------------------------------------


def test_a_lone_surrogate_is_refused_before_it_reaches_memory(tmp_path: Path) -> None:
    path = tmp_path / "memory.sqlite"
    agent = Agent(memory=path)
    events = agent.tell("Say '\ud800'.")
    assert [e.type for e in events] == ["instructor", "error"]
    assert "not valid text" in events[1].text
    assert events[0].text == "Say '\ufffd'."
    tell_all(agent, TOUR[:3])
    inside = agent.tell("Say 'Hello \udcff.'")
    assert "not valid text" in inside[1].text and inside[-1].text == "What do I do next?"
    done = tell_all(agent, TOUR[3:])
    assert done[-1].text == "I am ready for a new task."
    assert [t.key for t in Memory(path).tcns("office")] == ["lead(concept:tour)"]
    for e in agent.transcript:
        e.text.encode("utf-8")  # everything kept can be stored and sent


def test_chat_refuses_bytes_that_are_not_utf8_without_a_traceback(tmp_path: Path) -> None:
    teachable = Path(sys.executable).with_name("teachable")
    done = subprocess.run(
        [str(teachable), "chat", "--memory", ":memory:"],
        input=b"Say '\xff'.\nSay 'fine'.\n",
        capture_output=True,
        timeout=60,
        env={**os.environ, "TEACHABLE_LOG": str(tmp_path / "log")},
    )
    out, err = done.stdout.decode(), done.stderr.decode()
    assert done.returncode == 0, err
    assert "Traceback" not in out + err
    assert "not valid text" in out and "(I say 'fine')" in out


def test_a_memory_in_a_missing_folder_says_it_made_the_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "new" / "deeper" / "memory.sqlite"
    script = tmp_path / "script.txt"
    script.write_text("Go to the kitchen.\n")
    assert main(["run", str(script), "--memory", str(path)]) == 0
    err = capsys.readouterr().err
    assert f"I created the folder {path.parent} for the memory file." in err
    assert path.exists()


def test_a_world_of_an_unknown_domain_names_its_file(tmp_path: Path) -> None:
    from teachable.errors import WorldFileError

    world = tmp_path / "lab.toml"
    world.write_text(
        'domain = "spaceship"\n[robot]\nstart = "deck"\n[[location]]\nid = "deck"\n',
        encoding="utf-8",
    )
    with pytest.raises(WorldFileError) as caught:
        Agent(world=world)
    assert str(world) in str(caught.value) and "no domain 'spaceship'" in str(caught.value)


def test_a_version_3_memory_numbers_its_subgoals_as_graph_nodes_and_runs_unchanged(
    tmp_path: Path,
) -> None:
    """Made by the code before the goal graph: tasks kept as lists of subgoals."""
    path = tmp_path / "v3.sqlite"
    shutil.copyfile(V1.parent / "memory-v3.sqlite", path)
    assert header(path) == (APPLICATION_ID, "3")
    agent = Agent(memory=path)
    assert header(path) == (APPLICATION_ID, str(SCHEMA_VERSION))
    (tour,) = [t for t in agent.learned_tasks() if t.name == "lead"]
    assert [sg.id for sg in tour.subgoals] == [1, 2, 3, 4]
    with sqlite3.connect(path) as db:
        (body,) = db.execute("SELECT body FROM tcn WHERE name = 'lead'").fetchone()
    assert [node["id"] for node in json.loads(body)["subgoals"]] == [1, 2, 3, 4]
    led = agent.tell("Lead a tour.")
    assert questions(led) == []
    assert [a.split("(")[0] for a in actions(led)] == ["go-to", "say", "go-to", "say"]
    assert questions(agent.tell("Toss the mug.")) == []  # a synonym kept by version 3
    delivered = Agent(memory=path, without_models=["pick-up"]).tell("Deliver the soda to Bethany.")
    assert questions(delivered) == [] and "give(soda,bethany)" in actions(delivered)
