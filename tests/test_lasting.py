"""Goals that last (Rosie's maintenance goals, triggers and time): a kept goal is restored each
time a `!` line breaks it, until "You are done."; a trigger fires once per occurrence; a loop
that waits for the world stops at its until-condition; the simulated clock moves with each
action and never in real time; a task can be interrupted and continued. The learned tasks
run again after a restart with no questions."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent, Event
from teachable.errors import WorldFileError
from teachable.world.atoms import parse_atom
from teachable.world.clock import parse_time, time_text
from teachable.world.worldfile import parse_world


def holds(agent: Agent, atom: str) -> bool:
    return parse_atom(atom) in agent.state


def messages(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type == "message"]


def clock(agent: Agent) -> str:
    return time_text(agent.simulator.clock.now)


KEEP = ["Keep the soda in the fridge.", "The only goal is that the soda is always in the fridge."]


# -- kept goals ---------------------------------------------------------------------------------


def test_a_kept_goal_is_restored_each_time_the_world_breaks_it_and_learned(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    taught = tell_all(agent, KEEP)
    assert questions(taught) == ["What is the goal or first subtask?"]
    assert holds(agent, "in(soda, fridge)")
    assert any(
        m.startswith("Now the soda is in the fridge. I will keep it so") for m in messages(taught)
    )
    assert not agent.stack  # it watches, and takes other commands meanwhile
    assert "I am keeping watch" in messages(agent.tell("What are you doing?"))[0]
    for place in ("on the table", "in the garbage"):
        broken = agent.tell(f"! The soda is {place}.")
        assert "put-in(soda,fridge)" in actions(broken) or "put-down(soda,fridge)" in actions(
            broken
        ), broken
        assert holds(agent, "in(soda, fridge)") and questions(broken) == []
    quiet = agent.tell("! The pantry is open.")  # not what it keeps: nothing to do
    assert actions(quiet) == []
    done = agent.tell("You are done.")
    assert errors(done) == [] and questions(done) == []
    after = agent.tell("! The soda is on the table.")  # no longer kept
    assert actions(after) == [] and holds(agent, "on(soda, table)")

    again = Agent(memory=memory)  # a restart: the learned task keeps the mug, no questions
    kept = again.tell("Keep the mug in the fridge.")
    assert questions(kept) == [] and holds(again, "in(mug, fridge)")
    broken = again.tell("! The mug is on the table.")
    assert questions(broken) == [] and holds(again, "in(mug, fridge)")
    assert actions(broken), broken
    again.tell("You are done.")


def test_never_keeps_the_complement_and_stop_ends_it() -> None:
    agent = Agent()
    kept = agent.tell("Never leave the fridge open.")
    assert errors(kept) == [] and holds(agent, "closed(fridge)")
    opened = agent.tell("! The fridge is open.")
    assert "close(fridge)" in actions(opened) and holds(agent, "closed(fridge)")
    stopped = agent.tell("Stop.")
    assert messages(stopped)[0].startswith("I have stopped trying to keep it so that")
    assert actions(agent.tell("! The fridge is open.")) == []
    assert holds(agent, "open(fridge)")


def test_a_kept_goal_said_as_a_wish_in_a_task() -> None:
    agent = Agent()
    tell_all(agent, ["Tidy the kitchen.", "The fridge should always be closed."])
    assert holds(agent, "closed(fridge)") and not agent.stack
    assert "close(fridge)" in actions(agent.tell("! The fridge is open."))


# -- triggers ----------------------------------------------------------------------------------


def test_a_trigger_fires_once_per_occurrence_until_told_to_stop() -> None:
    agent = Agent()
    said = agent.tell("When David arrives, say 'Welcome.'")
    assert messages(said)[0].startswith('Ok, from now on: "When David arrives')
    arrives = agent.tell("! David is in the kitchen.")
    assert actions(arrives) == ["say(Welcome.)"]
    assert actions(agent.tell("! The pantry is open.")) == []  # he is still here: once only
    assert actions(agent.tell("Go to the hallway.")) == ["go-to(hallway)"]
    back = agent.tell("Go to the kitchen.")  # in view again: a new occurrence
    assert actions(back) == ["go-to(kitchen)", "say(Welcome.)"]
    assert messages(agent.tell("Stop watching for David."))[0] == "Ok, I no longer watch for David."
    agent.tell("Go to the hallway.")
    assert actions(agent.tell("Go to the kitchen.")) == ["go-to(kitchen)"]


def test_a_trigger_interrupts_the_task_at_hand_which_goes_on() -> None:
    agent = Agent()
    agent.tell("Whenever you see the soda, pick it up.")
    agent.tell("! The soda is in the hallway.")
    events = tell_all(agent, ["Go to the hallway.", "Go to the main office."])
    assert actions(events) == ["go-to(hallway)", "pick-up(soda)", "go-to(main-office)"]
    assert holds(agent, "grabbed(soda)")


def test_a_trigger_needs_a_known_task() -> None:
    agent = Agent()
    refused = agent.tell("Whenever you see the soda, juggle it.")
    assert errors(refused) == [
        "I don't know how to juggle yet: teach me that task first, then tell me when to do it."
    ]
    assert agent.executive.triggers == []


# -- the clock ---------------------------------------------------------------------------------


def test_the_clock_moves_with_each_action_and_with_waiting() -> None:
    agent = Agent()
    assert messages(agent.tell("What time is it?")) == ["My clock says 8:00."]
    agent.tell("Go to the hallway.")  # the office world says going takes a minute
    assert clock(agent) == "8:01"
    assert actions(agent.tell("Wait for two minutes.")) == ["wait(120)"]
    assert clock(agent) == "8:03"
    assert actions(agent.tell("Wait.")) == ["wait()"]
    assert agent.simulator.clock.now == parse_time("8:03") + 10  # type: ignore[operator]


def test_at_and_after_wait_for_their_time() -> None:
    agent = Agent()
    at = agent.tell("At 9:00, go to the kitchen.")
    assert messages(at)[0] == "I wait until 9:00." and actions(at) == ["go-to(kitchen)"]
    assert clock(agent) == "9:01"
    after = agent.tell("After five minutes, say 'Hello.'")
    assert messages(after)[0] == "I wait until 9:06." and actions(after) == ["say(Hello.)"]
    late = agent.tell("At 8:30, say 'Late.'")  # the time has come already: done at once
    assert actions(late) == ["say(Late.)"] and messages(late)[0] != "I wait until 8:30."


def test_a_taught_wait_is_part_of_the_task(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(
        agent,
        [
            "Remind David.",
            "Go to the main office.",
            "After ten minutes, say 'Time!'",
            "You are done.",
        ],
    )
    assert clock(agent) == "8:11"
    again = Agent(memory=memory)
    events = again.tell("Remind David.")
    assert questions(events) == [] and actions(events) == ["go-to(main-office)", "say(Time!)"]
    assert "I wait until 8:11." in messages(events)


def test_clock_lines_move_the_world_clock_and_told_times_do_not() -> None:
    agent = Agent()
    assert agent.tell("! It is 10:00.")[-1].text == "The clock moves on: it is 10:00 now."
    moved = agent.tell("! Ten minutes pass.")
    assert moved[-1].text == "The clock moves on by 10 minutes: it is 10:10 now."
    told = agent.tell("It is 11:00.")  # said to the robot: its clock is the world's
    assert messages(told) == ["My clock says 10:10."] and clock(agent) == "10:10"
    assert errors(agent.tell("! 3 parsecs pass.")) != []


def test_a_world_file_sets_the_clock_and_bad_clocks_are_refused() -> None:
    text = """name = "w"\ndomain = "office"\n[clock]\nstart = "7:30"\nstep = 5\n[clock.takes]
