"""The agent explains itself after real dialogs (the paper's discard, tour and deliver, and a
goal graph): why it did a step (the rule or plan that chose it and the goal it served, the
procedure taught, the instructor's word), why it did not, how it does a learned task, and
what it would do for a command, said without acting. Explanations change nothing."""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

import pytest
import test_web_browser
from conftest import DELIVER, DISCARD, TOUR, actions, errors, questions, tell_all
from fastapi.testclient import TestClient
from playwright.sync_api import BrowserContext, expect

from teachable import Agent
from teachable.language.frames import QuestionFrame
from teachable.language.parser import parse
from teachable.memory.schema import SCHEMA_VERSION
from teachable.tasks.reasons import Journal
from teachable.web.server import create_app
from teachable.world.atoms import atom
from teachable.world.calls import TaskCall

WAIT = test_web_browser.WAIT
browser = test_web_browser.browser  # the fixtures of the browser tests: Chromium, a server
server = test_web_browser.server


def answer(agent: Agent, question: str) -> str:
    """The message the agent answers with (no error, no action; a question it was waiting
    for the answer to may follow)."""
    events = agent.tell(question)
    assert [e.type for e in events[:2]] == ["instructor", "message"], events
    assert all(e.type == "question" for e in events[2:]), events
    return events[1].text


# -- the questions are read ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("Why?", "why"),
        ("Why did you do that?", "why"),
        ("Why did you approach the garbage?", "why"),
        ("Why didn't you open the fridge?", "why_not"),
        ("Why did you not open the fridge?", "why_not"),
        ("What do you know about discarding?", "task"),
        ("Tell me about leading a tour.", "task"),
        ("How do you discard something?", "task"),
        ("What is the goal of deliver?", "goal"),
        ("What would you do to discard the mug?", "would"),
        ("What would you do if I told you to deliver the soda to David?", "would"),
    ],
)
def test_the_questions_are_questions(text: str, kind: str) -> None:
    frame = parse(text)
    assert isinstance(frame, QuestionFrame) and frame.kind == kind
    if kind in ("why_not", "would") or text.startswith("Why did you a"):
        assert frame.command is not None


# -- why: the paper's discard ---------------------------------------------------------------


def test_why_a_searched_step_and_then_a_policy_step_of_discard() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    assert answer(agent, "Why did you approach the garbage?") == (
        "To put the soda in the garbage: the goal of discard is that the soda is in the "
        "garbage, and I must be near the garbage to put something in it. My plan, found with "
        "my models, was to pick up the soda, approach the garbage and put the soda in the "
        "garbage."
    )
    assert answer(agent, "Why did you pick up the soda?").startswith(
        "To put the soda in the garbage: the goal of discard is that the soda is in the "
        "garbage, and I must be holding the soda to put it in something."
    )
    assert answer(agent, "Why?").startswith(
        "Because the goal of discard is that the soda is in the garbage."
    )
    assert actions(agent.tell("Discard the mug.")) == ["pick-up(mug)", "put-down(mug,garbage)"]
    assert answer(agent, "Why did you pick up the mug?") == (
        "To put the mug in the garbage: the goal of discard is that the mug is in the garbage, "
        "and I must be holding the mug to put it in something. The rule I learned for discard "
        "says to do that when I am arm-free, the garbage is not closed, the mug is grabbable "
        "and visible and the garbage is visible."
    )
    assert answer(agent, "Why did you do that?") == answer(agent, "Why?")
    assert "the rule i learned for discard" in answer(agent, "Why?").lower()


def test_why_an_instructed_step_and_what_made_it_possible() -> None:
    agent = Agent()
    assert actions(agent.tell("Open the fridge.")) == ["approach(fridge)", "open(fridge)"]
    assert answer(agent, "Why?") == "You told me to."
    assert answer(agent, "Why did you approach the fridge?").startswith(
        "To open the fridge, as you told me to: I must be near the fridge to open it."
    )
    assert answer(agent, "Why did you pick up the stapler?") == (
        "As far as I remember, I did not pick up the stapler."
    )


