"""Facts from the instructor: "The milk is in the fridge." becomes a belief the world may later
contradict; "The fork is a utensil." and "The mug is David's." last, in the memory file,
across restarts. Either is used by grounding, conditions and search. A fact that contradicts
what the agent sees is answered with what it sees and changes nothing; one that names
something unknown says so."""

from __future__ import annotations

import shutil
import sqlite3
from pathlib import Path

import pytest
from conftest import DISCARD, actions, errors, questions, tell_all

from teachable import Agent, Event
from teachable.language.frames import (
    CATEGORY,
    IDENTITY,
    Clause,
    DoneFrame,
    FactFrame,
    GoalFrame,
    NounPhrase,
    SynonymFrame,
)
from teachable.language.parser import parse
from teachable.memory.schema import SCHEMA_VERSION
from teachable.memory.store import Memory
from teachable.world.atoms import atom

FIXTURES = Path(__file__).resolve().parent / "fixtures"
KITCHEN = """
name = "cutlery"
domain = "office"

[robot]
start = "kitchen"

[[location]]
id = "kitchen"
connects = ["main-office"]

[[location]]
id = "main-office"
categories = ["main-office", "office"]
connects = ["kitchen"]

[[object]]
id = "drawer"
properties = ["openable", "receptacle"]
in = "kitchen"

[[object]]
id = "fork"
properties = ["grabbable"]
in = "kitchen"

[[object]]
id = "spoon"
properties = ["grabbable"]
in = "drawer"

[[object]]
id = "mug"
properties = ["grabbable"]
in = "kitchen"

[[person]]
id = "david"
in = "main-office"
"""


def said(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type in ("message", "error", "question")]


def cutlery(tmp_path: Path) -> Path:
    path = tmp_path / "cutlery.toml"
    path.write_text(KITCHEN, encoding="utf-8")
    return path


def same_after(agent: Agent, line: str) -> list[str]:
    """Tell a fact that must change nothing; what the agent said."""
    state, beliefs, facts = agent.state, agent.beliefs, set(agent.knowledge.facts)
    events = agent.tell(line)
    assert (agent.state, agent.beliefs, agent.knowledge.facts) == (state, beliefs, facts)
    assert actions(events) == []
    return said(events)


# -- reading -----------------------------------------------------------------------------------

SODA = NounPhrase("The soda", "soda", (), "the")


@pytest.mark.parametrize(
    ("text", "clause"),
    [
        (
            "The soda is in the pantry.",
            Clause(SODA, "in", NounPhrase("the pantry", "pantry", (), "the")),
        ),
        ("The soda is a drink.", Clause(SODA, CATEGORY, NounPhrase("a drink", "drink", (), "a"))),
        ("The soda is David's.", Clause(SODA, "david's")),
        ("The soda isn't open.", Clause(SODA, "open", negated=True)),
        ("The soda is now open.", Clause(SODA, "open")),
        (
            "David's office is the main office.",
            Clause(
                NounPhrase("David's office", "office", ("david's",)),
                IDENTITY,
                NounPhrase("the main office", "office", ("main",), "the"),
            ),
        ),
    ],
)
def test_a_fact_said_alone_reads_as_a_fact(text: str, clause: Clause) -> None:
    assert parse(text) == FactFrame(text, (clause,))


def test_facts_join_and_share_subjects() -> None:
    frame = parse("The soda and the mug are in the garbage and the fridge is open.")
    assert isinstance(frame, FactFrame)
    assert [(c.subject.head, c.relation) for c in frame.clauses] == [
        ("soda", "in"),
        ("mug", "in"),
        ("fridge", "open"),
    ]
    assert isinstance(parse("David has the package."), FactFrame)
    assert isinstance(parse("Bethany is in the conference room."), FactFrame)  # not a command


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("The goal is that the soda is in the garbage.", GoalFrame),
        ("The soda should be in the garbage.", GoalFrame),
        ("The soda needs to end up in the garbage.", GoalFrame),
        ("Make sure that the fridge is closed.", GoalFrame),
        ("You are done.", DoneFrame),
        ("You are finished.", DoneFrame),
        ("Junk is the same as discard.", SynonymFrame),
    ],
)
def test_goals_wishes_and_the_end_keep_their_meaning(text: str, kind: type) -> None:
    assert isinstance(parse(text), kind)


# -- beliefs: where things are and what state they are in -------------------------------------


def test_where_a_thing_out_of_view_is_becomes_a_belief() -> None:
    agent = Agent()
    assert atom("in", "milk", "fridge") not in agent.beliefs
    assert said(agent.tell("The milk is in the fridge.")) == ["Ok."]
    assert atom("in", "milk", "fridge") in agent.beliefs
    assert agent.knowledge.facts == set()  # a belief, not kept in memory
    assert said(agent.tell("What is in the fridge?")) == ["In the fridge there is the milk."]
    assert said(agent.tell("Where is the milk?")) == [
        "I was told that the milk is in the fridge, in the kitchen."
    ]
    assert said(agent.tell("Pick it up.")) == []  # "it" is the milk


