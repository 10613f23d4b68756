"""A world that changes behind the robot: a `!` line ("! The soda is in the pantry.") changes
the true world, in both domains, through Simulator.change; the robot notices only what it then
perceives; a line that names something unknown or an impossible state changes nothing and
says why. In the Agent API, `teachable run` scripts, the chat and the web page alike."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, run_cli, run_script
from fastapi.testclient import TestClient

from teachable import Agent, Event
from teachable.web.server import create_app
from teachable.world.atoms import State, atom, parse_literal
from teachable.world.entities import SELF


def worlds(events: list[Event]) -> list[str]:
    return [e.text for e in events if e.type == "world"]


def unchanged(agent: Agent, line: str) -> str:
    """Tell a `!` line that must change nothing; its one error."""
    state, beliefs = agent.state, agent.beliefs
    events = agent.tell(line)
    assert agent.state == state and agent.beliefs == beliefs
    assert worlds(events) == [] and actions(events) == []
    (error,) = errors(events)
    assert error.startswith("Nothing changed: ")
    return error


def place(state: State, thing: str) -> set[str]:
    placing = ("in", "on", "holding", "grabbed")
    return {str(a) for a in state if a.pred in placing and thing in a.args}


# -- the simulators ----------------------------------------------------------------------------


@pytest.mark.parametrize("world", ["office", "tabletop"])
def test_both_simulators_change_through_the_same_mechanism(world: str) -> None:
    simulator = Agent(world=world).simulator
    before = simulator.true_state()
    assert simulator.change([parse_literal("open(pantry)")]).ok
    after = simulator.true_state()
    assert after - before >= {atom("open", "pantry")}
    assert {a for a in before - after if a.pred not in ("visible", "clear")} == {
        atom("closed", "pantry")
    }
    refused = simulator.change([parse_literal("open(garbage)")])
    assert not refused.ok and refused.reason == "the garbage can't be opened or closed"
    assert simulator.true_state() == after


def test_a_thing_has_one_place_and_what_it_holds_goes_along() -> None:
    agent = Agent()
    simulator = agent.simulator
    assert simulator.change([parse_literal("in(soda, pantry)")]).ok
    assert place(agent.state, "soda") == {"in(soda,pantry)"}
    assert simulator.change([parse_literal("holding(david, soda)")]).ok
    assert place(agent.state, "soda") == {"holding(david,soda)"}
    assert simulator.change([parse_literal("in(david, kitchen)")]).ok
    assert "soda" in simulator.visible() and "david" in simulator.visible()  # he brought it


def test_the_robot_moved_is_near_nothing_and_carries_what_it_holds() -> None:
    agent = Agent()
    agent.tell("Approach the garbage.")
    agent.tell("Pick up the soda.")
    assert atom("near", SELF, "garbage") in agent.state
    assert agent.simulator.change([parse_literal("at(self, copy-room)")]).ok
    assert atom("at", SELF, "copy-room") in agent.state
    assert not any(a.pred == "near" for a in agent.state)
    assert atom("grabbed", "soda") in agent.state
    assert agent.simulator.trail[-1] == "copy-room"


@pytest.mark.parametrize(
    ("literal", "reason"),
    [
        ("in(soda, table)", "the table is not a container"),
        ("on(soda, fridge)", "the fridge is not a surface"),
        ("in(fridge, milk)", "the fridge can't be in the milk: the milk is in the fridge"),
        ("in(soda, soda)", "the soda can't be in the soda: the soda is in the kitchen"),
        ("in(bethany, fridge)", "a person can only be in a place, and the fridge is not one"),
        ("in(kitchen, hallway)", "the kitchen is a place; it is not in or on anything"),
        ("in(soda, david)", "David is a person; say that David has the soda"),
        ("holding(box, soda)", "the box is not a person"),
        ("grabbed(fridge)", "the robot can't hold the fridge"),
        ("at(self, fridge)", "the fridge is not a place the robot can be in"),
        ("not in(soda, kitchen)", "say where the soda is instead of where it is not"),
        ("in(soda, atlantis)", "there is nothing called 'atlantis' in this world"),
        ("near(self, fridge)", "'near' is not something a '!' line can make true"),
    ],
)
def test_an_impossible_change_is_refused_and_changes_nothing(literal: str, reason: str) -> None:
    simulator = Agent().simulator
    before = simulator.true_state()
    outcome = simulator.change([parse_literal("open(fridge)"), parse_literal(literal)])
    assert not outcome.ok and outcome.reason.startswith(reason)
    assert simulator.true_state() == before  # the whole change, or none of it


def test_the_tabletop_keeps_one_block_on_a_block() -> None:
    simulator = Agent(world="tabletop").simulator
    refused = simulator.change([parse_literal("on(green-block, red-block)")])
    assert not refused.ok and refused.reason == "the yellow block is on the red block"
    refused = simulator.change([parse_literal("grabbed(red-block)")])
    assert not refused.ok and refused.reason == "the yellow block is on the red block"
    assert simulator.change([parse_literal("on(green-block, blue-block)")]).ok
    assert simulator.change([parse_literal("in(red-block, pantry)")]).ok
    assert "red-block" not in simulator.visible() and "yellow-block" not in simulator.visible()


# -- `!` lines in the dialog --------------------------------------------------------------------


def test_a_thing_put_in_a_closed_pantry_is_no_longer_seen() -> None:
    agent = Agent()
    assert atom("visible", "soda") in agent.beliefs
    events = agent.tell("! The soda is in the pantry.")
    assert [(e.type, e.text) for e in events] == [
        ("instructor", "! The soda is in the pantry."),
        ("world", "Now the soda is in the pantry."),
    ]
    assert atom("in", "soda", "pantry") in agent.state
    assert atom("visible", "soda") not in agent.beliefs
    assert atom("in", "soda", "kitchen") not in agent.beliefs  # it looks, and it is gone
    assert atom("in", "soda", "pantry") not in agent.beliefs  # nobody told it where
    assert agent.tell("Where is the soda?")[-1].text.startswith("I don't know where the soda is")


def test_a_change_out_of_view_is_noticed_only_when_the_robot_looks() -> None:
    agent = Agent()
    agent.tell("Go to the hallway.")
    agent.tell("! The stapler is in the kitchen. Bethany is in the kitchen.")
    assert atom("in", "stapler", "kitchen") in agent.state
    assert atom("in", "bethany", "kitchen") in agent.state
    assert atom("in", "stapler", "kitchen") not in agent.beliefs
    agent.tell("! The fridge is open.")
    assert atom("open", "fridge") in agent.state and atom("open", "fridge") not in agent.beliefs
    agent.tell("Go to the kitchen.")
    for fact in ("in(stapler,kitchen)", "in(bethany,kitchen)", "open(fridge)", "in(milk,fridge)"):
        assert fact in {str(a) for a in agent.beliefs}, fact


def test_a_change_in_view_is_seen_at_once() -> None:
    agent = Agent()
    events = agent.tell("! Bethany is in the kitchen and the pantry is open.")
    assert worlds(events) == ["Now Bethany is in the kitchen and the pantry is open."]
    assert {atom("visible", "bethany"), atom("visible", "apple")} <= agent.beliefs
    assert agent.tell("Who is in the kitchen?")[-1].text == "In the kitchen there is Bethany."
    assert actions(agent.tell("Pick up the apple.")) == ["pick-up(apple)"]  # no opening first


def test_the_world_the_robot_holds_can_change_too() -> None:
    agent = Agent()
    agent.tell("Pick up the soda.")
    agent.tell("! The soda is on the table.")
    assert atom("grabbed", "soda") not in agent.beliefs
    assert atom("arm-free", SELF) in agent.beliefs
    moved = agent.tell("! You are in the copy room.")
    assert worlds(moved) == ["Now the robot is in the copy room."]
    assert atom("at", SELF, "copy-room") in agent.beliefs
    assert actions(agent.tell("Pick up the stapler.")) == ["pick-up(stapler)"]


@pytest.mark.parametrize(
    ("line", "error"),
    [
        ("! The unicorn is in the kitchen.", "Nothing changed: I don't know of any unicorn."),
        ("! The blorp is in the kitchen.", "Nothing changed: I don't know the word 'blorp'."),
        ("! The soda is in the table.", "Nothing changed: the table is not a container."),
        ("! The soda is open.", "Nothing changed: the soda can't be opened or closed."),
        ("! Bethany is in the fridge.", "Nothing changed: a person can only be in a place, and"),
        ("! The soda is in the pantry. The mug is in the table.", "Nothing changed: the table"),
        ("! The mug is in the room.", "Nothing changed: 'the room' may be the conference room"),
        ("! The soda is not in the kitchen.", "Nothing changed: say where the soda is instead"),
        ("! The mug is a cup.", "Nothing changed: a '!' line says where things are and what"),
        ("! Pick up the soda.", "Nothing changed: after '!' say what is now true of the world"),
        ("!", "Nothing changed: after '!' say what is now true of the world"),
        ("!  ", "Nothing changed: after '!' say what is now true of the world"),
    ],
)
def test_a_bad_line_changes_nothing_and_says_why(line: str, error: str) -> None:
    assert unchanged(Agent(), line).startswith(error)


def test_a_change_in_the_middle_of_a_task_leaves_the_question_waiting() -> None:
    agent = Agent()
    agent.tell("Discard the soda.")
    events = agent.tell("! The soda is in the pantry.")
    assert [e.type for e in events] == ["instructor", "world"]  # no word to the robot
    assert agent.pending == "goal"
    done = agent.tell("The goal is that the soda is in the garbage.")
    # it saw the soda go, and does not open the pantry to look: it looks around, and asks
    assert [e.text for e in done if e.type == "question"] == [
        "I can't find the soda, can you help?"
    ]
    found = agent.tell("The soda is in the pantry.")
    assert "find(soda)" in actions(found)
    assert atom("in", "soda", "garbage") in agent.state


def test_the_tabletop_changes_behind_the_arm() -> None:
    agent = Agent(world="tabletop")
    assert worlds(agent.tell("! The green block is in the pantry.")) == [
        "Now the green block is in the pantry."
    ]
    assert atom("visible", "green-block") not in agent.beliefs
    assert unchanged(agent, "! The blue block is on the red block.") == (
        "Nothing changed: the yellow block is on the red block."
    )
    agent.tell("! The pantry is open.")
    assert atom("in", "green-block", "pantry") in agent.beliefs


# -- the front ends -----------------------------------------------------------------------------


def test_a_script_changes_the_world_between_lines(tmp_path: Path) -> None:
    lines = [
        "# the soda goes behind the robot's back",
        "! The soda is in the pantry.",
        "Where is the soda?",
        "! The unicorn is in the kitchen.",
    ]
    result = run_script(tmp_path, lines, "--memory", str(tmp_path / "m.sqlite"))
    kinds = [(e["type"], e["text"]) for e in result["events"]]
    assert ("world", "Now the soda is in the pantry.") in kinds
    assert ("error", "Nothing changed: I don't know of any unicorn.") in kinds
    assert "in(soda,pantry)" in result["state"]


def test_a_script_shows_a_change_in_brackets(tmp_path: Path) -> None:
    script = tmp_path / "s.txt"
    script.write_text("! The fridge is open.\nWhat is in the fridge?\n", encoding="utf-8")
    out = run_cli("run", str(script), "--memory", str(tmp_path / "m.sqlite")).stdout
    assert out.splitlines() == [
        "> ! The fridge is open.",
        "  [Now the fridge is open.]",
        "> What is in the fridge?",
        "In the fridge there is the milk.",
    ]


def test_the_chat_changes_the_world(tmp_path: Path) -> None:
    done = run_cli(
        "chat", "--memory", str(tmp_path / "m.sqlite"), stdin="! The pantry is open.\nquit\n"
    )
    assert "  [Now the pantry is open.]" in done.stdout


def test_the_web_page_changes_the_truth_and_shows_it() -> None:
    with TestClient(create_app(Agent())) as client:
        body = client.post("/api/tell", json={"text": "! The soda is in the pantry."}).json()
        assert [e["type"] for e in body["events"]] == ["instructor", "world"]
        assert "in(soda,pantry)" in body["state"]["truth"]["atoms"]
        assert "in(soda,pantry)" not in body["state"]["beliefs"]["atoms"]
