"""Words held as values: a concept the task was given ("Tell David a message.") names the
value its steps come to hold, a quoted answer or text is remembered as words, and "Say the
message to David." says them. Taught once, the task runs again with only its ask."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from conftest import actions, errors, questions, tell_all

from teachable import Agent, Event
from teachable.world.atoms import Atom


def messages(events: Iterable[Event]) -> list[str]:
    return [e.text for e in events if e.type == "message"]


TELL = [
    "Tell David a message.",
    "The goal is that David heard the message.",
    'Ask "What is the message?"',
    '"Bethany says hi"',
    "Remember the answer as the message.",
]


def test_a_message_asked_for_and_remembered_is_said_to_the_one_the_task_names(
    tmp_path: Path,
) -> None:
    """Rosie's "Tell Bob a message": the goal names the message before the steps that
    find it; once it is known, search finds David and says it."""
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    said = tell_all(agent, TELL)
    unknown = [e for e in errors(said) if "I don't know the message" in e]
    assert len(unknown) == 1  # said once, not again after each step
    assert "say(Bethany says hi,david)" in actions(said)
    assert "I will remember 'Bethany says hi' as the message." in messages(said)
    assert Atom("heard", ("david", "Bethany says hi")) in agent.state and not agent.stack

    again = Agent(memory=memory)  # after a restart, to someone else, with other words
    asked = again.tell("Tell Bethany a message.")
    assert questions(asked) == ["What is the message?"] and actions(asked) == []
    told = again.tell('"The meeting is at noon"')
    assert questions(told) == [] and errors(told) == []
    assert actions(told)[-1] == "say(The meeting is at noon,bethany)"
    assert Atom("heard", ("bethany", "The meeting is at noon")) in again.state


def test_a_quoted_text_remembered_alone_is_said_and_answered_as_words() -> None:
    agent = Agent()
    kept = agent.tell('Remember "Good morning" as the greeting.')
    assert "I will remember 'Good morning' as the greeting." in messages(kept)
    greeted = agent.tell("Say the greeting to David.")
    assert questions(greeted) == [] and actions(greeted)[-1] == "say(Good morning,david)"
    what = agent.tell("What is the greeting?")
    assert errors(what) == [] and "'Good morning'" in messages(what)[0]
    where = agent.tell("Where is the greeting?")  # words have no place: no crash, no guess
    assert errors(where) == [] and "not a thing" in messages(where)[0]
    listed = agent.tell("What do you remember?")
    assert "I remember 'Good morning' as the greeting." in messages(listed)


def test_the_text_a_task_was_given_is_said_by_its_name_in_a_step(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Remind Bethany 'Lunch is ready.'"])
    step = agent.tell("Say the message to Bethany.")
    assert questions(step) == ["What do I do next?"]  # a step of the lesson, not a new task
    assert actions(step)[-1] == "say(Lunch is ready.,bethany)"
    tell_all(agent, ["You are done."])
    again = Agent(memory=memory)
    reminded = again.tell("Remind David 'The printer is fixed.'")
    assert questions(reminded) == [] and actions(reminded)[-1] == "say(The printer is fixed.,david)"


def test_an_answer_not_known_is_said_so_when_it_was_to_be_remembered() -> None:
    agent = Agent()
    tell_all(agent, TELL)
    tell_all(agent, ["Tell Bethany a message."])
    unknown = agent.tell("I don't know.")
    assert errors(unknown) == [
        "I don't know the answer, so I have nothing to remember as the message."
    ]
    assert questions(unknown) == ["What do I do next?"] and actions(unknown) == []


def test_words_said_to_an_ask_are_the_answer_and_a_command_is_none() -> None:
    """An answer need not be quoted ("Lunch is ready" to "What is the message?"); a command
    said instead is no answer, and the question is asked again."""
    agent = Agent()
    tell_all(agent, TELL[:3])
    answered = agent.tell("Lunch is ready")
    assert errors(answered) == []
    kept = agent.tell("Remember the answer as the message.")
    assert actions(kept)[-1] == "say(Lunch is ready,david)"
    agent.tell("Tell Bethany a message.")
    command = agent.tell("Go to the kitchen.")
    assert actions(command) == [] and "no answer" in errors(command)[0]
    assert questions(command) == ["What is the message?"]
