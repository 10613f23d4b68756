"""Finding things for real (issue 16, item 5): `find` goes where the robot believes the thing
is, then looks in the rooms it knows, the nearest first, and when all fail asks "I can't find
the X, can you help?". It stays one step of the transcript, the episode and the rules.

The office: a hallway joins the kitchen (where the robot starts), the main office (David), the
copy room (the stapler) and the conference room (Bethany, the red box); the apple is in the
closed pantry and the milk in the closed fridge, in the kitchen."""

from __future__ import annotations

from pathlib import Path

from conftest import DELIVER, actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom

HELP = "I can't find the {}, can you help?"
NEXT_Q = "What do I do next?"


def holds(agent: Agent, fact: str) -> bool:
    return parse_atom(fact) in agent.state


def believes(agent: Agent, fact: str) -> bool:
    return parse_atom(fact) in agent.beliefs


def walked(agent: Agent, before: int) -> list[str]:
    """The rooms the robot went through since the trail had `before` rooms."""
    return agent.simulator.trail[before:]


# -- what the robot knows at the start -------------------------------------------------------


def test_the_robot_knows_where_only_what_it_has_seen_is() -> None:
    agent = Agent()
    assert believes(agent, "in(soda, kitchen)")  # in view
    for unseen in ("in(stapler, copy-room)", "in(milk, fridge)", "in(david, main-office)"):
        assert not believes(agent, unseen) and holds(agent, unseen)  # the truth is the map's
    said = agent.tell("Where is the stapler?")
    assert said[-1].text == "I don't know where the stapler is: I have not seen it."


# -- where it saw the thing, then the rooms it knows ------------------------------------------


def test_a_thing_moved_out_of_view_is_looked_for_where_it_was_seen_then_around() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the copy room.", "! The soda is in the conference room."])
    assert believes(agent, "in(soda, kitchen)")  # it saw it there, and has not looked since
    before = len(agent.simulator.trail)
    events = agent.tell("Find the soda.")
    assert actions(events) == ["find(soda)"] and questions(events) == []
    # the kitchen first, where it was; then the nearest room not looked in: the hallway, and
    # from there the conference room (before the copy room: as near, and first by name)
    assert walked(agent, before) == ["hallway", "kitchen", "hallway", "conference-room"]
    assert believes(agent, "visible(soda)") and believes(agent, "in(soda, conference-room)")


def test_a_thing_never_seen_is_found_by_exploring_nearest_first() -> None:
    agent = Agent()
    events = agent.tell("Find the stapler.")
    assert actions(events) == ["find(stapler)"]
    # the kitchen (here), the hallway, then the rooms beyond it in order: the conference
    # room, and the copy room where the stapler is
    assert agent.simulator.trail == [
        "kitchen",
        "hallway",
        "conference-room",
        "hallway",
        "copy-room",
    ]
    assert believes(agent, "visible(stapler)")
    # what it saw on the way it remembers: Bethany is where it passed her
    assert believes(agent, "in(bethany, conference-room)")
    assert agent.tell("Where is Bethany?")[-1].text.endswith("in the conference room.")


def test_what_it_saw_on_the_way_is_where_it_looks_next() -> None:
    agent = Agent()
    tell_all(agent, ["Find the stapler."])  # through the conference room, where Bethany is
    before = len(agent.simulator.trail)
    tell_all(agent, ["Find Bethany."])
    assert walked(agent, before) == ["hallway", "conference-room"]


def test_a_thing_seen_put_in_a_closed_container_is_looked_for_inside_it() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Put the soda in the fridge.",
            "Close the fridge.",
            "Go to the copy room.",
        ],
    )
    assert holds(agent, "closed(fridge)") and believes(agent, "in(soda, fridge)")
    events = agent.tell("Find the soda.")
    assert actions(events) == ["find(soda)"] and questions(events) == []
    assert holds(agent, "open(fridge)") and believes(agent, "visible(soda)")


def test_a_thing_in_view_is_found_where_it_is() -> None:
    agent = Agent()
    events = agent.tell("Find the mug.")
    assert actions(events) == ["find(mug)"] and agent.simulator.trail == ["kitchen"]


# -- "I can't find the X, can you help?" ------------------------------------------------------


def test_a_thing_nowhere_in_view_makes_it_ask_for_help_and_go_where_it_is_told() -> None:
    agent = Agent()
    asked = agent.tell("Find the apple.")
    # it looked in every room, and opened no container: the apple is in the closed pantry
    assert questions(asked) == [HELP.format("apple")] and actions(asked) == []
    assert set(agent.simulator.trail) == {
        "kitchen",
        "hallway",
        "conference-room",
        "copy-room",
        "main-office",
    }
    assert holds(agent, "closed(pantry)") and holds(agent, "closed(fridge)")
    assert agent.pending == "help" and agent.waiting
    found = agent.tell("The apple is in the pantry.")
    assert [e.text for e in found[1:]] == ["Ok.", "I find the apple."]
    assert agent.simulator.trail[-1] == "kitchen" and holds(agent, "open(pantry)")
    # the fact is believed as any other (and now seen)
    assert believes(agent, "in(apple, pantry)") and believes(agent, "visible(apple)")
    assert agent.pending is None
    assert actions(agent.tell("Pick up the apple.")) == ["pick-up(apple)"]


def test_the_answer_may_say_only_where() -> None:
    for answer in ("In the pantry.", "It is in the pantry.", "It's in the pantry.", "The pantry."):
        agent = Agent()
        agent.tell("Find the apple.")
        found = agent.tell(answer)
        assert actions(found) == ["find(apple)"], answer
        assert believes(agent, "visible(apple)")


