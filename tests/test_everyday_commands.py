"""Commands in everyday words: phrasal verbs that are no primitive's ("Put the soda away."),
"back" before a particle ("Turn it back on."), an object's state as a goal ("Keep the fridge
closed.", "Leave the fridge open."), "here" and "there" after a verb that takes no place,
negative commands, and several things with one destination."""

from __future__ import annotations

from conftest import actions, errors, questions, tell_all

from teachable import Agent

GOAL_Q = "What is the goal or first subtask?"


# -- phrasal verbs -------------------------------------------------------------------------


def test_a_particle_the_verb_does_not_list_makes_a_task_to_learn() -> None:
    for said in ("Put away the soda.", "Put the soda away.", "Could you put away the soda?"):
        events = Agent().tell(said)
        assert actions(events) == [], said
        assert questions(events) == [GOAL_Q], said


def test_back_before_a_particle_reaches_the_state_again() -> None:
    agent = Agent()
    events = tell_all(agent, ["Turn on the light.", "Turn it off.", "Turn it back on."])
    assert actions(events)[-1] == "switch-on(kitchen-light)"
    assert errors(events) == []


def test_back_before_a_place_puts_the_thing_there() -> None:
    agent = Agent()
    events = tell_all(agent, ["Pick up the mug.", "Put the mug back on the table."])
    assert actions(events)[-1] == "put-down(mug,table)"
    assert questions(events) == []