def test_a_belief_told_is_corrected_by_what_the_robot_then_sees() -> None:
    agent = Agent()
    agent.tell("David is in the copy room.")
    assert atom("in", "david", "copy-room") in agent.beliefs
    agent.tell("Go to the copy room.")
    assert atom("in", "david", "copy-room") not in agent.beliefs  # he is not there
    assert said(agent.tell("Where is David?")) == [
        "I don't know where David is: I have not seen them."
    ]
    agent.tell("The stapler is in the kitchen.")  # told while it sees the stapler here
    assert atom("in", "stapler", "copy-room") in agent.beliefs


def test_a_fact_replaces_what_it_makes_false() -> None:
    agent = Agent()
    agent.tell("Go to the hallway.")
    agent.tell("The milk is in the fridge and the fridge is open.")
    assert {atom("in", "milk", "fridge"), atom("open", "fridge")} <= agent.beliefs
    assert said(agent.tell("The milk is on the table and the fridge is closed.")) == ["Ok."]
    assert atom("in", "milk", "fridge") not in agent.beliefs
    assert atom("open", "fridge") not in agent.beliefs
    assert {atom("on", "milk", "table"), atom("closed", "fridge")} <= agent.beliefs
    agent.tell("The milk is not on the table.")
    assert not any(a.pred in ("in", "on") and a.args[0] == "milk" for a in agent.beliefs)


@pytest.mark.parametrize(
    ("line", "answer"),
    [
        ("The soda is on the table.", "No, I see the soda in the kitchen."),
        ("The soda is in the garbage.", "No, I see the soda in the kitchen."),
        ("The package is in the kitchen.", "No, I see the package on the table."),
        ("The soda is not in the kitchen.", "No, I see the soda in the kitchen."),
        ("The fridge is open.", "No, I see that the fridge is closed."),
        ("The fridge isn't closed.", "No, I see that the fridge is closed."),
        ("Bethany is in the kitchen.", "No, I don't see that Bethany is in the kitchen."),
        ("David has the soda.", "No, I see the soda in the kitchen."),
        ("You are in the hallway.", "No, I am in the kitchen."),
        ("You are holding the mug.", "No, I see the mug in the kitchen."),
        ("The soda is a person.", "No, the soda is an object."),
        ("Bethany is not a person.", "No, Bethany is a person."),
    ],
)
def test_a_fact_against_what_the_agent_sees_is_answered_with_what_it_sees(
    line: str, answer: str
) -> None:
    assert same_after(Agent(), line) == [answer]


def test_a_fact_it_sees_already_changes_nothing() -> None:
    agent = Agent()
    assert same_after(agent, "The soda is in the kitchen.") == ["Ok."]
    assert same_after(agent, "The package is on the table and the fridge is closed.") == ["Ok."]


@pytest.mark.parametrize(
    ("line", "error"),
    [
        ("The unicorn is in the kitchen.", "I don't know of any unicorn."),
        ("The milk is in the unicorn.", "I don't know of any unicorn."),
        ("The blorp is in the fridge.", "I don't know the word 'blorp'."),
        ("The mug is fragile.", "I don't know the word 'fragile'."),
        ("The milk is in the table.", "That can't be: the table is not a container."),
        ("The soda is the unicorn.", "I don't know of any unicorn."),
        ("The mug is Zorblax's.", "I don't know the word 'zorblax'."),
        ("The soda is the mug.", "'The soda' and 'the mug' are two different things to me."),
    ],
)
def test_a_fact_naming_something_unknown_says_so(line: str, error: str) -> None:
    agent = Agent()
    state, beliefs = agent.state, agent.beliefs
    assert errors(agent.tell(line)) == [error]
    assert (agent.state, agent.beliefs, agent.knowledge.facts) == (state, beliefs, set())


def test_which_one_is_asked_and_the_answer_completes_the_fact() -> None:
    agent = Agent()
    agent.tell("Go to the hallway.")
    assert said(agent.tell("David is in the room.")) == [
        "Which one do you mean: the conference room or the copy room?"
    ]
    assert said(agent.tell("The copy room.")) == ["Ok."]
    assert atom("in", "david", "copy-room") in agent.beliefs


def test_search_plans_with_what_it_was_told() -> None:
    agent = Agent()
    agent.tell("Approach the fridge.")
    agent.tell("The milk is in the fridge.")
    done = tell_all(agent, ["Discard the milk.", "The goal is that the milk is in the garbage."])
    assert actions(done)[0] == "open(fridge)" and "find(milk)" not in actions(done)
    assert atom("in", "milk", "garbage") in agent.state


