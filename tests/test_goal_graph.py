"""Tasks with branches, loops and several goals: the goal graph (Rosie's task structures).
Each form is taught once, then repeated with no questions, on new arguments and after a
restart (a memory file in tmp_path)."""

from __future__ import annotations

from pathlib import Path

from conftest import actions, questions, tell_all

from teachable import Agent
from teachable.world.atoms import parse_atom


def holds(agent: Agent, atom: str) -> bool:
    return parse_atom(atom) in agent.state


def test_a_goal_for_each_case_branches_on_the_arguments(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    taught = tell_all(
        agent,
        [
            "Deliver the apple to Bethany.",
            "If Bethany is a person then the only goal is that Bethany is holding the apple.",
            "The apple is in the pantry.",  # the closed pantry: it looked, and asked for help
        ],
    )
    assert holds(agent, "holding(bethany, apple)") and not agent.stack
    assert questions(taught) == [
        "What is the goal or first subtask?",
        "I can't find the apple, can you help?",
    ]
    # A case it was not taught: it asks for the goal of this one.
    other = agent.tell("Deliver the book to the copy room.")
    assert questions(other) == ["What is the next goal or subtask of deliver?"]
    tell_all(
        agent,
        [
            "If the copy room is a room then the goal is that the book is in the copy room.",
            "You are done.",
        ],
    )
    assert holds(agent, "in(book, copy-room)") and not agent.stack
    again = Agent(memory=memory)
    person = again.tell("Deliver the soda to David.")
    assert questions(person) == [] and holds(again, "holding(david, soda)")
    room = again.tell("Deliver the mug to the conference room.")
    assert questions(room) == [] and holds(again, "in(mug, conference-room)")


def test_a_conditional_step_and_its_otherwise_depend_on_the_state_when_reached() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "Tidy the kitchen.",
            "If the fridge is closed then open the fridge.",
            "Otherwise close the fridge.",
            "Say 'Done.'",
            "You are done.",
        ],
    )
    assert holds(agent, "open(fridge)") or not holds(agent, "closed(fridge)")
    opened = agent.tell("Tidy the kitchen.")  # the fridge is open now: the other branch
    assert questions(opened) == [] and actions(opened) == ["close(fridge)", "say(Done.)"]
    closed = agent.tell("Tidy the kitchen.")
    assert questions(closed) == [] and actions(closed) == ["open(fridge)", "say(Done.)"]


def test_a_condition_over_something_binds_what_the_step_names() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "Pick up the soda.", "Rest."])
    events = agent.tell("If you are holding something then put it down.")
    assert actions(events) == ["put-down(soda)"]
    tell_all(agent, ["You are done.", "The milk is in the fridge.", "Pick up the milk."])
    assert holds(agent, "grabbed(milk)")
    again = agent.tell("Rest.")
    assert questions(again) == [] and actions(again) == ["put-down(milk)"]
    empty = agent.tell("Rest.")  # nothing held: the step is not taken
    assert actions(empty) == []


def test_a_counted_loop_is_taught_once_and_repeats_after_a_restart(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    taught = tell_all(
        agent,
        [
            "Patrol the office.",
            "Repeat the following tasks two times.",
            "Go to the copy room.",
            "Go to the kitchen.",
            "Repeat.",
            "You are done.",
        ],
    )
    assert actions(taught) == ["go-to(copy-room)", "go-to(kitchen)"] * 2
    again = Agent(memory=memory).tell("Patrol the office.")
    assert questions(again) == []
    assert actions(again) == ["go-to(copy-room)", "go-to(kitchen)"] * 2


def test_a_command_said_with_how_often_is_a_loop() -> None:
    agent = Agent()
    events = agent.tell("Turn right four times.")
    assert actions(events) == ["turn(right)"] * 4
    assert actions(Agent().tell("Turn left for three times.")) == ["turn(left)"] * 3


def test_a_loop_until_a_state_holds_stops_there() -> None:
    agent = Agent()
    events = tell_all(
        agent,
        [
            "Check the kitchen.",
            "Repeat the following tasks until the fridge is open.",
            "Go to the kitchen.",
            "Open the fridge.",
            "Repeat.",
            "You are done.",
        ],
    )
    assert actions(events).count("open(fridge)") == 1
    assert holds(agent, "open(fridge)") or not holds(agent, "closed(fridge)")


def test_several_goals_in_turn_ask_for_the_next_one() -> None:
    agent = Agent()
    first = tell_all(agent, ["Store the mug.", "The first goal is that the mug is on the table."])
    assert questions(first)[-1] == "What is the next goal or subtask of store?"
    tell_all(agent, ["The next goal is that the mug is in the pantry.", "You are done."])
    assert holds(agent, "in(mug, pantry)") and not agent.stack
    again = agent.tell("Store the apple.")
    assert questions(again) == [] and holds(agent, "in(apple, pantry)")


def test_a_set_is_gone_through_one_member_at_a_time() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "Open the pantry.", "Open the fridge."])
    events = agent.tell("Discard every grabbable thing in the kitchen.")
    assert questions(events) == ["What is the goal or first subtask?"]
    rest = agent.tell("The goal is that it is in the garbage.")
    assert questions(rest) == [] and not agent.stack
    grabbable = [a.args[0] for a in agent.world.static_state() if a.pred == "grabbable"]
    in_kitchen = [t for t in grabbable if holds(agent, f"in({t}, garbage)")]
    assert len(in_kitchen) >= 2  # the first taught, the others with no question