def test_why_before_anything_was_done_and_after_a_restart(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    assert answer(agent, "Why?") == "I have not done anything yet."
    tell_all(agent, DISCARD)
    assert answer(agent, "Why?").startswith("Because the goal of discard")
    with sqlite3.connect(memory) as db:  # the reasons are not kept in the memory file
        version = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    assert version == (str(SCHEMA_VERSION),)
    assert answer(Agent(memory=memory), "Why?") == "I have not done anything yet."


# -- why: two tasks whose steps have other reasons (the tour, deliver) -----------------------


def test_why_a_step_of_the_tour_is_what_was_taught() -> None:
    agent = Agent()
    tell_all(agent, TOUR[:2])
    assert answer(agent, "Why did you go to the main office?") == "You told me to."
    tell_all(agent, TOUR[2:])
    tell_all(agent, ["Go to the kitchen.", "Lead a tour."])
    assert answer(agent, "Why did you go to the copy room?") == (
        "Because you told me to when you taught me to lead a tour."
    )


def test_why_the_steps_of_the_blended_deliver_have_their_own_reasons() -> None:
    agent = Agent(without_models=["pick-up"])
    tell_all(agent, DELIVER)
    assert answer(agent, "Why did you pick up the package?") == "You told me to."
    tell_all(agent, ["Go to the copy room."])
    assert actions(agent.tell("Deliver the soda to Bethany.")) == [
        "find(soda)",
        "pick-up(soda)",
        "find(bethany)",
        "give(soda,bethany)",
    ]
    assert answer(agent, "Why did you pick up the soda?") == (
        "Because you told me to when you taught me to deliver something to someone."
    )
    assert answer(agent, "Why did you find the soda?").startswith(
        "To pick up the soda, as you told me to when you taught me to deliver something to "
        "someone: the soda must be visible to pick it up."
    )
    assert answer(agent, "Why did you find Bethany?") == (
        "To give the soda to Bethany: the goal of deliver is that Bethany is holding the soda, "
        "and Bethany must be visible to give something to them. The rule I learned for deliver "
        "says to do that when I am holding the soda and Bethany is not visible."
    )
    assert answer(agent, "Why did you give the soda to Bethany?").startswith(
        "Because the goal of deliver is that Bethany is holding the soda."
    )


def test_why_in_a_goal_graph_names_the_branch_taken() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Deliver the apple to Bethany.",
            "If Bethany is a person then the only goal is that Bethany is holding the apple.",
            "The apple is in the pantry.",  # "I can't find the apple, can you help?"
            "Deliver the book to the copy room.",
            "If the copy room is a room then the goal is that the book is in the copy room.",
            "You are done.",
        ],
    )
    assert answer(agent, "Why did you put down the book?").startswith(
        "Because the goal of deliver, since the copy room is a location, is that the book is in "
        "the copy room."
    )
    assert questions(agent.tell("Deliver the soda to David.")) == []
    assert answer(agent, "Why did you give the soda to David?").startswith(
        "Because the goal of deliver, since David is a person, is that David is holding the "
        "soda. The rule I learned for deliver says to do that when"
    )


def test_why_a_branch_of_if_and_otherwise() -> None:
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
    assert actions(agent.tell("Tidy the kitchen.")) == ["close(fridge)", "say(Done.)"]
    assert answer(agent, "Why did you close the fridge?") == (
        "Because the fridge was not closed, and when you taught me to tidy a place, you told "
        "me to close the fridge otherwise."
    )
    assert answer(agent, "Why didn't you open the fridge?") == (
        "Because you taught me to open the fridge only if the fridge is closed, and it was not so."
    )
    assert actions(agent.tell("Tidy the kitchen.")) == ["open(fridge)", "say(Done.)"]
    assert answer(agent, "Why did you open the fridge?") == (
        "Because the fridge was closed, and when you taught me to tidy a place, you told me "
        "to open the fridge then."
    )


def test_why_a_step_of_a_learned_subtask_says_what_it_was_part_of() -> None:
    agent = Agent(search_depth=2)
    tell_all(agent, [*DISCARD, "Pick up the soda.", "Approach the fridge."])
    tell_all(agent, ["Tidy the mug.", "The goal is that the mug is in the garbage."])
    assert answer(agent, "Why did you approach the garbage?").endswith(
        "I was discarding the mug to tidy the mug."
    )
    tell_all(agent, ["Tidy the package."])
    assert answer(agent, "Why did you discard the package?").startswith(
        "Because the goal of tidy is that the package is in the garbage."
    )


def test_the_journal_keeps_the_last_subtasks_within_its_bounds() -> None:
    journal = Journal(frozenset(), kept=3, atoms=10)
    state = frozenset(atom("visible", f"thing{i}") for i in range(4))
    for i in range(5):
        journal.note(TaskCall(f"step{i}"), [], state, instructed=True, why=None)
    assert [e.call.name for e in journal] == ["step3", "step4"]  # 8 atoms: a third is 12
    assert journal.latest(actions_only=False) is not None
    journal = Journal(frozenset(), kept=3)
    for i in range(5):
        journal.note(TaskCall(f"step{i}"), [], state, instructed=True, why=None)
    assert [e.call.name for e in journal] == ["step2", "step3", "step4"]


