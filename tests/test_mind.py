"""The agent's mental steps: remember, permanently remember, recall and ask, taught in
tasks and run again with no questions but the asks that are their purpose."""

from __future__ import annotations

from pathlib import Path

from conftest import actions, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom

FETCH = [
    "Fetch the stapler.",
    "Remember the current location as the starting location.",
    "Pick up the stapler.",
    "The goal is that the stapler is in the starting location.",
]


def holds(agent: Agent, atom: str) -> bool:
    return parse_atom(atom) in agent.state


def test_a_fetch_returns_to_where_it_started_from_two_rooms(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Go to the copy room.", *FETCH])
    assert holds(agent, "in(stapler, copy-room)") and not agent.stack
    again = Agent(memory=memory)
    tell_all(again, ["Go to the main office."])
    fetched = again.tell("Fetch the stapler.")
    assert questions(fetched) == [] and holds(again, "in(stapler, main-office)")
    tell_all(again, ["Go to the kitchen."])
    back = again.tell("Fetch the stapler.")
    assert questions(back) == [] and holds(again, "in(stapler, kitchen)")


def test_an_ask_step_asks_each_time_and_uses_the_answer() -> None:
    agent = Agent()
    taught = tell_all(
        agent,
        [
            "Go to the kitchen.",
            "The milk is in the fridge.",
            "Store the milk.",
            'Ask "Where should I store it?"',
            "The pantry.",
            "Remember the answer as the storage location.",
            "The goal is that the milk is in the storage location.",
        ],
    )
    assert "Where should I store it?" in questions(taught)
    assert holds(agent, "in(milk, pantry)") and not agent.stack
    again = agent.tell("Store the apple.")
    assert questions(again) == ["Where should I store it?"]  # the only question: its purpose
    stored = agent.tell("The fridge.")
    assert questions(stored) == [] and holds(agent, "in(apple, fridge)")


def test_permanent_values_survive_a_restart_and_are_recalled(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    said = Agent(memory=memory).tell("Permanently remember soda as the preferred drink of David.")
    assert "I will always remember the soda as the preferred drink of David." in [
        e.text for e in said
    ]
    agent = Agent(memory=memory)
    tell_all(
        agent,
        [
            "Serve David.",
            "Recall the preferred drink of David.",
            "Give the preferred drink to David.",
            "You are done.",
        ],
    )
    assert holds(agent, "holding(david, soda)")
    tell_all(
        agent,
        [
            "Permanently remember the milk as the preferred drink of Bethany.",
            "The milk is in the fridge.",
        ],
    )
    served = agent.tell("Serve Bethany.")
    assert questions(served) == [] and holds(agent, "holding(bethany, milk)")


def test_asking_someone_and_an_answer_not_known() -> None:
    agent = Agent()
    tell_all(agent, ["Serve David.", "Ask David the preferred drink."])
    assert agent.transcript[-1].text == "David, what is the preferred drink?"
    tell_all(agent, ["The soda.", "Give the preferred drink to David.", "You are done."])
    assert holds(agent, "holding(david, soda)")
    asked = agent.tell("Serve Bethany.")
    assert questions(asked) == ["Bethany, what is the preferred drink?"]
    unknown = agent.tell("I don't know.")
    assert "I don't know the preferred drink" in unknown[1].text
    assert actions(unknown) == [] and agent.stack  # the task goes on: what do I do next?


def test_recalling_what_is_not_known_says_so() -> None:
    agent = Agent()
    tell_all(agent, ["Serve David."])
    events = agent.tell("Recall the favorite snack of David.")
    assert events[1].text == "I don't know the favorite snack of David."


def test_a_condition_on_the_answer_branches_each_time_it_is_asked() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "Offer David the soda.",
            'Ask "Do you want the soda?"',
            "Yes.",
            "If the answer is yes then give the soda to David.",
            "Otherwise say 'Ok.'",
            "You are done.",
        ],
    )
    assert holds(agent, "holding(david, soda)")
    tell_all(agent, ["Go to the kitchen.", "Offer David the milk."])
    declined = agent.tell("No.")
    assert actions(declined) == ["say(Ok.)"] and not agent.stack


def test_describe_says_what_a_thing_is_and_where_in_the_worlds_words() -> None:
    agent = Agent()
    agent.tell("Go to the kitchen.")
    said = next(e.text for e in agent.tell("Describe the fridge.") if e.type == "message")
    assert said.startswith("The fridge: ") and "openable" in said and "in the kitchen" in said


def test_asking_someone_whether_puts_the_question_to_them() -> None:
    agent = Agent()
    tell_all(agent, ["Offer David a drink."])
    asked = agent.tell("Please ask David if he wants the soda.")
    assert questions(asked) == ["David, do you want the soda?"]
    tell_all(agent, ["Yes.", "If the answer is yes then give the soda to David.", "You are done."])
    assert holds(agent, "holding(david, soda)")


def test_a_value_not_known_is_asked_for_when_a_condition_says_so() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Serve David.",
            "Recall the preferred drink of David.",
            "If the preferred drink is unknown then ask David the preferred drink.",
            "The soda.",
            "Give the preferred drink to David.",
            "You are done.",
        ],
    )
    assert holds(agent, "holding(david, soda)")
    again = agent.tell("Serve Bethany.")
    assert questions(again) == ["Bethany, what is the preferred drink?"]


def test_answers_may_be_polite_and_a_command_is_no_answer() -> None:
    agent = Agent()
    asked = agent.tell("Ask David the preferred drink.")  # outside any task
    assert questions(asked) == ["David, what is the preferred drink?"]
    refused = agent.tell("Recall the preferred drink of Bethany.")
    assert "no answer" in refused[1].text and questions(refused)[-1] == asked[-1].text
    assert not agent.dialog.executive.knowledge.facts  # nothing nonsensical kept
    tell_all(agent, ["The milk."])
    tell_all(agent, ["Offer David the soda.", 'Ask "Do you want the soda?"'])
    polite = agent.tell("Yes, please.")
    assert questions(polite) == ["What do I do next?"]


def test_a_goal_may_name_a_value_the_steps_taught_next_will_find(tmp_path: Path) -> None:
    """Rosie's order: the goal first, then the ask that says where."""
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Go to the kitchen.", "Store the mug."])
    goal = agent.tell("The only goal is that the mug is in the storage location.")
    assert "I don't know the storage location" in goal[1].text
    tell_all(
        agent,
        [
            'Ask "Where should I store it?"',
            "The pantry.",
            "Remember the answer as the storage location.",
        ],
    )
    assert holds(agent, "in(mug, pantry)") and not agent.stack
    again = Agent(memory=memory)
    tell_all(again, ["Go to the kitchen."])
    asked = again.tell("Store the soda.")
    assert questions(asked) == ["Where should I store it?"]
    stored = again.tell("The garbage.")
    assert questions(stored) == [] and holds(again, "in(soda, garbage)")
