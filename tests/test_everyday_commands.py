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


# -- an object's state as a goal -------------------------------------------------------------

KEEPING = "I will keep it so"


def test_keep_a_thing_in_a_state_is_a_kept_goal() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge.", "Keep the fridge closed."])
    assert actions(events)[-1] == "close(fridge)"
    assert KEEPING in events[-1].text
    assert questions(events) == []
    events = agent.tell("! The fridge is open.")
    assert actions(events) == ["close(fridge)"]


def test_leave_a_thing_in_a_state_is_the_goal_of_the_task_taught() -> None:
    agent = Agent()
    events = tell_all(agent, ["Air the fridge.", "Leave the fridge open."])
    assert "open(fridge)" in actions(events)
    assert "put-down" not in " ".join(actions(events))
    assert events[-1].text == "I am ready for a new task."
    assert agent.learned_tasks()[0].goal is not None


def test_a_state_word_that_is_no_state_leaves_the_command_as_it_was() -> None:
    events = Agent().tell("Keep the mug.")
    assert questions(events) == [GOAL_Q]  # a task to learn, as before
    events = Agent().tell("Leave the mug in the kitchen.")
    assert "I am not holding the mug" in " ".join(errors(events))  # put-down, as before


# -- negative commands ---------------------------------------------------------------------


def test_dont_leave_a_thing_in_a_state_is_a_goal_never_to_be_so() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge.", "Don't leave the fridge open."])
    assert actions(events)[-1] == "close(fridge)"
    assert KEEPING in events[-1].text


def test_other_negative_commands_are_refused_with_what_to_say_instead() -> None:
    for said in ("Don't open the fridge.", "Please don't touch the mug.", "Never open it."):
        agent = Agent()
        events = agent.tell(said)
        assert actions(events) == [] and questions(events) == [], said
        assert "Never leave the fridge open." in errors(events)[0], said
        assert agent.learned_tasks() == []
    agent = Agent()
    events = tell_all(agent, ["Discard the soda.", "Don't open the fridge."])
    assert questions(events) == [GOAL_Q, GOAL_Q]  # the lesson's question again


# -- "here" and "there" after a verb that takes no place -----------------------------------


def test_wait_here_waits_where_the_robot_is() -> None:
    for said in ("Wait here.", "Stay here.", "Wait there."):
        agent = Agent()
        events = tell_all(agent, ["Open the fridge.", said])
        assert actions(events)[-1] == "wait()", said
        assert questions(events) == [] and errors(events) == [], said


def test_wait_there_after_going_there_waits() -> None:
    events = Agent().tell("Go to the copy room and wait there.")
    assert actions(events) == ["go-to(copy-room)", "wait()"]
    assert questions(events) == []


def test_come_here_names_the_room_the_robot_is_in() -> None:
    events = Agent().tell("Come here.")
    assert errors(events) == [] and questions(events) == []
    assert actions(events) == ["go-to(kitchen)"]


def test_a_time_without_for_is_how_long_to_wait() -> None:
    events = Agent().tell("Wait a minute.")
    assert actions(events) == ["wait(60)"]
    assert questions(events) == []


def test_put_it_down_here_puts_it_down_where_the_robot_is() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge.", "Pick up the soda.", "Put it down here."])
    assert actions(events)[-1] == "put-down(soda)"


# -- several things, one destination -------------------------------------------------------


def test_several_things_go_to_the_place_said_after_the_last() -> None:
    for verb in ("Put", "Throw"):
        agent = Agent()
        events = agent.tell(f"{verb} the soda and the mug in the garbage.")
        done = actions(events)
        assert "put-down(soda,garbage)" in done and "put-down(mug,garbage)" in done, verb
        assert errors(events) == [] and questions(events) == [], verb


def test_each_thing_goes_to_its_own_place() -> None:
    events = Agent().tell("Put the soda in the garbage and the mug on the table.")
    done = actions(events)
    assert "put-down(soda,garbage)" in done and "put-down(mug,table)" in done
    assert errors(events) == []


def test_a_learned_task_is_done_on_several_things_with_one_destination() -> None:
    agent = Agent()
    tell_all(agent, ["Deliver the soda to David.", "The goal is that David is holding the soda."])
    events = agent.tell("Deliver the package and the mug to David.")
    done = actions(events)
    assert "give(package,david)" in done and "give(mug,david)" in done
    assert questions(events) == []


# -- sets ----------------------------------------------------------------------------------