# -- why not -------------------------------------------------------------------------------------


def test_why_not_from_the_models_and_the_beliefs() -> None:
    agent = Agent()
    assert answer(agent, "Why didn't you open the fridge?") == (
        "You have not asked me to open the fridge."
    )
    assert answer(agent, "Why didn't you open the printer?") == (
        "Because I can't: the printer must be openable to open it, and the printer is not openable."
    )
    tell_all(agent, DISCARD)
    assert answer(agent, "Why didn't you open the fridge?") == (
        "Because I did not need to: the goal of discard is that the soda is in the garbage, "
        "and opening the fridge does nothing for that."
    )
    assert answer(agent, "Why didn't you approach the garbage?").startswith(
        "But I did approach the garbage. To put the soda in the garbage:"
    )
    tell_all(agent, ["Discard the mug."])
    assert answer(agent, "Why didn't you approach the garbage?") == (
        "Because I was already near the garbage."
    )


def test_why_not_a_step_the_tour_was_not_taught() -> None:
    agent = Agent()
    tell_all(agent, [*TOUR, "Lead a tour."])
    assert answer(agent, "Why didn't you go to the kitchen?") == (
        "Because you did not tell me to when you taught me to lead a tour."
    )


# -- how it does a task ----------------------------------------------------------------------


def test_what_it_knows_about_discarding_in_plain_sentences() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    said = answer(agent, "What do you know about discarding?")
    assert said == answer(agent, "How do you discard something?")
    assert said == (
        "To discard something, I make sure that it is in the garbage. I find the garbage "
        "myself: you do not name it when you tell me to discard something. I can start only "
        "when I am arm-free, the garbage is not closed, it is grabbable and visible and the "
        "garbage is visible. I learned when to take each step: I pick it up when I am "
        "arm-free, the garbage is not closed, it is grabbable and visible and the garbage is "
        "visible; I approach the garbage when I am holding it, the garbage is not closed and "
        "the garbage is visible; I put it in the garbage when I am holding it and near the "
        "garbage and the garbage is not closed."
    )
    assert "(" not in said and "?arg" not in said  # no rule syntax
    assert answer(agent, "What is the goal of discard?") == (
        "To discard something, I make sure that it is in the garbage."
    )


def test_the_tour_the_blend_and_the_goal_graph_described() -> None:
    agent = Agent(without_models=["pick-up"])
    tell_all(agent, [*TOUR, *DELIVER])
    assert answer(agent, "How do you lead a tour?") == (
        "To lead a tour, I go to the main office, say 'This is the main office.', go to the "
        "copy room and then say 'Here is where you can print papers.' It has no goal: these "
        "are the steps you taught me, in order."
    )
    deliver = answer(agent, "How do you deliver something?")
    assert deliver.startswith(
        "To deliver X to Y, I make sure that Y is holding X; first I pick up X. I don't know "
        "all it needs before I start: my models can't explain every step of it."
    )
    assert "I give X to Y when I am holding X and Y is visible" in deliver
    graph = Agent()
    tell_all(
        graph,
        [
            "Deliver the apple to Bethany.",
            "If Bethany is a person then the only goal is that Bethany is holding the apple.",
            "The apple is in the pantry.",  # "I can't find the apple, can you help?"
            "Deliver the book to the copy room.",
            "If the copy room is a room then the goal is that the book is in the copy room.",
            "You are done.",
            "Patrol the office.",
            "Repeat the following tasks two times.",
            "Go to the copy room.",
            "Go to the kitchen.",
            "Repeat.",
            "You are done.",
        ],
    )
    assert answer(graph, "What is the goal of deliver?") == (
        "To deliver X to Y: if Y is a person, the only goal is that Y is holding X; if Y is a "
        "location, I make sure that X is in Y."
    )
    assert answer(graph, "Tell me about patrolling.") == (
        "To patrol something: two times, I go to the copy room, then I go to the kitchen."
    )


# -- what it would do ----------------------------------------------------------------------------


def test_a_dry_run_says_the_plan_and_changes_nothing(tmp_path: Path) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    assert answer(agent, "What would you do to discard the mug?").startswith(
        "I don't know how to discard yet."
    )
    tell_all(agent, DISCARD)
    state, beliefs, plan = agent.state, agent.beliefs, agent.executive.decider.plan
    journal = list(agent.executive.decider.journal)
    stored = memory.read_bytes()
    assert answer(agent, "What would you do to discard the mug?") == (
        "To discard the mug, I would pick up the mug and put the mug in the garbage, by the "
        "rules I learned for discard."
    )
    assert answer(agent, "What would you do to discard the soda?") == (
        "I would do nothing: the goal of discard holds already."
    )
    assert answer(agent, "What would you do to open the fridge?") == (
        "To open the fridge, I would approach the fridge, by a plan I would find with my "
        "models; then open the fridge."
    )
    assert agent.state == state and agent.beliefs == beliefs
    assert agent.executive.decider.plan == plan
    assert list(agent.executive.decider.journal) == journal
    assert memory.read_bytes() == stored and not agent.stack
    # and it is what the agent then does
    assert actions(agent.tell("Discard the mug.")) == ["pick-up(mug)", "put-down(mug,garbage)"]