go-to = 120\n[robot]\nstart = "kitchen"\n[[location]]\nid = "kitchen"\n"""
    world = parse_world(text, "w.toml")
    assert world.clock.start == parse_time("7:30") and world.clock.takes["go-to"] == 120
    with pytest.raises(WorldFileError, match="'start' must be a time such as"):
        parse_world(text.replace('"7:30"', '"late"'), "w.toml")
    with pytest.raises(WorldFileError, match="'step' must be a whole number of seconds"):
        parse_world(text.replace("step = 5", "step = -1"), "w.toml")
    with pytest.raises(WorldFileError, match="unknown key 'speed'"):
        parse_world(text.replace("step = 5", "speed = 5"), "w.toml")


# -- loops on time and on the world -----------------------------------------------------------


def test_for_ten_minutes_repeats_then_waits_out_the_time() -> None:
    agent = Agent()
    tell_all(
        agent, ["Patrol the hallway.", "Go to the hallway.", "Go to the kitchen.", "You are done."]
    )
    start = agent.simulator.clock.now
    events = agent.tell("Patrol the hallway for ten minutes.")
    assert questions(events) == [] and actions(events)[:2] == ["go-to(hallway)", "go-to(kitchen)"]
    assert agent.simulator.clock.now >= start + 600 and not agent.stack


def test_wait_until_a_time() -> None:
    agent = Agent()
    events = agent.tell("Wait until 9:00.")
    assert questions(events) == [] and clock(agent) == "9:00"


def test_a_loop_that_changes_nothing_waits_for_the_world_and_ends_at_its_condition(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    taught = tell_all(
        agent,
        [
            "Guard the kitchen until David is in the kitchen.",
            "Go to the kitchen.",
            "Say 'All is well.'",
            "You are done.",
        ],
    )
    assert any(
        m.startswith("Nothing I do changes whether David is in the kitchen")
        for m in messages(taught)
    )
    assert "I am waiting for something to change" in messages(agent.tell("What are you doing?"))[0]
    unseen = agent.tell("! David is in the hallway.")  # out of view: it does not know
    assert actions(unseen) == []
    arrives = agent.tell("! David is in the kitchen.")
    assert "I am ready for a new task." in messages(arrives)
    assert messages(agent.tell("What are you doing?")) == [
        "Nothing right now: I am ready for a new task."
    ]

    again = Agent(memory=memory)  # the learned guard, after a restart
    events = again.tell("Guard the kitchen.")
    assert questions(events) == [] and actions(events) == ["say(All is well.)"]


# -- interrupt and continue --------------------------------------------------------------------


def test_interrupt_and_continue_a_task_being_taught() -> None:
    agent = Agent()
    tell_all(agent, ["Lead a tour.", "Go to the main office.", "Say 'This is the main office.'"])
    aside = agent.tell("Interrupt the tour.")
    assert messages(aside)[0].startswith("Ok, I set aside 'lead a tour'")
    assert not agent.stack
    assert "lead a tour" in messages(agent.tell("What are you doing?"))[0]
    assert actions(agent.tell("Go to the kitchen.")) == ["go-to(kitchen)"]  # not a step of it
    back = agent.tell("Continue the tour.")
    assert questions(back) == ["What do I do next?"] and agent.stack
    tell_all(agent, ["Go to the copy room.", "You are done."])
    tour = agent.executive.knowledge.tcns
    (lead,) = [t for t in tour.values() if t.name == "lead"]
    assert [n.perform.name for n in lead.subgoals if n.perform] == ["go-to", "say", "go-to"]
    assert errors(agent.tell("Continue the tour.")) == [
        "I have not set aside tour that I could continue."
    ]
    assert errors(agent.tell("Interrupt the tour.")) == [
        "I am not doing tour now, so there is nothing to interrupt."
    ]


def test_a_kept_task_with_an_until_clause_ends_when_it_holds(tmp_path: Path) -> None:
    agent = Agent(memory=tmp_path / "memory.sqlite")
    tell_all(agent, [*KEEP, "You are done."])
    events = agent.tell("Keep the mug in the fridge until David is in the kitchen.")
    assert questions(events) == [] and holds(agent, "in(mug, fridge)")
    assert actions(agent.tell("! The mug is on the table.")) != []
    assert holds(agent, "in(mug, fridge)")
    arrives = agent.tell("! David is in the kitchen.")
    assert "I am ready for a new task." in messages(arrives)
    assert actions(agent.tell("! The mug is on the table.")) == []
    assert holds(agent, "on(mug, table)")


def test_an_event_ends_a_wait_when_a_line_or_the_instructor_says_it_is_over() -> None:
    agent = Agent()
    taught = tell_all(
        agent,
        ["Guard the kitchen until the meeting is finished.", "Go to the kitchen.", "You are done."],
    )
    assert any(m.startswith("Nothing I do changes whether the meeting") for m in messages(taught))
    assert messages(agent.tell("Is the meeting finished?")) == ["No, as far as I know."]
    over = agent.tell("! The meeting is finished.")  # heard of from anywhere
    assert "I am ready for a new task." in messages(over) and not agent.standing()
    assert messages(agent.tell("Is the meeting finished?")) == ["Yes: the meeting is finished."]
    agent.tell("! The meeting is not finished.")
    tell_all(agent, ["Guard the kitchen until the meeting is over."])
    assert agent.standing() and agent.standing()[0][0] == "world"
    told = agent.tell("The meeting is over.")  # the instructor says so: believed
    assert "I am ready for a new task." in messages(told) and not agent.standing()


def test_lines_switch_things_and_end_events_only_where_they_can() -> None:
    agent = Agent()
    assert agent.tell("! The light is on.")[-1].text == "Now the light is switched on."
    assert errors(agent.tell("! The soda is finished.")) == [
        "Nothing changed: the soda is no event, so it is not finished or under way."
    ]
    assert errors(agent.tell("! The soda is on.")) == [
        "Nothing changed: the soda can't be switched on or off."
    ]


# -- found by trying it as a new user -----------------------------------------------------------


def test_a_kept_task_is_learned_once_its_goal_holds(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, [*KEEP, "Stop."])  # stopped, not "You are done.": learned all the same
    again = Agent(memory=memory)
    events = again.tell("Keep the mug in the fridge.")
    assert questions(events) == [] and holds(again, "in(mug, fridge)")


def test_a_newer_kept_goal_replaces_one_it_contradicts_and_restores_are_said() -> None:
    agent = Agent()
    agent.tell("Always keep the soda in the fridge.")
    events = agent.tell("Always keep the soda in the pantry.")
    assert (
        "I no longer keep it so that the soda is in the fridge: it can't be so as well."
        in messages(events)
    )
    assert [k for k, _ in agent.standing()] == ["keep"]
    assert actions(agent.tell("What are you doing?")) == []  # no thrashing
    tell_all(agent, ["Never leave the fridge open.", "Always keep the mug in the fridge."])
    broken = agent.tell("! The mug is on the table.")
    assert "It is no longer so that the mug is in the fridge: I make it so again." in messages(
        broken
    )
    assert holds(agent, "in(mug, fridge)") and holds(agent, "closed(fridge)")  # both, at once
    ended = agent.tell("You are done.")
    assert messages(ended)[0] == "I no longer keep it so that the mug is in the fridge."


def test_a_trigger_says_it_of_what_it_is_about_and_gives_up_what_it_cannot_do() -> None:
    agent = Agent()
    agent.tell("Whenever the soda is on the table, put it in the fridge.")
    agent.tell("! The soda is in the pantry.")
    events = agent.tell("! The soda is on the table.")
    assert actions(events)[-1] == "put-down(soda,fridge)"
    agent.tell("Whenever the mug is on the table, put the table in the fridge.")
    agent.tell("! The mug is in the pantry.")
    failed = agent.tell("! The mug is on the table.")
    assert errors(failed) and questions(failed) == [] and not agent.stack


def test_a_condition_says_it_of_the_thing_it_names() -> None:
    agent = Agent()
    agent.tell("Open the fridge.")  # the fridge was named last
    events = agent.tell("If the pantry is closed then open it.")
    assert actions(events)[-1] == "open(pantry)"


def test_a_trigger_keeps_the_adjectives_of_what_it_watches_for() -> None:
    agent = Agent(world="tabletop")
    agent.tell("Whenever you see a red block, put it in the garbage.")
    for block in ("yellow", "red"):
        agent.tell(f"! The {block} block is in the pantry.")
        events = agent.tell(f"! The {block} block is on the table.")
        moved = [a for a in actions(events) if a.startswith("put-down")]
        assert moved == ([] if block == "yellow" else ["put-down(red-block,garbage)"])


def test_more_ways_to_say_time() -> None:
    agent = Agent()
    agent.tell("Wait for an hour.")
    assert clock(agent) == "9:00"
    agent.tell("Wait a moment.")
    at = agent.tell("At 10 am, say 'Ten.'")
    assert messages(at)[0] == "I wait until 10:00."
    noon = agent.tell("At noon, say 'Noon.'")
    assert messages(noon)[0] == "I wait until 12:00."
    table = Agent(world="tabletop")
    assert actions(table.tell("Wait for two minutes.")) == ["wait(120)"]
    assert time_text(table.simulator.clock.now) == "8:02"


def test_repeat_until_a_time_and_stop_watching_everything() -> None:
    agent = Agent()
    events = tell_all(
        agent, ["Repeat the following tasks until 9:00.", "Go to the hallway.", "Repeat."]
    )
    assert errors(events) == [] and clock(agent) == "9:00"
    agent.tell("When David arrives, say 'Welcome.'")
    assert messages(agent.tell("Stop watching.")) == ["Ok, I no longer watch for anything."]
    assert agent.standing() == []


def test_pause_alone_waits_and_pause_the_tour_sets_it_aside() -> None:
    agent = Agent()
    assert actions(agent.tell("Pause.")) == ["wait()"]
    tell_all(agent, ["Lead a tour.", "Go to the main office."])
    assert messages(agent.tell("Pause the tour."))[0].startswith("Ok, I set aside 'lead a tour'")
    assert not agent.stack


def test_stays_and_remains_say_a_kept_goal() -> None:
    agent = Agent()
    agent.tell("Make sure the fridge stays closed.")
    agent.tell("The soda should remain in the fridge.")
    assert sorted(k for k, _ in agent.standing()) == ["keep", "keep"]
    agent.tell("! The soda is on the table.")
    assert holds(agent, "in(soda, fridge)") and holds(agent, "closed(fridge)")


def test_a_bare_length_of_time_is_how_long_a_primitive_takes() -> None:
    agent = Agent()
    assert actions(agent.tell("Wait 5 minutes.")) == ["wait(300)"]
    assert clock(agent) == "8:05"
    assert actions(agent.tell("Drive forward 2 meters.")) == ["drive(forward,2)"]