def test_a_task_waiting_for_the_instructor_goes_on_with_what_it_is_told() -> None:
    agent = Agent()
    agent.tell("Discard the milk.")
    events = agent.tell("The milk is in the fridge.")
    assert said(events) == ["Ok.", "What is the goal or first subtask?"]


# -- what lasts: kinds, properties, owners, in semantic memory --------------------------------


def test_a_new_kind_names_the_thing_and_survives_a_restart(tmp_path: Path) -> None:
    memory, world = tmp_path / "m.sqlite", cutlery(tmp_path)
    agent = Agent(world=world, memory=memory)
    assert errors(agent.tell("Pick up the utensil.")) == ["I don't see a utensil."]
    assert said(agent.tell("The fork is a utensil.")) == ["Ok."]
    assert atom("utensil", "fork") in agent.beliefs
    assert actions(agent.tell("Pick up the utensil.")) == ["pick-up(fork)"]
    agent.memory.close()
    again = Agent(world=world, memory=memory)
    assert atom("utensil", "fork") in again.beliefs
    assert said(again.tell("The spoon is a utensil.")) == ["Ok."]
    assert atom("utensil", "spoon") in again.beliefs
    assert said(again.tell("Is the spoon a utensil?")) == ["Yes: the spoon is a utensil."]
    assert actions(again.tell("Pick up the utensil.")) == ["pick-up(fork)"]  # the one in view
    assert actions(again.tell("Open the drawer.")) == ["approach(drawer)", "open(drawer)"]
    assert said(again.tell("Find the utensil.")) == [  # both in view now
        "Which one do you mean: the fork or the spoon?"
    ]


def test_a_kind_of_several_words_is_also_its_head(tmp_path: Path) -> None:
    agent = Agent(world=cutlery(tmp_path))
    agent.tell("The fork is a kitchen utensil.")
    assert {atom("kitchen-utensil", "fork"), atom("utensil", "fork")} <= agent.beliefs
    assert actions(agent.tell("Pick up the utensil.")) == ["pick-up(fork)"]