def test_the_paper_goal_form_is_still_the_whole_goal() -> None:
    agent = Agent()
    events = tell_all(agent, ["Discard the soda.", "The goal is that the soda is in the garbage."])
    assert events[-1].text == "I am ready for a new task." and not agent.stack


def test_otherwise_without_if_is_explained() -> None:
    agent = Agent()
    agent.tell("Tidy the kitchen.")
    events = agent.tell("Otherwise close the fridge.")
    assert "needs a step with 'If'" in events[1].text
    assert agent.stack  # the task goes on


def test_a_task_said_with_another_preposition_is_the_same_task(tmp_path: Path) -> None:
    """A predicate slot: the relation of the goal comes from the preposition."""
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "Move the mug onto the table.",
            "The goal is that the mug is on the table.",
        ],
    )
    into = agent.tell("Move the mug into the pantry.")
    assert questions(into) == [] and holds(agent, "in(mug, pantry)")
    again = Agent(memory=memory)
    tell_all(again, ["Go to the kitchen.", "The apple is in the pantry."])
    onto = again.tell("Move the apple onto the table.")
    assert questions(onto) == [] and holds(again, "on(apple, table)")
    garbage = again.tell("Move the soda into the garbage.")
    assert questions(garbage) == [] and holds(again, "in(soda, garbage)")


def test_an_argument_the_goal_does_without_is_optional() -> None:
    agent = Agent()
    tell_all(
        agent,
        ["Fetch the stapler from the copy room.", "The goal is that you are holding the stapler."],
    )
    fetched = agent.tell("Fetch the papers.")
    assert questions(fetched) == [] and holds(agent, "grabbed(papers)")


def test_a_new_thing_each_pass_until_the_condition_holds() -> None:
    agent = Agent(world="tabletop")
    events = tell_all(
        agent,
        [
            "Clear the table.",
            "Repeat the following tasks while a block is on the table.",
            "Put a block in the bin.",
            "Repeat.",
            "You are done.",
        ],
    )
    assert not agent.stack
    assert not any(a.pred == "on" and a.args[1] == "table" for a in agent.state), events


def test_complete_the_following_tasks_groups_steps_into_one_task() -> None:
    agent = Agent()
    taught = tell_all(
        agent,
        [
            "Prepare the office.",
            "Complete the following tasks.",
            "Go to the copy room.",
            "Say 'Ready.'",
            "You are done.",
            "You are done.",
        ],
    )
    assert actions(taught) == ["go-to(copy-room)", "say(Ready.)"] and not agent.stack
    tell_all(agent, ["Go to the kitchen."])
    again = agent.tell("Prepare the office.")
    assert questions(again) == [] and actions(again) == ["go-to(copy-room)", "say(Ready.)"]


def test_tabletop_branches_and_sets() -> None:
    agent = Agent(world="tabletop")
    tell_all(
        agent,
        [
            "Store the red block.",
            "If the red block is a block then the only goal is that it is in the pantry.",
        ],
    )
    assert holds(agent, "in(red-block, pantry)") and not agent.stack
    stored = agent.tell("Store the green block.")
    assert questions(stored) == [] and holds(agent, "in(green-block, pantry)")
    every = agent.tell("Put all the blocks in the garbage.")
    assert questions(every) == []
    blocks = [a.args[0] for a in agent.world.static_state() if a.pred == "block"]
    assert blocks and all(holds(agent, f"in({b}, garbage)") for b in blocks)


