"""The flow of a lesson in everyday words: goals said one at a time (the task just taught
keeps them all, after a restart too), a lesson ended or given up in other words, goals said
with no task at hand (reached, nothing learned), and steps narrated ("You pick up the
soda.", "Start by picking up the soda.")."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent, Event
from teachable.tasks.tcn import TCN
from teachable.world.atoms import parse_atom

PREPARE = ["Prepare the kitchen.", "The goal is that the soda is in the garbage."]
SECOND = "the mug is in the fridge"


def holds(agent: Agent, atom: str) -> bool:
    return parse_atom(atom) in agent.state


def said(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type in ("message", "question", "error")]


def _both_again(memory: Path) -> None:
    """After a restart, the task reaches both goals with no question."""
    again = Agent(memory=memory)
    tell_all(again, ["! The soda is on the table.", "! The mug is on the table."])
    events = again.tell("Prepare the kitchen.")
    assert questions(events) == [] and errors(events) == []
    assert holds(again, "in(soda, garbage)") and holds(again, "in(mug, fridge)")


@pytest.mark.parametrize(
    "more",
    [
        f"Another goal is that {SECOND}.",
        f"The goal is also that {SECOND}.",
        f"Also, {SECOND.replace(' is ', ' should be ')}.",
        f"{SECOND.replace(' is ', ' should be ').capitalize()} too.",
        f"{SECOND.replace(' is ', ' should also be ').capitalize()}.",
        f"One more goal is that {SECOND}.",
        f"A second goal is that {SECOND}.",
        f"Another goal: {SECOND.replace(' is ', ' ')}.",
        "Additionally, the mug has to go in the fridge.",
        "I want the mug in the fridge as well.",
    ],
)
def test_one_more_goal_right_after_a_lesson_is_learned_with_the_first(
    tmp_path: Path, more: str
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, PREPARE)
    events = agent.tell(more)
    assert said(events)[0] == f"I take that as one more goal of prepare the kitchen: {SECOND}."
    assert said(events)[-1] == "I am ready for a new task." and not agent.stack
    assert holds(agent, "in(soda, garbage)") and holds(agent, "in(mug, fridge)")
    _both_again(memory)


def test_a_third_goal_is_added_too_and_the_goal_is_told_whole(tmp_path: Path) -> None:
    agent = Agent(memory=tmp_path / "memory.sqlite")
    tell_all(agent, [*PREPARE, f"Another goal is that {SECOND}."])
    tell_all(agent, ["The fridge should be closed too."])
    goal = said(agent.tell("What is the goal of prepare?"))[0]
    assert "the soda is in the garbage, the mug is in the fridge and the fridge is" in goal


def test_the_goals_said_together_in_the_plural(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    events = tell_all(
        agent,
        [
            "Prepare the kitchen.",
            f"The goals are that the soda is in the garbage and {SECOND}.",
        ],
    )
    assert said(events)[-1] == "I am ready for a new task." and not agent.stack
    _both_again(memory)


def test_a_goal_said_plainly_after_a_lesson_asks_whether_it_is_one_more(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, PREPARE)
    asked = agent.tell(f"The goal is that {SECOND}.")
    assert said(asked) == [
        "Is that one more goal of prepare the kitchen? Say 'yes' and I will learn it with the "
        "others, or 'no' and I will only make it so now."
    ]
    assert actions(asked) == []
    assert said(agent.tell("Yes."))[0].startswith("I take that as one more goal")
    _both_again(memory)


def test_no_makes_it_so_without_learning_it(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, [*PREPARE, "The mug should be in the fridge."])
    events = agent.tell("No.")
    assert holds(agent, "in(mug, fridge)") and said(events) == ["I am ready for a new task."]
    again = Agent(memory=memory)
    again.tell("! The soda is on the table.")
    assert actions(again.tell("Prepare the kitchen.")) == [
        "pick-up(soda)",
        "approach(garbage)",
        "put-down(soda,garbage)",
    ]


def test_another_sentence_drops_the_question(tmp_path: Path) -> None:
    agent = Agent(memory=tmp_path / "memory.sqlite")
    tell_all(agent, [*PREPARE, "The mug should be in the fridge."])
    events = agent.tell("Go to the hallway.")
    assert actions(events) == ["go-to(hallway)"] and not holds(agent, "in(mug, fridge)")


def test_a_goal_long_after_a_lesson_is_not_taken_as_one_more_of_it() -> None:
    agent = Agent()
    tell_all(agent, [*PREPARE, "Go to the hallway."])
    events = agent.tell("The mug should be in the fridge too.")
    assert not any("one more goal" in s for s in said(events))
    assert holds(agent, "in(mug, fridge)")


def test_another_goal_in_a_lesson_is_joined_to_the_goal_said_before(tmp_path: Path) -> None:
    """The first goal not reached yet (a short search): "Another goal is ..." does not
    replace it."""
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory, search_depth=1)
    steps = ["Pick up the mug.", "Open the fridge.", "Put the mug in the fridge."]
    events = tell_all(
        agent,
        [
            "Prepare the kitchen.",
            f"The goal is that {SECOND}.",
            "Another goal is that the light is on.",
            *steps,
        ],
    )
    assert said(events)[-1] == "I am ready for a new task."
    goal = said(agent.tell("What is the goal of prepare?"))[0]
    assert goal.startswith(f"To prepare something, I make sure that {SECOND} and the light is")


def test_a_goal_that_cannot_hold_with_the_others_is_refused_and_the_task_kept(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, PREPARE)
    events = agent.tell("The soda should also be in the fridge.")
    assert errors(events) == [
        "But I can't make that so together with the other goals of prepare the kitchen, so it "
        "keeps the goals it had."
    ]
    assert not agent.stack and questions(events) == []
    asked = agent.tell("What is the goal of prepare?")  # a question: still right after
    assert said(asked) == ["To prepare something, I make sure that the soda is in the garbage."]
    tell_all(agent, [f"{SECOND.replace(' is ', ' should be ').capitalize()} too."])
    _both_again(memory)


def test_one_more_goal_after_which_one(tmp_path: Path) -> None:
    agent = Agent(memory=tmp_path / "memory.sqlite")
    tell_all(agent, ["Check the hallway.", "Go to the hallway.", "You are done."])
    assert questions(agent.tell("The goal is also that the light is on.")) == [
        "Which one do you mean: the light or the lamp?"
    ]
    events = agent.tell("The lamp.")
    assert (
        said(events)[0]
        == "I take that as one more goal of check the hallway: the lamp is switched on."
    )
    assert holds(agent, "switched-on(lamp)") and not agent.stack


@pytest.mark.parametrize(
    "goal",
    [
        "The mug should be in the fridge.",
        "I want the mug in the fridge.",
        "I'd like the mug in the fridge.",
        "Make sure the mug is in the fridge.",
        "Can you make sure the mug is in the fridge?",
        "The mug needs to be in the fridge.",
        "The goal is that the mug is in the fridge.",
    ],
)
def test_a_goal_with_no_task_is_reached_and_nothing_is_learned(goal: str) -> None:
    agent = Agent()
    events = agent.tell(goal)
    assert errors(events) == [] and questions(events) == []
    assert holds(agent, "in(mug, fridge)") and not agent.stack
    assert "put-down(mug,fridge)" in actions(events)
    assert said(events)[-1] == "I am ready for a new task."
    assert agent.learned_tasks() == []


def test_a_goal_that_holds_already_is_said_so() -> None:
    agent = Agent()
    agent.tell("The light should be on.")
    events = agent.tell("The light needs to be on.")
    assert said(events) == ["That is so already: the light is switched on."]


def test_a_lasting_goal_with_no_task_is_still_kept() -> None:
    agent = Agent()
    events = agent.tell("Make sure the fridge is always closed.")
    assert any(s.startswith("Now the fridge is closed. I will keep it so") for s in said(events))


@pytest.mark.parametrize(
    "end",
    [
        "We are done.",
        "We're done.",
        "You have finished.",
        "You've finished the task.",
        "The task is done.",
        "The lesson is over.",
        "Nothing else.",
        "That's everything.",
        "That's all for now.",
        "That will be all.",
        "I'm done.",
        "That's the end of the lesson.",
        "Okay, we're done here.",
        "Task complete.",
        "It's done.",
        "That'll do.",
        "That's enough.",
        "You're all set.",
        "Well done, that's it for this task.",
    ],
)
def test_a_lesson_ends_in_other_words(tmp_path: Path, end: str) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    events = tell_all(agent, ["Visit the copy room.", "Go to the copy room.", end])
    assert said(events)[-1] == "I am ready for a new task." and not agent.stack
    again = Agent(memory=memory)
    repeated = again.tell("Visit the copy room.")
    assert questions(repeated) == [] and actions(repeated) == ["go-to(copy-room)"]


@pytest.mark.parametrize("stop", ["Stop.", "You can stop now."])
def test_stop_in_a_lesson_says_nothing_was_learned_and_done_takes_it_up(
    tmp_path: Path, stop: str
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    events = tell_all(agent, ["Visit the copy room.", "Go to the copy room.", stop])
    assert said(events)[-1] == (
        "I have stopped trying to visit the copy room, so I have learned nothing of it. If you "
        "meant that the lesson is over, say 'You are done.' now, and I will learn what you "
        "taught me."
    )
    assert agent.learned_tasks() == []
    assert said(agent.tell("You are done."))[-1] == "I am ready for a new task."
    repeated = Agent(memory=memory).tell("Visit the copy room.")
    assert questions(repeated) == [] and actions(repeated) == ["go-to(copy-room)"]


def test_done_only_takes_a_lesson_up_right_after_stop() -> None:
    agent = Agent()
    tell_all(agent, ["Visit the copy room.", "Go to the copy room.", "Stop.", "Go to the hallway."])
    events = agent.tell("You are done.")
    assert said(events)[0].startswith("I am not doing a task right now.")
    assert agent.learned_tasks() == []


@pytest.mark.parametrize(
    "steps",
    [
        ["You pick up the soda.", "You put it in the garbage."],
        ["First you pick up the soda, then you put it in the garbage."],
        ["Pick up the soda first.", "Then you put it in the garbage."],
        ["Step 1: pick up the soda.", "Step 2: put it in the garbage."],
        ["1. Pick up the soda.", "2) Put it in the garbage."],
        ["Start by picking up the soda.", "Next, you put it in the garbage."],
        ["Here's how: pick up the soda and put it in the garbage."],
        ["To begin, pick up the soda.", "The next step is to put it in the garbage."],
        ["Pick up the soda first, then put it in the garbage."],
        ["You first pick up the soda.", "You then put it in the garbage."],
        ["The first step is to pick up the soda.", "Step two: you put it in the garbage."],
    ],
)
def test_narrated_or_numbered_steps_are_the_steps(tmp_path: Path, steps: list[str]) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    events = tell_all(agent, ["Stash the soda.", *steps, "You are done."])
    assert errors(events) == []
    assert actions(events) == ["pick-up(soda)", "approach(garbage)", "put-down(soda,garbage)"]
    assert [t.name for t in agent.learned_tasks()] == ["stash"]
    again = Agent(memory=memory)
    again.tell("! The mug is on the table.")
    repeated = again.tell("Stash the mug.")
    assert questions(repeated) == [] and holds(again, "in(mug, garbage)")


@pytest.mark.parametrize(
    "line",
    ["You are done.", "You have finished.", "You need to go to the kitchen.", "You can stop now."],
)
def test_you_before_what_is_no_step_is_left_alone(line: str) -> None:
    agent = Agent()
    tell_all(agent, ["Stash the soda.", "Pick up the soda."])
    events = agent.tell(line)
    assert errors(events) == []


# --- one more goal after the first was reached: the task learned as if both were said at once


def _learned(lines: list[str], world: str | None = None, memory: Path | None = None) -> TCN:
    agent = Agent(**({"world": world} if world else {}), **({"memory": memory} if memory else {}))
    events = tell_all(agent, lines)
    assert errors(events) == [] and not agent.stack
    (tcn,) = agent.learned_tasks()
    return tcn


@pytest.mark.parametrize(
    "more",
    [
        "Also, the fridge should be closed.",
        "The fridge needs to be closed too.",
        "One more goal: the fridge is closed.",
        "One more goal: the fridge should be closed.",
        "The other goal is that the fridge is closed.",
        "A second goal is that the fridge is closed.",
        "There is one more goal: the fridge must be closed.",
        "Plus, the fridge has to be closed.",
        "One more goal: the fridge closed.",
        "One more thing: the fridge should be closed.",
        "Another goal is to have the fridge closed.",
        "Make sure the fridge is closed as well.",
    ],
)
def test_one_more_goal_is_learned_as_if_both_were_said_at_once(tmp_path: Path, more: str) -> None:
    both = _learned(
        ["Store the mug.", "The goal is that the mug is in the fridge and the fridge is closed."]
    )
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, ["Store the mug.", "The mug should be in the fridge."])
    events = agent.tell(more)
    assert said(events)[0] == "I take that as one more goal of store the mug: the fridge is closed."
    assert actions(events) == ["close(fridge)"] and not agent.stack
    assert agent.learned_tasks() == [both]
    again = Agent(memory=memory)
    tell_all(again, ["! The soda is on the table."])
    repeated = again.tell("Store the soda.")
    assert questions(repeated) == [] and errors(repeated) == []
    assert holds(again, "in(soda, fridge)") and holds(again, "closed(fridge)")


@pytest.mark.parametrize(
    ("first", "more", "both"),
    [
        ("the mug is in the fridge", "The light should be on too.", "the light is on"),
        ("the mug is in the fridge", "Another goal is that the soda is in the kitchen.", ""),
        ("the soda is in the garbage", "The pantry needs to be open as well.", ""),
    ],
)
def test_a_goal_over_other_things_makes_no_procedural_subgoal_of_the_steps_before(
    tmp_path: Path, first: str, more: str, both: str
) -> None:
    """The things the later goal names were there all along: the first run's steps are
    explained by the whole goal, none becomes a step of its own ("perform put-down")."""
    said_more = both or more.removeprefix("Another goal is that ").rstrip(".")
    said_more = said_more.replace("needs to be", "is").replace(" as well", "")
    at_once = _learned(["Tidy the kitchen.", f"The goal is that {first} and {said_more}."])
    memory = tmp_path / "memory.sqlite"
    tcn = _learned(["Tidy the kitchen.", f"The goal is that {first}.", more], memory=memory)
    assert (tcn.goal, tcn.slots, tcn.subgoals) == (at_once.goal, at_once.slots, at_once.subgoals)
    assert all(node.perform is None for node in tcn.subgoals)  # the steps done in another order
    repeated = Agent(memory=memory).tell("Tidy the kitchen.")
    assert questions(repeated) == [] and errors(repeated) == []


def test_a_step_said_before_the_goal_is_explained_by_it(tmp_path: Path) -> None:
    """ "Pick up the mug." before the goal served it: no "perform pick-up(mug)" of its own."""
    memory = tmp_path / "memory.sqlite"
    goal = "The goal is that the mug is in the fridge and the light is on."
    tcn = _learned(["Tidy the kitchen.", "Pick up the mug.", goal], memory=memory)
    assert tcn.subgoals == _learned(["Tidy the kitchen.", goal]).subgoals
    again = Agent(memory=memory)
    repeated = again.tell("Tidy the kitchen.")
    assert questions(repeated) == [] and holds(again, "in(mug, fridge)")


def test_one_more_goal_at_the_tabletop(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    lines = ["Stash the blue block.", "The goal is that the blue block is in the pantry."]
    both = _learned([lines[0], f"{lines[1][:-1]} and the pantry is closed."], "tabletop")
    tcn = _learned([*lines, "The other goal is that the pantry is closed."], "tabletop", memory)
    assert tcn == both
    again = Agent(world="tabletop", memory=memory)
    repeated = again.tell("Stash the green block.")
    assert questions(repeated) == [] and actions(repeated)[-1] == "close(pantry)"
    assert holds(again, "in(green-block, pantry)") and holds(again, "closed(pantry)")


def test_the_first_and_the_other_goal_in_a_lesson_are_both_reached(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    lines = [
        "Store the mug.",
        "The first goal is that the mug is in the fridge.",
        "The other goal is that the fridge is closed.",
    ]
    events = tell_all(Agent(memory=memory), lines)
    assert said(events)[-1] == "I am ready for a new task."
    again = Agent(memory=memory)
    repeated = again.tell("Store the soda.")
    assert questions(repeated) == [] and holds(again, "in(soda, fridge)")
    assert holds(again, "closed(fridge)")


# --- "Make sure ..." and its kin: a goal; "Make sure to ..." the command itself


@pytest.mark.parametrize(
    ("goal", "done"),
    [
        ("Make sure you're in the kitchen.", "at(self, kitchen)"),
        ("Make sure you are in the kitchen.", "at(self, kitchen)"),
        ("Make sure you're holding the soda.", "grabbed(soda)"),
        ("Ensure the pantry is open.", "open(pantry)"),
        ("See to it that the soda is in the garbage.", "in(soda, garbage)"),
        ("Be sure that the fridge is open.", "open(fridge)"),
        ("Make certain that the fridge is open.", "open(fridge)"),
        ("Make sure to be in the kitchen.", "at(self, kitchen)"),
        ("Remember to be holding the mug.", "grabbed(mug)"),
        ("Could you ensure that you are near the fridge?", "near(self, fridge)"),
        ("Remember, the pantry should be open.", "open(pantry)"),
        ("Don't forget that the soda should be in the garbage.", "in(soda, garbage)"),
        ("Make sure that the stapler is in the main office.", "in(stapler, main-office)"),
    ],
)
def test_make_sure_and_its_kin_with_no_task_is_a_goal_reached(goal: str, done: str) -> None:
    agent = Agent()
    agent.tell("Go to the hallway.")
    events = agent.tell(goal)
    assert errors(events) == [] and questions(events) == []
    assert holds(agent, done) and not agent.stack and agent.learned_tasks() == []


def test_make_sure_in_a_lesson_is_the_goal_of_the_task(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    events = tell_all(agent, ["Fetch the mug.", "Make sure you're holding the mug."])
    assert said(events)[-1] == "I am ready for a new task."
    assert [t.name for t in agent.learned_tasks()] == ["fetch"]
    again = Agent(memory=memory)
    repeated = again.tell("Fetch the soda.")
    assert questions(repeated) == [] and actions(repeated) == ["pick-up(soda)"]


@pytest.mark.parametrize(
    "command",
    [
        "Make sure to close the fridge.",
        "Be sure to close the fridge.",
        "Don't forget to close the fridge.",
        "Remember to close the fridge.",
        "Make sure you close the fridge.",
        "Please remember to close the fridge.",
        "Make sure that you close the fridge first.",
    ],
)
def test_make_sure_to_do_a_thing_is_the_command(command: str) -> None:
    agent = Agent()
    tell_all(agent, ["Approach the fridge.", "Open the fridge."])
    events = agent.tell(command)
    assert errors(events) == [] and actions(events) == ["close(fridge)"]
    assert agent.learned_tasks() == [] and not agent.stack


def test_remember_to_in_a_lesson_is_a_step_and_remember_as_keeps_its_meaning(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    lines = [
        "Secure the kitchen.",
        "Approach the fridge.",
        "Open the fridge.",
        "Remember to close the fridge.",
        "Remember the current location as the starting location.",
        "You are done.",
    ]
    events = tell_all(Agent(memory=memory), lines)
    assert "I will remember the kitchen as the starting location." in said(events)
    assert "close(fridge)" in actions(events)
    again = Agent(memory=memory)
    again.tell("! The fridge is open.")
    repeated = again.tell("Secure the kitchen.")
    assert questions(repeated) == [] and holds(again, "closed(fridge)")


@pytest.mark.parametrize("line", ["Make sure you're whistling.", "Make sure.", "Make sure of it."])
def test_make_sure_not_understood_starts_no_lesson(line: str) -> None:
    agent = Agent()
    events = agent.tell(line)
    assert errors(events) and not agent.stack and questions(events) == []


# --- several goals after a list's introduction


@pytest.mark.parametrize(
    "goals",
    [
        "The goals are: the soda is in the garbage and the pantry is open.",
        "There are two goals: the soda is in the garbage and the pantry is open.",
        "Goals: the soda is in the garbage, the pantry is open.",
        "Goals: the soda should be in the garbage, the pantry should be open.",
        "The goals are: the soda should be in the garbage and the pantry should be open.",
        "There are several goals: the soda should be in the garbage, and the pantry must be open.",
        "My goals: the soda is in the garbage, and the pantry is open.",
        "The goals are as follows: the soda is in the garbage and the pantry is open.",
        "I have two goals: the soda should be in the garbage and the pantry should be open.",
        "The two goals are: the soda is in the garbage, and the pantry is open.",
        "The goals are: that the soda is in the garbage and that the pantry is open.",
        "Goals: the soda in the garbage, the pantry open.",
        "Goal: the soda in the garbage and the pantry open.",
        "The goal is that the soda is in the garbage and the pantry open.",
    ],
)
def test_goals_after_a_list_introduction(tmp_path: Path, goals: str) -> None:
    both = _learned(
        [
            "Prepare the kitchen.",
            "The goal is that the soda is in the garbage and the pantry is open.",
        ]
    )
    memory = tmp_path / "memory.sqlite"
    assert _learned(["Prepare the kitchen.", goals], memory=memory) == both
    again = Agent(memory=memory)
    tell_all(again, ["! The mug is on the table."])
    repeated = again.tell("Prepare the kitchen.")
    assert questions(repeated) == [] and holds(again, "in(soda, garbage)")
    alone = Agent()
    events = alone.tell(goals)
    assert errors(events) == [] and questions(events) == [] and alone.learned_tasks() == []
    assert holds(alone, "in(soda, garbage)") and holds(alone, "open(pantry)")


@pytest.mark.parametrize(
    "line",
    ["Make sure not to leave the fridge open.", "Make sure you don't leave the fridge open."],
)
def test_make_sure_not_to_is_the_command_not_to_be_done(line: str) -> None:
    agent = Agent()
    tell_all(agent, ["Approach the fridge.", "Open the fridge."])
    events = agent.tell(line)
    assert errors(events) == [] and actions(events) == ["close(fridge)"]
    assert said(events)[0].startswith("Now the fridge is closed. I will keep it so")


def test_remember_that_a_fact_is_no_goal() -> None:
    """Only a wish after "Remember that" is a goal: a fact told is never made so."""
    agent = Agent()
    events = agent.tell("Remember that the soda is in the garbage.")
    assert actions(events) == [] and not holds(agent, "in(soda, garbage)")