def test_a_kind_or_property_the_world_knows_is_kept_too(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite"
    agent = Agent(memory=memory)
    agent.tell("The mug is a cup.")
    agent.tell("The soda is red.")
    assert agent.knowledge.facts == {atom("cup", "mug"), atom("red", "soda")}
    assert actions(agent.tell("Pick up the red cup.")) == []  # no red cup
    assert actions(agent.tell("Pick up the cup.")) == ["pick-up(mug)"]
    assert said(agent.tell("The mug is a mug.")) == ["Ok."]  # the world says so: nothing kept
    assert Agent(memory=memory).knowledge.facts == {atom("cup", "mug"), atom("red", "soda")}


def test_an_owner_names_the_thing(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite"
    agent = Agent(memory=memory)
    assert errors(agent.tell("Go to David's office.")) == ["I don't know which office is David's."]
    assert said(agent.tell("David's office is the main office.")) == ["Ok."]
    assert said(agent.tell("The mug is David's.")) == ["Ok."]
    assert {atom("belongs-to", "main-office", "david"), atom("belongs-to", "mug", "david")} <= (
        agent.beliefs
    )
    assert actions(agent.tell("Pick up David's mug.")) == ["pick-up(mug)"]
    assert said(agent.tell("Is the mug David's?")) == ["Yes: the mug is David's."]
    assert said(agent.tell("Is the soda David's?")) == ["No, as far as I can see."]
    assert actions(agent.tell("Go to David's office.")) == ["go-to(main-office)"]
    again = Agent(memory=memory)
    assert actions(again.tell("Go to David's office.")) == ["go-to(main-office)"]


def test_an_owner_and_a_kind_at_once(tmp_path: Path) -> None:
    agent = Agent(world=cutlery(tmp_path))
    agent.tell("The spoon is David's spoon.")
    agent.tell("The fork is David's utensil.")
    assert atom("utensil", "fork") in agent.beliefs
    assert actions(agent.tell("Pick up David's utensil.")) == ["pick-up(fork)"]


def test_what_was_told_can_be_taken_back(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite"
    agent = Agent(memory=memory)
    agent.tell("The mug is David's.")
    agent.tell("The mug is a cup.")
    assert said(agent.tell("The mug is not David's.")) == ["Ok."]
    assert said(agent.tell("The mug is not a cup.")) == ["Ok."]
    assert agent.knowledge.facts == set()
    assert errors(agent.tell("Pick up David's mug.")) == ["I don't know which mug is David's."]
    assert Agent(memory=memory).knowledge.facts == set()
    assert said(agent.tell("The mug is not a mug.")) == ["No, the mug is a mug."]


def test_facts_are_of_their_world(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite"
    Agent(memory=memory).tell("The mug is a cup.")
    assert Agent(world=cutlery(tmp_path), memory=memory).knowledge.facts == set()
    assert Agent(world="tabletop", memory=memory).knowledge.facts == set()
    assert Agent(memory=memory).knowledge.facts == {atom("cup", "mug")}


def test_a_learned_task_finds_its_thing_by_a_kind_told(tmp_path: Path) -> None:
    agent = Agent(memory=tmp_path / "m.sqlite")
    agent.tell("The garbage is a bin.")
    taught = tell_all(agent, ["Discard the soda.", "The goal is that the soda is in the bin."])
    assert "put-down(soda,garbage)" in actions(taught)
    (discard,) = agent.learned_tasks()
    assert discard.implicit_slots[0].description == ("bin",)  # the kind it was told
    again = Agent(memory=tmp_path / "m.sqlite")
    assert questions(again.tell("Discard the mug.")) == []
    assert "put-down(mug,garbage)" in actions(again.transcript)
    elsewhere = Agent(world=cutlery(tmp_path), memory=tmp_path / "m.sqlite")
    assert errors(elsewhere.tell("Discard the mug.")) == [
        "I don't know of any bin, so I can't discard the mug."
    ]


def test_a_read_only_memory_knows_a_fact_until_it_stops(tmp_path: Path) -> None:
    path = tmp_path / "m.sqlite"
    tell_all(Agent(memory=path), DISCARD)
    agent = Agent(memory=Memory(path, read_only=True))
    assert said(agent.tell("The mug is a cup.")) == ["Ok, until I stop: the memory is read-only."]
    assert actions(agent.tell("Pick up the cup.")) == ["pick-up(mug)"]
    assert Agent(memory=path).knowledge.facts == set()


def test_a_version_4_memory_is_migrated_and_keeps_facts(tmp_path: Path) -> None:
    """Made by the code before facts were kept (schema 4, the goal graph)."""
    path = tmp_path / "v4.sqlite"
    shutil.copyfile(FIXTURES / "memory-v4.sqlite", path)
    with sqlite3.connect(path) as db:
        assert db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone() == ("4",)
    agent = Agent(memory=path)
    assert [t.name for t in agent.learned_tasks()] == ["discard", "lead"]
    assert questions(agent.tell("Junk the mug.")) == []  # a synonym kept by version 4
    assert said(agent.tell("The package is a parcel and the package is David's.")) == ["Ok."]
    agent.memory.close()
    with sqlite3.connect(path) as db:
        version = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
        assert version == (str(SCHEMA_VERSION),)
        rows = db.execute("SELECT domain, world, atom FROM fact ORDER BY atom").fetchall()
    assert rows == [
        ("office", "office", "belongs-to(package,david)"),
        ("office", "office", "parcel(package)"),
    ]
    again = Agent(memory=path)
    assert actions(again.tell("Pick up David's parcel.")) == ["pick-up(package)"]
    assert questions(again.tell("Lead a tour.")) == []


def test_the_v4_fixture_itself_is_never_changed() -> None:
    with sqlite3.connect(FIXTURES / "memory-v4.sqlite") as db:
        assert db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone() == ("4",)
        tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    assert "fact" not in tables


def test_a_damaged_fact_is_named_and_the_rest_is_used(tmp_path: Path) -> None:
    path = tmp_path / "m.sqlite"
    agent = Agent(memory=path)
    agent.tell("The mug is a cup.")
    agent.memory.close()
    with sqlite3.connect(path) as db:
        db.execute("INSERT INTO fact VALUES ('office', 'office', 'not an atom', 'now')")
    memory = Memory(path)
    again = Agent(memory=memory)
    assert again.knowledge.facts == {atom("cup", "mug")}
    assert memory.problems == [
        "a fact told about the office world is damaged (ValueError: 'not an atom' is not of "
        "the form pred(a, b) or not pred(a))"
    ]


def test_a_condition_tests_what_was_told() -> None:
    agent = Agent()
    agent.tell("The mug is David's.")
    tell_all(agent, ["Restore the soda.", "If the soda is David's then give the soda to David."])
    assert atom("holding", "david", "soda") not in agent.state  # the soda is nobody's
    agent = Agent()
    agent.tell("The soda is David's.")
    taught = tell_all(
        agent, ["Restore the soda.", "If the soda is David's then give the soda to David."]
    )
    assert "give(soda,david)" in actions(taught)


def test_a_condition_over_a_kind_told_in_an_earlier_session(tmp_path: Path) -> None:
    Agent(memory=tmp_path / "m.sqlite").tell("The mug is a cup.")
    agent = Agent(memory=tmp_path / "m.sqlite")
    taught = tell_all(agent, ["Clean up.", "If something is a cup then put it in the garbage."])
    assert actions(taught)[-1] == "put-down(mug,garbage)"
