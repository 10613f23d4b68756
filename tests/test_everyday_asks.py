"""Questions about the present and the past, as new users say them: what the robot holds,
where it is and what is here, what became of a thing and what it did, what it knows, is
doing and is learning, and what comes next. Each is answered from the beliefs and the
session's journal, changes nothing, says so when the agent cannot know, and inside a lesson
is followed by the question the agent waits on."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import DISCARD, actions, tell_all

from teachable import Agent
from teachable.events import Event

CANNOT = "I can't answer that yet."
GOAL_Q = "What is the goal or first subtask?"
NEXT_Q = "What do I do next?"


def fresh(world: str = "office", memory: str = ":memory:") -> Agent:
    return Agent(world=world, memory=memory)


def said(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type in ("message", "error", "question")]


def ask(agent: Agent, text: str) -> list[str]:
    """Ask a question, asserting that it changed nothing and was answered."""
    state, beliefs = agent.state, agent.beliefs
    learned, stack = agent.learned_tasks(), len(agent.stack)
    events = agent.tell(text)
    assert actions(events) == []
    assert agent.state == state and agent.beliefs == beliefs
    assert agent.learned_tasks() == learned and len(agent.stack) == stack
    out = said(events)
    assert out and not out[0].startswith(CANNOT), (text, out)
    assert next(e.type for e in events if e.type != "instructor") == "message", (text, out)
    return out


def answer(agent: Agent, text: str) -> str:
    return ask(agent, text)[0]


# -- 1. what it holds -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "empty", "full"),
    [
        ("Is your hand empty?", "Yes, my hand is empty", "No: I am holding the soda."),
        ("Are your hands empty?", "Yes, my hands are empty", "No: I am holding the soda."),
        ("Is your gripper free?", "Yes, my gripper is empty", "No: I am holding the soda."),
        ("Are you carrying anything?", "No, I am holding nothing.", "Yes: I am holding the soda."),
        ("Is there something in your gripper?", "No, I am holding nothing.", "Yes: I am"),
        ("Do you have anything in your hand?", "No, I am holding nothing.", "Yes: I am"),
        ("What do you have in your gripper?", "I am holding nothing.", "I am holding the soda."),
        ("What's in your hand?", "I am holding nothing.", "I am holding the soda."),
        ("What have you got?", "I am holding nothing.", "I am holding the soda."),
        ("What are you carrying right now?", "I am holding nothing.", "I am holding the soda."),
        ("Which object is in your hand?", "I am holding nothing.", "I am holding the soda."),
        ("Which thing do you have?", "I am holding nothing.", "I am holding the soda."),
        ("Are you holding the mug?", "No, I am holding nothing.", "No: I am holding the soda."),
        ("Are you holding the soda?", "No, I am holding nothing.", "Yes: I am holding the soda."),
        ("Is the soda in your hand?", "No, I am holding nothing.", "Yes: I am holding the soda."),
    ],
)
def test_what_it_holds(text: str, empty: str, full: str) -> None:
    agent = fresh()
    assert answer(agent, text).startswith(empty)
    tell_all(agent, ["Pick up the soda."])
    assert answer(agent, text).startswith(full)


def test_which_block_it_holds_at_the_tabletop() -> None:
    agent = fresh("tabletop")
    assert answer(agent, "Which block do you have?") == "I am holding nothing."
    tell_all(agent, ["Pick up the red block."])
    assert answer(agent, "Which block do you have?") == "I am holding the red block."
    assert answer(agent, "Which block are you holding?") == "I am holding the red block."
    assert answer(agent, "What is in your gripper?") == "I am holding the red block."
    assert answer(agent, "Which block is in your gripper?") == "I am holding the red block."


def test_a_kind_it_does_not_hold_is_said_so() -> None:
    agent = fresh()
    tell_all(agent, ["Pick up the soda."])
    assert answer(agent, "Which mug do you have?") == (
        "I am not holding a mug: I am holding the soda."
    )


def test_what_someone_out_of_view_holds_is_not_known() -> None:
    agent = fresh()
    assert answer(agent, "What is David holding?") == (
        "I don't know what David is holding: I can't see them from here."
    )
    tell_all(agent, ["Go to the main office."])
    assert "David is holding" in answer(agent, "What is David holding?")


# -- 2. where it is and what is here ----------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "Where are you right now?",
        "Where are you at?",
        "Which room are you in currently?",
        "What room are you in at the moment?",
        "What room is this?",
        "What place is this?",
    ],
)
def test_where_it_is(text: str) -> None:
    agent = fresh()
    assert answer(agent, text).startswith("I am in the kitchen")
    tell_all(agent, ["Go to the copy room."])
    assert answer(agent, text).startswith("I am in the copy room")


def test_whether_a_thing_is_here() -> None:
    agent = fresh()
    assert answer(agent, "Is the mug here?") == "Yes. The mug is in the kitchen."
    assert answer(agent, "Is the soda nearby?") == "Yes. The soda is in the kitchen."
    assert answer(agent, "Is David around?") == (
        "Not that I can see. I don't know where David is: I have not seen them."
    )
    tell_all(agent, ["Go to the main office."])
    assert answer(agent, "Is David around?") == "Yes. David is in the main office."
    assert answer(agent, "Is the mug here?") == (
        "Not that I can see. I last saw the mug in the kitchen."
    )
    assert answer(agent, "Is the kitchen here?") == (
        "No: I am in the main office, not in the kitchen."
    )


def test_who_and_what_is_here() -> None:
    agent = fresh()
    for text in ("Is anyone here?", "Is there anybody here?", "Who is around?"):
        assert answer(agent, text) == "I see nobody in the kitchen."
    assert answer(agent, "Are there people here?") == "No: I see no people here."
    assert answer(agent, "Is there a soda here?") == "Yes: the soda is here."
    for text in ("What is here?", "What's in this room?", "What is around?"):
        assert answer(agent, text).startswith("In the kitchen there are the coffee machine")
    assert answer(agent, "What do you see around you?").startswith("I see the blue button")
    tell_all(agent, ["Go to the main office."])
    assert answer(agent, "Is anyone here?") == "In the main office there is David."
    assert answer(agent, "Are there people here?") == "Yes: David is here."


def test_which_thing_of_a_kind_is_somewhere() -> None:
    agent = fresh("tabletop")
    text = answer(agent, "Which block is on the table?")
    assert text.endswith("on the table.") and "block" in text
    assert answer(agent, "Which mug is on the table?") == "I don't know the word 'mug'."


# -- 3. what became of things and what it did -----------------------------------------------------


def test_what_happened_to_a_thing() -> None:
    agent = fresh()
    assert answer(agent, "What happened to the soda?") == (
        "I have done nothing with the soda in this session. The soda is in the kitchen."
    )
    tell_all(agent, DISCARD)
    for text in ("What happened to the soda?", "What did you do to the soda?"):
        assert answer(agent, text) == (
            "What I did with the soda, first to last: discard the soda (by these steps: pick "
            "up the soda and put the soda in the garbage). The soda is in the garbage, in the "
            "kitchen."
        )
    assert answer(agent, "What did you do with the mug?").startswith(
        "I have done nothing with the mug"
    )


def test_the_last_thing_done_and_those_before() -> None:
    agent = fresh()
    assert answer(agent, "What was your last action?") == "I have not done anything yet."
    tell_all(agent, ["Pick up the soda.", "Go to the copy room."])
    for text in ("What was your last action?", "What was the last thing you did?"):
        assert answer(agent, text) == "The last thing I did was to go to the copy room."
    assert answer(agent, "What did you do before that?") == (
        "The thing I did before that was to pick up the soda."
    )
    assert answer(agent, "What did you do before that?") == (
        "Nothing: the first thing I did in this session was to pick up the soda."
    )
    assert answer(agent, "What have you done so far?") == (
        "What I have done so far, first to last: pick up the soda; go to the copy room."
    )


def test_before_that_starts_from_the_last_after_a_new_step() -> None:
    agent = fresh("tabletop")
    tell_all(agent, ["Pick up the red block.", "Put the red block on the blue block."])
    assert answer(agent, "What did you do before that?") == (
        "The thing I did before that was to pick up the red block."
    )
    tell_all(agent, ["Pick up the green block."])
    assert answer(agent, "What did you do before that?") == (
        "The thing I did before that was to put the red block on the blue block."
    )


# -- 4. what it knows and what it is doing ----------------------------------------------------


def test_what_it_was_taught_survives_a_restart(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    agent = fresh(memory=memory)
    for text in ("Which tasks have you learned?", "What have I taught you?"):
        assert answer(agent, text).startswith("You have not taught me any task yet.")
    tell_all(agent, DISCARD)
    again = fresh(memory=memory)
    taught = ("Which tasks have you learned?", "What have I taught you?", "What did I teach you?")
    for text in taught:
        assert answer(again, text) == 'You have taught me these: "Discard the soda.".'
    assert "Discard the soda." in answer(again, "What tasks do you know?")
    assert actions(again.tell("Discard the mug.")) == [
        "pick-up(mug)",
        "approach(garbage)",
        "put-down(mug,garbage)",
    ]


def test_inside_a_lesson_it_answers_and_asks_again() -> None:
    agent = fresh()
    tell_all(agent, ["Discard the soda."])
    for text in ("What's next?", "What comes next?", "What should I do now?"):
        out = ask(agent, text)
        assert out[0].startswith("That is up to you: I am trying to discard the soda.")
        assert out[-1] == GOAL_Q
    out = ask(agent, "What are you learning right now?")
    assert out == [
        "I am learning to discard the soda. I am waiting for you to tell me its goal or first "
        "subtask.",
        GOAL_Q,
    ]
    assert ask(agent, "What task are you on?")[0].startswith("I am trying to discard the soda.")
    assert ask(agent, "Is your hand empty?")[-1] == GOAL_Q
    assert ask(agent, "What happened to the soda?")[0].startswith("I have done nothing")
    agent = fresh()
    tell_all(agent, ["Clean the kitchen.", "Pick up the soda."])
    out = ask(agent, "What's next?")
    assert out[0].endswith("I am waiting for you to tell me what to do next.")
    assert out[-1] == NEXT_Q
    assert ask(agent, "Which block do you have?")[0] == (
        "I don't know the word 'block'. I am holding the soda."
    )
    assert ask(agent, "What's in your hand?") == ["I am holding the soda.", NEXT_Q]


def test_outside_a_lesson_nothing_is_next() -> None:
    agent = fresh()
    assert answer(agent, "What's next?").startswith("Nothing: I am ready for a new task.")
    assert answer(agent, "What are you learning?").startswith("I am not learning a task right now.")
    assert answer(agent, "What are you working on?") == (
        "Nothing right now: I am ready for a new task."
    )


def test_a_question_while_a_step_waits_for_an_answer_is_answered_first() -> None:
    agent = fresh()
    tell_all(agent, ["Greet someone.", 'Ask "Who are you?"'])
    out = ask(agent, "What's next?")
    assert out[0].endswith("I am waiting for your answer to my question.")
    assert out[-1] == "Who are you?"
    assert ask(agent, "Is your hand empty?")[-1] == "Who are you?"
    assert said(agent.tell("David."))[-1] == NEXT_Q  # the answer is still taken


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Where are you located?", "I am in the kitchen, holding the soda."),
        ("Where are you standing?", "I am in the kitchen, holding the soda."),
        ("Can you tell me what you're holding?", "I am holding the soda."),
        ("Tell me what is in your hand.", "I am holding the soda."),
        ("Are you empty-handed?", "No: I am holding the soda."),
        ("Is your hand full?", "Yes: I am holding the soda."),
        ("Do you still have the soda?", "Yes: I am holding the soda."),
        ("Are you busy?", "Nothing right now: I am ready for a new task."),
        ("Are you learning something?", "I am not learning a task right now."),
        ("What did you do just now?", "The last thing I did was to pick up the soda."),
        ("What happened?", "The last thing I did was to pick up the soda."),
        ("What did you do first?", "The first thing I did in this session was to pick up"),
        ("What have you learned so far?", "You have not taught me any task yet."),
        ("Do you know any tasks?", "I can do these from the start:"),
        ("Which tasks do you know?", "I can do these from the start:"),
        ("What is your current task?", "Nothing right now: I am ready for a new task."),
        ("What's the next step?", "Nothing: I am ready for a new task."),
    ],
)
def test_other_wordings(text: str, expected: str) -> None:
    agent = fresh()
    tell_all(agent, ["Pick up the soda."])
    assert answer(agent, text).startswith(expected)


def test_what_place_this_is_only_for_a_word_of_a_place() -> None:
    agent = fresh()
    assert answer(agent, "Which location is this?") == "I am in the kitchen."
    assert answer(agent, "What mug is this?") == "Where I stand is not a mug. I am in the kitchen."
    assert answer(agent, "What color is this?") == "I don't know the word 'color'."
    assert answer(fresh("tabletop"), "What room is this?") == "I am in the workspace."


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("What are you currently doing?", "Nothing right now: I am ready for a new task."),
        ("Which room are you currently in?", "I am in the kitchen."),
        ("Are you currently holding anything?", "No, I am holding nothing."),
        ("Is the mug here at the moment?", "Yes. The mug is in the kitchen."),
    ],
)
def test_words_of_the_present_inside_a_question_change_nothing(text: str, expected: str) -> None:
    assert answer(fresh(), text) == expected