def test_a_dry_run_of_the_tour_and_of_the_blend() -> None:
    agent = Agent(without_models=["pick-up"])
    tell_all(agent, [*TOUR, *DELIVER, "Go to the copy room."])
    assert answer(agent, "What would you do to lead a tour?") == (
        "To lead a tour, I would go to the main office, say 'This is the main office.', go to "
        "the copy room and say 'Here is where you can print papers.', as you taught me."
    )
    # pick-up has no model: what performing it brought about last time is expected
    said = answer(agent, "What would you do if I told you to deliver the soda to Bethany?")
    assert said == (
        "To deliver the soda to Bethany, I would find the soda, by the rules I learned for "
        "deliver; then pick up the soda, as you taught me; then find Bethany and give the "
        "soda to Bethany, by the rules I learned for deliver."
    )
    assert errors(agent.tell("What would you do to discard the unicorn?"))


# -- the web page ----------------------------------------------------------------------------------


def test_each_action_over_the_websocket_carries_its_reason() -> None:
    with TestClient(create_app(Agent())) as client, client.websocket_connect("/ws") as ws:
        ws.receive_json(), ws.receive_json()
        events = []
        for text in DISCARD:
            ws.send_text(json.dumps({"text": text}))
            while (m := ws.receive_json())["type"] != "state" or not m["final"]:
                if m["type"] == "event":
                    events.append(m["event"])
        reasons = [e["reason"] for e in events if e["type"] == "action"]
        assert len(reasons) == 3 and all(reasons)
        assert reasons[1].startswith("To put the soda in the garbage: the goal of discard")
        assert all("reason" not in e for e in events if e["type"] != "action")
        kept = client.get("/api/transcript").json()
        assert [e.get("reason") for e in kept if e["type"] == "action"] == reasons


def test_the_page_shows_an_actions_reason_on_a_click(server: str, browser: BrowserContext) -> None:
    expect.set_options(timeout=WAIT)
    problems: list[str] = []
    page = browser.new_page()
    page.on("pageerror", lambda e: problems.append(str(e)))
    page.goto(server)
    expect(page.locator("#connection")).to_have_attribute("data-state", "open")
    for line in DISCARD:
        page.get_by_label("Instruction").fill(line)
        page.get_by_role("button", name="Send").click()
    log = page.get_by_role("log")
    expect(log).to_contain_text("I put the soda in the garbage.")
    approach = log.locator('.event-action[data-action="approach"]')
    expect(approach.locator(".reason")).to_have_count(0)  # nothing shown until asked
    approach.get_by_role("button", name="Why?").click()
    reason = approach.locator(".reason")
    expect(reason).to_be_visible()
    expect(reason).to_contain_text("I must be near the garbage to put something in it.")
    expect(approach.get_by_role("button", name="Why?")).to_have_attribute("aria-expanded", "true")
    approach.get_by_role("button", name="Why?").click()
    expect(reason).to_be_hidden()
    page.reload()  # the transcript a page gets on connecting has the reasons too
    again = page.get_by_role("log").locator('.event-action[data-action="put-down"]')
    again.get_by_role("button", name="Why?").click()
    expect(again.locator(".reason")).to_contain_text("Because the goal of discard is that")
    assert problems == [], problems


def test_a_task_that_asks_says_its_values_and_a_dry_run_stops_at_the_question() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Go to the kitchen.",
            "The milk is in the fridge.",  # it has not seen the milk, nor the apple
            "Pick up the milk.",
            "Store the milk.",
            'Ask "Where should I store it?"',
            "The garbage.",
            "Remember the answer as the storage location.",
            "The goal is that the milk is in the storage location.",
            "The apple is in the pantry.",
            "Pick up the apple.",
        ],
    )
    said = answer(agent, "How do you store something?")
    assert said.startswith("To store something, I make sure that it is in the answer; first I")
    assert "?answer" not in said
    assert answer(agent, "What would you do to store the apple?") == (
        "To store the apple, I would ask 'Where should I store it?', as you taught me. What I "
        "would do next depends on the answer."
    )
    assert not agent.stack and agent.pending is None  # nothing was asked
