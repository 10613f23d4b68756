"""A place a command says a thing goes to is never dropped as "where the robot already is":
"Take the soda to the kitchen." said in the kitchen names a task with a destination (the
paper's "take" is taught), where "Put the soda down in the kitchen." there is a put-down."""

from __future__ import annotations

from conftest import actions, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


def test_a_destination_in_the_room_the_robot_is_in_starts_the_task_it_names() -> None:
    agent = Agent()  # in the kitchen, with the soda
    heard = agent.tell("Take the soda to the kitchen.")
    assert actions(heard) == [] and questions(heard) == ["What is the goal or first subtask?"]
    taught = agent.tell("The goal is that the soda is in the kitchen.")
    assert questions(taught) == []
    moved = agent.tell("Take the stapler to the main office.")  # taught: it runs alone
    assert questions(moved) == [] and parse_atom("in(stapler, main-office)") in agent.state


def test_a_place_that_is_where_the_robot_is_still_names_where_a_thing_is_put() -> None:
    agent = Agent()
    said = tell_all(agent, ["Pick up the soda.", "Put the soda down in the kitchen."])
    assert actions(said)[0] == "pick-up(soda)" and actions(said)[1].startswith("put-down(soda")
    assert questions(said) == [] and parse_atom("in(soda, kitchen)") in agent.state
