"""Questions and social talk as new users say them (explore1 and explore2): a yes/no
question is never a command and never starts a lesson; friendly phrases get a short reply
and change nothing; wh-questions outside the fixed forms are answered from the beliefs or
refused plainly, never with an error made of the question word; what the agent did, where
it has been and what it learned or remembers come from this session."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import DISCARD, actions, errors, questions, tell_all

from teachable import Agent
from teachable.events import Event

CANNOT = "I can't answer that yet."
GOAL_Q = "What is the goal or first subtask?"


def fresh() -> Agent:
    """An agent with a memory of its own: what other tests taught changes no answer here."""
    return Agent(memory=":memory:")


def said(events: list[Event]) -> list[str]:
    """What the agent said back: messages, errors and questions."""
    return [e.text for e in events if e.type in ("message", "error", "question")]


def answer(agent: Agent, text: str) -> str:
    return said(agent.tell(text))[0]


def unchanged(agent: Agent, text: str) -> list[Event]:
    """Tell the agent a line, asserting that it did nothing and learned nothing."""
    state, learned, stack = agent.state, agent.learned_tasks(), len(agent.stack)
    events = agent.tell(text)
    assert actions(events) == []
    assert agent.state == state and agent.learned_tasks() == learned
    assert len(agent.stack) == stack
    return events


# -- 1. yes/no and auxiliary questions are never commands ---------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "Have you seen the stapler?",
        "Do you know how to discard?",
        "Do you know David?",
        "Did you close the fridge?",
        "Is there anything in the garbage?",
        "Are you holding anything?",
        "Do you have the mug?",
        "Are you done?",
        "Have you finished?",
        "Can I ask you something?",
        "Shall we start?",
        "Should I open the fridge?",
        "Do you want a soda?",
        "Was the fridge open?",
        "Does the fridge contain anything?",
        "Could I help?",
        "May I ask a question?",
        "Would you like a soda?",
        "Can I help you?",
    ],
)
def test_a_yes_no_question_never_starts_a_lesson(text: str) -> None:
    agent = fresh()
    events = unchanged(agent, text)
    assert questions(events) == [] and not agent.stack


@pytest.mark.parametrize(
    "text",
    ["Have you seen the stapler?", "Do you know David?", "Shall we start?", "Thank you."],
)
def test_inside_a_lesson_a_question_is_answered_and_the_lesson_goes_on(text: str) -> None:
    agent = fresh()
    agent.tell("Clean the kitchen.")
    events = unchanged(agent, text)
    assert questions(events) == [GOAL_Q]
    assert [run.tcn.name for run in agent.stack] == ["clean"]


def test_questions_it_has_no_answer_for_say_so_and_what_it_can_answer() -> None:
    agent = fresh()
    for text in ("Can I ask you something?", "Shall we start?", "Do you want a soda?"):
        (error,) = errors(agent.tell(text))
        assert error.startswith(CANNOT) and "'Where is ...?'" in error


def test_a_request_with_can_you_is_still_a_command() -> None:
    agent = fresh()
    agent.tell("Go to the copy room.")
    assert actions(agent.tell("Can you pick up the stapler?")) == ["pick-up(stapler)"]
    assert actions(agent.tell("Could you put down the stapler?")) == ["put-down(stapler)"]
    assert actions(agent.tell("Would you like to pick up the stapler?")) == ["pick-up(stapler)"]


def test_what_it_has_seen_and_holds() -> None:
    agent = fresh()
    assert answer(agent, "Have you seen the stapler?") == (
        "I don't know where the stapler is: I have not seen it."
    )
    assert answer(agent, "Do you know where the soda is?") == "The soda is in the kitchen."
    assert answer(agent, "Are you holding anything?") == "No, I am holding nothing."
    tell_all(agent, ["Pick up the mug."])
    assert answer(agent, "Are you holding anything?") == "Yes: I am holding the mug."
    assert answer(agent, "Do you have the mug?") == "Yes: I am holding the mug."
    assert answer(agent, "Do you have anything?") == "Yes: I am holding the mug."
    tell_all(agent, ["Go to the copy room."])
    assert answer(agent, "Have you seen the stapler?") == "The stapler is in the copy room."


def test_whether_someone_holds_something() -> None:
    agent = fresh()
    assert answer(agent, "Have you got the mug?") == "No, I am holding nothing."
    assert answer(agent, "Did you see the soda?") == "The soda is in the kitchen."
    assert answer(agent, "Does David have the package?") == (
        "I don't know where David is: I have not seen them."
    )


def test_whether_anything_is_somewhere() -> None:
    agent = fresh()
    assert answer(agent, "Is there anything in the garbage?") == "I see nothing in the garbage."
    assert answer(agent, "Is there anything in the fridge?") == (
        "I can't see inside the fridge: it is closed."
    )
    tell_all(agent, DISCARD)
    assert answer(agent, "Is there anything in the garbage?") == (
        "Yes: the soda is in the garbage."
    )
    assert answer(agent, "Is anything in the garbage?") == "Yes: the soda is in the garbage."
    assert answer(agent, "Is there a soda in the garbage?") == "Yes: the soda is in the garbage."
    assert answer(agent, "Is there anyone in the kitchen?") == "I see nobody in the kitchen."
    assert answer(agent, "Are there any mugs in the garbage?") == "No, as far as I can see."


def test_whether_it_knows_a_task_or_a_thing() -> None:
    agent = fresh()
    assert answer(agent, "Do you know how to discard?").startswith(
        "I don't know how to discard yet."
    )
    tell_all(agent, DISCARD)
    assert answer(agent, "Do you know how to discard?").startswith(
        "To discard something, I make sure that it is in the garbage."
    )
    assert answer(agent, "Do you know David?") == (
        "David is a person. I don't know where David is: I have not seen them."
    )


def test_whether_it_did_a_step() -> None:
    agent = fresh()
    assert answer(agent, "Did you open the fridge?") == (
        "As far as I remember, I did not open the fridge."
    )
    tell_all(agent, ["Open the fridge."])
    assert answer(agent, "Did you open the fridge?") == "Yes, I did open the fridge."
    assert answer(agent, "Did you close the fridge?") == (
        "As far as I remember, I did not close the fridge."
    )


def test_a_step_asked_about_in_the_present_perfect() -> None:
    agent = fresh()
    tell_all(agent, ["Open the fridge."])
    assert answer(agent, "Have you opened the fridge?") == "Yes, I did open the fridge."
    assert answer(agent, "Have you picked up the soda?") == (
        "As far as I remember, I did not pick up the soda."
    )
    assert answer(agent, "Have you been to the kitchen?") == "Yes, I have been in the kitchen."
    assert answer(agent, "Have you been to the hallway?") == (
        "As far as I remember, I have not been in the hallway."
    )


@pytest.mark.parametrize(
    ("text", "same_as"),
    [
        ("Tell me where the soda is.", "Where is the soda?"),
        ("Can you tell me where the soda is?", "Where is the soda?"),
        ("Could you tell me what is in the fridge?", "What is in the fridge?"),
        ("Tell me what you did.", "What did you do?"),
        ("Could you tell me what you did?", "What did you do?"),
        ("Do you know what you did?", "What did you do?"),
        ("Tell me what you have done.", "What have you done?"),
        ("Tell me where you have been.", "Where have you been?"),
        ("I wonder where David is.", "Where is David?"),
        ("Tell me which room the soda is in.", "Which room is the soda in?"),
        ("Do you know what time it is?", "What time is it?"),
        ("Tell me what you are doing.", "What are you doing?"),
        ("Do you know how to discard?", "How do you discard?"),
        ("Tell me how to discard something.", "How do you discard something?"),
    ],
)
def test_a_question_said_inside_a_sentence_is_that_question(text: str, same_as: str) -> None:
    agent, other = fresh(), fresh()
    tell_all(agent, ["Open the fridge."])
    tell_all(other, ["Open the fridge."])
    assert said(unchanged(agent, text)) == said(other.tell(same_as))
    assert agent.learned_tasks() == [] and not agent.stack


def test_whether_it_is_done() -> None:
    agent = fresh()
    for text in ("Are you done?", "Have you finished?", "Are we done?"):
        assert answer(agent, text) == ("Yes: I have no task at hand, and I am ready for a new one.")
    agent.tell("Clean the kitchen.")
    events = unchanged(agent, "Are you done?")
    assert said(events) == [
        "No. I am trying to clean the kitchen. I am waiting for you to tell me its goal or "
        "first subtask.",
        GOAL_Q,
    ]


# -- 2. social phrases ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "reply"),
    [
        ("Thank you.", "You're welcome."),
        ("Thanks!", "You're welcome."),
        ("Great, thanks!", "You're welcome."),
        ("Ok, thanks.", "You're welcome."),
        ("Cheers", "You're welcome."),
        ("Thanks a lot, robot!", "You're welcome."),
        ("Good job.", "Thank you!"),
        ("Nice work, robot.", "Thank you!"),
        ("Great.", "Thank you!"),
        ("Well done!", "Thank you!"),
        ("Sorry", "No problem."),
        ("Sorry about that.", "No problem."),
        ("Ok", "Ok."),
        ("Alright.", "Ok."),
        ("No problem.", "Ok."),
        ("Goodbye.", "Goodbye!"),
        ("How are you?", "I am fine, thank you! Tell me what to do, as in 'Pick up the soda.'"),
        ("What's up?", "I am fine, thank you! Tell me what to do, as in 'Pick up the soda.'"),
    ],
)
def test_friendly_phrases_get_a_short_reply_and_change_nothing(text: str, reply: str) -> None:
    agent = fresh()
    tell_all(agent, DISCARD)
    assert said(unchanged(agent, text)) == [reply]


@pytest.mark.parametrize("text", ["Hi", "Hello robot", "Good morning", "Hey there!"])
def test_a_greeting_says_what_to_do(text: str) -> None:
    agent = fresh()
    (reply,) = said(unchanged(agent, text))
    assert reply.startswith("Hello! Tell me what to do, as in")


def test_thanks_after_a_task_is_no_lesson_and_the_next_task_runs() -> None:
    agent = fresh()
    tell_all(agent, DISCARD)
    assert said(agent.tell("Thank you.")) == ["You're welcome."]
    assert [t.name for t in agent.learned_tasks()] == ["discard"]
    assert questions(agent.tell("Discard the mug.")) == []


def test_a_friendly_word_with_a_command_is_the_command() -> None:
    agent = fresh()
    assert actions(agent.tell("Thanks, now pick up the mug.")) == ["pick-up(mug)"]
    assert actions(agent.tell("Great, put it down.")) == ["put-down(mug)"]
    assert actions(agent.tell("Hello, pick up the soda.")) == ["pick-up(soda)"]
    assert actions(agent.tell("Good job, now put it down.")) == ["put-down(soda)"]
    assert actions(agent.tell("Good morning, pick up the mug.")) == ["pick-up(mug)"]
    assert agent.learned_tasks() == []


# -- 3. wh-questions outside the fixed forms -----------------------------------------------


def test_what_a_thing_or_a_person_is() -> None:
    agent = fresh()
    assert answer(agent, "Who is David?") == (
        "David is a person. I don't know where David is: I have not seen them."
    )
    assert answer(agent, "What is the mug?") == (
        "The mug is an object (empty, grabbable, green, vessel). The mug is in the kitchen."
    )
    assert answer(agent, "What do you know about the fridge?").startswith("The fridge is an object")
    assert answer(agent, "Tell me about the mug.").startswith("The mug is an object")
    assert answer(agent, "Who are you?").startswith("I am a robot")


def test_where_the_robot_and_others_are() -> None:
    agent = fresh()
    assert answer(agent, "Where are we?") == "I am in the kitchen."
    assert answer(agent, "Where're you?") == "I am in the kitchen."
    assert answer(agent, "What room are you in?") == "I am in the kitchen."
    assert answer(agent, "Which room is the soda in?") == "The soda is in the kitchen."
    assert answer(agent, "Which room is David in?") == (
        "I don't know where David is: I have not seen them."
    )


def test_what_is_in_a_state() -> None:
    agent = fresh()
    assert answer(agent, "What is closed?") == "The fridge and the pantry are closed."
    assert answer(agent, "What is open?") == "Nothing is open, as far as I can see."
    tell_all(agent, ["Open the fridge."])
    assert answer(agent, "What is open?") == "The fridge is open."
    assert answer(agent, "What is blorp?") == "I don't know what blorp is."


def test_who_and_what_is_here() -> None:
    agent = fresh()
    assert answer(agent, "Who is here?") == "I see nobody in the kitchen."
    assert answer(agent, "What is here?").startswith("In the kitchen there are the coffee machine")


def test_how_many_of_a_kind() -> None:
    agent = fresh()
    assert answer(agent, "How many people are there?") == "I know of 2 people: Bethany and David."
    assert answer(agent, "How many people do you know?") == (
        "I know of 2 people: Bethany and David."
    )
    assert answer(agent, "Which people do you know?") == "I know of 2 people: Bethany and David."
    assert answer(agent, "What people are there?") == "I know of 2 people: Bethany and David."


@pytest.mark.parametrize(
    "text", ["What color is the mug?", "Whose mug is this?", "When is lunch?", "Why is it?"]
)
def test_other_wh_questions_are_refused_plainly(text: str) -> None:
    agent = fresh()
    (error,) = errors(unchanged(agent, text))
    assert error.startswith(CANNOT)
    assert "any what" not in error and "any who" not in error


# -- 4. what it did, where it has been, what it learned ----------------------------------


def test_what_it_did_in_this_session() -> None:
    agent = fresh()
    assert answer(agent, "What did you do?") == "I have not done anything yet."
    taught = tell_all(agent, DISCARD)
    *steps, last = [e.text[2:-1] for e in taught if e.type == "action"]  # "I pick up ...."
    tell_all(agent, ["Open the fridge.", "Go to the hallway."])
    done = (
        f"discard the soda (by these steps: {', '.join(steps)} and {last}); approach the "
        "fridge; open the fridge; go to the hallway"
    )
    for text in ("What did you do?", "What have you done so far?", "What have you been doing?"):
        assert answer(agent, text) == f"What I have done so far, first to last: {done}."
    assert answer(agent, "What did you just do?") == (
        "The last thing I did was to go to the hallway."
    )


def test_what_it_did_to_things() -> None:
    agent = fresh()
    assert answer(agent, "What did you pick up?") == (
        "As far as I remember, I did not pick up anything."
    )
    tell_all(agent, [*DISCARD, "Pick up the mug."])
    assert answer(agent, "What did you pick up?") == (
        "What I have done so far, first to last: pick up the soda; pick up the mug."
    )
    assert answer(agent, "What did you discard?") == (
        "What I have done so far, first to last: discard the soda."
    )


def test_where_it_has_been_and_put_things() -> None:
    agent = fresh()
    assert answer(agent, "Where have you been?") == "I have been in the kitchen all along."
    tell_all(agent, [*DISCARD, "Go to the hallway.", "Go to the copy room."])
    assert answer(agent, "Where have you been?") == (
        "I have been in the kitchen and the hallway; now I am in the copy room."
    )
    assert answer(agent, "Where did you put the soda?") == (
        "I last saw the soda in the garbage, in the kitchen."
    )
    assert answer(agent, "Where did you leave the stapler?") == (
        "As far as I remember, I did not leave the stapler. The stapler is in the copy room."
    )


def test_what_it_learned(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    agent = Agent(memory=memory)
    assert answer(agent, "What did you learn?").startswith("You have not taught me any task yet.")
    tell_all(agent, DISCARD)
    for text in ("What did you learn?", "What have you learned?"):
        assert answer(agent, text) == 'You have taught me these: "Discard the soda.".'
    again = Agent(memory=memory)  # after a restart, the task still runs with no questions
    assert (
        answer(again, "What have you learned?") == 'You have taught me these: "Discard the soda.".'
    )
    assert questions(again.tell("Discard the mug.")) == []


# -- 5. remembered values -------------------------------------------------------------------


def test_a_value_remembered_with_no_task_lasts_for_the_session() -> None:
    agent = fresh()
    tell_all(agent, ["Go to the copy room.", "Remember the stapler as the tool."])
    assert answer(agent, "Where is the tool?") == "The stapler is in the copy room."
    assert answer(agent, "What do you remember?") == "I remember the stapler as the tool."
    assert actions(agent.tell("Pick up the tool.")) == ["pick-up(stapler)"]


def test_what_it_remembers_for_good(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    agent = Agent(memory=memory)
    assert answer(agent, "What do you remember?").startswith("I don't remember anything yet")
    assert answer(agent, "What is the storage location of the mug?") == (
        "I don't know the storage location of the mug."
    )
    agent.tell("Permanently remember the pantry as the storage location of the mug.")
    again = Agent(memory=memory)
    for text in (
        "What do you remember?",
        "What is the storage location of the mug?",
        "What's the storage location of the mug?",
        "Do you know the storage location of the mug?",
    ):
        assert answer(again, text) == "The storage location of the mug is the pantry."
    assert answer(again, "What is the preferred drink of David?") == (
        "I don't know the preferred drink of David."
    )


def test_asking_for_a_value_inside_a_lesson_adds_no_step() -> None:
    agent = fresh()
    agent.tell("Permanently remember the pantry as the storage location of the mug.")
    agent.tell("Stow the mug.")
    events = unchanged(agent, "What is the storage location of the mug?")
    assert said(events) == ["The storage location of the mug is the pantry.", GOAL_Q]
    (run,) = agent.stack
    assert run.steps == [] and run.tcn.subgoals == ()
