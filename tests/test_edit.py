"""Edits of a learned procedure by sentence, shown back for a yes, kept in memory with who
made them and when, and undone: "Forget the last step of the tour.", "In the tour, go to
the copy room after the main office.", "In the tour, say 'Welcome.' first.", "In the tour,
don't say 'This is the conference room.'", "Undo the last change to the tour."."""

from __future__ import annotations

import shutil
import sqlite3
from pathlib import Path

from conftest import DISCARD, actions, errors, questions, tell_all

from teachable import Agent
from teachable.memory.schema import SCHEMA_VERSION
from teachable.world.atoms import atom

FIXTURES = Path(__file__).resolve().parent / "fixtures"
TOUR = [
    "Lead a tour.",
    "Go to the main office.",
    "Say 'This is the main office.'",
    "Go to the conference room.",
    "Say 'This is the conference room.'",
    "You are done.",
]


def tour_steps(agent: Agent) -> list[str]:
    agent.tell("Go to the kitchen.")
    events = agent.tell("Lead a tour.")
    assert questions(events) == []
    return actions(events)


def test_each_edit_is_shown_back_and_made_on_a_yes_and_lasts_after_a_restart(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, TOUR)
    shown = agent.tell("In the tour, go to the copy room after the main office.")
    assert questions(shown) == [
        "Now the tour is: go to the main office, say 'This is the main office.', go to the "
        "copy room, go to the conference room and say 'This is the conference room.'. "
        "Is that right?"
    ]
    assert agent.tell("Yes.")[-1].text == "Ok, that is how I will do the tour from now on."
    tell_all(agent, ["In the tour, say 'Welcome.' first.", "Yes."])
    tell_all(agent, ["In the tour, don't say 'This is the conference room.'", "Yes."])
    tell_all(agent, ["Forget the last step of the tour.", "Yes."])
    expected = [
        "say(Welcome.)",
        "go-to(main-office)",
        "say(This is the main office.)",
        "go-to(copy-room)",
    ]
    assert tour_steps(agent) == expected
    assert tour_steps(Agent(memory=memory)) == expected  # kept across a restart


def test_no_or_another_sentence_leaves_the_task_as_it_was(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, TOUR)
    before = tour_steps(agent)
    agent.tell("Forget the last step of the tour.")
    assert agent.tell("No.")[-1].text == "Ok, the tour stays as it was."
    agent.tell("In the tour, say 'Welcome.' first.")
    moved = agent.tell("Go to the copy room.")  # not an answer: heard as itself
    assert actions(moved) == ["go-to(copy-room)"]
    assert "from now on" not in agent.tell("Yes.")[-1].text
    assert tour_steps(agent) == before
    assert tour_steps(Agent(memory=memory)) == before


def test_edits_that_cannot_be_made_say_why() -> None:
    agent = Agent()
    assert (
        "I don't know a task I could call the tour"
        in errors(agent.tell("Forget the last step of the tour."))[0]
    )
    tell_all(agent, TOUR)
    missing = errors(agent.tell("In the tour, don't say 'Hello.'"))[0]
    assert missing.startswith("I can't find that step. As I know it, the tour is: go to the main")
    assert "can't be a step" in errors(agent.tell("In the tour, polish the desk first."))[0]
    nowhere = errors(agent.tell("In the tour, say 'Hi.' after the kitchen."))[0]
    assert nowhere.startswith("I can't find that step.")


def test_every_change_is_kept_with_who_and_when_and_the_last_one_can_be_undone(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, TOUR)
    tell_all(agent, ["In the tour, say 'Welcome.' first.", "Yes."])
    tell_all(agent, ["Forget the last step of the tour.", "Yes."])
    with sqlite3.connect(memory) as db:
        rows = db.execute("SELECT task, kind, said, who, made, undone FROM change").fetchall()
    assert [r[:4] for r in rows] == [
        ("lead", "edit", "In the tour, say 'Welcome.' first.", "the instructor"),
        ("lead", "edit", "Forget the last step of the tour.", "the instructor"),
    ]
    assert all(r[4] and not r[5] for r in rows)
    again = Agent(memory=memory)  # the changes are in memory: undone after a restart
    undone = again.tell("Undo the last change to the tour.")
    assert undone[-1].text.startswith(
        'Ok, I have undone "Forget the last step of the tour.", a change the instructor made.'
    )
    assert undone[-1].text.endswith("say 'This is the conference room.'.")
    again.tell("Undo the last change to the tour.")
    assert tour_steps(Agent(memory=memory)) == [
        "go-to(main-office)",
        "say(This is the main office.)",
        "go-to(conference-room)",
        "say(This is the conference room.)",
    ]
    assert "no change to the tour" in errors(again.tell("Undo the last change to the tour."))[0]


def test_forgetting_a_task_is_a_change_that_can_be_undone(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, [*DISCARD, "Toss means discard."])
    tell_all(agent, ["Forget how to discard.", "Yes."])
    assert Agent(memory=memory).learned_tasks() == []
    back = Agent(memory=memory).tell("Undo the last change to discard.")
    assert 'undone "Forget how to discard."' in back[-1].text
    restored = Agent(memory=memory)
    assert [t.key for t in restored.learned_tasks()] == ["discard(entity)"]
    toss = restored.tell("Toss the mug.")  # its rules and its words are back
    # (of two plans as short, which comes first depends on the searches run before)
    assert questions(toss) == [] and "pick-up(mug)" in actions(toss)
    assert atom("in", "mug", "garbage") in restored.state


def test_a_version_5_memory_opens_is_migrated_and_can_be_edited(tmp_path: Path) -> None:
    path = tmp_path / "v5.sqlite"
    shutil.copyfile(FIXTURES / "memory-v5.sqlite", path)
    agent = Agent(memory=path)
    assert [t.key for t in agent.learned_tasks()] == ["discard(entity)", "lead(concept:tour)"]
    with sqlite3.connect(path) as db:
        version = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    assert version == (str(SCHEMA_VERSION),)
    assert questions(agent.tell("Discard the mug.")) == []
    tell_all(agent, ["Forget the last step of the tour.", "Yes."])
    assert tour_steps(Agent(memory=path)) == [
        "go-to(main-office)",
        "say(This is the main office.)",
        "go-to(copy-room)",
    ]
    with sqlite3.connect(FIXTURES / "memory-v5.sqlite") as db:  # the fixture stays as it was
        assert db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone() == ("5",)
