"""Bad input never crashes the agent or corrupts memory: each gets a clear message and the
session goes on."""

from __future__ import annotations

import shutil
import sqlite3
from pathlib import Path

import pytest
from conftest import errors, questions, tell_all
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from teachable import Agent

INTERNAL = "Something went wrong inside me"


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("", "Please tell me something: a command such as 'Pick up the soda.'"),
        ("   ", "Please tell me something: a command such as 'Pick up the soda.'"),
        ("Pick up the blorp.", "I don't know the word 'blorp'."),
        ("Pick up the unicorn.", "I don't see a unicorn."),
        ("Pick up the table.", "I can't pick up the table: the table can't be picked up."),
        ("Close the fridge.", "I can't close the fridge: the fridge is already closed."),
        ("Find.", "I know how to find, but you did not say what to find."),
        ("the the the", "I don't understand 'the the the'"),
        ("Überraschung!", "I don't know the word 'überraschung'."),
    ],
)
def test_bad_input_gets_a_clear_message(line: str, expected: str) -> None:
    agent = Agent()
    events = agent.tell(line)
    assert events[0].type == "instructor"
    said = [e.text for e in events[1:] if e.type in ("error", "message")]
    assert len(said) == 1 and said[0].startswith(expected), said
    # the session goes on
    assert [e.type for e in agent.tell("Pick up the soda.")] == ["instructor", "action"]


def test_a_very_long_line_is_refused_without_parsing() -> None:
    events = Agent().tell("pick up the soda " * 6000)
    assert errors(events) == [
        "That is 101999 characters long; I understand one sentence of at most 1000 "
        "characters at a time."
    ]


def test_ambiguous_reference_asks_which_one_and_takes_the_answer() -> None:
    agent = Agent()
    events = agent.tell("Go to the room.")
    assert questions(events) == ["Which one do you mean: the conference room or the copy room?"]
    answer = agent.tell("the copy one")
    assert [e.name for e in answer if e.type == "action"] == ["go-to"]
    assert "at(self,copy-room)" in {str(a) for a in agent.state}


def test_an_unhelpful_answer_repeats_the_question_and_a_new_command_moves_on() -> None:
    agent = Agent()
    agent.tell("Go to the room.")
    assert questions(agent.tell("the purple one")) == [
        "I still don't know which one you mean: the conference room or the copy room?"
    ]
    events = agent.tell("Pick up the soda.")
    assert [e.name for e in events if e.type == "action"] == ["pick-up"]


def test_a_bad_answer_during_teaching_repeats_the_question() -> None:
    agent = Agent()
    events = tell_all(agent, ["Discard the soda.", "Blorp the soda."])
    assert errors(events) == ["I don't know the word 'blorp'."]
    assert questions(events) == [
        "What is the goal or first subtask?",
        "What is the goal or first subtask?",
    ]
    done = agent.tell("The goal is that the soda is in the garbage.")
    assert "in(soda,garbage)" in {str(a) for a in agent.state}
    assert done[-1].text == "I am ready for a new task."


def test_done_with_no_task_says_so() -> None:
    events = Agent().tell("You are done.")
    assert [e.text for e in events[1:]] == [
        "I am not doing a task right now. Give me a command such as 'Discard the soda.'"
    ]


def _tables(path: Path) -> tuple[list[tuple[object, ...]], ...]:
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA quick_check").fetchone() == ("ok",)
        return tuple(
            db.execute(f"SELECT * FROM {t} ORDER BY 1, 2").fetchall() for t in ("tcn", "rule")
        )


WORDS = [
    "the",
    "a",
    "soda",
    "garbage",
    "pick",
    "up",
    "put",
    "in",
    "on",
    "goal",
    "is",
    "that",
    "you",
    "are",
    "done",
    "david",
    "give",
    "to",
    "find",
    "go",
    "kitchen",
    "blorp",
    "say",
    "'hi'",
    "and",
    "not",
    "open",
    "fridge",
    "which",
    "one",
    ".",
    "?",
    "unicorn",
    "discard",
]


@pytest.fixture(scope="module")
def taught(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A memory that knows discard, copied for each example."""
    path = tmp_path_factory.mktemp("taught") / "memory.sqlite"
    tell_all(
        Agent(memory=path), ["Discard the soda.", "The goal is that the soda is in the garbage."]
    )
    return path


@settings(
    max_examples=120,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(
    lines=st.lists(
        st.one_of(
            st.lists(st.sampled_from(WORDS), max_size=10).map(" ".join),
            st.text(max_size=40),
            st.binary(max_size=40).map(lambda b: b.decode("utf-8", "replace")),
        ),
        min_size=1,
        max_size=6,
    )
)
def test_random_input_never_raises_and_memory_changes_only_by_learning(
    lines: list[str], taught: Path, tmp_path_factory: pytest.TempPathFactory
) -> None:
    path = tmp_path_factory.mktemp("m") / "memory.sqlite"
    shutil.copy(taught, path)
    agent = Agent(memory=path)
    before = _tables(path)
    for line in lines:
        events = agent.tell(line)
        assert not any(INTERNAL in e.text for e in events), (line, events)
        learned = any(e.text == "I am ready for a new task." for e in events)
        now = _tables(path)
        if not learned:
            assert now == before, line
        before = now
    agent.memory.close()


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("Say hello.", "Put the words to say in quotes, as in: say 'hello'."),
        ("Pick up it.", "I don't know what 'it' is: nothing was named before it. Please name it."),
    ],
)
def test_near_misses_of_a_primitive_say_what_to_change(line: str, expected: str) -> None:
    assert errors(Agent().tell(line)) == [expected]


def test_an_answer_that_fits_no_candidate_says_so() -> None:
    agent = Agent()
    agent.tell("Go to the room.")
    assert questions(agent.tell("the purple one")) == [
        "I still don't know which one you mean: the conference room or the copy room?"
    ]
