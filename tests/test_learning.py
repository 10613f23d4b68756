"""Retrospective learning in detail: variabilization, rules over things that fill no slot,
and preconditions that speak of the task's own slots."""

from __future__ import annotations

from conftest import actions, questions, tell_all

from teachable import Agent
from teachable.learning.variables import general_call, general_rule
from teachable.world.atoms import parse_literal
from teachable.world.calls import Arg, TaskCall


def test_general_call_keeps_constants_that_fill_no_slot() -> None:
    call = TaskCall("go-to", (Arg("", "main-office"),))
    assert general_call(call, {"?arg1": "tour"}) == call
    say = TaskCall("say", (Arg("", "Lunch is ready.", "text"),))
    general = general_call(say, {"?arg1": "Lunch is ready."})
    assert str(general) == "say(?arg1)"


def test_general_rule_turns_other_things_into_described_variables() -> None:
    conditions = [parse_literal("on(yellow-block, red-block)"), parse_literal("arm-free(self)")]
    action = TaskCall("pick-up", (Arg("", "yellow-block"),))
    general, act = general_rule(
        conditions, action, {"?arg1": "red-block"}, {"yellow-block": ("object", "block")}
    )
    assert [str(lit) for lit in general] == [
        "arm-free(self)",
        "block(?x1)",
        "object(?x1)",
        "on(?x1,?arg1)",
    ]
    assert str(act) == "pick-up(?x1)"


def test_a_rule_learned_about_one_blocker_serves_another() -> None:
    agent = Agent(world="tabletop")
    tell_all(
        agent,
        [
            "Stack the red block on the blue block.",
            "The goal is that the red block is on the blue block.",
        ],
    )
    tcn = agent.learned_tasks()[0]
    assert tcn.preconditions is not None
    assert all("yellow" not in str(lit) for lit in tcn.preconditions)
    tell_all(agent, ["Pick up the yellow block.", "Put the yellow block on the green block."])
    events = agent.tell("Stack the green block on the red block.")
    assert questions(events) == []
    assert actions(events)[0] == "pick-up(yellow-block)"
    assert actions(events)[-1] == "put-down(green-block,red-block)"
    assert "on(green-block,red-block)" in {str(a) for a in agent.state}


def test_a_text_argument_is_a_slot_of_the_procedure() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Announce 'Lunch is ready.'",
            "Go to the main office.",
            "Say 'Lunch is ready.'",
            "You are done.",
            "Go to the kitchen.",
        ],
    )
    events = agent.tell("Announce 'The meeting starts.'")
    assert questions(events) == []
    assert actions(events) == ["go-to(main-office)", "say(The meeting starts.)"]


def test_a_procedural_subgoal_already_brought_about_is_not_redone() -> None:
    """Without a model of pick-up, the agent keeps what pick-up was seen to do."""
    agent = Agent(without_models=["pick-up"])
    tell_all(
        agent,
        [
            "Deliver the package to David.",
            "The goal is that David is holding the package.",
            "Pick up the package.",
        ],
    )
    (tcn,) = agent.learned_tasks()
    assert [str(lit) for lit in tcn.subgoals[0].expect] == ["grabbed(?arg1)"]
    tell_all(agent, ["Go to the kitchen.", "Pick up the soda."])
    events = agent.tell("Deliver the soda to Bethany.")
    assert actions(events) == ["find(bethany)", "give(soda,bethany)"]


def test_preconditions_leave_out_the_guards_of_steps() -> None:
    agent = Agent()
    tell_all(
        agent,
        ["Serve the mug to Bethany.", "The goal is that Bethany is holding the mug."],
    )
    (tcn,) = agent.learned_tasks()
    assert tcn.preconditions is not None
    assert "not visible(?arg2)" not in [str(lit) for lit in tcn.preconditions]


def test_each_instructed_step_of_a_procedure_stays_a_step() -> None:
    """The put-down frees the arm that close needs, but the instructor named it as a step
    of its own: it is not explained away as a way to make closing possible."""
    agent = Agent(world="tabletop")
    tell_all(
        agent,
        [
            "Hide the red block.",
            "Open the pantry.",
            "Put the red block in the pantry.",
            "Close the pantry.",
            "You are done.",
        ],
    )
    (hide,) = agent.learned_tasks()
    assert [sg.key() for sg in hide.subgoals] == [
        "perform open(pantry)",
        "perform put-down(?arg1, in: pantry)",
        "perform close(pantry)",
    ]
    events = agent.tell("Hide the blue block.")
    assert questions(events) == []
    assert actions(events) == [
        "open(pantry)",
        "pick-up(blue-block)",
        "put-down(blue-block,pantry)",
        "close(pantry)",
    ]