DISCARD = ["Discard the soda.", "The goal is that the soda is in the garbage."]


def test_everything_and_all_objects_on_a_thing_are_its_set() -> None:
    for said in ("Discard everything on the table.", "Discard all objects on the table."):
        agent = Agent()
        tell_all(agent, DISCARD)
        events = agent.tell(said)
        assert "put-down(package,garbage)" in actions(events), said
        assert questions(events) == [] and errors(events) == [], said


def test_all_the_papers_names_the_papers() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    events = agent.tell("Discard all the papers.")
    assert "put-down(papers,garbage)" in actions(events)
    assert errors(events) == []


def test_pick_up_everything_on_the_table_takes_only_what_is_on_it() -> None:
    events = Agent().tell("Pick up everything on the table.")
    assert actions(events) == ["pick-up(package)"]
    assert errors(events) == []


# -- "from" a place: where to look -----------------------------------------------------------


def test_a_place_the_thing_comes_from_is_where_to_look_not_a_filter() -> None:
    assert questions(Agent().tell("Pick up the milk.")) == ["I can't find the milk, can you help?"]
    for said in ("Get the milk from the fridge.", "Take the milk from the fridge."):
        events = Agent().tell(said)
        assert actions(events)[-1] == "pick-up(milk)", said
        assert questions(events) == [] and errors(events) == [], said


def test_a_wrong_place_to_look_is_searched_then_asked_about() -> None:
    events = Agent().tell("Get the milk from the pantry.")
    assert questions(events) == ["I can't find the milk, can you help?"]
    assert not any("I don't see" in e for e in errors(events))


def test_a_pronoun_then_a_state_is_the_thing_in_that_state() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge.", "Don't leave it open."])
    assert actions(events)[-1] == "close(fridge)"
    assert KEEPING in events[-1].text
    agent = Agent()
    events = tell_all(agent, ["Turn on the light.", "Open the fridge.", "Keep it open."])
    assert KEEPING in events[-1].text and "fridge is open" in events[-1].text


def test_do_not_is_dont() -> None:
    events = Agent().tell("Do not open the fridge.")
    assert questions(events) == [] and actions(events) == []
    assert "Never leave the fridge open." in errors(events)[0]


def test_them_after_two_things_named_together_is_both() -> None:
    for said in ("Close them.", "Close them both.", "Close all of them.", "Close both of them."):
        agent = Agent()
        events = tell_all(agent, ["Open the fridge and the pantry.", said])
        done = actions(events)
        assert done[-3:] == ["close(fridge)", "approach(pantry)", "close(pantry)"], said
        assert errors(events) == [] and questions(events) == [], said


def test_them_after_things_named_apart_is_the_last_one() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge and the pantry.", "Pick up the soda.", "Drop them."])
    assert actions(events)[-1] == "put-down(soda)"


def test_both_after_two_things_named_together_is_each() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge and the pantry.", "Close both."])
    assert actions(events)[-3:] == ["close(fridge)", "approach(pantry)", "close(pantry)"]


def test_a_state_goal_among_steps_is_refused_before_any_step_is_done() -> None:
    for said in ("Go to the copy room and leave the fridge open.", "Open it and keep it open."):
        agent = Agent()
        events = agent.tell(said)
        assert actions(events) == [] and questions(events) == [], said
        assert "a goal, not a step" in errors(events)[0], said


def test_everything_with_no_place_asks_where_or_what() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    events = agent.tell("Discard everything.")
    assert actions(events) == []
    assert "everything on the table" in errors(events)[0]


def test_leave_a_thing_in_a_state_outside_a_task_reaches_it() -> None:
    agent = Agent()
    events = tell_all(agent, ["Turn on the light.", "Turn it off.", "Leave the light on."])
    assert actions(events)[-1] == "switch-on(kitchen-light)"
    assert questions(events) == [] and errors(events) == []
    assert agent.learned_tasks() == []
    events = Agent().tell("Leave the fridge open.")
    assert actions(events)[-1] == "open(fridge)"


def test_a_new_task_over_everything_on_a_thing_is_taught_on_its_members() -> None:
    agent = Agent()
    events = agent.tell("Discard everything on the table.")
    assert questions(events) == [GOAL_Q]
    events = agent.tell("The goal is that it is in the garbage.")
    assert "put-down(package,garbage)" in actions(events)
    assert events[-1].text == "I am ready for a new task."
    again = agent.tell("Discard the mug.")
    assert questions(again) == [] and "put-down(mug,garbage)" in actions(again)