def test_several_steps_under_one_condition_and_if_not() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "Check the soda.",
            "If the soda is not in the fridge, then pick it up and say 'Got it.'",
            "If not, say 'Nothing.'",
            "You are done.",
            "Put the soda in the fridge.",
        ],
    )
    inside = agent.tell("Check the soda.")
    assert questions(inside) == [] and actions(inside) == ["say(Nothing.)"]


def test_there_is_binds_the_thing_a_step_names_and_twice_is_a_count() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "Put the mug on the table.", "Tidy up the kitchen."])
    events = agent.tell("If there is a mug on the table then put it in the garbage.")
    assert "put-down(mug,garbage)" in actions(events)
    assert actions(Agent().tell("Turn right twice.")) == ["turn(right)"] * 2


def test_a_taught_procedure_with_a_constant_place_runs_from_anywhere() -> None:
    """The garbage a step names stays the garbage in what was learned for it."""
    agent = Agent()
    tell_all(agent, ["Tidy the mug.", "Put the mug in the garbage.", "You are done."])
    tell_all(agent, ["Go to the hallway."])
    again = agent.tell("Tidy the soda.")
    assert questions(again) == [] and holds(agent, "in(soda, garbage)")
    assert len(actions(again)) <= 5


def test_a_greeting_taught_as_a_step_is_said_each_time() -> None:
    agent = Agent()
    tell_all(agent, ["Greet David.", "Say 'Hello David.' to David.", "You are done."])
    again = agent.tell("Greet David.")
    assert actions(again) == ["say(Hello David.,david)"]
    assert actions(agent.tell("Greet David twice.")) == ["say(Hello David.,david)"] * 2


def test_a_goal_said_with_first_or_then_is_a_goal_in_turn() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "The milk is in the fridge.", "Restock the apple."])
    first = agent.tell("First, the goal is that the pantry is open.")
    assert questions(first) == ["What is the next goal or subtask of restock?"]
    tell_all(agent, ["Then the goal is that the milk is in the pantry.", "You are done."])
    assert holds(agent, "in(milk, pantry)")


def test_then_the_goal_is_right_after_a_task_ended_teaches_it_further() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "The milk is in the fridge.",  # never seen: told, it needs no help to find it
            "Restock the milk.",
            "The goal is that the pantry is open.",
        ],
    )
    assert not agent.stack
    more = agent.tell("Then the goal is that the milk is in the pantry.")
    assert questions(more) == ["What is the next goal or subtask of restock?"]
    tell_all(agent, ["You are done.", "Close the pantry.", "Put the milk in the fridge."])
    again = agent.tell("Restock the milk.")
    assert questions(again) == [] and holds(agent, "in(milk, pantry)")


def test_otherwise_after_a_branch_that_ended_the_task_adds_the_other_branch() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "The soda is a drink.",
            "Keep the soda.",
            "If the soda is a drink then the only goal is that the soda is in the fridge.",
        ],
    )
    other = agent.tell("Otherwise the only goal is that the soda is in the pantry.")
    assert questions(other) == [] and not agent.stack
    kept = agent.tell("Keep the milk.")  # no drink: the other branch
    assert questions(kept) == [] and holds(agent, "in(milk, pantry)")


def test_a_set_said_with_a_place_the_task_does_not_take() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "Discard the soda.",
            "The goal is that the soda is in the garbage.",
            "The apple is in the pantry.",
            "Put the apple on the table.",
            "Put the mug on the table.",
        ],
    )
    events = agent.tell("Discard each thing on the table.")
    assert questions(events) == [] and not agent.stack
    assert holds(agent, "in(apple, garbage)") and holds(agent, "in(mug, garbage)")


def test_a_variant_keeps_the_branches_of_the_graph_and_an_argument_may_be_left_out() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "Move the mug into the fridge.",
            "If the fridge is closed then the goal is that the fridge is open.",
            "The goal is that the mug is in the fridge.",
        ],
    )
    onto = agent.tell("Move the mug onto the table.")
    assert questions(onto) == [] and holds(agent, "on(mug, table)")
    tell_all(
        agent,
        [
            "Bring the book from the main office to the kitchen.",
            "The goal is that the book is in the kitchen.",
        ],
    )
    brought = agent.tell("Bring the stapler to the conference room.")
    assert questions(brought) == [] and holds(agent, "in(stapler, conference-room)")


def test_a_goal_that_can_never_hold_is_refused_with_the_reason() -> None:
    agent = Agent()
    agent.tell("Stash the package.")
    events = agent.tell("The goal is that the package is in the table.")
    assert events[1].text == "That can't be: the table is not a container."
    assert questions(events) == ["What is the goal or first subtask?"] and agent.stack