def test_i_dont_know_ends_the_find_cleanly() -> None:
    agent = Agent()
    agent.tell("Find the milk.")
    unknown = agent.tell("I don't know.")
    assert errors(unknown) == ["I can't find the milk: I don't know where it is."]
    assert questions(unknown) == [] and actions(unknown) == []
    assert agent.pending is None and not agent.waiting
    # told nothing new, it looks again when asked again
    assert questions(agent.tell("Find the milk.")) == [HELP.format("milk")]


def test_told_where_a_thing_is_it_goes_there_without_asking() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the copy room.", "The apple is in the pantry."])
    before = len(agent.simulator.trail)
    events = agent.tell("Find the apple.")
    assert questions(events) == [] and actions(events) == ["find(apple)"]
    assert walked(agent, before) == ["hallway", "kitchen"]


def test_a_wrong_answer_is_looked_into_and_it_asks_again() -> None:
    agent = Agent()
    agent.tell("Find the apple.")
    wrong = agent.tell("The apple is in the fridge.")
    assert questions(wrong) == [HELP.format("apple")]
    assert holds(agent, "open(fridge)")  # it looked in the fridge
    assert not believes(agent, "in(apple, fridge)")  # and saw it is not there
    right = agent.tell("The apple is in the pantry.")
    assert actions(right) == ["find(apple)"]


def test_while_it_waits_for_help() -> None:
    agent = Agent()
    agent.tell("Find the apple.")
    doing = agent.tell("What are you doing?")
    assert doing[1].text == (
        "I am looking for the apple, and waiting for you to tell me where it is."
    )
    assert questions(doing) == [HELP.format("apple")]
    where = agent.tell("Where is the soda?")  # a question meanwhile is no answer
    assert where[1].text == "I last saw the soda in the kitchen."
    assert questions(where) == [HELP.format("apple")] and agent.pending == "help"
    other = agent.tell("Go to the kitchen.")
    assert errors(other)[0].startswith("Tell me where the apple is, as in 'The apple is in")
    assert questions(other) == [HELP.format("apple")] and actions(other) == []
    stopped = agent.tell("Stop.")
    assert stopped[-1].text == "I have stopped trying to find the apple. I am ready for a new task."
    assert agent.pending is None
    assert actions(agent.tell("Go to the kitchen.")) == ["go-to(kitchen)"]


def test_a_step_that_needs_a_thing_asks_and_goes_on() -> None:
    agent = Agent()
    asked = agent.tell("Pick up the apple.")
    assert questions(asked) == [HELP.format("apple")]
    done = agent.tell("The apple is in the pantry.")
    assert actions(done) == ["find(apple)", "pick-up(apple)"]
    assert holds(agent, "grabbed(apple)")


# -- inside a learned task ----------------------------------------------------------------


def test_in_a_learned_task_the_answer_lets_it_finish_and_a_repeat_asks_nothing_known(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    tell_all(Agent(memory=memory, without_models=["pick-up"]), DELIVER)
    agent = Agent(memory=memory, without_models=["pick-up"])
    asked = agent.tell("Deliver the apple to Bethany.")
    assert questions(asked) == [HELP.format("apple")]  # no question about the task
    done = agent.tell("The apple is in the pantry.")
    assert actions(done) == [
        "find(apple)",
        "pick-up(apple)",
        "find(bethany)",
        "give(apple,bethany)",
    ]
    assert done[-1].text == "I am ready for a new task." and not agent.stack
    assert holds(agent, "holding(bethany, apple)")
    # find is one step of the episode, and the rules are the paper's
    episode = [e for e in agent.memory.episodes("office") if e.task.startswith("deliver")][-1]
    assert [s.subtask.name for s in episode.steps] == ["find", "pick-up", "find", "give"]
    shown = agent.show("deliver")
    assert shown is not None
    assert "if task=deliver(e1, e2) and grabbed(e1) and not visible(e2) then do find(e2)" in shown
    assert "subgoal=pick-up(e1)" in shown and "not visible(e1) then do find(e1)" in shown
    again = Agent(memory=memory, without_models=["pick-up"])
    for line in ("Deliver the soda to David.", "Deliver the package to Bethany."):
        repeat = tell_all(again, ["Go to the kitchen.", line])
        assert questions(repeat) == [], line  # it finds David and Bethany by looking


def test_in_a_task_i_dont_know_asks_what_to_do_next() -> None:
    agent = Agent(without_models=["pick-up"])
    tell_all(agent, DELIVER)
    asked = agent.tell("Deliver the milk to David.")
    assert questions(asked) == [HELP.format("milk")]
    unknown = agent.tell("I don't know.")
    assert errors(unknown) == ["I can't find the milk: I don't know where it is."]
    assert questions(unknown) == [NEXT_Q] and agent.stack
    # a fact told at "What do I do next?" is used at once: the task goes on
    done = agent.tell("The milk is in the fridge.")
    assert "give(milk,david)" in actions(done) and not agent.stack


def test_a_goal_being_taught_plans_a_find_that_asks() -> None:
    agent = Agent()
    tell_all(agent, ["Chill the apple."])
    asked = agent.tell("The goal is that the apple is in the fridge.")
    assert questions(asked) == [HELP.format("apple")]
    done = agent.tell("The apple is in the pantry.")
    assert done[-1].text == "I am ready for a new task." and holds(agent, "in(apple, fridge)")
    assert actions(done)[0] == "find(apple)"
